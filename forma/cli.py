"""The `forma` command: port, render, diff, check, kit."""
from __future__ import annotations

import argparse
import json
import math
import os
import signal
import sys
from pathlib import Path

from transpile import project
from transpile.errors import FormaError, InternalError, did_you_mean
from transpile.files import write_set, write_text

from .progress import Progress

QUICK_FRAMES = 5


def plate_paths(names: list[str]) -> list[Path]:
    """Plates by name (`mandelbulb`) or path; none named means every plate in the
    project's shaders/."""
    shaders = project.active().shaders
    if not names:
        return sorted(p for p in shaders.glob("*.glsl"))
    out = []
    for n in names:
        p = Path(n)
        if not p.suffix and not p.exists():
            p = shaders / f"{n}.glsl"
            if not p.exists():
                known = [q.stem for q in shaders.glob("*.glsl")]
                raise FormaError(f"no plate '{n}' in {shaders}{did_you_mean(n, known)} "
                                 "(a plate is a name there or a path to a .glsl file)")
        elif not p.exists():  # the command line's mistake: said before a check starts
            raise FormaError("no such file", file=str(p))
        out.append(p)
    return out


def check_ranges(plate, values: dict, flag: str) -> None:
    """A value given for a param lies in its declared range: outside it, a port's loops
    (bounded by the range's ceiling) would not honour it, and nothing was measured there."""
    for name, v in values.items():
        if name in {p.name for p in plate.params}:
            p = plate.param(name)
            if not p.min <= v <= p.max:
                raise FormaError(f"{flag} {name}={v:g} lies outside its range {p.min:g}..{p.max:g}")


class Parser(argparse.ArgumentParser):
    """argparse, with its errors as one line like every other forma error."""

    def error(self, message):
        self.exit(2, f"forma: error: {message} (forma {self.prog.split(' ', 1)[-1]} --help)\n"
                  if " " in self.prog else f"forma: error: {message} (forma --help)\n")


def same_folder(a: Path, b: Path) -> bool:
    """The same folder however it is spelled (relative, through a link)."""
    return Path(a).resolve() == Path(b).resolve()


def load(path: Path):
    """Our front end first (its errors have columns and speak of plates), then glslang,
    which stays the judge: a plate it rejects fails however well we parsed it."""
    from transpile import glslang
    from transpile.plate import load_plate
    plate = load_plate(path)
    glslang.check_es(plate.source, str(path))
    return plate


def parse_values(pairs: list[str], flag: str = "--set") -> dict:
    out = {}
    for pair in pairs or []:
        name, sep, value = pair.partition("=")
        name = name.strip()
        try:
            number = float(value)
        except ValueError:
            sep = ""
        if not sep or not name:
            raise FormaError(f"{flag} takes NAME=NUMBER, not {pair!r}")
        if not math.isfinite(number):
            raise FormaError(f"{flag} {name}={value.strip()}: a param's value is a finite number")
        if name in out and out[name] != number:
            raise FormaError(f"{flag} gives {name} twice, as {out[name]:g} and {number:g}")
        out[name] = number
    return out


def parse_size(text: str) -> tuple[int, int]:
    """WIDTHxHEIGHT, within what the renderer can draw (harness.render.check_size)."""
    from harness.render import check_size
    try:
        w, h = (int(x) for x in text.lower().split("x"))
    except ValueError:
        raise FormaError(f"--size takes WIDTHxHEIGHT, not {text!r}")
    if w <= 0 or h <= 0:
        raise FormaError(f"--size takes WIDTHxHEIGHT, not {text!r}")
    check_size((w, h))
    return w, h


def port_options(args):
    """--bake NAME=VALUE[,..] --live NAME[,..] --off FEATURE[,..] as Options."""
    from transpile.backends.common import Options
    return Options(**port_choices(args))


def port_choices(args) -> dict:
    """Options' fields from the flags, without importing the back ends (a warm check's
    cost)."""
    bake = parse_values([x for b in (args.bake or []) for x in b.split(",") if x], "--bake")
    live = None
    if args.live is not None:
        live = frozenset(x for x in args.live.split(",") if x and x != "none")
        both = sorted(live & set(bake))
        if both:
            raise FormaError(f"--live and --bake both name {', '.join(both)}: a param is live "
                             "or baked, not both")
    off = frozenset(x for o in (args.off or []) for x in o.split(",") if x)
    return {"live": live, "bake": bake, "off": off}


def add_port_options(p):
    p.add_argument("--bake", action="append", metavar="NAME=VALUE[,..]",
                   help="fold params into the code at these values")
    p.add_argument("--live", metavar="NAME[,..]",
                   help="the params that stay live (TD uniforms, Blink knobs); the rest are baked")
    p.add_argument("--off", action="append", metavar="FEATURE[,..]",
                   help="switch scene features off (removed from the code)")


def target_names(names: str, known) -> list[str]:
    """--target's names, each one of `known` (in their order for all)."""
    chosen = list(known) if names == "all" else names.split(",")
    for n in chosen:
        if n == "all":
            raise FormaError("--target all stands alone (it is every target)")
        if n not in known:
            raise FormaError(f"unknown target '{n}'{did_you_mean(n, known)} "
                             f"(known: {', '.join(known)}, all)")
    return chosen


def targets(names: str):
    from harness.targets import TARGETS
    return [TARGETS[n] for n in target_names(names, TARGETS)]


# ---- subcommands ---------------------------------------------------------------------

def sources(names: list[str]) -> tuple[list[Path], list[Path]]:
    """(plates, chains) a command takes: those named, a NAME.passes.json being a chain;
    none named, every plate and every chain in the project's shaders/."""
    from transpile.multipass import SUFFIX, is_manifest
    if not names:
        return plate_paths([]), sorted(project.active().shaders.glob("*" + SUFFIX))
    plates = [n for n in names if not is_manifest(n)]
    return (plate_paths(plates) if plates else []), [Path(n) for n in names if is_manifest(n)]


