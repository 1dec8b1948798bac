"""What the C++ compiler would let through and Blink would not: a check of the kernel's
own tokens before it is compiled against the emulation.

The emulation (harness/blink/blink.h) refuses by name what a macro can name (`long`,
`char`, `static`, `new`, `goto`, `unsigned`) and turns the compiler's warnings on
double promotion and float-to-int truncation into errors. What no macro can name is
found here, each a located error naming the construct and why:

- an unsuffixed floating literal (`1.0` is a double in C++; Blink documents no doubles)
- a lambda (`[`...`](...)`), a pointer (`float* p`, `*p`, `&x`, `->`), `struct`/`class`/
  `union` (no public kernel declares one; Foundry's type list has none), a cast keyword
- recursion (a cycle among the kernel's own functions, by name and argument count)
- a call with an expression argument to an overload set on vectors of different
  widths, not a template: Blink's operators return expression templates, so the call is
  ambiguous in Nuke (measured in Nuke 17.1, the published port's comment) though C++
  resolves it.

The tokens are C++'s (strings and character literals included); nothing is compiled
or evaluated here.
"""
from __future__ import annotations

import hashlib
from dataclasses import dataclass
from pathlib import Path

from transpile.errors import FormaError, Pos
from transpile.files import cache_dir, cache_hit, write_atomic

PUNCT = sorted("""
<<= >>= -> :: ++ -- << >> <= >= == != && || += -= *= /= %= &= |= ^= [[
( ) [ ] { } . , ; : ? + - * / % < > = ! ~ & | ^ #
""".split(), key=len, reverse=True)
TYPES = {"float", "int", "bool", "void", "float3x3", "float4x4"} | {
    f"{t}{n}" for t in ("float", "int") for n in (1, 2, 3, 4)}
VECTORS = {f"{t}{n}" for t in ("float", "int") for n in (2, 3, 4)}
OPERAND_END = {")", "]"}  # a `[` after these, or after a name or literal, is an index
EXPR_START = {"(", ",", "=", "return", ";", "{", "}", "?", ":", "+", "-", "*", "/", "&&",
              "||", "!", "<", ">", "==", "!=", "+=", "-=", "*=", "/="}
REFUSED_WORDS = {
    "struct": "a struct (no public kernel declares one; Foundry's type list names scalars, "
              "vectors, matrices and fixed-size arrays)",
    "class": "a class (Foundry's type list has none)",
    "union": "a union (Foundry's type list has none)",
    "reinterpret_cast": "reinterpret_cast (a kernel has no pointers to reinterpret)",
    "static_cast": "static_cast (Blink documents conversion by constructor, float(x))",
    "const_cast": "const_cast (not in Blink's language features)",
    "dynamic_cast": "dynamic_cast (not in Blink's language features)",
    "virtual": "virtual (not in Blink's language features)",
    "throw": "throw (Blink documents no exceptions)",
    "try": "try (Blink documents no exceptions)",
}


@dataclass(frozen=True)
class Tok:  # frozen: tokens() shares them between callers
    kind: str   # ident, number, string, punct
    text: str
    line: int
    col: int


_TOKENS: dict = {}   # text's hash -> its tokens: a kernel is checked, then run, then checked again
_PASSED: set = set()  # the hashes of texts check() found nothing in


def tokens(text: str) -> list[Tok]:
    """The kernel's tokens, once per text (a copy of the list: callers filter it)."""
    key = hashlib.sha256(text.encode("utf-8", "surrogatepass")).digest()
    if key not in _TOKENS:
        if len(_TOKENS) > 256:
            _TOKENS.clear()
        _TOKENS[key] = _tokens(text)
    return list(_TOKENS[key])


def _tokens(text: str) -> list[Tok]:
    out, i, line, col = [], 0, 1, 1
    n = len(text)

    def step(k):
        nonlocal i, line, col
        last = text.rfind("\n", i, i + k)
        if last < 0:
            col += k
        else:
            line += text.count("\n", i, last + 1)
            col = i + k - last
        i += k
    while i < n:
        ch = text[i]
        if ch in " \t\r\n":
            step(1)
        elif text.startswith("//", i):
            j = text.find("\n", i)
            step((n if j < 0 else j) - i)
        elif text.startswith("/*", i):
            j = text.find("*/", i + 2)
            step((n if j < 0 else j + 2) - i)
        elif ch in "\"'":
            j = i + 1
            while j < n and text[j] != ch:
                j += 2 if text[j] == "\\" else 1
            out.append(Tok("string", text[i:j + 1], line, col))
            step(j + 1 - i)
        elif ch.isalpha() or ch == "_":
            j = i
            while j < n and (text[j].isalnum() or text[j] == "_"):
                j += 1
            out.append(Tok("ident", text[i:j], line, col))
            step(j - i)
        elif ch.isdigit() or (ch == "." and i + 1 < n and text[i + 1].isdigit()):
            j = i
            while j < n and (text[j].isalnum() or text[j] in "._" or (
                    text[j] in "+-" and text[j - 1] in "eE" and not text[i:j].startswith(("0x", "0X")))):
                j += 1
            out.append(Tok("number", text[i:j], line, col))
            step(j - i)
        else:
            p = next((p for p in PUNCT if text.startswith(p, i)), ch)
            out.append(Tok("punct", p, line, col))
            step(len(p))
    return out


