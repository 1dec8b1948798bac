"""Where float32 itself is unstable, measured: the sensitivity map of one rendered tuple.

The canonical source is rendered again with its inputs nudged by one ulp, up and
down, and a pixel is unstable where any nudged render differs from the unnudged one
beyond the default per-pixel tolerance (a channel more than 1 level of 255 apart, or
a value finite in one and not the other). The source text and the vertex stage stay
as the check renders them: only the uniforms move. The pixel centre moves through
u_res (the kit's uv is gl_FragCoord / u_res, so a one-ulp u_res nudges every uv by
about an ulp, as TD's interpolated vUV against gl_FragCoord does).

A port is then judged on the stable pixels, at the default thresholds: a hash
fract(sin(x) * 43758.5) or a fractal's filament that float32 cannot hold still is no
evidence either way, and a difference anywhere else fails however chaotic the rest.

Nudges: each float uniform alone would be 2 renders per uniform per tuple (some 30),
far past the check's cost (+30 % at most on a cold check); a chaotic pixel moves
under almost any nudge, so the map nudges the pixel centre (u_res) and every other
float uniform together, once up and once down (a whole number away from zero only,
see nudge): 2 renders a tuple, and 2 more with the transcendental builtins nudged
(harness/ulp_nudge.py) where a port fails without them, one more there with our own
asin, acos and atan (harness/own_libm.py: the reference's are thousands of ulps off) and
one of the canonical with every variable precise (harness/strict.py: the compiler's
rewrites), each
cached like every render (harness/cache.py). The check measures a tuple's map only
where some port differs from the canonical render beyond the tolerance (elsewhere it
could not move a verdict), and for every row of --report.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from . import render
from .images import Pair, side

TOLERANCE = 1.0  # levels of 255: the default ch>1 threshold's per-channel tolerance
# past this share of unstable pixels (%) a render says too little about a port: FAIL
MOST_UNSTABLE = 50.0
NUDGES = (("up", np.inf), ("down", -np.inf))  # a render each, per tuple


@dataclass
class Map:
    unstable: np.ndarray   # bool, H x W: True where float32 cannot hold the pixel still
    # the mean difference (levels) float32's own nudges make on the stable pixels, the
    # worst nudge's: a field every pixel of which moves by a fraction of a level with a
    # last bit of sin (a noise of lattice hashes) holds a port to that, not to 0.05
    floor: float = 0.0
    libm: bool = False     # whether the builtins were nudged too (nudged_builtins)

    @property
    def share(self) -> float:
        """% of pixels unstable."""
        return float(self.unstable.mean() * 100.0)

    @property
    def stable(self) -> np.ndarray:
        return ~self.unstable


def nudge(value, direction: float, whole_away: bool = False):
    """One float32 ulp towards `direction` (+inf or -inf), per component; with
    `whole_away`, a whole number only away from zero: every path is given it exactly
    (a TD const, a knob, a uniform), and a seed or a count a shader truncates sits at
    its knife edge there, which no port meets (gabor's p_seed 7 less an ulp is seed 6,
    another image: 98.5 % of the pixels)."""
    v = np.asarray(value, dtype=np.float32)
    to = np.full(v.shape, direction, dtype=np.float32)
    if whole_away:
        to = np.where(v == np.round(v), np.where(v < 0, -np.inf, np.inf), to).astype(np.float32)
    v = np.nextafter(v, to)
    return tuple(float(x) for x in v) if v.ndim else float(v)


def nudged_uniforms(uniforms: dict, floats: set) -> list[tuple[str, dict]]:
    """(what was nudged, the uniforms) for each perturbation of the map. The clock only
    forward: a frame counter of it (Shadertoy's iFrame, floor(u_t * 60)) is exact at a
    frame's own time on every path, where an ulp back is the frame before, and every
    pixel reading it would be judged unstable (a public sweep's t = 1.5, frame 90)."""
    out = []
    others = [n for n in uniforms if n in floats and n not in ("u_res", "u_t")]
    clock = {"u_t": nudge(uniforms["u_t"], np.inf)} if "u_t" in floats & set(uniforms) else {}
    for label, direction in NUDGES:
        out.append((f"pixel centre and every float uniform {label}",
                    dict(uniforms, u_res=nudge(uniforms["u_res"], -direction), **clock,
                         **{n: nudge(uniforms[n], direction, True) for n in others})))
    return out


def float_uniforms(plate, uniforms: dict) -> set:
    """The uniforms a float nudge applies to: the kit's and every float param."""
    ints = {p.name for p in plate.params if p.type.name == "int"}
    return {n for n in uniforms if n not in ints}


def unstable(base: np.ndarray, other: np.ndarray) -> np.ndarray:
    """Pixels where two renders of the same source differ beyond the tolerance."""
    return moved(Pair(base, other))


def moved(pair: Pair) -> np.ndarray:
    """unstable() of a Pair of renders, its arrays shared with the pair's other figures."""
    return pair.differing(TOLERANCE) | pair.finite_apart()


def sensitivity(plate, values: dict, size=render.CARD, t: float = 0.0, off=frozenset(),
                inputs: list | None = None, base=None,
                libm: bool = True) -> Map:
    """The map of one tuple; `base` is its canonical render (or its images.Side), where
    the caller has it.
    Without `libm`, only the uniforms are nudged: the check asks for the builtins' two
    renders only where a port fails without them (they cost as much again)."""
    uniforms = render.canonical_uniforms(plate, values, size, t)
    if base is None:
        base = render.render_perturbed(plate, uniforms, size, off, inputs)
    renders = [render.render_perturbed(plate, nudged, size, off, inputs)
               for _, nudged in nudged_uniforms(uniforms, float_uniforms(plate, uniforms))]
    renders += [r for _, source in (nudged_builtins(plate, off) if libm else [])
                for r in rendered(plate, uniforms, size, off, inputs, source)]
    renders += strict_render(plate, uniforms, size, off, inputs) if libm else []
    return measured(base, renders, libm)


def rendered(plate, uniforms: dict, size, off, inputs, source: str,
             vertex: str = render.ES_VERTEX) -> list:
    """[the canonical drawn from `source`, a rewrite of it], or [] where the driver does
    not take the rewrite (a helper's call where GLSL wants a constant, a case label, a
    name ES 3.20 reserves): the map is then stricter, never looser."""
    from transpile.errors import FormaError
    try:
        return [render.render_perturbed(plate, uniforms, size, off, inputs, source, vertex)]
    except FormaError:
        return []


def strict_render(plate, uniforms: dict, size, off=frozenset(), inputs=None) -> list:
    """[the canonical with every variable precise (harness/strict.py)], or []."""
    from . import strict
    return rendered(plate, uniforms, size, off, inputs, strict.source(plate, off), strict.VERTEX)


def measured(base, renders: list, libm: bool) -> Map:
    """The map of a render (an array, or a Side shared with the check's row) and its
    nudged renders: unstable wherever any moved it; the floor, the mean on the rest of
    each pixel's largest move under any of them (a right port differs by all of float32's
    freedoms at once, where each nudge moves one: iq's Bandlimited fbm's Blink port is
    0.0906 from the canonical, the nearest single render 0.0897, their envelope 0.098)."""
    base = side(base)
    pairs = [Pair(base, other) for other in renders]
    mask = np.zeros(base.img.shape[:2], dtype=bool)
    for pair in pairs:
        mask |= moved(pair)
    floor = 0.0
    if pairs and not mask.all():
        envelope = pairs[0].d.copy()
        for pair in pairs[1:]:
            np.maximum(envelope, pair.d, out=envelope)
        floor = float(envelope[~mask].mean())
    return Map(mask, floor, libm)


def nudged_builtins(plate, off=frozenset()) -> list[tuple[str, str]]:
    """(what was nudged, the source) for each builtin perturbation: none where the
    plate calls none of ULP_BUILTINS; and the canonical with our own asin, acos and atan
    where it calls them (harness/own_libm.py: llvmpipe's are thousands of ulps off)."""
    from . import own_libm, ulp_nudge
    nudged = [(f"every {', '.join(sorted(called))} result {label} by {ulp_nudge.ULPS} ulp", src)
              for label, step in (("up", 1), ("down", -1))
              for called, src in [ulp_nudge.source(plate, off, step)] if called]
    called, src = own_libm.source(plate, off)
    return nudged + ([(f"{', '.join(sorted(called))} our own (harness/own_libm.py)", src)]
                     if called else [])


def map_image(canon: np.ndarray, m: Map) -> np.ndarray:
    """The map to look at: the canonical render dimmed, unstable pixels in magenta."""
    out = np.ones(canon.shape[:2] + (4,), dtype=np.float32)
    grey = np.clip(np.nan_to_num(canon[..., :3]), 0.0, 1.0).mean(axis=2, keepdims=True)
    out[..., :3] = 0.15 + 0.35 * grey
    out[m.unstable, :3] = (1.0, 0.0, 1.0)
    return out
