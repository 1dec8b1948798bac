"""`forma import isf FILE.fs`: an ISF (Interactive Shader Format) fragment shader as a plate.

ISF is GLSL after a JSON header (docs.isf.video): INPUTS declare uniforms with their
metadata, a host declares RENDERSIZE, TIME, TIMEDELTA, DATE, FRAMEINDEX, PASSINDEX and
the varying isf_FragNormCoord, and reads images through IMG_PIXEL, IMG_NORM_PIXEL,
IMG_THIS_PIXEL, IMG_THIS_NORM_PIXEL and IMG_SIZE. One pass is carried here; PASSES
with a second pass or a target buffer are a multipass plate (importers/isf_passes.py,
which imports each pass through this); IMPORTED images, and event and audio inputs are
refused in one line.

The shader becomes a plate on the tree: each INPUT a param (its LABEL, DEFAULT, MIN and
MAX as they are; a color's four components and a point2D's two as a param each, a bool
as an int 0..1, a long as an int over its VALUES) or an image input; the built-ins the
plate's own (TIME is u_t, RENDERSIZE u_res); main() a function `isf_main` of the pixel
that returns what it wrote to gl_FragColor, which plate() calls. ISF hosts compile
desktop GLSL, whose implicit int-to-float conversions are written out (desktop.py).
"""
from __future__ import annotations

from pathlib import Path

from .. import ast as A
from ..errors import FormaError, Pos
from ..lexer import Comment
from ..parser import parse
from ..passes import rename
from ..passes.base import Namer
from . import desktop, formats, source
from .mapping import (Mapper, annotate, licence_hint, refuse_own_uniforms, refuse_varyings,
                      run_first, thread_pixel)
from .plate_text import (KIT_NAMES, Imported, ImportedImage, ImportedParam, expression, header,
                         missing)

BUILTINS = """uniform vec2 RENDERSIZE;
uniform float TIME;
uniform float TIMEDELTA;
uniform vec4 DATE;
uniform int FRAMEINDEX;
uniform int PASSINDEX;
"""
INPUTS = {
    "RENDERSIZE": ("u_res", "RENDERSIZE is u_res, the canvas in pixels"),
    "TIME": ("u_t", "TIME is u_t, the plate's seconds"),
    "TIMEDELTA": ("1.0 / 60.0", "TIMEDELTA is a frame at 60 fps"),
    "FRAMEINDEX": ("int(floor(u_t * 60.0))", "FRAMEINDEX counts 60 a second of u_t"),
    "DATE": ("vec4(0.0, 0.0, 0.0, u_t)", "DATE is 0.0.0 and u_t seconds: a plate has no clock"),
    "PASSINDEX": ("0", "PASSINDEX is 0: one pass"),
}
# ISF's image functions (ISF spec, "ISF built-in functions"), as GLSL ES 3.00 reads them:
# pixel coordinates from the bottom-left, normalised ones 0..1, the image upright.
IMAGE_CALLS = {
    "IMG_NORM_PIXEL": "texture(A0, A1)",
    "IMG_PIXEL": "texture(A0, A1 / vec2(textureSize(A0, 0)))",
    "IMG_THIS_NORM_PIXEL": "texture(A0, isf_FragNormCoord)",
    "IMG_THIS_PIXEL": "texture(A0, isf_FragNormCoord)",
    "IMG_SIZE": "vec2(textureSize(A0, 0))",
}
PIXEL = {"gl_FragColor": "isf_FragColor", "isf_FragNormCoord": "isf_FragNormCoord",
         "gl_FragCoord": "isf_FragCoord", "texture2D": "texture"}
