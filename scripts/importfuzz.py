"""Mutated imports: N inputs (default 10,000) through `forma import`, none may crash.

    .venv/bin/python scripts/importfuzz.py [N] [SEED]

Seeds: the Shadertoy and ISF originals of tests/imported/, each Shadertoy one also as a
JSON export (with a texture channel and, for some, a Common tab), and a GLSL Sandbox
shader. A mutant has one to three edits: tests/fuzzing.py's word and byte edits, or a
JSON value (of the export, or of the ISF header) replaced by one of another kind, a key
dropped; some gain a byte-order mark, some go to another importer than their own.
Prints the counts of imported, refused and crashed (exit 3: anything but FormaError; or
an "internal error": a plate made that does not load back),
and exits 1 with the first crashes' inputs written beside the report if any crashed.
A short run is in tests/test_import.py.
"""
from __future__ import annotations

import collections
import contextlib
import io
import json
import random
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "tests"))
sys.path.insert(0, str(ROOT))

from fuzzing import byte_edit, word_edit  # noqa: E402

ORIGINALS = ROOT / "tests" / "imported" / "originals"
SANDBOX = """#ifdef GL_ES
precision mediump float;
#endif
uniform float time;
uniform vec2 mouse;
uniform vec2 resolution;
varying vec2 surfacePosition;
float ring(vec2 p) { return 0.5 + 0.5 * sin(length(p) * 40.0 - time); }
void main( void ) {
    vec2 p = gl_FragCoord.xy / resolution.xy;
    gl_FragColor = vec4(ring(p - mouse), p, 1.0);
}
"""
VALUES = [None, "", "x", "\\", "a\u0085b", "\u2028", "*/", "/*", 0, 1, -1, 3, 4, 1.5, 1e300,
          -0.0, True, False, [], [1, "a"], [0.5, 0.5], [1, 1, 1, 1], {}, {"a": 1}, ["x"],
          "image", "common", "buffer", "texture", "float", "color", "long", "point2D", "bool",
          "9abc", "gl_FragColor", "main", "u_t", "plate", "isf_main", "float", "level_r"]
KINDS = ("shadertoy", "isf", "glslsandbox")


def seeds() -> list:
    """[(importer, file suffix, text)]."""
    out = []
    for p in sorted(ORIGINALS.glob("*.glsl")):
        code = p.read_text(encoding="utf-8")
        out.append(("shadertoy", ".glsl", code))
        image = {"type": "image", "name": "Image", "code": code,
                 "inputs": [{"channel": 0, "ctype": "texture", "src": "/media/a/t.png",
                             "sampler": {"wrap": "clamp", "filter": "mipmap"}}]}
        common = {"type": "common", "name": "Common", "code": "float common_k() { return 1.0; }"}
        doc = {"Shader": {"info": {"id": "abcDEF", "name": p.stem, "username": "someone",
                                   "description": "a shader"},
                          "renderpass": [image] + ([common] if len(out) % 2 else [])}}
        out.append(("shadertoy", ".json", json.dumps(doc, indent=1)))
    out += [("isf", ".fs", p.read_text(encoding="utf-8")) for p in sorted(ORIGINALS.glob("*.fs"))]
    out.append(("glslsandbox", ".glsl", SANDBOX))
    return out


def paths(value, at=()) -> list:
    """Every path into a JSON value, the root's included."""
    out = [at]
    if isinstance(value, dict):
        for k, v in value.items():
            out += paths(v, at + (k,))
    elif isinstance(value, list):
        for i, v in enumerate(value):
            out += paths(v, at + (i,))
    return out


def json_edit(rnd, value):
    """A value somewhere replaced by one of another kind, or a key dropped."""
    at = rnd.choice(paths(value)[1:] or [()])
    if not at:
        return rnd.choice(VALUES)
    parent = value
    for k in at[:-1]:
        parent = parent[k]
    if isinstance(parent, dict) and rnd.random() < 0.2:
        del parent[at[-1]]
    else:
        parent[at[-1]] = rnd.choice(VALUES)
    return value


