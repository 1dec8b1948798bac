"""WGSL's own lowering: what GLSL ES 3.00 says that WGSL says otherwise.

Each pass does one thing, on the port's copy of the tree, and the result is still a
tree the writer prints (transpile/backends/wgsl/writer.py):
- builtins: renamed (inversesqrt -> inverseSqrt, atan(y, x) -> atan2), GLSL's scalar
  bounds splatted (clamp(v, 0.0, 1.0) -> clamp(v, vec3(0.0), vec3(1.0))), mod floored
  through a forma_mod_<type> helper, lessThan & co. as operators, bit casts as bitcast;
- equality of whole vectors: GLSL's `==` is one bool, WGSL's a vector of them: all();
- ternaries: `select(b, a, c)` where both sides are cheap and pure (select evaluates
  both), else an if/else into a temporary: one whose sides call functions or build a
  matrix where it is evaluated, at any depth, in order (`Branches`, run as WGSL's
  passes/sequence.py, before the others), one whose sides are only large before the
  statement;
- constructors: each argument converted to the constructor's scalar type, since WGSL
  converts nothing implicitly (vec2(i, 1.0) -> vec2<f32>(f32(i), 1.0)); float(v) is
  v.x;
- shifts: the amount is a u32 in WGSL;
- switch: cases that share a body become one clause with several selectors; one that
  falls through into another's statements ends with a copy of them; a default is added
  if missing;
- statements WGSL has only as statements (an assignment, ++) are refused inside an
  expression, as is the comma operator.
"""
from __future__ import annotations

from ... import ast as A
from ...passes import sequence, steps
from ...passes.base import (Rewriter, all_of, copy_expr, decl_stmt, falls_off, ident,
                            is_simple, note, refuse, root_symbol, written)
from ...encode import fmt_float
from ...typecheck import FunctionInfo, int_literal_value
from ...types import BOOL, INT, OUT_PARAMS, Type, vec
from . import consts, evaluator, table

T = table.NAME


def wgsl_type(ty: Type) -> str:
    if ty.array is not None:
        return f"array<{wgsl_type(Type(ty.name, None, ty.fields))}, {ty.array}>"
    return table.TYPES.get(ty.name) or ty.name


