"""A BlinkScript node to paste into Nuke's node graph, holding the kernel, wrapped in a
Group whose own knobs are the plate's params (labels, slider ranges, tooltips).

A .nk file is Tcl-like (targets.md): each node is `Class { knob value ... }`, the
kernel source is one double-quoted word that Tcl (and Nuke) read back whole, and every
string goes through transpile/encode.py's Tcl encoders. Why a Group, and why no
KernelDescription: docs/nuke-kernel-description.md.
"""
from __future__ import annotations

from ...encode import tcl_comment, tcl_word
from ...plate import Plate
from .. import memo
from ..target import Backend, Port
from ..common import Options, fmt_num, prepare, reached_images
from . import ui

# The node as public nodes are written (docs/nuke-kernel-description.md: greenvfx
# STMap.nk, TomMinor, MrLixm/AgXc, obulka, a Nuke 16.0 Reuleaux Group; Nuke 10-16).
# - preamble: every public paste snippet's first lines; UNVERIFIED `version` (17.1 v1
#   is what the published port was checked in).
# - push: a node with N inputs takes the top N stack entries, the top one as input 0
#   (obulka's and gRefSticker's `push $N...` before a 3-input BlinkScript): the selected
#   node for input 0, `push 0` (an empty input, greenvfx STMap.nk) for the rest.
# - KernelDescription is left out: its digest is not derived (scripts/kernel_digest.py,
#   0 of 293 public nodes under every hypothesis) and a wrong one is a node emitted
#   wrong. Without it the kernel's param knobs do not exist at paste, so no
#   `<Kernel>_<label> value` line is written; the Group's onCreate compiles the kernel
#   and links its knobs to the Group's (a public gizmo's mechanism: LCD_DotMatrix's
#   `onCreate` recompile; AgXc's `{{parent.x_pivot}}` expressions), and its "Compile
#   and link" button does the same where onCreate does not fire.
# - UNVERIFIED: that a pasted Group's onCreate runs once its contents exist
#   (LCD_DotMatrix's gizmo relies on it; the button is the fallback). An Input's
#   `number i` is the Group's input i (gRefSticker's Inputs: `number 1`, `number 2`).
# - UNVERIFIED specifiedFormat/format on a node with no input (the published port's
#   node used them).
NK = {
    "preamble": ["set cut_paste_input [stack 0]", "version 17.1 v1"],
    "push_selected": "push $cut_paste_input", "push_empty": "push 0",
    "group": "Group", "input": "Input", "output": ("Output", "Output1"), "end": "end_group",
    "head": [("recompileCount", "1"), ("ProgramGroup", "1")],
    "rebuild": ("rebuild", '""'),
    "format": [("specifiedFormat", "true"), ("format", '"318 256 0 0 318 256 1 forma_card"')],
    "finalise": ("rebuild_finalise", '""'),
    "button": ("compile", "Compile and link"),
}


def user_knob(kind: str, name: str, *words: str) -> str:
    """`addUserKnob {TYPE name word...}`: a Tcl list, each word a Tcl word."""
    return " addUserKnob {" + " ".join([str(ui.UI[kind][1]), name, *words]) + "}"


def group_knobs(plate: Plate, prep, options: Options, script: str) -> list[str]:
    lines = [f" onCreate {tcl_word(script)}",
             user_knob("tab", "forma", "l", tcl_word(f"PL. {plate.number} · {plate.title}"))]
    for heading, knobs in ui.sections(plate, prep, options.values):
        if heading:
            lines.append(user_knob("tab", heading, "l", tcl_word(heading), "n", "1"))
        for k in knobs:
            lines.append(user_knob("float", k.name, "l", tcl_word(k.label), "t", tcl_word(k.tooltip),
                                   "R", fmt_num(k.lo), fmt_num(k.hi)))
            lines.append(f" {k.name} {fmt_num(k.value)}")
        if heading:
            lines.append(user_knob("tab", heading + "_end", "n", "-1"))
    name, label = NK["button"]
    lines.append(user_knob("text", '""', "+STARTLINE"))
    lines.append(user_knob("button", name, "l", tcl_word(label), "T", tcl_word(script), "+STARTLINE"))
    return lines


def group_lines(plate: Plate, kernel_text: str, options: Options | None = None,
                at: tuple | None = None) -> tuple[list, list]:
    """The Group, from `Group {` to `end_group`, and the image inputs it takes from the
    stack, input 0 first: what a paste of the plate alone and a multipass chain
    (chain_nk.py) share. `at`: the Group's (xpos, ypos) in the graph, written after its
    name as Nuke writes them (a node pasted alone goes where Nuke puts it)."""
    options = options or Options()
    from . import BACKEND as kernel, kernel_name
    name = kernel_name(plate)
    prep = prepare(plate, options, kernel.default_mode)
    images = reached_images(plate, prep.reach)  # the kernel's eRead images, in order
    n = len(images)
    script = ui.link_script(name, name, ui.links(plate, prep, options.values))
    place = [f" xpos {int(at[0])}", f" ypos {int(at[1])}"] if at else []
    lines = [f"{NK['group']} {{", f" inputs {n}", f" name {plate.name}", *place,
             *group_knobs(plate, prep, options, script), "}"]
    for i in reversed(range(n)):  # the last first: input 0 ends on top of the stack
        lines += [f" {NK['input']} {{", "  inputs 0", f"  name {images[i].name}",
                  *([f"  number {i}"] if i else []), " }"]
    lines += [" BlinkScript {", f"  inputs {n}", *[f"  {k} {v}" for k, v in NK["head"]],
              f"  kernelSource {tcl_word(kernel_text)}", "  {} {}".format(*NK["rebuild"]),
              *[f"  {k} {v}" for k, v in NK["format"]], "  {} {}".format(*NK["finalise"]),
              f"  name {name}", " }"]
    kind, out = NK["output"]
    lines += [f" {kind} {{", f"  name {out}", " }", NK["end"]]
    return [im.name for im in images], lines


