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
`do`, `goto`, a preprocessor line, a `?:` stepped by ++ or -- (each lane may name
another variable; one assigned to is a store to each side on its own lanes).
"""
from __future__ import annotations

import functools

from . import kernel_check
from .kernel_check import matching

ASSIGN = {"=", "+=", "-=", "*=", "/=", "%=", "&=", "|=", "^=", "<<=", ">>="}
# what no kernel reaches here with (kernel_check refuses each, the Blink table's
# CONSTRUCTS: no public kernel shows them), named all the same
REFUSED = {"switch": "a switch", "case": "a switch", "default": "a switch", "goto": "goto",
           "do": "do ... while", "#": "a preprocessor line",
           "sizeof": "sizeof (a float is eight lanes here)"}
# what a side of ?:, && or || may hold to be evaluated on every lane: no call but a
# conversion, no index, no write, no integer division (a zero divisor would trap)
PLAIN_PUNCT = {"(", ")", "+", "-", "*", "<", ">", "<=", ">=", "==", "!=", "!", ".", "&",
               "|", "^", "~", "<<", ">>", "?", ":", "&&", "||", ","}
CONVERSIONS = kernel_check.TYPES | {"true", "false"}
MATHS = {"sin", "cos", "tan", "asin", "acos", "atan", "atan2", "exp", "log", "log2", "log10",
         "sqrt", "rsqrt", "floor", "ceil", "round", "fabs", "rcp", "sign", "pow", "fmod", "min",
         "max", "clamp", "abs", "dot", "length", "normalize", "cross"}  # blink.h's: none writes
SERIAL = "forma_simt::Serial forma_simt_z;"


class Unsupported(Exception):
    """The kernel holds what the SIMT build does not carry; the scalar build renders it."""


@functools.lru_cache(maxsize=128)
def translation_unit(text: str) -> str:
    """The SIMT build's translation unit of this kernel text (the text's alone: made
    once, where a render asks for it every time)."""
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
        return self.simple(k, semi), semi + 1

    def simple(self, a: int, b: int) -> str:
        """A statement that is an expression or a declaration, toks[a:b] (its `;` at b).
        One that indexes and does nothing but compute and store runs once for each index
        its lanes name apart (simt.h's Serial), each pass on the lanes of one: a pass
        recomputes everything for its lanes and the store writes them alone. Any other
        runs once, and an index its lanes name apart stops the run (the scalar build)."""
        chosen = self.choice_store(a, b)
        if chosen is not None:
            return chosen
        text = self.expr(a, b) + ";"
        if not self.indexes(a, b) or not self.pure(a, b):
            return text
        toks = self.toks
        at = self.top(a, b, ASSIGN)
        ty = a + (toks[a].text == "const")
        # a declaration: a type's name, then the variable's (T v = ..., auto v = ...)
        decl = toks[a].text == "const" or (toks[a].kind == "ident" and ty + 1 < b
                                            and toks[ty + 1].kind == "ident")
        if not decl:
            return f"{{ {SERIAL} do {{ {text} }} while (forma_simt_z.next()); }}"
        # a declaration: declared, then stored a pass each
        # declared before the passes as its type's zero (a template's T too; auto has no
        # type without its value)
        if not (at and at[0] == ty + 2 and toks[ty].kind == "ident" and toks[ty].text != "auto"
                and toks[ty + 1].kind == "ident" and not self.top(a, b, {","})):
            return text
        name = toks[ty + 1].text
        return (f"{toks[ty].text} {name}; {{ {SERIAL} do {{ {name} = {self.assign(at[0] + 1, b)}; }} "
                "while (forma_simt_z.next()); }")

    def choice_store(self, a: int, b: int) -> str | None:
        """`(c ? x : y).z = v;`, where each lane names another variable: the value first
        (C++17 sequences an assignment's right side first), then the condition, then the
        store to each side on its own lanes (simt.h's on); None for another statement."""
        toks = self.toks
        if toks[a].text != "(" or matching(toks, a) >= b:
            return None
        close = matching(toks, a)
        ops = self.top(close + 1, b, ASSIGN)
        if not ops or not self.top(a + 1, close, {"?"}) or self.top(close + 1, ops[0], {"?"}) \
                or self.top(a, b, {","}):
            return None
        at, v = ops[0], self.name("v")
        tail = self.primary(close + 1, at)
        return (f"{{ auto {v} = {self.assign(at + 1, b)}; "
                f"{self.stores(a + 1, close, f'{tail} {toks[at].text} {v}')} }}")

    def stores(self, a: int, b: int, rest: str) -> str:
        """toks[a:b] a variable, or `c ? x : y` of them, each stored to by `rest`."""
        if self.toks[a].text == "(" and matching(self.toks, a) == b - 1:
            return self.stores(a + 1, b - 1, rest)  # (c ? (d ? x : y) : z)
        marks = self.top(a, b, {"?", ":"})
        if not marks:
            return f"{self.primary(a, b)} {rest};"
        q, colon = marks[0], self.colon(marks)
        if self.toks[q].text != "?" or colon is None:
            raise Unsupported(f"a ?: written to at line {self.toks[q].line}")
        c = self.name("c")
        return (f"{{ forma_simt::M {c} = forma_simt::M({self.lor(a, q)}); "
                f"forma_simt::on({c}, [&]() {{ {self.stores(q + 1, colon, rest)} }}); "
                f"forma_simt::on(!{c}, [&]() {{ {self.stores(colon + 1, b, rest)} }}); }}")

    def colon(self, marks: list) -> int | None:
        """The ':' of the '?' at marks[0], past any ?: nested in its middle."""
        depth = 0
        for k in marks[1:]:
            if self.toks[k].text == "?":
                depth += 1
            elif depth:
                depth -= 1
            else:
                return k
        return None

    def indexes(self, a: int, b: int) -> bool:
        """Whether toks[a:b] index by anything but a number."""
        toks = self.toks
        return any(t.text == "[" and not (toks[k + 1].kind == "number" and toks[k + 2].text == "]")
                   for k, t in enumerate(toks[a:b], a))

    def pure(self, a: int, b: int) -> bool:
        """Nothing in toks[a:b] writes but one assignment at its top, or one step of the
        whole (`a[k]++`): no call but a conversion or a documented maths function."""
        toks, stores = self.toks, self.top(a, b, ASSIGN)
        steps = [k for k in range(a, b) if toks[k].text in ("++", "--")]
        if len(stores) > 1 or steps and (steps != [a] and steps != [b - 1] or stores):
            return False
        for k in range(a, b):
            t = toks[k]
            if t.text in ASSIGN and k not in stores:
                return False
            if t.kind == "ident" and k + 1 < b and toks[k + 1].text == "(" and \
                    t.text not in CONVERSIONS | MATHS:
                return False
        return True

    def if_(self, k: int, loop: str | None) -> tuple[str, int]:
        close = matching(self.toks, k + 1)
        cond = self.expr(k + 2, close)
        then, j = self.statement(close + 1, loop)
        c, off = self.name("c"), f"{loop}.off" if loop else "forma_simt::NONE"
        if self.indexes(k + 2, close) and self.pure(k + 2, close) and not self.top(k + 2, close, ASSIGN):
            cond = f"forma_simt::M({cond})"  # a pass for each index the lanes name apart
            text = (f"{{ forma_simt::M {c}; {{ {SERIAL} do {{ {c} = {cond}; }} "
                    f"while (forma_simt_z.next()); }} ")
        else:
            text = f"{{ forma_simt::M {c} = forma_simt::M({cond}); "
        text += f"{{ forma_simt::Scope forma_simt_s({c}, {off}); if (forma_simt_s.any) {then} }}"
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
        if self.chooses(a, at):  # (c ? x : y)[i] = v, not a statement of its own
            raise Unsupported(f"a ?: written to at line {self.toks[at].line}: its lanes name "
                              "different variables")
        return f"{self.primary(a, at)} {self.toks[at].text} {self.assign(at + 1, b)}"

    def cond(self, a: int, b: int) -> str:
        marks = self.top(a, b, {"?", ":"})
        if not marks or self.toks[marks[0]].text != "?":
            return self.lor(a, b)
        q, colon = marks[0], self.colon(marks)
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

    def chooses(self, a: int, b: int) -> bool:
        """Whether toks[a:b], a place written to, names it by a ?: (one inside an index
        chooses the index, not the place)."""
        k = a
        while k < b:
            if self.toks[k].text == "[":
                k = matching(self.toks, k) + 1
                continue
            if self.toks[k].text == "?":
                return True
            k += 1
        return False

    def stepped_choice(self, k: int, a: int, b: int) -> bool:
        """Whether the ++ or -- at k steps a bracketed ?: beside it ((c ? x : y).z++)."""
        toks = self.toks
        j = k - 1
        while j > a and (toks[j].kind == "ident" and toks[j - 1].text == "." or toks[j].text == "]"):
            j = j - 2 if toks[j].kind == "ident" else self.opening(j, a) - 1
        if j >= a and toks[j].text == ")":
            return any(t.text == "?" for t in toks[self.opening(j, a):j])
        if k + 1 < b and toks[k + 1].text == "(":
            return any(t.text == "?" for t in toks[k + 1:matching(toks, k + 1) + 1])
        return False

    def opening(self, j: int, a: int) -> int:
        """The bracket in toks[a:j] that toks[j] closes."""
        return next(i for i in range(j, a - 1, -1)
                    if self.toks[i].text in ("(", "[", "{") and matching(self.toks, i) == j)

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
            if t.text in ("++", "--") and self.stepped_choice(k, a, b):
                raise Unsupported(f"a ?: stepped at line {t.line}: its lanes name different variables")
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
    build's do (abs(3) is abs(int), forma_mod(7.0f, 4.0f) deduces float); else the token.
    An integer literal C++ types otherwise than int (a suffix, past INT_MAX: unsigned or
    long arithmetic) has no lanes of its type here."""
    if t.kind == "number":
        text = t.text.lower()
        hexa = text.startswith("0x")
        if (hexa and "p" in text) or (not hexa and ("." in text or "e" in text)) or \
                (not hexa and text.endswith("f")):
            return f"forma_simt::F({t.text})"
        digits = text.rstrip("ul")
        if digits != text or int(digits, 16 if hexa else 8 if digits.startswith("0") and
                                  len(digits) > 1 else 10) > 2147483647:
            raise Unsupported(f"the literal {t.text} at line {t.line}, not an int in C++")
        return f"forma_simt::I({t.text})"
    if t.text in ("true", "false"):
        return f"forma_simt::M({t.text})"
    return t.text
