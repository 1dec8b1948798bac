"""Every string that reaches generated text goes through one encoder of its language.

A plate's metadata (its title, credit, formula lines, param labels, ...) is data that a
hostile or careless author controls. It reaches comments in the GLSL and Blink ports,
comments and string literals in the TouchDesigner setup script (Python) and words in
the .nk node (Tcl). Each encoder here makes it impossible, by construction, for such a
string to end its comment or literal early, so nothing a plate says becomes code:

- a comment is one line: the characters that break a line in any of these languages
  (LF, CR, VT, FF, NEL, U+2028, U+2029), every other control or format character (NUL,
  ESC, the bidirectional overrides that can hide code from a reader) and lone
  surrogates are written as visible escapes, `\\xNN` or `\\uNNNN`; trailing white space
  is dropped and a final backslash is escaped, since C, C++, GLSL ES 3.00 and Tcl all
  continue a line that ends with one;
- a literal reads back as exactly the string (Python, Tcl, C++), which the tests check.
"""
from __future__ import annotations

import functools
import unicodedata

# Unicode categories written as escapes in a comment: controls, format characters
# (bidi overrides, zero-width joiners, the BOM), line and paragraph separators,
# surrogates. Unassigned code points are left alone: which are unassigned depends on
# the Python's Unicode version, and the output must not.
_HIDDEN = {"Cc", "Cf", "Zl", "Zp", "Cs"}


def _escape(c: str) -> str:
    n = ord(c)
    return f"\\x{n:02x}" if n < 0x100 else f"\\u{n:04x}" if n < 0x10000 else f"\\U{n:08x}"


def _visible(c: str) -> str:
    return _escape(c) if unicodedata.category(c) in _HIDDEN else c


def _shown(text: str, keep: str = "") -> str:
    """Every character of `text` but those in `keep` _visible: an ASCII text in one C
    call (its only hidden characters are the controls, Unicode's Cc)."""
    if text.isascii():
        return text.translate(_ascii_hidden(keep))
    return "".join(c if c in keep else _visible(c) for c in text)


@functools.lru_cache(maxsize=None)
def _ascii_hidden(keep: str) -> dict:
    """A translate table of ASCII's hidden characters (the controls, Unicode's Cc: the
    only hidden ASCII) but those in `keep`, each as its escape."""
    return {c: _escape(chr(c)) for c in (*range(0x20), 0x7F) if chr(c) not in keep}


def comment_text(text: str) -> str:
    """`text` made safe to stand after a line-comment marker: one line, nothing hidden,
    nothing that continues it onto the next line."""
    out = _shown(text).rstrip(" ")
    if out.endswith("\\"):
        out = out[:-1] + "\\x5c"
    return out


def block_comment_text(text: str) -> str:
    """The body of a block comment the plate wrote: its line breaks and tabs kept, every
    other hidden character made visible (the lexer already ended it at its `*/`)."""
    return _shown(text, "\n\t")


# ---- numbers (every target) -----------------------------------------------------------

# ---- printable ASCII (the Blink kernel) -----------------------------------------------

# What a character of a comment becomes in a kernel held to printable ASCII. No output
# starts with "/" or ends with "*" or "\\", so none can close a block comment or
# continue a line with what stands beside it.
_ASCII = {"\u2014": "--", "\u2013": "-", "\u2212": "-", "\u00b7": ".", "\u2022": ".",
          "\u00b0": " deg", "\u2192": "->", "\u2190": "<-", "\u2194": "<->", "\u21d2": "=>",
          "\u00b1": "+-", "\u00d7": "x", "\u2208": " in ", "\u221a": "sqrt", "\u2207": "nabla",
          "\u221e": "inf", "\u2248": "~", "\u2264": "<=", "\u2265": ">=", "\u2260": "!=",
          "\u00a9": "(c)", "\u2026": "...", "\u2018": "'", "\u2019": "'", "\u201c": '"',
          "\u201d": '"', "\u00a0": " ", "\u2032": "'", "\u2033": "''", "\u00bd": "1/2",
          "\u00bc": "1/4", "\u00be": "3/4"}


