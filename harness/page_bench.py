"""`forma bench PLATE --page`: a frame's cost in the page's own renderer.

The canonical source in headless chromium on each of ANGLE's back ends, timed in the
page with a one-pixel readback as each frame's sync, beside the same source on moderngl,
all in one run and in turns (quality.interleaved), so their ratios compare; for a plate
the seed measured, beside the seed's own figures (measured in Chrome's ANGLE over
SwiftShader on its machine), so the seed's ratios compare like for like. A benchmark:
reported, never asserted.
"""
from __future__ import annotations

from transpile.plate import Plate

from . import page, render, seed_table
from .quality import interleaved


def settings(plate: Plate) -> tuple[list[tuple[str, dict]], dict, str]:
    """The settings to time, the seed's ms for each (card only), and the published one
    the ratios are taken against: for the bulb, the seed's cost-by-power rows."""
    base = plate.defaults()
    if plate.name not in seed_table.STUDIES:
        return [("default", base)], {}, "default"
    seed = seed_table.SEED["cost by power"]
    rows = [(f"p_power = {n:g}", dict(base, p_power=float(n))) for n in seed]
    published = f"p_power = {base['p_power']:g}"
    return rows, {f"p_power = {n:g}": ms for n, ms in seed.items()}, published


def paths(plate: Plate, angles: list[str]) -> dict:
    """name -> draw(values, size, n frames) giving (image, seconds of each frame)."""
    out = {"moderngl": lambda v, size, n: render.render_canonical(plate, v, size, repeat=n)}
    for a in angles:
        out[f"page/{a}"] = (lambda v, size, n, a=a:
                            page.render_page(plate, v, size, repeat=n, angle=a))
    return out


def table(plate: Plate, sizes: dict, angles: list[str], warmup: int, repeat: int,
          progress=None) -> list[str]:
    rows, seed, published = settings(plate)
    draws = paths(plate, angles)
    head = f"{'setting':<14} {'size':<7} {'seed ms':>8} {'x pub':>6}"
    for name in draws:
        head += f" {name + ' ms':>20} {'x pub':>6}" + (f" {'x moderngl':>10}" if name != "moderngl" else "")
    lines = [f"frame cost in the page's renderer: median of {repeat} frames after {warmup} "
             f"warm-up, each synced by a one-pixel readback, paths in turns; x pub = against "
             f"{published}", head]
    for size_name, size in sizes.items():
        if progress:
            progress(f"page bench at {size_name}")
        frames = {(path, label): (lambda n, d=d, v=v: d(v, size, n))
                  for path, d in draws.items() for label, v in rows}
        timed = interleaved(frames, warmup, repeat)
        for label, _ in rows:
            at_card = size == render.CARD and label in seed
            line = (f"{label:<14} {size_name:<7} " +
                    (f"{seed[label]:8.1f} {seed[label] / seed[published]:6.2f}" if at_card
                     else f"{'-':>8} {'-':>6}"))
            for path in draws:
                ms = timed[(path, label)][0]
                line += f" {ms:20.1f} {ms / timed[(path, published)][0]:6.2f}"
                if path != "moderngl":
                    line += f" {ms / timed[('moderngl', label)][0]:10.2f}"
            lines.append(line)
    return lines


def probe_lines(angles: list[str]) -> list[str]:
    """Where the page's renderers differ from moderngl: each float function, in ulps."""
    lines = ["", "the page's float functions against moderngl's (x over 0.05..2, y over -1..1)",
             f"{'function':<12}" + "".join(f" {a + ' median ulps':>24} {'max ulps':>9} {'max abs':>9}"
                                           for a in angles)]
    got = {a: page.precision(a) for a in angles}
    for i, (name, _) in enumerate(page.PROBES):
        line = f"{name:<12}"
        for a in angles:
            _, med, top, err = got[a][i]
            line += f" {med:24.1f} {top:9.0f} {err:9.2g}"
        lines.append(line)
    return lines