def port_one(t, plate, options, ports: Path, explain, header: str = "") -> str:
    """One target's port of one plate, validated; `header`: its chains' order header,
    which a pass plate's WGSL module opens with (transpile.multipass.headers); with
    --explain, what it leaves out printed to `explain` (stdout, under the progress line)."""
    from transpile.multipass import headed
    try:
        text = headed(t.name, t.emit(plate, options), header)
    except FormaError as e:  # a refusal points into the plate it lowers
        raise e.located(str(plate.path), plate.source)
    t.validate(text, str(t.path(plate, ports)), plate)
    if explain is not None:
        from transpile.explain import explain as say
        print("\n".join(say(plate, t.name, options)), file=explain)
    return text


def port_plate(plate, chosen: list, options, ports: Path, explain, header: str,
               step) -> tuple[dict, int, list]:
    """({path: text}, families refused, notes): the plate's port on each target in
    `chosen`; in place of the files of a family its port refuses by name (transpile/
    backends/refusal.py), the refusal's record, and a note saying so. A stale file is
    named in a note, not removed: forma port removes nothing, and forma check fails
    while it stays."""
    from harness.targets import TARGETS
    from transpile.backends import refusal
    out, why, refusing, notes = {}, {}, {}, []
    for t in chosen:
        step(f"{plate.name} {t.name}")
        head = refusal.root(t.name).name
        if head not in why:
            try:
                why[head] = refusal.refusal(t.name, plate, options)
            except FormaError as e:  # not a refusal (an option naming no param): an error
                raise e.located(str(plate.path), plate.source)
        if why[head] is None:
            out[t.path(plate, ports)] = port_one(t, plate, options, ports, explain, header)
        else:
            refusing.setdefault(head, []).append(t.name)
    for head, line in why.items():
        record = refusal.record(plate, ports, head)
        if line is None:
            if record.exists():
                notes.append(f"note: {record} is left from a refusal, but {head} ports "
                             f"{plate.name} now: remove it")
            continue
        out[record] = line + "\n"
        notes.append(f"note: {', '.join(refusing[head])} refused (recorded in {record}): {line}")
        left = [str(p) for n in refusal.family(head) if (p := TARGETS[n].path(plate, ports)).exists()]
        if left:
            notes.append(f"note: {', '.join(left)} left from a port, but {head} refuses "
                         f"{plate.name} now: remove {'them' if len(left) > 1 else 'it'}")
    return out, sum(line is not None for line in why.values()), notes


def cmd_port(args) -> int:
    """Emit every port of every plate (and chain); write them only when all of them
    validate, a target that refuses a plate by name leaving its record instead."""
    options = port_options(args)
    from transpile import multipass
    here = project.active()
    if args.ports is None and here.bundled and not (here.root / project.CONFIG).is_file():
        raise FormaError("--bundled ports are the installed package's own: give --out DIR")
    ports = here.ports if args.ports is None else args.ports
    paths, chains = sources(args.plates)
    if chains and options.specialised:
        if args.plates:
            raise FormaError("a multipass plate's ports are not specialised: drop --live, "
                             "--bake and --off")
        chains = []  # every plate specialised; a chain's own files are its plain ports'
    if options.specialised and same_folder(ports, here.ports):
        raise FormaError(f"{ports} is the committed ports' folder, and a specialised port "
                         "is not the committed one: give --out ANOTHER_DIR")
    chosen = targets(args.target)
    mps = [multipass.load(c) for c in chains]
    # each plate once, however many ways it is reached (named, every plate's, a chain's)
    paths = list({Path(p).resolve(): Path(p) for p in
                  [*paths, *(q.plate.path for mp in mps for q in mp.passes)]}.values())
    headers = multipass.headers(paths)
    progress = Progress(len(paths) * len(chosen), "port")
    explain = progress.above(sys.stdout) if args.explain else None
    out, refused, notes = {}, 0, []
    try:
        for path in paths:
            plate = load(path)
            check_ranges(plate, options.bake, "--bake")
            got, n, said = port_plate(plate, chosen, options, ports, explain,
                                      headers.get(str(path.resolve()), ""), progress.step)
            out.update(got)
            refused, notes = refused + n, notes + said
    finally:
        progress.close()
    if mps:
        from harness.chain_files import emitted, leftover
        for mp in mps:
            got, said = emitted(mp, chosen, ports)
            out.update(got)
            for kinds, note in said:
                left = [str(p) for p in (leftover(mp, k, ports) for k in kinds) if p]
                notes.append(f"{mp.path}:1:1: note: {note}" + (
                    f" ({', '.join(left)} left from an earlier port: remove "
                    f"{'it' if len(left) == 1 else 'them'})" if left else ""))
    written = write_set(out)  # all or nothing: every port to a temporary, then renamed
    for note in notes:  # once written: a run that fails half-way records nothing
        print(note, file=sys.stderr)
    for path in written:
        print(f"wrote {path}")
    from transpile.backends.refusal import SUFFIX
    n = len(out) - refused
    done = sum(not p.name.endswith(SUFFIX) for p in written)
    print(f"{n} ports: {done} written, {n - done} already as emitted" +
          (f"; {refused} refused by name, each in its record" if refused else ""))
    return 0