ENTRY = """// ISF's main(), called as an ISF host calls it: isf_FragNormCoord runs 0..1 from the
// bottom-left and gl_FragCoord stands at the pixel's centre (the plate's uv runs
// y-down; uv is a pixel centre on every path, so floor() + 0.5 is the host's to the bit).
vec3 plate(vec2 uv){
    vec2 fc = floor(vec2(uv.x, 1.0 - uv.y) * u_res) + 0.5;
    return isf_main(fc / u_res, vec4(fc, 0.0, 1.0)).rgb;
}
"""
REFUSED_TYPES = {"event": "an event input (a trigger: a plate is a still)",
                 "audio": "an audio input", "audioFFT": "an audio input"}


def split(text: str, file: str) -> tuple:
    """(the ISF JSON header, valid against transpile/schema/isf.schema.json, and a
    function of a JSON path giving its Pos); the file is parsed whole, its header
    comment dropped."""
    start = text.find("/*")
    end = text.find("*/", start + 2)
    if start < 0 or end < 0 or not text[start + 2:].lstrip().startswith("{") \
            or text[:start].strip():
        source.refuse_other_kind(text, file, "isf")
        raise FormaError("not an ISF shader: no /*{ ... }*/ JSON header", file, Pos(1, 1), text)
    return formats.load(text, file, "isf", "the ISF header", start + 2, end)


def refuse_header(head: dict, file: str, at) -> None:
    passes = head.get("PASSES") or []
    if len(passes) > 1 or any(p.get("TARGET") or p.get("PERSISTENT") for p in passes):
        raise FormaError(f"this ISF shader has {len(passes)} PASSES: forma imports one pass "
                         "(multipass is not carried)", file, at("PASSES"))
    if head.get("IMPORTED"):
        raise FormaError("this ISF shader IMPORTs images from files: give them as image inputs "
                         "instead (not carried)", file, at("IMPORTED"))
    for k, i in enumerate(head.get("INPUTS", [])):
        if i["TYPE"] in REFUSED_TYPES:
            raise FormaError(f"INPUT '{i['NAME']}' is {REFUSED_TYPES[i['TYPE']]}: not carried",
                             file, at("INPUTS", k, "TYPE"))


def declarations(inputs: list) -> str:
    """Each INPUT as ISF's host declares it, so the shader type-checks as it compiles."""
    kinds = {"float": "float", "long": "int", "bool": "bool", "color": "vec4",
             "point2D": "vec2", "image": "sampler2D"}
    return "".join(f"uniform {kinds[i['TYPE']]} {i['NAME']};\n" for i in inputs)


def number_list(value, n: int, fallback: list) -> list:
    if isinstance(value, list) and len(value) >= n:
        return [float(v) for v in value[:n]]
    return list(fallback)


HOST_NAMES = set(INPUTS) | set(PIXEL.values()) | {"isf_main", "isf_FragColor", "main"}


def param_names(i: dict) -> list:
    """The names an INPUT takes in the plate: its own, or a param's per component."""
    parts = {"color": "rgba", "point2D": "xy"}.get(i["TYPE"])
    return [f"{i['NAME']}_{c}" for c in parts] if parts else [i["NAME"]]


def refuse_names(inputs: list, at, file: str) -> None:
    """An INPUT's NAME that cannot be a uniform of the plate, refused at it: a GLSL word,
    a reserved name (gl_, __), one of the kit's or ISF's own, or a name taken twice (a
    color's and a point2D's params are NAME_r…, NAME_x…)."""
    seen: dict = {}
    for k, i in enumerate(inputs):
        name, pos = i["NAME"], at("INPUTS", k, "NAME")
        why = None
        if name.startswith("gl_") or "__" in name:
            why = "a name GLSL reserves (gl_, __)"
        elif name in KIT_NAMES or name in HOST_NAMES:
            why = "a name of the plate's kit or of ISF's own"
        else:
            try:
                ok = [getattr(x, "name", None) for d in parse(f"uniform float {name};").decls
                      for x in getattr(d, "declarators", [])] == [name]
            except FormaError:
                ok = False
            why = None if ok else "a word of GLSL, not a name"
        for n in [] if why else param_names(i) + ([name] if name not in param_names(i) else []):
            if n in seen:
                why = f"'{n}' is taken by INPUT '{seen[n]}'"
            seen[n] = name
        if why:
            raise FormaError(f"INPUT '{name}' cannot be a uniform of the plate: {why}", file, pos)


