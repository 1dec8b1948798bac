"""`forma import glslsandbox FILE`: a GLSL Sandbox (glslsandbox.com) shader as a plate.

GLSL Sandbox compiles a WebGL 1 fragment shader whose main() writes gl_FragColor, with
the uniforms it declares from `time` (seconds), `resolution` (the canvas in pixels) and
`mouse` (the pointer, 0..1 from the bottom-left), the varying `surfacePosition` (the
pan-and-zoom position) and `backbuffer` (the previous frame). On the ISF importer's
mapper: time is u_t, resolution u_res, mouse two params as Shadertoy's iMouse is;
main() a function of the pixel returning what it wrote to gl_FragColor, gl_FragCoord
at the pixel's centre. surfacePosition (the page's pan and zoom) and backbuffer
(feedback: multipass) are refused by name where the shader reads them, and dropped
where it only declares them. Its precision statements and #extension lines are the
plate's own business (highp; derivatives are core in GLSL ES 3.00): dropped.
"""
from __future__ import annotations

from pathlib import Path

from .. import ast as A
from ..errors import FormaError, Pos
from ..parser import parse
from ..passes import rename
from ..passes.base import Namer
from ..typecheck import check
from . import source
from .isf import alpha_note, entry, entry_function, pixel_names
from .mapping import Mapper, annotate, licence_hint, refuse_varyings, run_first, used_inputs
from .plate_text import KIT_NAMES, Imported, ImportedParam, header, missing

UNIFORMS = {"time": "float", "resolution": "vec2", "mouse": "vec2"}
INPUTS = {
    "time": ("u_t", "time is u_t, the plate's seconds"),
    "resolution": ("u_res", "resolution is u_res, the canvas in pixels"),
    "mouse": ("vec2(p_mouse_x, p_mouse_y)", "mouse is the params p_mouse_x, p_mouse_y"),
}
SWIZZLES = {"resolution": {"x": "u_res.x", "y": "u_res.y", "xy": "u_res"},
            "mouse": {"x": "p_mouse_x", "y": "p_mouse_y", "xy": "vec2(p_mouse_x, p_mouse_y)"}}
REFUSED = {"surfacePosition": "surfacePosition (GLSL Sandbox's pan and zoom of the page) is "
                              "not carried: a plate's view is its uv",
           "backbuffer": "backbuffer (the previous frame: feedback is multipass) is not carried"}
MOUSE = [ImportedParam(n, "float", {"LABEL": f"mouse.{a}: the pointer, 0 at the "
                                             f"{'left' if a == 'x' else 'bottom'}, 1 at the "
                                             f"{'right' if a == 'x' else 'top'}",
                                    "DEFAULT": 0.5, "MIN": 0, "MAX": 1},
                       f"GLSL Sandbox's mouse.{a}; 0.5 is the canvas's middle")
         for n, a in (("p_mouse_x", "x"), ("p_mouse_y", "y"))]
ENTRY = """// GLSL Sandbox's main(), called as its page calls it: gl_FragCoord at the pixel's
// centre, from the bottom-left (the plate's uv runs y-down; uv is a pixel centre on
// every path, so floor() + 0.5 is the page's to the bit).
vec3 plate(vec2 uv){
    vec2 fc = floor(vec2(uv.x, 1.0 - uv.y) * u_res) + 0.5;
    return isf_main(fc / u_res, vec4(fc, 0.0, 1.0)).rgb;
}
"""


