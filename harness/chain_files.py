"""A multipass chain's own files beside its passes' ports: the TouchDesigner network
(NAME.passes.td.py) and the Nuke chain (NAME.passes.nuke.py, NAME.passes.nk). forma port
writes them (emitted); forma check holds the committed ones to what it would write now
and to their validation (static_rows), as a plate's ports are held (harness/check.py):
a stale .nk once passed every check."""
from __future__ import annotations

from pathlib import Path

from transpile.errors import FormaError
from transpile.multipass import CHAIN_FILES

from .check import text_diff


def emitted(mp, chosen: list, ports: Path) -> tuple[dict, list]:
    """({path: text}, validated; notes): a chain's own files beside its passes' ports,
    the TouchDesigner network (NAME.passes.td.py) and, without feedback, the Nuke chain
    (NAME.passes.nuke.py, NAME.passes.nk); where a pass's port is refused by name, a
    note saying so instead of the files made of it, each note (the targets whose files
    it stands for, what it says)."""
    from transpile.backends.blink import chain
    from transpile.backends.td import network

    from .setup_run import run as run_setup
    out, notes = {}, []
    if any(t.name == "tdsetup" for t in chosen):
        why = refused(mp, "td")
        if why is not None:
            notes.append((("tdsetup",), f"no TouchDesigner network: {why}"))
        else:
            target = own_path(mp, "tdsetup", ports)
            text = network.emit(mp)
            network.validate(text, str(target), run_setup)
            out[target] = text
    nuke = {t.name for t in chosen} & {"nukesetup", "nk"}
    if nuke:
        why = refused(mp, "blink") or chain.refusal(mp)
        if why is not None:
            notes.append((tuple(sorted(nuke)), f"no Nuke chain: {why}"))
        else:
            out.update(_nuke_chain(mp, ports, nuke))
    return out, notes


def refused(mp, name: str) -> str | None:
    from transpile.backends.refusal import of_chain
    found = of_chain(mp, name)
    return None if found is None else f"pass {found[0].name}'s port is refused: {found[1]}"


def _nuke_chain(mp, ports: Path, which: set) -> dict:
    """{path: text} for the Nuke chain (one emitted() found no refusal of):
    NAME.passes.nuke.py (`nukesetup`), run in the fake nuke, and NAME.passes.nk (`nk`),
    read back by Tcl and pasted into it."""
    from transpile.backends.blink import chain, chain_nk

    from .nuke_paste import run as paste_nk
    from .nuke_run import run as run_nuke
    out = {}
    if "nukesetup" in which:
        target = own_path(mp, "nukesetup", ports)
        out[target] = chain.emit(mp)
        run_nuke(out[target], str(target))
    if "nk" in which:
        target = own_path(mp, "nk", ports)
        out[target] = chain_nk.emit(mp)
        chain_nk.validate(out[target], str(target), mp, paste_nk)
    return out


def static_rows(mp, chosen: list, ports: Path) -> list[dict]:
    """Rows {plate, pass, target, t, frame, metrics, verdict, note} for the chain's own
    files among `chosen`'s, a row a target: ok where the committed file is what forma port
    writes now and validates, FAIL where it differs, is missing, or does not validate; a
    file not made (a pass's port refused by name, a Nuke chain with feedback) has a
    `refused` row, or FAIL where one is left from an earlier port."""
    def row(target, verdict, note):
        return {"plate": mp.name, "pass": "static", "target": target, "t": None, "frame": None,
                "metrics": {}, "verdict": verdict, "note": note}
    from .targets import ports_dir
    fix = f"run 'forma port {mp.path}" + (
        "'" if ports.resolve() == ports_dir().resolve() else f" --out {ports}'")
    rows = []
    for target in sorted((t for t in chosen if t.name in CHAIN_FILES.values()),
                         key=lambda t: t.name):
        try:  # a target at a time: one file that does not validate hides no other
            files, notes = emitted(mp, [target], ports)
        except FormaError as e:
            rows.append(row(target.name, "FAIL", e.headline()))
            continue
        for path, text in sorted(files.items()):
            diff = text_diff(path, text)
            if diff is None:
                rows.append(row(target.name, "ok", "golden text, validates"))
            elif path.exists():
                rows.append(row(target.name, "FAIL",
                                f"{path} is not what forma emits now ({fix}):\n{diff}"))
            else:
                rows.append(row(target.name, "FAIL", f"{path} is missing ({fix})"))
        for _, note in notes:
            left = leftover(mp, target.name, ports)
            rows.append(row(target.name, "refused", note) if left is None else
                        row(target.name, "FAIL", f"{left} is left from an earlier port: "
                                                 f"remove it ({note})"))
    return rows


def own_path(mp, kind: str, ports: Path) -> Path:
    """Where the chain's file of `kind` (tdsetup, nukesetup, nk) is in `ports`."""
    return ports / (mp.name + next(e for e, k in CHAIN_FILES.items() if k == kind))


def leftover(mp, kind: str, ports: Path) -> Path | None:
    """The committed file of `kind` where the chain now has none of it, or None."""
    path = own_path(mp, kind, ports)
    return path if path.exists() else None


def pass_rows(mp, targets: list, ports: Path, out_dir: Path) -> list[dict]:
    """The static rows of each pass plate on each of `targets` (golden text under its
    chain's header, validation, a refusal's record), as a check of every plate gives
    them (harness/check.py): for a check that names the manifest alone, which otherwise
    rendered fresh ports and never read the committed ones."""
    import io

    from transpile.multipass import headers

    from .check import Checker
    plates: dict = {}
    for p in mp.passes:  # a plate two passes draw: its rows once, under the first's name
        plates.setdefault(str(p.plate.path.resolve()), p)
    plates = list(plates.values())
    checker = Checker(out_dir, ports, stream=io.StringIO(), quiet=True,
                      headers=headers([p.plate.path for p in plates], tolerant=True))
    rows = []
    for p in plates:
        for target in targets:
            checker.report.rows.clear()
            checker.target(p.plate, target, renders=False)
            rows += [{"plate": mp.name, "pass": p.name, "target": r.target, "t": None,
                      "frame": None, "metrics": {}, "verdict": r.verdict, "note": r.note}
                     for r in checker.report.rows]
    return rows