def cmd_render(args) -> int:
    from harness import images, render
    from harness.targets import TARGETS
    plate = load(plate_paths([args.plate])[0])
    out = Path(args.output or f"{plate.name}.{args.target}.exr")
    images.check_writable(out)
    if args.double and args.target != "blink":
        raise FormaError("--double is for --target blink (the kernel compiled in float64)")
    values = dict(plate.defaults(), **parse_values(args.set))
    unknown = set(values) - set(plate.defaults())
    if unknown:
        first = sorted(unknown)[0]
        raise FormaError(f"{plate.name} has no param {', '.join(sorted(unknown))}"
                         f"{did_you_mean(first, plate.defaults())} (forma params {plate.name})")
    check_ranges(plate, parse_values(args.set), "--set")
    size = parse_size(args.size)
    from harness.inputs import for_plate, parse as parse_inputs
    images_in = for_plate(plate, parse_inputs(args.input))
    if args.angle and args.target != "page":
        raise FormaError("--angle is for --target page (the browser's ANGLE back end)")
    if args.target == "canonical":
        img, times = render.render_canonical(plate, values, size, args.t, inputs=images_in)
    elif args.target == "page":
        from harness import page
        angle = args.angle or "swiftshader"
        if angle not in page.ANGLES:
            raise FormaError(f"unknown --angle '{angle}'{did_you_mean(angle, page.ANGLES)} "
                             f"({', '.join(page.ANGLES)})")
        print(f"page: {page.page(angle).info.line()}", file=sys.stderr)
        img, times = page.render_page(plate, values, size, args.t, angle=angle, inputs=images_in)
    else:
        if args.target not in TARGETS or TARGETS[args.target].render is None:
            from harness.targets import PATHS
            known = (PATHS[0], "page", *PATHS[1:])  # the page renders too, though no bench path
            raise FormaError(f"cannot render target '{args.target}'"
                             f"{did_you_mean(args.target, known)} ({', '.join(known)})")
        if args.target == "td":
            print(render.td_version()[1], file=sys.stderr)
        extra = {"double": True} if args.double and args.target == "blink" else {}
        img, times = TARGETS[args.target].render(plate, values, size, args.t, inputs=images_in,
                                                 **extra)
    images.write_image(img, out)
    png = out.with_suffix(".png")
    if out.suffix.lower() == ".exr":
        images.write_image(img, png)
    print(f"wrote {out}" + (f" and {png}" if png != out else "") +
          f" ({size[0]}x{size[1]}, {render.nonfinite(img)} non-finite values)")
    return 0


def cmd_diff(args) -> int:
    from harness import images
    if args.output:
        images.check_writable(Path(args.output))
    a, b = images.read_image(Path(args.a)), images.read_image(Path(args.b))
    if a.shape[:2] != b.shape[:2]:
        raise FormaError(f"{args.a} is {a.shape[1]}x{a.shape[0]} but {args.b} is "
                         f"{b.shape[1]}x{b.shape[0]}")
    agreement = images.compare(a, b)
    if args.output:
        images.write_image(images.diff_image(a, b), Path(args.output))
    if args.json:
        print(json.dumps(agreement.as_dict(), indent=2, sort_keys=True))
    else:
        m = agreement
        print(f"mean {m.mean:.4f} levels, ch>1 {m.ch1:.4f} %, px>16 {m.px16:.4f} %, "
              f"max {m.max:.1f}, non-finite {m.nonfinite} (OIIO mean {m.oiio_mean:.4f})")
    fails = agreement.failures(images.THRESHOLDS)
    if fails:
        print("outside the default thresholds: " + "; ".join(fails))
    return 1 if fails else 0


def page_angles(angle: str) -> list[str]:
    """--angle swiftshader|gl|both as the back ends to render the page on."""
    from harness.page import ANGLES
    if angle == "both":
        return list(ANGLES)
    if angle not in ANGLES:
        raise FormaError(f"unknown --angle '{angle}'{did_you_mean(angle, [*ANGLES, 'both'])} "
                         f"({', '.join(ANGLES)}, both)")
    return [angle]


def page_line(angles: list[str]) -> str:
    """The browser and the renderer it draws with on each of `angles` (starting each)."""
    from harness import page
    infos = [page.page(a).info for a in angles]
    return (f"page: {infos[0].browser}; " +
            "; ".join(f"{a}: WebGL2 on {i.renderer}" for a, i in zip(angles, infos)))


def check_lines(angles: list[str], run) -> list[str]:
    """What the check ran on: the page's browser and renderers first, when it draws; the
    renderers and compiler as the verdict cache knows them (harness/verdicts.py)."""
    lines = [page_line(angles)] if angles else []
    lines.append(run.identity()["line"])
    return lines


def check_mutants(checker, plate, chosen: list, args) -> None:
    """--mutants N: how much of a wrong port the check catches, per target (to stderr
    with --json, whose stdout is the rows)."""
    from harness import mutants
    from harness.check import thresholds
    if checker.options.specialised:
        raise FormaError("--mutants mutates the plain ports: leave out --live, --bake and --off")
    out = sys.stderr if args.json else sys.stdout
    seed = args.seed if args.seed is not None else plate.number
    from transpile.backends.refusal import refusal
    # a target refusing the plate refuses its mutants too: nothing there to catch
    rendered = [t for t in chosen if t.render is not None and refusal(t.name, plate) is None]
    tallies = mutants.run(checker, plate, rendered, args.mutants, seed, thresholds(plate))
    print(f"mutants of {plate.name} ({args.mutants} asked, seed {seed}):", file=out)
    for name, tally in tallies.items():
        print("  " + tally.line(name), file=out)
        for site in tally.survived:
            print(f"    survived: {site}", file=out)
    checker.mutants[plate.name] = tallies


def check_out(given: str | None) -> Path:
    """Where failing renders leave their images: --out, else check-out/ at the project's
    root (forma init's .gitignore names it), or here for the bundled plates."""
    if given:
        return Path(given)
    here = project.active()
    return (Path.cwd() if here.bundled else here.root) / "check-out"


def load_checked(path: Path, options):
    """A plate as forma check loads it: parsed, validated by glslang, its --bake in range
    (module level: the check's workers are handed it)."""
    plate = load(path)
    check_ranges(plate, options["bake"], "--bake")
    return plate