def _ascii(c: str) -> str:
    if " " <= c <= "~" or c == "\t":
        return c
    if c in _ASCII:
        return _ASCII[c]
    name = unicodedata.name(c, "")
    folded = "".join(k if k.isascii() else _ASCII.get(k, "\x00") for k in
                     unicodedata.normalize("NFKD", c) if not unicodedata.combining(k))
    if name.startswith("GREEK ") and " LETTER " in name:
        word = name.split(" LETTER ")[-1].split()[0]
        return word.lower() if "SMALL" in name else word.title()
    if folded and folded.isascii() and folded.isprintable():
        if "SUPERSCRIPT" in name or name.startswith("MODIFIER LETTER"):
            return "^" + folded
        if "SUBSCRIPT" in name:
            return "_" + folded
        return folded  # an accented letter, a fraction (1/2), a double-struck R
    if unicodedata.combining(c):  # an accent over the letter before it: n-hat is n^
        return "^" if "CIRCUMFLEX" in name else "~" if "TILDE" in name else "'"
    return _escape(c)


def ascii_text(text: str) -> str:
    """`text`, already safe for its comment, in printable ASCII: a letter without its
    accent, a Greek letter by name, a dash or arrow as ASCII punctuation, anything else
    as a visible escape. A BlinkScript kernel is held to it: Foundry documents no
    source encoding, and a kernel is pasted into a knob and saved inside a .nk."""
    out, prev = [], ""
    for c in text:
        a = _ascii(c)
        mark = a[:1] if a[:1] in "^_" and len(a) > 1 and not c.isascii() else ""
        out.append(a[1:] if mark and mark == prev else a)  # vₖ₊₁ is v_k+1, rⁿ⁻¹ r^n-1
        prev = mark
    return "".join(out)


def fmt_float(v: float) -> str:
    """Shortest text that reads back as the same float, always with a point (the same
    digits in GLSL, C++, WGSL and Python)."""
    text = repr(float(v))
    if text in ("inf", "-inf", "nan"):
        raise ValueError(f"{v} has no GLSL literal")
    return text if any(c in text for c in ".e") else text + ".0"


def fmt_num(v: float) -> str:
    return str(int(v)) if float(v).is_integer() else repr(float(v))


# ---- GLSL and C++ (the TD port, the Blink kernel) -------------------------------------

def line_comment(text: str) -> str:
    """A `//` comment, in GLSL or C++, holding `text`."""
    body = comment_text(text)
    return "// " + body if body else "//"


def plate_comment(text: str, nesting: bool = False) -> str:
    """A comment the plate itself wrote, verbatim but for hidden characters. A tab is
    the author's own spacing, as in a block comment: it breaks no line in any of the
    languages, so it stays a tab (an ISF file's `//<tab>At 0.0 ...`), where metadata's
    one-line comments write it `\\x09`. `nesting`: the language's block comments nest
    (WGSL's, W 3.2), so a `/*` inside one (GLSL's `//*/`, which ends it there) is
    written `/ *`, or the comment would run on to the end of the file."""
    if text.startswith("//"):
        body = _shown(text[2:], "\t").rstrip(" \t")
        return "//" + (body[:-1] + "\\x5c" if body.endswith("\\") else body)
    out = block_comment_text(text)
    return out[:2] + out[2:].replace("/*", "/ *") if nesting else out


def cpp_string(text: str) -> str:
    """A C++ string literal: printable ASCII as is, everything else as octal escapes of
    its UTF-8 bytes (octal stops after three digits; hex escapes would swallow a
    following digit)."""
    out = []
    for byte in text.encode("utf-8", "surrogatepass"):
        c = chr(byte)
        if c in '"\\':
            out.append("\\" + c)
        elif 0x20 <= byte < 0x7F and c != "?":  # '?' too: no trigraphs
            out.append(c)
        else:
            out.append(f"\\{byte:03o}")
    return '"' + "".join(out) + '"'


# ---- Python (the TouchDesigner setup script) ------------------------------------------

def py_comment(text: str) -> str:
    body = comment_text(text)
    return "# " + body if body else "#"


def py_string(text: str) -> str:
    """A Python literal that reads back as exactly `text`: `repr` for one line; a
    triple-quoted string, kept readable, for text of several lines (a shader)."""
    if "\n" not in text:
        return repr(text)
    if text.isascii():  # the loop below, for ASCII, in one C call (a shader is 10 kB)
        return '"""' + text.translate(_PY_ASCII) + '"""'
    out = []
    for c in text:
        if c == "\\":
            out.append("\\\\")
        elif c == '"':
            out.append('\\"')  # so no run of quotes can close the literal
        elif c in "\n\t":
            out.append(c)
        elif unicodedata.category(c) in _HIDDEN:
            out.append(_escape(c))
        else:
            out.append(c)
    return '"""' + "".join(out) + '"""'


