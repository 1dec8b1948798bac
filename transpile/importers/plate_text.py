"""Assembling an imported shader into a plate's text, and loading it back as a plate."""
from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

from .. import ast as A
from ..encode import comment_text, header_json
from ..errors import FormaError, InternalError, Pos
from ..parser import parse
from ..writer import write

# The kit's names, and the plate's entry: a foreign shader's declaration of one of these
# is renamed (passes/rename), so the plate's own stay what the kit means by them.
KIT_NAMES = {"u_res", "u_t", "u_phase", "u_pal_a", "u_pal_b", "u_pal_c", "u_pal_d", "ramp",
             "cycle", "pingpong", "plate", "main"}


@dataclass
class ImportedParam:
    name: str
    type: str           # float or int
    meta: dict          # LABEL, DEFAULT, MIN, MAX (and what else the host gave)
    why: str            # a comment above it: where it comes from


@dataclass
class ImportedImage:
    name: str
    meta: dict          # LABEL (and DEFAULT)
    why: str


@dataclass
class Imported:
    """What an importer hands the assembler."""
    name: str
    header: dict
    params: list = field(default_factory=list)     # [ImportedParam]
    images: list = field(default_factory=list)     # [ImportedImage], the inputs in order
    decls: list = field(default_factory=list)      # the shader's declarations, mapped
    intro: list = field(default_factory=list)      # comment lines above them
    entry: str = ""                                # GLSL of plate(), calling the shader
    notes: list = field(default_factory=list)      # (header key, message): what is missing
    precisions: list = field(default_factory=list)  # the host's own precision statements
    source_notes: list = field(default_factory=list)  # [source.Note]: about the file imported


def uniform_line(kind: str, name: str, meta: dict) -> str:
    """A param's or image's uniform with its metadata as its trailing comment: the
    header's JSON (hidden characters, a NEL or U+2028 among them, as \\u escapes) on one
    line (its layout's line breaks are between items, never inside a string)."""
    lines = header_json(meta).split("\n")
    text = lines[0] + " ".join(line.strip() for line in lines[1:-1]) + lines[-1]
    return f"uniform {kind} {name};  // {comment_text(text)}"


def plate_text(imp: Imported) -> str:
    """The plate, kit stamps restamped from shaders/kit/ as they are now."""
    from ..plate import restamp
    lines = ["#version 300 es", "precision highp float;", *imp.precisions]
    if imp.images:  # samplers default to lowp (plate.check_sampler_precision)
        lines.append("precision highp sampler2D;")
    lines += ["/*" + header_json(imp.header) + "*/", "", "// @kit head", "// @kit end", ""]
    if imp.images:
        lines.append("// The plate's image inputs (forma import), the host's inputs in this order.")
        for im in imp.images:
            lines += [f"// {comment_text(im.why)}", uniform_line("sampler2D", im.name, im.meta)]
        lines.append("")
    if imp.params:
        lines.append("// The plate's params (forma import): each is one of the host's inputs.")
        for p in imp.params:
            lines += [f"// {comment_text(p.why)}", uniform_line(p.type, p.name, p.meta)]
        lines.append("")
    lines += [f"// {comment_text(line)}" if line else "//" for line in imp.intro]
    lines.append(write(A.Unit(imp.decls)).rstrip("\n"))
    lines += ["", imp.entry.rstrip("\n"), "", "// @kit main", "// @kit end", ""]
    return restamp("\n".join(lines))


def load_back(imp: Imported, out: Path, source_file: str | None = None):
    """The plate text, loaded as forma loads any plate (front end, schema, glslang): a
    failure here is forma's, since the shader itself type-checked."""
    from .. import glslang
    from ..plate import load_plate
    text = plate_text(imp)
    try:
        plate = load_plate(out, variant=text)
    except FormaError as e:
        raise InternalError(f"internal error: the plate forma import made does not load "
                         f"({e.headline()}); a bug in forma, please report it")
    try:
        glslang.check_es(text, str(out))
    except FormaError as e:  # the shader's own error, which glslang finds (as for a plate)
        lines = text.split("\n")
        at = lines[e.pos.line - 1].strip() if e.pos and 0 < e.pos.line <= len(lines) else ""
        where = f" where the plate made of it reads `{comment_text(at[:80])}`" if at else ""
        raise FormaError(f"not valid GLSL ES 3.00{where}: {e.message}", source_file)
    return text, plate


def header_line(text: str, key: str) -> Pos:
    """Where a header key stands in the plate text (for a note about it)."""
    for i, line in enumerate(text.split("\n"), 1):
        at = line.find(f'"{key}"')
        if at >= 0:
            return Pos(i, at + 1)
    return Pos(1, 0)


def expression(text: str) -> A.Expr:
    """An expression of the importer's own table, parsed by the plate parser."""
    fn = parse(f"float forma_import_expr() {{ return {text}; }}").decls[0]
    return fn.body.stmts[0].value


NOT_GIVEN = "not given at import"


def header(host: str, given: dict, found: dict, path: Path, draws: int) -> dict:
    """The plate's header: what the user gave, else what the host's file says (`found`:
    title, credit, source, description), else a value that says it was not given."""
    desc = found.get("description") or ""
    return {"FORMA": 1, "PLATE": given["number"],
            "TITLE": given.get("title") or found.get("title"),
            "ORDER": f"IMPORTED / {host.upper()}",
            "CREDIT": given.get("author") or found.get("credit") or NOT_GIVEN,
            "SOURCE": given.get("source") or found.get("source") or f"{path.name}, as given to forma import",
            "LICENCE": given.get("licence") or NOT_GIVEN,
            "STANDING": f"Imported from {host} by forma import: the shader as written, its "
                        "inputs mapped to the plate's own.",
            "FORMULA": [line for line in desc.split("\n")[:1] if line.strip()] or [f"{host} shader"],
            "PALETTE": "GEOMETRY", "PHASE": 0.5,
            # a tuple at each time; a shader with params also draws them about
            "CHECK": {"DRAWS": draws, "SEED": given["number"], "TIMES": [0, 1.5]}}


def missing(given: dict, found: dict, hint: str | None = None) -> list:
    """(header key, note) for each of credit, licence and source that nobody gave."""
    out = []
    if not (given.get("author") or found.get("credit")):
        out.append(("CREDIT", f"no author given (--author): the plate says '{NOT_GIVEN}'"))
    if not given.get("licence"):
        out.append(("LICENCE", "no licence given (--licence): " + (hint or "a shader without one "
                    "may not be redistributed; ask its author")))
    if not (given.get("source") or found.get("source")):
        out.append(("SOURCE", "no source address given (--source)"))
    return out