def pushes_alone(n: int) -> list[str]:
    """A Group pasted alone: input 0 the selected node, the rest empty."""
    return [NK["push_empty"]] * (n - 1) + [NK["push_selected"]] if n else []


def emit(plate: Plate, kernel_text: str, options: Options | None = None) -> str:
    images, group = group_lines(plate, kernel_text, options)
    n = len(images)
    lines = [tcl_comment(f"FORMA — PL. {plate.number} · {plate.title} — paste into Nuke's node graph"),
             tcl_comment("A Group: its knobs are the plate's params. Pasted, it compiles its kernel"),
             tcl_comment("(BlinkScript compiles with a NukeX licence) and links the kernel's knobs to"),
             tcl_comment(f"them; where it did not, press {NK['button'][1]} on its panel."),
             *NK["preamble"], *pushes_alone(n), *group, ""]
    return "\n".join(lines)


# Reads the node in a safe interpreter (no exec, open, file, source; a command budget):
# each command a pasted node may hold is an alias that records its words as hex of
# their UTF-8 bytes, so nothing in the file is substituted into Tcl again. `stack`
# answers a marker and `set` is recorded, its variable then holding the marker `var:NAME`,
# so `set cut_paste_input [stack 0]` reads back as `set cut_paste_input stack:0` and
# `push $cut_paste_input` as `push var:cut_paste_input`: which node each names is the
# reader's to say (harness/nuke_paste.py, chain_nk.wiring).
READ_BACK = r"""
set f [open [lindex $argv 0] r]
fconfigure $f -encoding utf-8
set text [read $f]
close $f
proc hex {s} { binary encode hex [encoding convertto utf-8 $s] }
proc node {kind body} {
    if {[llength $body] % 2} { error "$kind: knobs do not pair up" }
    set out [list [hex node] [hex $kind]]
    foreach {k v} $body {
        # a user knob's definition is a Tcl list: its words, each as hex, then the whole
        if {$k eq "addUserKnob"} { set v [join [lmap w $v {hex $w}] " "] }
        lappend out [hex $k] [hex $v]
    }
    puts [join $out " "]
}
proc record {what args} {
    set out [list [hex $what]]
    foreach a $args { lappend out [hex $a] }
    puts [join $out " "]
}
proc setvar {s name value} {
    record set $name $value
    interp invokehidden $s set $name "var:$name"
}
proc nothing {args} {}
proc marker {n} { return "stack:$n" }
set s [interp create -safe]
interp limit $s command -value 10000
foreach c {BlinkScript Group Input Output} { interp alias $s $c {} node $c }
foreach c {push end_group} { interp alias $s $c {} record $c }
interp alias $s version {} nothing
interp alias $s stack {} marker
interp hide $s set
interp alias $s set {} setvar $s
if {[catch {interp eval $s $text} err]} { puts stderr $err; exit 1 }
"""


def read_nodes(nk_text: str) -> list[tuple]:
    """What the file does, in order, as Tcl reads it (tclsh is on these machines),
    without evaluating anything the file says: ("node", Class, [(knob, value)...]),
    ("set", variable, word), ("push", word) and ("end_group",). An addUserKnob's value is the tuple of its words."""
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
    out = []
    for line in proc.stdout.decode("ascii").splitlines():
        words = [bytes.fromhex(w).decode("utf-8", "surrogatepass") for w in line.split(" ")]
        if words[0] == "node":
            knobs = [(k, tuple(bytes.fromhex(w).decode("utf-8", "surrogatepass") for w in v.split(" "))
                      if k == "addUserKnob" else v) for k, v in zip(words[2::2], words[3::2])]
            out.append(("node", words[1], knobs))
        else:
            out.append(tuple(words))
    return out


def read_back(nk_text: str) -> dict:
    """The BlinkScript node's knobs as Tcl reads them."""
    blink = [n for n in read_nodes(nk_text) if n[0] == "node" and n[1] == "BlinkScript"]
    if len(blink) != 1:
        raise ValueError(f"expected one BlinkScript node, found {len(blink)}")
    return dict(blink[0][2])


def validate(text: str, file: str, plate: Plate, tools=None) -> None:
    """Tcl reads the node back, without evaluating it, its kernelSource is a kernel that
    compiles, and, with tools.paste_nk, it pastes into the fake nuke module, whose
    onCreate compiles the kernel and links its knobs (harness/nuke_paste.py)."""
    from ...errors import FormaError, Pos
    from . import validate as validate_kernel
    try:
        knobs = read_back(text)
    except (ValueError, OSError) as e:
        raise FormaError(f"Tcl cannot read the node back: {e}", file, Pos(1, 0))
    if "kernelSource" not in knobs:
        raise FormaError("the node has no kernelSource", file, Pos(1, 0))
    validate_kernel(knobs["kernelSource"], file, plate, tools)
    if tools is not None and getattr(tools, "paste_nk", None) is not None:
        tools.paste_nk(text, file)


@memo.memoised("nk")
def port(plate: Plate, options: Options | None = None) -> Port:
    """The node around the kernel's own text (lowered once, blink/__init__.py)."""
    from . import port as kernel_port
    kernel = kernel_port(plate, options)
    return Port(emit(plate, kernel.text, options), kernel.interface)


def emit_node(plate: Plate, options: Options | None = None) -> str:
    return port(plate, options).text


BACKEND = Backend("nk", "Nuke BlinkScript node", ".nk", "live", NK, emit_node, validate,
                  renders=False, entry=lambda plate: f"Forma_{plate.name}", port=port,
                  follows="blink")
