"""The check behind `forma check`: the committed ports are what the transpiler emits
now, every source validates, and every port renders what the page renders at the
plate's tuples."""
from __future__ import annotations

import contextlib
import difflib
import hashlib
import sys
from pathlib import Path

from . import images, render, sensitivity
from .rows import HEAD, Report, Row, fmt_row  # noqa: F401 (the check's rows, re-exported)
from .targets import Target, ports_dir
from transpile import glslang, multipass, undefined
from transpile.backends import refusal
from transpile.backends.common import Options
from transpile.errors import FormaError
from transpile.plate import Plate

THUMB_WIDTH = 80  # the card (318 px) shrunk 4 times: the bulb's 60 rows stay under 1 MB


def thresholds(plate: Plate, stress: bool = False, page: str | None = None) -> dict:
    """The defaults, with any the plate sets in its header (each with a reason); for
    `forma stress` (float32 against float64), its STRESS.THRESHOLDS over those; for the
    page on one of ANGLE's back ends, its PAGE.<ANGLE>.THRESHOLDS."""
    out = dict(images.THRESHOLDS)
    sections = [plate.header.get("THRESHOLDS", {})]
    if stress:
        sections.append(plate.header.get("STRESS", {}).get("THRESHOLDS", {}))
    if page:
        sections.append(plate.header.get("PAGE", {}).get(page.upper(), {}).get("THRESHOLDS", {}))
    for section in sections:  # their shape is the schema's (transpile/schema/)
        out.update({key: spec["VALUE"] for key, spec in section.items()})
    return out


def golden_diff(target: Target, plate: Plate, emitted: str, ports: Path) -> str | None:
    return text_diff(target.path(plate, ports), emitted)


def text_diff(path: Path, emitted: str) -> str | None:
    """None where the committed file is `emitted`, else their diff (40 lines at most)."""
    committed = path.read_text(encoding="utf-8") if path.exists() else ""
    if committed == emitted:
        return None
    diff = difflib.unified_diff(committed.splitlines(), emitted.splitlines(),
                                f"{path} (committed)", f"{path} (emitted now)", lineterm="")
    return "\n".join(list(diff)[:40])


