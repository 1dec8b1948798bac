"""Refuse what GLSL ES leaves to the implementation: the order of a binary operator's
operands.

GLSL ES 3.00 fixes the order of evaluation in a few places only: the comma operator
and a call's arguments run left to right (§5.9, §6.1.1), && || and ?: evaluate their
left (or first) operand first and the rest maybe (§5.9). Of the other binary operators
it says nothing (their left-to-right is associativity, the grouping of §5.1, not an
order of evaluation), as C's unsequenced operands. Implementations differ: Mesa
evaluates `g >= tick()`, tick() writing g, calling tick() first; the Blink and WGSL
ports read g first. Such a plate has no one right port, so it is refused by name,
where the operator is. A variable written on both sides but read nowhere (a plate's
`float tr;` passed to `out` parameters only) cannot make the order matter and passes,
as blink/lowering/order.py reasons.
"""
from __future__ import annotations

from . import ast as A
from .errors import FormaError
from .typecheck import FunctionInfo, Symbol
from .types import OUT_PARAMS


def root(e: A.Expr):
    """The variable an lvalue writes to (`a`, `a.x`, `a[i].y`), or None."""
    while isinstance(e, (A.Member, A.Index, A.Paren)):
        e = e.inner if isinstance(e, A.Paren) else e.base
    return e.sym if isinstance(e, A.Ident) and isinstance(e.sym, Symbol) else None


class Effects:
    """What an expression reads and writes; each write with the call that makes it."""

    def __init__(self):
        self.reads: dict = {}   # id(Symbol) -> Symbol
        self.writes: dict = {}  # id(Symbol) -> (Symbol, "tick()" or None)

    def read(self, sym, by=None):
        if sym is not None:
            self.reads.setdefault(id(sym), (sym, by))

    def write(self, sym, by=None):
        if sym is not None:
            self.writes.setdefault(id(sym), (sym, by))


def effects(e: A.Node, calls: dict) -> Effects:
    """The reads and writes of `e`, a called function's globals included (`calls`:
    id(FunctionInfo) -> its Effects on globals)."""
    fx = Effects()
    for n in e.walk():
        if isinstance(n, A.Ident) and isinstance(n.sym, Symbol):
            fx.read(n.sym)
        elif isinstance(n, A.Assign):
            fx.write(root(n.target))
        elif isinstance(n, (A.Unary, A.Postfix)) and n.op in ("++", "--"):
            fx.write(root(n.operand))
        elif isinstance(n, A.Call) and isinstance(n.fn, FunctionInfo):
            who = f"{n.name}()"
            for a, q in zip(n.args, n.fn.param_quals):
                if q != "in":
                    fx.write(root(a), who)
            inner = calls.get(id(n.fn))
            if inner is not None:
                for sym, _ in inner.reads.values():
                    fx.read(sym, who)
                for sym, _ in inner.writes.values():
                    fx.write(sym, who)
        elif isinstance(n, A.Call) and n.fn == "builtin" and n.name in OUT_PARAMS:
            for i in OUT_PARAMS[n.name]:  # the one table of builtins' out parameters
                if i < len(n.args):
                    fx.write(root(n.args[i]), f"{n.name}()")
    return fx


def globals_only(fx: Effects) -> Effects:
    out = Effects()
    out.reads = {k: v for k, v in fx.reads.items() if v[0].kind == "global"}
    out.writes = {k: v for k, v in fx.writes.items() if v[0].kind == "global"}
    return out


def function_effects(unit: A.Unit) -> dict:
    """Each function's reads and writes of file-scope variables, through its calls."""
    fns = [d for d in unit.decls if isinstance(d, A.FunctionDef) and d.body is not None]
    calls: dict = {}
    while True:  # to a fixed point: a call's effects grow as its callee's do
        new = {id(f.info): globals_only(effects(f.body, calls)) for f in fns}
        if shape(new) == shape(calls):
            return new
        calls = new


def shape(calls: dict) -> dict:
    return {k: (set(v.reads), set(v.writes)) for k, v in calls.items()}


def read_somewhere(unit: A.Unit) -> set:
    """Variables whose value is read: anything but the target of a plain assignment or
    an `out` argument."""
    skip = set()
    for d in unit.decls:
        for n in d.walk():
            if isinstance(n, A.Assign) and n.op == "=" and isinstance(n.target, A.Ident):
                skip.add(id(n.target))
            elif isinstance(n, A.Call) and isinstance(n.fn, FunctionInfo):
                for a, q in zip(n.args, n.fn.param_quals):
                    if q == "out" and isinstance(a, A.Ident):
                        skip.add(id(a))
    return {id(n.sym) for d in unit.decls for n in d.walk()
            if isinstance(n, A.Ident) and n.sym is not None and id(n) not in skip}


def conflict(left: Effects, right: Effects, live: set):
    """(variable, who writes it, how) where the two sides' order matters, or None."""
    for a, b in ((left, right), (right, left)):
        for key, (sym, by) in a.writes.items():
            if key not in live:
                continue
            if key in b.writes:
                return sym, by or b.writes[key][1], "written twice"
            if key in b.reads:
                return sym, by, "read and written"
    return None