def unvarying(text: str, file: str) -> str:
    """`varying vec2 surfacePosition;` blanked (space for space, so every position
    stays), since the plate parser takes no varyings; any other varying refused. This
    runs on the lexer's tokens, before there is a tree to work on."""
    from ..lexer import Lexer
    toks = Lexer(text).tokenize()
    lines = text.split("\n")
    for i, t in enumerate(toks):
        if not (t.kind == "ident" and t.text == "varying"):
            continue
        decl = toks[i:i + 4]
        names = [u.text for u in decl]
        if names[1:] != ["vec2", "surfacePosition", ";"] or decl[0].pos.line != decl[-1].pos.line:
            raise FormaError("a varying other than GLSL Sandbox's `varying vec2 surfacePosition;` "
                             "is not carried", file, t.pos, text)
        if sum(1 for u in toks if u.kind == "ident" and u.text == "surfacePosition") > 1:
            use = next(u for u in toks[i + 4:] + toks[:i] if u.text == "surfacePosition")
            raise FormaError(REFUSED["surfacePosition"], file, use.pos, text)
        line = lines[t.pos.line - 1]
        a, b = t.pos.col - 1, decl[-1].pos.col
        lines[t.pos.line - 1] = line[:a] + " " * (b - a) + line[b:]
    return "\n".join(lines)


def host_uniforms(unit: A.Unit, file: str, code: str) -> set:
    """The page's uniforms the shader declares, taken out of it (the prelude declares
    them for the checker, the mapper replaces them); each of its type, else refused."""
    declared, kept, comments = set(), [], []
    for d in unit.decls:
        if isinstance(d, (A.Precision, A.Preproc)):
            comments += list(d.comments)  # the plate's precision is highp; ES 3.00 has derivatives
            continue
        if isinstance(d, A.VarDecl) and "uniform" in d.quals:
            comments += list(d.comments)
            for x in d.declarators:
                want = UNIFORMS.get(x.name, "sampler2D" if x.name == "backbuffer" else None)
                if want is None:
                    raise FormaError(f"uniform '{x.name}' is not one GLSL Sandbox gives (time, "
                                     "resolution, mouse)", file, x.pos, code)
                if d.type.name != want or x.array is not None:
                    raise FormaError(f"GLSL Sandbox's '{x.name}' is a {want}", file, x.pos, code)
                declared.add(x.name)
            continue
        d.comments, comments = comments + list(d.comments), []  # a dropped one's comments stay
        kept.append(d)
    if kept and comments:
        kept[-1].comments = comments + list(kept[-1].comments)
    unit.decls = kept
    for n in unit.walk():
        if isinstance(n, A.Ident) and n.name in REFUSED:
            raise FormaError(REFUSED[n.name], file, n.pos, code)
    return declared


def import_shader(path: Path, name: str, given: dict) -> Imported:
    text, notes = source.read(path)
    file = str(path)
    source.refuse_other_kind(text, file, "glslsandbox")
    try:
        text = unvarying(text, file)
        unit = parse(text)
        declared = host_uniforms(unit, file, text) - {"backbuffer"}
        refuse_varyings(unit.decls, file, text, "GLSL Sandbox")
        pixel_names(unit, file, text, "a GLSL Sandbox")
        notes += [n for n in [alpha_note(unit, file)] if n]  # a plate draws RGB
        entry_function(unit, "GLSL Sandbox")
        prelude = parse("".join(f"uniform {UNIFORMS[n]} {n};\n" for n in sorted(declared))).decls
        check(A.Unit(prelude + unit.decls))
        run_first(unit, entry(unit))  # a file-scope initialiser no constant: as the host runs it
    except FormaError as e:
        raise e.located(file, text)
    used = used_inputs(unit.decls, INPUTS)
    reserved = KIT_NAMES | ({"p_mouse_x", "p_mouse_y"} if "mouse" in used else set())
    renamed = rename.run(unit.decls, reserved, Namer(prelude + unit.decls))
    annotate(unit.decls, Mapper(INPUTS, SWIZZLES).map(unit.decls), renamed)
    said = {"title": name}
    return Imported(name=name, header=header("GLSL Sandbox", given, said, path,
                                             draws=3 if "mouse" in used else 1),
                    params=MOUSE if "mouse" in used else [], decls=unit.decls, entry=ENTRY,
                    intro=[f"The shader as imported from GLSL Sandbox (forma import glslsandbox "
                           f"{path.name}); its uniforms mapped to the plate's own, as the comment "
                           "at each declaration says."],
                    notes=missing(given, said, licence_hint(unit, file)), source_notes=notes,
                    precisions=["precision highp int;"])
