"""GLSL's integer and boolean forms that C++ and Blink spell otherwise or lack.

- `a ^^ b` -> `a != b`: C++ has no logical xor; both bools are evaluated, as in GLSL
- `~v` of an int or uint vector -> `v ^ -1`: Blink documents bitwise operators on
  vectors (F 16.1), the emulation models the binary ones only, and xor with every bit
  set is the complement, bit for bit
- `sign(i)` of an int -> `int(sign(float(i)))`: Blink's sign is its maths function on
  floats (F 15.1); every int's sign survives the conversion exactly
- abs, sign, min, max and clamp of an int or uint vector -> the scalar form on each
  component (`ivec2(min(a.x, b.x), min(a.y, b.y))`): Blink's abs is abs(int), and its
  min/max/clamp on int vectors are undocumented; the scalar forms then become Blink's
  own (abs) or the forma_ int and uint helpers (passes/builtins.py, uint.py)
- min, max and clamp of a float vector, likewise: the forma_ float helpers return the
  operand that is not NaN, as GL and WGSL do, whatever Blink's own min does (table.py);
  smoothstep and exp2 of a float vector too, their helpers being float functions alone
  (table.FLOAT_PER_COMPONENT)
- the bit casts, roundEven, isnan and isinf of a vector expression: into a variable
  first, which passes/builtins.py then reads a component at a time
Each operand is evaluated once, in order, first, unless it is a variable or a
constructor whose components are its own scalars (or, where no statement can go
first, it has no side effect: then a component of it is read each time).
"""
from __future__ import annotations

from .... import ast as A
from ....types import FLOAT, INT, Type
from ....passes.base import Rewriter, copy_expr, is_simple, refuse
from ..table import BITCASTS, FLOAT_PER_COMPONENT, PER_COMPONENT_REFUSED, SCALAR_ONLY
from .order import has_effects

PER_COMPONENT = {"abs", "sign"} | FLOAT_PER_COMPONENT
BOUNDS = FLOAT_PER_COMPONENT  # of a float vector too
SCALAR_HELPED = BITCASTS | SCALAR_ONLY  # a scalar helper, a vector's a component at a time


def is_integer(t) -> bool:
    return t is not None and t.basic is not None and t.scalar in ("int", "uint")


def lit_int(n: int) -> A.Expr:
    one = A.Literal("int", str(abs(n)), ty=INT, const=True)
    return one if n >= 0 else A.Unary("-", one, ty=INT, const=True)


class Integers(Rewriter):
    target = "Blink"

    def rewrite(self, e):
        if isinstance(e, A.Binary) and e.op == "^^":
            return A.Binary("!=", e.left, e.right, ty=e.ty, pos=e.pos)
        if isinstance(e, A.Unary) and e.op == "~" and e.ty.is_vector:
            return A.Paren(A.Binary("^", e.operand, lit_int(-1), ty=e.ty, pos=e.pos), ty=e.ty)
        if isinstance(e, A.Call) and e.fn == "builtin" and e.name in SCALAR_HELPED and (
                e.ty.is_vector or e.args[0].ty.is_vector):
            # written a component at a time by passes/builtins, which takes variables
            # (inside ?: or && / ||, the temporary makes ifs of it: base.Rewriter.branching)
            if not self.can_hoist() and not all(simple_parts(a) for a in e.args):
                raise refuse(e, f"{e.name}() of a vector expression (give it a variable "
                             "first)", "Blink")
            e.args = [a if simple_parts(a) else self.temp(a, "arg") for a in e.args]
            return e
        if not (isinstance(e, A.Call) and e.fn == "builtin" and e.name in PER_COMPONENT):
            return e
        if e.ty.is_vector and e.ty.scalar == "float" and e.name in BOUNDS:
            return self.per_component(e)
        if not is_integer(e.ty):
            return e
        if e.ty.is_vector:
            return self.per_component(e)
        if e.name == "sign":
            as_float = A.Call("float", e.args, ty=FLOAT, fn="ctor", pos=e.pos)
            sign = A.Call("sign", [as_float], ty=FLOAT, fn="builtin", pos=e.pos)
            return A.Call("int", [sign], ty=INT, fn="ctor", pos=e.pos)
        return e

    def per_component(self, e: A.Call) -> A.Expr:
        args = [self.operand(e, a) for a in e.args]
        parts = [self.rewrite(A.Call(e.name, [part(a, i) for a in args], ty=Type(e.ty.scalar),
                                     fn="builtin", pos=e.pos)) for i in range(e.ty.size)]
        return A.Call(e.ty.name, parts, ty=e.ty, fn="ctor", pos=e.pos)

    def operand(self, e: A.Call, a: A.Expr) -> A.Expr:
        """An operand whose components can be read: itself if it is a variable or its own
        components; else a temporary; where none can be taken (a file-scope value, ?:),
        the expression itself, a component of it read each time, if reading it has no
        side effect."""
        if spelled(a) or is_simple(a):
            return a
        if self.can_hoist():
            return self.temp(a, "arg")
        if has_effects(a):
            raise refuse(e, PER_COMPONENT_REFUSED.format(name=e.name), "Blink")
        return a if isinstance(a, A.Paren) else A.Paren(a, ty=a.ty, pos=a.pos)


def spelled(a: A.Expr) -> bool:
    """vecN(x, y, z) of its own scalars, or vecN(s) of a simple one: component i is an
    argument, read once (the splat's is read N times, so it must be simple)."""
    return (isinstance(a, A.Call) and a.fn == "ctor" and a.ty.is_vector
            and all(x.ty == Type(a.ty.scalar) for x in a.args)
            and (len(a.args) == a.ty.size or (len(a.args) == 1 and is_simple(a.args[0]))))


def simple_parts(a: A.Expr) -> bool:
    """A variable, or a constructor of variables (vec3(uv, 1.5)), which the swizzle pass
    writes as its own scalars: passes/builtins.py reads its components as they are."""
    return is_simple(a) or (isinstance(a, A.Call) and a.fn == "ctor" and all(
        is_simple(x) for x in a.args))


def part(a: A.Expr, i: int) -> A.Expr:
    """Component i of an operand: a scalar stands for every component."""
    if not a.ty.is_vector:
        return copy_expr(a)
    if spelled(a):
        return copy_expr(a.args[i if len(a.args) > 1 else 0])
    if isinstance(a, A.Member) and a.base.ty.is_vector and len(a.name) == a.ty.size:
        return A.Member(copy_expr(a.base), a.name[i], ty=Type(a.ty.scalar), pos=a.pos)  # v.yx
    return A.Member(copy_expr(a), "xyzw"[i], ty=Type(a.ty.scalar), pos=a.pos)


def run(decls: list, namer) -> list:
    return Integers(namer).run(decls)
