"""A Nuke setup script beside each Blink kernel: run it in Nuke's Script Editor and it
builds a Group holding the BlinkScript node, loads and compiles the kernel, gives the
Group the plate's params as knobs with their labels, ranges and tooltips (blink/ui.py),
and drives the kernel's knobs from them by expression.

It loads the kernel from a file, not by setting kernelSource: setting kernelSource from
Python does not rebuild a BlinkScript node's parameter knobs, loading the file does
(public build scripts, quoted in TABLE; measured in Nuke 17 by the nuke-blinkscript
traps). It does not depend on KernelDescription, which the .nk cannot carry
(docs/nuke-kernel-description.md).
The API it uses is TABLE, the one place to change it.
"""
from __future__ import annotations

from ...encode import py_comment, py_string
from ...plate import Plate
from ..common import Options, fmt_float, generated_line, prepare, reached_images
from .. import memo
from ..target import Backend, Port
from . import ui

TABLE = {
    # nuke.nodes.<Class>(name=...) creates a node; nuke.toNode(name) finds one (Foundry
    # Python dev guide, nuke.nodes, nuke.toNode)
    "create": "nuke.nodes.BlinkScript",
    # kernelSourceFile + reloadKernelSourceFile.execute() + recompile.execute(), then
    # kernelSourceFile cleared so the node keeps its own copy of the source; kernelName
    # reads the compiled kernel's name (public scripts: an atmosphere gizmo builder, a
    # BLINK_CHECK harness, an STMapOverscan tool; Foundry: "Load ... is compiled and read
    # into the Kernel Source field")
    "file": "kernelSourceFile", "load": "reloadKernelSourceFile", "compile": "recompile",
    "name": "kernelName",
    # param knobs are <kernelName>_<label> (public .nk files; the traps above)
    "knob": "{kernel}_{label}",
    # nuke.addFormat('W H PA NAME'); a node with no input renders specifiedFormat's format
    # (Foundry: nuke.addFormat; UNVERIFIED for BlinkScript, as in the .nk)
    "format": ("318 256 1 forma_card", "forma_card"),
    "time": "frame/24",
    # the selected nodes, left to right, feed the kernel's image inputs in order:
    # nuke.selectedNodes(), Node.xpos(), Node.setInput(i, node) -> bool, Node.input(i)
    # (Foundry, Nuke Python API reference: nuke, Node)
    "selected": "nuke.selectedNodes", "connect": "setInput", "input_of": "input", "xpos": "xpos",
    # the Group around the kernel (docs/nuke-kernel-description.md: public gizmos wrap a
    # BlinkScript node so: AgXc, a Reuleaux Group in Nuke 16.0, gRefSticker): nodes made
    # inside `with group:` go into it (a public STMapOverscan builder: `with grp:` then
    # nuke.nodes.Input/BlinkScript/Output); an Input's `number` is its input's (.nk
    # `number 1`); UNVERIFIED: `number` set from Python rather than by creation order
    "group": "nuke.nodes.Group", "input": "nuke.nodes.Input", "output": "nuke.nodes.Output",
    "number": "number",
    # user knobs: nuke.Double_Knob(name, label), Array_Knob.setRange(min, max) (a slider's
    # limits), Knob.setTooltip, Node.addKnob; nuke.Tab_Knob(name, label[, nuke.TABBEGINGROUP
    # | nuke.TABENDGROUP]) a tab or a collapsible group (Foundry, Nuke Python API: Knob,
    # Array_Knob, Tab_Knob; public .nk: `addUserKnob {20 group_1 l "Pref Mask" n 1}`)
    "float": "Double_Knob", "range": "setRange", "tooltip": "setTooltip", "tab": "Tab_Knob",
    "begin": "TABBEGINGROUP", "end": "TABENDGROUP",
}


