"""Blink dialect hooks on the one writer: types, literals, parameters, qualifiers."""
from __future__ import annotations

from ... import ast as A
from ...encode import ascii_text
from ...errors import FormaError
from ..common import PortWriter
from ...writer import TRAIL
from .table import REFUSED_TYPES, TYPES


def _ascii_lines(text: str) -> str:
    """ascii_text line by line: an entry may hold the line breaks of an expression the
    plate wrapped, which stay breaks (and its tabs, whitespace, become spaces)."""
    return "\n".join(ascii_text(x.expandtabs(4)) for x in text.split("\n"))


class BlinkWriter(PortWriter):
    def text(self) -> str:
        """Every line in printable ASCII (encode.ascii_text), before trailing comments
        are aligned. Only a comment can hold anything else: names are ASCII by GLSL
        ES's grammar and strings go through cpp_string, so the code is unchanged."""
        self.lines = [TRAIL.join(_ascii_lines(part) for part in line.split(TRAIL))
                      for line in self.lines]
        return super().text()

    def type_name(self, spec: A.TypeSpec) -> str:
        if spec.name in REFUSED_TYPES:
            raise FormaError(f"{REFUSED_TYPES[spec.name]} cannot be carried to Blink "
                             f"('{spec.name}')", pos=spec.pos)
        return TYPES.get(spec.name, spec.name)

    def literal(self, e: A.Literal) -> str:
        if e.kind == "float" and not e.text.endswith(("f", "F")):
            return e.text + "f"  # a bare literal is a double in C++
        return e.text

    def call_name(self, e: A.Call) -> str:
        if e.fn == "ctor":
            return self.type_name(A.TypeSpec(e.name, pos=e.pos))
        return e.name

    def param(self, p: A.Param) -> str:
        """`out`/`inout` become references (`float&` compiles in Blink: TomMinor's
        sdf_test.nk in targets.md); `in` is C++'s default."""
        ref = "&" if ("out" in p.quals or "inout" in p.quals) else ""
        const = "const " if "const" in p.quals else ""
        text = f"{const}{self.type_spec(p.type)}{ref}"
        return text + (" " + p.name if p.name else "")

    def var_quals(self, d: A.VarDecl) -> list:
        return [q for q in d.quals if q == "const"]

    def precision_qual(self, precision) -> str:
        return ""  # C++ has no precision qualifiers

    def ret_quals(self, fn: A.FunctionDef) -> list:
        return []  # a return type's are precision qualifiers, which C++ has none of

    def expr_Paren(self, e: A.Paren) -> str:
        """A constructor in parentheses is printed bare: C++ reads `(int3(int(f(float(x)))))
        & y` as a C-style cast of `&y` to a function type (the most vexing parse; g++ says
        "redefinition of int (*f)(float)"), and a call needs no parentheses of its own."""
        if isinstance(e.inner, A.Call) and e.inner.fn == "ctor":
            return self.expr(e.inner)
        return super().expr_Paren(e)

    def expr_Unary(self, e: A.Unary) -> str:
        if e.op == "+":  # a unary plus is the value itself; Blink's vectors define none
            return self.sub(e.operand, 12)
        return super().expr_Unary(e)