class Builtins(Rewriter):
    target = T

    def __init__(self, namer, images: dict | None = None):
        super().__init__(namer)
        self.helpers: dict[str, str] = {}   # helper name -> text
        self.images = images or {}          # image input -> (texture, sampler) names

    def rewrite(self, e):
        if isinstance(e, A.Call) and e.fn == "builtin":
            return self.builtin(e)
        if isinstance(e, A.Binary) and e.op in ("==", "!=") and e.left.ty.is_vector:
            inner = A.Binary(e.op, e.left, e.right, ty=vec("bool", e.left.ty.size), pos=e.pos)
            return A.Call("all" if e.op == "==" else "any", [inner], ty=BOOL, fn="builtin", pos=e.pos)
        if isinstance(e, A.Binary) and e.op in ("==", "!=") and e.left.ty.is_matrix \
                and e.left.ty.array is None:
            return self.matrix_equal(e)
        if isinstance(e, A.Binary) and e.op in ("==", "!=") and (
                e.left.ty.is_struct or e.left.ty.array is not None):
            return self.whole_equal(e)
        if isinstance(e, A.Call) and isinstance(e.fn, FunctionInfo):
            e.args = [self.through_var(a, q) if q != "in" and isinstance(a, (A.Member, A.Index))
                      else a for a, q in zip(e.args, e.fn.param_quals)]
        return e

    def through_var(self, arg: A.Expr, qual: str) -> A.Ident:
        """A member or element bound to an out/inout parameter: WGSL points only at whole
        variables without unrestricted_pointer_parameters (naga panicked on `&a[1]`),
        so a variable the call writes, copied back after the statement."""
        if not (self.can_hoist() and self.post_ok):
            raise refuse(arg, f"a member or element passed to an {qual} parameter inside a "
                         "condition (it is copied back after the statement)", T)
        if root_symbol(arg) is None:
            raise refuse(arg, f"an expression passed to an {qual} parameter", T)
        name = self.namer.fresh("p")
        self.pre.append(decl_stmt(name, arg.ty, copy_expr(arg) if qual == "inout" else None,
                                  arg.pos, self.namer))
        self.post.append(A.ExprStmt(A.Assign("=", copy_expr(arg), ident(name, arg.ty, arg.pos,
                                                                         self.namer), ty=arg.ty)))
        return ident(name, arg.ty, arg.pos, self.namer)

    def image(self, e: A.Call) -> A.Expr:
        """An image read through its texture and sampler (table.IMAGE_READS)."""
        tex_name, smp_name = self.images[e.args[0].name]
        tex = A.Ident(tex_name, ty=e.args[0].ty, pos=e.args[0].pos)
        read = table.IMAGE_READS[e.name]
        if e.name in ("texture", "textureLod"):
            smp = A.Ident(smp_name, ty=e.args[0].ty, pos=e.args[0].pos)
            lod = e.args[2] if e.name == "textureLod" else A.Literal("float", "0.0", ty=Type("float"))
            return A.Call(read, [tex, smp, e.args[1], lod], ty=e.ty, fn="builtin", pos=e.pos)
        if e.name == "texelFetch":
            return A.Call(read, [tex, e.args[1], e.args[2]], ty=e.ty, fn="builtin", pos=e.pos)
        size = A.Call(read, [tex, e.args[1]], ty=vec("uint", 2), fn="builtin", pos=e.pos)
        return A.Call("ivec2", [size], ty=e.ty, fn="ctor", pos=e.pos)

    def matrix_equal(self, e: A.Binary) -> A.Expr:
        """GLSL's == of matrices is every component's; WGSL has none: all() of each
        column's, the operands once."""
        a, b = self.once(e.left), self.once(e.right)
        col = vec("float", e.left.ty.rows)
        parts = []
        for c in range(e.left.ty.cols):
            at = [A.Index(copy_expr(x), A.Literal("int", str(c), ty=INT, const=True), ty=col)
                  for x in (a, b)]
            parts.append(A.Call("all", [A.Binary("==", *at, ty=vec("bool", col.size))],
                                ty=BOOL, fn="builtin"))
        return all_of(parts, e.op == "!=", e.pos)

    def whole_equal(self, e: A.Binary) -> A.Expr:
        """GLSL's == of structs and arrays is every member's or element's (ES 3.00 5.7);
        WGSL has neither: each compared as its own type is, the operands once."""
        a, b = self.once(e.left), self.once(e.right)
        t = e.left.ty
        if t.array is not None:
            parts_of = [(lambda x, k=k: A.Index(copy_expr(x), A.Literal("int", str(k), ty=INT,
                                                                        const=True), ty=t.element))
                        for k in range(t.array)]
        else:
            parts_of = [(lambda x, n=n, ft=ft: A.Member(copy_expr(x), n, ty=ft)) for n, ft in t.fields]
        parts = [self.rewrite(A.Binary("==", part(a), part(b), ty=BOOL, pos=e.pos)) for part in parts_of]
        return all_of(parts, e.op == "!=", e.pos)

    def builtin(self, e: A.Call) -> A.Expr:
        name, args = e.name, e.args
        if name in table.IMAGE_READS and args and isinstance(args[0], A.Ident) \
                and args[0].name in self.images:
            return self.image(e)
        if name in table.REFUSED:
            raise refuse(e, table.REFUSED[name], T)
        if name in table.COMPARE:
            return A.Binary(table.COMPARE[name], args[0], args[1], ty=e.ty, pos=e.pos)
        if name == "not":
            return A.Unary("!", args[0], ty=e.ty, pos=e.pos)
        if name == "dFdy":  # WGSL's framebuffer y runs down, GL's window y up (W 3.3)
            inner = A.Call(table.DERIVATIVE_Y, args, ty=e.ty, fn="builtin", pos=e.pos)
            return A.Paren(A.Unary("-", inner, ty=e.ty, pos=e.pos), ty=e.ty, pos=e.pos)
        if name == "mix" and args[2].ty.scalar == "bool":  # GLSL's mix by a bool picks y
            return A.Call("select", args, ty=e.ty, fn="builtin", pos=e.pos)
        if name in table.BITCASTS:
            scalar = table.BITCASTS[name]
            target = scalar if e.ty.is_scalar else f"vec{e.ty.size}<{scalar}>"
            return A.Call(f"bitcast<{target}>", args, ty=e.ty, fn="builtin", pos=e.pos)
        for i in table.SPLAT.get(name, ()):
            if i < len(args) and e.ty.is_vector and args[i].ty.is_scalar:
                args[i] = A.Call(e.ty.name, [args[i]], ty=e.ty, fn="ctor", pos=args[i].pos)
        if name in table.SCALAR_FORMS and args[0].ty.is_scalar:
            e.name, e.fn = f"forma_{name}_f32", "helper"
            self.helpers[e.name] = table.SCALAR_FORMS[name]
            return e
        if name in table.HELPED:
            # a helper is named for its argument's type; isnan's result is a bool
            ty = wgsl_type(e.args[0].ty if name in table.CLASSIFY else e.ty)
            helper = f"forma_{name}_{table.mangle(ty)}"
            self.helpers[helper] = table.helper(name, ty)
            e.name, e.fn = helper, "helper"
            if name == "modf":  # its whole part goes out through a pointer, to a
                # function's variable (passes/sequence.py copied anything else)
                args[1] = A.Unary("&", args[1], ty=args[1].ty, pos=args[1].pos)
            return e
        if (name, len(args)) in table.RENAMED_BY_ARITY:
            e.name = table.RENAMED_BY_ARITY[(name, len(args))]
        elif name in table.RENAMED:
            e.name = table.RENAMED[name]
        elif name not in table.SAME:
            raise refuse(e, f"the GLSL builtin {name}()", T)
        return e


