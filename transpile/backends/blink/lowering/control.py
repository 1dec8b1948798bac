"""switch and do-while as the loops and ifs public kernels use (table.EVIDENCE marks
switch, case, default and do UNVERIFIED: no public BlinkScript kernel has one).

A switch whose every case but the last ends in its one `break` (or a return or a
continue) is an if-chain; the
value is read once, before it (into a temporary unless it is a plain variable):

    switch (m) {                        if (m == 1 || m == 2) {
    case 1: case 2: a(); break;   ->        a();
    default: c(); break;                } else if (m == 3) {
    case 3: b(); break;                     b();
    }                                   } else {
                                            c();
                                        }

Any other (a case that falls into the next, a break inside an if) runs once inside a
`while (true)` that its breaks leave: each case's statements run where the value
matches or a case before them fell through, default's where no case value matches, in
the written order. A `continue` of an enclosing loop becomes a flag set before the
break, tested after the loop.

`do S while (c);` is `while (true) { S  if (!(c)) break; }`; where S continues, S runs
inside a `while (true)` of its own, which its continue leaves (to the test) and its
break leaves with a flag set, so the outer loop's break follows.
"""
from __future__ import annotations

from .... import ast as A
from ....errors import FormaError
from ....types import BOOL
from ....passes.base import Namer, copy_expr, decl_stmt, ident, is_simple
from .single_exit import lit

LOOPS = (A.For, A.While, A.DoWhile)


def true() -> A.Literal:
    return lit("bool", "true", BOOL)


def jumps(s, kind) -> list:
    """The `break`s or `continue`s in `s` that leave it (none inside a loop of its own)."""
    if isinstance(s, kind):
        return [s]
    if s is None or isinstance(s, LOOPS):
        return []
    kids = s.stmts if isinstance(s, A.Block) else [s.then, s.other] if isinstance(s, A.If) else []
    return [j for k in kids for j in jumps(k, kind)]


def replace_jumps(s, kind, make):
    """`s` with each of its leaving `break`s or `continue`s replaced by make()."""
    if isinstance(s, kind):
        new = make()
        new.comments, new.trailing = s.comments, s.trailing
        return new
    if isinstance(s, A.Block):
        s.stmts = [replace_jumps(k, kind, make) for k in s.stmts]
    elif isinstance(s, A.If):
        s.then = replace_jumps(s.then, kind, make)
        s.other = replace_jumps(s.other, kind, make) if s.other is not None else None
    return s


def flagged(name: str, then) -> A.Block:
    """`{ name = true; break; }`: a jump carried out of a loop that runs once."""
    set_ = A.ExprStmt(A.Assign("=", ident(name, BOOL), true(), ty=BOOL))
    return A.Block([set_, then()], inline=True)


def once(stmts: list) -> A.While:
    """`while (true) { stmts  break; }`: the statements, which a break leaves."""
    return A.While(true(), A.Block(stmts + [A.Break()]))


def escape(stmts: list, kind, namer: Namer, what) -> list:
    """Statements about to run inside a loop of their own: each of their `kind` jumps
    (which leave an enclosing loop) set a flag and break; after it, `what` is done."""
    block = A.Block(stmts)
    if not jumps(block, kind):
        return [once(block.stmts)]
    flag = namer.fresh("jump")
    block = replace_jumps(block, kind, lambda: flagged(flag, A.Break))
    after = A.If(ident(flag, BOOL), what(), same_line=True)
    return [decl_stmt(flag, BOOL, lit("bool", "false", BOOL)), once(block.stmts), after]


