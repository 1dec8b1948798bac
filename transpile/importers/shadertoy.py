"""`forma import shadertoy FILE`: a Shadertoy image shader as a plate.

FILE is the image pass's code (`mainImage(out vec4, in vec2)`, what Shadertoy's editor
shows) or Shadertoy's JSON export of a shader (`{"Shader": {"info": …, "renderpass":
[…]}}`, as its API and its export give it), whose info gives the title, author and
address; every field is checked against transpile/schema/shadertoy.schema.json first.
One image pass is carried, after its Common tab when it has one (an export with Buffer
A–D is a chain: importers/shadertoy_passes.py); a sound or cube-map pass, or an iChannel
input other than a texture, is refused in one line naming what it is, and so is a cube
map read in code given alone. An error in an export's code is at its place in the JSON
file, naming the tab (formats.Embedded).

Shadertoy's inputs become the plate's own on the tree (INPUTS below); each declaration
that used one carries a comment saying which, so the plate reads as a person would
have written it.
"""
from __future__ import annotations

from pathlib import Path

from .. import ast as A
from ..errors import FormaError, Pos
from ..parser import parse
from ..passes import rename
from ..passes.base import Namer
from ..typecheck import check
from . import formats, source
from .mapping import (Mapper, annotate, licence_hint, refuse_own_uniforms, refuse_varyings,
                      run_first, thread_pixel, used_inputs)
from .plate_text import KIT_NAMES, Imported, ImportedImage, ImportedParam, header, missing

# Shadertoy's uniforms (shadertoy.com/howto, "Shader Inputs"), declared so the shader
# type-checks as Shadertoy compiles it; each maps to the plate's own.
DECLARED = """uniform vec3 iResolution;
uniform float iTime;
uniform float iGlobalTime;
uniform float iTimeDelta;
uniform float iFrameRate;
uniform int iFrame;
uniform vec4 iMouse;
uniform vec4 iDate;
uniform float iSampleRate;
uniform sampler2D iChannel0;
uniform sampler2D iChannel1;
uniform sampler2D iChannel2;
uniform sampler2D iChannel3;
uniform vec3 iChannelResolution[4];
uniform float iChannelTime[4];
"""
CHANNELS = ("iChannel0", "iChannel1", "iChannel2", "iChannel3")
# name -> (the plate's expression, why): a still plate has a time but no frames, no
# pointer but its params, no clock.
INPUTS = {
    "iResolution": ("vec3(u_res, 1.0)", "iResolution is vec3(u_res, 1.0): the canvas in pixels"),
    "iTime": ("u_t", "iTime is u_t, the plate's seconds"),
    "iGlobalTime": ("u_t", "iGlobalTime (Shadertoy's old iTime) is u_t"),
    "iTimeDelta": ("1.0 / 60.0", "iTimeDelta is a frame at 60 fps"),
    "iFrameRate": ("60.0", "iFrameRate is 60"),
    "iFrame": ("int(floor(u_t * 60.0))", "iFrame counts 60 a second of u_t"),
    "iMouse": ("vec4(p_mouse_x, p_mouse_y, 0.0, 0.0)",
               "iMouse is the params p_mouse_x, p_mouse_y, the button up"),
    "iDate": ("vec4(0.0, 0.0, 0.0, u_t)", "iDate is 0.0.0 and u_t seconds: a plate has no clock"),
    "iSampleRate": ("44100.0", "iSampleRate is 44100"),
}
RESOLUTION_WHY = "iChannelResolution[k] is channel k's size, from textureSize"
# the swizzles of those that read as the plate's own names, so the code stays plain
SWIZZLES = {
    "iResolution": {"xy": "u_res", "x": "u_res.x", "y": "u_res.y", "yx": "u_res.yx", "z": "1.0"},
    "iMouse": {"xy": "vec2(p_mouse_x, p_mouse_y)", "x": "p_mouse_x", "y": "p_mouse_y",
               "zw": "vec2(0.0)", "z": "0.0", "w": "0.0"},
}
MOUSE = [ImportedParam(n, "float", {"LABEL": f"iMouse.{a}: the pointer, pixels from the "
                                              f"{'left' if a == 'x' else 'bottom'}",
                                     "DEFAULT": 0, "MIN": 0, "MAX": 4096},
                       f"Shadertoy's iMouse.{a}; 0 is where Shadertoy starts")
         for n, a in (("p_mouse_x", "x"), ("p_mouse_y", "y"))]
