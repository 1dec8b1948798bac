"""Integer constant expressions WGSL's const evaluation refuses and GLSL defines.

WGSL evaluates an expression of literals when it compiles and refuses one whose value
leaves i32 or u32 (W 8.1: `1 << 31`, `2147483647 + 1`, `uint(-1)`), where GLSL ES
3.00 keeps the low 32 bits (4.1.3; 5.4.1 for the conversions). Such an expression is
written as its 32-bit value (the writer spells an int past 2^31 - 1 as bitcast<i32>);
one GLSL leaves undefined (a shift by 32 or more, INT_MIN / -1, which trapped the
machine here) is refused by name, as is a float one WGSL evaluates past f32's range or
outside a builtin's domain (1.0 / 0.0, sqrt(-1.0)). Expressions in range are left as
written; a negative `%` (GLSL leaves its sign undefined) too. Integer vectors of literals
likewise, component by component, and a component of one (`ivec4(28, 39).y`, `K[1]`), which naga
evaluates too.
"""
from __future__ import annotations

import math

import numpy as np

from ... import ast as A
from ...passes.base import Rewriter, copy_expr, refuse
from ...typecheck import int_literal_value
from ...types import Type
from . import table

T = table.NAME
BITS = {"int": (-2 ** 31, 2 ** 31 - 1), "uint": (0, 2 ** 32 - 1)}


class Undefined(Exception):
    """GLSL leaves the value undefined: the reason, for a refusal."""


class _Skip(Exception):
    """Not folded: left as written."""


def wrap(v: int, scalar: str) -> int:
    v &= 0xFFFFFFFF
    return v - 2 ** 32 if scalar == "int" and v >= 2 ** 31 else v


def scalar_of(e) -> str | None:
    t = e.ty
    return t.scalar if t is not None and t.is_scalar and t.scalar in BITS else None


def value(e, out: list):
    """(exact, wrapped) value of an integer expression of literals, or None; `out`
    collects whether any step left its type's range."""
    s = scalar_of(e)
    if s is None:
        return None
    if isinstance(e, A.Literal):
        v = int_literal_value(e.text.rstrip("uU"))
        return v, wrap(v, s)
    if isinstance(e, A.Paren):
        return value(e.inner, out)
    if isinstance(e, A.Ident):
        sym = e.sym
        decl = getattr(sym, "decl", None)
        if getattr(sym, "kind", None) == "const" and isinstance(decl, A.Declarator) \
                and decl.init is not None:
            got = value(decl.init, [])
            return None if got is None else (got[1], got[1])
        return None
    if isinstance(e, (A.Member, A.Index)):
        return component(e, out)
    if isinstance(e, A.Unary) and e.op in ("-", "~", "+"):
        got = value(e.operand, out)
        if got is None:
            return None
        x, w = got
        if e.op == "~":  # never past the type: the complement of its 32 bits
            return checked(wrap(~w, s), ~w, s, out)
        f = (lambda v: -v) if e.op == "-" else (lambda v: v)
        return checked(f(x), f(w), s, out)
    if isinstance(e, A.Call) and e.fn == "builtin" and e.name in UNARY and len(e.args) == 1:
        got = value(e.args[0], out)  # abs(INT_MIN) is INT_MIN in 32 bits
        f = UNARY[e.name]
        return None if got is None else checked(f(got[0]), f(got[1]), s, out)
    if isinstance(e, A.Call) and e.fn == "builtin" and e.name in PICKS and \
            len(e.args) == PICKS[e.name][0]:
        got = [value(a, out) for a in e.args]
        if any(g is None for g in got):
            return None
        v = PICKS[e.name][1](*(w for _, w in got))  # one of its 32-bit arguments
        return v, v
    if isinstance(e, A.Ternary) and picked(e) is not None:  # naga's select of constants
        return value(e.then if picked(e) else e.other, out)
    if isinstance(e, A.Call) and e.fn == "ctor" and len(e.args) == 1:
        floats = float_components(e.args[0])
        if floats is not None and len(floats) == 1:  # int(1.5 + 30.0): naga evaluates it
            return converted(floats[0], s, out)
        got = value(e.args[0], out)
        return None if got is None else checked(got[0], got[1], s, out)
    if isinstance(e, A.Binary) and e.op in ("+", "-", "*", "/", "%", "<<", ">>", "&", "|", "^"):
        a, b = value(e.left, out), value(e.right, out)
        if a is None or b is None:
            return None
        wrapped = binary(e.op, a[1], b[1], s)  # refuses what GLSL leaves undefined first
        amount = b[1] if e.op in ("<<", ">>") else b[0]
        return checked(binary(e.op, a[0], amount, s, exact=True), wrapped, s, out)
    return None