class Control:
    def __init__(self, namer: Namer):
        self.namer = namer

    def stmts(self, stmts: list) -> list:
        out = []
        for s in stmts:
            new = self.stmt(s)
            if isinstance(new, list):
                if new and new[0] is not s:
                    new[0].comments, new[0].blank = s.comments + new[0].comments, s.blank
                out.extend(new)
            else:
                out.append(new)
        return out

    def sub(self, s):
        new = self.stmt(s) if s is not None else None
        return A.Block(new, pos=s.pos) if isinstance(new, list) else new

    def stmt(self, s):
        if isinstance(s, A.Block):
            s.stmts = self.stmts(s.stmts)
        elif isinstance(s, A.If):
            s.then, s.other = self.sub(s.then), self.sub(s.other)
        elif isinstance(s, (A.For, A.While)):
            s.body = self.sub(s.body)
        elif isinstance(s, A.DoWhile):
            return self.do_while(s)
        elif isinstance(s, A.Switch):
            return self.switch(s)
        return s

    # ---- do-while --------------------------------------------------------------------
    def do_while(self, s: A.DoWhile) -> A.While:
        body = self.sub(s.body)
        stmts = body.stmts if isinstance(body, A.Block) else [body]
        # what a continue must still run (passes/sequence.py's `continuing` block: a for
        # step or a do-while test with side effects) stands after S's own loop
        tail = stmts[-1:] if stmts and getattr(stmts[-1], "continuing", False) else []
        stmts = stmts[:len(stmts) - len(tail)]
        if jumps(A.Block(stmts), A.Continue):  # S in a loop of its own, which continue leaves
            stmts = escape(stmts, A.Break, self.namer, A.Break)
            inner = next(x for x in stmts if isinstance(x, A.While))
            replace_jumps(inner.body, A.Continue, A.Break)
        test = A.If(A.Unary("!", A.Paren(s.cond, ty=BOOL), ty=BOOL, pos=s.cond.pos), A.Break(),
                    same_line=True, pos=s.cond.pos)
        if any(isinstance(x, A.DeclStmt) for x in stmts):  # the test reads no name S declares
            stmts = [A.Block(stmts, pos=s.body.pos)]
        loop = A.While(true(), A.Block(stmts + tail + [test], pos=s.pos), pos=s.pos)
        loop.comments, loop.blank, loop.trailing = s.comments, s.blank, s.trailing
        return loop

    # ---- switch ----------------------------------------------------------------------
    def switch(self, s: A.Switch) -> list:
        cases = segments(self.stmts(s.body.stmts))
        check_scopes(cases)
        plain = is_plain(cases)
        value, head = s.expr, []
        if not (isinstance(value, A.Literal) or (plain and is_simple(value))):
            name = self.namer.fresh("case")
            head = [decl_stmt(name, value.ty, value, s.pos, self.namer)]
            value = ident(name, value.ty, s.pos, self.namer)
        every = [v for labels, _ in cases for v in labels if v is not None]
        tests = [test(value, labels, every) for labels, _ in cases]
        if plain:
            return head + [chain(cases, tests)]
        return head + self.fallen(cases, tests)

    def fallen(self, cases, tests) -> list:
        """Each case's statements where the value matches it or a case before fell in."""
        fell = self.namer.fresh("fell")
        body = []
        for (labels, stmts), t in zip(cases, tests):
            set_ = A.ExprStmt(A.Assign("=", ident(fell, BOOL), true(), ty=BOOL))
            cond = A.Binary("||", ident(fell, BOOL), t, ty=BOOL)
            body.append(A.If(cond, A.Block([set_] + stmts)))
        return [decl_stmt(fell, BOOL, lit("bool", "false", BOOL))] + escape(
            body, A.Continue, self.namer, A.Continue)


def segments(stmts: list) -> list:
    """[(labels, statements)]: each run of case labels and the statements after it;
    a label None is `default`."""
    out = []
    for s in stmts:
        if isinstance(s, A.Case):
            if not out or out[-1][1]:
                out.append(([], []))
            out[-1][0].append(s.value)
        elif out:
            out[-1][1].append(s)
    return out


def check_scopes(cases) -> None:
    """A switch's body is one scope: a variable a case declares is seen by the cases
    after it. Each case here is a block of its own, so that is refused by name."""
    for i, (_, stmts) in enumerate(cases):
        declared = {id(x.sym) for s in stmts if isinstance(s, A.DeclStmt)
                    for x in s.decl.declarators}
        for _, later in cases[i + 1:]:
            for n in (n for s in later for n in s.walk()):
                if isinstance(n, A.Ident) and id(n.sym) in declared:
                    raise FormaError(f"'{n.name}' is declared in one case of a switch and used "
                                     "in a later one: declare it before the switch", pos=n.pos)


def is_plain(cases) -> bool:
    """No case falls into the next: each but the last ends in a break, return or
    continue, and its only break is its last statement."""
    for k, (_, stmts) in enumerate(cases):
        ends = bool(stmts) and isinstance(stmts[-1], (A.Break, A.Return, A.Continue))
        inner = jumps(A.Block(stmts[:-1] if ends else stmts), A.Break)
        if inner or (not ends and k < len(cases) - 1):
            return False
    return True


def test(value, labels, every) -> A.Expr:
    """The value matches one of the labels; with default among them, it matches none of
    the other cases' values (which takes in this case's own)."""
    def joined(op, parts):
        out = parts[0]
        for p in parts[1:]:
            out = A.Binary(op, out, p, ty=BOOL)
        return out
    if None in labels:
        others = [v for v in every if not any(v is w for w in labels)]
        if not others:
            return true()
        return A.Paren(joined("&&", [A.Binary("!=", copy_expr(value), copy_expr(v), ty=BOOL)
                                     for v in others]), ty=BOOL)
    return joined("||", [A.Binary("==", copy_expr(value), copy_expr(v), ty=BOOL) for v in labels])


def chain(cases, tests) -> A.Stmt:
    """if / else if / else: default last, each case's statements without their break."""
    order = sorted(range(len(cases)), key=lambda k: None in cases[k][0])
    out = None
    for k in reversed(order):
        labels, stmts = cases[k]
        ends = bool(stmts) and isinstance(stmts[-1], A.Break)
        body = A.Block(stmts[:-1] if ends else stmts)
        if None in labels and out is None:
            out = body if body.stmts else None  # an empty default: no else
        else:
            out = A.If(tests[k], body, out)
    return out if out is not None else A.Block([])


def run(decls: list, namer: Namer) -> list:
    c = Control(namer)
    for d in decls:
        if isinstance(d, A.FunctionDef) and d.body is not None:
            c.stmt(d.body)
    return decls