class Checker:
    def __init__(self, out_dir: Path, ports: Path | None = None, stream=None, quiet=False,
                 options: Options | None = None, report_dir: Path | None = None,
                 inputs: dict | None = None, progress=None, headers: dict | None = None):
        self.options = options or Options()
        # {plate path, resolved: its chains' header} (transpile.multipass.headers): what a
        # pass plate's committed WGSL port opens with
        self.headers = headers or {}
        self.progress = progress  # called with "PLATE TARGET" as each target's work begins
        self.inputs = inputs or {}  # --input: index -> image, for every path alike
        self.out_dir = out_dir
        self.report_dir = report_dir  # where every render row leaves its PNGs
        self.ports = ports_dir() if ports is None else ports
        self.stream = stream or sys.stdout  # looked up now: a caller may have replaced it
        self.quiet = quiet
        self.report = Report()
        self.maps: dict = {}  # sensitivity maps of this run, by tuple
        self.mutants: dict = {}  # --mutants: plate -> {target: harness.mutants.Tally}

    def add(self, row: Row):
        self.report.rows.append(row)
        if not self.quiet:
            print(fmt_row(row), file=self.stream, flush=True)

    def plate(self, plate: Plate, targets: list[Target]):
        glslang.check_es(plate.source, str(plate.path))
        for target in targets:
            self.target(plate, target)

    def target(self, plate: Plate, target: Target, renders: bool = True):
        """One unit of a check: the plate on one target (the plate's source validated);
        `renders` False: its static rows only (a pass plate its chain renders)."""
        if self.progress is not None:
            self.progress(f"{plate.name} {target.name}")
        if self.static(plate, target) and target.render is not None and renders:
            self.renders(plate, target, thresholds(plate))

    def fix(self, plate: Plate) -> str:
        return f"forma port {plate.path}" + (
            "" if self.ports.resolve() == ports_dir().resolve() else f" --out {self.ports}")

    def emitted(self, plate: Plate, target: Target) -> str:
        """The port as forma port writes it: a pass plate's WGSL under its chain's header."""
        return multipass.headed(target.name, target.emit(plate, self.options),
                                self.headers.get(str(plate.path.resolve()), ""))

    def static(self, plate: Plate, target: Target) -> bool:
        try:
            why = refusal.refusal(target.name, plate, self.options)
            if why is not None:
                return self.refused(plate, target, why)
            emitted = self.emitted(plate, target)
        except FormaError as e:
            self.add(Row(plate.name, target.name, "emit", {}, {}, "FAIL",
                         e.located(str(plate.path), plate.source).headline()))
            return False
        record = refusal.record(plate, self.ports, target.name)
        if not self.options.specialised and record.exists():
            self.add(Row(plate.name, target.name, "golden", {}, {}, "FAIL",
                         f"{record} records a refusal, but {target.name} ports {plate.name} "
                         f"now: run '{self.fix(plate)}' and remove {record}"))
            return False
        diff = None if self.options.specialised else golden_diff(target, plate, emitted, self.ports)
        if diff is not None:
            path = target.path(plate, self.ports)
            what = "is not what forma emits now" if path.exists() else "is missing"
            self.add(Row(plate.name, target.name, "golden", {}, {}, "FAIL",
                         f"{path} {what} (run '{self.fix(plate)}')" +
                         (f":\n{diff}" if path.exists() else "")))
            return False
        try:
            target.validate(emitted, str(target.path(plate, self.ports)), plate)
        except FormaError as e:
            self.add(Row(plate.name, target.name, "validate", {}, {}, "FAIL", e.headline()))
            return False
        what = "specialised, validates" if self.options.specialised else "golden text, validates"
        self.add(Row(plate.name, target.name, "static", {}, {}, "ok", what))
        return True

    def refused(self, plate: Plate, target: Target, why: str) -> bool:
        """The row of a target that refuses the plate by name (`why`, the located line):
        `refused` where the committed record holds that line and no port of the target
        is left; a specialised port has no record, its refusal is its row. False: no
        render follows."""
        fail = None if self.options.specialised else self.unrecorded(plate, target, why)
        if fail is not None:
            self.add(Row(plate.name, target.name, "golden", {}, {}, "FAIL", fail))
        else:
            self.add(Row(plate.name, target.name, "static", {}, {}, "refused", why))
        return False

    def unrecorded(self, plate: Plate, target: Target, why: str) -> str | None:
        """What is wrong with the committed record of the refusal `why`, or None."""
        record = refusal.record(plate, self.ports, target.name)
        port = target.path(plate, self.ports)
        if not record.exists():
            return f"{record} is missing: {why} (run '{self.fix(plate)}')"
        diff = text_diff(record, why + "\n")
        if diff is not None:
            return f"{record} is not the refusal forma gives now (run '{self.fix(plate)}'):\n{diff}"
        if port.exists():
            return (f"{port} is left from a port, but {target.name} refuses {plate.name} now "
                    f"({record}): remove it")
        return None

    def renders(self, plate: Plate, target: Target, limits: dict):
        def port(values, t):
            return target.render(plate, values, render.CARD, t, options=self.options,
                                 inputs=self.images(plate))[0]
        # a tuple a render of one port text: Blink's binary kept running for them
        with (target.session or contextlib.nullcontext)():
            self.tuples(plate, target.name, port, limits, target.backend.default_mode)

    def page(self, plate: Plate, angle: str):
        """The canonical source as the page draws it, on one of ANGLE's back ends,
        against the same source on moderngl: is the reference what the page shows?"""
        from . import page
        if self.progress is not None:
            self.progress(f"{plate.name} page/{angle}")

        def drawn(values, t):
            return page.render_page(plate, values, render.CARD, t, angle=angle,
                                    off=self.options.off, inputs=self.images(plate))[0]
        self.tuples(plate, f"page/{angle}", drawn, thresholds(plate, page=angle), None)

    def tuples(self, plate: Plate, name: str, draw, limits: dict, default_mode: str | None):
        """Every tuple of the plate: the canonical render against `draw(values, t)`, on
        the pixels float32 holds still (harness/sensitivity.py)."""
        tuples = plate.tuples()
        for i, values in enumerate(tuples):
            t = values.pop("u_t", 0.0) if "u_t" in values else 0.0
            if default_mode is not None:  # a port's baked params; the page has none
                values = self.specialised_values(plate, values, default_mode)
            canon, _ = render.render_canonical(plate, values, render.CARD, t,
                                               off=self.options.off, inputs=self.images(plate))
            other = draw(values, t)
            # where no pixel differs beyond the tolerance and the whole image passes, the
            # map cannot move the verdict: it is measured for the report only (a cold
            # check's cost, docs/checking.md); a sub-level mean difference needs its floor
            # the canonical side's arrays made once for the row and the map's nudges, the
            # pair's for every figure below
            ref = images.Side(canon)
            pair = images.Pair(ref, other)
            moved = sensitivity.moved(pair).any()
            whole = None if moved else pair.agreement()  # judge's, when no map
            smap = (self.sensitivity(plate, values, t, ref)
                    if self.report_dir is not None or moved
                    or whole.failures(limits, own_nonfinite=True) else None)
            row = self.judged(plate, name, f"#{i + 1}/{len(tuples)}", values, canon, other,
                              smap, limits, whole, pair)
            if row.verdict == "FAIL" and smap is not None and not smap.libm:
                # the libm nudges cost as much again: only where the uniforms' fail
                smap = self.sensitivity(plate, values, t, ref, libm=True)
                row = self.judged(plate, name, row.tuple, values, canon, other, smap, limits,
                                  whole, pair)
            if row.verdict == "FAIL":
                row.note += undefined_note(plate)
                row.note += " — images in " + str(self.keep(plate, name, i, canon, other, smap))
            if self.report_dir is not None:
                row.images, row.thumbs = self.thumbnails(plate, name, i, canon, other, smap)
            self.add(row)

    def sensitivity(self, plate: Plate, values: dict, t: float, canon,
                    libm: bool = False) -> sensitivity.Map:
        """The tuple's map, once for every target in a run (its renders are cached too)."""
        key = (str(plate.path), plate.source, repr(sorted(values.items())), t,
               repr(sorted(self.options.off)), repr(sorted(self.inputs)), libm)
        if key not in self.maps:
            self.maps[key] = sensitivity.sensitivity(plate, values, render.CARD, t,
                                                     self.options.off, self.images(plate), canon,
                                                     libm)
        return self.maps[key]

    def judged(self, plate: Plate, name: str, where: str, values: dict, canon, other,
               smap: sensitivity.Map | None, limits: dict, whole=None, pair=None) -> Row:
        return judge(plate.name, name, where, values, canon, other, smap, limits, whole, pair)

    def images(self, plate: Plate) -> list:
        """The images on the plate's inputs: --input where given, else each DEFAULT."""
        from .inputs import for_plate
        return for_plate(plate, self.inputs)

    def specialised_values(self, plate: Plate, values: dict, default_mode: str) -> dict:
        """A baked param renders at its baked value: the port has no other."""
        from transpile.backends.common import param_modes
        if not self.options.specialised:
            return values
        modes = param_modes(plate, self.options, default_mode)
        return {n: (self.options.bake.get(n, plate.param(n).default) if modes[n] == "baked" else v)
                for n, v in values.items()}

    def thumbnails(self, plate, name: str, i: int, canon, port, smap) -> tuple[dict, dict]:
        """The row's four PNGs in the report's folder, full size, and their thumbnails in
        `thumbs/`, named by their pixels' hash: a port that draws the canonical picture,
        an empty diff and a tuple's map (alike for every target) are one file each, which
        keeps the page and its thumbnails small. Paths relative to the folder."""
        rel = Path(plate.name) / folder_name(name) / f"tuple-{i + 1}"
        full, small = {}, {}
        for what, img in (("canonical", canon), ("port", port),
                          ("diff", images.diff_image(canon, port)),
                          ("map", sensitivity.map_image(canon, smap))):
            images.write_image(img, self.report_dir / rel / f"{what}.png")
            full[what] = (rel / f"{what}.png").as_posix()
            thumb = images.thumbnail(img, THUMB_WIDTH, keep_peaks=what in ("diff", "map"))
            name_ = "thumbs/" + hashlib.sha1(thumb.tobytes()).hexdigest()[:16] + ".png"
            if not (self.report_dir / name_).exists():
                images.write_image(thumb, self.report_dir / name_)
            small[what] = name_
        return full, small

    def keep(self, plate, name: str, i, canon, port, smap=None) -> Path:
        """A failing render leaves canonical, port and diff images for a person to look at."""
        return keep_images(self.out_dir / plate.name / folder_name(name) / f"tuple-{i + 1}",
                           canon, port, smap)


