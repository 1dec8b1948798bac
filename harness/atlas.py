"""`forma bench --atlas`: what the check costs over every plate the repository holds
(bundled, test, imported), per plate and per target.

Per plate and target: the transpile time (the median of `repeat` emits, each of a
freshly loaded plate, so nothing of a previous emit is reused), the cold check time (the
unit run from an empty cache, its canonical renders and sensitivity maps included: so
a plate's targets each pay for them, and a plate's cold figure is their sum, more than
one check of the plate pays) and the warm one (the median of `repeat` replays through
the verdict cache). A benchmark, not a test: the device named, nothing asserted.
"""
from __future__ import annotations

import os
import statistics
import tempfile
import time
from pathlib import Path

from . import checkrun
from .rows import PASSING

ROOT = Path(__file__).resolve().parent.parent
# each folder of plates, and the ports committed for them
SETS = (("shaders", "ports"), ("tests/plates", "tests/ports"),
        ("tests/imported/plates", "tests/imported/ports"))


def plates(within: Path | None = None) -> list[tuple[Path, Path]]:
    """(plate, its ports' folder) for every plate, or those in `within` (a folder or a
    plate of one of SETS)."""
    out = []
    for folder, ports in SETS:
        for p in sorted((ROOT / folder).glob("*.glsl")):
            if within is None or Path(within).resolve() in (p.resolve(), p.parent.resolve()):
                out.append((p, ROOT / ports))
    return out


def _timed(fn) -> tuple[float, object]:
    start = time.perf_counter()
    got = fn()
    return time.perf_counter() - start, got


def transpile_ms(path: Path, target, repeat: int) -> float | None:
    """None where the target refuses the plate (its check row says why)."""
    from transpile.backends.common import Options
    from transpile.errors import FormaError
    from transpile.plate import load_plate
    times = []
    for _ in range(repeat):
        plate = load_plate(path)
        try:
            times.append(_timed(lambda: target.emit(plate, Options()))[0])
        except FormaError:
            return None
    return 1000.0 * statistics.median(times)


def unit_times(path: Path, ports: Path, name: str, load, repeat: int) -> dict:
    """Cold (an empty cache) and warm (replayed) check of one plate on one target."""
    from transpile.backends import memo
    old = os.environ.get("FORMA_CACHE")
    with tempfile.TemporaryDirectory(prefix="forma-atlas-") as cache:
        os.environ["FORMA_CACHE"] = cache
        memo.clear()  # a port emitted for an earlier unit is not reused
        try:
            unit = checkrun.Unit(0, path, name)
            config = checkrun.Config(Path(cache) / "out", ports, {"live": None, "bake": {},
                                                                  "off": frozenset()}, {}, None, load)
            cold, rows = _timed(lambda: checkrun.Run(config).run([unit]))
            warm = [_timed(lambda: checkrun.Run(config).run([unit])) for _ in range(repeat)]
        finally:
            if old is None:
                os.environ.pop("FORMA_CACHE", None)
            else:
                os.environ["FORMA_CACHE"] = old
    replayed = all(r.cached for _, got in warm for r in got)
    return {"cold_s": cold, "warm_ms": 1000.0 * statistics.median(t for t, _ in warm),
            "rows": len(rows), "verdict": "ok" if all(r.verdict in PASSING for r in rows) else "FAIL",
            "replayed": replayed}


def run(chosen: list[tuple[Path, Path]], target_names: list[str], load, repeat: int = 3,
        progress=None) -> list[dict]:
    from .targets import TARGETS
    out = []
    for i, (path, ports) in enumerate(chosen):
        for name in target_names:
            if progress:
                progress(i + 1, len(chosen), f"{path.stem} {name}")
            row = {"plate": path.stem, "set": path.parent.relative_to(ROOT).as_posix(),
                   "target": name, "transpile_ms": transpile_ms(path, TARGETS[name], repeat)}
            row.update(unit_times(path, ports, name, load, repeat))
            out.append(row)
    return out


def summary(rows: list[dict]) -> dict:
    """Per target, the median over plates; per plate, the sum over targets."""
    per_target, per_plate = {}, {}
    for r in rows:
        per_target.setdefault(r["target"], []).append(r)
        per_plate.setdefault(r["plate"], []).append(r)
    med = {t: {k: _median([r[k] for r in rs]) for k in KEYS} for t, rs in per_target.items()}
    tot = {p: {k: sum(r[k] or 0.0 for r in rs) for k in KEYS} for p, rs in per_plate.items()}
    return {"per_target_median": med, "per_plate_sum": tot}


KEYS = ("transpile_ms", "cold_s", "warm_ms")


def _median(xs: list) -> float | None:
    """Over the plates the target ports (a refused one has no transpile time)."""
    xs = [x for x in xs if x is not None]
    return statistics.median(xs) if xs else None


def _ms(x: float | None, width: int, digits: int) -> str:
    return f"{'refused':>{width}}" if x is None else f"{x:{width}.{digits}f}"


def table(rows: list[dict], summ: dict) -> list[str]:
    out = [f"{'plate':<26} {'target':<10} {'transpile ms':>12} {'cold s':>8} {'warm ms':>8}  "
           "verdict"]
    for r in rows:
        mark = "" if r["replayed"] else " (not replayed)"
        out.append(f"{r['plate']:<26} {r['target']:<10} {_ms(r['transpile_ms'], 12, 1)} "
                   f"{r['cold_s']:8.2f} {r['warm_ms']:8.1f}  {r['verdict']}{mark}")
    out.append("per target, median over plates:")
    for t, m in summ["per_target_median"].items():
        out.append(f"  {t:<10} transpile {_ms(m['transpile_ms'], 8, 1)} ms  cold {m['cold_s']:7.2f} s"
                   f"  warm {m['warm_ms']:7.1f} ms")
    out.append("per plate, summed over targets:")
    for p, m in summ["per_plate_sum"].items():
        out.append(f"  {p:<26} transpile {m['transpile_ms']:8.1f} ms  cold {m['cold_s']:7.2f} s"
                   f"  warm {m['warm_ms']:7.1f} ms")
    return out