def cmd_check(args) -> int:
    from harness import checkrun
    if args.merge:
        return check_merge(args)
    from transpile.multipass import is_manifest
    if args.plates and all(is_manifest(p) for p in args.plates):  # multipass plates
        from forma.multipass_cli import check_multipass, multipass_angles
        if args.input:  # a chain's channels name their images: one flag could not say which
            raise FormaError("--input is for a plate's image inputs; a chain's channels read "
                             "the images its manifest names (docs/importers.md)")
        if args.live is not None or args.bake or args.off:  # it was ignored, and said nothing
            raise FormaError("--live, --bake and --off specialise a plate's ports; a chain's "
                             "are its plain ones: name a pass plate to check it specialised")
        return check_multipass(args.plates, [] if args.target == "none" else targets(args.target),
                               args.json, multipass_angles(args), check_out(args.out),
                               args.ports)
    if any(is_manifest(p) for p in args.plates):
        raise FormaError("forma check takes plates or NAME.passes.json manifests, not both "
                         "(none named: every plate and every chain)")
    options = port_choices(args)
    table = checkrun.target_table()
    names = [] if args.target == "none" else target_names(args.target, table)
    if not names and not args.page:
        raise FormaError("--target none checks nothing without --page")
    if args.mutants and args.shard:
        raise FormaError("--mutants runs whole plates: leave out --shard")
    angles = page_angles(args.angle) if args.page else []
    paths, chains = sources(args.plates)
    from transpile.multipass import headers as chain_headers
    headers = chain_headers(paths, tolerant=True)  # a chain that does not load fails its row
    # with none named, every chain too, on the targets that render (not specialised: a
    # chain's ports are its plain ones); its passes then have their static rows alone
    rendering = [n for n in names if table[n][1]]
    from transpile.multipass import CHAIN_FILES  # and its own files, where asked for
    # specialised (Options.specialised, read off the dict: no back end imported here)
    if options["live"] is not None or options["bake"] or options["off"] or \
            not (rendering or angles or set(names) & set(CHAIN_FILES.values())):
        chains = []
    todo = checkrun.units(paths, names, angles, chains,
                          frozenset(map(Path, headers)) if chains else frozenset(), rendering)
    if args.shard:
        todo = checkrun.shard(todo, *checkrun.parse_shard(args.shard))
    if args.input:
        from harness.inputs import check_plates, parse as parse_inputs
        inputs = parse_inputs(args.input)
        check_plates(paths, inputs)
    else:
        inputs = {}
    cache = not args.no_cache and not os.environ.get("FORMA_NO_CACHE")
    rows: list = []
    ports = project.active().ports if args.ports is None else args.ports
    progress = Progress(len(todo), "check")
    above, units = progress.above(sys.stdout), set()

    def shown(row, fmt_row) -> None:
        """A row as it comes; a unit's first row steps the progress line."""
        if row.unit not in units:
            units.add(row.unit)
            progress.step(f"{row.plate} {row.target}")
        print(fmt_row(row), file=above, flush=True)

    def run(folder: Path | None) -> None:
        from harness.rows import HEAD, fmt_row
        config = checkrun.Config(check_out(args.out), ports, options, inputs, folder,
                                 load_checked, headers=headers)
        show = None if args.json else (lambda row: shown(row, fmt_row))
        checker = checkrun.Run(config, args.jobs or os.cpu_count() or 1, cache, show)
        lines = check_lines(angles, checker)
        if not args.json:
            print("\n".join(lines))
            print(HEAD)
        rows.extend(checker.run(todo))
        if args.mutants:
            from harness.check import Checker
            main_checker = Checker(check_out(args.out), ports, quiet=True,
                                   options=port_options(args), inputs=inputs)
            for path in paths:
                check_mutants(main_checker, load_checked(path, options), targets(
                    ",".join(names)) if names else [], args)
        if folder is not None:
            from harness import report
            report.write_index(folder, rows, lines, Path(args.bench))

    try:
        if args.report:
            from transpile.files import write_folder
            write_folder(Path(args.report), run)  # the whole report, or the old one as it was
        else:
            run(None)
    finally:
        progress.close()
    return check_output(args, rows)


def check_output(args, rows: list) -> int:
    from harness.rows import PASSING
    if args.json:
        print(json.dumps([r.as_dict() for r in rows], indent=2, sort_keys=True))
    else:
        bad = sum(r.verdict not in PASSING for r in rows)
        refused = sum(r.verdict == "refused" for r in rows)
        cached = sum(r.cached for r in rows)
        print(f"{len(rows) - bad - refused} passed, " +
              (f"{refused} refused by name as recorded, " if refused else "") + f"{bad} failed" +
              (f" ({cached} of {len(rows)} replayed from the verdict cache)" if cached else ""))
        if args.report:
            print(f"wrote {Path(args.report) / 'index.html'}")
        if any(r.verdict == "FAIL" and r.tuple.startswith("#") for r in rows):
            print(RENDERED_FAIL)
    return 0 if all(r.verdict in PASSING for r in rows) else 1


# what a user reads under a rendered FAIL: where to look, and the one way to accept one
RENDERED_FAIL = ("a rendered FAIL: its images are in the folder its row names; where the "
                 "difference is float32's own and the map does not see it, the plate states "
                 "THRESHOLDS with its measured WHY (docs/checking.md)")


def check_merge(args) -> int:
    """--merge A.json B.json ...: the shards' rows as one run's, one verdict, one report."""
    from harness import checkrun
    from harness.rows import HEAD, fmt_row
    if args.plates or args.shard:
        raise FormaError("--merge joins reports: leave out plates and --shard")
    rows = checkrun.merge([Path(p) for p in args.merge])
    lines = [f"merged from {len(args.merge)} reports: {', '.join(args.merge)} "
             "(their images stay with each shard's own --report)"]
    if not args.json:
        print("\n".join(lines))
        print(HEAD)
        for r in rows:
            print(fmt_row(r))
    if args.report:
        from harness import report
        from transpile.files import write_folder
        write_folder(Path(args.report),
                     lambda folder: report.write_index(folder, rows, lines, Path(args.bench)))
    return check_output(args, rows)


