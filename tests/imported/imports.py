"""How the imported plates here were made: each shader of originals/ (verbatim; a
Shadertoy shader's licence is in its own text, the ISF ones' in LICENSE-ISF-Files;
SOURCES.md and SOURCES-ISF.md say where each came from) imported with one
`forma import shadertoy` or `forma import isf` command, the arguments imports.json
gives, and, where headers/<name>.json exists, the header keys it adds (thresholds with
their reasons).

    python tests/imported/imports.py [OUT_DIR]     (default: tests/imported/plates)
"""
from __future__ import annotations

import json
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent.parent))
from forma.cli import main  # noqa: E402

IMPORTS = json.loads((HERE / "imports.json").read_text(encoding="utf-8"))


def command(entry: dict, out_dir: Path) -> list[str]:
    """The one command that imports `entry`."""
    argv = ["import", entry["kind"], str(HERE / "originals" / entry["file"]), "--name", entry["name"],
            "-o", str(out_dir / f"{entry['name']}.glsl"), "--force", "--title", entry["title"],
            "--author", entry["author"], "--licence", entry["licence"], "--source", entry["source"],
            "--plate", str(entry["plate"])]
    header = HERE / "headers" / f"{entry['name']}.json"
    return argv + (["--header", str(header)] if header.exists() else [])


def run(out_dir: Path) -> int:
    return max(main(command(e, out_dir)) for e in IMPORTS)


if __name__ == "__main__":
    sys.exit(run(Path(sys.argv[1]) if len(sys.argv) > 1 else HERE / "plates"))