NOT_CARRIED = {"iChannelTime": "iChannelTime (a channel's playback time: a plate's images are stills)"}
ENTRY_HEAD = """// Shadertoy's entry point, called as Shadertoy calls it: fragCoord in pixels from the
// bottom-left, at the pixel centre (the plate's uv runs y-down). uv is a pixel centre on
// every path, so floor() + 0.5 gives Shadertoy's gl_FragCoord to the bit, where uv times
// u_res alone can round a hash's input to a neighbouring float.
vec3 plate(vec2 uv){
    vec2 fragCoord = floor(vec2(uv.x, 1.0 - uv.y) * u_res) + 0.5;
    vec4 colour = vec4(0.0, 0.0, 0.0, 1.0);
"""
ENTRY_TAIL = """    return colour.rgb;
}
"""
ENTRY = ENTRY_HEAD + "    mainImage(colour, fragCoord);\n" + ENTRY_TAIL
# gl_FragCoord read outside the entry (a helper's, or mainImage's own): a parameter of each
# function that reads it (mapping.thread_pixel), which the entry gives as Shadertoy has it
# at the pixel: fragCoord, z 0 and w 1 as the ISF and GLSL Sandbox imports give it
PIXEL_PARAMS = (("st_FragCoord", "vec4"),)
ENTRY_PIXEL = ENTRY_HEAD + "    mainImage(colour, fragCoord, vec4(fragCoord, 0.0, 1.0));\n" + ENTRY_TAIL


def read(path: Path) -> tuple[str, dict, list]:
    """(the image pass's code, Common's first, what the export says of the shader,
    [Note]); info["channels"] is the image pass's texture inputs, {channel: what
    Shadertoy bound there}, info["common"] the Common tab's lines, info["placed"] each
    tab's code as it stands in the file (formats.Embedded) and info["filters"] {channel:
    (filter, Pos)} for a texture the export filters other than linear."""
    text, notes = source.read(path)
    if path.suffix.lower() != ".json":
        return text, {}, notes
    # the multipass import's checks of passes and channels, so both say the same words
    from .shadertoy_passes import channels_of, output_ids, pass_hosts
    file = str(path)
    doc, where = formats.load(text, file, "shadertoy", "a Shadertoy export")
    top = ("Shader",) if "Shader" in doc else ()
    shader = doc["Shader"] if top else doc
    info, passes = shader.get("info", {}), shader["renderpass"]
    found = pass_hosts(passes, file, where, top)  # no buffer here (is_multipass): the Image alone
    (i,) = found
    _, channels = channels_of(passes[i], "Image", output_ids(passes, found), [i], found, file,
                              where(*top, "renderpass", i))
    filters = {inp["channel"]: (inp["sampler"]["filter"],
                                where(*top, "renderpass", i, "inputs", k, "sampler", "filter"))
               for k, inp in enumerate(passes[i].get("inputs") or [])
               if (inp.get("sampler") or {}).get("filter", "linear") != "linear"}
    placed = {"image": where.code(file, "Image", *top, "renderpass", i, "code")}
    c = next((k for k, p in enumerate(passes) if p["type"] == "common"), None)
    if c is not None:
        placed["common"] = where.code(file, "Common", *top, "renderpass", c, "code")
    common = passes[c]["code"] if c is not None else ""
    return with_common(common, passes[i]["code"]), dict(info, channels=channels, common=common,
                                                        placed=placed, filters=filters), notes


def with_common(common: str, image: str, what: str = "image pass") -> str:
    """Shadertoy's Common tab is compiled before each pass: the image pass (or `what`
    pass) follows it, its lines numbered from 1 again (#line) so an error points where
    its tab says."""
    if not common:
        return image
    return (f"// Shadertoy's Common tab, which Shadertoy compiles before the {what}\n{common}\n"
            f"// Shadertoy's {what}\n{image}")


def mapped(decls: list, table: dict = INPUTS) -> dict:
    """Shadertoy's inputs replaced by the plate's own; {declaration: [why, ...]}."""
    def resolution(e):
        k = _channel_resolution(e)
        return None if k is None else ("iChannelResolution",
                                       f"vec3(vec2(textureSize(iChannel{k}, 0)), 1.0)",
                                       RESOLUTION_WHY)
    return Mapper(table, SWIZZLES, resolution).map(decls)


