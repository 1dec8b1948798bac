"""A host's JSON (a Shadertoy export, an ISF header) read with every value's place and
checked against its schema (transpile/schema/<host>.schema.json) before any field is
used, so a value of the wrong kind is one located line naming its JSON path, never a
crash further on."""
from __future__ import annotations

import json
from functools import lru_cache
from json.decoder import JSONDecodeError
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
    return doc.value, lambda *path: position(text, doc.where(path))


@lru_cache(maxsize=None)
def _validator(host: str):
    from jsonschema import Draft202012Validator
    schema = json.loads((SCHEMAS / f"{host}.schema.json").read_text(encoding="utf-8"))
    Draft202012Validator.check_schema(schema)
    return Draft202012Validator(schema)
