"""The differential runner: each program of harness/progen.py rendered canonical
(moderngl) and through every port, plain and specialised, at a small size.

Each (program, target, variant) is one of:
  ok       the port renders what the canonical source renders
  refused  the back end (or the target's own tool) refused it by name: a FormaError
           from emit, with its reason
  invalid  our output failed the target's validation, or would not render: a bug
  differs  a silent miscompile: a bug
  crash    any other exception: a bug
A program whose canonical render changes when uv moves by an ulp (u_res nudged) is the
generator's fault, not a port's: it is counted `unstable` and its ports are not judged.

Variants: plain; bake (every param folded in at a value off its default); live (the
first param live, the rest baked; TD's default is none live); off (every feature off).
The reference of a variant never goes through the specialiser: the canonical source at
the same values, a switched-off feature's `true` made `false` on the tree.
"""
from __future__ import annotations

import statistics
import tempfile
import time
from collections import Counter, defaultdict
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from transpile.backends.common import Options
from transpile.errors import FormaError
from transpile.plate import Plate, load_plate

from . import images
from .check import thresholds
from .gl import ES_VERTEX, context
from .progen import program
from .render import canonical_source, canonical_textures, canonical_uniforms
from .targets import TARGETS

RENDERED = ("td", "blink", "wgsl")
BUGS = ("invalid", "differs", "crash")
VARIANTS = ("plain", "bake", "live", "off")


@dataclass
class Outcome:
    cls: str                 # ok / refused / invalid / differs / crash
    reason: str = ""


@dataclass
class Result:
    k: int
    target: str
    variant: str
    outcome: Outcome


@dataclass
class Run:
    results: list = field(default_factory=list)
    programs: int = 0
    unstable: list = field(default_factory=list)   # k of each program an ulp changes
    frontend: list = field(default_factory=list)   # (k, reason): our front end refused it
    costs: dict = field(default_factory=lambda: defaultdict(list))  # stage -> [s per program]

    def bugs(self) -> list:
        return [r for r in self.results if r.outcome.cls in BUGS]


# ---- variants: the options a port is made with, and the reference's values/source ----

def bake_value(p) -> float:
    """A value off the default, dyadic (exact), within the range."""
    lo, hi = float(p.min), float(p.max)
    v = lo + (hi - lo) / 4
    if p.type.name == "int":
        return int(round(v)) if int(round(v)) != p.default else int(hi)
    return v if v != p.default else hi


def variant_of(plate: Plate, variant: str):
    """(Options, values, features off) for a variant; None where it means nothing here."""
    names = [p.name for p in plate.params]
    moved = {p.name: bake_value(p) for p in plate.params}
    if variant == "plain":
        return Options(), plate.defaults(), frozenset()
    if variant == "bake":
        return (Options(bake=moved), dict(plate.defaults(), **moved), frozenset()) if names \
            else None
    if variant == "live":
        if not names:
            return None
        # a float param where there is one: TD's live int uniform is a known harness bug
        floats = [p.name for p in plate.params if p.type.name == "float"]
        live = frozenset((floats or names)[:1])
        values = dict(plate.defaults(), **{n: moved[n] for n in live})
        return Options(live=live), values, frozenset()
    if variant == "off":
        keys = frozenset(f.key for f in plate.features)
        return (Options(off=keys), plate.defaults(), keys) if keys else None
    raise ValueError(variant)


def source_without(plate: Plate, off) -> str:
    """The canonical source with each switched-off feature's `true` made `false`: one
    literal changed on the tree, nothing else (no specialiser); compiled at highp as
    every reference render is (render.canonical_source)."""
    return canonical_source(plate, off)


def canonical(plate: Plate, values: dict, size, off=frozenset(), nudge: bool = False):
    uniforms = canonical_uniforms(plate, values, size)
    if nudge:  # uv moves by about an ulp everywhere
        w, h = uniforms["u_res"]
        uniforms["u_res"] = (float(np.nextafter(np.float32(w), np.float32(1e9))),
                             float(np.nextafter(np.float32(h), np.float32(1e9))))
    img, _ = context().render(ES_VERTEX, source_without(plate, off), size, uniforms,
                              what=f"canonical source {plate.path.name}",
                              textures=canonical_textures(plate, None))
    return img


# ---- one (plate, target, variant) ------------------------------------------------------