def params_of(inputs: list, at, file: str) -> tuple[list, list, dict]:
    """(params, images, {input: (expression, why)}) for the INPUTS; a range that is
    empty is refused at its MIN, one that leaves out its DEFAULT widened to hold it."""
    params, images, table = [], [], {}
    for k, i in enumerate(inputs):
        refuse_empty_range(i, at("INPUTS", k, "MIN"), file)
        name, kind, label = i["NAME"], i["TYPE"], i.get("LABEL") or i["NAME"]
        if kind == "image":
            images.append(ImportedImage(name, {"LABEL": label}, f"ISF image input '{name}'"))
        elif kind == "float":
            d = float(i.get("DEFAULT", 0.0))
            lo, hi = float(i.get("MIN", min(0.0, d))), float(i.get("MAX", max(1.0, d)))
            lo, hi = min(lo, d), max(hi, d)
            params.append(ImportedParam(name, "float", meta(label, d, lo, hi), f"ISF float '{name}'"))
        elif kind in ("long", "bool"):
            values = [int(v) for v in i.get("VALUES", [])] or ([0, 1] if kind == "bool" else [])
            d = int(bool(i.get("DEFAULT", 0))) if kind == "bool" else int(i.get("DEFAULT", values[0] if values else 0))
            lo = min(values) if values else int(i.get("MIN", min(0, d)))
            hi = max(values) if values else int(i.get("MAX", max(1, d)))
            lo, hi = min(lo, d), max(hi, d)
            menu = i.get("LABELS") or []
            if kind == "long" and values and len(menu) == len(values):
                # a long is a host's menu: its LABELS say what each value means, and a
                # plate's int param is a slider, so its label carries them (Pixellate.fs's
                # shape: 0 Square, 1 Rectangle)
                label += ": " + ", ".join(f"{v} {n}" for v, n in zip(values, menu))
            params.append(ImportedParam(name, "int", meta(label, d, lo, hi),
                                        f"ISF {kind} '{name}'" + (", 0 or 1" if kind == "bool" else "")))
            if kind == "bool":
                table[name] = (f"{name} != 0", f"{name} is the int param {name}, 0 or 1")
        else:  # color, point2D: a param per component
            parts = "rgba" if kind == "color" else "xy"
            d = number_list(i.get("DEFAULT"), len(parts), [0.0] * len(parts))
            unit = kind == "color" or all(0.0 <= v <= 1.0 for v in d)
            lo = number_list(i.get("MIN"), len(parts), [0.0] * len(parts))
            hi = number_list(i.get("MAX"), len(parts), [1.0 if unit else 4096.0] * len(parts))
            names = [f"{name}_{c}" for c in parts]
            for n, c, dv, l, h in zip(names, parts, d, lo, hi):
                params.append(ImportedParam(n, "float", meta(f"{label} {c}", dv, min(l, dv), max(h, dv)),
                                            f"ISF {kind} '{name}', its {c}"))
            ctor = "vec4" if kind == "color" else "vec2"
            table[name] = (f"{ctor}({', '.join(names)})",
                           f"{name} is the params {', '.join(names)}")
    return params, images, table


def refuse_empty_range(i: dict, pos: Pos, file: str) -> None:
    lo, hi = i.get("MIN"), i.get("MAX")
    if isinstance(lo, list) and isinstance(hi, list):
        bad = any(a > b for a, b in zip(lo, hi))
    else:
        bad = isinstance(lo, (int, float)) and isinstance(hi, (int, float)) and lo > hi
    if bad:
        raise FormaError(f"INPUT '{i['NAME']}': its MIN {lo} is above its MAX {hi}", file, pos)


def meta(label: str, default, lo, hi) -> dict:
    return {"LABEL": label, "DEFAULT": default, "MIN": lo, "MAX": hi}


