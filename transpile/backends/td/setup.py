"""A TouchDesigner setup script beside each TD port: run it in the textport and it
builds what TouchDesigner users build: a Base COMP holding the GLSL TOP (its pixel
shader in the TOP's own docked DAT) and an Out TOP, every param as a ranged parameter
on a custom page of the COMP, and each of the TOP's uniforms bound to its parameter by
expression; u_t to absTime.seconds where the plate reads time. The TOP runs the live
form of the TD port (each param a uniform: `forma port --live`), where the pasteable
`.td.glsl` keeps the published consts; --live/--bake choose which params stay live.

The API facts are from docs.derivative.ca and td-docs-mcp, as quoted in
../shared/docs/targets.md; TABLE is the one place to change them.
"""
from __future__ import annotations

from dataclasses import replace

from ...encode import py_comment, py_string
from ...plate import Plate
from .. import memo
from ..target import Backend, Port
from ..common import (Options, fmt_float, generated_line, param_modes, prepare,
                      reached_images, reached_params, reads_time)
from . import emit as emit_port

TABLE = {
    "where": "/project1",                      # the default project's top COMP
    # a GLSL TOP creates its own docked <name>_pixel, _info and _compute DATs and points
    # its Pixel Shader DAT parameter at the first: write the shader there (targets.md)
    "pixel_par": "pixeldat",
    "resolution": ("outputresolution", "custom", "resolutionw", "resolutionh"),  # (D)
    "format": ("format", "rgba32float"),       # (D)
    # Vectors page: vec0name/vec0valuex in current builds, uniname0/value0x in older
    # ones (D; cacheflowe/td-docs-mcp) — the script tests with hasattr. A public builder
    # grows the sequence first: seq.vec.numBlocks.
    "vector_new": ("vec{i}name", "vec{i}valuex"),
    "vector_old": ("uniname{i}", "value{i}x"),
    "vector_seq": "vec",
    # custom pages live on COMPs (and Script OPs) only (td-docs-mcp Page_Class.md: "Pages
    # are created on components via the COMP Class"): appendCustomPage on the Base COMP
    # (td-docs-mcp BaseCOMP_Class.md)
    "custom_page": "Plate",
    # Page.appendFloat/appendInt(name, label=None, size=1, order=None, replace=True) ->
    # ParGroup; [0] is its Par (td-docs-mcp Python/Page_Class.md, ParGroup_Class.md)
    "append": {"float": "appendFloat", "int": "appendInt"},
    # Par.default, .val; .normMin/.normMax: the slider's range; .min/.max with
    # .clampMin/.clampMax: a hard limit; each "can only be set on Custom Parameters"
    # (td-docs-mcp Python/Par_Class.md)
    "slider": ("normMin", "normMax"),
    "clamp": ("min", "max", "clampMin", "clampMax"),
    # A plate's range is hard for an int param: its values are a count or a choice
    # (PL. 151's tint 0..3), and nothing outside MIN..MAX names one. A float's MIN..MAX
    # is the slider's: typed values beyond stay the user's (the port is checked inside).
    "hard": {"int"},
    # an expression on the TOP reads its COMP's parameter: parent().par.<Name> (OP_Class)
    "bind": "parent().par.{par}",
    "time": "absTime.seconds",
    # the COMP's output: an Out TOP wired from the GLSL TOP (Connector.connect, OP_Class)
    "out": "out1",
    # an image input: an In TOP inside the COMP (the COMP's input i, wired from outside),
    # connected to the GLSL TOP's input i, which its shader reads as sTD2DInputs[i] (D)
    "in": "in{n}",
}


def par_name(name: str) -> str:
    """A custom parameter's name: a capital, then lower-case letters and digits (TD's rule)."""
    word = "".join(c for c in name.lower() if c.isalnum())
    return word[:1].upper() + word[1:]


def live_options(plate: Plate, options: Options) -> Options:
    """The options of the TOP's pixel shader: each param live unless --live or --bake
    says otherwise, the rest baked at their values, as `forma port --live` writes it."""
    modes = param_modes(plate, options, "live")
    return replace(options, live=frozenset(n for n, m in modes.items() if m == "live"))


@memo.memoised("tdsetup")
def port(plate: Plate, options: Options | None = None) -> Port:
    """The script around the TD port's live text (emitted once, td/__init__.py)."""
    from . import port as pixel_port
    live = live_options(plate, options or Options())
    return Port(script(plate, live), pixel_port(plate, live).interface)


def emit(plate: Plate, options: Options | None = None) -> str:
    return port(plate, options).text


