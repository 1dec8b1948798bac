"""Values GLSL ES leaves undefined, found on the tree: a local variable read before anything
is written to it (ES 3.00 4.3: a variable without an initialiser has an undefined value),
a global without an initialiser read before any function run from main writes it (4.3:
it enters main undefined; a public sweep's `float g; ... g += ...`), and an `out`
parameter a function may return without writing (6.1.1: an out parameter starts
undefined, and that is what is copied back); and a smoothstep whose edges are the same
number as written (8.3: its formula is 0 / 0 there).

A port cannot be right or wrong there: each host gives what it gives. llvmpipe's LLVM may
fold an undefined value into the other side of a branch (so a colour written under a
condition reads as written everywhere); WGSL zeroes a `var` (W 6.3); a Blink kernel's C++
local holds whatever its stack did, and Blink's and WGSL's out parameters are
references that keep the caller's value. So the check cannot judge such a plate, and
its failing rows say why (harness/check.py); nothing is refused, since most such reads
never happen on the paths a picture takes.

The analysis is per function (globals: from main, through each call) and
path-insensitive: a variable counts as written after a statement that writes it on every
path (both sides of an if/else; a loop's body may run no times), any write to a part
(`v.x = 1.0`) counts as the whole's, and a path that returns, breaks or discards reaches
nothing after it. So it says "may".
"""
from __future__ import annotations

from dataclasses import dataclass

from . import ast as A
from .errors import Pos
from .passes.constant import value_of
from .typecheck import FunctionInfo, Symbol, int_literal_value
from .types import OUT_PARAMS
from .unsequenced import root

GONE = None  # the state after return, break, continue or discard: no path goes on


@dataclass(frozen=True)
class Undefined:
    name: str
    pos: Pos
    what: str  # "read", "returned" or "edges"

    def __str__(self) -> str:
        where = f"{self.pos.line}:{self.pos.col}"
        if self.what == "read":
            return f"'{self.name}' may be read before it is written ({where})"
        if self.what == "edges":
            return f"{self.name}() with equal edges ({where}: 0 / 0, which 8.3 leaves undefined)"
        return f"the out parameter '{self.name}' may be returned unwritten ({where})"


def find(unit: A.Unit) -> list[Undefined]:
    """Every such read and return in the plate's functions, and every read of a global
    without an initialiser before anything writes it, from main on (ES 3.00 4.3: such a
    global enters main undefined), in source order."""
    out: list = []
    for d in unit.decls:
        if isinstance(d, A.FunctionDef) and d.body is not None:
            out += Flow(d).found
    out += equal_edges(unit)
    entry = next((d for d in unit.decls if isinstance(d, A.FunctionDef) and d.name == "main"
                  and d.body is not None), None)
    tracked = uninitialised_globals(unit)
    if entry is not None and tracked:
        out += Descent(entry, tracked, frozenset(), {}).found
    return sorted(set(out), key=lambda u: (u.pos.line, u.pos.col, u.name))


def equal_edges(unit: A.Unit) -> list[Undefined]:
    """Each smoothstep whose edges are one constant (passes/constant.py): ES 3.00 8.3
    leaves it undefined for edge0 >= edge1, and equal ones make its formula 0 / 0, where each host
    gives its own (a public sweep's smoothstep(0.2, 0.2, d): NaN in one, 0 or 1 in
    another). Reversed ones are an idiom every host computes by the formula alike
    (smoothstep(0.49, 0.47, x), an inverted step): not named."""
    out = []
    for n in unit.walk():
        if isinstance(n, A.Call) and n.name == "smoothstep" and n.fn == "builtin" \
                and len(n.args) == 3:
            lo, hi = value_of(n.args[0], {}), value_of(n.args[1], {})
            if lo is not None and lo == hi:
                out.append(Undefined("smoothstep", n.pos, "edges"))
    return out


def uninitialised_globals(unit: A.Unit) -> frozenset:
    """id(Symbol) of each file-scope variable without an initialiser that the shader
    itself keeps (not a uniform, an input or an output, not a constant)."""
    out = set()
    for d in unit.decls:
        if isinstance(d, A.VarDecl) and not {"const", "uniform", "in", "out"} & set(d.quals):
            out |= {id(x.sym) for x in d.declarators if x.init is None and x.sym is not None}
    return frozenset(out)