def pure(e: A.Expr) -> bool:
    """No user function is called and nothing is written: evaluating it twice, or when
    GLSL would not have, changes nothing but time."""
    for n in e.walk():
        if isinstance(n, A.Call) and not isinstance(n.fn, str):
            return False
        if isinstance(n, (A.Assign, A.Postfix)) or (isinstance(n, A.Unary) and n.op in ("++", "--", "&")):
            return False  # & is an out argument of a builtin's helper (modf)
        if isinstance(n, A.Call) and n.fn == "builtin" and n.name in OUT_PARAMS:
            return False  # modf before the builtins are lowered
    return True


def reads_variables(*es) -> bool:
    """Reads a variable something could write: anything but a literal, const or uniform."""
    return any(isinstance(n, A.Ident) and getattr(n.sym, "kind", None) not in ("const", "uniform")
               for e in es for n in e.walk())


def cheap(e: A.Expr) -> bool:
    """Pure and small enough that select() computing both sides costs nothing to speak of."""
    return pure(e) and sum(1 for _ in e.walk()) <= 12


def selectable(ty: Type) -> bool:
    return (ty.is_scalar or ty.is_vector) and ty.array is None


def branches(e: A.Ternary) -> bool:
    """A ?: that must be an if/else: select() takes scalars and vectors only, and
    computes both sides, which a side that calls a function or writes must not."""
    return not (selectable(e.ty) and pure(e.then) and pure(e.other))


def condition_first(e: A.Ternary) -> bool:
    """A ?: that select() carries once its condition is in a temporary: select()
    evaluates its sides before its condition, which may call what writes them."""
    return not branches(e) and not pure(e.cond) and reads_variables(e.then, e.other)


