"""A sweep of public Shadertoy shaders through every path, as a new user would run them:
N single-image-pass exports (no inputs) drawn at random (a fixed seed) from a local clone
of github.com/wurishi/shadertoygraph (export/*.json, about 96,800 API exports), each
imported, ported to every target and checked. Nothing is kept in the repository: the
shaders are their authors' (most under Shadertoy's default CC BY-NC-SA 3.0), so only
their ids and the results are reported (docs/importers.md quotes a run). A benchmark of
coverage, not a test.

    python scripts/sweep.py SHADERTOYGRAPH_GIT_DIR OUT_DIR [N] [SEED] [--skip ID ...]
"""
from __future__ import annotations

import json
import random
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
GROUPS = {"td": "td,tdsetup", "blink": "blink,nk,nukesetup", "wgsl": "wgsl"}


def pick(git_dir: str, n: int, seed: int, skip: set) -> list[tuple[str, str]]:
    """(id, export text) of n single-image-pass exports without inputs."""
    names = subprocess.run(["git", "--git-dir", git_dir, "ls-tree", "-r", "--name-only", "HEAD",
                            "export"], capture_output=True, text=True, check=True).stdout.split()
    random.Random(seed).shuffle(names)
    out = []
    for name in names:
        sid = name.split("/")[1].split("_")[0]
        if len(out) >= n or sid in skip:
            if len(out) >= n:
                break
            continue
        text = subprocess.run(["git", "--git-dir", git_dir, "show", f"HEAD:{name}"],
                              capture_output=True, text=True).stdout
        try:
            doc = json.loads(text)
        except ValueError:
            continue
        passes = (doc.get("Shader") or doc).get("renderpass", [])
        if len(passes) == 1 and passes[0].get("type") == "image" and not passes[0].get("inputs"):
            out.append((sid, text))
    return out


def forma(*argv: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "forma.cli", *argv], cwd=ROOT,
                          capture_output=True, text=True)


def one_line(p: subprocess.CompletedProcess) -> str:
    lines = [x for x in (p.stderr + p.stdout).splitlines() if "error" in x] or [""]
    return lines[0].strip()[:300]


def sweep(sid: str, text: str, out: Path, number: int) -> dict:
    src = out / "src" / f"{sid}.json"
    src.write_text(text, encoding="utf-8")
    plate = out / "plates" / f"st_{sid.lower()}.glsl"
    p = forma("import", "shadertoy", str(src), "--name", plate.stem, "-o", str(plate), "--force",
              "--plate", str(number))
    row = {"id": sid, "imported": p.returncode == 0, "import_error": one_line(p) if p.returncode else ""}
    if p.returncode:
        return row
    ported = []
    for t, group in GROUPS.items():
        p = forma("port", str(plate), "--out", str(out / "ports"), "--target", group)
        row[t] = "ported" if p.returncode == 0 else one_line(p)
        if p.returncode == 0:
            ported.append(group)
    p = forma("check", str(plate), "--ports", str(out / "ports"), "--target", ",".join(ported),
              "--json", "-j", "1", "--out", str(out / "check-out"))
    rows = json.loads(p.stdout[p.stdout.index("["):]) if "[" in p.stdout else []
    row["check"] = "pass" if rows and p.returncode == 0 else "fail"
    row["failing"] = [f"{r['target']} {r['tuple']}: {r['note'][:160]}" for r in rows
                      if r["verdict"] != "ok"]
    return row


def main(argv: list[str]) -> None:
    skip = set(argv[argv.index("--skip") + 1:]) if "--skip" in argv else set()
    argv = argv[:argv.index("--skip")] if "--skip" in argv else argv
    git_dir, out = argv[0], Path(argv[1])
    n, seed = int(argv[2]) if len(argv) > 2 else 120, int(argv[3]) if len(argv) > 3 else 2026
    for d in ("src", "plates", "ports"):
        (out / d).mkdir(parents=True, exist_ok=True)
    rows = []
    for i, (sid, text) in enumerate(pick(git_dir, n, seed, skip)):
        rows.append(sweep(sid, text, out, 1200 + i))
        print(json.dumps(rows[-1]), flush=True)
    done = [r for r in rows if r["imported"]]
    summary = {"shaders": len(rows), "imported": len(done),
               **{t: sum(r.get(t) == "ported" for r in done) for t in GROUPS},
               "check_pass": sum(r.get("check") == "pass" for r in done)}
    print(json.dumps(summary))


if __name__ == "__main__":
    main(sys.argv[1:])