def join(a, b):
    if a is GONE:
        return b
    if b is GONE:
        return a
    return a & b


def runs_once(x: A.For) -> bool:
    """Whether a for loop's test holds at its start: `int i = A` against a literal B."""
    init, cond = x.init, x.cond
    if not (isinstance(init, A.DeclStmt) and len(init.decl.declarators) == 1
            and isinstance(cond, A.Binary) and isinstance(cond.left, A.Ident)
            and isinstance(cond.right, A.Literal) and cond.right.kind == "int"):
        return False
    d = init.decl.declarators[0]
    if not (isinstance(d.init, A.Literal) and d.init.kind == "int" and cond.left.sym is d.sym):
        return False
    a, b = int_literal_value(d.init.text), int_literal_value(cond.right.text)
    return {"<": a < b, "<=": a <= b, ">": a > b, ">=": a >= b, "!=": a != b}.get(cond.op, False)


class Flow:
    def __init__(self, fn: A.FunctionDef):
        self.found: list = []
        self.tracked: set = set()   # id(Symbol) of the variables that start undefined
        self.reported: set = set()
        self.read_early: set = set()  # id(Symbol) of the locals reported as read
        self.outs = [p for p in fn.params if p.sym is not None and "out" in p.quals]
        self.tracked |= {id(p.sym) for p in self.outs}
        end = self.stmts(fn.body.stmts, frozenset())
        if end is not GONE:  # the function's end: each such parameter where it is declared
            self.returned(end, None)

    # ---- statements ----------------------------------------------------------------
    def stmts(self, stmts: list, s):
        for x in stmts:
            if s is GONE:  # what follows a return in the same block runs on no path
                return GONE
            s = self.stmt(x, s)
        return s

    def stmt(self, x, s):
        if isinstance(x, A.DeclStmt):
            for d in x.decl.declarators:
                if d.init is not None:
                    s = self.expr(d.init, s)
                elif d.sym is not None:
                    self.tracked.add(id(d.sym))
                    s = s - {id(d.sym)}
            return s
        if isinstance(x, A.ExprStmt):
            return self.expr(x.expr, s)
        if isinstance(x, A.Block):
            return self.stmts(x.stmts, s)
        if isinstance(x, A.If):
            s = self.expr(x.cond, s)
            return join(self.stmt(x.then, s), self.stmt(x.other, s) if x.other else s)
        if isinstance(x, A.For):
            s = self.stmt(x.init, s) if x.init is not None else s
            s = self.expr(x.cond, s) if x.cond is not None else s
            body = self.stmt(x.body, s)
            if x.step is not None and body is not GONE:
                self.expr(x.step, body)
            # a counted loop that runs at least once (for (int i = 0; i < 5; i++)) has
            # written what its body writes: how arrays are filled
            return body if body is not GONE and runs_once(x) else s
        if isinstance(x, A.While):
            s = self.expr(x.cond, s)
            self.stmt(x.body, s)
            return s
        if isinstance(x, A.DoWhile):
            body = self.stmt(x.body, s)
            return self.expr(x.cond, body) if body is not GONE else s
        if isinstance(x, A.Switch):
            s = self.expr(x.expr, s)
            cur = s
            for y in x.body.stmts:
                if isinstance(y, A.Case):  # control may enter here, from the switch itself
                    cur = join(cur, s)
                elif cur is not GONE:
                    cur = self.stmt(y, cur)
            return s
        if isinstance(x, A.Return):
            s = self.expr(x.value, s) if x.value is not None else s
            self.returned(s, x.pos)
            return GONE
        if isinstance(x, (A.Break, A.Continue, A.Discard)):
            return GONE
        return s

    def returned(self, s, pos) -> None:
        for p in self.outs:
            if id(p.sym) not in s:
                self.report(p.sym, p.name, pos or p.pos, "returned")

    # ---- expressions, in the order GLSL evaluates them -----------------------------
    def expr(self, e, s):
        if e is None or s is GONE:
            return s
        if isinstance(e, A.Ident):
            if isinstance(e.sym, Symbol) and id(e.sym) in self.tracked and id(e.sym) not in s:
                self.report(e.sym, e.name, e.pos, "read")
            return s
        if isinstance(e, A.Assign):
            s = self.expr(e.value, s)
            s = self.place(e.target, s, read=e.op != "=")
            return self.wrote(e.target, s)
        if isinstance(e, (A.Unary, A.Postfix)) and e.op in ("++", "--"):
            return self.wrote(e.operand, self.place(e.operand, s, read=True))
        if isinstance(e, A.Ternary):
            s = self.expr(e.cond, s)
            return join(self.expr(e.then, s), self.expr(e.other, s))
        if isinstance(e, A.Binary) and e.op in ("&&", "||"):
            s = self.expr(e.left, s)
            self.expr(e.right, s)  # may not run: its writes are not certain
            return s
        if isinstance(e, A.Call):
            return self.call(e, s)
        for k in A.children(e):
            s = self.expr(k, s)
        return s

    def call(self, e: A.Call, s):
        if isinstance(e.fn, FunctionInfo):
            quals = e.fn.param_quals
        elif e.fn == "builtin" and e.name in OUT_PARAMS:
            quals = ["out" if i in OUT_PARAMS[e.name] else "in" for i in range(len(e.args))]
        else:
            quals = ["in"] * len(e.args)
        outs = []
        for a, q in zip(e.args, quals):
            if q == "out":
                s = self.place(a, s, read=False)
                outs.append(a)
            else:
                s = self.expr(a, s)
                if q == "inout":
                    outs.append(a)
        for a in outs:  # copied back as the call returns
            s = self.wrote(a, s)
        return s

    def place(self, target, s, read: bool):
        """An lvalue's own reads: its indices, and itself where `read` (x += 1)."""
        if read:
            return self.expr(target, s)
        if isinstance(target, A.Index):
            return self.place(target.base, self.expr(target.index, s), read=False)
        if isinstance(target, A.Member):
            return self.place(target.base, s, read=False)
        if isinstance(target, A.Paren):
            return self.place(target.inner, s, read=False)
        return s

    def wrote(self, target, s):
        sym = root(target)  # the variable the lvalue writes (unsequenced's)
        return s | {id(sym)} if sym is not None and s is not GONE else s

    def report(self, sym, name: str, pos, what: str) -> None:
        if what == "read":
            self.read_early.add(id(sym))
        if (id(sym), what) not in self.reported:
            self.reported.add((id(sym), what))
            self.found.append(Undefined(name, pos or Pos(0, 0), what))


