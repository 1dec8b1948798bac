"""The render of a multipass plate (transpile/multipass.py) on one path: frames stepped
from u_t = 0 at the manifest's FPS, every pass of a frame in order, each fed its
channels' images; a channel reading a previous frame reads the last frame's output of
that pass (zeros before frame 0, as a cleared buffer), which is the ping-pong of the
host's two framebuffers. A chain without feedback is the same at every frame, so only
the frames of the times asked are rendered; with feedback, one run steps to the last
of them and keeps the others on the way.

The GL paths (the canonical source, the TD emulation: a RenderPath with a shader) draw
the chain on the GPU (harness/glchain.py): a program a pass built once a run, RGBA32F
framebuffers, textures bound straight to the next passes, read back at the checked
frames only. WGSL draws it on the device likewise, through wgpu (harness/wgpuchain.py);
Blink in one process, each pass its kernel rendered as alone and handed on in memory
(harness/blinkchain.py). `per_pass` gives any path the chain a render a pass, each
output handed on as an image input through the CPU (Blink's binaries served for the
whole run, blink.serving): what the chains on a device are tested against.

Either way a pass hands on its output rounded to float16 (float32 holding float16
values, harness/inputs.py; glchain.py's and wgpuchain.py's ROUND on the device, the
same numbers bit for bit; blinkchain.py's in C++, runner.cpp's half()):
the texels every path's GL upload, WebGPU's RGBA16F texture and Blink's reader see
alike. So buffers are written at Shadertoy's 32F but read, and compared, at float16;
glchain.py says why this and not 32F hand-on everywhere.
The page (harness/page.py run_multipass) draws the whole chain in its own WebGL2
framebuffers, rounding each buffer to float16 as it is written: the same values.
"""
from __future__ import annotations

import contextlib
import os
from pathlib import Path

import numpy as np

from transpile.backends.refusal import of_chain
from transpile.errors import FormaError
from transpile.multipass import Multipass, load

from . import render
from .check import folder_name, keep_images, thresholds
from .inputs import GENERATED, as_input

UNIFORMS = "uniforms nudged"  # the nudged paths drawing the canonical's own programs
SIZE = (160, 128)   # a chain renders every pass at every frame: half the card
# frames a chain may step to reach t (FORMA_MULTIPASS_FRAMES): 10 s at 60 fps
MAX_FRAMES = 600


def frame_budget() -> int:
    return int(os.environ.get("FORMA_MULTIPASS_FRAMES", MAX_FRAMES))


def frame_of(mp: Multipass, t: float) -> int:
    """The frame whose time is t (to the nearest frame)."""
    return int(round(t * mp.fps))


class RenderPath:
    """A render path as a chain sees it: called, one pass's render (plate, size, t, inputs)
    -> image; `shader`, on a GL path, a pass's harness/gl.py Shader (plate, size, t), and
    then the chain is drawn on the GPU (harness/glchain.py); `chain`, a path's own chain
    (WGSL's on the device, harness/wgpuchain.py; Blink's in one process,
    harness/blinkchain.py); `session`, a context the renders a pass run in (Blink's
    served binaries, blink.serving)."""

    def __init__(self, name: str, draw, shader=None, session=None, chain=None):
        self.name, self.draw, self.shader, self.session = name, draw, shader, session
        self.chain = chain  # (mp, size, steps, checked) -> frames: a chain of its own

    def __call__(self, plate, size, t, inputs):
        return self.draw(plate, size, t, inputs)


canonical = RenderPath(
    "canonical",
    lambda plate, size, t, inputs: render.render_canonical(plate, plate.defaults(), size, t,
                                                           inputs=inputs)[0],
    lambda plate, size, t: render.canonical_shader(plate, plate.defaults(), size, t))


def port(target) -> RenderPath:
    def draw(plate, size, t, inputs):
        return target.render(plate, plate.defaults(), size, t, inputs=inputs)[0]
    shader = None if target.shader is None else \
        (lambda plate, size, t: target.shader(plate, plate.defaults(), size, t))
    return RenderPath(target.name, draw, shader, target.session, target.chain)


def per_pass(path: RenderPath) -> RenderPath:
    """The path drawing the chain a render a pass, its output handed on through the CPU."""
    return RenderPath(path.name, path.draw)