PIXEL_PARAMS = (("isf_FragNormCoord", "vec2"), ("isf_FragCoord", "vec4"))


def pixel_names(unit: A.Unit, file: str, code: str, host: str = "an ISF") -> None:
    """gl_FragColor, gl_FragCoord, isf_FragNormCoord and texture2D by the names ISF's
    GLSL gives them (none can be a variable of the shader's own: gl_ is reserved), and
    the IMG_ functions as GLSL ES reads images. gl_FragColor is main()'s alone."""
    main = next((d for d in unit.decls if isinstance(d, A.FunctionDef) and d.name == "main"
                 and d.body is not None), None)
    if main is None:
        raise FormaError(f"no main(): not {host} fragment shader", file, Pos(1, 1), code)
    for d in unit.decls:
        for n in d.walk():
            if isinstance(n, A.Ident) and n.name in PIXEL and n.name != "texture2D":
                if d is not main and n.name == "gl_FragColor":
                    raise FormaError("gl_FragColor written outside main() is not carried: "
                                     "return the colour to main()", file, n.pos, code)
                n.name = PIXEL[n.name]
            if isinstance(n, A.Call) and n.name == "texture2D":
                n.name = "texture"
    thread_pixel(unit, PIXEL_PARAMS, main)


def alpha_note(unit: A.Unit, file: str):
    """A note at the first write to gl_FragColor whose alpha may be other than 1 (after
    pixel_names: isf_FragColor): a plate draws RGB, every port writing alpha 1, so an ISF
    host's alpha (a generator's transparency, a filter's matte) is dropped; or None."""
    from .passes_alpha import alpha_write
    from .source import Note
    at = alpha_write(unit.decls, lambda n: isinstance(n, A.Ident) and n.name == "isf_FragColor")
    if at is None:
        return None
    return Note(file, at.pos, "gl_FragColor's alpha here may be other than 1, and it is dropped: "
                              "a plate draws RGB, every port writing alpha 1")


class ImageCalls(Mapper):
    """IMG_PIXEL(img, p) and its kin as texture() and textureSize() (IMAGE_CALLS): the
    template's A0, A1 stand for the call's own argument trees."""

    def __init__(self):
        super().__init__({}, {})

    def before(self, e):
        if not (isinstance(e, A.Call) and e.name in IMAGE_CALLS):
            return e
        out = substitute(expression(IMAGE_CALLS[e.name]), e.args)
        out.pos = e.pos
        return out


def substitute(template: A.Expr, args: list) -> A.Expr:
    """The template with each identifier A<i> replaced by a copy of argument i."""
    import copy
    from dataclasses import fields

    def sub(node):
        if isinstance(node, A.Ident) and node.name[:1] == "A" and node.name[1:].isdigit():
            return copy.deepcopy(args[int(node.name[1:])])
        for f in fields(node):
            v = getattr(node, f.name)
            if isinstance(v, A.Expr):
                setattr(node, f.name, sub(v))
            elif isinstance(v, list):
                setattr(node, f.name, [sub(x) if isinstance(x, A.Expr) else x for x in v])
        return node
    return sub(template)


def entry_function(unit: A.Unit, host: str = "ISF") -> None:
    """main() as vec4 isf_main(vec2 isf_FragNormCoord, vec4 isf_FragCoord), returning
    what it wrote to gl_FragColor (isf_FragColor, 0 until written)."""
    main = next(d for d in unit.decls if isinstance(d, A.FunctionDef) and d.name == "main")
    shape = parse("vec4 isf_main(vec2 isf_FragNormCoord, vec4 isf_FragCoord) {\n"
                  "    vec4 isf_FragColor = vec4(0.0);\n    return isf_FragColor;\n}\n").decls[0]
    for n in main.body.walk():
        if isinstance(n, A.Return):
            n.value = A.Ident("isf_FragColor", pos=n.pos)
    main.ret, main.name, main.params = shape.ret, shape.name, shape.params
    main.body.stmts = [shape.body.stmts[0], *main.body.stmts, shape.body.stmts[1]]
    main.comments = list(main.comments) + [Comment(
        f"// forma import: {host}'s main() of the pixel; gl_FragColor is isf_FragColor, which it "
        "returns", Pos(0, 1), True, False)]


