"""The type checker against glslang's -i intermediate tree, on every shader here."""
from __future__ import annotations

import pytest
import treecmp
from conftest import ALL_SHADERS

from transpile import glslang
from transpile.parser import parse
from transpile.typecheck import check
from transpile.types import Type


@pytest.mark.parametrize("path", ALL_SHADERS, ids=lambda p: p.name)
def test_types_match_glslang(path):
    src = path.read_text(encoding="utf-8")
    unit = parse(src)
    check(unit)
    problems = treecmp.compare(unit, glslang.intermediate_tree(src))
    assert problems == []


def test_comparison_catches_a_wrong_type():
    """The comparison is not vacuous: one wrong annotation is a reported line."""
    src = "#version 300 es\nprecision highp float;\nout vec4 c;\nuniform float u;\n" \
          "void main() {\n    float x = u * 2.0;\n    c = vec4(x);\n}\n"
    unit = parse(src)
    check(unit)
    tree = glslang.intermediate_tree(src)
    assert treecmp.compare(unit, tree) == []
    mul = next(n for n in unit.walk() if getattr(n, "op", None) == "*")
    mul.ty = Type("vec2")
    assert treecmp.compare(unit, tree) != []
