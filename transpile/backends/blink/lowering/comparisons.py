"""GLSL's component-wise comparisons, where their boolean vector is consumed at once.

Blink documents no boolean vector (targets.md), so `lessThan(a, b)` has no Blink value
of its own; but libraries use it only to be consumed at once, and those uses carry:
- `vec4(lessThan(p, vec4(0.0)))` -> `float4(float(p.x < 0.0f), ...)` (webgl-noise's
  noise4D does exactly this);
- `any(lessThan(a, b))` / `all(...)` -> `(a.x < b.x) || ...` / `&& ...`;
- `not(...)` of one inside those, by negating the comparison;
- `a == b` and `a != b` of whole vectors, one bool in GLSL: `(a.x == b.x) && ...` and
  `(a.x != b.x) || ...`.
The operands are evaluated once (a temporary where they are not simple). A boolean
vector kept as a value travels as an int vector of 0 and 1 (lowering/booleans.py).
"""
from __future__ import annotations

from .... import ast as A
from ....passes.base import Rewriter, copy_expr, is_simple
from ....types import BOOL, Type

OPS = {"lessThan": "<", "lessThanEqual": "<=", "greaterThan": ">", "greaterThanEqual": ">=",
       "equal": "==", "notEqual": "!="}
NEGATED = {"<": ">=", "<=": ">", ">": "<=", ">=": "<", "==": "!=", "!=": "=="}
XYZW = "xyzw"


def comparison(e) -> tuple | None:
    """(op, a, b) of lessThan & co., through any not()."""
    if isinstance(e, A.Call) and e.fn == "builtin":
        if e.name in OPS:
            return OPS[e.name], e.args[0], e.args[1]
        if e.name == "not":
            inner = comparison(e.args[0])
            if inner is not None:
                return NEGATED[inner[0]], inner[1], inner[2]
    return None


class Comparisons(Rewriter):
    target = "Blink"

    def rewrite(self, e):
        if isinstance(e, A.Binary) and e.op in ("==", "!=") and e.left.ty is not None \
                and e.left.ty.is_vector:
            return self.reduce("&&" if e.op == "==" else "||", e.op, e.left, e.right)
        if isinstance(e, A.Call) and len(e.args) == 1:
            c = comparison(e.args[0])
            if c is not None and e.fn == "ctor" and e.ty.is_vector:
                return self.construct(e, *c)
            if c is not None and e.fn == "builtin" and e.name in ("any", "all"):
                return self.reduce("||" if e.name == "any" else "&&", *c)
        return e

    def parts(self, op, a, b) -> list:
        ca, cb = self.split(a), self.split(b)
        return [A.Binary(op, x, y, ty=BOOL) for x, y in zip(ca, cb)]

    def split(self, e) -> list:
        """A vector's components, each read once: a constructor's own scalars (a splat's
        where it is simple), so `notEqual(u, uvec3(0u))` needs no temporary, which
        inside && / || or ?: could not be taken; else the vector once, then its members."""
        if isinstance(e, A.Call) and e.fn == "ctor" and all(
                a.ty == Type(e.ty.scalar) for a in e.args):
            if len(e.args) == e.ty.size:
                return e.args
            if len(e.args) == 1 and is_simple(e.args[0]):
                return [copy_expr(e.args[0]) for _ in range(e.ty.size)]
        e = self.once(e)
        return [self.comp(e, i) for i in range(e.ty.size)]

    def comp(self, e, i):
        return A.Member(copy_expr(e), XYZW[i], ty=Type(e.ty.scalar), pos=e.pos)

    def construct(self, e: A.Call, op, a, b) -> A.Call:
        scalar = Type(e.ty.scalar)
        e.args = [A.Call(scalar.name, [p], ty=scalar, fn="ctor", pos=e.pos) for p in self.parts(op, a, b)]
        return e

    def reduce(self, join, op, a, b) -> A.Expr:
        parts = self.parts(op, a, b)
        out = A.Paren(parts[0], ty=BOOL)
        for p in parts[1:]:
            out = A.Binary(join, out, A.Paren(p, ty=BOOL), ty=BOOL)
        return A.Paren(out, ty=BOOL)


def run(decls: list, namer) -> list:
    return Comparisons(namer).run(decls)