def isf_header_edit(rnd, text: str) -> str:
    start, end = text.find("/*"), text.find("*/")
    try:
        head = json.loads(text[start + 2:end])
    except ValueError:
        return word_edit(rnd, text)
    return text[:start + 2] + json.dumps(json_edit(rnd, head), ensure_ascii=False) + text[end:]


def mutate(rnd, kind: str, suffix: str, text: str) -> bytes:
    for _ in range(rnd.randint(1, 3)):
        how = rnd.random()
        if suffix == ".json" and how < 0.6:
            try:
                text = json.dumps(json_edit(rnd, json.loads(text)), ensure_ascii=False)
            except ValueError:
                text = word_edit(rnd, text)
        elif kind == "isf" and how < 0.5:
            text = isf_header_edit(rnd, text)
        elif how < 0.9:
            text = word_edit(rnd, text)
        else:
            data = byte_edit(rnd, text.encode("utf-8", "surrogatepass"))
            return (b"\xef\xbb\xbf" if rnd.random() < 0.1 else b"") + data
    return (b"\xef\xbb\xbf" if rnd.random() < 0.1 else b"") + text.encode("utf-8", "surrogatepass")


def import_one(kind: str, src: Path, out: Path) -> tuple[int, str]:
    """(forma's exit status, the first line it wrote to stderr)."""
    from forma.cli import main
    err = io.StringIO()
    with contextlib.redirect_stderr(err), contextlib.redirect_stdout(io.StringIO()):
        status = main(["import", kind, str(src), "-o", str(out), "--force", "--plate", "990"])
    return status, (err.getvalue().splitlines() or [""])[0]


def run(n: int, seed: int = 0, keep: Path | None = None) -> dict:
    """{"imported", "refused", "crashed": counts, "crashes": [(importer, file, line)],
    "why": Counter of the refusals' first words}."""
    rnd = random.Random(seed)
    pool = seeds()
    counts, why = collections.Counter(), collections.Counter()
    crashes = []
    tmp = Path(tempfile.mkdtemp(prefix="importfuzz-"))
    for i in range(n):
        kind, suffix, text = rnd.choice(pool)
        data = mutate(rnd, kind, suffix, text)
        if rnd.random() < 0.05:
            kind = rnd.choice(KINDS)  # the wrong importer: a refusal naming the right one
        src = (keep or tmp) / f"mutant{i if keep else ''}{suffix}"
        src.write_bytes(data)
        status, line = import_one(kind, src, tmp / "out.glsl")
        if status == 130:  # forma's handler made a SIGTERM or Ctrl-C its exit 130: stop here
            raise KeyboardInterrupt
        if status == 2 and "internal error" in line:
            status = 3  # load_back's: the importer made a plate that does not load
        outcome = {0: "imported", 2: "refused", 3: "crashed"}.get(status, f"exit {status}")
        counts[outcome] += 1
        if status == 2:
            why[" ".join(line.partition(" error: ")[2].split()[:4])] += 1
        if status not in (0, 2):
            crashes.append((kind, str(src), line))
        elif keep:
            src.unlink()
    return dict(counts, crashes=crashes, why=why)


def main() -> int:
    n = int(sys.argv[1]) if len(sys.argv) > 1 else 10_000
    seed = int(sys.argv[2]) if len(sys.argv) > 2 else 0
    keep = Path(tempfile.mkdtemp(prefix="importfuzz-crashes-"))
    result = run(n, seed, keep)
    crashes, why = result.pop("crashes"), result.pop("why")
    print(f"{n} mutants (seed {seed}): " + ", ".join(f"{v} {k}" for k, v in sorted(result.items())))
    for words, count in why.most_common(8):
        print(f"  {count:6d} refused: {words} ...")
    for kind, file, line in crashes[:20]:
        print(f"  crash: forma import {kind} {file}: {line}")
    return 1 if crashes else 0


if __name__ == "__main__":
    sys.exit(main())