@memo.memoised("nukesetup")
def port(plate: Plate, options: Options | None = None) -> Port:
    """The script around the kernel's own text (lowered once, blink/__init__.py)."""
    from . import port as kernel_port
    kernel = kernel_port(plate, options)
    return Port(script(plate, kernel.text, options), kernel.interface)


def node_inputs(plate, options: Options | None = None) -> list:
    """The image inputs the node has, in order: those the kernel reads (reached_images)."""
    from . import BACKEND as kernel_backend
    prep = prepare(plate, options or Options(), kernel_backend.default_mode)
    return reached_images(plate, prep.reach)

def emit(plate: Plate, options: Options | None = None) -> str:
    return port(plate, options).text


def script(plate: Plate, kernel: str, options: Options | None = None) -> str:
    from . import BACKEND as kernel_backend, kernel_name
    options = options or Options()
    prep = prepare(plate, options, kernel_backend.default_mode)
    name = kernel_name(plate)
    sections = ui.sections(plate, prep, options.values)
    links = ui.links(plate, prep, options.values)
    fmt, fmt_name = TABLE["format"]
    inputs = [(im.name, im.label) for im in node_inputs(plate, options)]
    reads_time = any(k == "u_t" for k, _ in links)
    head = [py_comment(l) for l in [
        f"FORMA — PL. {plate.number} · {plate.title.upper()} — Nuke setup",
        "Run it in Nuke's Script Editor (BlinkScript compiles with a NukeX licence), e.g.",
        f"    exec(open(r'/path/to/{plate.name}.nuke.py', encoding='utf-8').read())",
        f"It creates a Group {plate.name} around a BlinkScript node {name} holding the",
        f"kernel ({plate.name}.blink, embedded below), loads and compiles it, sets the plate's",
        "card format, and gives the Group the plate's params as knobs (label, slider",
        "range, tooltip) at their published values, which drive the kernel's knobs"
        + (" (u_t follows frame/24)." if reads_time else "."),
        *(["Its image inputs take the nodes selected when it runs, left to right."] if inputs else []),
        generated_line(plate),
    ]]
    def knob_row(k):
        return (f"        ({py_string(k.name)}, {py_string(k.label)}, {py_string(k.tooltip)}, "
                f"{fmt_float(k.lo)}, {fmt_float(k.hi)}, {fmt_float(k.value)}),")
    lines = head + [
        "import os",
        "import tempfile",
        "",
        "import nuke  # Nuke's own module",
        "",
        f"GROUP_NAME = {py_string(plate.name)}",
        f"TITLE = {py_string(f'PL. {plate.number} · {plate.title}')}",
        f"KERNEL_NAME = {py_string(name)}",
        f"KERNEL = {py_string(kernel)}",
        "SECTIONS = [  # heading (None: the plate's own params), [(knob, label, tooltip, min, max, value)]",
        *[row for heading, knobs in sections for row in
          [f"    ({py_string(heading) if heading else 'None'}, ["] + [knob_row(k) for k in knobs] + ["    ]),"]],
        "]",
        "LINKS = [  # the kernel knob's label, its expression",
        *[f"    ({py_string(k)}, {py_string(e)})," for k, e in links],
        "]",
        f"FORMAT, FORMAT_NAME = {py_string(fmt)}, {py_string(fmt_name)}",
        f"INPUTS = [{', '.join(f'({py_string(n)}, {py_string(l)})' for n, l in inputs)}]  # name, label, in order",
        *([py_comment("read before the node is made: the selection feeds its inputs"),
           f"sources = sorted({TABLE['selected']}(), key=lambda n: n.{TABLE['xpos']}())"] if inputs else []),
        "",
        py_comment("a second run beside the first: Nuke names the new Group itself"),
        f"group = ({TABLE['group']}(name=GROUP_NAME) if nuke.toNode(GROUP_NAME) is None",
        f"         else {TABLE['group']}())",
        "with group:",
        f"    inputs = [{TABLE['input']}(name=n) for n, label in INPUTS]",
        f"    node = {TABLE['create']}(name=KERNEL_NAME)",
        f"    output = {TABLE['output']}()",
        "for i, input_node in enumerate(inputs):",
        f"    input_node[{py_string(TABLE['number'])}].setValue(i)",
        f"output.{TABLE['connect']}(0, node)",
        "",
        py_comment("Loaded from a file: setting kernelSource from Python would not make the knobs."),
        "folder = tempfile.mkdtemp(prefix='forma_')",
        "path = os.path.join(folder, KERNEL_NAME + '.blink').replace('\\\\', '/')",
        "with open(path, 'w', encoding='utf-8') as f:",
        "    f.write(KERNEL)",
        f"node[{py_string(TABLE['file'])}].setValue(path)",
        f"node[{py_string(TABLE['load'])}].execute()",
        f"node[{py_string(TABLE['compile'])}].execute()",
        f"node[{py_string(TABLE['file'])}].setValue('')",
        "os.remove(path)",
        "os.rmdir(folder)",
        f"compiled = node[{py_string(TABLE['name'])}].value()",
        "if compiled != KERNEL_NAME:",
        "    raise RuntimeError('FORMA: the kernel did not compile here (kernelName is %r); '",
        "                       'see the Script Editor for the error' % compiled)",
        "nuke.addFormat(FORMAT)",
        "node['specifiedFormat'].setValue(True)",
        "node['format'].setValue(FORMAT_NAME)",
        "for i, input_node in enumerate(inputs):",
        f"    node.{TABLE['connect']}(i, input_node)",
        "",
        py_comment("the Group's knobs, as the plate groups its params; the kernel's follow them"),
        f"group.addKnob(nuke.{TABLE['tab']}('forma', TITLE))",
        "for heading, knobs in SECTIONS:",
        "    if heading:",
        f"        group.addKnob(nuke.{TABLE['tab']}(heading, heading, nuke.{TABLE['begin']}))",
        "    for knob, label, tooltip, low, high, value in knobs:",
        f"        k = nuke.{TABLE['float']}(knob, label)",
        f"        k.{TABLE['range']}(low, high)",
        f"        k.{TABLE['tooltip']}(tooltip)",
        "        group.addKnob(k)",
        "        k.setValue(value)",
        "    if heading:",
        f"        group.addKnob(nuke.{TABLE['tab']}(heading + '_end', None, nuke.{TABLE['end']}))",
        "for label, expression in LINKS:",
        f"    node[{py_string(TABLE['knob'])}.format(kernel=compiled, label=label)].setExpression(expression)",
        *(["for i, source in enumerate(sources[:len(INPUTS)]):",
           f"    if not group.{TABLE['connect']}(i, source):",
           "        raise RuntimeError('FORMA: input %d does not take %s' % (i, source.name()))",
           "for i, (n, label) in enumerate(INPUTS):",
           f"    source = group.{TABLE['input_of']}(i)",
           "    print('FORMA: input %d (%s):' % (i, label), source.name() if source else 'not connected')"]
          if inputs else []),
        "print('FORMA: built', group.name())",
    ]
    return "\n".join(lines) + "\n"


def validate(text: str, file: str, plate=None, tools=None) -> None:
    """The script parses as Python, and, with tools.run_nuke, runs against the fake nuke
    module in a subprocess (harness/nuke_run.py), which compiles the kernel it loads
    with the strict emulation; it is never run in this process."""
    import ast
    from ...errors import FormaError, Pos
    try:
        ast.parse(text, file)
    except SyntaxError as e:
        raise FormaError(f"the Nuke setup script is not Python: {e.msg}", file,
                         Pos(e.lineno or 1, e.offset or 0))
    if tools is not None and getattr(tools, "run_nuke", None) is not None:
        tools.run_nuke(text, file)


BACKEND = Backend("nukesetup", "Nuke setup script", ".nuke.py", "live", TABLE, emit, validate,
                  renders=False, port=port, follows="blink")