LETTER = {c: i % 4 for i, c in enumerate("xyzwrgbastpq")}


OWN: set = set()  # id() of the port's own declarators, while run() folds


def truth(e):
    """A bool literal's value, or a constant's the port declares: True, False or None
    (a feature switch is declared apart, for its user to edit: never folded)."""
    if isinstance(e, A.Paren):
        return truth(e.inner)
    decl = getattr(getattr(e, "sym", None), "decl", None)
    if isinstance(e, A.Ident) and getattr(e.sym, "kind", None) == "const" and \
            id(decl) in OWN and decl.init is not None:
        return truth(decl.init)
    if isinstance(e, A.Literal) and e.kind == "bool":
        return e.text == "true"
    return None


FORCED: dict = {}  # id() of a feature switch's symbol: the setting Fold.switched folds at


def picked(e: A.Ternary):
    """The side a select of constants takes: its condition's value, or the setting a
    switch is being folded at (Fold.switched)."""
    known = truth(e.cond)
    if known is None and isinstance(e.cond, A.Ident):
        return FORCED.get(id(e.cond.sym))
    return known


def switches_in(e) -> list:
    """The feature switches (const bools the port declares apart) a ?: inside `e` is on,
    each once, in the order they first appear."""
    out = []
    for n in e.walk():
        if isinstance(n, A.Ternary) and isinstance(n.cond, A.Ident) and truth(n.cond) is None \
                and getattr(n.cond.sym, "kind", None) == "const" and \
                all(s.sym is not n.cond.sym for s in out):
            out.append(n.cond)
    return out


# integer builtins naga evaluates when compiling that pick one of their arguments:
# (arity, the pick); GLSL's clamp(x, lo, hi) is min(max(x, lo), hi) (ES 3.00 8.3)
PICKS = {"min": (2, min), "max": (2, max), "clamp": (3, lambda x, lo, hi: min(max(x, lo), hi))}
UNARY = {"abs": abs, "sign": lambda v: (v > 0) - (v < 0)}  # naga evaluates both (CONST_BUILTINS)


def component(e, out: list):
    """One component of an integer vector of literals (`ivec4(28, 39).y`, `v[1]`), as
    naga evaluates it when compiling; None where it is not one."""
    base = e.base
    if base.ty is None or not base.ty.is_vector:
        return None
    if isinstance(e, A.Member):
        if len(e.name) != 1:
            return None
        k = LETTER.get(e.name, -1)
    else:
        got = value(e.index, [])
        if got is None:
            return None
        k = got[1]
    parts = components(base, out)
    if parts is None or not 0 <= k < base.ty.size:
        return None
    return parts[0] if len(parts) == 1 else parts[k]