def _channel_resolution(e) -> int | None:
    """k for iChannelResolution[k] with a literal k (the checker resolved the name)."""
    if isinstance(e, A.Index) and isinstance(e.base, A.Ident) \
            and getattr(e.base.sym, "name", None) == "iChannelResolution" \
            and getattr(e.base.sym, "kind", None) == "uniform" \
            and isinstance(e.index, A.Literal) and e.index.kind == "int":
        return int(e.index.text)
    return None


def refuse_unmapped(unit: A.Unit, file: str, code: str) -> None:
    """What has no counterpart in a plate, and iChannelResolution other than [0..3]."""
    for n in unit.walk():
        if isinstance(n, A.Ident) and n.name in NOT_CARRIED:
            raise FormaError(f"{NOT_CARRIED[n.name]} is not carried", file, n.pos, code)
        if isinstance(n, A.Index) and isinstance(n.base, A.Ident) \
                and n.base.name == "iChannelResolution" and _channel_resolution(n) is None:
            raise FormaError("iChannelResolution[i] with an index that is not a literal 0..3 "
                             "is not carried", file, n.base.pos, code)
        if isinstance(n, A.Ident) and n.name == "iChannelResolution" and not any(
                isinstance(m, A.Index) and m.base is n for m in unit.walk()):
            raise FormaError("iChannelResolution as a whole array is not carried: index it",
                             file, n.pos, code)


# What Shadertoy's prefix to every shader defines besides its uniforms and precisions:
# HW_PERFORMANCE, 1 on a desktop and 0 on a low-end device; a plate's ports run on desktops.
PREFIX = ("// Shadertoy's prefix defines HW_PERFORMANCE: 1 on a desktop (0 on a low-end device)\n"
          "#define HW_PERFORMANCE 1\n#line 1\n")


def with_prefix(code: str) -> str:
    """The code after Shadertoy's HW_PERFORMANCE, where it names it (a word it may use
    in #if as in code; added only then, so other plates gain no constant)."""
    return PREFIX + code if "HW_PERFORMANCE" in code else code


def before_image(code: str, info: dict) -> int:
    """How many lines of the code forma put before the image pass's first."""
    lines = PREFIX.count("\n") if "HW_PERFORMANCE" in code else 0
    # Common is after a comment line, and the image pass after another
    return lines + (info["common"].count("\n") + 3 if info.get("common") else 0)


def shift(unit: A.Unit, n: int) -> None:
    """Every position n lines up: each line the image pass's own (the prefix and the
    Common tab above it at line 0 or less)."""
    for node in unit.walk():
        if node.pos is not None:
            node.pos = Pos(node.pos.line - n, node.pos.col)
        for c in getattr(node, "comments", []):
            c.pos = Pos(c.pos.line - n, c.pos.col)
    for c in unit.end_comments:
        c.pos = Pos(c.pos.line - n, c.pos.col)


def relocated(e: FormaError, n: int, file: str, info: dict) -> FormaError:
    """An error at its line in the image pass, or in the Common tab (parse's errors
    count the lines of the text parsed: n more than the image pass's); in a JSON export,
    at that line's place in the file, naming the tab (info["placed"])."""
    placed = info.get("placed") or {}
    if e.file not in (None, file) or (e.pos is None and "image" not in placed):
        return e
    if e.pos is None:
        return placed["image"].error(e.message, None)
    common = info.get("common") or ""
    line = e.pos.line - n
    above = common.count("\n") + 2  # Common's lines and the comment before the image pass
    if line < 1 and common and line + above >= 1:
        pos = Pos(line + above, e.pos.col)
        if "common" in placed:
            return placed["common"].error(e.message, pos)
        return FormaError(e.message, f"{file} (Common tab)", pos, common)
    pos = Pos(max(line, 1), e.pos.col)
    if "image" in placed:
        return placed["image"].error(e.message, pos)
    return FormaError(e.message, file, pos, e.source)


def placed(file: str, info: dict):
    """line -> "FILE:LINE" where a line of the tree is in the file (in_pass's place)."""
    at = in_pass(info, file)

    def place(line: int) -> str:
        e = at("", Pos(line, 1))
        return f"{e.file}:{e.pos.line}"
    return place


CUBE = ("and cube maps are not carried: a plate's image inputs are 2D images (a JSON export's "
        "cubemap channel is refused alike)")
CUBE_READS = {"texture", "textureLod", "textureGrad"}


