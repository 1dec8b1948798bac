"""The seed's own measurements of PL. 148 (../shared/docs/measuring.md), made again here
and printed beside theirs, with where each difference comes from.

The renders are the plate's own paths (the canonical source on the GL device, the
Blink kernel in float64); penetration, containment and estimates a ray come from the
numpy model of the plate (harness/bulbmodel.py, held to the float64 kernel by a test).
A benchmark: the figures are reported, never asserted.
"""
from __future__ import annotations

import numpy as np

from transpile.plate import Plate

from . import bulbmodel as M
from . import images, render
from .quality import depth_figures, interleaved, quality, reference_plate, render_path
from .stress import hit_mask
from .variant import variant

# measuring.md, "Figures the seed measured for PL. 148"
SEED = {
    "cost by power": {2: 11.7, 5: 22.4, 8: 25.5, 12: 30.2},
    "framing ms": {2.6: 33.0, 2.9: 25.9, 3.1: 21.7, 3.4: 17.6},
    "framing lit": {2.6: 52.2, 2.9: 41.0, 3.1: 35.5, 3.4: 29.2},
    "cost by relaxation": {1.0: 23.4, 0.85: 24.9, 0.75: 25.9, 0.6: 27.8, 0.5: 30.1},
    "cost by ceiling": {4: 24.9, 8: 25.8, 12: 25.3, 16: 25.6},
    "cost by budget": {96: 25.5, 128: 25.4, 160: 25.8, 192: 25.7},
    "ceiling settling": {4: 6.55, 6: 0.290, 8: 0.052, 12: 0.018, 16: 0.014},
    "budget settling": {64: 2.076, 96: 0.441, 128: 0.126, 160: 0.032},
    "erosion 0.75": {8: 0.005, 12: 0.006, 2: 0.121},
    "erosion 1.0": {8: 0.009, 12: 0.022, 2: 0.171},
    "hit distance": {1.0: 1.40e-3, 0.75: 9.91e-4, 0.6: 7.15e-4, 0.5: 5.66e-4},
    "penetration": {"n = 8, equator": (0, 69_031), "n = 8, down the pole": (1, 60_860),
                    "n = 12, equator": (0, 57_324), "n = 12, down the pole": (0, 49_875),
                    "n = 2": (5, 64_584)},
    "containment": {2: 0.891, 3: 0.953, 4: "0.99-0.999", 8: "0.99-0.999", 12: "0.99-0.999"},
    "estimates a ray": 8.9,
}
PENETRATION_VIEWS = {"n = 8, equator": (8, 0.0), "n = 8, down the pole": (8, 90.0),
                     "n = 12, equator": (12, 0.0), "n = 12, down the pole": (12, 90.0),
                     "n = 2": (2, 0.0)}
GRID = (200, 161)   # the seed's JS grid at a card: 32,200 rays


class Table:
    def __init__(self):
        self.lines = [f"{'measure':<34} {'setting':<22} {'seed':>12} {'ours':>12}"]

    def section(self, title: str, why: str, label: str = "why they differ"):
        self.lines += ["", title, f"  {label}: {why}"]

    def row(self, measure: str, setting, seed, ours):
        self.lines.append(f"{measure:<34} {str(setting):<22} {_fmt(seed):>12} {_fmt(ours):>12}")


def _fmt(v) -> str:
    if v is None:
        return "-"
    if isinstance(v, (int, np.integer)):
        return f"{v:,}"
    if isinstance(v, str):
        return v
    if isinstance(v, tuple):
        return f"{v[0]} of {v[1]:,}"
    return f"{v:.4g}" if abs(v) < 1e-2 and v else f"{v:.3f}" if abs(v) < 10 else f"{v:.1f}"


def lit_percent(plate: Plate, img: np.ndarray) -> float:
    return float(hit_mask(img, plate.header["BACKGROUND"]).mean() * 100.0)


def costs(t: Table, plate: Plate, card, repeat: int, progress):
    base = plate.defaults()
    t.section("frame cost at the card (ms; x = against the published value in the same group)",
              "the seed timed Chrome's ANGLE over SwiftShader; ours is the canonical source "
              "on this GL device, so absolute times differ and the ratios are what compare. "
              "By power, the canonical source's ratios are flat on llvmpipe, where every "
              "param is a uniform; in the TD port they are consts, so the compiler folds the "
              "loops they bound (the de Moivre loop to n turns), and there, as in the Blink "
              "kernel, the ratios are the seed's: that points at how llvmpipe runs a loop "
              "bounded by a uniform, not at the plate")
    for dial, key, label in (("p_power", "cost by power", "power"),
                             ("p_relax", "cost by relaxation", "relaxation factor"),
                             ("p_iter", "cost by ceiling", "iteration ceiling"),
                             ("p_steps", "cost by budget", "step budget")):
        progress(0, 0, f"seed table: cost by {label}")
        paths = ("canonical", "td", "blink") if dial == "p_power" else ("canonical",)
        ours = interleaved({(path, v): (lambda k, v=v, path=path: render_path(
            plate, path, dict(base, **{dial: float(v)}), card, repeat=k))
            for path in paths for v in SEED[key]}, 1, repeat)
        default = base[dial] if base[dial] in SEED[key] else 8
        for path in paths:
            on = "" if path == "canonical" else f", {path}"
            for v, seed_ms in SEED[key].items():
                ms = ours[(path, v)][0]
                t.row(f"cost by {label}{on}", v, seed_ms, ms)
                t.row(f"  x the published {default:g}", v, seed_ms / SEED[key][default],
                      ms / ours[(path, default)][0])