def components(e, out: list):
    """[(exact, wrapped)] of each component of an integer vector of literals (a scalar:
    one, standing for every component), or None."""
    t = e.ty
    if t is None or t.scalar not in BITS or not (t.is_scalar or t.is_vector):
        return None
    if t.is_scalar:
        got = value(e, out)
        return None if got is None else [got]
    s = t.scalar
    if isinstance(e, A.Paren):
        return components(e.inner, out)
    if isinstance(e, A.Member) and e.base.ty is not None and e.base.ty.is_vector:
        parts = components(e.base, out)  # a swizzle of one: its components, in its order
        if parts is None or any(LETTER.get(c, 4) >= e.base.ty.size for c in e.name):
            return None
        return [parts[LETTER[c]] for c in e.name]
    if isinstance(e, A.Ternary) and picked(e) is not None:
        return components(e.then if picked(e) else e.other, out)
    if isinstance(e, A.Ident):  # a constant vector: its value, as naga has it
        decl = getattr(e.sym, "decl", None)
        if getattr(e.sym, "kind", None) == "const" and isinstance(decl, A.Declarator) \
                and decl.init is not None:
            got = components(decl.init, [])
            return None if got is None else [(w, w) for _, w in got]
        return None
    if isinstance(e, A.Call) and e.fn == "ctor" and e.array_ctor is None and \
            all(a.ty is not None and a.ty.is_scalar for a in e.args) and len(e.args) in (1, t.size):
        parts = [value(a, out) for a in e.args]
        if any(p is None for p in parts):
            return None
        return [checked(x, w, s, out) for x, w in parts] * (t.size if len(parts) == 1 else 1)
    if isinstance(e, A.Call) and e.fn == "ctor" and e.array_ctor is None and len(e.args) == 1 \
            and e.args[0].ty is not None and e.args[0].ty.is_vector and e.args[0].ty.size == t.size \
            and e.args[0].ty.scalar == "float":
        floats = float_components(e.args[0])  # ivec2(vec2(-1.5, -1.75) + 0.0625)
        return None if floats is None else [converted(f, s, out) for f in floats]
    if isinstance(e, A.Call) and e.fn == "ctor" and e.array_ctor is None and len(e.args) == 1 \
            and e.args[0].ty is not None and e.args[0].ty.is_vector and e.args[0].ty.size == t.size:
        parts = components(e.args[0], out)  # a conversion, uvec2(ivec2(...)): each component's
        return None if parts is None else [checked(x, w, s, out) for x, w in parts]
    if isinstance(e, A.Call) and e.fn == "builtin" and (
            (e.name in UNARY and len(e.args) == 1) or
            (e.name in PICKS and len(e.args) == PICKS[e.name][0])):
        return builtin_components(e, t.size, s, out)  # naga evaluates these too
    if isinstance(e, A.Unary) and e.op in ("-", "~"):
        parts = components(e.operand, out)
        if parts is None:
            return None
        if e.op == "~":
            return [checked(wrap(~w, s), ~w, s, out) for x, w in parts]
        return [checked(-x, -w, s, out) for x, w in parts]
    if isinstance(e, A.Binary) and e.op in ("+", "-", "*", "/", "%", "<<", ">>", "&", "|", "^"):
        a, b = components(e.left, out), components(e.right, out)
        if a is None or b is None:
            return None
        a, b = a * (t.size if len(a) == 1 else 1), b * (t.size if len(b) == 1 else 1)
        return [checked(binary(e.op, x[0], min(y[1], 63) if e.op in ("<<", ">>") else y[0], s,
                               exact=True), binary(e.op, x[1], y[1], s), s, out)
                for x, y in zip(a, b)]
    return None


def builtin_components(e: A.Call, size: int, s: str, out: list):
    """abs, sign, min, max or clamp of integer vectors of literals, a component at a time
    (a scalar argument standing for every component), or None."""
    parts = [components(a, out) for a in e.args]
    if any(p is None for p in parts):
        return None
    parts = [p * (size if len(p) == 1 else 1) for p in parts]
    if e.name in UNARY:
        f = UNARY[e.name]
        return [checked(f(x), f(w), s, out) for x, w in parts[0]]
    pick = PICKS[e.name][1]
    return [(v, v) for v in (pick(*(p[i][1] for p in parts)) for i in range(size))]


