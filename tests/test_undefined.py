"""transpile/undefined.py: the values GLSL ES leaves undefined, found on the tree; the
Blink kernel's zero for such a local; the failing check row that says so."""
from __future__ import annotations

import pytest

from transpile import undefined
from transpile.parser import parse
from transpile.typecheck import check


def found(src: str) -> list[str]:
    unit = parse(src)
    check(unit)
    return [str(u) for u in undefined.find(unit)]


@pytest.mark.parametrize("src, says", [
    ("float f() { float t; t += 1.0; return t; }", "'t' may be read before it is written (1:22)"),
    ("float f(float x) { float w; for (int i = 0; i < 3; i++) { w = w + x; } return w; }",
     "'w' may be read"),
    ("float f(bool c) { float t; if (c) { t = 1.0; } return t; }", "'t' may be read"),
    ("float f(int n) { float t; for (int i = 0; i < n; i++) { t = 1.0; } return t; }",
     "'t' may be read"),
    ("void f(out vec4 o, bool c) { if (c) { o = vec4(1.0); } }",
     "the out parameter 'o' may be returned unwritten (1:8)"),
    ("void f(out vec4 o) { o += vec4(1.0); }", "'o' may be read"),
    ("void f(out float o, bool c) { if (c) { return; } o = 1.0; }", "may be returned unwritten (1:40)"),
    # a global without an initialiser enters main undefined (ES 3.00 4.3), through calls
    ("float g; void h() { g += 1.0; } void main() { h(); }", "'g' may be read before it is written (1:21)"),
    ("float g; float k() { return g; } void main() { float x = k(); g = 1.0; }",
     "'g' may be read before it is written (1:29)"),
    ("float g; void w(bool c) { if (c) { g = 1.0; } } void main() { w(true); float x = g; }",
     "'g' may be read"),
    # smoothstep's edges the same number (ES 3.00 8.3, 0 / 0): a sweep's smoothstep(0.2, 0.2, d)
    ("float f(float d) { return smoothstep(0.2, 0.2, d); }",
     "smoothstep() with equal edges (1:27: 0 / 0, which 8.3 leaves undefined)"),
    ("float f(float d) { return smoothstep(-0.5, -(.5), d); }", "smoothstep() with equal edges"),
])
def test_a_value_glsl_leaves_undefined_is_found(src, says):
    assert any(says in f for f in found(src)), found(src)


@pytest.mark.parametrize("src", [
    "float f(bool c) { float t; if (c) { t = 1.0; } else { t = 2.0; } return t; }",
    "float f() { float a[3]; for (int i = 0; i < 3; i++) { a[i] = 1.0; } return a[1]; }",
    "void f(out vec4 o, bool c) { if (c) { o = vec4(1.0); return; } o = vec4(0.0); }",
    "void f(out vec3 o) { o.x = 1.0; o.yz = vec2(0.0); }",   # a part counts as the whole
    "void g(out float x) { x = 1.0; } float f() { float t; g(t); return t; }",
    "void f(inout float x) { x += 1.0; }",
    "float f(int k) { float t; switch (k) { case 0: t = 1.0; break; default: t = 2.0; } return 0.0; }",
    "float f(bool c) { float t; if (c) { discard; } else { t = 1.0; } return t; }",
    "float f(bool c) { float t; float u = c ? (t = 1.0) : 2.0; return u; }",
    # written by a call before it is read, or given a value where it is declared
    "float g; void w() { g = 1.0; } float k() { return g; } void main() { w(); float x = k(); }",
    "float g = 2.0; void main() { g += 1.0; }",
    "uniform float u; void main() { float x = u; }",
    "float g; float k() { return g; }",  # never called from main: no path reads it
    "float f(float d, float e) { return smoothstep(0.0, 0.5, d) + smoothstep(e, e, d); }",
    "float f(float d) { return smoothstep(0.49, 0.47, d); }",  # reversed: an inverted step
])
def test_a_value_written_first_on_every_path_is_not(src):
    assert found(src) == []


def test_the_blink_kernel_starts_such_a_local_at_zero(tmp_path):
    """C++ would leave it what the stack held, run to run; WGSL's var is zero."""
    from test_wgsl import plate_with
    from harness.targets import TARGETS
    from transpile.plate import load_plate
    plate_with(tmp_path, "float march(float d) { float t; for (int i = 0; i < 4; i++) { t += d; } "
               "return t; }", "return vec3(march(uv.x));")
    plate = load_plate(tmp_path / "w.glsl")
    text = TARGETS["blink"].emit(plate)
    assert "float t = 0.0f;" in text
    TARGETS["blink"].validate(text, "w.blink", plate)


def test_the_blink_kernel_starts_such_an_array_at_zero_and_renders_as_its_simt_build(tmp_path):
    """An array summed into before it is written (a public shader's bignum multiply)."""
    from test_wgsl import plate_with
    from harness import simt_equal
    from harness.targets import TARGETS
    from transpile.plate import load_plate
    plate_with(tmp_path, "float sum(float d) { float r[3]; for (int i = 0; i < 3; i++) { "
               "r[i] += d * float(i); } return r[0] + r[1] + r[2]; }",
               "return vec3(sum(uv.x));")
    plate = load_plate(tmp_path / "w.glsl")
    text = TARGETS["blink"].emit(plate)
    assert all(f"r[{k}] = 0.0f;" in text for k in range(3)), text
    TARGETS["blink"].validate(text, "w.blink", plate)
    assert simt_equal.compare(plate).same  # the scalar build no longer reads its stack


def test_a_failing_row_names_the_shaders_undefined_values(tmp_path):
    from harness.check import undefined_note
    from test_wgsl import plate_with
    from transpile.plate import load_plate
    plate_with(tmp_path, "void paint(out vec3 c, float x) { if (x > 0.5) { c = vec3(x); } }",
               "vec3 c = vec3(0.25); paint(c, uv.x); return c;")
    note = undefined_note(load_plate(tmp_path / "w.glsl"))
    assert "undefined values" in note and "the out parameter 'c' may be returned unwritten" in note
    plate_with(tmp_path, "", "return vec3(uv, 0.5);", name="v")
    assert undefined_note(load_plate(tmp_path / "v.glsl")) == ""