def framing(t: Table, plate: Plate, card, repeat: int, progress):
    t.section("framing: the camera at k containment radii (card)",
              "the same derived framing; the seed's lit share is the JS path's grid, ours the "
              "shader's own pixels, and a pixel counts as lit when it is not the background")
    progress(0, 0, "seed table: framing")
    plates = {k: variant(plate, bake={"BULB_FRAMING": k}) for k in SEED["framing ms"]}
    timed = interleaved({k: (lambda n, v=v: render.render_canonical(v, plate.defaults(), card, repeat=n))
                         for k, v in plates.items()}, 1, repeat)
    for k, (ms, img) in timed.items():
        t.row("cost (ms)", f"{k} radii", SEED["framing ms"][k], ms)
        t.row("lit (% of pixels)", f"{k} radii", SEED["framing lit"][k], lit_percent(plate, img))


def changed(ref: np.ndarray, img: np.ndarray, level: float = 1.0) -> float:
    """% of pixels whose largest channel difference exceeds `level` levels of 255."""
    d = np.abs(images.rgb8(ref) - images.rgb8(img)).max(axis=2)
    return float((d > level).mean() * 100.0)


def settle(plate: Plate, dial: str, top: float, values, size) -> dict:
    """% of pixels changed at each value of `dial` against `top` (lifted past the range)."""
    base = plate.defaults()
    ref_plate = variant(plate, bake={dial: top}, lift=True) if top > plate.param(dial).max else plate
    ref, _ = render.render_canonical(ref_plate, dict(base, **{dial: float(top)}), size)
    return {v: changed(ref, render.render_canonical(plate, dict(base, **{dial: float(v)}), size)[0])
            for v in values}


def settling(t: Table, plate: Plate, drawer, progress):
    t.section("settling at the drawer (% of pixels with a channel over 1 level changed)",
              "the canonical float32 source against the same source with the ceiling (or "
              "budget) raised, its loop ceiling lifted. The budget rows agree with the "
              "seed's at the published framing of 2.9 radii; the ceiling rows at 2.6, the "
              "framing the seed traded away (its provenance: 2.9 rather than 2.6), which "
              "suggests its ceiling study was made before that trade")
    for framing in (2.9, 2.6):
        at = plate if framing == 2.9 else variant(plate, bake={"BULB_FRAMING": framing})
        for dial, key, top, label in (("p_iter", "ceiling settling", 24, "ceiling"),
                                      ("p_steps", "budget settling", 192, "budget")):
            progress(0, 0, f"seed table: settling of the {label} against {top}, {framing} radii")
            for v, ours in settle(at, dial, top, SEED[key], drawer).items():
                t.row(f"{label} against {top}, {framing} radii", v, SEED[key][v], ours)


def march_error(t: Table, plate: Plate, card, progress):
    q = quality(plate)
    t.section("the march against the reference (quarter steps, budget 2,400, ceiling 24; card)",
              "ours are the Blink kernel in float64 on both sides, so only the march differs; "
              "the seed's grid and reference ceiling are not stated, and our frame is the "
              "card's 81,408 pixels. Hit distance: mean |t - t_ref| where both hit")
    depth = variant(plate, depth=q["DEPTH"])
    ref_depth = reference_plate(plate, depth=True)
    base = plate.defaults()
    refs = {}
    for n in (8, 12, 2):
        progress(0, 0, f"seed table: reference march at n = {n}")
        refs[n] = render_path(ref_depth, "blink", dict(base, p_power=float(n)), card, double=True)[0][..., 0]
    for relax, key in ((0.75, "erosion 0.75"), (1.0, "erosion 1.0")):
        for n, seed in SEED[key].items():
            progress(0, 0, f"seed table: erosion at n = {n}, relaxation {relax}")
            got = render_path(depth, "blink", dict(base, p_power=float(n), p_relax=relax), card,
                              double=True)[0][..., 0]
            f = depth_figures(refs[n], got)
            t.row("silhouette differs (%)", f"n = {n}, {relax} steps", seed, f["hitmiss"])
            t.row("  of which losses (%)", f"n = {n}, {relax} steps", "all",
                  100.0 * f["losses"] / f["hitmiss"] if f["hitmiss"] else None)
    for relax, seed in SEED["hit distance"].items():
        got = render_path(depth, "blink", dict(base, p_relax=relax), card, double=True)[0][..., 0]
        t.row("hit distance error", f"{relax} steps", seed, depth_figures(refs[8], got)["depth_abs"])


