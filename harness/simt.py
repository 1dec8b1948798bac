"""The kernel's own text as the SIMT build compiles it (harness/blink/simt.h): eight
pixels a run, float, int and bool each eight lanes.

C++ overloads every operator but the ones that decide what runs, so those are what is
rewritten here, in the kernel's tokens (harness/kernel_check.py), nothing else:
- `if`, `for`, `while`, `break`, `continue`: a mask of running lanes
  (simt.h's Scope and Loop), each branch and pass run while some lane needs it;
- `c ? a : b`, `a && b`, `a || b`: each side on its own lanes (`sel`, `land`, `lor`),
  or on every lane where it is plain arithmetic (`choose`, `land_all`, `lor_all`),
  always after the condition, as C++ sequences them;
- an index `a[i]`: `ix(i)`, the running lanes' one value.
What is not written here is refused (Unsupported) and the harness compiles the scalar
build alone: a `return` before a function's end (a port has one exit), `switch`,
`do`, `goto`, a preprocessor line, a `?` left of an assignment.
"""
from __future__ import annotations

from . import kernel_check
from .kernel_check import matching

ASSIGN = {"=", "+=", "-=", "*=", "/=", "%=", "&=", "|=", "^=", "<<=", ">>="}
# what no kernel reaches here with (kernel_check refuses each, the Blink table's
# CONSTRUCTS: no public kernel shows them), named all the same
REFUSED = {"switch": "a switch", "case": "a switch", "default": "a switch", "goto": "goto",
           "do": "do ... while", "#": "a preprocessor line"}
# what a side of ?:, && or || may hold to be evaluated on every lane: no call but a
# conversion, no index, no write, no integer division (a zero divisor would trap)
PLAIN_PUNCT = {"(", ")", "+", "-", "*", "<", ">", "<=", ">=", "==", "!=", "!", ".", "&",
               "|", "^", "~", "<<", ">>", "?", ":", "&&", "||", ","}
CONVERSIONS = kernel_check.TYPES | {"true", "false"}


class Unsupported(Exception):
    """The kernel holds what the SIMT build does not carry; the scalar build renders it."""


def translation_unit(text: str) -> str:
    """The SIMT build's translation unit of this kernel text."""
    toks = kernel_check.tokens(text)
    for t in toks:
        if t.text in REFUSED:
            raise Unsupported(f"{REFUSED[t.text]} at line {t.line}")
    return "#include <simt.h>\n" + Kernel(toks).text() + "\n#include <simt_runner.h>\n"