def cmd_bench(args) -> int:
    """Run time against error: each quality setting the plate declares, on every path,
    against its float64 reference; the Pareto front, a JSON file and a PNG plot; for the
    bulb, the seed's own figures side by side. --compare: what specialising buys."""
    if args.atlas:
        return bench_atlas(args)
    if args.plate is None:
        raise FormaError("forma bench takes a plate (or --atlas, every plate)")
    from harness import bench, quality
    from harness.targets import PATHS
    plate = load(plate_paths([args.plate])[0])
    names = ["card"] if args.quick else args.sizes.split(",")
    for s in names:
        if s not in bench.SIZES:
            raise FormaError(f"unknown size '{s}'{did_you_mean(s, bench.SIZES)} (card, drawer)")
    sizes = {s: bench.SIZES[s] for s in names}
    # 7 frames after a warm-up (5 for --quick): of 2, one slow frame on a shared machine
    # is half the median; of 7, the median is a slow frame only when four are
    warmup, repeat = (1, QUICK_FRAMES) if args.quick else (args.warmup, args.repeat)
    device = bench.device()
    if args.page:
        return bench_page(args, plate, sizes, warmup, repeat, device)
    print(f"device: {device}")
    print(f"{plate.name}: median of {repeat} frames after {warmup} warm-up; Blink times include "
          "starting the runner process")
    progress = _progress()
    if quality.quality(plate).get("DIALS"):
        ref, points = quality.sweep(plate, sizes, warmup=warmup, repeat=repeat, quick=args.quick,
                                    progress=progress)
        print("error against the float64 Blink reference at "
              + ", ".join(f"{k} = {v:g}" for k, v in quality.quality(plate).get("REFERENCE", {}).items()))
        print("\n".join(quality.table(points)))
        print("\n".join(quality.front_lines(points)))
        write_bench(args, plate, device, points, f"median of {repeat} frames after {warmup} warm-up")
    elif not args.compare:  # --compare prints the same default rows among its own
        print(f"{plate.name} declares no quality dials (header QUALITY): frame cost only")
        timings = bench.run(plate, names, list(PATHS), warmup, repeat, False,
                            progress=lambda m: progress(0, 0, m))
        print("\n".join(bench.table(timings)))
    if args.compare:
        timings = bench.run(plate, names, list(PATHS), warmup, repeat, True,
                            progress=lambda m: progress(0, 0, m))
        print("\n".join(bench.table(timings)))
    from harness import seed_table
    if plate.name in seed_table.STUDIES and (args.table or not args.quick):
        print("\n".join(seed_table.STUDIES[plate.name](plate, progress=progress)))
    return 0


def bench_atlas(args) -> int:
    """--atlas [FOLDER|PLATE]: cold and warm check time and transpile time per plate and
    target over every plate the repository holds (harness/atlas.py); a table and JSON."""
    from harness import atlas, bench, checkrun
    chosen = atlas.plates(Path(args.plate) if args.plate else None)
    if not chosen:
        raise FormaError(f"no plate of the atlas in {args.plate} (shaders/, tests/plates/, "
                         "tests/imported/plates/)")
    names = target_names(args.target, checkrun.target_table())
    device = bench.device()
    print(f"device: {device}")
    print(f"{len(chosen)} plates x {len(names)} targets; transpile and warm: median of "
          f"{args.repeat}; cold: once, from an empty cache")
    rows = atlas.run(chosen, names, load_checked, args.repeat, progress=_progress())
    summ = atlas.summary(rows)
    print("\n".join(atlas.table(rows, summ)))
    path = Path(args.json) if args.json else Path(args.out) / "atlas.json"
    write_text(path, json.dumps({"device": device, "repeat": args.repeat, "rows": rows, **summ},
                                indent=2, sort_keys=True) + "\n")
    print(f"wrote {path}")
    return 0


def bench_page(args, plate, sizes: dict, warmup: int, repeat: int, device: str) -> int:
    """forma bench --page: the page's frame cost beside moderngl's and the seed's."""
    from harness import page_bench, seed_table
    angles = page_angles(args.angle)
    print(page_line(angles))
    print(f"device: {device}")
    if plate.name in seed_table.STUDIES:
        print("seed: Chrome's ANGLE over SwiftShader on the seed's machine (measuring.md)")
    progress = _progress()
    print("\n".join(page_bench.table(plate, sizes, angles, warmup, repeat,
                                     progress=lambda m: progress(0, 0, m))))
    print("\n".join(page_bench.probe_lines(angles)))
    return 0


def _progress():
    def show(i, n, what):
        print(f"  [{i}/{n}] {what}" if n else f"  … {what}", file=sys.stderr, flush=True)
    return show


def write_bench(args, plate, device: str, points, frames: str) -> None:
    """The sweep as JSON and as a plot, each written whole or not at all."""
    from harness import bench, plot, quality
    out = Path(args.out)
    json_path = Path(args.json) if args.json else out / f"{plate.name}.json"
    png_path = Path(args.plot) if args.plot else out / f"{plate.name}.png"
    doc = {"device": device, "plate": plate.name,
           "sizes": {n: list(bench.SIZES[n]) for n in dict.fromkeys(p.size for p in points)},
           "reference": dict(quality.quality(plate).get("REFERENCE", {}), precision="float64",
                             path="blink"),
           "points": [p.as_dict() for p in points]}
    text = json.dumps(doc, indent=2) + "\n"
    write_text(json_path, text)
    plot.plot(points, png_path, f"PL. {plate.number} {plate.title}: error against time", device,
              frames)
    print(f"wrote {json_path} and {png_path}")


def cmd_compose(args) -> int:
    """Compose plates into one unit: validated and written, or its clashes listed."""
    from transpile.compose import compose, check_composition
    plates = [load(p) for p in plate_paths(args.plates)]
    text, clashes = compose(plates)
    if clashes:
        for c in clashes:
            print(c, file=sys.stderr)
        print(f"{len(clashes)} name clashes: rename one side (plates share a name only when "
              "they declare it identically)", file=sys.stderr)
        return 1
    text = check_composition(plates)
    if args.output:
        write_text(Path(args.output), text)
        print(f"wrote {args.output} ({len(plates)} plates, validated)")
    else:
        sys.stdout.write(text)
    return 0


def cmd_stress(args) -> int:
    """Numerical stability: every float32 path against float64 at a seeded sweep."""
    from harness.check import thresholds
    from harness import stress
    from harness.bench import device
    size = parse_size(args.size)
    status = 0
    for path in plate_paths(args.plates):
        plate = load(path)
        print(f"device: {device()}")
        cases = stress.stress(plate, args.n, args.seed if args.seed is not None else plate.number,
                              size, thresholds(plate, stress=True),
                              progress=lambda i, n, name: print(f"  [{i}/{n}] {name}", file=sys.stderr,
                                                                flush=True))
        print("\n".join(stress.report(plate, cases, size)))
        if any(c.failures for c in cases):
            status = 1
    return status


def cmd_kit(args) -> int:
    """Restamp shaders/kit/*.glsl into every plate, between its @kit markers."""
    from transpile.plate import read_source, restamp
    for path in plate_paths(args.plates):
        text = read_source(path)
        try:
            new = restamp(text)
        except FormaError as e:
            raise e.located(str(path), text)
        if new != text:
            write_text(path, new)
            print(f"restamped {path}")
    return 0