def budgeted(mp: Multipass, t: float) -> int:
    """The frame of t, or one line saying it is past the frame budget."""
    last = frame_of(mp, t)
    if last > frame_budget():
        raise FormaError(f"{mp.path.name}: t = {t:g} is frame {last} at {mp.fps} fps, past the "
                         f"budget of {frame_budget()} frames (FORMA_MULTIPASS_FRAMES)")
    return last


def frames(mp: Multipass, t: float) -> range:
    """The frames a path renders to reach t: all from 0 with feedback, else t's only."""
    last = budgeted(mp, t)
    return range(0 if mp.feedback else last, last + 1)


def run(mp: Multipass, draw, size=SIZE, t: float = 0.0) -> dict:
    """{pass: its output at the frame of t} on the path `draw`."""
    return at_times(mp, draw, size, [t])[t]


def at_times(mp: Multipass, draw, size=SIZE, times=(0.0,)) -> dict:
    """{t: {pass: its output at the frame of t}} for each of `times`, from one run: frames
    0 to the last with feedback, else the frames of `times` only. On the GPU where the
    path gives a Shader, else a render a pass (any callable `draw`)."""
    wanted = {t: frame_of(mp, t) for t in times}
    last = budgeted(mp, max(wanted, key=wanted.get))
    steps = list(range(last + 1)) if mp.feedback else sorted(set(wanted.values()))
    checked = set(wanted.values())
    shader, on_device = getattr(draw, "shader", None), getattr(draw, "chain", None)
    if shader is not None:
        from . import glchain
        out = glchain.run(mp, shader, size, steps, checked)
    elif on_device is not None:  # the path's own: WGSL's through wgpu, Blink's in one process
        out = on_device(mp, size, steps, checked)
    else:  # a render a pass, in the path's session where it has one (blink.serving)
        with (getattr(draw, "session", None) or contextlib.nullcontext)():
            out = _per_pass(mp, draw, size, steps, checked)
    return {t: out[f] for t, f in wanted.items()}


def _per_pass(mp: Multipass, draw, size, steps: list, checked: set) -> dict:
    blank = np.zeros((size[1], size[0], 4), np.float32)
    previous = {p.name: blank for p in mp.passes}
    read = mp.read
    out = {}
    for f in steps:
        now: dict = {}
        for p in mp.passes:
            if f not in checked and p.name not in read:
                continue  # no channel reads it, and this frame is not compared
            inputs = [GENERATED[c.name]() if c.source == "image"
                      else (previous if c.previous else now)[c.name] for c in p.channels]
            now[p.name] = as_input(draw(p.plate, size, f / mp.fps, inputs))
        previous = now
        if f in checked:
            out[f] = now
    return out


def nudged_paths() -> list[RenderPath]:
    """The canonical chain with float32 itself moved, as harness/sensitivity.py moves one
    plate: in every pass, the pixel centre and every float uniform one ulp up, then down
    (the frame's time stays the frame's), and every transcendental builtin's result one
    ulp up, then down (harness/ulp_nudge.py), our own asin, acos, atan and C's % in place
    of the driver's (harness/own_libm.py), and every variable precise (harness/strict.py);
    each drawn on the GPU like the canonical."""
    from dataclasses import replace

    from . import own_libm, sensitivity, strict, ulp_nudge
    from .gl import Shader

    def uniform_nudge(k):
        def shader(plate, size, t):
            base = render.canonical_shader(plate, plate.defaults(), size, t)
            u = base.uniforms
            nudged = sensitivity.nudged_uniforms(u, sensitivity.float_uniforms(plate, u))[k][1]
            # the canonical's own program (its mediump printed highp), only the uniforms moved
            return replace(base, uniforms=nudged, what=base.what + " (nudged)")
        return RenderPath(f"{UNIFORMS} {k}", None, shader)

    def rewritten(name: str, text, vertex=None):
        """The canonical tree rewritten: `text(plate)` its source ("" where it has
        nothing to rewrite, the canonical's own then), with `vertex` or the canonical's."""
        def shader(plate, size, t):
            base = render.canonical_shader(plate, plate.defaults(), size, t)
            return Shader(vertex or base.vertex, text(plate) or base.fragment, base.uniforms,
                          base.samplers, f"{base.what} ({name})")
        return RenderPath(name, None, shader)
    return [uniform_nudge(0), uniform_nudge(1)] + [
        rewritten(f"builtins nudged {step}",
                  lambda plate, step=step: ulp_nudge.source(plate, frozenset(), step)[1])
        for step in (1, -1)] + [
        rewritten("our own asin, acos, atan and %", lambda plate: own_libm.source(plate)[1]),
        rewritten("every variable precise", strict.source, strict.VERTEX)]