def entry(unit: A.Unit) -> A.FunctionDef:
    """The function of the pixel entry_function made of main()."""
    return next(d for d in unit.decls if isinstance(d, A.FunctionDef) and d.name == "isf_main")


def import_shader(path: Path, name: str, given: dict, pass_index: int | None = None,
                  targets: tuple = ()) -> Imported:
    """`pass_index`: pass k of the shader's PASSES (importers/isf_passes.py), PASSINDEX
    k, its `targets` (the passes' TARGET buffers) read as image inputs after its own."""
    file = str(path)
    text, notes = source.read(path)
    head, at = split(text, file)
    if pass_index is None:
        refuse_header(head, file, at)
    else:
        refuse_header(dict(head, PASSES=[]), file, at)
    inputs = head.get("INPUTS", [])
    refuse_names(inputs, at, file)
    params, images, table = params_of(inputs, at, file)
    try:
        unit = parse(text)
        for d in unit.decls:  # the ISF header is the plate's now
            d.comments = [c for c in d.comments if not c.text.startswith("/*{")]
        refuse_own_uniforms(unit.decls, file, text, "an ISF host")
        refuse_varyings(unit.decls, file, text, "an ISF host")
        pixel_names(unit, file, text)
        last = pass_index is None or pass_index == len(head.get("PASSES") or [None]) - 1
        notes += [n for n in [alpha_note(unit, file)] if n and last]  # the output's own
        ImageCalls().map(unit.decls)
        entry_function(unit)
        prelude = parse(BUILTINS + declarations(inputs)
                        + "".join(f"uniform sampler2D {t};\n" for t in targets)).decls
        checker = desktop.DesktopChecker().unit(A.Unit(prelude + unit.decls))
        run_first(unit, entry(unit))  # a file-scope initialiser no constant: as the host runs it
    except FormaError as e:
        raise e.located(file, text)
    table = dict(INPUTS, **table)
    if pass_index is not None:  # frames stand at u_t = f / 60: FRAMEINDEX to the nearest
        table.update(PASSINDEX=(str(pass_index), f"PASSINDEX is {pass_index}: this pass"),
                     FRAMEINDEX=("int(floor(u_t * 60.0 + 0.5))",
                                 "FRAMEINDEX is u_t times 60, to the nearest frame"))
        images = images + [ImportedImage(t, {"LABEL": f"ISF's pass target {t}", "WRAP": "clamp"},
                                         f"the pass target {t}, a buffer of the shader's PASSES")
                           for t in targets]
    reserved = KIT_NAMES | {p.name for p in params if p.name not in {i["NAME"] for i in inputs}}
    renamed = rename.run(unit.decls, reserved, Namer(prelude + unit.decls))
    changed = Mapper(table, {"RENDERSIZE": {"x": "u_res.x", "y": "u_res.y"}}).map(unit.decls)
    for k, whys in desktop.comments(unit.decls, checker).items():
        changed.setdefault(k, []).extend(whys)
    annotate(unit.decls, changed, renamed)
    notes += [n for n in [desktop.note(checker, file)] if n]
    said = {"title": name, "credit": head.get("CREDIT"), "description": head.get("DESCRIPTION")}
    return Imported(name=name, header=header("ISF", given, said, path, draws=3), params=params,
                    images=images, decls=unit.decls, entry=ENTRY,
                    intro=[f"The shader as imported from ISF (forma import isf {path.name}); its "
                           "inputs and ISF's built-ins mapped to the plate's own, as the comment at "
                           "each declaration says."],
                    notes=missing(given, said, licence_hint(unit, file)), source_notes=notes,
                    precisions=["precision highp int;"])