class Branches(sequence.Sequence):
    """passes/sequence.py for WGSL, also for a ?: that must be an if (`branches`) or
    have its condition first (`condition_first`): there, inside another ?:, && / ||
    or a loop's test, at any depth, each becomes statements where it is evaluated (an
    if's branch, the loop's body), so a side runs only when GLSL runs it, and whatever
    the statement evaluates before it goes into a temporary first: source order, where
    the Ternaries pass below, hoisting to the statement's start, could only refuse."""

    def effect(self, n) -> bool:
        return super().effect(n) or (isinstance(n, A.Ternary) and (
            branches(n) or condition_first(n)))

    def branched(self, e: A.Ternary) -> bool:
        return branches(e) or super().branched(e)

    def ternary(self, e: A.Ternary, into: str | None = None):
        if self.branched(e) or not condition_first(e):
            return super().ternary(e, into)
        cond = self.lin(e.cond)
        name = self.namer.fresh("c")
        self.pre.append(decl_stmt(name, BOOL, cond, e.pos, self.namer))
        e.cond = ident(name, BOOL, e.pos, self.namer)
        return e

    def expr(self, e):
        if not self.hoistable and self.effectful(e):
            base = super().effect
            found = [n for n in e.walk() if self.effect(n)]
            if not any(base(n) for n in found):
                # a file-scope initialiser is constant in GLSL ES (no calls): what must
                # be an if there is a ?: of a type select() does not take
                raise refuse(found[0], "a ?: of a struct, matrix or array in a file-scope "
                             "initialiser (WGSL's select() takes scalars and vectors, and no "
                             "if can stand before a file-scope initialiser)", T)
        return super().expr(e)


class Ternaries(Rewriter):
    """c ? a : b -> select(b, a, c), or, where a side is large, an if/else before the
    statement."""
    target = T

    def stmt(self, s) -> list:
        return sequence.lead_comments(s, super().stmt(s))

    def rewrite(self, e):
        if not isinstance(e, A.Ternary):
            return e
        # Branches made each ?: that must be an if one, and put a condition that calls
        # first: what is left is pure, of scalars or vectors
        if selectable(e.ty) and pure(e.then) and pure(e.other) and (
                (cheap(e.then) and cheap(e.other)) or not self.can_hoist()):
            e.select = True  # not cheap, inside ?: or && / ||: both computed, the same value
            return e
        if not self.can_hoist():
            return e  # what Branches missed: the validation stage's internal error
        name = self.namer.fresh("t")
        self.pre.append(decl_stmt(name, e.ty, None, e.pos, self.namer))
        then = A.ExprStmt(A.Assign("=", ident(name, e.ty, e.pos, self.namer), e.then, ty=e.ty), pos=e.pos)
        other = A.ExprStmt(A.Assign("=", ident(name, e.ty, e.pos, self.namer), e.other, ty=e.ty), pos=e.pos)
        self.pre.append(A.If(e.cond, A.Block([then], pos=e.pos), A.Block([other], pos=e.pos),
                             pos=e.pos))
        return ident(name, e.ty, e.pos, self.namer)