def binary(op: str, a: int, b: int, s: str, exact: bool = False) -> int:
    if op in ("<<", ">>") and not 0 <= b < 32 and not exact:
        raise Undefined(table.CONST_UNDEFINED["shift"])
    if op in ("/", "%"):
        if b == 0:
            raise Undefined(table.CONST_UNDEFINED["zero"])
        if op == "%" and (a < 0 or b < 0):
            raise _Skip  # GLSL leaves the sign undefined: left as written
        q = abs(a) // abs(b) * (1 if (a < 0) == (b < 0) else -1)  # C's truncation
        if not exact and s == "int" and not BITS["int"][0] <= q <= BITS["int"][1]:
            raise Undefined(table.CONST_UNDEFINED["overflow"])
        return q if op == "/" else a - q * b
    if op == "<<":
        return a << b
    if op == ">>":
        return a >> b  # arithmetic for int, as GLSL's (the sign bit copied), logical for uint
    return {"+": a + b, "-": a - b, "*": a * b, "&": a & b, "|": a | b, "^": a ^ b}[op]


def checked(exact: int, wrapped: int, s: str, out: list):
    lo, hi = BITS[s]
    if not lo <= exact <= hi:
        out.append(True)
    return exact, wrap(wrapped, s)


def literal(v: int, s: str, pos) -> A.Expr:
    """The 32-bit value as a literal (an int past 2^31 - 1 is written by its bits)."""
    if s == "uint":
        return A.Literal("uint", f"{v}u", ty=Type("uint"), const=True, pos=pos)
    return A.Literal("int", str(v & 0xFFFFFFFF), ty=Type("int"), const=True, pos=pos)


FLT_MAX = 3.4028234663852886e38
FLOAT_BUILTINS = {"sqrt": math.sqrt, "inversesqrt": lambda x: 1.0 / math.sqrt(x),
                  "log": math.log, "log2": math.log2, "exp": math.exp, "exp2": lambda x: 2.0 ** x,
                  "pow": math.pow}


def float_components(e):
    """The f32 components of a float scalar or vector expression of literals, as naga
    evaluates it when compiling (a scalar: one), or None where it is not one."""
    t = e.ty
    if t is None or t.scalar != "float" or not (t.is_scalar or t.is_vector):
        return None
    if isinstance(e, A.Literal):
        return [np.float32(float(e.text.rstrip("fF")))]
    if isinstance(e, A.Paren):
        return float_components(e.inner)
    if isinstance(e, A.Unary) and e.op in ("-", "+"):
        v = float_components(e.operand)
        return None if v is None else [-x if e.op == "-" else x for x in v]
    if isinstance(e, A.Call) and e.fn == "ctor" and e.array_ctor is None and \
            all(a.ty is not None and a.ty == Type("float") for a in e.args) and \
            len(e.args) in (1, t.size):
        parts = [float_components(a) for a in e.args]
        if any(p is None for p in parts):
            return None
        return [p[0] for p in parts] * (t.size if len(parts) == 1 else 1)
    if isinstance(e, A.Binary) and e.op in ("+", "-", "*", "/"):
        a, b = float_components(e.left), float_components(e.right)
        if a is None or b is None:
            return None
        n = max(len(a), len(b))
        a, b = a * (n if len(a) == 1 else 1), b * (n if len(b) == 1 else 1)
        with np.errstate(all="ignore"):
            out = [{"+": x + y, "-": x - y, "*": x * y, "/": x / y if y else np.float32("nan")}[e.op]
                   for x, y in zip(a, b)]
        if not all(np.isfinite(v) for v in out):
            raise Undefined(table.CONST_UNDEFINED["float"])
        return out
    return None


def converted(f, s: str, out: list):
    """A float constant converted to int or uint as GLSL does, toward zero; outside the
    type's range GLSL leaves it undefined."""
    if not np.isfinite(f):
        raise Undefined(table.CONST_UNDEFINED["convert"])
    v = int(f)  # toward zero
    lo, hi = BITS[s]
    if not lo <= v <= hi:
        raise Undefined(table.CONST_UNDEFINED["convert"])
    return v, v