def model_studies(t: Table, plate: Plate, progress):
    base = plate.defaults()
    iters, budget, relax = int(base["p_iter"]), int(base["p_steps"]), base["p_relax"]
    t.section(f"the numpy model on the seed's {GRID[0]}x{GRID[1]} grid (harness/bulbmodel.py)",
              "the seed's step counts depend on its views, which it names only as equator and "
              "pole; ours are at azimuth 28, elevation 0 or 90 (n = 2 at the equator). The "
              "seed's step totals fit about 8,000 rays at 8.9 estimates each, a quarter of "
              "this grid, so compare rates. Budget spent: rays that ran out of steps inside "
              "the sphere, which render as background")
    for name, (n, elev) in PENETRATION_VIEWS.items():
        progress(0, 0, f"seed table: penetration, {name}")
        rays = M.camera(n, elev, base["p_az"], GRID)
        m = M.march(rays.ro, rays.rd, n, iters, budget, relax, rays.pxa, record=True)
        t.row("steps through the set", name, SEED["penetration"][name], M.penetrating(m.steps, n))
    rays = M.camera(8, base["p_elev"], base["p_az"], GRID)
    for r in (0.75, 0.6, 0.5):
        m = M.march(rays.ro, rays.rd, 8, iters, budget, r, rays.pxa)
        t.row("budget spent (rays)", f"{r} steps", "2 at 0.6" if r == 0.6 else None,
              f"{int((m.status == 3).sum())} of {len(m.status):,}")
    m = M.march(rays.ro, rays.rd, 8, iters, budget, relax, rays.pxa)
    t.row("estimates a ray", "published constants", SEED["estimates a ray"], float(m.estimates.mean()))
    t.section("containment: 12,000 rays inward from the camera's sphere (furthest surface / radius)",
              "ours start at 2.9 radii and march at quarter steps to a fixed tolerance of "
              "1e-4 (the seed's is not stated, and it matters for the thin filaments of n = 2: "
              "at 1e-5 it found 0.71 when this was written). Rays that found no surface are counted "
              "(the seed: at most two a power)")
    for n in (2, 3, 4, 8, 12):
        progress(0, 0, f"seed table: containment at n = {n}")
        radius, missed = M.containment(n)
        t.row("furthest surface", f"n = {n} ({missed} found none)", SEED["containment"][n], radius)


def hazards(t: Table, plate: Plate, card, drawer, progress):
    base = plate.defaults()
    t.section("numerical hazards (not the seed's: measured here, documented in the plate)",
              "the numpy model's float64 march at the published constants; log's error is "
              "GLSL ES's allowed 2^-21 absolute, the float32 normal is numpy's correctly "
              "rounded float32, so a lower bound on a GPU's", label="how")
    for name, size in (("card", card), ("drawer", drawer)):
        progress(0, 0, f"seed table: hazards at the {name}")
        h = M.hazards(8, base["p_elev"], base["p_az"], size, int(base["p_iter"]),
                      int(base["p_steps"]), base["p_relax"])
        t.row("log near 1: estimates at r in (1, 1.001)", name, None, f"{h.near_one} of {h.estimates:,}")
        t.row("  march decisions log's error flips", name, None, h.flips)
        t.row("central differences: normal f32 vs f64", f"{name}, median deg", None, h.angle_median)
        t.row("", f"{name}, 99th pct deg", None, h.angle_p99)
        t.row("", f"{name}, largest deg", None, h.angle_max)
        t.row("", f"{name}, non-finite", None, h.nonfinite)


def bulb(plate: Plate, progress=None, card=render.CARD, drawer=render.DRAWER, repeat: int = 3) -> list[str]:
    progress = progress or (lambda *a: None)
    t = Table()
    t.lines.insert(0, f"PL. {plate.number}: the seed's figures (measuring.md) beside ours")
    costs(t, plate, card, repeat, progress)
    framing(t, plate, card, repeat, progress)
    settling(t, plate, drawer, progress)
    march_error(t, plate, card, progress)
    model_studies(t, plate, progress)
    hazards(t, plate, card, drawer, progress)
    return t.lines


STUDIES = {"mandelbulb": bulb}