def check(unit: A.Unit) -> None:
    calls = function_effects(unit)
    live = read_somewhere(unit)
    for d in unit.decls:
        for n in d.walk():
            if isinstance(n, A.Binary) and n.op not in ("&&", "||"):
                found = conflict(effects(n.left, calls), effects(n.right, calls), live)
                if found is not None:
                    raise refusal(n, *found)
            elif isinstance(n, A.Call) and len(n.args) > 1:
                arguments(n, calls)
                copied_back(n)
            elif isinstance(n, A.Assign):
                assignment(n, calls, live)


def assignment(n: A.Assign, calls: dict, live: set) -> None:
    """What an assignment's target reads beside its value (an index; for a compound one,
    `a *= f()`, the variable's own value) the value must not write: the two are
    unsequenced (§5.9). The value reading the target is fine: the store comes after."""
    reads = {}
    t = n.target
    while isinstance(t, (A.Member, A.Index, A.Paren)):
        if isinstance(t, A.Index):
            reads.update(effects(t.index, calls).reads)
        t = t.inner if isinstance(t, A.Paren) else t.base
    sym = root(n.target)
    if n.op != "=" and sym is not None:
        reads[id(sym)] = (sym, None)
    for key, (written, by) in effects(n.value, calls).writes.items():
        if key in reads and key in live:
            raise refusal(n, written, by, "read by the assignment's target and written")


def bare_reads(e: A.Expr) -> dict:
    """The variables `e` reads as values: not an out or inout argument, whose value a
    call takes in its turn, nor an assignment's target."""
    skip = set()
    for n in e.walk():
        if isinstance(n, A.Assign):
            skip.add(id(n.target))
        elif isinstance(n, A.Call) and isinstance(n.fn, FunctionInfo):
            skip |= {id(a) for a, q in zip(n.args, n.fn.param_quals) if q != "in"}
    return {id(n.sym): n.sym for n in e.walk() if isinstance(n, A.Ident)
            and isinstance(n.sym, Symbol) and id(n) not in skip}


def arguments(call: A.Call, calls: dict) -> None:
    """A call's (or constructor's) arguments run left to right (§6.1.1), but Mesa reads
    a variable an argument names after a call in a later argument that writes it:
    `vec2(g, tick())` took tick()'s g (the WGSL port, left to right, did not). An
    argument's read before a later argument's write is refused; a write before a read
    agrees everywhere, and `vec2(next(s), next(s))` (inout) is left to right in Mesa."""
    for i, a in enumerate(call.args[:-1]):
        reads = bare_reads(a)
        for b in call.args[i + 1:]:
            for key, (sym, by) in effects(b, calls).writes.items():
                if key in reads:
                    who = f"by {by} " if by else ""
                    raise FormaError(
                        f"non-portable: '{sym.name}' is read in one argument of {call.name}() "
                        f"and written {who}in a later one: GLSL ES evaluates them left to "
                        "right (§6.1.1), Mesa reads it after the write; split it into "
                        "statements", pos=a.pos)


def copied_back(call: A.Call) -> None:
    """Two out/inout arguments of a call that may name one place (`f(x, x)`, `g(w, w.x)`,
    `h(a[i], a[j])`): "the order in which output parameters are copied back to the caller
    is undefined" (§6.1.1), so the place's value after the call is the implementation's.
    Places provably apart (`a[0]` and `a[1]`, `w.x` and `w.y`, two fields) pass."""
    if not isinstance(call.fn, FunctionInfo):
        return  # a builtin has one out parameter at most (modf, frexp)
    outs = [a for a, q in zip(call.args, call.fn.param_quals) if q != "in"]
    for i, a in enumerate(outs):
        sym = root(a)
        for b in outs[i + 1:]:
            if sym is not None and sym is root(b) and overlap(path(a), path(b)):
                raise FormaError(
                    f"non-portable: '{sym.name}' is written back by two out/inout arguments "
                    f"of {call.name}(), and GLSL ES leaves the order they are copied back "
                    "in undefined (§6.1.1); pass one of them a copy", pos=b.pos)


COMPONENTS = {c: i for names in ("xyzw", "rgba", "stpq") for i, c in enumerate(names)}


def path(e: A.Expr) -> list:
    """An lvalue's steps from its variable out: ("c", components) of a vector, ("f",
    name) of a struct, ("i", the constant index or None)."""
    steps = []
    while isinstance(e, (A.Member, A.Index, A.Paren)):
        if isinstance(e, A.Paren):
            e = e.inner
            continue
        if isinstance(e, A.Member):
            vector = e.base.ty is not None and e.base.ty.is_vector
            steps.append(("c", frozenset(COMPONENTS.get(c) for c in e.name)) if vector
                         else ("f", e.name))
        else:
            known = isinstance(e.index, A.Literal) and e.index.text.isdigit()
            steps.append(("i", int(e.index.text) if known else None))
        e = e.base
    return steps[::-1]


def overlap(p: list, q: list) -> bool:
    """Whether two paths from one variable may name a common place."""
    for s, t in zip(p, q):
        if s[0] != t[0]:
            return True  # v[1] beside v.y: not told apart
        if s[0] == "f" and s[1] != t[1]:
            return False
        if s[0] == "c" and not s[1] & t[1]:
            return False
        if s[0] == "i" and None not in (s[1], t[1]) and s[1] != t[1]:
            return False
    return True  # one is the other, or holds it


def refusal(n: A.Node, sym, by, how: str) -> FormaError:
    who = f" by {by}" if by else ""
    return FormaError(f"non-portable: '{sym.name}' is {how}{who} in one expression, whose "
                      "order GLSL ES leaves undefined (§5.9); split it into statements",
                      pos=n.pos)
