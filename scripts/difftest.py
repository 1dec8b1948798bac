"""The long differential run: N generated programs through every port.

    .venv/bin/python scripts/difftest.py N [--seed S] [--size 8] [--targets td,blink,wgsl]
                                           [--start K] [--out DIR] [--reduce]

Prints the table (harness/difftest.py: per target the counts of ok / refused / invalid /
differs / crash, the refusal reasons, median seconds per stage) and, with --reduce, writes
each bug's reduced plate into DIR (one per target, variant, class and reason). Exits 1 on
any bug class.
"""
from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from harness import difftest  # noqa: E402
from harness.progen_expr import KNOWN  # noqa: E402
from harness.reduce import Reducer, text_of  # noqa: E402


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("n", type=int)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--start", type=int, default=0)
    ap.add_argument("--size", type=int, default=8)
    ap.add_argument("--targets", default=",".join(difftest.RENDERED))
    ap.add_argument("--variants", default="rotate",
                    help="comma-separated of plain,bake,live,off; rotate (the default): plain "
                         "and one specialised variant in turn")
    ap.add_argument("--out", type=Path, default=Path("difftest-found"))
    ap.add_argument("--reduce", action="store_true")
    ap.add_argument("--avoid-known", action="store_true",
                    help="leave out the constructs of known bug classes (progen_expr.KNOWN)")
    ap.add_argument("--budget", type=int, default=150, help="tries per reduction")
    a = ap.parse_args(argv)
    size = (a.size, a.size)
    targets = a.targets.split(",")
    variants = a.variants if a.variants == "rotate" else a.variants.split(",")
    start = time.time()
    seen = already_reduced(a.out) if a.reduce else set()

    def progress(k, run):
        if run.programs % 10 == 0:  # the table so far, for a run stopped before its end
            a.out.mkdir(parents=True, exist_ok=True)
            (a.out / f"table_seed{a.seed}.txt").write_text(difftest.table(run) + "\n")
        bugs = [b for b in run.bugs() if b.k == k]
        print(f"#{k} {time.time() - start:.0f}s " + (" ".join(
            f"{b.target}/{b.variant}:{b.outcome.cls}" for b in bugs) or "ok"), flush=True)
        for b in bugs:
            print(f"    {b.target}/{b.variant} {b.outcome.cls}: {difftest.short(b.outcome.reason)}",
                  flush=True)
        for b in bugs:
            # one reduction per message (a miscompile's numbers differ each time: per variant)
            key = bug_key(b.target, b.variant, b.outcome.cls, b.outcome.reason)
            if a.reduce and key not in seen:
                seen.add(key)
                try:
                    write_reduced(a, b, size)
                except Exception as e:  # noqa: BLE001 - a failed reduction leaves the run going
                    print(f"  reduction failed: {type(e).__name__}: {e}", flush=True)
    a.avoid = KNOWN if a.avoid_known else frozenset()
    run = difftest.run(a.n, a.seed, targets, variants, size, a.start, progress, a.avoid)
    print(difftest.table(run))
    return 1 if run.bugs() else 0


def bug_key(target, variant, cls, reason) -> tuple:
    return (target, cls, variant if cls == "differs" else difftest.short(reason)[:60])


def already_reduced(out: Path) -> set:
    """The bugs an earlier run reduced into `out` (its .txt notes): not again."""
    seen = set()
    for note in sorted(out.glob("*.txt")) if out.is_dir() else []:
        lines = note.read_text(encoding="utf-8").splitlines()
        what, _, cls = lines[0].partition(": ")[2].rpartition(": ")
        target, _, variant = what.partition(" / ")
        seen.add(bug_key(target, variant, cls, lines[1].partition("original: ")[2]))
    return seen


def write_reduced(a, bug, size):
    import tempfile
    from harness.progen import program
    plate = difftest.load_text(program(a.seed, bug.k, avoid=a.avoid), f"gen_{a.seed}_{bug.k}",
                               Path(tempfile.mkdtemp()))

    def fails(p):  # the same class; for a failed validation or a crash, the same message
        out = difftest.judge(p, bug.target, bug.variant, size)
        return out is not None and out.cls == bug.outcome.cls and (
            out.cls == "differs" or difftest.short(out.reason) == difftest.short(bug.outcome.reason))
    small = Reducer(fails, a.budget).reduce(plate)
    a.out.mkdir(parents=True, exist_ok=True)
    name = f"s{a.seed}{'a' if a.avoid else ''}_k{bug.k}_{bug.target}_{bug.variant}_{bug.outcome.cls}"
    (a.out / f"{name}.glsl").write_text(text_of(small), encoding="utf-8")
    final = difftest.judge(small, bug.target, bug.variant, size)
    (a.out / f"{name}.txt").write_text(
        f"seed {a.seed} program {bug.k}{' (avoid-known)' if a.avoid else ''}: "
        f"{bug.target} / {bug.variant}: {bug.outcome.cls}\n"
        f"original: {bug.outcome.reason}\nreduced: {final.cls if final else '-'}: "
        f"{final.reason if final else ''}\n", encoding="utf-8")
    print(f"  reduced to {a.out / (name + '.glsl')}", flush=True)


if __name__ == "__main__":
    sys.exit(main())
