"""A host's JSON (a Shadertoy export, an ISF header) read with every value's place and
checked against its schema (transpile/schema/<host>.schema.json) before any field is
used, so a value of the wrong kind is one located line naming its JSON path, never a
crash further on."""
from __future__ import annotations

import json
from functools import lru_cache
from json.decoder import JSONDecodeError, scanstring
from pathlib import Path

from ..errors import FormaError, Pos
from ..metadata import Located, _message

SCHEMAS = Path(__file__).resolve().parent.parent / "schema"


def json_path(path) -> str:
    """$.Shader.renderpass[0].code: the path as JSONPath writes it."""
    out = "$"
    for k in path:
        out += f"[{k}]" if isinstance(k, int) else f".{k}" if str(k).isidentifier() \
            else "[" + json.dumps(str(k)) + "]"
    return out


def position(text: str, offset: int) -> Pos:
    before = text[:offset]
    return Pos(before.count("\n") + 1, offset - before.rfind("\n"))


def load(text: str, file: str, host: str, what: str, start: int = 0, end: int | None = None):
    """(the JSON in text[start:end], valid against <host>.schema.json, and a function of a
    path giving its Pos in the text), or a located error."""
    try:
        doc = Located(text[:len(text) if end is None else end], start)
    except JSONDecodeError as e:
        raise FormaError(f"{what} is malformed JSON: {e.msg}", file, position(text, e.pos), text)
    except RecursionError:
        raise FormaError(f"{what} nests too deeply", file, position(text, start), text)
    errors = list(_validator(host).iter_errors(doc.value))
    if errors:
        e = min(errors, key=lambda e: (doc.where(e.absolute_path), -len(e.absolute_path)))
        path = tuple(e.absolute_path)
        raise FormaError(f"{what}: {json_path(path)}: {_message(e)}", file,
                         position(text, doc.where(path)), text)
    return doc.value, Where(text, doc)


class Where:
    """Places in a host's JSON text: where(*path) is the Pos of the value at path (of
    its key, for an object's member), where.code(file, what, *path) the code held in
    the string there."""

    def __init__(self, text: str, doc: Located):
        self.text, self.doc = text, doc

    def __call__(self, *path) -> Pos:
        return position(self.text, self.doc.where(path))

    def code(self, file: str, what: str, *path) -> "Embedded":
        return Embedded(file, what, self.text, self.doc.values[tuple(path)])


class Embedded:
    """Code held in a JSON string (a pass's in a Shadertoy export), `what` naming it
    ("Buffer A"): a place in the code is the place of its character in the file, each
    escape (\\n, \\u00e9, a surrogate pair) counted as the file spells it, so an editor
    sent there stands on it."""

    def __init__(self, file: str, what: str, text: str, quote: int):
        self.file, self.what, self.text = file, what, text
        # the file's offset of each character of the code, then of the closing quote;
        # the JSON was decoded already, so every escape here is well formed
        self.offsets, i = [], quote + 1
        while text[i] != '"':
            self.offsets.append(i)
            if text[i] != "\\":
                i += 1
            elif text[i + 1] != "u":
                i += 2
            else:  # json decodes a high surrogate's \u before a low one's as one character
                high = 0xD800 <= int(text[i + 2:i + 6], 16) < 0xDC00
                i += 12 if high and text[i + 6:i + 8] == "\\u" \
                    and 0xDC00 <= int(text[i + 8:i + 12], 16) < 0xE000 else 6
        self.offsets.append(i)
        self.code = scanstring(text, quote + 1)[0]

    def place(self, pos: Pos | None) -> Pos:
        """Where in the file the code's line:col stands (its start without one)."""
        if pos is None or pos.line < 1:
            return position(self.text, self.offsets[0])
        starts = [0] + [k + 1 for k, c in enumerate(self.code) if c == "\n"]
        line = min(pos.line, len(starts))
        k = min(starts[line - 1] + max(pos.col - 1, 0), len(self.offsets) - 1)
        return position(self.text, self.offsets[k])

    def error(self, message: str, pos: Pos | None) -> FormaError:
        """The error at its place in the file, naming the code and its own line:col,
        the code's line shown under it."""
        if pos is None or pos.line < 1:
            return FormaError(f"{self.what}: {message}", self.file, self.place(None))
        at = f"{pos.line}:{pos.col}" if pos.col else f"{pos.line}"
        return FormaError(f"{self.what}, line {at}: {message}", self.file, self.place(pos),
                          shown=(self.code, pos))


@lru_cache(maxsize=None)
def _validator(host: str):
    from jsonschema import Draft202012Validator
    schema = json.loads((SCHEMAS / f"{host}.schema.json").read_text(encoding="utf-8"))
    Draft202012Validator.check_schema(schema)
    return Draft202012Validator(schema)
