"""The canonical source with asin, acos and atan computed by our own float32 code, and
its remainder C's: the map's model of a host that is not the reference's.

GLSL ES 3.00 sets no precision for them (section 4.5.1), and llvmpipe's are far from
correctly rounded: asin up to 6,798 ulps, acos 3,532, atan 347, where g++'s, in the
Blink kernel, are within 1 (docs/checking.md, scripts/libm_probe.py). A one-ulp nudge
(harness/ulp_nudge.py) does not reach that, and a shift of every result by the measured
bound cancels in a difference of two (`acos(a) - acos(b)`) that llvmpipe's errors do
not. So the map renders the canonical once more with each call replaced by ours, within
3 ulps of correctly rounded (tests/test_own_libm.py measures it on the reference's
driver): a pixel that moves is the two libms', not a port's. Iq's Bandlimited fbm then
hashes an atan/acos sphere uv into a lattice, and a cell's edge is where the two
disagree (tests/plates/invtrig_hash.glsl).

And a remainder: GLSL ES leaves `%` undefined where an operand is negative (5.9), and
llvmpipe takes the unsigned remainder of the operands' bits (-9 % 2 is 1, -8 % 3 is 2)
where C, the Blink kernel and WGSL truncate (-1, -2), while its own `/` truncates
(measured, tests/test_own_libm.py). A hash's parity `int(1e3 * sin(x)) % 2` then draws
other tiles (a public sweep's DdjSRw). So the same render takes every signed `%` (and a
name's `%=`) as C's, `a - b * (a / b)`: a pixel that moves is the language's freedom.

The code is written here after Cephes' single-precision asinf, acosf and atanf (Stephen
L. Moshier's Cephes Math Library, netlib.org/cephes: "may be used freely"), their
polynomials' coefficients and ranges, in float operations only; outside [-1, 1], for a
NaN or an infinity, and for atan on an axis the builtin's own value is kept: GLSL leaves
most of those undefined, and the reference's value is what its render says. A plate's
own `forma_atan` is moved aside first, as every back end moves it. The tree is the
canonical one (render.canonical_decls), a copy, never a port's pass, and the
replacement is our own fixed GLSL, printed by the same writer.
"""
from __future__ import annotations

import copy

from transpile import ast as A

from .ulp_nudge import VECS, rewritten, rewritten_decls

OURS = {"asin": "forma_asin", "acos": "forma_acos", "atan": "forma_atan"}

SCALAR = """
float forma_asin(float x) {
    float a = abs(x);
    if (!(a <= 1.0)) return asin(x);
    if (a < 1e-4) return x;
    bool wide = a > 0.5;
    float z = wide ? 0.5 * (1.0 - a) : a * a;
    float s = wide ? sqrt(z) : a;
    float r = ((((4.2163199048e-2 * z + 2.4181311049e-2) * z + 4.5470025998e-2) * z
                + 7.4953002686e-2) * z + 1.6666752422e-1) * z * s + s;
    if (wide) r = 1.5707963267948966 - (r + r);
    return x < 0.0 ? -r : r;
}
float forma_acos(float x) {
    if (!(abs(x) <= 1.0)) return acos(x);
    if (x < -0.5) return 3.141592653589793 - 2.0 * forma_asin(sqrt(0.5 * (1.0 + x)));
    if (x > 0.5) return 2.0 * forma_asin(sqrt(0.5 * (1.0 - x)));
    return 1.5707963267948966 - forma_asin(x);
}
float forma_atan(float x) {
    if (isnan(x) || isinf(x)) return atan(x);
    float a = abs(x);
    float y = 0.0;
    float t = a;
    if (a > 2.414213562373095) {
        y = 1.5707963267948966;
        t = -1.0 / a;
    } else if (a > 0.41421356237309503) {
        y = 0.7853981633974483;
        t = (a - 1.0) / (a + 1.0);
    }
    float z = t * t;
    y += (((8.05374449538e-2 * z - 1.38776856032e-1) * z + 1.99777106478e-1) * z
          - 3.33329491539e-1) * z * t + t;
    return x < 0.0 ? -y : y;
}
float forma_atan(float y, float x) {
    // on an axis (a zero's sign picks the side) and off the finite plane, the builtin's
    if (x == 0.0 || y == 0.0 || isnan(x) || isnan(y) || isinf(x) || isinf(y)) return atan(y, x);
    float w = x < 0.0 ? (y < 0.0 ? -3.141592653589793 : 3.141592653589793) : 0.0;
    return w + forma_atan(y / x);
}
"""


INTS = ("int", "ivec2", "ivec3", "ivec4")


def helpers() -> str:
    """Ours for float and, a component at a time, for each vector type; C's remainder for
    each signed type, a vector's with a scalar either side too."""
    out = [SCALAR]
    pairs = [(t, t) for t in INTS] + [(a, b) for t in INTS[1:] for a, b in ((t, "int"), ("int", t))]
    for a, b in pairs:
        result = b if a == "int" else a
        out.append(f"{result} forma_rem({a} a, {b} b) {{ return a - b * (a / b); }}\n")
    for n, t in enumerate(VECS[1:], start=2):
        for name in OURS.values():
            one = ", ".join(f"{name}(x.{c})" for c in "xyzw"[:n])
            out.append(f"{t} {name}({t} x) {{ return {t}({one}); }}\n")
        two = ", ".join(f"forma_atan(y.{c}, x.{c})" for c in "xyzw"[:n])
        out.append(f"{t} forma_atan({t} y, {t} x) {{ return {t}({two}); }}\n")
    return "".join(out)


def ours(e):
    """(what it is, ours in its place) for a call ours replaces (a float or vector
    result) or a signed remainder, else None."""
    if isinstance(e, A.Binary) and e.op == "%" or \
            isinstance(e, A.Assign) and e.op == "%=" and isinstance(e.target, A.Ident):
        return remainder(e)
    if not (isinstance(e, A.Call) and e.fn == "builtin" and e.name in OURS and
            e.ty is not None and e.ty.name in VECS and e.ty.array is None):
        return None
    call = A.Call(OURS[e.name], e.args, ty=e.ty, pos=e.pos)
    call.fn = "helper"
    return e.name, call


def remainder(e):
    """("%", C's remainder in its place) for a signed one; a name's `%=` as `x = rem`."""
    left, right = (e.left, e.right) if isinstance(e, A.Binary) else (e.target, e.value)
    if e.ty is None or e.ty.name not in INTS or e.ty.array is not None:
        return None
    call = A.Call("forma_rem", [left, right], ty=e.ty, pos=e.pos)
    call.fn = "helper"
    if isinstance(e, A.Binary):
        return "%", call
    return "%", A.Assign("=", copy.copy(e.target), call, ty=e.ty, pos=e.pos)


def source(plate, off=frozenset()) -> tuple[set, str]:
    """(what was replaced: builtins, "%"; the canonical source with ours in their place);
    (set(), "") where the plate has none of them."""
    return rewritten(plate, off, ours, helpers())


def decls(plate, off=frozenset()) -> tuple[set, list]:
    """source()'s (builtins replaced, declarations): the canonical's where none is."""
    return rewritten_decls(plate, off, ours, helpers())