def next_plate_number(folder: Path, besides, count: int = 1) -> int:
    """The first plate number from 700 that starts a run of `count` numbers no plate has,
    in `folder` or in the project's shaders/ (a plate written elsewhere may be moved there,
    and a number is the plate's name in the header and the check's seed), but the plates
    of `besides` (those being replaced)."""
    import json as _json
    replaced = {Path(p).resolve() for p in besides}
    taken = set()
    for where in dict.fromkeys([Path(folder).resolve(), project.active().shaders.resolve()]):
        for path in where.glob("*.glsl"):
            if path.resolve() in replaced:
                continue
            text = path.read_text(encoding="utf-8", errors="replace")
            start, end = text.find("/*{"), text.find("}*/")
            try:
                taken.add(int(_json.loads(text[start + 2:end + 1]).get("PLATE")))
            except (ValueError, TypeError, AttributeError):
                continue
    n = 700
    while taken & set(range(n, n + count)):
        n += 1
    return n


def read_header_json(path: Path) -> dict:
    """A JSON object of header keys, read as a plate's metadata is (located errors)."""
    from transpile.metadata import parse_json
    from transpile.plate import read_source
    text = read_source(path)
    value = parse_json(text, str(path))
    if not isinstance(value, dict):
        raise FormaError("--header takes a JSON object of header keys", str(path))
    return value


def cmd_params(args) -> int:
    """Each param with its label, default, range and what each target makes of it."""
    from harness.targets import TARGETS
    from transpile.backends.common import Options, param_modes
    plate = load(plate_paths([args.plate])[0])
    options = port_options(args)
    modes = {t.name: param_modes(plate, options, t.backend.default_mode) for t in TARGETS.values()
             if t.render is not None}  # the files beside a port (.nk, scripts) share its modes
    print(f"{plate.name}: {len(plate.params)} params"
          + "".join(f"; {f.key} ({f.name}) a feature, on" for f in plate.features))
    for p in plate.params:
        where = ", ".join(f"{t} {m[p.name]}" for t, m in modes.items())
        print(f"  {p.name}  {p.type.name} {p.default:g} in {p.min:g}..{p.max:g}  ({where})"
              f"  {p.label}")
    return 0


def cmd_cache(args) -> int:
    """Where the cache is, what it holds per folder, and its bound (FORMA_CACHE_MAX)."""
    from transpile import files
    if args.clear:
        freed = files.cache_trim(0)
        print(f"cleared {files.cache_dir()}: {freed / 2**20:.1f} MiB freed")
        return 0
    per: dict = {}
    for _, size, path in files.cache_entries():
        n, b = per.get(path.parent.name, (0, 0))
        per[path.parent.name] = (n + 1, b + size)
    total = sum(b for _, b in per.values())
    print(f"{files.cache_dir()}: {total / 2**20:.1f} MiB of {files.cache_max() / 2**20:.0f} MiB "
          "(FORMA_CACHE_MAX; least recently used entries go first)")
    for name in files.CACHE_FOLDERS:
        n, b = per.get(name, (0, 0))
        print(f"  {name:8} {n:6} entries {b / 2**20:9.1f} MiB")
    return 0


def cmd_import(args) -> int:
    """A Shadertoy, ISF or GLSL Sandbox shader as shaders/NAME.glsl, loaded back as any plate is."""
    from transpile.importers import glslsandbox, isf, plate_text, shadertoy, shadertoy_passes
    from transpile.plate import check_file_name
    src = Path(args.file)
    from transpile.importers import isf_passes
    multi = {"shadertoy": shadertoy_passes, "isf": isf_passes}.get(args.kind)
    if multi is not None and multi.is_multipass(src):
        from forma.multipass_cli import import_multipass
        return import_multipass(args, src, project.active().shaders, next_plate_number, multi)
    name = args.name or src.stem
    shaders = project.active().shaders
    out = Path(args.out) if args.out else shaders / f"{name}.glsl"
    check_file_name(out)
    if out.exists() and not args.force:
        other = "another -o" if args.out else "--name ANOTHER"
        raise FormaError(f"{out} exists: give {other}, or --force to replace it")
    given = {"author": args.author, "licence": args.licence, "source": args.source,
             "title": args.title, "number": args.plate or next_plate_number(out.parent, [out])}
    importer = {"shadertoy": shadertoy, "isf": isf, "glslsandbox": glslsandbox}[args.kind]
    imported = importer.import_shader(src, name, given)
    if args.header:  # keys the user adds (THRESHOLDS with their WHY, CHECK): the schema judges
        imported.header.update(read_header_json(Path(args.header)))
    text, _ = plate_text.load_back(imported, out, str(src))
    write_text(out, text)
    for note in imported.source_notes:
        print(note.line(), file=sys.stderr)
    for key, message in imported.notes:
        pos = plate_text.header_line(text, key)
        print(f"{out}:{pos.line}:{pos.col}: note: {message}", file=sys.stderr)
    # a plate is named by its file: -o's, where given (the export's own name is its stem)
    print(f"wrote {out} (PL. {given['number']}); next: forma port "
          f"{out.stem if same_folder(out.parent, shaders) else out}")
    return 0


def cmd_init(args) -> int:
    """A project in FOLDER: forma.toml, the kit, one example plate; nothing replaced."""
    folder = Path(args.folder)
    for path in write_set(project.init_files(folder)):
        print(f"wrote {path}")
    print(f"{folder.resolve()} is a forma project; next: forma port && forma check")
    return 0


def version() -> str:
    from importlib.metadata import PackageNotFoundError, version as installed
    try:
        return installed("forma-ports")
    except PackageNotFoundError:  # run from a clone that was never installed
        return "(not installed)"


