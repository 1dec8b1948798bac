"""WGSL dialect hooks on the one writer: declarations (`var x: T = e;`), functions
(`fn f(a: T) -> R`), statements WGSL spells otherwise (do ... while, switch), and the
expressions it writes differently (select, pointers, the params' struct)."""
from __future__ import annotations

from ... import ast as A
from ...encode import line_comment
from ...passes import sequence
from ...passes.base import refuse
from ...errors import FormaError
from ...typecheck import FunctionInfo, fold_int, int_literal_value
from ...writer import POSTFIX_PREC, PREC, UNARY_PREC
from ..common import PortWriter
from . import table
from .lowering import wgsl_type

XYZW = {"r": "x", "g": "y", "b": "z", "a": "w", "s": "x", "t": "y", "p": "z", "q": "w"}


class WGSLWriter(PortWriter):
    NESTING_COMMENTS = True  # W 3.2: a block comment nests

    def __init__(self, uniforms: set, copies: dict, changed: set):
        super().__init__()
        self.uniforms = uniforms      # names read from the params' struct
        self.copies = copies          # id(param symbol) -> the name the value arrives as
        self.changed = changed        # id() of the variables the code writes
        self.file_scope = True
        self.more_follows = False     # writing an argument that others follow

    # ---- types -----------------------------------------------------------------------
    def type_name(self, spec: A.TypeSpec) -> str:
        name = table.TYPES.get(spec.name, spec.name)
        if name is None:
            raise FormaError("void is no type of a value", pos=spec.pos)
        return name

    def decl_type(self, spec: A.TypeSpec, array=None) -> str:
        base = self.type_name(spec)
        for size in (spec.array, array):
            if size is not None:
                # its value: a size GLSL names by a local const would be a let here, which
                # WGSL takes for no array's size (W 4.2: a const-expression or override)
                n = fold_int(size)
                base = f"array<{base}, {self.expr(size) if n is None else n}>"
        return base

    def type_spec(self, spec: A.TypeSpec) -> str:
        return self.decl_type(spec)

    def literal(self, e: A.Literal) -> str:
        if e.kind in ("int", "uint"):
            text = e.text.rstrip("uU")
            value = int_literal_value(text)
            if len(text) > 1 and text[0] == "0" and text[1] not in "xX":
                text = str(value)  # WGSL has no octal
            if e.kind == "int" and value > 0x7FFFFFFF:  # GLSL's int 0xFFFFFFFF is -1's bits
                return f"bitcast<i32>({text}u)"
            return text + ("u" if e.kind == "uint" else "")
        return e.text

    # ---- declarations ----------------------------------------------------------------
    def var_decl(self, d: A.VarDecl, end: str):
        if d.type.struct is not None:
            self.struct(d)
            return
        for x in d.declarators:
            if self.file_scope and getattr(x, "deferred", False):
                self.emit(line_comment(table.DEFERRED_NOTE))
            self.emit_wrapped(self.with_trailing(self.declaration(d, x), d))

    def declaration(self, d: A.VarDecl, x: A.Declarator) -> str:
        ty = self.decl_type(d.type, x.array)
        if self.file_scope and getattr(x, "deferred", False):  # set by forma_globals()
            return f"var<private> {x.name}: {ty};"
        is_array = d.type.array is not None or x.array is not None
        init = f" = {self.expr(x.init)}" if x.init is not None else ""
        if self.file_scope:
            # a const array is a private var: only a variable may be indexed at run time
            kind = "const" if "const" in d.quals and not is_array else "var<private>"
        else:
            # never written after its declaration: a let (not an array, which only a var
            # may index at run time)
            kept = x.init is not None and not is_array and id(x.sym) not in self.changed
            kind = "let" if kept else "var"
        return f"{kind} {x.name}: {ty}{init};"

    def struct(self, d: A.VarDecl):
        s = d.type.struct
        if not self.file_scope:  # W 4.3: a type is declared at module scope only
            raise refuse(d, f"a struct declared inside a function ('{s.name}')", "WGSL")
        self.emit(f"struct {s.name} {{")
        self.depth += 1
        for f in s.fields:
            for c in f.comments:
                self.comment(c)
            for n in f.names:
                self.emit(self.with_trailing(f"{n.name}: {self.decl_type(f.type, n.array)},", f))
        self.depth -= 1
        self.emit(self.with_trailing("}", d))
        if d.declarators:  # `struct L {...} light;`: WGSL declares the type, then the variable
            self.var_decl(A.VarDecl(d.quals, A.TypeSpec(s.name, pos=d.pos), d.declarators,
                                    pos=d.pos), ";")

    def function(self, fn: A.FunctionDef):
        if fn.body is None:
            return  # WGSL needs no prototype
        params = ", ".join(self.param(p) for p in fn.params)
        ret = "" if fn.ret.name == "void" else f" -> {self.type_spec(fn.ret)}"
        self.file_scope = False
        self.emit(f"fn {fn.name}({params}){ret} {{")
        self.depth += 1
        for p in fn.params:
            if p.sym is not None and id(p.sym) in self.copies:
                self.emit(f"var {p.name} = {self.copies[id(p.sym)]};  // WGSL's parameters are values")
        for s in fn.body.stmts:
            self.stmt(s)
        for c in fn.body.end_comments:
            self.comment(c)
        self.depth -= 1
        self.emit(self.with_trailing("}", fn))
        self.file_scope = True

    def globals_function(self, deferred: list):
        """forma_globals(): each deferred file-scope value, in the plate's order."""
        self.blank()
        for line in table.GLOBALS_NOTE:
            self.emit(line_comment(line))
        self.emit("fn forma_globals() {")
        self.file_scope, self.depth = False, 1
        for x in deferred:
            self.emit_wrapped(f"{x.name} = {self.expr(x.init)};")
        self.file_scope, self.depth = True, 0
        self.emit("}")

    def param(self, p: A.Param) -> str:
        ty = self.decl_type(p.type, p.array)
        if "out" in p.quals or "inout" in p.quals:
            return f"{p.name}: ptr<function, {ty}>"
        name = self.copies.get(id(p.sym), p.name) if p.sym is not None else p.name
        return f"{name}: {ty}"

    # ---- statements ------------------------------------------------------------------
    def simple(self, s: A.Stmt) -> str:
        if isinstance(s, A.DeclStmt):
            return " ".join(self.declaration(s.decl, x) for x in s.decl.declarators)
        if isinstance(s, A.Empty):
            return ""
        return super().simple(s)

    def stmt_DeclStmt(self, s: A.DeclStmt):
        self.var_decl(s.decl, ";")

    def inline_ok(self, b: A.Block) -> bool:
        return False  # one statement a line reads best in WGSL's longer declarations

    def body(self, head: str, body: A.Stmt, same_line: bool, owner, tail: str = ""):
        """WGSL bodies are always blocks."""
        if not isinstance(body, A.Block):
            body = A.Block([body], pos=body.pos)
        self.block_after(head, body, owner, tail)

    def for_init(self, s) -> str:
        if s is None:
            return ""
        if isinstance(s, A.DeclStmt) and len(s.decl.declarators) > 1:
            raise FormaError("a for loop declaring two variables cannot be carried to WGSL "
                             "(declare the second before the loop)", pos=s.pos)
        return self.simple(s)[:-1]

    def stmt_DoWhile(self, s: A.DoWhile):
        # WGSL has no do ... while: a loop whose continuing block tests the condition, so
        # `continue` still reaches the test, as in GLSL; a continuing block of statements
        # (passes/sequence.py: a for's step, a test's side effects) runs before it
        self.emit("loop {")
        self.depth += 1
        body = s.body.stmts if isinstance(s.body, A.Block) else [s.body]
        marked = bool(body) and getattr(body[-1], "continuing", False)
        then, body = (body[-1].stmts, body[:-1]) if marked else ([], body)
        endless = isinstance(s.cond, A.Literal) and s.cond.text == "true"
        test = [] if endless else [f"break if !({self.expr(s.cond)});"]
        body = sequence.scoped(body, then + [s.cond])  # the body's names are not the test's
        for x in body:
            self.stmt(x)
        if then:
            self.emit("continuing {")
            self.depth += 1
            for x in then:
                self.stmt(x)
            for line in test:
                self.emit(line)
            self.depth -= 1
            self.emit("}")
        elif test:
            self.emit(f"continuing {{ {test[0]} }}")
        self.depth -= 1
        self.emit(self.with_trailing("}", s))

    def stmt_Switch(self, s: A.Switch):
        self.emit(f"switch ({self.expr(s.expr)}) {{")
        self.depth += 1
        for labels, stmts in s.clauses:
            for c in labels:
                self.lead(c)
            sel = ", ".join("default" if c.value is None else self.expr(c.value) for c in labels)
            self.emit(f"case {sel}: {{" if sel != "default" else "default: {")
            self.depth += 1
            for x in stmts:
                self.stmt(x)
            self.depth -= 1
            self.emit("}")
        self.depth -= 1
        self.emit(self.with_trailing("}", s))

    # ---- expressions -----------------------------------------------------------------
    def expr_Ident(self, e: A.Ident) -> str:
        if e.name in self.uniforms and getattr(e.sym, "kind", None) == "uniform":
            return f"params.{e.name}"
        if pointer(e.sym):
            return f"(*{e.name})"
        return e.name

    def expr_Binary(self, e: A.Binary) -> str:
        if e.op == "^^":
            e = A.Binary("!=", e.left, e.right, e.wrap, ty=e.ty, pos=e.pos)
        if e.op in COMPARISONS and (compares(e.left) or compares(e.right)):
            # WGSL's comparisons do not chain (W 8.19: a relational expression's operands
            # are shift expressions): `(a < b) == (c > d)`, as GLSL grouped them
            e = A.Binary(e.op, paren_if(e.left), paren_if(e.right), e.wrap, ty=e.ty, pos=e.pos)
        if e.op == "<" and ends_in_name(e.left) and (self.more_follows or closes(e.right)):
            # WGSL reads `name <` as the start of a template list when a `>` follows at
            # its level (W 3.9: `f(a < b, c > d)` is a<b, c> applied); after `)` it is not
            e = A.Binary("<", A.Paren(e.left, ty=e.left.ty, pos=e.left.pos), e.right, e.wrap,
                         ty=e.ty, pos=e.pos)
        e = A.Binary(e.op, grouped(e.op, e.left, True), grouped(e.op, e.right, False), e.wrap,
                     ty=e.ty, pos=e.pos)
        saved, p = self.more_follows, PREC[e.op]
        # what the left operand is followed by: && and || end a template list's search
        self.more_follows = e.op not in ("&&", "||") and (
            saved or e.op in (">", ">>") or closes(e.right))
        left = self.sub(e.left, p)
        self.more_follows = saved
        right = self.sub(e.right, p + 1)
        return f"{left}{chr(10) if e.wrap else ' '}{e.op} {right}"

    def expr_Unary(self, e: A.Unary) -> str:
        if e.op == "+":
            return self.sub(e.operand, UNARY_PREC)
        x = e.operand
        if e.op == "-" and isinstance(x, A.Literal) and x.kind == "int" and \
                int_literal_value(x.text.rstrip("uU")) == 2 ** 31:
            return "-2147483648"  # an abstract int WGSL converts to i32's least value exactly
        return super().expr_Unary(e)

    def expr_Ternary(self, e: A.Ternary) -> str:
        other, then = self.argument(e.other, True), self.argument(e.then, True)
        return f"select({other}, {then}, {self.argument(e.cond, False)})"

    def argument(self, e: A.Expr, more: bool) -> str:
        """An argument's text; `more`: others follow it in the list (a `<` in it must
        not open a template list that a later `>` would close)."""
        saved, self.more_follows = self.more_follows, more
        text = self.sub(e, 0)
        self.more_follows = saved
        return text

    def expr_Paren(self, e: A.Paren) -> str:
        return self.nested(super().expr_Paren, e)

    def expr_Index(self, e: A.Index) -> str:
        return self.nested(super().expr_Index, e)

    def nested(self, write, e) -> str:
        """Inside ( ) or [ ] a template list cannot reach past the closing bracket."""
        saved, self.more_follows = self.more_follows, False
        text = write(e)
        self.more_follows = saved
        return text

    def expr_Call(self, e: A.Call) -> str:
        last = len(e.args) - 1
        if e.array_ctor is not None:
            return self.call_text(wgsl_type(e.ty), [self.argument(a, i < last)
                                                    for i, a in enumerate(e.args)], e.args)
        args = []
        quals = e.fn.param_quals if isinstance(e.fn, FunctionInfo) else ["in"] * len(e.args)
        for i, (a, q) in enumerate(zip(e.args, quals)):
            if q == "in":
                args.append(self.argument(a, i < last))
            elif isinstance(a, A.Ident) and pointer(a.sym):
                args.append(a.name)  # already a pointer
            else:
                args.append("&" + self.sub(a, UNARY_PREC))
        name = wgsl_type(e.ty) if e.fn == "ctor" and e.ty.basic else e.name
        return self.call_text(name, args, e.args)

    def expr_Member(self, e: A.Member) -> str:
        name = e.name
        if e.base.ty is not None and e.base.ty.is_vector:
            name = "".join(XYZW.get(c, c) for c in name)
        return f"{self.sub(e.base, POSTFIX_PREC)}.{name}"

    def expr_Method(self, e: A.Method) -> str:
        return str(e.base.ty.array)  # .length() of an array: its size, known