def cube_map(e: FormaError, code: str) -> FormaError:
    """A parse error at a samplerCube, said as what it is: the front end knows only that
    the word is no type it carries."""
    from ..lexer import Lexer
    try:
        toks = Lexer(code).tokenize()
    except FormaError:
        return e
    if any(t.text == "samplerCube" and t.pos == e.pos for t in toks):
        return FormaError(f"samplerCube is a cube map, {CUBE}", e.file, e.pos, e.source)
    return e


def cube_read(e: FormaError, unit: A.Unit) -> FormaError:
    """A type error at a texture read of an iChannel at a vec3 direction, Shadertoy's read
    of a cube map, said as what it is (the channels are declared sampler2D here, so the
    type checker finds only no overload for it)."""
    for n in unit.walk():
        if isinstance(n, A.Call) and n.pos == e.pos and n.name in CUBE_READS \
                and len(n.args) > 1 and isinstance(n.args[0], A.Ident) \
                and n.args[0].name in CHANNELS and str(getattr(n.args[1], "ty", "")) == "vec3":
            return FormaError(f"{n.name}({n.args[0].name}, vec3) reads a cube map, {CUBE}",
                              e.file, e.pos, e.source)
    return e


def filter_notes(unit: A.Unit, info: dict, file: str) -> list:
    """A note, at the export's filter, for each texture channel the export filters nearest
    or mipmap and the shader reads filtered: a plate's image input has no filter of its own
    but bilinear (docs/plates-and-kit.md, "Image inputs"), so the picture is the one
    bilinear reads give. (A chain's buffer so filtered is refused: shadertoy_passes.)"""
    from .passes_alpha import filtered_read
    out = []
    for k, (f, pos) in sorted(info.get("filters", {}).items()):
        read = filtered_read(unit.decls, f"iChannel{k}")
        if read is None:  # read by texelFetch or textureSize alone: whole pixels, as Shadertoy's
            continue
        where = f" at Image line {read.pos.line}:{read.pos.col}" \
            if read.pos and read.pos.line > 0 else ""
        out.append(source.Note(file, pos, f"iChannel{k}'s filter {f} is not carried: a plate's "
                               "image input is read bilinear" + (", without mipmaps" if f ==
                                                                 "mipmap" else "")
                               + f", and so is the {read.name}(){where} (texelFetch() reads a "
                               "pixel unfiltered)"))
    return out


def in_pass(info: dict, file: str):
    """(message, pos in the pass's tree) -> the error at its place, as relocated puts it."""
    return lambda message, pos: relocated(FormaError(message, pos=pos), 0, file, info)