def build_parser() -> argparse.ArgumentParser:
    ap = Parser(prog="forma", description="FORMA shader ports: canonical GLSL ES 3.00 -> "
                "TouchDesigner, BlinkScript (and .nk, setup scripts) and WGSL")
    ap.add_argument("--version", action="version", version=f"forma {version()}")
    sub = ap.add_subparsers(dest="cmd", required=True)

    p = sub.add_parser("init", help="make a project here (or in FOLDER): forma.toml, the kit, "
                       "one example plate")
    p.add_argument("folder", nargs="?", default=".",
                   help="where to make it (default: here; made if it is not there)")
    p.set_defaults(fn=cmd_init, in_project=False)

    p = sub.add_parser("port", help="emit the ports of plates into ports/")
    p.add_argument("plates", nargs="*", help="plate names or paths (default: all in shaders/)")
    p.add_argument("--target", default="all", help="td, tdsetup, blink, nk, nukesetup, wgsl "
                   "(comma-separated), or all")
    p.add_argument("--ports", "--out", type=Path, dest="ports",
                   help="where to write (default: the project's ports/; required for a "
                   "specialised port)")
    p.add_argument("--explain", action="store_true", help="say what each port leaves out, and why")
    add_port_options(p)
    p.set_defaults(fn=cmd_port)

    p = sub.add_parser("render", help="render a plate through one path to EXR + PNG")
    p.add_argument("plate", help="a plate's name in shaders/ or a path to its .glsl")
    p.add_argument("--target", default="canonical",
                   help="canonical, page (the canonical source in headless chromium), td, blink or wgsl")
    p.add_argument("--angle", help="--target page: ANGLE's back end, swiftshader (default, "
                   "chromium's own without a GPU) or gl (Mesa's EGL)")
    p.add_argument("--double", action="store_true", help="blink: compile in double precision")
    p.add_argument("--set", action="append", metavar="NAME=VALUE", help="a param's value")
    p.add_argument("--size", default="318x256", help="WIDTHxHEIGHT (default: the card, 318x256)")
    p.add_argument("--t", type=float, default=0.0, help="u_t, in seconds")
    p.add_argument("--input", action="append", metavar="INDEX=FILE",
                   help="the image on image input INDEX: a file OpenImageIO reads, or ramp, "
                        "checker, noise, alpha-edge (default: the input's DEFAULT)")
    p.add_argument("-o", "--output", help="image path (.exr also writes a .png beside it)")
    p.set_defaults(fn=cmd_render)

    p = sub.add_parser("diff", help="agreement metrics between two images, and a diff image")
    p.add_argument("a", help="an image (any file OpenImageIO reads: EXR, PNG, ...)")
    p.add_argument("b", help="the image to hold against A, of A's size")
    p.add_argument("-o", "--output", help="write the diff image here")
    p.add_argument("--json", action="store_true", help="the metrics as JSON on stdout")
    p.set_defaults(fn=cmd_diff, in_project=False)

    p = sub.add_parser("check", help="the CI check: golden ports, validation, render agreement")
    p.add_argument("plates", nargs="*", help="plate names or paths, or NAME.passes.json "
                   "manifests (default: all in shaders/)")
    p.add_argument("--target", default="all", help="the ports to check (comma-separated), "
                   "all, or none (with --page: the page only)")
    p.add_argument("--page", action="store_true", help="also the page: the canonical source in "
                   "headless chromium against the moderngl render, at every tuple (a "
                   "NAME.passes.json has the page's rows wherever chromium is)")
    p.add_argument("--angle", default="both", help="--page on swiftshader, gl or both (default)")
    p.add_argument("--report", metavar="DIR", help="write DIR/index.html: every render's images, "
                   "metrics and verdict, failures first")
    p.add_argument("--input", action="append", metavar="INDEX=FILE",
                   help="the image on image input INDEX, fed to every path alike")
    p.add_argument("--bench", default="bench-out", metavar="DIR",
                   help="--report: where forma bench left PLATE.png (default bench-out)")
    p.add_argument("--json", action="store_true", help="rows as JSON on stdout")
    p.add_argument("-j", "--jobs", type=int, default=0, metavar="N",
                   help="worker processes (default: every core)")
    p.add_argument("--no-cache", action="store_true", help="judge every row again rather "
                   "than replay the verdicts of rows whose inputs have not changed")
    p.add_argument("--shard", metavar="K/N", help="only shard K of N of the rows (a "
                   "deterministic share, for a CI matrix; join the --json reports with --merge)")
    p.add_argument("--merge", nargs="+", metavar="REPORT.json",
                   help="join the --json reports of shards into one verdict, table and --report")
    p.add_argument("--mutants", type=int, default=0, metavar="N",
                   help="also N mutants of each plate's tree per target (an operator swapped, a "
                        "constant nudged, a statement dropped, a swizzle permuted): the share "
                        "the check catches")
    p.add_argument("--seed", type=int, help="--mutants: which sites (default: the plate's number)")
    p.add_argument("--out", help="where failing renders leave their images (default: "
                   "check-out/ at the project's root; the ports checked are --ports)")
    p.add_argument("--ports", type=Path, metavar="DIR",
                   help="the ports to check (default: the project's committed ports/; where "
                        "forma port --out DIR wrote them)")
    add_port_options(p)
    p.set_defaults(fn=cmd_check)

    p = sub.add_parser("bench", help="run time against error per quality setting and path, "
                                     "the Pareto front, JSON and a plot")
    p.add_argument("plate", nargs="?", help="a plate; with --atlas, a folder of plates "
                   "or one plate of the atlas (default: every plate)")
    p.add_argument("--atlas", action="store_true", help="the check's cold and warm time and "
                   "the transpile time per plate and target, over every plate the repository holds")
    p.add_argument("--target", default="all", help="--atlas: the targets (comma-separated) or all")
    p.add_argument("--sizes", default="card,drawer", help="card (318x256), drawer (890x593)")
    p.add_argument("--warmup", type=int, default=1,
                   help="frames drawn and not timed before a setting's (default 1)")
    p.add_argument("--repeat", type=int, default=7, help="frames timed a setting (default 7)")
    p.add_argument("--quick", action="store_true",
                   help=f"the plate's QUICK settings, the card only, {QUICK_FRAMES} frames; "
                        "no seed table")
    p.add_argument("--table", action="store_true", help="the seed's table even with --quick")
    p.add_argument("--page", action="store_true", help="the frame cost in the page (headless "
                   "chromium) beside moderngl's and the seed's, instead of the sweep")
    p.add_argument("--angle", default="both", help="--page on swiftshader, gl or both (default)")
    p.add_argument("--compare", action="store_true",
                   help="also fully baked ports, and each scene switch off")
    p.add_argument("--out", default="bench-out", help="folder for PLATE.json and PLATE.png")
    p.add_argument("--json", help="write the sweep here instead")
    p.add_argument("--plot", help="write the plot here instead")
    p.set_defaults(fn=cmd_bench)

    p = sub.add_parser("stress", help="numerical stability: float32 paths against float64")
    p.add_argument("plates", nargs="*", help="plate names or paths (default: all in shaders/)")
    p.add_argument("--n", type=int, default=200, help="jittered tuples (default 200)")
    p.add_argument("--seed", type=int, help="default: the plate's number")
    p.add_argument("--size", default="159x128", help="WIDTHxHEIGHT (default: half the card)")
    p.set_defaults(fn=cmd_stress)

    p = sub.add_parser("import", help="a Shadertoy, ISF or GLSL Sandbox shader as a plate in "
                       "shaders/")
    p.add_argument("kind", choices=["shadertoy", "isf", "glslsandbox"], help="what FILE is")
    p.add_argument("file", help="Shadertoy: the image pass's code (.glsl) or its JSON export; "
                   "ISF: the .fs file; GLSL Sandbox: the shader's code")
    p.add_argument("--name", help="the plate's name (default: FILE's stem)")
    p.add_argument("--author", help="whose shader it is (the header's CREDIT)")
    p.add_argument("--licence", "--license", dest="licence", help="its licence, as its author gave it")
    p.add_argument("--source", help="where it was published")
    p.add_argument("--title", help="the plate's title (default: the export's name, or NAME)")
    p.add_argument("--plate", type=int, help="the plate number (default: the first free from 700)")
    p.add_argument("--header", metavar="FILE.json", help="header keys to add, e.g. THRESHOLDS "
                   "with their WHY, or CHECK")
    p.add_argument("-o", "--out", help="write here instead of shaders/NAME.glsl")
    p.add_argument("--force", action="store_true", help="replace a plate of that name")
    p.set_defaults(fn=cmd_import)

    p = sub.add_parser("compose", help="compose plates into one validated unit, or list clashes")
    p.add_argument("plates", nargs="+", help="plate names or paths")
    p.add_argument("-o", "--output", help="write the unit here (default: stdout)")
    p.set_defaults(fn=cmd_compose)

    p = sub.add_parser("kit", help="restamp shaders/kit/ into every plate")
    p.add_argument("plates", nargs="*", help="plate names or paths (default: all in shaders/)")
    p.set_defaults(fn=cmd_kit)

    p = sub.add_parser("params", help="a plate's params: label, default, range, mode per target")
    p.add_argument("plate", help="a plate's name in shaders/ or a path to its .glsl")
    add_port_options(p)
    p.set_defaults(fn=cmd_params)

    p = sub.add_parser("cache", help="the cache's folder, size and bound; --clear empties it")
    p.add_argument("--clear", action="store_true", help="remove every entry")
    p.set_defaults(fn=cmd_cache)
    for p in sub.choices.values():
        if p.get_default("in_project") is not False:
            p.add_argument("--bundled", action="store_true", help="work on the plates forma "
                           "ships, outside any project")
    return ap