def script(plate: Plate, options: Options) -> str:
    """The setup script, for the TOP's options (live_options)."""
    prep = prepare(plate, options, BACKEND.default_mode)
    live = reached_params(plate, prep.reach, prep.modes, "live")
    timed = reads_time(prep.reach)
    images = reached_images(plate, prep.reach)
    name = plate.name
    lines = [py_comment(l) for l in [
        f"FORMA — PL. {plate.number} · {plate.title.upper()} — TouchDesigner setup",
        "Run it in TouchDesigner's textport (Dialogs > Textport), e.g.",
        f"    exec(open(r'/path/to/{name}.td.py', encoding='utf-8').read())",
        f"It builds, in WHERE, a Base COMP '{name}' holding a GLSL TOP whose pixel shader",
        f"({name}.td.glsl in its live form, embedded below: each param a uniform) goes in",
        "the TOP's own docked DAT, at the plate's card resolution in 32-bit float, and an",
        "Out TOP.",
        *(["u_t is wired to absTime.seconds."] if timed else []),
        *([f"Each param is a parameter on the COMP's '{TABLE['custom_page']}' page (its label,",
           "default and slider range; an int's range is a clamp too), bound to its uniform."]
          if live else []),
        *(["Its image inputs are the COMP's inputs, In TOPs wired to the GLSL TOP in order:"]
          + [f"    input {im.index}: {im.label}" for im in images] if images else []),
        generated_line(plate),
    ]]
    uniforms = ([("u_t", TABLE["time"])] if timed else []) + [
        (p.name, TABLE["bind"].format(par=par_name(p.name))) for p in live]
    lines += setup_head(plate, options, bool(uniforms), bool(images)) + build_network(name)
    for im in images:  # connected in order, so input i is sTD2DInputs[i]
        lines.append(f"inp = comp.create(inTOP, {py_string(TABLE['in'].format(n=im.index + 1))})")
        lines.append(f"top.inputConnectors[{im.index}].connect(inp)")
    if live:
        lines.append(f"page = comp.appendCustomPage({py_string(TABLE['custom_page'])})")
    for p in live:
        lines += custom_par(p, options)
    for i, (uniform, expr) in enumerate(uniforms):
        lines.append(f"bind(top, {i}, {py_string(uniform)}, {py_string(expr)})")
    lines.append("print('FORMA: built', comp.path, 'with', top.path)")
    return "\n".join(lines) + "\n"


def setup_head(plate: Plate, options: Options, binds: bool, inputs: bool = False) -> list[str]:
    vec_new, vec_old = TABLE["vector_new"], TABLE["vector_old"]
    seq = TABLE["vector_seq"]
    names = "op, baseCOMP, glslTOP, " + ("inTOP, " if inputs else "") + "outTOP"
    head = [
        f"from td import {names}  # TouchDesigner's own module",
        "",
        f"WHERE = {py_string(TABLE['where'])}  # the COMP to build in",
        f"PIXEL = {py_string(emit_port(plate, options))}",
        "",
        "",
    ]
    if not binds:
        return head
    return head + [
        "def bind(top, i, uniform, expression):",
        '    """Vectors page entry i: the uniform\'s name and its value by expression, growing',
        '    the sequence first; current builds name them vecN*, older ones uniname/valueN*."""',
        f"    if hasattr(top, 'seq') and hasattr(top.seq, {py_string(seq)}):",
        f"        block = getattr(top.seq, {py_string(seq)})",
        "        block.numBlocks = max(block.numBlocks, i + 1)",
        f"    if hasattr(top.par, {py_string(vec_new[0])}.format(i=i)):",
        f"        names, values = {py_string(vec_new[0])}, {py_string(vec_new[1])}",
        "    else:",
        f"        names, values = {py_string(vec_old[0])}, {py_string(vec_old[1])}",
        "    if not hasattr(top.par, names.format(i=i)):  # an older build's fixed entries",
        "        raise RuntimeError('this GLSL TOP has no Vectors entry %d for %s: bake some '",
        "                           'params (forma port --bake)' % (i, uniform))",
        "    getattr(top.par, names.format(i=i)).val = uniform",
        "    getattr(top.par, values.format(i=i)).expr = expression",
        "",
        "",
    ]


def build_network(name: str) -> list[str]:
    res = TABLE["resolution"]
    return [
        f"comp = op(WHERE).create(baseCOMP, {py_string(name)})",
        "top = comp.create(glslTOP, 'glsl1')",
        f"dat = top.par.{TABLE['pixel_par']}.eval()  # the TOP's own docked DAT",
        "dat.text = PIXEL",
        f"top.par.{res[0]} = {py_string(res[1])}",
        f"top.par.{res[2]} = 318",
        f"top.par.{res[3]} = 256",
        f"top.par.{TABLE['format'][0]} = {py_string(TABLE['format'][1])}",
        f"out = comp.create(outTOP, {py_string(TABLE['out'])})",
        "out.inputConnectors[0].connect(top)",
    ]


def custom_par(p, options: Options) -> list[str]:
    """The param's parameter: its label, default and slider range, and where its range
    is hard (TABLE["hard"]) the same range as a clamp."""
    kind = p.type.name
    num = (lambda v: str(int(v))) if kind == "int" else fmt_float
    value = num(options.values.get(p.name, p.default))
    lo, hi = num(p.min), num(p.max)
    append = TABLE["append"][kind]
    lines = [
        py_comment(f"{p.name}: {p.label}, live {lo} .. {hi}"),
        f"par = page.{append}({py_string(par_name(p.name))}, label={py_string(p.label)})[0]",
        f"par.default = {value}",
        f"par.val = {value}",
        "par.{}, par.{} = {}, {}".format(*TABLE["slider"], lo, hi),
    ]
    if kind in TABLE["hard"]:
        lines.append("par.{}, par.{} = {}, {}".format(*TABLE["clamp"][:2], lo, hi))
        lines.append("par.{} = par.{} = True".format(*TABLE["clamp"][2:]))
    return lines


def validate(text: str, file: str, plate=None, tools=None) -> None:
    """The script parses as Python, and, with tools.run_setup, runs against the fake td
    module in a subprocess (harness/setup_run.py); it is never run in this process."""
    import ast
    from ...errors import FormaError, Pos
    try:
        ast.parse(text, file)
    except SyntaxError as e:
        raise FormaError(f"the setup script is not Python: {e.msg}", file, Pos(e.lineno or 1, e.offset or 0))
    if tools is not None and tools.run_setup is not None:
        tools.run_setup(text, file)


BACKEND = Backend("tdsetup", "TouchDesigner setup script", ".td.py", "live", TABLE, emit,
                  validate, renders=False, port=port, follows="td")