def import_shader(path: Path, name: str, given: dict, pre: tuple | None = None,
                  table: dict = INPUTS) -> Imported:
    """`pre`: (code, info, notes) of one pass of a multipass export (importers/
    shadertoy_passes.py), else read from the file; `table`: Shadertoy's inputs mapped."""
    code, info, notes = pre or read(path)
    file = str(path)
    try:
        source.refuse_other_kind(code, file, "shadertoy")
    except FormaError as e:  # of the whole tab: at its first line
        raise relocated(FormaError(e.message, pos=Pos(1, 1)), 0, file, info)
    if not source.defines(code, "mainImage") and source.defines(code, "main"):
        raise relocated(FormaError(
            "no mainImage(out vec4, in vec2): not a Shadertoy image shader; it has a main(), as "
            "GLSL Sandbox's (`forma import glslsandbox`) and ISF's (`forma import isf`) do",
            pos=Pos(1, 0)), 0, file, info)
    image = code[len(with_common(info["common"], "", info.get("what", "image pass"))):] \
        if info.get("common") else code
    n = before_image(with_prefix(code), info)
    try:
        unit = parse(with_prefix(code))
    except FormaError as e:  # at the line of the text parsed: the image pass's, or Common's
        raise relocated(cube_map(e, with_prefix(code)), n, file, info).located(file, image)
    shift(unit, n)
    try:
        prelude = parse(DECLARED).decls
        for d in prelude:
            d.pos = Pos(0, 0)
        refuse_own_uniforms(unit.decls, file, image, "Shadertoy")
        refuse_varyings(unit.decls, file, image, "Shadertoy")
        check(A.Unit(prelude + unit.decls))
        refuse_unmapped(unit, file, image)
    except FormaError as e:  # the tree's lines are the image pass's already
        raise relocated(cube_read(e, unit), 0, file, info).located(file, image)
    notes = notes + filter_notes(unit, info, file)
    if not any(isinstance(d, A.FunctionDef) and d.name == "mainImage" and d.body is not None
               for d in unit.decls):
        raise FormaError("no mainImage(out vec4, in vec2): not a Shadertoy image shader", file,
                         Pos(1, 0), image)
    try:
        run_first(unit, next(d for d in unit.decls if isinstance(d, A.FunctionDef)
                             and d.name == "mainImage" and d.body is not None))
    except FormaError as e:  # at the image pass's line, as the checks above
        raise relocated(e, 0, file, info).located(file, image)
    used = used_inputs(unit.decls, table)
    reserved = KIT_NAMES | ({"p_mouse_x", "p_mouse_y"} if "iMouse" in used else set())
    if any(isinstance(d, A.VarDecl) and any(x.name == "fragColor" for x in d.declarators)
           for d in unit.decls):
        reserved.add("fragColor")  # the kit's main() declares its output so, after all else
    reserved.add(PIXEL_PARAMS[0][0])
    renamed = rename.run(unit.decls, reserved, Namer(prelude + unit.decls))
    annotate(unit.decls, mapped(unit.decls, table), renamed)
    entry = pixel_entry(unit)
    said = found(info, name)
    return Imported(name=name, header=header("Shadertoy", given, said, path,
                                             draws=3 if "iMouse" in used else 1),
                    params=MOUSE if "iMouse" in used else [], decls=unit.decls,
                    images=channels(unit, info.get("channels", {})),
                    intro=[f"The shader as imported from Shadertoy (forma import shadertoy "
                           f"{path.name}); Shadertoy's inputs mapped to the plate's own, as the "
                           "comment at each declaration says."
                           + (" Its Common tab comes first, as Shadertoy compiles it."
                              if info.get("common") else "")],
                    entry=entry, notes=missing(given, said, licence_hint(unit, file,
                                                                        placed(file, info))),
                    source_notes=notes,
                    # Shadertoy's own prefix to every shader declares highp ints
                    precisions=["precision highp int;"])


def pixel_entry(unit: A.Unit) -> str:
    """ENTRY, where gl_FragCoord is read outside it: each read a parameter's, threaded
    from mainImage (a pixelwise kernel and a WGSL helper have no gl_FragCoord)."""
    for n in unit.walk():
        if isinstance(n, A.Ident) and n.name == "gl_FragCoord":
            n.name, n.sym = PIXEL_PARAMS[0][0], None
    given = thread_pixel(unit, PIXEL_PARAMS)
    return ENTRY_PIXEL if "mainImage" in given else ENTRY


def channels(unit: A.Unit, bound: dict) -> list:
    """The iChannels the shader reads, in channel order, as the plate's image inputs
    (iChannelResolution[k] reads channel k's size)."""
    read = set()
    for n in unit.walk():
        if isinstance(n, A.Ident) and n.name in CHANNELS and getattr(n.sym, "kind", None) == "uniform":
            read.add(int(n.name[-1]))
        k = _channel_resolution(n)
        if k is not None:
            read.add(k)
    out = []
    for k in sorted(read):
        what = bound.get(k, {})
        src = what.get("forma_pass") or what.get("src") or what.get("filepath")
        label = f"Shadertoy's iChannel{k}" + (f" ({src})" if src else "")
        # Shadertoy's texture channels repeat unless set to clamp; the export says which
        wrap = (what.get("sampler") or {}).get("wrap", "repeat")
        wrap = "clamp" if wrap == "clamp" else "repeat"
        f = (what.get("sampler") or {}).get("filter", "linear")
        why = (f"Shadertoy's iChannel{k}, "
               + ("a pass's output" if what.get("forma_pass") else "an image")
               + ", read bilinear" + ("" if f == "linear" else f" (not {f}: a plate's image "
                                      "input has no other filter)") + " and "
               + ("clamped to the edge" if wrap == "clamp" else "repeating")
               + (" as its export says" if what.get("sampler") else ", Shadertoy's default"))
        out.append(ImportedImage(f"iChannel{k}", {"LABEL": label, "WRAP": wrap}, why))
    return out


def found(info: dict, name: str) -> dict:
    """What the export says of the shader, in the header's terms."""
    return {"title": info.get("name") or name, "credit": info.get("username"),
            "source": f"https://www.shadertoy.com/view/{info['id']}" if info.get("id") else None,
            "description": info.get("description")}
