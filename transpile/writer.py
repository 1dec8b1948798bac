"""Print an AST as C-family shader text: one writer, dialects differ by hooks.

The shape is SPIRV-Cross's: this class prints GLSL as the plate wrote it, and a back
end overrides the few hooks where its dialect differs (`type_name`, `literal`,
`param`, `call_name`, ...). Comments and blank lines come from the tree.
"""
from __future__ import annotations

from . import ast as A
from .encode import plate_comment
from .lexer import Comment

INDENT = "    "
TRAIL = "\x00"  # separates code from its trailing comment until lines are aligned
CLOSE = "\x01"  # begins a wrapped line that stands at its statement's own indent
# binding strength, for parenthesising nodes a pass made (the plate's own parens are
# Paren nodes and print as written)
PREC = {"||": 1, "^^": 2, "&&": 3, "|": 4, "^": 5, "&": 6, "==": 7, "!=": 7, "<": 8,
        ">": 8, "<=": 8, ">=": 8, "<<": 9, ">>": 9, "+": 10, "-": 10, "*": 11, "/": 11,
        "%": 11}
UNARY_PREC, POSTFIX_PREC, ATOM = 12, 13, 14


def expr_prec(e: A.Expr) -> int:
    if isinstance(e, A.Comma):
        return -1
    if isinstance(e, A.Assign):
        return 0
    if isinstance(e, A.Ternary):
        return 0.5
    if isinstance(e, A.Binary):
        return PREC[e.op]
    if isinstance(e, A.Unary):
        return UNARY_PREC
    if isinstance(e, (A.Postfix, A.Member, A.Index, A.Method, A.Call)):
        return POSTFIX_PREC
    return ATOM


