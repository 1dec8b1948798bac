"""Carry uint as int with exact uint32 semantics (Foundry documents no unsigned type,
though a public kernel uses uint: obulka/blink_raymarch random.h; table.TYPES).

The same 32 bits mean the same thing under +, -, *, &, |, ^, ~ and << when signed
arithmetic wraps (assumed of Blink; the harness compiles with -fwrapv). What differs
for an unsigned value becomes a `forma_` helper:
- `a >> b`  -> forma_shr(a, b): an arithmetic shift, masked to be logical
- `a / b`, `a % b` -> forma_udiv, forma_umod: unsigned division out of signed parts
- `a < b` (and >, <=, >=) -> forma_ult(a, b): order with the sign bits flipped
- `float(u)` -> forma_u2f(u): lifted into [0, 2^32), rounded once as GLSL rounds
- `uint(f)`  -> forma_f2u(f)
- a literal of 2^31 and above is written as the int with its bits: 0x846ca68bu ->
  (-2073254261), so it neither overflows nor has an unsigned type.
uvecN values are carried as intN: + - * & | ^ << and == != on the whole vector as they
are (the same bits), >> / % component by component through the helpers; an ordering
comparison of whole uvecN (a boolean vector) is refused by name and line.
"""
from __future__ import annotations

from .... import ast as A
from ....typecheck import int_literal_value
from ....types import BOOL, FLOAT, Type
from ....passes.base import Rewriter, copy_expr, refuse
from ..table import READS_BITS

HELPER = {">>": "forma_shr", "/": "forma_udiv", "%": "forma_umod"}
ORDER = {"<": (False, False), ">": (True, False), "<=": (True, True), ">=": (False, True)}


def is_uint(t) -> bool:
    return t is not None and t.basic is not None and t.scalar == "uint"


def helper(name: str, args: list, ty: Type, pos=None) -> A.Call:
    return A.Call(name, args, ty=ty, fn="helper", pos=pos)


def int_text(v: int, text: str) -> A.Expr:
    """A uint32 value as an int literal with the same bits."""
    if v < 2 ** 31:
        digits = text.rstrip("uU")
        return A.Literal("int", digits, ty=Type("uint"), const=True)
    s = v - 2 ** 32
    body = "(-2147483647 - 1)" if s == -2 ** 31 else f"({s})"
    return A.Literal("int", body, ty=Type("uint"), const=True)


# min, max and clamp compare, so a uint's need the unsigned order (forma_ult)
UNSIGNED = {"min": "forma_umin", "max": "forma_umax", "clamp": "forma_uclamp"}


class Uint(Rewriter):
    def rewrite(self, e):
        if isinstance(e, A.Literal) and e.kind == "uint":
            out = int_text(int_literal_value(e.text), e.text)
            out.pos = e.pos
            return out
        if isinstance(e, A.Binary):
            return self.binary(e)
        if isinstance(e, A.Assign) and e.op[:-1] in HELPER and is_uint(e.target.ty):
            e.target = self.indexed_once(e.target)  # read and written: `a[t].x = f(a[t].x, v)`
            op = e.op[:-1]
            if e.target.ty.is_vector:  # a uvecN: the helper on each component
                value = self.per_component(A.Binary(op, copy_expr(e.target), e.value, ty=e.ty, pos=e.pos))
            else:
                value = helper(HELPER[op], [copy_expr(e.target), e.value], e.ty, e.pos)
            return A.Assign("=", e.target, value, ty=e.ty, pos=e.pos)
        if isinstance(e, A.Call) and e.fn == "ctor" and e.ty.basic and len(e.args) == 1:
            a = e.args[0]
            if e.ty == FLOAT and is_uint(a.ty) and a.ty.is_scalar:
                return helper("forma_u2f", [a], FLOAT, e.pos)
            if e.ty == Type("uint") and a.ty == FLOAT:
                return helper("forma_f2u", [a], e.ty, e.pos)
        if isinstance(e, A.Call) and e.fn == "builtin" and any(is_uint(a.ty) for a in e.args):
            if e.name in READS_BITS:  # they read the 32 bits, which the int carries
                return e
            if e.name in UNSIGNED and all(a.ty.is_scalar for a in e.args):
                return helper(UNSIGNED[e.name], e.args, e.ty, e.pos)
            raise refuse(e, f"{e.name}() of a uint", "Blink")
        return e

    def per_component(self, e: A.Binary) -> A.Expr:
        """>>, / and % on a whole uvecN: the helper on each component, operands once."""
        ty = e.left.ty if e.left.ty.is_vector else e.right.ty
        a, b = self.once(e.left), self.once(e.right)

        def comp(x, i):
            if not x.ty.is_vector:
                return copy_expr(x)
            return A.Member(copy_expr(x), "xyzw"[i], ty=Type("uint"), pos=x.pos)
        parts = [helper(HELPER[e.op], [comp(a, i), comp(b, i)], Type("uint"), e.pos)
                 for i in range(ty.size)]
        return A.Call(ty.name, parts, ty=ty, fn="ctor", pos=e.pos)

    def binary(self, e: A.Binary) -> A.Expr:
        l, r = e.left.ty, e.right.ty
        if not (is_uint(l) or is_uint(r)):
            return e
        if e.op == ">>" and not is_uint(l):
            return e  # an int shifted by a uint shifts arithmetically, as the int's own
        if (l.is_vector or r.is_vector) and e.op in HELPER:
            return self.per_component(e)
        if (l.is_vector or r.is_vector) and e.op in ORDER:
            raise refuse(e, f"'{e.op}' on a whole {l if l.is_vector else r} (a boolean vector)",
                         "Blink")
        if l.is_vector or r.is_vector:
            return e  # + - * & | ^ << and == != mean the same on the int vector's bits
        if e.op in HELPER:
            return helper(HELPER[e.op], [e.left, e.right], e.ty, e.pos)
        if e.op in ORDER:
            swap, negate = ORDER[e.op]
            args = [e.right, e.left] if swap else [e.left, e.right]
            out = helper("forma_ult", args, BOOL, e.pos)
            return A.Unary("!", out, ty=BOOL, pos=e.pos) if negate else out
        return e


def run(decls: list, namer) -> list:
    return Uint(namer).run(decls)