class Conversions(Rewriter):
    """Constructor arguments in the constructor's scalar type; shift amounts in u32."""
    target = T

    def rewrite(self, e):
        if isinstance(e, A.Unary) and e.op == "-" and e.ty is not None and e.ty.is_matrix:
            return self.matrix_op(e)
        if isinstance(e, A.Unary) and e.op == "-" and e.ty is not None and e.ty.scalar == "uint":
            # GLSL's -u wraps (0u - u); WGSL has no negation of a u32 (W 8.7)
            zero = A.Literal("uint", "0u", ty=Type("uint"), const=True, pos=e.pos)
            return A.Binary("-", zero, e.operand, ty=e.ty, pos=e.pos)
        if isinstance(e, A.Binary) and e.ty is not None and e.ty.is_matrix and (
                e.op == "/" or (e.op in ("+", "-") and not (e.left.ty.is_matrix and e.right.ty.is_matrix))):
            return self.matrix_op(e)
        if isinstance(e, A.Assign) and e.target.ty.is_matrix and (
                e.op == "/=" or (e.op in ("+=", "-=") and not e.value.ty.is_matrix)):
            if not is_simple(e.target):
                raise refuse(e, f"'{e.op}' on a matrix that is not a variable", T)
            whole = A.Binary(e.op[0], copy_expr(e.target), e.value, ty=e.ty, pos=e.pos)
            return A.Assign("=", e.target, self.matrix_op(whole), ty=e.ty, pos=e.pos)
        if isinstance(e, A.Call) and e.fn == "ctor" and e.array_ctor is None and e.ty.basic:
            return self.construct(e)
        if isinstance(e, A.Binary) and e.op in ("<<", ">>"):
            e.right = self.amount(e.right, e.left.ty)
        if isinstance(e, A.Assign) and e.op in ("<<=", ">>="):
            e.value = self.amount(e.value, e.target.ty)
        if isinstance(e, (A.Binary, A.Assign)) and e.op.rstrip("=") in ("&", "|", "^") \
                and e.op not in ("==",):
            left = e.left if isinstance(e, A.Binary) else e.target
            right = e.right if isinstance(e, A.Binary) else e.value
            if left.ty.is_vector and right.ty.is_scalar:  # W 8.9: bitwise operands match
                splat = A.Call(left.ty.name, [right], ty=left.ty, fn="ctor", pos=right.pos)
                if isinstance(e, A.Binary):
                    e.right = splat
                else:
                    e.value = splat
            elif isinstance(e, A.Binary) and left.ty.is_scalar and right.ty.is_vector:
                e.left = A.Call(right.ty.name, [left], ty=right.ty, fn="ctor", pos=left.pos)
        return e

    def used(self, args: list, size: int) -> list:
        """A vector constructor's arguments, the last cut to the components it gives:
        GLSL drops what the last argument has beyond the vector's size (vec3(v4),
        vec3(v2, v2)), WGSL takes exactly the components it needs."""
        given = sum(a.ty.size if a.ty.is_vector else 1 for a in args)
        last = args[-1]
        if len(args) == 1 and last.ty.is_scalar or given <= size:
            return args
        keep = last.ty.size - (given - size)
        ty = Type(last.ty.scalar) if keep == 1 else vec(last.ty.scalar, keep)
        return args[:-1] + [A.Member(last, "xyzw"[:keep], ty=ty, pos=last.pos)]

    def components(self, a: A.Expr) -> list:
        if a.ty.is_scalar:
            return [a]
        a = self.once(a)
        return [A.Member(copy_expr(a), "xyzw"[k], ty=Type(a.ty.scalar), pos=a.pos)
                for k in range(a.ty.size)]

    def resized(self, e: A.Call) -> A.Call:
        """mat3(m2), mat2(m4): the other matrix's corner, the identity beyond it (WGSL
        has no resizing constructor)."""
        m = self.once(e.args[0])
        cols, rows = e.ty.basic[2], e.ty.basic[1]
        src_cols, src_rows = m.ty.basic[2], m.ty.basic[1]
        values = []
        for c in range(cols):
            for r in range(rows):
                if c < src_cols and r < src_rows:
                    col = A.Index(copy_expr(m), A.Literal("int", str(c), ty=INT, const=True),
                                  ty=vec("float", src_rows))
                    values.append(A.Member(col, "xyzw"[r], ty=Type("float"), pos=e.pos))
                else:
                    values.append(A.Literal("float", "1.0" if r == c else "0.0", ty=Type("float"),
                                            const=True, pos=e.pos))
        e.args = values
        return e

    def matrix_op(self, e: A.Expr) -> A.Expr:
        """-m, m + s, s - m, m / s, s / m, m / n: component-wise, which WGSL writes for
        none of these (W 8.7 has m * s, m + n, m - n): column by column."""
        t = e.ty
        cols, rows = t.basic[2], t.basic[1]
        col = vec("float", rows)

        def column(x, c):
            if x.ty.is_matrix:
                return A.Index(copy_expr(x), A.Literal("int", str(c), ty=INT, const=True), ty=col)
            return copy_expr(x)
        if isinstance(e, A.Unary):
            m = self.once(e.operand)
            parts = [A.Unary("-", column(m, c), ty=col) for c in range(cols)]
        else:
            a, b = self.once(e.left), self.once(e.right)
            parts = [A.Binary(e.op, column(a, c), column(b, c), ty=col) for c in range(cols)]
        return A.Call(t.name, parts, ty=t, fn="ctor", pos=e.pos)

    def diagonal(self, e: A.Call) -> A.Call:
        """mat3(s): s down the diagonal, written out (WGSL has no such constructor)."""
        s = convert(self.once(e.args[0]), "float")
        cols, rows = e.ty.basic[2], e.ty.basic[1]
        zero = A.Literal("float", "0.0", ty=Type("float"), const=True, pos=e.pos)
        e.args = [copy_expr(s) if c == r else copy_expr(zero) for c in range(cols) for r in range(rows)]
        return e

    def amount(self, e: A.Expr, shifted: Type) -> A.Expr:
        """A shift amount is u32, or vecN<u32> of the shifted vector's width (W 8.9)."""
        if shifted.is_vector and e.ty.is_scalar:  # GLSL shifts a vector by a scalar
            e = A.Call(vec("uint", shifted.size).name, [e], ty=vec("uint", shifted.size),
                       fn="ctor", pos=e.pos)
            return e
        if e.ty.scalar == "uint" or (isinstance(e, A.Literal) and e.kind == "int"):
            return e  # an abstract int literal converts itself
        ty = vec("uint", e.ty.size) if e.ty.is_vector else Type("uint")
        return A.Call(ty.name, [e], ty=ty, fn="ctor", pos=e.pos)

    def construct(self, e: A.Call) -> A.Expr:
        t = e.ty
        if t.is_matrix:
            if len(e.args) == 1 and e.args[0].ty.is_scalar:
                return self.diagonal(e)
            if len(e.args) == 1 and e.args[0].ty.is_matrix:
                return e if e.args[0].ty == t else self.resized(e)
            cols, rows = t.basic[2], t.basic[1]
            if len(e.args) == cols and all(a.ty == vec("float", rows) for a in e.args):
                return e
            # scalars and vectors in any mix: WGSL takes scalars or columns only, so every
            # argument's components, in order (GLSL consumes them column by column)
            e.args = [convert(c, "float") for a in e.args for c in self.components(a)]
            if len(e.args) < cols * rows:
                raise refuse(e, f"this {t.name} constructor (from {len(e.args)} values)", T)
            e.args = e.args[:cols * rows]
            return e
        if any(a.ty.is_matrix for a in e.args):
            raise refuse(e, f"{t.name}() of a matrix", T)
        if t.is_scalar and e.args[0].ty.is_vector:  # float(v): its first component
            first = A.Member(e.args[0], "x", ty=Type(e.args[0].ty.scalar), pos=e.pos)
            return convert(first, t.scalar)
        if t.is_vector:
            e.args = self.used(e.args, t.size)
        if len(e.args) == 1 and (e.args[0].ty.is_scalar == t.is_scalar or t.is_scalar):
            return e  # a conversion WGSL writes the same way: f32(i), vec2<f32>(iv)
        e.args = [convert(a, t.scalar) for a in e.args]
        return e