def is_double(t: Tok) -> bool:
    s = t.text.lower()
    if s.startswith("0x"):
        return False
    return ("." in s or "e" in s) and not s.endswith("f")


def check(text: str, file: str, port: bool = False) -> None:
    """Raise on the first construct Blink would refuse, at its line and column: C++ that
    Blink lacks, and a construct the Blink table marks unverified; in a port (`port`),
    one it keeps out of every port too (AVOIDED). A text that passed once passes again:
    the answer is the text's alone."""
    key = (hashlib.sha256(text.encode("utf-8", "surrogatepass")).digest(), port)
    if key in _PASSED:
        return
    mark = passed_mark(key)
    if not cache_hit(mark):  # a marker: the setup scripts' children check the text again
        _check(text, file, port)
        write_atomic(mark, lambda t: Path(t).write_text(""))
    _PASSED.add(key)


def passed_mark(key: tuple) -> Path:
    """The marker of a text check() passed: its key, with this checker's source and the
    Blink table's (the constructs it holds a text to) in the name."""
    import transpile
    h = hashlib.sha256(key[0] + bytes([key[1]]))
    for f in (Path(__file__), Path(transpile.__file__).parent / "backends" / "blink" / "table.py"):
        h.update(f.read_bytes())
    return cache_dir() / "blink" / f"{h.hexdigest()[:24]}.checked"


def _check(text: str, file: str, port: bool = False) -> None:
    toks = [t for t in tokens(text) if not (t.kind == "punct" and t.text == "#")]
    toks = drop_directives(text, toks)
    for k, t in enumerate(toks):
        why = construct(toks, k)
        if why:
            raise FormaError(f"does not compile as Blink: {why}", file, Pos(t.line, t.col), text)
    functions = definitions(toks)
    for why, t in [recursion(functions), ambiguous_overloads(functions, toks),
                   early_return(toks) if port else (None, None)]:
        if why:
            raise FormaError(f"does not compile as Blink: {why}", file, Pos(t.line, t.col), text)
    from transpile.backends.blink.table import AVOIDED, CONSTRUCTS
    for key, t in constructs(text).items():
        what, source, verified = CONSTRUCTS[key]
        if not verified:
            raise FormaError(f"is written with {what}, which no public kernel shows compiling "
                             "(the Blink table's CONSTRUCTS)", file, Pos(t.line, t.col), text)
        if port and key in AVOIDED:
            raise FormaError(f"is written with {what}, which only the published port shows: "
                             "no port is (the Blink table's AVOIDED)", file, Pos(t.line, t.col), text)


# the words that are a construct of the Blink table's CONSTRUCTS by themselves
CONSTRUCT_WORDS = {"template": "template", "inline": "inline", "switch": "switch",
                   "case": "switch", "do": "do", "uint": "uint", "unsigned": "uint"}


def constructs(text: str) -> dict:
    """The CONSTRUCTS (transpile/backends/blink/table.py) a kernel is written with, each
    at its first token; non-ascii at its first character, comments included."""
    found = {}
    for i, line in enumerate(text.split("\n")):
        bad = next((j for j, c in enumerate(line) if not (" " <= c <= "~" or c == "\t")), None)
        if bad is not None:
            found["non-ascii"] = Tok("char", line[bad], i + 1, bad + 1)
            break
    toks = drop_directives(text, [t for t in tokens(text) if not (t.kind == "punct" and t.text == "#")])
    params = {toks[k + 1].text for k, t in enumerate(toks[:-1])  # template <class T>: T
              if t.text == "class" and k and toks[k - 1].text in ("<", ",")}
    for k, t in enumerate(toks):
        prev = toks[k - 1] if k else None
        if t.kind == "ident" and t.text in CONSTRUCT_WORDS:
            found.setdefault(CONSTRUCT_WORDS[t.text], t)
        elif t.text == "&" and prev is not None and (prev.text in TYPES or prev.text in params):
            found.setdefault("reference", t)                     # float& r, T& i
        elif t.text == "[" and k > 1 and prev.kind == "ident" and toks[k - 2].text in TYPES:
            found.setdefault("array", t)                         # float w[3]
        elif t.text == "?":
            found.setdefault("conditional", t)
    functions = definitions(toks)
    templates = {f.name for f in functions if f.template}
    seen: dict = {}
    for f in functions:
        if f.template:
            continue
        if f.name in templates:
            found.setdefault("template-beside-function", f.at)
        if f.name in seen and seen[f.name] != f.params:
            found.setdefault("overload", f.at)
        seen.setdefault(f.name, f.params)
    return found


