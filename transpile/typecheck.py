"""Give every expression its GLSL ES 3.00 type and every name its declaration.

ES 3.00 has no implicit conversions, so operands must agree exactly; constructors are
the one place types convert. Constant expressions are marked (`expr.const`) the way
glslang folds them, which the test against glslang's `-i` tree relies on.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Optional

from . import ast as A
from .errors import FormaError
from .types import (BASIC_TYPES, BOOL, BUILTIN_VARIABLES, FLOAT, INT, SWIZZLE_SETS, UINT,
                    UNCARRIED_TEXTURE, VOID, Type, is_builtin, mat, resolve_builtin, vec)


@dataclass(eq=False)
class Symbol:
    name: str
    type: Type
    kind: str                 # uniform, const, global, local, param, in, out, builtin
    decl: object = None       # the Declarator or Param
    const: bool = False       # a reference to it is a constant expression
    writable: bool = True
    value: object = None      # the folded value of an int constant (for array sizes)

    __deepcopy__ = A.plain_deepcopy  # copied with the tree it belongs to (passes/base.py)


@dataclass(eq=False)
class FunctionInfo:
    name: str
    ret: Type
    params: list              # [Type]
    param_quals: list         # ['in' | 'out' | 'inout']
    defs: list = field(default_factory=list)  # FunctionDef nodes (prototype, definition)

    __deepcopy__ = A.plain_deepcopy


def _err(node: A.Node, msg: str) -> FormaError:
    return FormaError(msg, pos=node.pos)


def _fmt(types: list[Type]) -> str:
    return "(" + ", ".join(str(t) for t in types) + ")"


class Checker:
    def __init__(self):
        self.scopes: list[dict[str, Symbol]] = [
            {n: Symbol(n, t, "builtin", writable=n == "gl_FragDepth")
             for n, t in BUILTIN_VARIABLES.items()}, {}]
        self.structs: dict[str, Type] = {}
        self.declared: set = set()  # id() of the StructSpecs declared (resolve_type)
        self.functions: dict[str, list[FunctionInfo]] = {}
        self.current: Optional[FunctionInfo] = None

    # ---- scopes ----------------------------------------------------------------------
    def declare(self, sym: Symbol, node: A.Node):
        scope = self.scopes[-1]
        if sym.name in scope:
            raise _err(node, f"'{sym.name}' is already declared in this scope")
        if len(self.scopes) == 2 and sym.name in self.functions:
            raise _err(node, f"'{sym.name}' is already declared as a function")
        scope[sym.name] = sym

    def lookup(self, name: str) -> Optional[Symbol]:
        for scope in reversed(self.scopes):
            if name in scope:
                return scope[name]
        return None

    # ---- types -----------------------------------------------------------------------
    def resolve_type(self, spec: A.TypeSpec, array: Optional[A.Expr] = None) -> Type:
        # a struct declared in place is declared once, however many declarators it has
        # (struct L { ... } a, b[2];: resolved a declarator at a time)
        if spec.struct is not None and id(spec.struct) not in self.declared:
            self.declare_struct(spec.struct)
            self.declared.add(id(spec.struct))
        if spec.name in self.structs:
            base = self.structs[spec.name]
        elif spec.name in BASIC_TYPES:
            base = Type(spec.name)
        else:
            raise _err(spec, f"unknown type '{spec.name}'")
        size_expr = array if array is not None else spec.array
        if size_expr is not None:
            return Type(base.name, self.array_size(size_expr), base.fields)
        return base

    def array_size(self, e: A.Expr) -> int:
        self.expr(e)
        n = self.fold_int(e)
        if n is None or n <= 0:
            raise _err(e, "an array size must be a positive constant integer expression "
                       "that forma can fold: integer literals and constants under + - * / "
                       "(not a builtin's value)")
        return n

    def fold_int(self, e: A.Expr) -> Optional[int]:
        return fold_int(e)

    def declare_struct(self, spec: A.StructSpec):
        if spec.name in self.structs:
            raise _err(spec, f"struct '{spec.name}' is already declared")
        members = []
        for f in spec.fields:
            for d in f.names:
                if d.unsized or f.type.unsized_array:
                    raise _err(d, f"the field '{d.name}' is an array without a size: a struct's "
                               "arrays are sized (ES 3.00 4.1.8)")
                members.append((d.name, self.resolve_type(f.type, d.array)))
        self.structs[spec.name] = Type(spec.name, None, tuple(members))

    # ---- declarations ----------------------------------------------------------------
    def unit(self, unit: A.Unit) -> "Checker":
        for d in unit.decls:
            if isinstance(d, A.VarDecl):
                self.var_decl(d, top=True)
            elif isinstance(d, A.FunctionDef):
                self.function(d)
        return self

    def var_decl(self, d: A.VarDecl, top: bool = False):
        quals = set(d.quals)
        for decl in d.declarators:
            t = self.resolve_type(d.type, decl.array)
            if decl.unsized or d.type.unsized_array:
                t = self.sized(d, decl, t)
            if t.name == "sampler2D" and not (top and "uniform" in quals and t.array is None):
                raise _err(decl, "a sampler2D is an image input: declare it "
                           f"'uniform sampler2D {decl.name};' at file scope, one image a uniform")
            if decl.init is not None:
                it = self.expr(decl.init)
                if it != t:
                    raise _err(decl.init, f"cannot initialise '{decl.name}' of type {t} with "
                               f"a value of type {it} (GLSL ES has no implicit conversions)")
            elif "const" in quals:
                raise _err(decl, f"const '{decl.name}' needs an initialiser")
            kind = next((q for q in ("uniform", "const", "in", "out") if q in quals),
                        "global" if top else "local")
            const = "const" in quals and decl.init is not None and decl.init.const
            sym = Symbol(decl.name, t, kind, decl, const,
                         writable=kind in ("global", "local", "out"))
            if const and t in (INT, UINT):
                sym.value = self.fold_int(decl.init)
            self.declare(sym, decl)
            decl.sym = sym
        if not d.declarators and d.type.struct is not None:
            self.resolve_type(d.type)
        d.type.unsized_array = False  # each declarator sized (sized())

    def sized(self, d: A.VarDecl, decl: A.Declarator, element: Type) -> Type:
        """`float a[] = float[](...)` or `float[] a = b`: an array declared without a size
        has its initialiser's (ES 3.00 4.1.9), written on the declarator, so every later
        pass and back end sees a sized array (`float a[2]`)."""
        if decl.init is None:
            raise _err(decl, f"the array '{decl.name}' is declared without a size or an "
                       "initialiser to take one from")
        it = self.expr(decl.init)
        if it.array is None or Type(it.name, None, it.fields) != element:
            raise _err(decl.init, f"cannot initialise the array '{decl.name}' of {element} "
                       f"with a value of type {it}")
        decl.array = A.Literal("int", str(it.array), ty=INT, const=True, pos=decl.pos)
        decl.unsized = False
        return it

    def function(self, fn: A.FunctionDef):
        ret = self.resolve_type(fn.ret)
        ptypes, pquals = [], []
        for p in fn.params:
            ptypes.append(self.resolve_type(p.type, p.array))
            pquals.append(next((q for q in ("out", "inout") if q in p.quals), "in"))
            if ptypes[-1].name == "sampler2D":
                sampler_param(p, ptypes[-1], pquals[-1])
        info = self.find_overload(fn, ret, ptypes, pquals)
        info.defs.append(fn)
        fn.info = info
        if fn.body is None:
            return
        if sum(1 for x in info.defs if x.body is not None) > 1:
            raise _err(fn, f"function '{fn.name}{_fmt(ptypes)}' is already defined")
        self.current = info
        self.scopes.append({})
        for p, t, q in zip(fn.params, ptypes, pquals):
            if p.name:
                p.sym = Symbol(p.name, t, "param", p, writable="const" not in p.quals)
                self.declare(p.sym, p)
        self.block_body(fn.body)
        self.scopes.pop()
        self.current = None

    def find_overload(self, fn, ret, ptypes, pquals) -> FunctionInfo:
        if is_builtin(fn.name):  # glslang's word for it named no column, and import crashed
            raise _err(fn, f"'{fn.name}' is a builtin function: GLSL ES 3.00 refuses a "
                       "redefinition or overload of one (§6.1); give yours another name")
        if self.lookup(fn.name) is not None and fn.name not in self.functions:
            raise _err(fn, f"'{fn.name}' is already declared as a variable")
        for info in self.functions.setdefault(fn.name, []):
            if info.params == ptypes:
                if info.ret != ret or info.param_quals != pquals:
                    raise _err(fn, f"'{fn.name}' redeclared with a different return type "
                               "or parameter qualifiers")
                return info
        info = FunctionInfo(fn.name, ret, ptypes, pquals)
        self.functions[fn.name].append(info)
        return info

    # ---- statements ------------------------------------------------------------------
    def block_body(self, b: A.Block):
        for s in b.stmts:
            self.stmt(s)

    def stmt(self, s: A.Stmt):
        method = getattr(self, "stmt_" + type(s).__name__)
        method(s)

    def stmt_Block(self, s: A.Block):
        self.scopes.append({})
        self.block_body(s)
        self.scopes.pop()

    def stmt_DeclStmt(self, s: A.DeclStmt):
        self.var_decl(s.decl)

    def stmt_ExprStmt(self, s: A.ExprStmt):
        self.expr(s.expr)

    def condition(self, e: A.Expr):
        if self.expr(e) != BOOL:
            raise _err(e, f"a condition must be a bool, not {e.ty}")

    def stmt_If(self, s: A.If):
        self.condition(s.cond)
        self.scoped(s.then)
        if s.other is not None:
            self.scoped(s.other)

    def scoped(self, s: A.Stmt):
        self.scopes.append({})
        self.stmt(s)
        self.scopes.pop()

    def stmt_For(self, s: A.For):
        self.scopes.append({})
        if s.init is not None:
            self.stmt(s.init)
        if s.cond is not None:
            self.condition(s.cond)
        if s.step is not None:
            self.expr(s.step)
        self.scoped(s.body)
        self.scopes.pop()

    def stmt_While(self, s: A.While):
        self.condition(s.cond)
        self.scoped(s.body)

    def stmt_DoWhile(self, s: A.DoWhile):
        self.scoped(s.body)
        self.condition(s.cond)

    def stmt_Switch(self, s: A.Switch):
        t = self.expr(s.expr)
        if t not in (INT, UINT):
            raise _err(s.expr, f"switch needs an int or uint, not {t}")
        self.stmt_Block(s.body)

    def stmt_Case(self, s: A.Case):
        if s.value is not None:
            self.expr(s.value)
            if not s.value.const:
                raise _err(s.value, "a case label must be a constant expression")

    def stmt_Return(self, s: A.Return):
        want = self.current.ret
        got = self.expr(s.value) if s.value is not None else VOID
        if got != want:
            raise _err(s, f"'{self.current.name}' returns {want}, but this returns {got}")

    def stmt_Break(self, s):
        pass

    stmt_Continue = stmt_Discard = stmt_Empty = stmt_Break

    # ---- expressions -----------------------------------------------------------------
    def expr(self, e: A.Expr) -> Type:
        method = getattr(self, "expr_" + type(e).__name__)
        e.ty = method(e)
        return e.ty

    def expr_Literal(self, e: A.Literal) -> Type:
        e.const = True
        if e.kind == "int":
            v = self.fold_int(e)
            if v >= 2 ** 32:
                raise _err(e, f"integer literal {e.text} does not fit in 32 bits")
        return {"float": FLOAT, "int": INT, "uint": UINT, "bool": BOOL}[e.kind]

    def expr_Ident(self, e: A.Ident) -> Type:
        sym = self.lookup(e.name)
        if sym is None:
            hint = " (a function needs its arguments)" if e.name in self.functions else ""
            raise _err(e, f"'{e.name}' is not declared{hint}")
        e.sym = sym
        e.const = sym.const
        return sym.type

    def expr_Paren(self, e: A.Paren) -> Type:
        t = self.expr(e.inner)
        e.const = e.inner.const
        return t

    def expr_Comma(self, e: A.Comma) -> Type:
        self.expr(e.left)
        t = self.expr(e.right)
        e.const = e.left.const and e.right.const
        return t

    def expr_Binary(self, e: A.Binary) -> Type:
        lt, rt = self.expr(e.left), self.expr(e.right)
        e.const = e.left.const and e.right.const
        t = binary_type(e.op, lt, rt)
        if t is None:
            raise _err(e, f"operator '{e.op}' cannot take {lt} and {rt}")
        return t

    def expr_Unary(self, e: A.Unary) -> Type:
        t = self.expr(e.operand)
        if e.op in ("++", "--"):
            self.require_lvalue(e.operand)
        e.const = e.operand.const and e.op not in ("++", "--")
        ok = {"!": t == BOOL, "~": t.scalar in ("int", "uint") and not t.is_matrix}.get(
            e.op, t.scalar in ("float", "int", "uint"))
        if not ok:
            raise _err(e, f"operator '{e.op}' cannot take {t}")
        return t

    def expr_Postfix(self, e: A.Postfix) -> Type:
        t = self.expr(e.operand)
        self.require_lvalue(e.operand)
        if t.scalar not in ("float", "int", "uint"):
            raise _err(e, f"operator '{e.op}' cannot take {t}")
        return t

    def expr_Assign(self, e: A.Assign) -> Type:
        lt, rt = self.expr(e.target), self.expr(e.value)
        self.require_lvalue(e.target)
        t = rt if e.op == "=" else binary_type(e.op[:-1], lt, rt)
        if t != lt:
            raise _err(e, f"cannot assign {rt} to {lt} with '{e.op}'")
        return lt

    def expr_Ternary(self, e: A.Ternary) -> Type:
        self.condition(e.cond)
        a, b = self.expr(e.then), self.expr(e.other)
        if a != b:
            raise _err(e, f"the two sides of ?: differ: {a} and {b}")
        if a.name == "sampler2D":  # ES 3.00 4.1.7: an opaque type is no operand but of [] . ()
            raise _err(e, "?: cannot choose between samplers (GLSL ES 3.00 4.1.7: a sampler is "
                          "no operand); choose between the texture() reads instead")
        e.const = e.cond.const and e.then.const and e.other.const
        return a

    def expr_Member(self, e: A.Member) -> Type:
        t = self.expr(e.base)
        e.const = e.base.const
        if t.is_struct:
            for name, ft in t.fields:
                if name == e.name:
                    return ft
            raise _err(e, f"struct {t.name} has no field '{e.name}'")
        if t.is_vector:
            idx = swizzle_indices(e.name)
            if idx is None or len(idx) > 4 or max(idx) >= t.size:
                raise _err(e, f"'.{e.name}' is not a swizzle of {t}")
            return vec(t.scalar, len(idx))
        raise _err(e, f"{t} has no fields ('.{e.name}')")

    def expr_Index(self, e: A.Index) -> Type:
        t, it = self.expr(e.base), self.expr(e.index)
        if it not in (INT, UINT):
            raise _err(e.index, f"an index must be an int or uint, not {it}")
        e.const = e.base.const and e.index.const
        if t.array is not None:
            return t.element
        if t.is_vector:
            return Type(t.scalar)
        if t.is_matrix:
            return vec("float", t.rows)
        raise _err(e, f"{t} cannot be indexed")

    def expr_Method(self, e: A.Method) -> Type:
        t = self.expr(e.base)
        if e.name != "length" or t.array is None:
            raise _err(e, f"{t} has no method '{e.name}()'")
        e.const = True
        return INT

    def expr_Call(self, e: A.Call) -> Type:
        args = [self.expr(a) for a in e.args]
        if e.array_ctor is not None:
            return self.array_constructor(e, args)
        if e.name in BASIC_TYPES or e.name in self.structs:
            e.fn = "ctor"
            e.const = all(a.const for a in e.args)
            return self.constructor(e, args)
        if e.name in self.functions:
            return self.user_call(e, args)
        if self.lookup(e.name) is not None:
            raise _err(e, f"'{e.name}' is a variable, not a function")
        if is_builtin(e.name):
            t = resolve_builtin(e.name, args)
            if t is None:
                raise _err(e, f"no overload of '{e.name}' takes {_fmt(args)}")
            e.fn = "builtin"
            e.const = all(a.const for a in e.args) and e.name not in ("dFdx", "dFdy", "fwidth")
            return t
        if e.name in UNCARRIED_TEXTURE:
            raise _err(e, f"{e.name}() is a GLSL ES 3.00 texture lookup forma does not carry: "
                          "a plate's image input has texture, textureLod, texelFetch and "
                          "textureSize")
        raise _err(e, f"no function named '{e.name}' is declared")

    def user_call(self, e: A.Call, args: list[Type]) -> Type:
        for info in self.functions[e.name]:
            if info.params == args:
                for a, q in zip(e.args, info.param_quals):
                    if q != "in":
                        self.require_lvalue(a, f"an {q} argument")
                    if a.ty.name == "sampler2D":
                        sampler_argument(a)
                e.fn = info
                return info.ret
        raise _err(e, f"no overload of '{e.name}' takes {_fmt(args)}")

    def array_constructor(self, e: A.Call, args: list[Type]) -> Type:
        elem = self.resolve_type(A.TypeSpec(e.array_ctor.name))
        n = self.array_size(e.array_ctor.array) if e.array_ctor.array is not None else len(args)
        if n != len(args) or any(a != elem for a in args):
            raise _err(e, f"an array constructor {elem}[{n}] needs {n} values of type {elem}")
        e.fn = "ctor"
        e.const = all(a.const for a in e.args)
        return Type(elem.name, n, elem.fields)

    def constructor(self, e: A.Call, args: list[Type]) -> Type:
        if e.name in self.structs:
            t = self.structs[e.name]
            if [ft for _, ft in t.fields] != args:
                raise _err(e, f"constructor {t.name} needs {_fmt([ft for _, ft in t.fields])}, "
                           f"given {_fmt(args)}")
            return t
        t = Type(e.name)
        problem = constructor_problem(t, args)
        if problem:
            raise _err(e, f"constructor {t} given {_fmt(args)}: {problem}")
        return t

    def require_lvalue(self, e: A.Expr, what: str = "an assignment"):
        if isinstance(e, A.Paren):
            return self.require_lvalue(e.inner, what)
        if isinstance(e, A.Ident):
            if not e.sym.writable:
                raise _err(e, f"'{e.name}' ({e.sym.kind}) cannot be the target of {what}")
            return
        if isinstance(e, A.Member):
            if e.base.ty.is_vector:
                idx = swizzle_indices(e.name)
                if len(set(idx)) != len(idx):
                    raise _err(e, f"swizzle '.{e.name}' repeats a component and cannot be written")
            return self.require_lvalue(e.base, what)
        if isinstance(e, A.Index):
            return self.require_lvalue(e.base, what)
        raise _err(e, f"this expression cannot be the target of {what}")


def sampler_param(p: A.Param, t: Type, qual: str):
    """A sampler2D parameter is carried as GLSL ES 3.00 has it, an `in` one (§6.1.1: an
    opaque type is no out or inout); each function taking one is specialised per image
    it is passed (passes/samplers.py), which an array of samplers could not be."""
    if qual != "in":
        raise _err(p, f"a sampler2D parameter cannot be {qual} (GLSL ES 3.00 passes an "
                   "opaque type in only)")
    if t.array is not None:
        raise _err(p, "an array of sampler2D parameters is not carried: pass each image "
                   "as its own sampler2D parameter")


def sampler_argument(a: A.Expr):
    """A sampler2D argument names an image uniform or a sampler2D parameter: the value a
    port specialises the callee on."""
    e = a
    while isinstance(e, A.Paren):
        e = e.inner
    if not (isinstance(e, A.Ident) and e.sym.kind in ("uniform", "param")):
        raise _err(a, "a sampler2D argument must name an image uniform or a sampler2D "
                   "parameter")


def int_literal_value(text: str) -> int:
    """The value of an int or uint literal: decimal, 0x hex, or 0-prefixed octal."""
    digits = text.rstrip("uU")
    if digits[:2] in ("0x", "0X"):
        return int(digits, 16)
    return int(digits, 8) if len(digits) > 1 and digits[0] == "0" else int(digits)


def swizzle_indices(name: str) -> Optional[list[int]]:
    for s in SWIZZLE_SETS:
        if all(c in s for c in name):
            return [s.index(c) for c in name]
    return None


def fold_int(e: A.Expr) -> Optional[int]:
    """The value of a constant integer expression (an array size), or None."""
    if isinstance(e, A.Literal) and e.kind in ("int", "uint"):
        return int_literal_value(e.text)
    if isinstance(e, A.Ident) and e.sym is not None:
        return e.sym.value
    if isinstance(e, A.Paren):
        return fold_int(e.inner)
    if isinstance(e, A.Binary) and e.op in ("+", "-", "*", "/"):
        a, b = fold_int(e.left), fold_int(e.right)
        if a is None or b is None or (e.op == "/" and b == 0):
            return None
        return {"+": a + b, "-": a - b, "*": a * b, "/": int(a / b) if b else None}[e.op]
    return None


def constructor_problem(t: Type, args: list[Type]) -> Optional[str]:
    if not args:
        return "no arguments"
    if any(a.basic is None or a.scalar == "void" for a in args):
        return "only scalars, vectors and matrices build a basic type"
    if t.is_scalar:
        return None if len(args) == 1 else "a scalar takes one argument"
    if len(args) == 1 and (args[0].is_scalar or (t.is_matrix and args[0].is_matrix)):
        return None
    if t.is_matrix and any(a.is_matrix for a in args):
        return "a matrix built from a matrix takes nothing else"
    total = sum(a.size for a in args)
    # enough components, and none past the last argument used (ES 3.00 5.4.2): the last
    # one may be used in part, mat2(vec3(1.0), vec2(0.5)) as glslang takes it
    if total < t.size or total - args[-1].size >= t.size:
        return f"{total} components for {t.size}"
    return None


def binary_type(op: str, l: Type, r: Type) -> Optional[Type]:
    """The result type of `l op r` in GLSL ES 3.00, or None if the operands cannot mix."""
    if l.basic is None or r.basic is None:
        return BOOL if op in ("==", "!=") and l == r else None
    if op in ("&&", "||", "^^"):
        return BOOL if l == r == BOOL else None
    if op in ("==", "!="):
        return BOOL if l == r else None
    if op in ("<", ">", "<=", ">="):
        return BOOL if l == r and l.is_scalar and l.scalar != "bool" else None
    if op in ("<<", ">>"):
        ints = l.scalar in ("int", "uint") and r.scalar in ("int", "uint")
        shape = r.is_scalar or (l.is_vector and r.size == l.size)
        return l if ints and shape and not l.is_matrix and not r.is_matrix else None
    if l.scalar != r.scalar or l.scalar == "bool":
        return None
    if op in ("%", "&", "|", "^") and l.scalar not in ("int", "uint"):
        return None
    if op == "*" and (l.is_matrix or r.is_matrix) and not (l.is_scalar or r.is_scalar):
        return _matrix_product(l, r)
    if l == r:
        return l
    if l.is_scalar:
        return r
    if r.is_scalar:
        return l
    return None


def _matrix_product(l: Type, r: Type) -> Optional[Type]:
    if l.is_matrix and r.is_matrix:
        return mat(r.cols, l.rows) if l.cols == r.rows else None
    if l.is_matrix:  # M * v: v has one component per column
        return vec("float", l.rows) if r.size == l.cols else None
    return vec("float", r.cols) if l.size == r.rows else None  # v * M


def check(unit: A.Unit) -> Checker:
    checker = Checker().unit(unit)
    from . import unsequenced  # a check on the typed tree (it reads the checker's symbols)
    unsequenced.check(unit)
    return checker