def convert(e: A.Expr, scalar: str) -> A.Expr:
    if e.ty.scalar == scalar or e.ty.is_matrix:
        return e
    if isinstance(e, A.Literal) and e.kind in ("int", "float") and scalar in ("float", "int"):
        if e.kind == "int" and scalar == "float":
            # by its value: 0x1a is 26.0, 010 is 8.0, and an int's 0xFFFFFFFF its bits, -1.0
            value = consts.wrap(int_literal_value(e.text), e.ty.scalar)
            return A.Literal("float", fmt_float(float(value)), ty=Type("float"), const=True,
                             pos=e.pos)
    ty = Type(scalar) if e.ty.is_scalar else vec(scalar, e.ty.size)
    return A.Call(ty.name, [e], ty=ty, fn="ctor", pos=e.pos)


def literals_and_names(decls: list) -> None:
    """What WGSL spells otherwise or not at all: a float literal past f32's range (GLSL
    gives an infinity), and an integer division by a constant zero."""
    for d in decls:
        for n in d.walk():
            if isinstance(n, A.Literal) and n.kind == "float":
                if abs(float(n.text.rstrip("fF"))) > 3.4028234663852886e38:
                    raise refuse(n, f"the float literal {n.text}, past f32's range", T)
            if isinstance(n, A.Binary) and n.op in ("/", "%") and n.ty.scalar in ("int", "uint") \
                    and isinstance(n.right, A.Literal) and int_literal_value(n.right.text) == 0:
                raise refuse(n, table.CONST_UNDEFINED["zero"], T)