def drop_directives(text: str, toks: list) -> list:
    """Tokens outside preprocessor lines (`#define`, `#include` name no C++ constructs)."""
    lines = text.split("\n")
    directive = {i + 1 for i, l in enumerate(lines) if l.lstrip().startswith("#")}
    return [t for t in toks if t.line not in directive]


def construct(toks: list, k: int) -> str | None:
    t = toks[k]
    prev = toks[k - 1] if k else None
    nxt = toks[k + 1] if k + 1 < len(toks) else None
    if t.kind == "number" and is_double(t):
        return f"the unsuffixed literal '{t.text}' is a double (write '{t.text}f')"
    if t.kind == "ident" and t.text in REFUSED_WORDS and not (
            t.text == "class" and prev is not None and prev.text in ("<", ",")):  # template <class T>
        return REFUSED_WORDS[t.text]
    if t.kind != "punct":
        return None
    after_operand = prev is not None and (prev.kind in ("ident", "number", "string")
                                          or prev.text in OPERAND_END)
    if t.text in ("[", "[[") and (not after_operand or (prev.kind == "ident" and prev.text == "return")):
        return "a lambda (Blink's language features have none)" if t.text == "[" else \
            "an attribute (not in Blink's language features)"
    if t.text == "->":
        return "'->' (a pointer: Blink documents none)"
    if t.text == "*" and prev is not None and (prev.text in TYPES or prev.text == "const"):
        return f"a pointer type '{prev.text}*' (Blink documents none)"
    if t.text in ("*", "&") and prev is not None and prev.text in EXPR_START and (
            prev.kind != "ident" or prev.text == "return") and nxt is not None and nxt.kind == "ident":
        what = "taking an address" if t.text == "&" else "dereferencing a pointer"
        return f"'{t.text}{nxt.text}' is {what} (Blink documents no pointers)"
    return None


@dataclass
class Function:
    name: str
    params: list      # the parameters' type names
    template: bool
    at: Tok
    calls: list       # (name, argument count) in the body


def definitions(toks: list) -> list:
    """The kernel's functions: `TYPE NAME ( ... ) {` with the calls in each body."""
    out = []
    for k, close, end in bodies(toks):
        t = toks[k]
        template = any(x.text == "template" for x in toks[max(0, k - 12):k] if x.line == t.line)
        params = [g[0].text if g else "" for g in split_args(toks[k + 2:close])]
        calls = [(toks[j].text, len(split_args(toks[j + 2:matching(toks, j + 1)])))
                 for j in range(close + 2, end) if toks[j].kind == "ident"
                 and toks[j + 1].text == "("]
        out.append(Function(t.text, params, template, t, calls))
    return out


def bodies(toks: list):
    """(its name's index, its `)`'s, its body's `}`'s) for each function definition
    `TYPE NAME ( ... ) { ... }`, in order."""
    k = 0
    while k < len(toks) - 2:
        t = toks[k]
        if t.kind == "ident" and toks[k + 1].text == "(" and k and (
                toks[k - 1].kind == "ident" or toks[k - 1].text in ("&", ">")):
            close = matching(toks, k + 1)
            if close + 1 < len(toks) and toks[close + 1].text == "{":
                end = matching(toks, close + 1)
                yield k, close, end
                k = end
                continue
        k += 1


def early_return(toks: list):
    """(why, token) of a `return` before the end of a function in a port, else (None,
    None): Blink drops a conditional early return from a called function while Vectorize
    is on (the node's default), with no warning (the published port, measured in Nuke
    17.1), so every function of a port returns once, as its last statement."""
    for k, close, end in bodies(toks):
        last = _last_statement(toks, close + 2, end)
        for j in range(close + 2, end):
            if toks[j].text == "return" and j != last:
                return (f"a return before the end of {toks[k].text}() (Blink drops a conditional "
                        "early return while Vectorize is on: a port's functions return "
                        "once, last)", toks[j])
    return None, None


