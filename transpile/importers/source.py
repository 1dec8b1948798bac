"""What every importer does before its own work: read the file (a byte-order mark
stripped with a note), and tell which host's shader it is, so a file given to the wrong
importer is one line naming the right one rather than the first name it lacks.

The kinds are told apart by their tokens (never a pattern over the text): ISF by a
leading /*{ JSON }*/ with ISFVSN or INPUTS; Shadertoy by a mainImage(); GLSL Sandbox by
a main() writing gl_FragColor with the uniforms time, resolution or mouse.
"""
from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path

from ..errors import FormaError, Pos

BOM = b"\xef\xbb\xbf"
COMMANDS = {"shadertoy": "forma import shadertoy", "isf": "forma import isf",
            "glslsandbox": "forma import glslsandbox"}
WHAT = {"shadertoy": "a Shadertoy image shader (it has mainImage())",
        "isf": "an ISF shader (it opens with a /*{ JSON }*/ header with ISFVSN or INPUTS)",
        "glslsandbox": "a GLSL Sandbox shader (its main() writes gl_FragColor, with the "
                       "uniforms time, resolution or mouse)"}
SANDBOX_UNIFORMS = {"time", "resolution", "mouse"}


@dataclass
class Note:
    """A note about the file imported, at its place there."""
    file: str
    pos: Pos
    message: str

    def line(self) -> str:
        return f"{self.file}:{self.pos.line}:{self.pos.col}: note: {self.message}"


def read(path: Path) -> tuple[str, list]:
    """(the file's text, [Note]): a UTF-8 byte-order mark, which Windows editors write and
    WebGL's compiler rejects, is stripped so the plate is written without it."""
    from ..plate import read_source
    try:
        data = path.read_bytes()
    except (FileNotFoundError, IsADirectoryError):
        return read_source(path), []  # which it says
    if not (data[len(BOM):] if data.startswith(BOM) else data).strip():
        # read_source's own words speak of a plate's first line, which a host's code lacks
        raise FormaError("empty file: no shader code in it to import", str(path), Pos(1, 1))
    if not data.startswith(BOM):
        return read_source(path), []
    import tempfile
    with tempfile.TemporaryDirectory() as tmp:  # read_source's checks, on the bytes after it
        plain = Path(tmp) / path.name
        plain.write_bytes(data[len(BOM):])
        try:
            text = read_source(plain)
        except FormaError as e:
            raise FormaError(e.message, str(path), e.pos)
    return text, [Note(str(path), Pos(1, 1), "a UTF-8 byte-order mark (U+FEFF) stripped: the "
                                              "plate is written without it")]


def _tokens(text: str) -> list:
    from ..lexer import Lexer
    try:
        return Lexer(text).tokenize()
    except (FormaError, RecursionError):
        return []


def _isf_header(toks: list) -> bool:
    if not toks or not toks[0].comments:
        return False
    first = toks[0].comments[0].text
    if not (first.startswith("/*") and first[2:].lstrip().startswith("{")):
        return False
    try:
        head = json.loads(first[2:-2])
    except (ValueError, RecursionError):
        return False
    return isinstance(head, dict) and bool({"ISFVSN", "INPUTS"} & set(head))


def _defines(toks: list, name: str) -> bool:
    """A function NAME( at file scope (braces at depth 0)."""
    depth = 0
    for a, b in zip(toks, toks[1:]):
        if a.kind == "punct" and a.text in "{}":
            depth += 1 if a.text == "{" else -1
        if depth == 0 and a.kind == "ident" and a.text == name and b.text == "(":
            return True
    return False


def _uniform_names(toks: list) -> set:
    """The names declared by `uniform TYPE NAME` (precision words allowed)."""
    out = set()
    for i, t in enumerate(toks):
        if t.kind == "ident" and t.text == "uniform":
            names = [u.text for u in toks[i + 1:i + 4] if u.kind == "ident"]
            out.update(names[-1:] if len(names) < 3 else names[1:3])
    return out


def kind_of(text: str) -> str | None:
    """Which host's shader the text is, or None when it is none of them."""
    toks = _tokens(text)
    if _isf_header(toks):
        return "isf"
    if _defines(toks, "mainImage"):
        return "shadertoy"
    idents = {t.text for t in toks if t.kind == "ident"}
    if _defines(toks, "main") and "gl_FragColor" in idents \
            and SANDBOX_UNIFORMS & _uniform_names(toks):
        return "glslsandbox"
    return None


def defines(text: str, name: str) -> bool:
    """Whether the text defines a function NAME at file scope (by its tokens)."""
    return _defines(_tokens(text), name)


def refuse_other_kind(text: str, file: str, mine: str) -> None:
    """One line naming the importer to use, when the text is another host's shader."""
    kind = kind_of(text)
    if kind is not None and kind != mine:
        raise FormaError(f"this is {WHAT[kind]}, not {WHAT[mine].split(' (')[0]}: use "
                         f"`{COMMANDS[kind]} {Path(file).name}`", file, Pos(1, 1))