def statements_only(decls: list) -> None:
    """WGSL has assignment and ++ as statements only (a for's update included), and no
    comma operator: refuse them anywhere else. `++i;` becomes `i++;`."""
    allowed = set()
    for d in decls:
        for n in d.walk():
            if isinstance(n, A.ExprStmt):
                n.expr = as_postfix(n.expr)
                allowed.add(id(n.expr))
            elif isinstance(n, A.For) and n.step is not None:
                n.step = as_postfix(n.step)
                allowed.add(id(n.step))
    for d in decls:
        for n in d.walk():
            if isinstance(n, (A.Assign, A.Postfix)) or (isinstance(n, A.Unary) and n.op in ("++", "--")):
                if id(n) not in allowed:
                    op = getattr(n, "op", "=")
                    raise refuse(n, f"'{op}' inside an expression (WGSL has it as a statement "
                                 "only)", T)
            elif isinstance(n, A.Comma):
                raise refuse(n, "the comma operator", T)


def as_postfix(e: A.Expr) -> A.Expr:
    """`++i;` as `i++;` (a float's or vector's step is already `+= 1`: passes/steps)."""
    if isinstance(e, A.Unary) and e.op in ("++", "--"):
        return A.Postfix(e.op, e.operand, ty=e.ty, pos=e.pos)
    return e


def phony_calls(decls: list) -> None:
    """`clamp(x, 0.0, 1.0);`, `vec3(uv, 1.0);`, `k;`: a value dropped. GLSL allows it;
    WGSL's builtins and constructors are @must_use (W 17) and an expression is no
    statement, so the value goes to the phony `_ = ...;` (W 9.2.1). An assignment, a
    step and a call of the plate's own function stay statements."""
    for d in decls:
        for n in d.walk():
            if not isinstance(n, A.ExprStmt) or n.expr.ty is None or n.expr.ty.name == "void":
                continue
            e = n.expr
            if isinstance(e, (A.Assign, A.Postfix)) or (isinstance(e, A.Unary) and e.op in ("++", "--")) \
                    or (isinstance(e, A.Call) and e.fn not in ("builtin", "ctor")):
                continue
            n.expr = A.Assign("=", A.Ident("_", ty=e.ty, pos=e.pos), e, ty=e.ty, pos=e.pos)


def ends_returned(decls: list) -> None:
    """A function of a value whose end GLSL can reach without a return (its value is
    then undefined, ES 3.00 6.1) returns its type's zero there: WGSL refuses a function
    whose end is reachable (W 11.2; naga: "Returning None where Some is expected")."""
    for d in decls:
        if isinstance(d, A.FunctionDef) and d.body is not None and d.ret.name != "void" \
                and falls_off(d.body.stmts):
            t = d.info.ret  # T(): WGSL's zero value of any constructible type (W 8.6)
            zero = A.Call(t.name, [], ty=t, fn="ctor", pos=d.pos, array_ctor=None if t.array is None
                          else A.TypeSpec(t.name, array=A.Literal("int", str(t.array), ty=INT,
                                                                  const=True)))
            end = A.Return(zero, pos=d.pos)
            end.comments = [note("GLSL's value here is undefined; WGSL needs one: zero")]
            d.body.stmts.append(end)


def switches(decls: list) -> None:
    """Group a switch's labels into WGSL clauses: [(selectors, statements)] on the
    Switch node as `clauses`; refuse a fallthrough into another case's statements."""
    for d in decls:
        for n in d.walk():
            if isinstance(n, A.Switch):
                n.clauses = clauses(n)


def clauses(s: A.Switch) -> list:
    out, labels, body = [], [], None
    for x in s.body.stmts:
        if isinstance(x, A.Case):
            if body is not None:  # a label after statements: the clause before ends here
                out.append((labels, body))
                labels, body = [], None
            labels.append(x)
        else:
            body = (body or []) + [x]
    if labels:
        out.append((labels, body or []))
    fall_through(out)
    for labels_, stmts in out:
        if stmts and isinstance(stmts[-1], A.Break):
            stmts.pop()  # a WGSL clause ends by itself (a break inside a block stays: legal)
    if not any(c.value is None for labels_, _ in out for c in labels_):
        out.append(([A.Case(None, pos=s.pos)], []))
    return out