_stopped: list[int] = []  # the signals that asked this run to stop


def _terminated(signum, frame):
    _stopped.append(signum)
    raise KeyboardInterrupt  # the writers' clean-up runs as for Ctrl-C


_prior_hook: list = []  # the unraisable hook main() found, restored as it returns


def _unraisable(u):
    """Quiet the stop a C callback swallowed (main reports it); anything else goes to
    the hook that was there (pytest's, in the tests)."""
    if not (_stopped and u.exc_type is KeyboardInterrupt):
        (_prior_hook[-1] if _prior_hook else sys.__unraisablehook__)(u)


def _interrupted() -> int:
    print("forma: interrupted; no output was left half-written", file=sys.stderr)
    return 130


def main(argv: list[str] | None = None) -> int:
    """Exit 0 done, 1 a check failed, 2 bad input or usage (one located line), 130
    interrupted, 3 a bug in forma: an InternalError (located) or any other exception
    (one line; FORMA_TRACEBACK=1 shows the traceback)."""
    args = build_parser().parse_args(argv)
    _stopped.clear()  # a run called in process (the tests) starts unstopped
    signal.signal(signal.SIGTERM, _terminated)
    signal.signal(signal.SIGINT, _terminated)
    _prior_hook.append(sys.unraisablehook)
    sys.unraisablehook = _unraisable
    # the front end, passes and writers recurse a few frames a level of nesting: room for
    # the hundreds of levels a shader may nest (54 parentheses took 900 frames)
    sys.setrecursionlimit(max(sys.getrecursionlimit(), 20000))
    try:
        rc = _run(args)
    except BaseException:
        # a signal that lands inside a C library's callback (wgpu's, through cffi) has its
        # KeyboardInterrupt swallowed there, and the library then fails its own way, or
        # not at all: after a signal, whatever surfaces is the interruption, not a bug
        if _stopped:
            return _interrupted()
        raise
    finally:
        sys.unraisablehook = _prior_hook.pop()
    return _interrupted() if _stopped and rc != 130 else rc


def _run(args) -> int:
    """The command, its errors mapped to main's exit codes."""
    try:
        if getattr(args, "in_project", True):  # found from here upwards, as git finds its own
            project.use(project.locate(Path.cwd(), args.bundled))
        return args.fn(args)
    except InternalError as e:  # located, but forma's fault: not the input's exit 2
        if _stopped:
            return _interrupted()
        print(e.render(), file=sys.stderr)
        return 3
    except FormaError as e:
        if _stopped:
            return _interrupted()
        print(e.render(), file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        return _interrupted()
    except OSError as e:
        if _stopped:
            return _interrupted()
        where = f"{e.filename}: " if e.filename else ""
        print(f"{where}error: {e.strerror or e}", file=sys.stderr)
        return 2
    except Exception as e:
        if _stopped:
            return _interrupted()
        if os.environ.get("FORMA_TRACEBACK"):
            raise
        print(f"forma: internal error (a bug in forma, please report it): "
              f"{type(e).__name__}: {' '.join(str(e).split())[:300]}", file=sys.stderr)
        return 3

if __name__ == "__main__":
    sys.exit(main())