def keep_images(d: Path, canon, port, smap=None) -> Path:
    """The canonical, port and diff images (and the map) of a failing render, in `d`."""
    images.write_image(canon, d / "canonical.exr")
    images.write_image(canon, d / "canonical.png")
    images.write_image(port, d / "port.exr")
    images.write_image(port, d / "port.png")
    images.write_image(images.diff_image(canon, port), d / "diff.png")
    if smap is not None:
        images.write_image(sensitivity.map_image(canon, smap), d / "map.png")
    return d


def undefined_note(plate: Plate) -> str:
    """Where the plate reads a value GLSL leaves undefined (transpile/undefined.py), a
    failing row says so: the renders may differ there with no port at fault."""
    found = undefined.find(plate.unit)
    if not found:
        return ""
    more = f" (and {len(found) - 3} more)" if len(found) > 3 else ""
    return ("; the shader's own undefined values, which every host fills as it likes: "
            + ", ".join(str(u) for u in found[:3]) + more)


def judge(plate: str, name: str, where: str, values: dict, canon, other,
          smap: sensitivity.Map | None, limits: dict,
          whole: images.Agreement | None = None, pair: images.Pair | None = None) -> Row:
    """The verdict on the stable pixels; the unstable share, and whether the port's
    differences lie there, beside it. No map (None): the port differs nowhere, and the
    verdict is the whole image's. `whole`: the whole image's figures, where the caller
    has compared them already; `pair`: the caller's images.Pair of the two."""
    pair = pair or images.Pair(canon, other)
    whole = whole or (pair.agreement() if smap is None
                      or smap.share > sensitivity.MOST_UNSTABLE else None)
    if smap is None:
        agreement = whole
        fails = agreement.failures(limits, own_nonfinite=True)
        return Row(plate, name, where, values, dict(agreement.as_dict(), unstable=None),
                   "FAIL" if fails else "ok", _joined("; ".join(fails), _own(agreement)))
    agreement = pair.agreement(where=smap.stable)
    raised = smap.floor > limits["mean"]
    stable = agreement.failures(dict(limits, mean=smap.floor) if raised else limits,
                                own_nonfinite=True)
    whole_fails = None
    if smap.share > sensitivity.MOST_UNSTABLE:
        # too few stable pixels to judge by: the whole image must then agree at the
        # plate's thresholds (a measured WHY where the plate loosens one), as before the map
        whole_fails = whole.failures(limits, own_nonfinite=True)
    metrics = dict(agreement.as_dict(), unstable=smap.share)
    share = f"{smap.share:.2g} % of pixels unstable in float32" + (
        f", float32's own mean {smap.floor:.3g} on the rest" if raised else "")
    # each figure named by the pixels it is over: the stable ones, or the whole image
    fails = ["; ".join(stable) + (f" on the stable pixels ({share})" if smap.share or raised
                                  else "")] if stable else []
    if whole_fails:
        fails.append(f"float32 cannot hold {smap.share:.3g} % of the pixels still: too few "
                     f"stable ones to judge a port by, and the whole image fails too "
                     f"({', '.join(whole_fails)})")
    if fails:
        note = "; ".join(fails)
    elif not smap.share and not raised:
        note = ""
    elif whole_fails is not None:
        note = f"{share}: judged on the whole image, at the plate's thresholds"
    else:
        note = share + _where_differences(pair.differing(), smap.unstable)
    return Row(plate, name, where, values, metrics, "FAIL" if fails else "ok",
               _joined(note, _own(agreement)))


def _own(agreement: images.Agreement) -> str:
    """The reference's own non-finite values: the source's, shown by the page as well."""
    n = agreement.source_nonfinite
    if not n:
        return ""
    return (f"the canonical render itself has {n} non-finite value{'s' if n > 1 else ''} "
            "(the source's own), held to the same in the port")


def _joined(*parts: str) -> str:
    return "; ".join(p for p in parts if p)


def _where_differences(differ, unstable) -> str:
    """Where a passing port's differing pixels (any channel over 1 level) lie."""
    there, elsewhere = int((differ & unstable).sum()), int((differ & ~unstable).sum())
    if not there:
        return ""
    if not elsewhere:
        return ", all differences there"
    return f", {100.0 * there / (there + elsewhere):.0f} % of the differing pixels there"


def folder_name(target: str) -> str:
    """A row's target as one folder name: page/gl is page-gl."""
    return "-".join(target.split("/"))
