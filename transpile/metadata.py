"""A plate's metadata: JSON in its comments, read with every key's place, checked
against transpile/schema/plate.schema.json.

The reader is json's own scanners (strings, numbers, literals) driven by a small walk
that remembers where each key and item stands, so an error points at the line of the
key it is about. It refuses what json.loads lets through: a key given twice (json
keeps the last, silently), NaN and Infinity, and numbers too large for a float (1e999
reads as inf). Nothing read here is ever evaluated.
"""
from __future__ import annotations

import json
from functools import lru_cache
from json.decoder import JSONDecodeError, scanstring
from pathlib import Path
from typing import Any

from .errors import FormaError, Pos

SCHEMA = Path(__file__).resolve().parent / "schema" / "plate.schema.json"
MAX_DEPTH = 32
_WS = " \t\n\r"


def _refuse_constant(name: str):
    raise ValueError(f"{name} is not a finite number")


_SCALARS = json.JSONDecoder(parse_constant=_refuse_constant)


class Located:
    """A JSON value and, for each path (a tuple of keys and indexes), the offset of its
    key (an object member) or of itself (an item, the root) in the text; `values`, the
    offset of the value itself (a string's opening quote)."""

    def __init__(self, text: str, start: int = 0):
        self.text = text
        self.at: dict[tuple, int] = {}
        self.values: dict[tuple, int] = {}
        end, self.value = self._value(start, ())
        end = self._ws(end)
        if end != len(text):
            raise JSONDecodeError("extra data after the object", text, end)

    def _ws(self, i: int) -> int:
        while i < len(self.text) and self.text[i] in _WS:
            i += 1
        return i

    def _value(self, i: int, path: tuple) -> tuple[int, Any]:
        i = self._ws(i)
        self.at.setdefault(path, i)
        self.values[path] = i
        if len(path) > MAX_DEPTH:
            raise JSONDecodeError("nested too deeply", self.text, i)
        c = self.text[i: i + 1]
        if c == "{":
            return self._object(i + 1, path)
        if c == "[":
            return self._array(i + 1, path)
        try:
            value, end = _SCALARS.raw_decode(self.text, i)
        except ValueError as e:
            if isinstance(e, JSONDecodeError):
                raise
            raise JSONDecodeError(str(e), self.text, i)
        if isinstance(value, float) and value in (float("inf"), float("-inf")):
            raise JSONDecodeError("a number too large for a float", self.text, i)
        return end, value

    def _object(self, i: int, path: tuple) -> tuple[int, dict]:
        out: dict = {}
        i = self._ws(i)
        if self.text[i: i + 1] == "}":
            return i + 1, out
        while True:
            i = self._ws(i)
            if self.text[i: i + 1] != '"':
                raise JSONDecodeError("expecting a key in double quotes", self.text, i)
            key, end = scanstring(self.text, i + 1)
            if key in out:
                raise JSONDecodeError(f"the key '{key}' is given twice", self.text, i)
            self.at[path + (key,)] = i
            end = self._ws(end)
            if self.text[end: end + 1] != ":":
                raise JSONDecodeError("expecting ':' after a key", self.text, end)
            i, out[key] = self._value(end + 1, path + (key,))
            i = self._ws(i)
            c = self.text[i: i + 1]
            if c == "}":
                return i + 1, out
            if c != ",":
                raise JSONDecodeError("expecting ',' or '}'", self.text, i)
            i += 1

    def _array(self, i: int, path: tuple) -> tuple[int, list]:
        out: list = []
        i = self._ws(i)
        if self.text[i: i + 1] == "]":
            return i + 1, out
        while True:
            i, item = self._value(i, path + (len(out),))
            out.append(item)
            i = self._ws(i)
            c = self.text[i: i + 1]
            if c == "]":
                return i + 1, out
            if c != ",":
                raise JSONDecodeError("expecting ',' or ']'", self.text, i)
            i += 1

    def where(self, path) -> int:
        """The offset of the nearest enclosing thing `path` names."""
        path = tuple(path)
        while path not in self.at:
            path = path[:-1]
        return self.at[path]