class Descent(Flow):
    """A function run from main with the globals' state at its call: a call of one of the
    shader's functions runs its body in turn (GLSL has no recursion), so a global that
    main's first call reads before any function writes it is found where it is read.
    `memo`: {(function, globals written at its call): globals written at its end}."""

    def __init__(self, fn: A.FunctionDef, globals_: frozenset, s, memo: dict):
        self.found, self.reported, self.read_early = [], set(), set()
        self.outs = []  # each function's own Flow says what its out parameters return
        self.globals_, self.memo = globals_, memo
        self.tracked = set(globals_)
        self.exits: list = []
        end = self.stmts(fn.body.stmts, s)
        for x in self.exits:
            end = join(end, x)
        self.end = end

    def returned(self, s, pos) -> None:
        self.exits.append(s)

    def call(self, e: A.Call, s):
        s = super().call(e, s)
        body = next((d for d in e.fn.defs if isinstance(d, A.FunctionDef) and d.body is not None),
                    None) if isinstance(e.fn, FunctionInfo) else None
        if body is None or s is GONE:
            return s
        key = (id(body), s & self.globals_)
        if key not in self.memo:
            self.memo[key] = frozenset()  # a call of itself, were GLSL to allow one
            inner = Descent(body, self.globals_, key[1], self.memo)
            self.found += inner.found
            self.memo[key] = key[1] if inner.end is GONE else inner.end & self.globals_
        return s | self.memo[key]