def chain_map(mp: Multipass, ref: dict, size=SIZE) -> dict:
    """{t: {pass: sensitivity.Map}}: where the chain's own float32 cannot hold a pixel
    still, measured by the nudged chains against the canonical one (`ref`, at_times')."""
    from . import sensitivity
    nudged = []
    for path in nudged_paths():
        try:
            nudged.append(at_times(mp, path, size, mp.times))
        except FormaError:  # a rewrite the driver does not take (strict.py, own_libm.py):
            if path.name.startswith(UNIFORMS):  # the map is then stricter
                raise
    out = {}
    for t in mp.times:
        out[t] = {}
        for p in mp.passes:
            out[t][p.name] = sensitivity.measured(ref[t][p.name],
                                                  [other[t][p.name] for other in nudged], True)
    return out


def check(path: Path | str, targets: list, size=SIZE, stream=None, angles=(),
          out_dir: Path | None = None, ports: Path | None = None, passes: bool = False) -> list:
    """Rows {plate, pass, target, t, metrics, verdict, note}: each port's chain against the
    canonical chain, every pass's output at each of the manifest's TIMES; and the page's
    chain (harness/page.py run_multipass) on each of ANGLE's back ends in `angles`, held
    to each pass plate's PAGE thresholds for it. Path by path, each path's rows given
    (to `stream`) as soon as its chain has run, not when every path has. A target that
    refuses a pass by name (transpile/backends/refusal.py) draws no chain: one row says
    which pass and why, verdict `refused` (t and frame None). A failing row leaves its
    pass's canonical, port and diff images under `out_dir`, as a plate's row does. The
    chain's own files among `targets` (harness/chain_files.py) have a row each first,
    held to what forma port writes into `ports` (the project's, where None), then, with
    `passes`, each pass plate's static rows (forma check NAME.passes.json; a check of
    every plate has them as the plates' own units)."""
    mp = load(path)
    from .chain_files import pass_rows, static_rows
    from .targets import ports_dir
    ports = ports_dir() if ports is None else ports
    rows, ported = static_rows(mp, [t for t in targets if t.render is None], ports), []
    if passes:
        rows += pass_rows(mp, targets, ports, out_dir or Path("check-out"))
    if stream is not None:
        for r in rows:
            print(fmt(r), file=stream, flush=True)
    for target in (t for t in targets if t.render is not None):
        # a pass the target refuses by name (its record beside its ports): no chain on it
        why = of_chain(mp, target.name)
        if why is None:
            ported.append(target)
            continue
        rows.append({"plate": mp.name, "pass": why[0].name, "target": target.name, "t": None,
                     "frame": None, "metrics": {}, "verdict": "refused", "note": why[1]})
        if stream is not None:
            print(fmt(rows[-1]), file=stream, flush=True)
    if not ported and not angles:
        return rows  # nothing to draw against the canonical chain
    ref = at_times(mp, canonical, size, mp.times)  # each path one run over the times
    paths = [(target.name, lambda target=target: at_times(mp, port(target), size, mp.times),
              thresholds) for target in ported]
    if angles:
        from . import page
        paths += [(f"page/{a}", lambda a=a: {t: page.run_multipass(mp, size, t, a)
                                             for t in mp.times},
                   lambda plate, a=a: thresholds(plate, page=a)) for a in angles]
    maps = None  # measured once, and only where some row fails on the whole image
    for name, run_path, limits in paths:  # a path's rows as soon as it has run
        theirs = run_path()
        for t in mp.times:
            for p in mp.passes:
                row = _row(mp, p, name, t, ref[t][p.name], theirs[t][p.name], limits(p.plate))
                if row["verdict"] != "ok":
                    maps = maps or chain_map(mp, ref, size)
                    row = _row(mp, p, name, t, ref[t][p.name], theirs[t][p.name],
                               limits(p.plate), maps[t][p.name])
                if row["verdict"] == "FAIL" and out_dir is not None:
                    kept = keep_images(Path(out_dir) / mp.name / p.name / folder_name(name)
                                       / f"t-{t:g}", ref[t][p.name], theirs[t][p.name],
                                       maps[t][p.name])
                    row["note"] += f" — images in {kept}"
                rows.append(row)
                if stream is not None:
                    print(fmt(rows[-1]), file=stream, flush=True)
    return rows