def parse_json(text: str, file: str) -> Any:
    """A JSON file read as strictly as a plate's metadata (no duplicate keys, NaN or
    1e999), or a located error."""
    try:
        return Located(text).value
    except JSONDecodeError as e:
        before = text[:e.pos]
        line, col = before.count("\n") + 1, e.pos - before.rfind("\n")
        raise FormaError(f"malformed JSON: {e.msg}", file, Pos(line, col), text)


class Metadata:
    """The JSON in one comment: its value, and the file position of any key in it."""

    def __init__(self, comment, body_start: int):
        self.comment = comment
        body = comment.text[: -2] if comment.text.startswith("/*") else comment.text
        try:
            self.json = Located(body, body_start)
        except JSONDecodeError as e:
            raise FormaError(f"malformed metadata: {e.msg}", pos=self._pos(e.pos))
        self.value = self.json.value

    def _pos(self, offset: int) -> Pos:
        text, base = self.comment.text, self.comment.pos
        before = text[:offset]
        line = base.line + before.count("\n")
        col = (base.col + offset) if "\n" not in before else offset - before.rfind("\n")
        return Pos(line, col)

    def pos(self, *path) -> Pos:
        return self._pos(self.json.where(path))

    def error(self, message: str, *path) -> FormaError:
        return FormaError(message, pos=self.pos(*path))

    def check(self, definition: str, what: str) -> Any:
        """Validate against the schema's `$defs/<definition>`; the first error in the
        text's order, located at its key."""
        errors = list(_validator(definition).iter_errors(self.value))
        if not errors:
            return self.value
        e = min(errors, key=lambda e: (self.json.where(_path_of(e)), -len(e.absolute_path)))
        path = _path_of(e)
        return _raise(self, e, path, what)


def _path_of(e) -> tuple:
    """The path an error is about; for an unknown key, that key."""
    path = tuple(e.absolute_path)
    if "propertyNames" in e.absolute_schema_path:
        return path + (e.instance,)
    if e.validator == "additionalProperties" and e.validator_value is False:
        known = e.schema.get("properties", {})
        extra = [k for k in e.instance if k not in known]
        if extra:
            return path + (extra[0],)
    return path


def _raise(meta: Metadata, e, path: tuple, what: str):
    where = ".".join(str(k) for k in path)
    if e.validator == "additionalProperties" and e.validator_value is False and path:
        known = ", ".join(sorted(e.schema.get("properties", {})))
        raise meta.error(f"{what}: unknown key '{where}' (known here: {known})", *path)
    if e.validator == "required":
        missing = e.message.split("'")[1] if "'" in e.message else e.message
        raise meta.error(f"{what}: lacks '{missing}'" + (f" in {where}" if where else ""), *path)
    if "propertyNames" in e.absolute_schema_path:
        inside = ".".join(str(k) for k in path[:-1])
        raise meta.error(f"{what}: the key '{path[-1]}'{f' in {inside}' if inside else ''} is "
                         f"not allowed: {_message(e)}", *path)
    raise meta.error(f"{what}: '{where}': {_message(e)}" if where else f"{what}: {_message(e)}",
                     *path)


def _message(e) -> str:
    """jsonschema's message, with the value cut short (a hostile value can be long)."""
    text = e.message
    return text if len(text) <= 160 else text[:157] + "..."


@lru_cache(maxsize=None)
def _schema() -> dict:
    return json.loads(SCHEMA.read_text(encoding="utf-8"))


@lru_cache(maxsize=None)
def _validator(definition: str):
    from jsonschema import Draft202012Validator
    schema = dict(_schema())
    schema["$ref"] = f"#/$defs/{definition}"
    Draft202012Validator.check_schema(schema)
    return Draft202012Validator(schema)