def float_value(e):
    """The value of a float expression of literals (f64), None where it is not one;
    raises Undefined where WGSL's constant evaluation would refuse it."""
    if e.ty is None or not (e.ty.is_scalar and e.ty.scalar == "float"):
        return None
    if isinstance(e, A.Literal):
        return float(e.text.rstrip("fF"))
    if isinstance(e, A.Paren):
        return float_value(e.inner)
    if isinstance(e, A.Unary) and e.op in ("-", "+"):
        v = float_value(e.operand)
        return None if v is None else (-v if e.op == "-" else v)
    args = [e.left, e.right] if isinstance(e, A.Binary) and e.op in "+-*/" else \
        e.args if isinstance(e, A.Call) and e.fn == "builtin" and e.name in FLOAT_BUILTINS else None
    if args is None:
        return None
    vals = [float_value(a) for a in args]
    if any(v is None for v in vals):
        return None
    try:
        if isinstance(e, A.Binary):
            a, b = vals
            v = a + b if e.op == "+" else a - b if e.op == "-" else a * b if e.op == "*" else a / b
        else:
            v = FLOAT_BUILTINS[e.name](*vals)
    except (ZeroDivisionError, ValueError, OverflowError):
        raise Undefined(table.CONST_UNDEFINED["float"])
    if not abs(v) <= FLT_MAX:
        raise Undefined(table.CONST_UNDEFINED["float"])
    return v


class Fold(Rewriter):
    target = T

    def before(self, e):
        if isinstance(e, (A.Binary, A.Call)):
            try:
                float_value(e)
            except Undefined as why:
                raise refuse(e, str(why), T)
        if e.ty is not None and e.ty.is_vector and e.ty.scalar in BITS:
            if switches_in(e) and not isinstance(e, A.Ternary):
                return self.switched(e, switches_in(e))
            return self.vector(e)
        s = scalar_of(e)
        if s is None or isinstance(e, (A.Literal, A.Ident)):
            return e
        if switches_in(e):
            return self.switched(e, switches_in(e))
        out: list = []
        try:
            got = value(e, out)
        except Undefined as why:
            raise refuse(e, str(why), T)
        except _Skip:
            return e
        if got is None or not out:
            return e
        return literal(got[1], s, e.pos)

    def switched(self, e, switches: list):
        """An integer expression of constants through feature switches' ?:, past 32 bits
        at some setting: `switch ? <its value on> : <its value off>` (nested, a switch a
        level: a plate has a few), each 32-bit, so the port still takes every setting."""
        out: list = []
        folded = self.settings(e, switches, out)
        return e if folded is None or not out else folded

    def settings(self, e, switches: list, out: list):
        """The value of `e` at every setting of `switches` as nested ?: of literals, or
        None where it is not one at some setting; `out` collects whether any left 32 bits."""
        if not switches:
            try:
                got = components(e, out)
            except (Undefined, _Skip):
                return None
            if got is None:
                return None
            lit = [literal(w, e.ty.scalar, e.pos) for _, w in got]
            return A.Call(e.ty.name, lit, ty=e.ty, fn="ctor", pos=e.pos) if e.ty.is_vector \
                else lit[0]
        sides = []
        for side in (True, False):
            FORCED[id(switches[0].sym)] = side
            try:
                sides.append(self.settings(e, switches[1:], out))
            finally:
                del FORCED[id(switches[0].sym)]
        if any(s is None for s in sides):
            return None
        if sides[0] == sides[1]:  # the same at either setting: the switch need not be read
            return sides[0]
        return A.Ternary(copy_expr(switches[0]), sides[0], sides[1], ty=e.ty, pos=e.pos)

    def vector(self, e):
        """An integer vector of literals past 32 bits: a constructor of its 32-bit values."""
        out: list = []
        try:
            parts = components(e, out)
        except Undefined as why:
            raise refuse(e, str(why), T)
        except _Skip:
            return e
        if parts is None or not out:
            return e
        s = e.ty.scalar
        return A.Call(e.ty.name, [literal(w, s, e.pos) for _, w in parts], ty=e.ty, fn="ctor",
                      pos=e.pos)


def run(decls: list) -> None:
    OWN.clear()
    OWN.update(id(n) for d in decls for n in d.walk() if isinstance(n, A.Declarator))
    try:
        Fold().run(decls)
    finally:
        OWN.clear()