def fall_through(out: list) -> None:
    """A clause that falls through runs the next one's statements (WGSL's clauses never
    fall through, W 9.4.3): a copy of them ends it, the last clause first so a chain
    carries. Refused where the next reads a name the one before declares (GLSL's switch
    is one scope; WGSL's clauses are one each)."""
    for i in range(len(out) - 2, -1, -1):
        labels, body = out[i]
        if ends(body):
            continue
        after = out[i + 1][1]
        declared = top_names(body) - top_names(after)
        for st in after:
            for n in st.walk():
                if isinstance(n, A.Ident) and n.name in declared:
                    raise refuse(n, "a switch case that falls through into the next, which "
                                 "reads a name the first declares", T)
        body.extend(copy_expr(st) for st in after)


def top_names(stmts: list) -> set:
    return {x.name for st in stmts if isinstance(st, A.DeclStmt) for x in st.decl.declarators}


def ends(stmts: list) -> bool:
    """The statements end the case: their last breaks, returns, continues or discards
    (looking into a block written around the case's statements)."""
    if not stmts:
        return False
    last = stmts[-1]
    if isinstance(last, A.Block):
        return ends(last.stmts)
    return isinstance(last, (A.Break, A.Return, A.Continue, A.Discard))


def written_params(fn: A.FunctionDef) -> set:
    """The `in` parameters the body writes (WGSL's parameters are values, not variables)."""
    params = {id(p.sym) for p in fn.params if p.sym is not None and not (
        "out" in p.quals or "inout" in p.quals)}
    return written(fn.body) & params


def out_arguments(decls: list) -> None:
    """Refuse an out argument that WGSL cannot point at: a file-scope variable
    (ptr<function> points at function variables only)."""
    for d in decls:
        for n in d.walk():
            if isinstance(n, A.Call) and isinstance(n.fn, FunctionInfo):
                for a, q in zip(n.args, n.fn.param_quals):
                    if q == "in":
                        continue
                    sym = root_symbol(a)
                    if sym is None or sym.kind in ("global", "uniform", "const"):
                        raise refuse(a, f"this {q} argument (only a function's own variable "
                                     "can be pointed at in WGSL)", T)


def overloads(decls: list, namer) -> None:
    """WGSL has no overloading: a name defined for several signatures gets one name each,
    its parameter types spelled after it (mod289(vec3) -> mod289_vec3f), calls following."""
    by_name: dict = {}
    for d in decls:
        if isinstance(d, A.FunctionDef) and d.body is not None:
            by_name.setdefault(d.name, []).append(d)
    new = {}
    for name, defs in by_name.items():
        if len(defs) < 2:
            continue
        for d in defs:
            sig = "_".join(table.mangle(wgsl_type(p.sym.type)) for p in d.params) or "void"
            n = f"{name}_{sig}"
            while n in namer.taken:
                n += "_"
            namer.taken.add(n)
            new[id(d.info)] = n
    for d in decls:
        for n in d.walk():
            if isinstance(n, A.FunctionDef) and id(getattr(n, "info", None)) in new:
                n.name = new[id(n.info)]
            elif isinstance(n, A.Call) and isinstance(n.fn, FunctionInfo) and id(n.fn) in new:
                n.name = new[id(n.fn)]


def run(decls: list, namer, images: dict | None = None) -> dict:
    """Lower in place; the helpers the port needs, {name: text}. `images`: each image
    input's texture and sampler names."""
    overloads(decls, namer)
    consts.run(decls)
    b = Builtins(namer, images)
    b.run(decls)
    Conversions(namer).run(decls)
    Ternaries(namer).run(decls)
    steps.run(decls, table.STEPLESS)
    statements_only(decls)
    literals_and_names(decls)
    switches(decls)
    phony_calls(decls)
    ends_returned(decls)
    out_arguments(decls)
    evaluator.flat_constructors(decls)
    evaluator.concrete_arguments(decls)
    evaluator.file_scope(decls)
    return b.helpers