# py_string's loop for ASCII: the hidden characters but newline and tab, \\ and "
_PY_ASCII = {**_ascii_hidden("\n\t"), ord("\\"): "\\\\", ord('"'): '\\"'}


# ---- Tcl (the .nk node) ---------------------------------------------------------------

_TCL = {"\\": "\\\\", '"': '\\"', "[": "\\[", "]": "\\]", "$": "\\$", "{": "\\{",
        "}": "\\}", "\n": "\\n", "\t": "\\t"}


def tcl_word(text: str) -> str:
    """One double-quoted Tcl word that reads back as exactly `text`: substitution
    characters and braces escaped, line breaks and hidden characters as escapes."""
    out = []
    for c in text:
        if c in _TCL:
            out.append(_TCL[c])
        elif unicodedata.category(c) in _HIDDEN:
            n = ord(c)
            # Tcl's \u takes up to four hex digits; \x would swallow what follows
            out.append(f"\\u{n:04x}" if n < 0x10000 else c)
        else:
            out.append(c)
    return '"' + "".join(out) + '"'


def tcl_variable(name: str) -> str:
    """A variable's name as `set NAME` and `$NAME` write it: `$` substitution reads a
    name of ASCII letters, digits and underscores whole (Tcl's manual, "Variable
    substitution"), so any other name is refused rather than escaped."""
    if not name or not all(c == "_" or (c.isascii() and c.isalnum()) for c in name):
        raise ValueError(f"{name!r} is not a Tcl variable name $ reads whole")
    return name


def tcl_comment(text: str) -> str:
    body = comment_text(text)
    return "# " + body if body else "#"


# ---- HTML (forma check --report) ------------------------------------------------------

def html_text(text: str) -> str:
    """Text or a double-quoted attribute value in HTML: markup characters as entities,
    hidden characters made visible, so a plate's words never become markup."""
    import html
    return html.escape(_shown(text, "\n\t"), quote=True)


# ---- JSON in a block comment (a plate's header) ---------------------------------------

def header_json(value) -> str:
    """JSON that reads back as `value` and stands inside a GLSL block comment: `*/` can
    only fall inside a string, where `\\/` is JSON's own escape for `/`; hidden
    characters (line separators, bidi overrides, controls) are `\\uXXXX` escapes."""
    text = _layout(value, "")
    out = []
    for i, c in enumerate(text):
        if c == "/" and i and text[i - 1] == "*":
            out.append("\\/")
        elif unicodedata.category(c) in _HIDDEN and c not in "\n":
            out.append("".join(f"\\u{u:04x}" for u in _utf16(c)))
        else:
            out.append(c)
    return "".join(out)


def _utf16(c: str) -> list[int]:
    data = c.encode("utf-16-be", "surrogatepass")
    return [int.from_bytes(data[i:i + 2], "big") for i in range(0, len(data), 2)]


def _layout(value, indent: str) -> str:
    """Objects a key a line, as the plates write their headers; a list of numbers on one line."""
    import json
    inner = indent + "  "
    if isinstance(value, dict) and value:
        items = [f"{inner}{json.dumps(k, ensure_ascii=False)}: {_layout(v, inner)}"
                 for k, v in value.items()]
        return "{\n" + ",\n".join(items) + "\n" + indent + "}"
    if isinstance(value, list) and value and any(isinstance(v, (dict, list, str)) for v in value):
        return "[\n" + ",\n".join(inner + _layout(v, inner) for v in value) + "\n" + indent + "]"
    return json.dumps(value, ensure_ascii=False, separators=(", ", ": "))


# ---- TOML (a project's forma.toml) ----------------------------------------------------

def toml_string(text: str) -> str:
    """A TOML basic string that tomllib reads back as exactly `text`: quote, backslash
    and every control character escaped; a lone surrogate, which TOML cannot hold
    (a file name's undecodable byte), is refused."""
    out = []
    for c in text:
        if 0xD800 <= ord(c) <= 0xDFFF:
            raise ValueError(f"{text!r} holds a lone surrogate, which TOML cannot write")
        if c in '"\\':
            out.append("\\" + c)
        elif ord(c) < 0x20 or ord(c) == 0x7F:
            out.append(f"\\u{ord(c):04x}")
        else:
            out.append(c)
    return '"' + "".join(out) + '"'