def _row(mp: Multipass, p, target: str, t: float, ref, got, limits: dict, smap=None) -> dict:
    """A pass's row, judged as harness/check.py judges a plate's: on the whole image, or,
    with the chain's map `smap`, on its stable pixels (check.judge)."""
    from .check import judge
    r = judge(mp.name, target, f"t={t:g}", {}, ref, got, smap, limits)
    return {"plate": mp.name, "pass": p.name, "target": target, "t": t,
            "frame": frame_of(mp, t), "metrics": r.metrics, "verdict": r.verdict,
            "note": r.note}


def fmt(r: dict) -> str:
    m = r["metrics"]
    if r["t"] is None:  # a refused path: no frame drawn
        return (f"{r['plate']:<14} {r['pass']:<10} {r['target']:<16} {'':<8} {'':<5} {'':<39}"
                f"  {r['verdict']:<4} {r['note']}")
    return (f"{r['plate']:<14} {r['pass']:<10} {r['target']:<16} t={r['t']:<6g} "
            f"#{r['frame']:<4} {m['mean']:8.4f} {m['ch1']:7.4f} {m['px16']:7.4f} {m['max']:6.1f}"
            f"  {r['verdict']:<4} {r['note']}")


def bench(mp: Multipass, single, targets: list, size=SIZE, frames: int = 8) -> dict:
    """Seconds per frame of the chain and of `single` (a plate drawing the same image in
    one pass), on the canonical path and each port's, cold: every render made (no render
    cache), each path's compiles inside its first frame. The chain: one run to frame N,
    every pass compared at each of frames 1..N as a check compares its times, over the
    frames it draws (with feedback 0..N, N + 1 of them; without, 1..N); the single: a
    render a frame, 1..N, in the path's session as the chain's (Blink's served). Then
    the same again, warm ("_warm": every program built); and a GL path's chain warm a
    render a pass ("chain_per_pass_warm_s", the path it had before it was drawn on the
    GPU)."""
    import time
    old = os.environ.get("FORMA_NO_CACHE")
    os.environ["FORMA_NO_CACHE"] = "1"
    times = [f / mp.fps for f in range(1, frames + 1)]
    drawn = frame_of(mp, times[-1]) + 1 if mp.feedback else len(times)

    def per_frame(path) -> float:
        t0 = time.perf_counter()
        at_times(mp, path, size, times)
        return (time.perf_counter() - t0) / drawn
    # the devices opened first: a check opens each once whatever it checks, so a path's
    # cold figure is its programs' compiles and its frames, not wgpu's first device
    from . import webgpu
    from .gl import context
    context()
    if any(t.chain is not None for t in targets):
        webgpu.context()
    try:
        out = {}
        for path in [canonical] + [port(t) for t in targets]:
            row = {}
            for when in ("", "_warm"):  # then again, everything compiled
                chain = per_frame(path)
                t0 = time.perf_counter()
                with (path.session or contextlib.nullcontext)():  # as the chain is served
                    for t in times:
                        path(single, size, t, [])
                one = (time.perf_counter() - t0) / len(times)
                row.update({f"chain{when}_s": chain, f"single{when}_s": one,
                            f"ratio{when}": chain / one})
            if path.shader is not None:
                row["chain_per_pass_warm_s"] = per_frame(per_pass(path))
            out[path.name] = row
        return out
    finally:
        if old is None:
            os.environ.pop("FORMA_NO_CACHE")
        else:
            os.environ["FORMA_NO_CACHE"] = old
