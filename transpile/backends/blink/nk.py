"""A BlinkScript node to paste into Nuke's node graph, holding the kernel.

A .nk file is Tcl-like (targets.md): the node is `BlinkScript { knob value ... }`, and
the kernel source is one double-quoted word, escaped so Tcl (and Nuke) read it back
whole: backslash, quote, brackets, dollar and braces escaped, newlines as \\n.
"""
from __future__ import annotations

from ...plate import Plate
from ..common import Options, fmt_num, prepare, reached_params, reads_time

# Knobs seen in real .nk files (greenvfx/BlinkScripts STMap.nk; TomMinor sdf_test.nk):
# knob names are <KernelName>_<param>. `recompileCount 1` has Nuke compile the kernel
# when the node is pasted. UNVERIFIED: specifiedFormat/format on a BlinkScript node
# with no input — kept here so they can be dropped in one place if a user reports so.
NODE_KNOBS = [("recompileCount", "1")]
FORMAT_KNOBS = [("specifiedFormat", "true"), ("format", '"318 256 0 0 318 256 1 forma_card"')]

ESCAPES = {"\\": "\\\\", '"': '\\"', "[": "\\[", "]": "\\]", "$": "\\$", "{": "\\{",
           "}": "\\}", "\n": "\\n", "\t": "\\t"}


def tcl_quote(text: str) -> str:
    return '"' + "".join(ESCAPES.get(c, c) for c in text) + '"'


def emit(plate: Plate, kernel_text: str, options: Options | None = None) -> str:
    options = options or Options()
    name = f"Forma_{plate.name}"
    prep = prepare(plate, options, "live")
    reach = prep.reach
    lines = [f"# FORMA — PL. {plate.number} · {plate.title} — paste into Nuke's node graph",
             "BlinkScript {"]
    for k, v in NODE_KNOBS:
        lines.append(f" {k} {v}")
    lines.append(f" kernelSource {tcl_quote(kernel_text)}")
    for k, v in FORMAT_KNOBS:
        lines.append(f" {k} {v}")
    if reads_time(reach):
        lines.append(f" {name}_u_t {{{{frame/24}}}}")
    for p in reached_params(plate, reach, prep.modes, "live"):
        lines.append(f" {name}_{p.name} {fmt_num(options.values.get(p.name, p.default))}")
    lines += [f" name {name}", "}", ""]
    return "\n".join(lines)


def read_back(nk_text: str) -> dict:
    """The node's knobs as Tcl reads them (tclsh is on these machines)."""
    import json
    import subprocess
    import tempfile
    script = r"""
proc BlinkScript {body} {
    set out {}
    foreach {k v} $body { lappend out "\"[string map {\\ \\\\ \" \\\" \n \\n \t \\t} $k]\": \"[string map {\\ \\\\ \" \\\" \n \\n \t \\t} $v]\"" }
    puts -nonewline "{[join $out {, }]}"
}
fconfigure stdout -encoding utf-8
source -encoding utf-8 [lindex $argv 0]
"""
    with tempfile.TemporaryDirectory() as tmp:
        path = f"{tmp}/node.nk"
        with open(path, "w", encoding="utf-8") as f:
            f.write(nk_text)
        with open(f"{tmp}/read.tcl", "w", encoding="utf-8") as f:
            f.write(script)
        proc = subprocess.run(["tclsh", f"{tmp}/read.tcl", path], capture_output=True)
    if proc.returncode != 0:
        raise ValueError(proc.stderr.decode("utf-8", "replace").strip())
    return json.loads(proc.stdout.decode("utf-8"))


def validate(text: str, file: str) -> None:
    """Tcl reads the node back and its kernelSource is a kernel that compiles."""
    from ...errors import FormaError, Pos
    from . import validate as validate_kernel
    try:
        knobs = read_back(text)
    except (ValueError, OSError) as e:
        raise FormaError(f"Tcl cannot read the node back: {e}", file, Pos(1, 0))
    if "kernelSource" not in knobs:
        raise FormaError("the node has no kernelSource", file, Pos(1, 0))
    validate_kernel(knobs["kernelSource"], file)
