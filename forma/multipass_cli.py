"""`forma import shadertoy` of a multipass export, and `forma check NAME.passes.json`:
the multipass plate's commands, apart from the single plate's in cli.py."""
from __future__ import annotations

import json
import sys
from pathlib import Path

from transpile.errors import FormaError
from transpile.files import write_set


def import_multipass(args, src: Path, shaders: Path, next_number, importer) -> int:
    """The manifest and its pass plates, written together or not at all; `importer`:
    transpile/importers/shadertoy_passes.py or isf_passes.py."""
    from transpile import multipass
    from transpile.importers import plate_text
    from transpile.importers.passes_carry import renumber
    name = args.name or src.stem
    if args.out and not multipass.is_manifest(args.out):
        raise FormaError(f"a multipass export imports as a manifest: give -o NAME"
                         f"{multipass.SUFFIX}, not {args.out}")
    out = Path(args.out) if args.out else shaders / f"{name}{multipass.SUFFIX}"
    name = out.name[:-len(multipass.SUFFIX)]
    folder = out.parent
    from transpile.plate import check_file_name
    check_file_name(folder / f"{name}_image.glsl")  # each pass plate's name is NAME_<pass>
    if out.exists() and not args.force:
        raise FormaError(f"{out} exists: give --name ANOTHER (or another -o), or --force")
    given = {"author": args.author, "licence": args.licence, "source": args.source,
             "title": args.title, "number": args.plate or 700}
    manifest, passes = importer.import_passes(src, name, given)
    # numbered once the passes are known (an alpha pass adds one): a run of free numbers,
    # the plates this import replaces aside
    number = args.plate or next_number(folder, [out, *(folder / p for p, _ in passes)],
                                       len(passes))
    renumber(passes, number)
    files = {}
    for plate, imported in passes:
        if args.header:
            from forma.cli import read_header_json
            imported.header.update(read_header_json(Path(args.header)))
        text, _ = plate_text.load_back(imported, folder / plate, str(src))
        files[folder / plate] = text
        for key, message in imported.notes:
            pos = plate_text.header_line(text, key)
            print(f"{folder / plate}:{pos.line}:{pos.col}: note: {message}", file=sys.stderr)
    files[out] = json.dumps(manifest, indent=2, ensure_ascii=True) + "\n"
    write_set(files)
    multipass.load(out)  # what was written loads back as a multipass plate
    # about the file imported: each pass's, once (an ISF file's passes share its notes)
    for line in dict.fromkeys(note.line() for _, imported in passes
                              for note in imported.source_notes):
        print(line, file=sys.stderr)
    print(f"wrote {out} and {len(passes)} pass plates (PL. {number}-{number + len(passes) - 1}); "
          f"next: forma port {out} && forma check {out}")
    return 0


def multipass_angles(args) -> list:
    """The page's back ends a multipass check draws the chain on: every one --angle
    names wherever chromium is, so a chain is checked against the page by default;
    without it a note (an error with --page)."""
    from forma.cli import page_angles
    from harness import page
    angles = page_angles(args.angle)
    why = page.missing()
    if why is None:
        return angles
    if args.page:
        raise FormaError(why)
    print(f"note: no page rows: {why}", file=sys.stderr)
    return []


def check_multipass(paths: list, chosen: list, as_json: bool, angles=(), out=None,
                    ports: Path | None = None) -> int:
    from harness import multipass as chain
    from transpile.plate import read_source
    if not chosen and not angles:
        raise FormaError("--target none checks nothing here: chromium, for the page's rows, "
                         "is missing")
    for path in paths:  # a manifest not there is the command line's mistake, not a failed
        read_source(Path(path))  # check: said before chromium starts (a row said it after)
    if angles and not as_json:
        from forma.cli import page_line
        print(page_line(angles))
    rows = []
    for path in paths:
        try:
            rows += chain.check(path, chosen, stream=None if as_json else sys.stdout,
                                angles=angles, out_dir=out, ports=ports, passes=True)
        except FormaError as e:
            rows.append({"plate": Path(path).name, "verdict": "FAIL", "note": e.headline()})
            if not as_json:
                print(f"{Path(path).name}: FAIL {e.headline()}")
    from harness.rows import PASSING
    bad = sum(r["verdict"] not in PASSING for r in rows)
    if as_json:
        print(json.dumps(rows, indent=2, sort_keys=True))
    else:
        print(f"{len(rows) - bad} passed, {bad} failed")
    return 0 if bad == 0 else 1