def pointer(sym) -> bool:
    decl = getattr(sym, "decl", None)
    return getattr(sym, "kind", None) == "param" and isinstance(decl, A.Param) and (
        "out" in decl.quals or "inout" in decl.quals)


def ends_in_name(e) -> bool:
    """The expression's text may end in an identifier (a variable, a member or swizzle):
    the last token before what follows it."""
    if isinstance(e, (A.Ident, A.Member)):
        return True
    if isinstance(e, A.Binary):
        return ends_in_name(e.right)
    if isinstance(e, A.Unary):
        return ends_in_name(e.operand)
    return False


def closes(e) -> bool:
    """A `>` or `>>` at the expression's own level (not inside brackets), which would
    close a template list a `<` before it opened."""
    if isinstance(e, A.Binary):
        return e.op in (">", ">>") or closes(e.left) or closes(e.right)
    if isinstance(e, A.Unary):
        return closes(e.operand)
    return False


COMPARISONS = ("==", "!=", "<", ">", "<=", ">=")


def compares(e) -> bool:
    return isinstance(e, A.Binary) and e.op in COMPARISONS


BITWISE, SHIFTS, LOGICAL = ("&", "|", "^"), ("<<", ">>"), ("&&", "||")


def grouped(op: str, child, left: bool):
    """The operand, in parentheses where WGSL's grammar needs them beyond GLSL's
    precedence (W 8.19, expression grammar): a bitwise operator's operands are unary
    expressions or, on the left, the same operator's chain; a shift's are unary
    expressions; `&&` and `||` do not mix, and take no bitwise operand; a comparison's
    operands are shift expressions. GLSL's `a && b || c`, `a & b + c`, `a + b << c`."""
    if not isinstance(child, A.Binary):
        return child
    c = "!=" if child.op == "^^" else child.op  # ^^ is printed as !=
    if op in BITWISE:
        ok = left and c == op
    elif op in SHIFTS:
        ok = False
    elif op in LOGICAL:
        ok = c not in BITWISE and (c == op or c not in LOGICAL)
    elif op in COMPARISONS:
        ok = c not in BITWISE + LOGICAL + COMPARISONS
    else:
        ok = True  # arithmetic: GLSL's precedence already groups what binds looser
    return child if ok else A.Paren(child, ty=child.ty, pos=child.pos)


def paren_if(e):
    return A.Paren(e, ty=e.ty, pos=e.pos) if compares(e) else e
