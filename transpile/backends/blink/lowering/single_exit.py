"""Single exit: every function ends in its one return.

Blink 17.1 drops a conditional early return from a called function while "Vectorize on
CPU" is on (the node default), with no warning (measured with the published port).
A function whose only return is its last statement is left as written. Any other is
rewritten as the loop that runs once:

    T f(...) {                       T f(...) {
        ...                              T forma_r0;
        if (c) return a;     ->          bool forma_ret0 = false;
        ...                              for (int forma_once0 = 0; forma_once0 < 1; forma_once0++) {
        return b;                            ...
    }                                        if (c) { forma_r0 = a; forma_ret0 = true; break; }
                                             ...
                                             forma_r0 = b; forma_ret0 = true; break;
                                         }
                                         return forma_r0;
                                     }

A `return` inside an inner loop or a switch breaks out of that one; the flag then
carries it out of every enclosing loop and switch up to the loop that runs once.
"""
from __future__ import annotations

from .... import ast as A
from ....types import BOOL, INT, Type
from ....passes.base import Namer, decl_stmt, falls_off, ident, note


def returns(node) -> list:
    return [n for n in node.walk() if isinstance(n, A.Return)]


def is_single_exit(fn: A.FunctionDef) -> bool:
    rs = returns(fn.body)
    if not rs:
        return True
    return len(rs) == 1 and fn.body.stmts and fn.body.stmts[-1] is rs[0]


def lit(kind: str, text: str, ty: Type) -> A.Literal:
    return A.Literal(kind, text, ty=ty, const=True)


ZERO = {"float": "0.0", "int": "0", "uint": "0u", "bool": "false"}


def zero(t: Type) -> A.Expr | None:
    """A scalar's or vector's zero (None for another type)."""
    if t.array is not None or not (t.is_scalar or t.is_vector) or t.scalar not in ZERO:
        return None
    z = lit(t.scalar, ZERO[t.scalar], Type(t.scalar))
    return z if t.is_scalar else A.Call(t.name, [z], ty=t, fn="ctor")


class Exit:
    def __init__(self, fn: A.FunctionDef, namer: Namer):
        self.ret_type = fn.info.ret
        self.result = namer.fresh("r") if self.ret_type.name != "void" else None
        self.flag = namer.fresh("ret")
        self.once = namer.fresh("once")
        self.namer = namer  # the result is one variable everywhere (lowering/members.py)

    def on_return(self, r: A.Return) -> A.Block:
        stmts = []
        if r.value is not None:
            stmts.append(A.ExprStmt(A.Assign("=", ident(self.result, self.ret_type, namer=self.namer), r.value,
                                             ty=self.ret_type)))
        stmts.append(A.ExprStmt(A.Assign("=", ident(self.flag, BOOL), lit("bool", "true", BOOL),
                                         ty=BOOL)))
        stmts.append(A.Break())
        b = A.Block(stmts, inline=True, pos=r.pos)
        b.comments, b.trailing, b.blank = r.comments, r.trailing, r.blank
        return b

    def carry(self) -> A.If:
        """After a loop or switch that returned inside: leave the enclosing one too."""
        return A.If(ident(self.flag, BOOL), A.Break(), same_line=True)

    def stmts(self, stmts: list) -> list:
        out = []
        for s in stmts:
            if isinstance(s, A.Return):  # in a block: its statements take its place
                spliced = self.on_return(s).stmts
                spliced[0].comments, spliced[0].blank = s.comments, s.blank
                spliced[-1].trailing = s.trailing
                out.extend(spliced)
                continue
            returned = isinstance(s, (A.For, A.While, A.DoWhile, A.Switch)) and returns(s)
            out.append(self.stmt(s))
            if returned:  # asked before the rewrite, which leaves no return behind
                out.append(self.carry())
        return out

    def stmt(self, s):
        if isinstance(s, A.Return):
            return self.on_return(s)
        if isinstance(s, A.Block):
            s.stmts = self.stmts(s.stmts)
        elif isinstance(s, A.If):
            s.then = self.stmt(s.then)
            if s.other is not None:
                s.other = self.stmt(s.other)
        elif isinstance(s, (A.For, A.While, A.DoWhile)):
            s.body = self.stmt(s.body)
        elif isinstance(s, A.Switch):
            s.body.stmts = self.stmts(s.body.stmts)
        return s

    def function(self, fn: A.FunctionDef):
        body = fn.body
        open_end = falls_off(body.stmts)
        loop_body = A.Block(self.stmts(body.stmts), end_comments=body.end_comments)
        i = ident(self.once, INT)
        loop = A.For(decl_stmt(self.once, INT, lit("int", "0", INT)),
                     A.Binary("<", i, lit("int", "1", INT), ty=BOOL),
                     A.Postfix("++", ident(self.once, INT), ty=INT), loop_body)
        loop.comments = [note("single exit: the loop that runs once (Blink drops a conditional "
                              "early return)")]
        head = []
        if self.result is not None:
            # where GLSL's end is reachable its value is undefined; C++ would read an
            # uninitialised variable there (any bits, run to run): a scalar or vector is 0
            start = zero(self.ret_type) if open_end else None
            head.append(decl_stmt(self.result, self.ret_type, start, namer=self.namer))
        head.append(decl_stmt(self.flag, BOOL, lit("bool", "false", BOOL)))
        tail = A.Return(ident(self.result, self.ret_type, namer=self.namer) if self.result else None)
        fn.body = A.Block(head + [loop, tail], pos=body.pos)


def run(decls: list, namer: Namer) -> list:
    for d in decls:
        if isinstance(d, A.FunctionDef) and d.body is not None and not is_single_exit(d):
            Exit(d, namer).function(d)
    return decls