def judge(plate: Plate, target: str, variant: str, size=(8, 8), costs: dict | None = None,
          reference=None) -> Outcome | None:
    """The outcome of one port of `plate`; None where the variant means nothing for it."""
    spec = variant_of(plate, variant)
    if spec is None:
        return None
    opts, values, off = spec
    costs = costs if costs is not None else defaultdict(float)
    tg = TARGETS[target]
    t0 = time.perf_counter()
    try:
        text = tg.emit(plate, opts)
    except FormaError as e:
        return Outcome("refused", e.message if hasattr(e, "message") else str(e))
    except Exception as e:  # noqa: BLE001 - any other exception is the bug class `crash`
        return Outcome("crash", f"emit: {type(e).__name__}: {e}")
    t1 = time.perf_counter()
    costs["emit"] += t1 - t0
    try:
        tg.validate(text, str(tg.path(plate, Path(tempfile.gettempdir()))), plate)
    except FormaError as e:
        return Outcome("invalid", "validate: " + e.headline())
    except Exception as e:  # noqa: BLE001
        return Outcome("crash", f"validate: {type(e).__name__}: {e}")
    t2 = time.perf_counter()
    costs["compile"] += t2 - t1
    if tg.render is None:  # a file checked as text only (setup scripts, .nk): it validated
        return Outcome("ok")
    try:
        ref = reference if reference is not None else canonical(plate, values, size, off)
        img, _ = tg.render(plate, values, size, 0.0, options=opts)
    except FormaError as e:
        return Outcome("invalid", "render: " + e.headline())
    except Exception as e:  # noqa: BLE001
        return Outcome("crash", f"render: {type(e).__name__}: {e}")
    costs["render"] += time.perf_counter() - t2
    fails = images.compare(ref, img).failures(thresholds(plate))
    return Outcome("differs", "; ".join(fails)) if fails else Outcome("ok")


def load_text(text: str, name: str, folder: Path) -> Plate:
    path = folder / f"{name}.glsl"
    path.write_text(text, encoding="utf-8")
    return load_plate(path)


def run_program(run: Run, seed: int, k: int, targets, variants, size, folder: Path,
                avoid=frozenset()):
    costs: dict = defaultdict(float)
    t0 = time.perf_counter()
    text = program(seed, k, avoid=avoid)
    costs["generate"] = time.perf_counter() - t0
    run.programs += 1
    try:
        t1 = time.perf_counter()
        plate = load_text(text, f"gen_{seed}_{k}", folder)
        costs["front end"] = time.perf_counter() - t1
    except FormaError as e:
        run.frontend.append((k, e.headline()))
        return
    t2 = time.perf_counter()
    if variants == "rotate":  # plain, and one specialised variant in turn: a third the cost
        variants = ("plain", VARIANTS[1 + k % 3])
    try:
        refs = references(plate, variants, size)
    except FormaError as e:  # the canonical source itself would not render: ours, not a port's
        run.frontend.append((k, "canonical render: " + e.headline()))
        return
    costs["render"] += time.perf_counter() - t2
    if refs is None:
        run.unstable.append(k)
        return
    for target in targets:
        for variant in refs:
            out = judge(plate, target, variant, size, costs, refs[variant])
            run.results.append(Result(k, target, variant, out))
    for stage, s in costs.items():
        run.costs[stage].append(s)
    run.costs["program"].append(sum(costs.values()))


def references(plate: Plate, variants, size) -> dict | None:
    """The canonical render of each variant; None if an ulp's nudge of uv changes it."""
    base = canonical(plate, plate.defaults(), size)
    if images.compare(base, canonical(plate, plate.defaults(), size, nudge=True)).failures(
            thresholds(plate)):
        return None
    refs = {}
    for variant in variants:
        spec = variant_of(plate, variant)
        if spec is not None:
            refs[variant] = canonical(plate, spec[1], size, spec[2])
    return refs


def run(n: int, seed: int = 0, targets=RENDERED, variants=VARIANTS, size=(8, 8),
        start: int = 0, progress=None, avoid=frozenset()) -> Run:
    out = Run()
    with tempfile.TemporaryDirectory() as tmp:
        for k in range(start, start + n):
            run_program(out, seed, k, targets, variants, size, Path(tmp), avoid)
            if progress:
                progress(k, out)
    return out


# ---- the table -------------------------------------------------------------------------

def table(r: Run) -> str:
    lines = [f"{r.programs} programs: {len(r.unstable)} unstable under a 1-ulp nudge of uv "
             f"({100 * len(r.unstable) / max(r.programs, 1):.1f} %), {len(r.frontend)} refused "
             "by the front end"]
    counts = defaultdict(Counter)
    reasons = defaultdict(Counter)
    for res in r.results:
        counts[res.target][res.outcome.cls] += 1
        if res.outcome.cls != "ok":
            reasons[res.target][(res.outcome.cls, short(res.outcome.reason))] += 1
    classes = ("ok", "refused") + BUGS
    lines.append(f"{'target':<8}" + "".join(f"{c:>9}" for c in classes))
    for t in sorted(counts):
        lines.append(f"{t:<8}" + "".join(f"{counts[t][c]:>9}" for c in classes))
    for t in sorted(reasons):
        for (cls, why), v in reasons[t].most_common(12):
            lines.append(f"  {t:<6} {cls:<8} {v:>5}  {why}")
    for k, why in r.frontend[:8]:
        lines.append(f"  front end refused #{k}: {why}")
    lines.append("median seconds: " + ", ".join(
        f"{stage} {statistics.median(v):.3f}" for stage, v in r.costs.items() if v))
    return "\n".join(lines)


def short(reason: str) -> str:
    """A reason without the plate's own file and numbers, so alike ones count together."""
    words = reason.replace("\n", " ").split()
    keep = [w for w in words if "/tmp" not in w and not w.startswith("gen_")]
    return " ".join(keep)[:140]