class Kernel:
    def __init__(self, toks: list):
        self.toks = toks
        self.names = 0  # the rewrite's own names: forma_simt_c1, forma_simt_l2, ...

    def name(self, kind: str) -> str:
        self.names += 1
        return f"forma_simt_{kind}{self.names}"

    def text(self) -> str:
        """The tokens, each function body rewritten."""
        out, k, toks = [], 0, self.toks
        for name, close, end in kernel_check.bodies(toks):
            out.append(" ".join(t.text for t in toks[k:close + 1]))
            out.append(self.body(close + 1, end))
            k = end + 1
        out.append(" ".join(t.text for t in toks[k:]))
        return " ".join(out)

    # ---- statements ------------------------------------------------------------------
    def body(self, a: int, end: int) -> str:
        """A function's body, toks[a] its `{`: a `return` only as its last statement."""
        parts, k = [], a + 1
        while k < end:
            if self.toks[k].text == "return":
                semi = self.until(k + 1, end, ";")
                if semi + 1 != end:
                    raise Unsupported(f"a return before the end of a function at line "
                                      f"{self.toks[k].line}")
                parts.append("return " + self.expr(k + 1, semi) + ";")
                k = semi + 1
                continue
            text, k = self.statement(k, None)
            parts.append(text)
        return "{ " + " ".join(parts) + " }"

    def statement(self, k: int, loop: str | None) -> tuple[str, int]:
        t = self.toks[k].text
        if t == "{":
            end = matching(self.toks, k)
            parts, j = [], k + 1
            while j < end:
                text, j = self.statement(j, loop)
                parts.append(text)
            return "{ " + " ".join(parts) + " }", end + 1
        if t == "if":
            return self.if_(k, loop)
        if t in ("for", "while"):
            return getattr(self, t + "_")(k)
        if t in ("break", "continue"):
            if loop is None:
                raise Unsupported(f"{t} outside a loop at line {self.toks[k].line}")
            return f"{loop}.{'brk' if t == 'break' else 'cont'}();", k + 2
        if t == "return":
            raise Unsupported(f"a return before the end of a function at line {self.toks[k].line}")
        if t == ";":
            return ";", k + 1
        semi = self.until(k, len(self.toks), ";")
        return self.expr(k, semi) + ";", semi + 1

    def if_(self, k: int, loop: str | None) -> tuple[str, int]:
        close = matching(self.toks, k + 1)
        cond = self.expr(k + 2, close)
        then, j = self.statement(close + 1, loop)
        c, off = self.name("c"), f"{loop}.off" if loop else "forma_simt::NONE"
        text = (f"{{ forma_simt::M {c} = forma_simt::M({cond}); "
                f"{{ forma_simt::Scope forma_simt_s({c}, {off}); if (forma_simt_s.any) {then} }}")
        if j < len(self.toks) and self.toks[j].text == "else":
            other, j = self.statement(j + 1, loop)
            text += (f" {{ forma_simt::Scope forma_simt_s(!{c}, {off}); "
                     f"if (forma_simt_s.any) {other} }}")
        return text + " }", j

    def for_(self, k: int) -> tuple[str, int]:
        close = matching(self.toks, k + 1)
        s1 = self.until(k + 2, close, ";")
        s2 = self.until(s1 + 1, close, ";")
        if s2 >= close:
            raise Unsupported(f"a for without two ';' at line {self.toks[k].line}")
        init = self.expr(k + 2, s1) if s1 > k + 2 else ""
        cond = self.expr(s1 + 1, s2) if s2 > s1 + 1 else "true"
        step = self.expr(s2 + 1, close) if close > s2 + 1 else ""
        lp = self.name("l")
        body, j = self.statement(close + 1, lp)
        return (f"{{ {init}; forma_simt::Loop {lp}; while ({lp}.test(forma_simt::M({cond}))) "
                f"{{ {body} {lp}.next(); {step}; }} }}"), j

    def while_(self, k: int) -> tuple[str, int]:
        close = matching(self.toks, k + 1)
        cond = self.expr(k + 2, close)
        lp = self.name("l")
        body, j = self.statement(close + 1, lp)
        return (f"{{ forma_simt::Loop {lp}; while ({lp}.test(forma_simt::M({cond}))) "
                f"{{ {body} {lp}.next(); }} }}"), j

    def until(self, a: int, b: int, what: str) -> int:
        """The first `what` in toks[a:b] outside brackets (b when none)."""
        k = a
        while k < b:
            t = self.toks[k].text
            if t in ("(", "[", "{"):
                k = matching(self.toks, k) + 1
                continue
            if t == what:
                return k
            k += 1
        return b

    # ---- expressions -----------------------------------------------------------------
    def top(self, a: int, b: int, whats: set) -> list:
        """The positions in toks[a:b] of these tokens outside brackets."""
        out, k = [], a
        while k < b:
            t = self.toks[k].text
            if t in ("(", "[", "{"):
                k = matching(self.toks, k) + 1
                continue
            if t in whats:
                out.append(k)
            k += 1
        return out

    def expr(self, a: int, b: int) -> str:
        """A comma-separated list (a declaration's declarators, a for's steps)."""
        cuts = [a - 1] + self.top(a, b, {","}) + [b]
        return ", ".join(self.assign(x + 1, y) for x, y in zip(cuts, cuts[1:]))

    def assign(self, a: int, b: int) -> str:
        ops = self.top(a, b, ASSIGN | {"?"})
        at = next((k for k in ops if self.toks[k].text in ASSIGN), None)
        if at is None:
            return self.cond(a, b)
        if any(self.toks[k].text == "?" for k in ops if k < at):
            raise Unsupported(f"a ?: left of an assignment at line {self.toks[at].line}")
        return f"{self.primary(a, at)} {self.toks[at].text} {self.assign(at + 1, b)}"

    def cond(self, a: int, b: int) -> str:
        marks = self.top(a, b, {"?", ":"})
        if not marks or self.toks[marks[0]].text != "?":
            return self.lor(a, b)
        q, depth, colon = marks[0], 0, None
        for k in marks[1:]:  # the ':' of this '?', past any nested in its middle
            if self.toks[k].text == "?":
                depth += 1
            elif depth:
                depth -= 1
            else:
                colon = k
                break
        if colon is None:
            raise Unsupported(f"a ? without its : at line {self.toks[q].line}")
        c, yes, no = self.lor(a, q), self.assign(q + 1, colon), self.assign(colon + 1, b)
        # the sides read after the condition, as C++ sequences them (an argument's
        # order is the compiler's, so a side is a lambda even where it runs on every lane)
        fn = "choose" if self.plain(q + 1, colon) and self.plain(colon + 1, b) else "sel"
        return (f"forma_simt::{fn}(forma_simt::M({c}), [&]() {{ return {yes}; }}, "
                f"[&]() {{ return {no}; }})")

    def lor(self, a: int, b: int) -> str:
        return self.logical(a, b, "||", "lor", self.land)

    def land(self, a: int, b: int) -> str:
        return self.logical(a, b, "&&", "land", self.primary)

    def logical(self, a: int, b: int, op: str, fn: str, inner) -> str:
        cuts = self.top(a, b, {op})
        if not cuts:
            return inner(a, b)
        bounds = [a - 1] + cuts + [b]
        sides = list(zip([x + 1 for x in bounds], bounds[1:]))
        text = f"forma_simt::M({inner(*sides[0])})"
        for x, y in sides[1:]:  # the right side read after the left, as C++ sequences it
            name = f"{fn}_all" if self.plain(x, y) else fn
            text = f"forma_simt::{name}({text}, [&]() {{ return forma_simt::M({inner(x, y)}); }})"
        return text

    def plain(self, a: int, b: int) -> bool:
        """Nothing in toks[a:b] can trap, write or call: safe on every lane."""
        toks = self.toks
        for k in range(a, b):
            t = toks[k]
            if t.kind == "number" or (t.kind == "punct" and t.text in PLAIN_PUNCT):
                continue
            if t.kind == "ident" and (k + 1 == b or toks[k + 1].text != "(" or t.text in CONVERSIONS):
                continue
            return False
        return True

    def primary(self, a: int, b: int) -> str:
        """Tokens as they are, but what is inside brackets rewritten, an index by ix()."""
        out, k, toks = [], a, self.toks
        while k < b:
            t = toks[k]
            if t.text in ("(", "{", "["):
                end = matching(toks, k)
                if t.text == "[" and end == k + 2 and toks[k + 1].kind == "number":
                    out.append(f"[{toks[k + 1].text}]")  # an array's size: a constant
                    k = end + 1
                    continue
                inner = self.expr(k + 1, end)
                if t.text == "[":
                    out.append(f"[forma_simt::ix({inner})]")
                else:
                    out.append(f"{t.text} {inner} {toks[end].text}")
                k = end + 1
                continue
            out.append(literal(t))
            k += 1
        return " ".join(out)


def literal(t) -> str:
    """A literal as a value of lanes, so that overloads and templates choose as the scalar
    build's do (abs(3) is abs(int), forma_mod(7.0f, 4.0f) deduces float); else the token."""
    if t.kind == "number":
        lanes = "F" if kernel_check.is_double(t) or t.text.lower().endswith("f") and not \
            t.text.lower().startswith("0x") else "I"
        return f"forma_simt::{lanes}({t.text})"
    if t.text in ("true", "false"):
        return f"forma_simt::M({t.text})"
    return t.text