class Writer:
    """GLSL as written. Subclasses are dialects."""

    def __init__(self):
        self.lines: list[str] = []
        self.depth = 0

    # ---- hooks a dialect overrides ---------------------------------------------------
    NESTING_COMMENTS = False  # whether the language's block comments nest (WGSL's do)

    def plate_comment(self, text: str) -> str:
        return plate_comment(text, self.NESTING_COMMENTS)

    def type_name(self, spec: A.TypeSpec) -> str:
        return spec.name

    def literal(self, e: A.Literal) -> str:
        return e.text

    def call_name(self, e: A.Call) -> str:
        return e.name

    def param(self, p: A.Param) -> str:
        text = " ".join(p.quals + [self.type_spec(p.type)])
        if p.name:
            text += " " + p.name + self.array_suffix(p.array)
        return text

    def var_quals(self, d: A.VarDecl) -> list:
        return list(d.quals)

    def precision_qual(self, precision) -> str:
        """A struct field's precision qualifier, as written (GLSL keeps it)."""
        return f"{precision} " if precision else ""

    # ---- output ----------------------------------------------------------------------
    def emit(self, text: str):
        self.lines.append((INDENT * self.depth + text) if text else "")

    def emit_commented(self, code: str, comment: str):
        """A generated line with a trailing comment, aligned like the plate's own."""
        self.emit(code + TRAIL + comment)

    def blank(self):
        if self.lines and self.lines[-1] != "":
            self.lines.append("")

    def text(self) -> str:
        while self.lines and self.lines[-1] == "":
            self.lines.pop()
        return "\n".join(align_trailing(self.lines)) + "\n"

    def comment(self, c: Comment):
        first, *rest = self.plate_comment(c.text).split("\n")
        self.emit(first)
        for line in rest:
            # keep a block comment's own alignment relative to where it began
            cut = 0
            while cut < c.pos.col - 1 and cut < len(line) and line[cut] == " ":
                cut += 1
            self.lines.append(INDENT * self.depth + line[cut:] if line[cut:] else "")

    def lead(self, node):
        if getattr(node, "blank", False):
            self.blank()
        for i, c in enumerate(getattr(node, "comments", [])):
            if i and c.blank_before:
                self.blank()
            self.comment(c)
        if getattr(node, "gap", False) and node.comments:
            self.blank()

    def with_trailing(self, text: str, node) -> str:
        trailing = getattr(node, "trailing", [])
        if not trailing:
            return text
        return text + TRAIL + " ".join(self.plate_comment(c.text) for c in trailing)

    # ---- declarations ----------------------------------------------------------------
    def unit(self, unit: A.Unit) -> str:
        for d in unit.decls:
            self.decl(d)
        for c in unit.end_comments:
            self.comment(c)
        return self.text()

    def decl(self, d):
        self.lead(d)
        if isinstance(d, A.FunctionDef):
            self.function(d)
        elif isinstance(d, A.VarDecl):
            self.var_decl(d, ";")
        elif isinstance(d, A.Precision):
            self.emit(self.with_trailing(f"precision {d.precision} {self.type_spec(d.type)};", d))
        elif isinstance(d, A.Preproc):
            self.emit(self.with_trailing(d.text, d))

    def type_spec(self, spec: A.TypeSpec) -> str:
        return self.type_name(spec) + ("[]" if spec.unsized_array else self.array_suffix(spec.array))

    def array_suffix(self, e) -> str:
        return "" if e is None else f"[{self.expr(e)}]"

    def declarator(self, d: A.Declarator) -> str:
        text = d.name + ("[]" if d.unsized else self.array_suffix(d.array))
        if d.init is not None:
            text += " = " + self.expr(d.init)
        return text

    def var_decl(self, d: A.VarDecl, end: str):
        quals = " ".join(self.var_quals(d))
        prefix = (quals + " " if quals else "")
        if d.type.struct is not None:
            self.struct(d, prefix, end)
            return
        text = prefix + self.type_spec(d.type)
        if d.declarators:
            text += " " + ", ".join(self.declarator(x) for x in d.declarators)
        self.emit_wrapped(self.with_trailing(text + end, d))

    def struct(self, d: A.VarDecl, prefix: str, end: str):
        self.emit(f"{prefix}struct {d.type.struct.name} {{")
        self.depth += 1
        for f in d.type.struct.fields:
            for c in f.comments:
                self.comment(c)
            names = ", ".join(n.name + self.array_suffix(n.array) for n in f.names)
            prec = self.precision_qual(f.precision)
            self.emit(self.with_trailing(f"{prec}{self.type_spec(f.type)} {names};", f))
        self.depth -= 1
        tail = " " + ", ".join(self.declarator(x) for x in d.declarators) if d.declarators else ""
        self.emit(self.with_trailing("}" + tail + end, d))

    def ret_quals(self, fn: A.FunctionDef) -> list:
        """The qualifiers before a function's return type (GLSL allows precision ones)."""
        return list(fn.ret_quals)

    def function(self, fn: A.FunctionDef):
        quals = " ".join(self.ret_quals(fn))
        head = (quals + " " if quals else "") + f"{self.type_spec(fn.ret)} {fn.name}("
        head += ", ".join(self.param(p) for p in fn.params) + ")"
        if fn.body is None:
            self.emit(self.with_trailing(head + ";", fn))
            return
        self.block_after(head, fn.body, fn)

    # ---- statements ------------------------------------------------------------------
    def inline_ok(self, b: A.Block) -> bool:
        return b.inline and not b.end_comments and A.one_line(b.stmts)

    def block_after(self, head: str, b: A.Block, owner, tail: str = ""):
        """`head {` ... `}`, or all on one line where the plate wrote it so."""
        if self.inline_ok(b):
            inner = " ".join(self.simple(s) for s in b.stmts)
            self.emit_wrapped(self.with_trailing(f"{head} {{ {inner} }}{tail}", owner))
            return
        self.emit(f"{head} {{")
        self.depth += 1
        for s in b.stmts:
            self.stmt(s)
        for c in b.end_comments:
            self.comment(c)
        self.depth -= 1
        self.emit(self.with_trailing("}" + tail, owner) if owner is not None else "}" + tail)

    def emit_wrapped(self, text: str):
        """Emit text that may hold line breaks the plate wrote inside an expression."""
        first, *rest = text.split("\n")
        self.emit(first)
        for line in rest:
            self.emit(line[1:] if line.startswith(CLOSE) else INDENT + line)

    def simple(self, s: A.Stmt) -> str:
        """A statement that fits on one line, without its layout."""
        if isinstance(s, A.ExprStmt):
            return self.expr(s.expr) + ";"
        if isinstance(s, A.DeclStmt):
            d = s.decl
            quals = " ".join(self.var_quals(d))
            return (quals + " " if quals else "") + self.type_spec(d.type) + " " + \
                ", ".join(self.declarator(x) for x in d.declarators) + ";"
        if isinstance(s, A.Return):
            return "return" + (" " + self.expr(s.value) if s.value is not None else "") + ";"
        return {A.Break: "break;", A.Continue: "continue;", A.Discard: "discard;",
                A.Empty: ";"}[type(s)]

    def stmt(self, s: A.Stmt):
        self.lead(s)
        method = getattr(self, "stmt_" + type(s).__name__, None)
        if method is not None:
            method(s)
        else:
            self.emit_wrapped(self.with_trailing(self.simple(s), s))

    def stmt_DeclStmt(self, s: A.DeclStmt):
        if s.decl.type.struct is not None:
            self.var_decl(s.decl, ";")
        else:
            self.emit_wrapped(self.with_trailing(self.simple(s), s))

    def stmt_Block(self, s: A.Block):
        if self.inline_ok(s):  # `{ float t = t * 2.0; r = t; }` on one line, as written
            self.emit(self.with_trailing("{ " + " ".join(self.simple(x) for x in s.stmts) + " }", s))
            return
        self.emit("{")
        self.depth += 1
        for x in s.stmts:
            self.stmt(x)
        for c in s.end_comments:
            self.comment(c)
        self.depth -= 1
        self.emit(self.with_trailing("}", s))

    def body(self, head: str, body: A.Stmt, same_line: bool, owner, tail: str = ""):
        """The body of if/for/while: a block, one statement on the line, or indented."""
        if isinstance(body, A.Block):
            self.block_after(head, body, owner, tail)
        elif same_line and not body.comments and isinstance(body, (
                A.ExprStmt, A.DeclStmt, A.Return, A.Break, A.Continue, A.Discard)):
            self.emit_wrapped(self.with_trailing(f"{head} {self.simple(body)}", body))
        else:
            self.emit(head)
            self.depth += 1
            self.stmt(body)
            self.depth -= 1

    def stmt_If(self, s: A.If):
        self.body(f"if ({self.expr(s.cond)})", s.then, s.same_line, s if s.other is None else None)
        other = s.other
        while other is not None:
            chained = isinstance(other, A.If) and not other.comments
            head = self.else_head() + (f" if ({self.expr(other.cond)})" if chained else "")
            if chained:
                self.body(head, other.then, other.same_line, other if other.other is None else None)
                other = other.other
            else:
                self.body(head, other, False, other)
                other = None

    def else_head(self) -> str:
        """`} else` when the branch before closed a block on its own line, else `else`."""
        if self.lines and self.lines[-1] == INDENT * self.depth + "}":
            self.lines.pop()
            return "} else"
        return "else"

    def for_init(self, s) -> str:
        if s is None:
            return ""
        return self.simple(s)[:-1]

    def stmt_For(self, s: A.For):
        cond = self.expr(s.cond) if s.cond is not None else ""
        step = self.expr(s.step) if s.step is not None else ""
        head = f"for ({self.for_init(s.init)}; {cond}; {step})"
        self.body(head, s.body, s.same_line, s)

    def stmt_While(self, s: A.While):
        self.body(f"while ({self.expr(s.cond)})", s.body, s.same_line, s)

    def stmt_DoWhile(self, s: A.DoWhile):
        # `do s; while (c);` prints as a block: the while must follow the body's close
        body = s.body if isinstance(s.body, A.Block) else A.Block([s.body], pos=s.body.pos)
        self.body("do", body, False, None, f" while ({self.expr(s.cond)});")
        if s.trailing:
            self.lines[-1] = self.with_trailing(self.lines[-1], s)

    def stmt_Switch(self, s: A.Switch):
        self.emit(f"switch ({self.expr(s.expr)}) {{")
        for x in s.body.stmts:
            if isinstance(x, A.Case):
                self.lead(x)
                label = "default:" if x.value is None else f"case {self.expr(x.value)}:"
                self.emit(self.with_trailing(label, x))
            else:
                self.depth += 1
                self.stmt(x)
                self.depth -= 1
        for c in s.body.end_comments:
            self.depth += 1
            self.comment(c)
            self.depth -= 1
        self.emit(self.with_trailing("}", s))

    # ---- expressions -----------------------------------------------------------------
    def expr(self, e: A.Expr) -> str:
        return getattr(self, "expr_" + type(e).__name__)(e)

    def sub(self, e: A.Expr, prec: float) -> str:
        text = self.expr(e)
        return f"({text})" if expr_prec(e) < prec else text

    def expr_Literal(self, e: A.Literal) -> str:
        return self.literal(e)

    def expr_Ident(self, e: A.Ident) -> str:
        return e.name

    def expr_Paren(self, e: A.Paren) -> str:
        return f"({self.expr(e.inner)})"

    def expr_Comma(self, e: A.Comma) -> str:
        return f"{self.sub(e.left, -1)}, {self.sub(e.right, 0)}"

    def expr_Binary(self, e: A.Binary) -> str:
        p = PREC[e.op]
        left, right = self.sub(e.left, p), self.sub(e.right, p + 1)
        sep = "\n" if e.wrap else " "
        return f"{left}{sep}{e.op} {right}"

    def expr_Unary(self, e: A.Unary) -> str:
        inner = self.sub(e.operand, UNARY_PREC)
        if inner[:1] in ("-", "+") and e.op in ("-", "+", "--", "++"):
            inner = f"({inner})"
        return e.op + inner

    def expr_Postfix(self, e: A.Postfix) -> str:
        return self.sub(e.operand, POSTFIX_PREC) + e.op

    def expr_Assign(self, e: A.Assign) -> str:
        return f"{self.sub(e.target, UNARY_PREC)} {e.op} {self.sub(e.value, 0)}"

    def expr_Ternary(self, e: A.Ternary) -> str:
        return f"{self.sub(e.cond, 1)} ? {self.sub(e.then, 0)} : {self.sub(e.other, 0)}"

    def expr_Call(self, e: A.Call) -> str:
        name = self.type_spec(e.array_ctor) if e.array_ctor is not None else self.call_name(e)
        return self.call_text(name, [self.sub(a, 0) for a in e.args], e.args)

    def call_text(self, name: str, texts: list, args: list) -> str:
        """name(a, b, c); with the plate's comment after an argument, an argument a line,
        each comment beside its value, the `)` on a line of its own."""
        if not any(a.after for a in args):
            return f"{name}({', '.join(texts)})"
        lines = []
        for i, (text, a) in enumerate(zip(texts, args)):
            line = text + ("," if i < len(texts) - 1 else "")
            if a.after:
                line += TRAIL + " ".join(self.plate_comment(c.text) for c in a.after)
            lines.append(line)
        return f"{name}(\n" + "\n".join(lines) + "\n" + CLOSE + ")"

    def expr_Member(self, e: A.Member) -> str:
        return f"{self.sub(e.base, POSTFIX_PREC)}.{e.name}"

    def expr_Index(self, e: A.Index) -> str:
        return f"{self.sub(e.base, POSTFIX_PREC)}[{self.expr(e.index)}]"

    def expr_Method(self, e: A.Method) -> str:
        return f"{self.sub(e.base, POSTFIX_PREC)}.{e.name}()"


def align_trailing(lines: list[str]) -> list[str]:
    """Line up the trailing comments of consecutive lines at one indentation."""
    out, run = [], []

    def flush():
        if len(run) > 1:
            width = max(len(code) for code, _ in run)
            out.extend(f"{code.ljust(width)}  {c}" for code, c in run)
        else:
            out.extend(f"{code} {c}" for code, c in run)
        run.clear()

    for line in lines:
        if TRAIL in line:
            code, c = line.split(TRAIL, 1)
            indent = len(code) - len(code.lstrip())
            if run and indent != len(run[0][0]) - len(run[0][0].lstrip()):
                flush()
            run.append((code, c))
        else:
            flush()
            out.append(line)
    flush()
    return out


def write(unit: A.Unit) -> str:
    return Writer().unit(unit)
