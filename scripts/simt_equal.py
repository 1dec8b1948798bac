"""The Blink emulation's two builds against each other (harness/simt_equal.py): every
committed plate, the public shaders a sweep imported (scripts/sweep.py's plates), or N
generated programs (harness/progen.py), each rendered by the SIMT build and the scalar
build; a line a plate, a count at the end. A difference is a bug of harness/simt.py or
harness/blink/simt.h (or a port reading an undefined value). A check, not a benchmark.

    python scripts/simt_equal.py committed
    python scripts/simt_equal.py plates DIR [DIR ...]
    python scripts/simt_equal.py generated N [SEED]
"""
from __future__ import annotations

import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from harness import simt_equal  # noqa: E402
from harness.progen import program  # noqa: E402
from transpile.errors import FormaError  # noqa: E402
from transpile.plate import load_plate  # noqa: E402


def plates(argv: list, tmp: Path):
    if argv[0] == "committed":
        yield from simt_equal.committed_plates(ROOT)
    elif argv[0] == "plates":
        for d in argv[1:]:
            yield from sorted(Path(d).glob("*.glsl"))
    else:
        n, seed = int(argv[1]), int(argv[2]) if len(argv) > 2 else 0
        for k in range(n):
            path = tmp / f"gen_{seed}_{k}.glsl"
            path.write_text(program(seed, k), encoding="utf-8")
            yield path


def main(argv: list) -> int:
    counts: dict = {}
    with tempfile.TemporaryDirectory() as tmp:
        for path in plates(argv, Path(tmp)):
            try:
                o = simt_equal.compare(load_plate(path), size=(64, 36))
                key = f"{'same' if o.same else 'DIFFERENT'} ({o.build})"
                print(f"{key:24} {path.name} {o.why[:160]}", flush=True)
            except FormaError as e:  # a plate with no Blink port
                key = "no Blink port"
                print(f"{key:24} {path.name} {str(e).splitlines()[0][:160]}", flush=True)
            counts[key] = counts.get(key, 0) + 1
    print(", ".join(f"{v} {k}" for k, v in sorted(counts.items())))
    return 1 if any(k.startswith("DIFFERENT") for k in counts) else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:] or ["committed"]))
