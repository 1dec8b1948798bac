"""Desktop GLSL's implicit conversions, written out on the tree for an ISF shader.

ISF hosts compile desktop GLSL, where an int or uint converts to a float (and an int to
a uint) wherever a float is wanted: `float x = 1;`, `v / uvec2(...)`, `pow(x, 2)`.
GLSL ES 3.00 has none, so the checker (transpile/typecheck.py) refuses each such place.
This checker, the same in all else, wraps the value there in the constructor desktop
GLSL applies (`float(1)`, `vec2(u)`), records where, and type-checks on: the plate
says explicitly what the host did implicitly.
"""
from __future__ import annotations

from .. import ast as A
from ..typecheck import Checker, binary_type
from ..types import FLOAT, UINT, Type, is_builtin, resolve_builtin, vec

RANK = {"int": 0, "uint": 1, "float": 2}  # desktop GLSL converts up this order only


def widened(t: Type, scalar: str) -> Type:
    if t.is_scalar:
        return FLOAT if scalar == "float" else UINT
    return vec(scalar, t.size)


class DesktopChecker(Checker):
    def __init__(self):
        super().__init__()
        self.conversions: list = []   # [(Pos, from type, to type)]
        self.typed: dict = {}         # id -> node: typed once (a parent re-asks its children)
        self.made: set = set()        # ids of the constructor calls written in

    def expr(self, e: A.Expr) -> Type:
        if id(e) in self.typed:
            return e.ty
        self.typed[id(e)] = e
        return super().expr(e)

    def wrap(self, e: A.Expr, to: Type) -> A.Expr:
        """e as `to` (a constructor call of it), when desktop GLSL converts e so."""
        t = e.ty
        if t is None or t == to or t.basic is None or to.basic is None or t.is_matrix \
                or t.array is not None or to.array is not None or t.size != to.size \
                or RANK.get(t.scalar, 9) >= RANK.get(to.scalar, -1):
            return e
        out = A.Call(to.name, [e], pos=e.pos)
        out.ty, out.fn, out.const = to, "ctor", e.const
        self.typed[id(out)] = out
        return out

    def commit(self, old: list, new: list) -> list:
        for a, b in zip(old, new):
            if a is not b:
                self.conversions.append((a.pos, a.ty, b.ty))
                self.made.add(id(b))
        return new

    def meet(self, a: A.Expr, b: A.Expr) -> list:
        """Two operands converted to the higher one's scalar type."""
        ra, rb = RANK.get(a.ty.scalar, 9), RANK.get(b.ty.scalar, 9)
        if ra < rb <= 2:
            return self.commit([a, b], [self.wrap(a, widened(a.ty, b.ty.scalar)), b])
        if rb < ra <= 2:
            return self.commit([a, b], [a, self.wrap(b, widened(b.ty, a.ty.scalar))])
        return [a, b]

    def var_decl(self, d: A.VarDecl, top: bool = False):
        for decl in d.declarators:
            if decl.init is not None:
                want = self.resolve_type(d.type, decl.array)
                self.expr(decl.init)
                decl.init = self.commit([decl.init], [self.wrap(decl.init, want)])[0]
        super().var_decl(d, top)

    def expr_Binary(self, e: A.Binary):
        lt, rt = self.expr(e.left), self.expr(e.right)
        if binary_type(e.op, lt, rt) is None:
            e.left, e.right = self.meet(e.left, e.right)
        return super().expr_Binary(e)

    def expr_Assign(self, e: A.Assign):
        lt, rt = self.expr(e.target), self.expr(e.value)
        want = lt if e.op == "=" or rt.basic is None or lt.basic is None else widened(rt, lt.scalar)
        e.value = self.commit([e.value], [self.wrap(e.value, want)])[0]
        return super().expr_Assign(e)

    def expr_Ternary(self, e: A.Ternary):
        self.expr(e.then), self.expr(e.other)
        e.then, e.other = self.meet(e.then, e.other)
        return super().expr_Ternary(e)

    def stmt_Return(self, s: A.Return):
        if s.value is not None:
            self.expr(s.value)
            s.value = self.commit([s.value], [self.wrap(s.value, self.current.ret)])[0]
        return super().stmt_Return(s)

    def expr_Call(self, e: A.Call):
        args = [self.expr(a) for a in e.args]
        if e.array_ctor is None and e.name in self.functions:
            if not any(info.params == args for info in self.functions[e.name]):
                for info in self.functions[e.name]:
                    conv = [self.wrap(a, p) for a, p in zip(e.args, info.params)]
                    if len(conv) == len(info.params) and [a.ty for a in conv] == info.params:
                        e.args = self.commit(e.args, conv)
                        break
        elif is_builtin(e.name) and self.lookup(e.name) is None and None not in args \
                and resolve_builtin(e.name, args) is None:
            conv = [self.wrap(a, widened(a.ty, "float")) if a.ty.scalar in ("int", "uint")
                    and not a.ty.is_matrix else a for a in e.args]
            if resolve_builtin(e.name, [a.ty for a in conv]) is not None:
                e.args = self.commit(e.args, conv)
        return super().expr_Call(e)


def comments(decls: list, checker: DesktopChecker) -> dict:
    """{id(declaration): [why]} for each declaration with a conversion written in."""
    out = {}
    for d in decls:
        n = sum(1 for x in d.walk() if id(x) in checker.made)
        if n:
            out[id(d)] = [f"{n} implicit conversion{'s' if n > 1 else ''} of desktop GLSL "
                          "(which ISF hosts compile) written out as constructors"]
    return out


def note(checker: DesktopChecker, file: str):
    """One note saying so, at the first conversion, or None."""
    from .source import Note
    if not checker.conversions:
        return None
    pos, a, b = min(checker.conversions, key=lambda c: (c[0].line, c[0].col))
    n = len(checker.conversions)
    return Note(file, pos, f"{n} implicit conversion{'s' if n > 1 else ''} (here {a} to {b}) that "
                "desktop GLSL makes and GLSL ES does not: written out as constructors, each "
                "declaration with one says so")
