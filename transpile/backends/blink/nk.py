"""A BlinkScript node to paste into Nuke's node graph, holding the kernel.

A .nk file is Tcl-like (targets.md): the node is `BlinkScript { knob value ... }`, and
the kernel source is one double-quoted word that Tcl (and Nuke) read back whole, and
every string goes through transpile/encode.py's Tcl encoders.
"""
from __future__ import annotations

from ...encode import tcl_comment, tcl_word
from ...plate import Plate
from ..target import Backend
from ..common import Options, fmt_num, prepare, reached_images, reached_params, reads_time

# The node as public BlinkScript nodes are written (../shared/docs/targets.md: greenvfx
# STMap.nk, TomMinor, MrLixm/AgXc, obulka, Nuke 10-16), in their order. Knob names of
# params are <KernelName>_<label>, the label being defineParam's, here the param's name.
# KernelDescription is left out, on purpose: its 64-hex hash is not the SHA-256 of the
# kernel and is not known; public generators that cannot compile in Nuke omit it
# (a kernel-source-only node with rebuild/rebuild_finalise) and AgXc ships one copied
# from a compiled node; what Nuke does with a wrong hash is documented nowhere found.
# So the knob values after `rebuild ""` may wait for a Recompile; the Nuke setup script
# (<plate>.nuke.py) does not depend on it. UNVERIFIED: specifiedFormat/format on a node
# with no input (the published port's node used them), `version` (17.1 v1 is what the
# published port was checked in).
NK = {
    "preamble": ["set cut_paste_input [stack 0]", "version 17.1 v1"],
    "head": [("inputs", "0"), ("recompileCount", "1"), ("ProgramGroup", "1")],
    "rebuild": ("rebuild", '""'),
    "format": [("specifiedFormat", "true"), ("format", '"318 256 0 0 318 256 1 forma_card"')],
    "finalise": ("rebuild_finalise", '""'),
    "time": "{{frame/24}}",
}


def emit(plate: Plate, kernel_text: str, options: Options | None = None) -> str:
    options = options or Options()
    from . import BACKEND as kernel, kernel_name
    name = kernel_name(plate)
    prep = prepare(plate, options, kernel.default_mode)
    reach = prep.reach
    lines = [tcl_comment(f"FORMA — PL. {plate.number} · {plate.title} — paste into Nuke's node graph"),
             *NK["preamble"], "BlinkScript {"]
    inputs = str(len(reached_images(plate, reach)))  # the kernel's eRead images
    lines += [f" {k} {inputs if k == 'inputs' else v}" for k, v in NK["head"]]
    lines.append(f" kernelSource {tcl_word(kernel_text)}")
    lines.append(" {} {}".format(*NK["rebuild"]))
    if reads_time(reach):
        lines.append(f" {name}_u_t {NK['time']}")
    for p in reached_params(plate, reach, prep.modes, "live"):
        lines.append(f" {name}_{p.name} {fmt_num(options.values.get(p.name, p.default))}")
    lines += [f" {k} {v}" for k, v in NK["format"]]
    lines.append(" {} {}".format(*NK["finalise"]))
    lines += [f" name {name}", "}", ""]
    return "\n".join(lines)


# Reads the node in a safe interpreter (no exec, open, file, source; a command budget):
# each top-level command a pasted node may hold is an alias that records its words as
# hex of their UTF-8 bytes, so nothing in the file is substituted into Tcl again.
READ_BACK = r"""
set f [open [lindex $argv 0] r]
fconfigure $f -encoding utf-8
set text [read $f]
close $f
proc hex {s} { binary encode hex [encoding convertto utf-8 $s] }
proc node {kind body} {
    if {[llength $body] % 2} { error "$kind: knobs do not pair up" }
    set out [list [hex $kind]]
    foreach {k v} $body { lappend out [hex $k] [hex $v] }
    puts [join $out " "]
}
proc nothing {args} {}
set s [interp create -safe]
interp limit $s command -value 10000
interp alias $s BlinkScript {} node BlinkScript
foreach c {version push stack} { interp alias $s $c {} nothing }
if {[catch {interp eval $s $text} err]} { puts stderr $err; exit 1 }
"""


def read_back(nk_text: str) -> dict:
    """The BlinkScript node's knobs as Tcl reads them (tclsh is on these machines),
    without evaluating anything the file says."""
    import subprocess
    import tempfile
    with tempfile.TemporaryDirectory() as tmp:
        path = f"{tmp}/node.nk"
        with open(path, "w", encoding="utf-8", newline="\n") as f:
            f.write(nk_text)
        with open(f"{tmp}/read.tcl", "w", encoding="utf-8") as f:
            f.write(READ_BACK)
        proc = subprocess.run(["tclsh", f"{tmp}/read.tcl", path], capture_output=True, cwd=tmp)
    if proc.returncode != 0:
        raise ValueError(proc.stderr.decode("utf-8", "replace").strip().split("\n")[0])
    nodes = [[bytes.fromhex(w).decode("utf-8", "surrogatepass") for w in line.split(" ")]
             for line in proc.stdout.decode("ascii").splitlines()]
    blink = [n for n in nodes if n[0] == "BlinkScript"]
    if len(blink) != 1:
        raise ValueError(f"expected one BlinkScript node, found {len(blink)}")
    knobs = blink[0][1:]
    return dict(zip(knobs[0::2], knobs[1::2]))


def validate(text: str, file: str, plate: Plate, tools=None) -> None:
    """Tcl reads the node back, without evaluating it, and its kernelSource is a kernel
    that compiles."""
    from ...errors import FormaError, Pos
    from . import validate as validate_kernel
    try:
        knobs = read_back(text)
    except (ValueError, OSError) as e:
        raise FormaError(f"Tcl cannot read the node back: {e}", file, Pos(1, 0))
    if "kernelSource" not in knobs:
        raise FormaError("the node has no kernelSource", file, Pos(1, 0))
    validate_kernel(knobs["kernelSource"], file, plate, tools)


def emit_node(plate: Plate, options: Options | None = None) -> str:
    from . import emit as emit_kernel
    return emit(plate, emit_kernel(plate, options), options)


BACKEND = Backend("nk", "Nuke BlinkScript node", ".nk", "live", NK, emit_node, validate,
                  renders=False, entry=lambda plate: f"Forma_{plate.name}")