def _last_statement(toks: list, a: int, end: int) -> int:
    """The index of the first token of the body's last top-level statement."""
    start, k = a, a
    while k < end:
        if toks[k].text in ("(", "[", "{"):
            k = matching(toks, k)
            if toks[k].text == "}" and k + 1 < end:  # a block statement ends there
                start = k + 1
        elif toks[k].text == ";" and k + 1 < end:
            start = k + 1
        k += 1
    return start


def matching(toks: list, k: int) -> int:
    """The index of the bracket that closes toks[k]."""
    pair = {"(": ")", "{": "}", "[": "]"}[toks[k].text]
    depth = 0
    for j in range(k, len(toks)):
        if toks[j].text == toks[k].text:
            depth += 1
        elif toks[j].text == pair:
            depth -= 1
            if depth == 0:
                return j
    return len(toks) - 1


def split_args(toks: list) -> list:
    """Top-level comma-separated groups of tokens (none for an empty list)."""
    groups, cur, depth = [], [], 0
    for t in toks:
        if t.text in ("(", "[", "{"):
            depth += 1
        elif t.text in (")", "]", "}"):
            depth -= 1
        if t.text == "," and depth == 0:
            groups.append(cur)
            cur = []
        else:
            cur.append(t)
    if cur:
        groups.append(cur)
    return [g for g in groups if g and g[0].text != "void"] if groups != [[]] else []


def recursion(functions: list):
    """A function that reaches itself through calls (by name and argument count). Tokens
    cannot tell overloads of one arity apart (egg(float2, float2) calling egg(float3,
    float3)), so such a set is no node of the graph: the plate's own recursion is refused
    before this by glslang, which resolves every call."""
    graph: dict = {}
    count: dict = {}
    for f in functions:
        key = (f.name, len(f.params))
        count[key] = count.get(key, 0) + 1
        graph.setdefault(key, (f, set()))[1].update(f.calls)
    graph = {k: v for k, v in graph.items() if count[k] == 1}
    for key in graph:
        seen, todo = set(), list(graph[key][1])
        while todo:
            c = todo.pop()
            if c == key:
                return (f"recursion: {key[0]}() calls itself (Blink, like GLSL, has no "
                        "recursion)", graph[key][0].at)
            if c in graph and c not in seen:
                seen.add(c)
                todo.extend(graph[c][1])
    return None, None


def ambiguous_overloads(functions: list, toks: list):
    """A call, with an expression argument where the overloads differ, to a non-template
    overload set on vectors of different widths (float2/float3 ...)."""
    sets: dict = {}
    for f in functions:
        if not f.template:
            sets.setdefault((f.name, len(f.params)), []).append(f)
    differ = {}
    for key, fs in sets.items():
        # where the overloads take vectors of different widths; a position where one of
        # them takes a scalar is left alone: a scalar expression resolves (measured), and
        # tokens cannot tell a scalar expression from a vector one
        scalar = {i for f in fs for i, x in enumerate(f.params) if x in ("float", "int")}
        at = {i for a in fs for b in fs for i, (x, y) in enumerate(zip(a.params, b.params))
              if x != y and x in VECTORS and y in VECTORS and i not in scalar}
        if at:
            differ[key] = (at, "/".join(sorted({f.params[i] for f in fs for i in at})))
    names = {f.name for f in functions}
    heads = {id(f.at) for f in functions}
    for k, t in enumerate(toks[:-1]):
        if t.kind != "ident" or toks[k + 1].text != "(" or id(t) in heads:
            continue
        args = split_args(toks[k + 2:matching(toks, k + 1)])
        if (t.text, len(args)) not in differ:
            continue
        at, widths = differ[(t.text, len(args))]
        for i in sorted(at):
            if not plain(args[i], names):
                return (f"{t.text}() is overloaded on {widths} and called with an expression: "
                        "Blink's vector operators return expression templates, so the call is "
                        "ambiguous in Nuke (pass a variable or a constructed vector, or write a "
                        "template, as the published port does)", args[i][0])
    return None, None


def plain(group: list, functions: set) -> bool:
    """A variable (with members and indices), a literal, a vector constructor or a call of
    the kernel's own function: each a value of its declared type, not an expression."""
    if all(t.kind in ("ident", "number") or t.text in (".", "[", "]") for t in group):
        return True
    head = group[0]
    if head.kind == "ident" and len(group) > 1 and group[1].text == "(" and (
            head.text in VECTORS or head.text in functions):
        return matching(group, 1) == len(group) - 1
    return False
