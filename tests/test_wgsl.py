"""The WGSL back end: its lowering on its own, naga's verdicts, and the validation stage.

Renders of every plate and test plate against the canonical source are in
test_render.py (the WGSL port is a target like the others); here, what each lowering
does, that naga accepts what it makes, and that what it cannot carry is refused by
name and line."""
from __future__ import annotations

import re
import textwrap

import numpy as np

import pytest
from conftest import ROOT

from harness import images, render, webgpu
from harness.targets import TARGETS
from transpile import ast as A, valid
from transpile.backends import wgsl
from transpile.backends.common import Options
from transpile.errors import FormaError
from transpile.plate import kit_text, load_plate

BODY = "// {}"


def plate_with(tmp_path, functions: str, body: str, name="w") -> str:
    """A small plate around `functions` and a plate() body; its WGSL port."""
    src = "\n".join([
        "#version 300 es", "precision highp float;", "precision highp int;",
        '/*{"FORMA": 1, "PLATE": 991, "TITLE": "wgsl", "CREDIT": "test", "FORMULA": [],'
        ' "PALETTE": "FRACTALS", "PHASE": 0.5}*/',
        kit_text("head").rstrip("\n"),
        'uniform float p_a;  // {"LABEL": "a", "DEFAULT": 0.5, "MIN": 0.0, "MAX": 1.0}',
        textwrap.dedent(functions),
        "vec3 plate(vec2 uv) {", textwrap.indent(textwrap.dedent(body), "    "), "}",
        kit_text("main").rstrip("\n"), ""])
    path = tmp_path / f"{name}.glsl"
    path.write_text(src, encoding="utf-8")
    plate = load_plate(path)
    text = TARGETS["wgsl"].emit(plate)
    TARGETS["wgsl"].validate(text, f"{name}.wgsl", plate)  # naga
    return text


def test_cheap_pure_ternaries_select_and_others_branch(tmp_path):
    text = plate_with(tmp_path, """
    float heavy(float x) { return sin(x) * cos(x); }
    mat2 pick(mat2 a, mat2 b) { return a[0].x < b[0].x ? a : b; }
    """, """
    float s = uv.x > 0.5 ? 1.0 : 0.0;
    float h = uv.y > 0.5 ? heavy(uv.x) : 0.0;
    mat2 k = pick(mat2(uv.x), mat2(uv.y));
    return vec3(s, h, k[0].x);
    """)
    assert "let s: f32 = select(0.0, 1.0, uv.x > 0.5);" in text
    # a call on one side: an if, so heavy() runs only when GLSL would run it
    assert "if (uv.y > 0.5) {" in text and "= heavy(uv.x);" in text
    assert "select(b, a" not in text  # a matrix cannot be selected (WebGL refuses ?: on a struct)


def test_out_parameters_are_pointers_and_in_parameters_written_are_copied(tmp_path):
    text = plate_with(tmp_path, """
    void grow(inout vec3 c, float by) { by *= 2.0; c = c * by; }
    void both(out float a, out float b) { a = 1.0; b = 2.0; }
    """, """
    vec3 c = vec3(uv, 0.5);
    grow(c, p_a);
    vec3 q = vec3(0.0);
    both(q.x, q.z);
    return c + q;
    """)
    assert "fn grow(c: ptr<function, vec3<f32>>, by_in: f32) {" in text
    assert "var by = by_in;" in text and "(*c) = (*c) * by;" in text
    assert "grow(&c, params.p_a);" in text
    # WGSL cannot point at a vector component: through temporaries, written back
    assert "both(&forma_p0, &forma_p1);" in text and "q.x = forma_p0;" in text


def test_glsl_mod_floors_and_scalar_bounds_splat(tmp_path):
    text = plate_with(tmp_path, "", """
    vec2 m = mod(uv - 0.5, 0.3);
    vec3 c = clamp(vec3(m, uv.x), 0.0, 1.0);
    return c;
    """)
    assert "fn forma_mod_vec2f(x: vec2<f32>, y: vec2<f32>) -> vec2<f32>" in text
    assert "forma_mod_vec2f(uv - 0.5, vec2<f32>(0.3))" in text
    assert "clamp(vec3<f32>(m, uv.x), vec3<f32>(0.0), vec3<f32>(1.0))" in text


def test_do_while_switch_and_vector_equality(tmp_path):
    text = plate_with(tmp_path, """
    float shade(int id) {
        switch (id) {
        case 0:
        case 1:
            return 0.25;
        case 2:
            return 0.5;
        }
        return 1.0;
    }
    """, """
    int n = 0;
    float k = 0.0;
    do { k += 0.1; n++; } while (n < 4);
    bool same = uv == vec2(0.5);
    return vec3(shade(int(uv.x * 3.0)), k, same ? 1.0 : 0.0);
    """)
    assert "case 0, 1: {" in text and "default: {" in text
    assert "loop {" in text and "continuing { break if !(n < 4); }" in text
    assert "all(uv == vec2<f32>(0.5))" in text


@pytest.mark.parametrize("functions, body, why", [
    ("", "int k = 1 << 32; return vec3(float(k));", "a shift by a constant outside 0..31"),
    ("", "int k = -2147483648 / -1; return vec3(float(k));", "an integer division that overflows"),
    ("", "float f = 1.0 / 0.0; return vec3(f);", "a float constant expression past f32's range"),
    ("", "float f = sqrt(-1.0); return vec3(f);", "outside its builtin's domain"),
    ("", "float f = 1e38 * 10.0; return vec3(f);", "a float constant expression past f32's range"),
    ("float f(int i) { float r = 0.0; switch (i) { case 0: float t = 1.0; case 1: t = 2.0; "
     "r = t; } return r; }", "return vec3(f(0));",
     "a switch case that falls through into the next, which reads a name the first declares"),
    ("", "float big = 1e39; return vec3(big);", "past f32's range"),
    ("const int K = int(mix(1.0, 3.0, 0.5));", "float r = 0.0; switch (int(uv.x * 3.0)) { "
     "case K: r = 1.0; break; default: r = 0.5; } return vec3(r);",
     "a switch case labelled by a constant naga cannot evaluate when compiling"),
    ("", "mat2 m = mat2(1.0); return vec4(m).xyz;", "vec4() of a matrix"),
    ("", "struct M { float a; } m; m.a = uv.x; return vec3(m.a);", "declared inside a function"),
    ("const mat2 M = true ? mat2(1.0) : mat2(2.0);", "return vec3(M[0].x);",
     "a ?: of a struct, matrix or array in a file-scope initialiser"),
    # a side that needs a temporary becomes ifs before the statement, which would run it
    # before bump(), evaluated first; WGSL has no order pass to take bump() out first
    ("float g = 0.0;\nfloat bump() { g += 1.0; return g; }\nfloat pick(float a, float b) "
     "{ return a + b; }", "g = uv.x;\nfloat r = pick(bump(), uv.y > 0.5 ? "
     "float(mat2(g) == mat2(uv.x + 1.0)) : 0.25);\nreturn vec3(r * 0.4, fract(g), 0.5);",
     "inside ?: or && / || in a statement with another side effect"),
])
def test_what_wgsl_cannot_carry_is_refused_by_name(tmp_path, functions, body, why):
    with pytest.raises(FormaError, match=re.escape(why)) as e:
        plate_with(tmp_path, functions, body)
    assert "cannot be carried to WGSL" in str(e.value) and e.value.pos.line > 0


def test_what_pasted_shaders_wrote_is_carried_and_valid(tmp_path):
    """From a sweep of public Shadertoy shaders (docs/importers.md), each once emitted
    invalid: a constructor that drops components, a builtin's value dropped, a function
    whose end is reachable, a local const as an array's size, the name `_`."""
    text = plate_with(tmp_path, """
    float side(vec2 p) { if (p.x > 2.0) { return 1.0; } else if (p.x < -2.0) { return -1.0; } }
    float[2] pair(float x) { if (x > 0.5) { return float[2](1.0, 2.0); } else if (x <= 0.5) {
        return float[2](3.0, 4.0); } }
    """, """
    vec4 c4 = vec4(uv, 0.25, 0.5);
    vec3 a = vec3(c4);
    vec3 b = vec3(uv, c4.zw);
    clamp(a, 0.0, 1.0);
    vec3(uv, 1.0);
    a;
    const int N = 3;
    float w[N] = float[N](0.1, 0.2, 0.3);
    float _ = w[2] + side(uv);
    return a * 0.5 + b * 0.25 + _ + pair(uv.x)[1];
    """)
    assert "vec3<f32>(c4.xyz)" in text and "vec3<f32>(uv, c4.zw.x)" in text
    assert "_ = clamp(a, vec3<f32>(0.0), vec3<f32>(1.0));" in text
    assert "return f32();" in text and "array<f32, 3>" in text and "return array<f32, 2>();" in text
    assert "_ = vec3<f32>(uv, 1.0);" in text and "_ = a;" in text
    assert "let _1: f32 = w[2] + side(uv);" in text


def test_naga_reports_a_located_error():
    text = "fn f() -> f32 {\n    let y: i32 = 1.5;\n    return 1.0;\n}\n"
    with pytest.raises(FormaError) as e:
        webgpu.context().module(text, "bad.wgsl")
    assert e.value.file == "bad.wgsl" and e.value.pos.line == 2 and e.value.pos.col > 0
    assert "naga, in the WGSL port as emitted:" in str(e.value) and "i32" in str(e.value)


def test_params_layout_is_what_the_struct_declares(bulb):
    layout = wgsl.layout(bulb)
    assert layout[0] == ("u_res", "vec2<f32>", 0)
    assert [o for _, _, o in layout[1:]] == list(range(8, 8 + 4 * (len(layout) - 1), 4))
    text = TARGETS["wgsl"].emit(bulb)
    struct = text.split("struct Params {")[1].split("}")[0]
    assert [l.split(":")[0].strip() for l in struct.strip().splitlines()] == [n for n, _, _ in layout]


def test_the_validation_stage_catches_what_a_lowering_broke(bulb):
    """An untyped node, and a WGSL ?: left as it was: internal errors, not ports."""
    from transpile.backends.common import prepare
    from transpile.backends.wgsl.rules import RULES
    decls = wgsl.lower(prepare(bulb, Options(), "live"))[0]
    valid.check(decls, RULES, "WGSL")  # as lowered: fine
    tern = next(n for d in decls for n in d.walk() if isinstance(n, A.Ternary))
    tern.select = False
    with pytest.raises(FormaError, match="internal error: .* neither select"):
        valid.check(decls, RULES, "WGSL")
    tern.select = True
    ident = next(n for d in decls for n in d.walk() if isinstance(n, A.Ident))
    ident.ty = None
    with pytest.raises(FormaError, match="an untyped Ident"):
        valid.check(decls, RULES, "WGSL")


def test_a_formula_that_says_kernel_ports(tmp_path):
    """The kernel's name comes from the plate, never from splitting the emitted text."""
    src = (ROOT / "tests" / "plates" / "uint_hash.glsl").read_text(encoding="utf-8")
    path = tmp_path / "uint_hash.glsl"
    path.write_text(src.replace('"FORMULA": [', '"FORMULA": [\n    "a kernel of truth, kernel K : x",'),
                    encoding="utf-8")
    plate = load_plate(path)
    for t in ("blink", "nk"):
        TARGETS[t].validate(TARGETS[t].emit(plate), f"uint_hash.{t}", plate)


def test_both_ways_of_reading_back_render_the_same():
    """The rgba32uint float bits (wgpu's GL back end) and rgba32float (Vulkan: lavapipe
    or a GPU), each where this machine has it, against the canonical render."""
    from harness import render
    from transpile.plate import load_plate
    plate = load_plate(ROOT / "tests" / "plates" / "pixel_hash.glsl")
    text = TARGETS["wgsl"].emit(plate)
    canon, _ = render.render_canonical(plate, plate.defaults())
    ran = []
    for backend in webgpu.backends():
        ctx = webgpu.context(backend)
        values = [(n, ty, off, (318.0, 256.0) if n == "u_res" else plate.defaults().get(n, 0.0))
                  for n, ty, off in wgsl.layout(plate)]
        img, _ = ctx.render(text, (318, 256), values, "pixel_hash.wgsl")
        assert np.array_equal(img[..., :3], canon[..., :3]), ctx.name
        ran.append(ctx.float_target)
    assert ran  # at least one adapter; on a machine with lavapipe, both ways


PRIMED = """
from harness import webgpu
from wgpu.backends.wgpu_native._ffi import ffi
n = webgpu.prime_types()
primed = {k: ffi._parsed_types[k][0] for k in ("WGPURenderPassDescriptor *",
          "WGPUBindGroupEntry[]", "WGPUColorTargetState[]", "WGPUTexelCopyBufferInfo *")}
for key, btype in primed.items():   # what cffi's own parse of the string gives
    with ffi._lock:
        assert btype is ffi._get_cached_btype(ffi._parser.parse_type(key)), key
    assert ffi.typeof(key) is btype, key
assert ffi.sizeof(primed["WGPURenderPassDescriptor *"].item) > 0
assert primed["WGPUBindGroupEntry[]"].kind == "array" and primed["WGPUBindGroupEntry[]"].length is None
print(n)
"""


def test_wgpus_struct_types_primed_in_one_parse_are_the_types_cffi_parses():
    """webgpu.prime_types, in a fresh interpreter (this one's may have parsed them):
    each primed type is the object cffi's own parse of its string gives, a pointer a
    pointer and an open array an open array."""
    import subprocess
    import sys
    out = subprocess.run([sys.executable, "-c", PRIMED], cwd=ROOT, capture_output=True,
                         text=True, check=True).stdout
    assert int(out) > 100  # every struct of wgpu.h, both forms


def test_a_pipeline_made_once_a_text_renders_each_render_its_own_values(tmp_path):
    """webgpu.WebGPU.pipeline: one pipeline a port text, kept; every render its own
    uniforms (a later render is not the earlier one's picture); a text naga refuses is
    refused each time, never kept."""
    text = plate_with(tmp_path, "", "return vec3(p_a, uv.x * p_a, 0.25);")
    ctx = webgpu.context()
    layout = wgsl.layout(load_plate(tmp_path / "w.glsl"))

    def drawn(a):
        values = [(n, ty, off, (8.0, 4.0) if n == "u_res" else a if n == "p_a" else 0.0)
                  for n, ty, off in layout]
        return ctx.render(text, (8, 4), values, "w.wgsl")[0]
    first, other, again = drawn(0.5), drawn(0.75), drawn(0.5)
    assert list(ctx.pipelines).count((text, None, "fs_main")) == 1
    assert np.array_equal(first, again) and first[0, 0, 0] == 0.5 and other[0, 0, 0] == 0.75
    bad = "fn f() -> f32 {\n    let y: i32 = 1.5;\n    return 1.0;\n}\n"
    for _ in range(2):
        with pytest.raises(FormaError, match="i32"):
            ctx.pipeline(bad, "bad.wgsl")
    assert (bad, None, "fs_main") not in ctx.pipelines


def test_isnan_and_isinf_read_the_bits_and_render_as_gl(tmp_path):
    """WGSL has no isnan or isinf and may assume no NaN: the helpers read the bits, so a
    NaN and an infinity made at run time are told apart as on the GL device."""
    from harness import render
    text = plate_with(tmp_path, "", """
    float z = (uv.x - 0.5) * p_a * 0.0;
    vec3 v = vec3(z / z, 1.0 / z, uv.y);
    bvec3 a = isnan(v);
    bvec3 b = isinf(v);
    return vec3(isnan(v.x) ? 1.0 : 0.0, isinf(v.y) ? 1.0 : 0.0,
                (a.x && b.y && !a.z && !b.z) ? 1.0 : 0.0);
    """, name="nan")
    assert "fn forma_isnan_vec3f(x: vec3<f32>) -> vec3<bool>" in text
    assert "(bitcast<u32>(x) & 0x7fffffffu) > 0x7f800000u" in text
    plate = load_plate(tmp_path / "nan.glsl")
    ref = render.render_canonical(plate, plate.defaults(), (8, 4))[0]
    got = TARGETS["wgsl"].render(plate, plate.defaults(), (8, 4))[0]
    assert (ref[..., :3] == 1.0).all() and np.array_equal(got, ref)


def test_derivatives_carry_as_dpdx_and_render_as_gl(tmp_path):
    """dFdx, dFdy, fwidth are WGSL's dpdx, -dpdy (WebGPU's framebuffer y runs down, GL's
    up) and fwidth; under a branch on a varying value both languages leave them
    undefined, so only uniform control flow is compared."""
    text = plate_with(tmp_path, "", """
    float w = fwidth(uv.x * 40.0);
    vec2 d = vec2(dFdx(uv.x * uv.y), dFdy(sin(uv.y * 30.0)));
    return vec3(d * 300.0 + 0.5, w);""")
    assert "fwidth(" in text and "dpdx(" in text and "dpdy(" in text
    plate = load_plate(tmp_path / "w.glsl")
    canon, _ = render.render_canonical(plate, plate.defaults())
    img, _ = TARGETS["wgsl"].render(plate, plate.defaults())
    agreement = images.compare(canon, img)
    assert agreement.failures(images.THRESHOLDS) == [], agreement
    assert canon[..., :2].std() > 0.01  # the derivatives vary across the frame


def renders_as_gl(tmp_path, name="w"):
    """The WGSL port of the plate plate_with wrote, rendered against the canonical source."""
    plate = load_plate(tmp_path / f"{name}.glsl")
    ref = render.render_canonical(plate, plate.defaults(), (16, 8))[0]
    got = TARGETS["wgsl"].render(plate, plate.defaults(), (16, 8))[0]
    return np.array_equal(got[..., :3], ref[..., :3])


def test_a_condition_that_calls_runs_before_select_reads_the_sides(tmp_path):
    text = plate_with(tmp_path, """
    float g = 0.0;
    float tick() { g += 0.3; return g; }
    """, """
    g = uv.x;
    float a = tick() > 0.6 ? g : 1.0 - g;
    float f; f = 0.25;
    float d = uv.y < 0.5 ? modf(uv.x * 4.0, f) : 0.5;
    return vec3(a, d, f);
    """)
    assert "let forma_c0: bool = tick() > 0.6;" in text
    assert "select(1.0 - g, g, forma_c0)" in text
    # modf writes f: its side is an if, never a select() that would write f everywhere
    assert "select(0.5, forma_modf" not in text
    assert renders_as_gl(tmp_path)


def test_an_out_arguments_index_is_evaluated_once(tmp_path):
    text = plate_with(tmp_path, """
    int k = 0;
    int next() { k++; return k; }
    void halve(inout float x) { x *= 0.5; }
    """, """
    float a[3] = float[3](uv.x, uv.y, 0.8);
    halve(a[next()]);
    int i = 0;
    halve(a[i++]);
    return vec3(a[0], a[1], a[2] + float(k + i) * 0.1);
    """)
    assert text.count("next()") == 1 + 1  # its definition, and one call
    assert "let forma_v0: i32 = next();" in text and "a[forma_v0] = forma_p0;" in text
    assert renders_as_gl(tmp_path)


@pytest.mark.parametrize("glsl, wgsl", [
    ("uint(-1)", "4294967295u"),
    ("1 << 31", "bitcast<i32>(2147483648u)"),
    ("2147483647 + 1", "bitcast<i32>(2147483648u)"),
    ("65536 * 65536", "= 0;"),
    ("3u << 31", "2147483648u"),
    ("-(-2147483647 - 1)", "bitcast<i32>(2147483648u)"),
    ("abs(-2147483647 - 1)", "bitcast<i32>(2147483648u)"),
    ("2891336453u << 27", "= 671088640u;"),  # the high bits drop
    ("2891336453u << (-5 & 31)", "= 671088640u;"),  # an int amount, itself in range
    # an amount that is a component of a constant vector: naga evaluates it too
    ("747796405u << (ivec4(28, 24, 39, -3).y & 31)", "= 3036676096u;"),
    ("747796405u << ivec3(1, 30, 2)[1]", "= 1073741824u;"),
    # an amount naga picks when compiling: min, max, clamp, a select of constants
    ("0x9E3779B9u << uint(max(3, 5))", "= 3337565984u;"),
    ("0x9E3779B9u << clamp(40u, 2u, 7u)", "= 465362048u;"),
    ("0x7FFFFFFF << (false ? 1 : 4)", "= bitcast<i32>(4294967280u);"),
    ("min(-3, 2) * 0x7FFFFFFF", "= bitcast<i32>(2147483651u);"),
])
def test_integer_constants_past_32_bits_are_written_as_glsl_values(tmp_path, glsl, wgsl):
    ty = "uint" if "u" in glsl else "int"
    text = plate_with(tmp_path, "", f"""
    {ty} k = {glsl};
    return vec3(float(k & {ty}(255)) / 255.0, float(k >> 28) / 16.0, uv.x);
    """)
    assert wgsl in text
    assert "1 << 31" not in text and "uint(-1)" not in text
    assert renders_as_gl(tmp_path)


def test_integer_vector_constants_past_32_bits(tmp_path):
    text = plate_with(tmp_path, "", """
    ivec2 k = ivec2(1, 3) << 31;
    uvec2 u = ~uvec2(0u) + uvec2(2u);
    return vec3(k.x < 0 ? 1.0 : 0.0, float(k.y == k.x), float(u.y) * 0.5);""")
    assert "vec2<i32>(bitcast<i32>(2147483648u), bitcast<i32>(2147483648u))" in text
    assert "vec2<u32>(1u, 1u)" in text
    assert renders_as_gl(tmp_path)


def test_constants_in_range_are_left_as_written(tmp_path):
    text = plate_with(tmp_path, "", """
    int k = 1 << 4;
    uint u = 0u - 0u;
    int m = -2147483648;
    uint n = ~0u;
    return vec3(float(k) / 16.0, float(u + n), m < 0 ? 1.0 : 0.0);""")
    assert "let n: u32 = ~0u;" in text
    assert "let k: i32 = 1 << 4;" in text and "let u: u32 = 0u - 0u;" in text
    assert "let m: i32 = -2147483648;" in text
    assert renders_as_gl(tmp_path)


def test_steps_on_swizzles_as_values(tmp_path):
    """++ and -- of several components: the value before or after, each component
    stepped (WGSL has ++ on integer scalars only)."""
    text = plate_with(tmp_path, "", """
    vec3 v = vec3(uv, 0.25) * 0.5;
    vec2 before = v.yz++;
    vec2 after = --v.xy;
    ivec2 k = ivec2(uv * 8.0);
    ivec2 was = k.yx--;
    return vec3(before.x + after.x, v.z + after.y, float(was.x + k.y) * 0.05);
    """)
    assert "v.y += 1.0;" in text and "v.z += 1.0;" in text and "k.x -= 1;" in text
    assert "++" not in text.split("fn plate")[1]
    assert renders_as_gl(tmp_path)


def test_assignments_as_values_keep_the_short_circuit_and_the_order(tmp_path):
    text = plate_with(tmp_path, """
    float g = 0.0;
    float pair(float a, float b) { return a * 0.5 + b; }
    """, """
    float a, b;
    a = b = uv.x * 0.5;
    float h = 0.0;
    if (uv.y > 0.5 && (h += 0.25) > 0.1) h += 0.5;
    float x = uv.y;
    float p = pair(x++, x);
    int n = 0;
    while ((n += 1) < 3) h += 0.1;
    return vec3(a + b, h, p * 0.5 + x * 0.1 + float(n) * 0.1);
    """)
    body = text.split("fn plate")[1]
    # the right of && runs inside an if on the left
    assert "var forma_c0: bool = uv.y > 0.5;" in body and "if (forma_c0) {" in body
    assert "pair(forma_v" in body and "while (true) {" in body
    assert renders_as_gl(tmp_path)


def test_call_arguments_are_evaluated_left_to_right(tmp_path):
    """ES 3.00 6.1.1: "evaluated at call time, exactly once, in order, from left to
    right": pair(x++, x) steps x in the first argument and reads it stepped in the
    second. (pair(x, x++), which Mesa reads after the step, the front end refuses as
    non-portable: transpile/unsequenced.py.)"""
    text = plate_with(tmp_path, "float pair(float a, float b) { return a * 0.5 + b; }", """
    float x = uv.y;
    float p = pair(x++, x);
    return vec3(p, x, 0.0);
    """)
    body = text.split("fn plate")[1]
    assert body.index("let forma_v0: f32 = x;") < body.index("x += 1.0;") < body.index(
        "pair(forma_v0, x)")


def test_a_global_passed_out_goes_through_a_copy(tmp_path):
    """GLSL copies an inout argument in and out (ES 3.00 6.1.1): a function that reads the
    global it was handed sees the value before the call, which a pointer would not give."""
    text = plate_with(tmp_path, """
    float glow = 0.2;
    float add(inout float x) { x += 0.3; return glow; }
    """, """
    glow = uv.x;
    float seen = add(glow);
    return vec3(glow, seen, 0.0);
    """)
    assert "var forma_p0: f32 = glow;" in text and "add(&forma_p0)" in text
    assert "glow = forma_p0;" in text
    assert renders_as_gl(tmp_path)


def test_a_do_while_whose_test_assigns_tests_last_in_a_while(tmp_path):
    text = plate_with(tmp_path, "", """
    float x = 0.0;
    int n = 0;
    do { x += 0.1; } while (++n < 3 && (x += 0.05) < 1.0);
    return vec3(x, float(n) * 0.1, 0.0);
    """)
    body = text.split("fn plate")[1]
    assert "loop {" not in body and "while (true) {" in body and "break;" in body
    assert renders_as_gl(tmp_path)


def test_a_for_step_of_several_statements_ends_the_body(tmp_path):
    """`i++, j--`, a swizzle's `v.xy++` and two declarations in the initialiser, which a
    WGSL for has one statement for each."""
    text = plate_with(tmp_path, "", """
    vec2 v = uv * 0.1;
    float w = 0.0;
    for (int i = 0, j = 3; i < 3; i++, j--) { w += float(j) * 0.05; }
    for (int i = 0; i < 2; v.xy++) { i++; }
    return vec3(w, v * 0.2);
    """)
    body = text.split("fn plate")[1]
    assert "var j: i32 = 3;" in body and "for (; i < 3; ) {" in body
    assert "j--;" in body and "v.y += 1.0;" in body and "for (var i: i32 = 0; i < 2; ) {" in body
    assert renders_as_gl(tmp_path)


def test_file_scope_values_naga_cannot_evaluate_are_set_as_each_pixel_starts(tmp_path):
    """mix, smoothstep, transpose... are outside naga's constant evaluator, and a
    module's initialisers are constant expressions: such a value is a var<private> that
    forma_globals() sets first, as is a constant that reads one."""
    text = plate_with(tmp_path, """
    const vec3 C = mix(vec3(0.0), vec3(1.0), 0.5);  // halfway
    const float D = C.x * 2.0;
    const float K = 0.25;
    const float A[2] = float[2](smoothstep(0.0, 1.0, 0.25), K);
    mat2 M = transpose(mat2(1.0, 2.0, 3.0, 4.0));
    const float E = mod(5.0, 3.0);
    """, """
    M[0].y += uv.x;
    return C * uv.x + vec3(D * 0.1, A[0] + A[1], M[0].y * 0.1 + E * 0.1);
    """)
    assert "var<private> C: vec3<f32>; // halfway" in text and "var<private> D: f32;" in text
    assert "const K: f32 = 0.25;" in text and "var<private> A: array<f32, 2>;" in text
    globals_fn = text.split("fn forma_globals() {")[1].split("}")[0]
    assert globals_fn.split() == """
        C = mix(vec3<f32>(0.0), vec3<f32>(1.0), 0.5);
        D = C.x * 2.0;
        A = array<f32, 2>(smoothstep(f32(0.0), 1.0, 0.25), K);
        M = transpose(mat2x2<f32>(1.0, 2.0, 3.0, 4.0));
        E = forma_mod_f32(5.0, 3.0);""".split()
    assert "forma_globals();\n    let frag_y" in text
    assert renders_as_gl(tmp_path)


def test_a_builtin_run_time_only_on_literals_gets_a_concrete_type(tmp_path):
    """naga leaves smoothstep(0.0, 1.0, 0.25)'s result abstract and refuses an abstract
    value outside a constant expression: the first argument is given its type."""
    text = plate_with(tmp_path, "", """
    float s = smoothstep(0.0, 1.0, 0.25);
    float t = mix(5u > 3u ? 0.25 : 1.0, 2.0, min(0.5, 1.0)) + mix(uv.x, 1.0, 0.5);
    return vec3(s, mix(0.0, 1.0, 0.5 * 0.5), sin(0.5) + t);
    """)
    assert "smoothstep(f32(0.0), 1.0, 0.25)" in text and "mix(f32(0.0), 1.0, 0.5 * 0.5)" in text
    assert "mix(f32(select(1.0, 0.25, 5u > 3u)), 2.0, min(0.5, 1.0))" in text
    assert "mix(uv.x, 1.0, 0.5)" in text  # a concrete argument: as written
    assert "sin(0.5) + t" in text  # evaluable: as written
    assert renders_as_gl(tmp_path)


# outside naga's constant evaluator in the installed wgpu (table.CONST_BUILTINS's note)
RUN_TIME_ONLY = {"mix": "0.0, 1.0, 0.5", "smoothstep": "0.0, 1.0, 0.5",
                 "transpose": "mat2x2<f32>()", "determinant": "mat2x2<f32>()",
                 "reflect": "vec2<f32>(), vec2<f32>()", "bitcast<u32>": "1.0",
                 "pack2x16float": "vec2<f32>()", "quantizeToF16": "1.0"}


def test_the_table_says_what_nagas_constant_evaluator_carries():
    """Each builtin of table.CONST_BUILTINS in a module-scope const validates, and those
    the table says it lacks do not: a wgpu upgrade that changes either shows here."""
    from transpile.backends.wgsl import table
    u, v = "5u", "vec3<f32>(0.5)"
    args = {"acosh": "1.5", "pow": "0.5, 0.5", "atan2": "0.5, 0.5", "min": "0.5, 0.5",
            "max": "0.5, 0.5", "step": "0.5, 0.5", "clamp": "0.5, 0.0, 1.0", "fma": "0.5, 0.5, 0.5",
            "select": "0.5, 1.0, true", "length": v, "normalize": v, "distance": f"{v}, {v}",
            "dot": f"{v}, {v}", "cross": f"{v}, {v}", "any": "vec2<bool>()", "all": "vec2<bool>()",
            **{n: u for n in ("countOneBits", "reverseBits", "firstLeadingBit", "firstTrailingBit",
                              "countLeadingZeros", "countTrailingZeros")}}

    def const_of(name, text):
        return (f"const c = {name}({text});\n"
                "@fragment fn f() -> @location(0) vec4<f32> { _ = c; return vec4<f32>(); }\n")
    for name in sorted(table.CONST_BUILTINS):
        webgpu.context().module(const_of(name, args.get(name, "0.5")), f"{name}.wgsl")
    for name, text in RUN_TIME_ONLY.items():
        assert name not in table.CONST_BUILTINS
        with pytest.raises(FormaError, match="constant expression|Not implemented"):
            webgpu.context().module(const_of(name, text), f"{name}.wgsl")


def test_modf_into_a_global_a_member_or_an_element_goes_through_a_variable(tmp_path):
    """WGSL's modf helper takes ptr<function>, which a var<private>, a member or an
    element is not: the whole part goes into a function variable, copied back after the
    call (GLSL's own convention), the element's index evaluated once."""
    text = plate_with(tmp_path, """
    struct S { float w; };
    float gw = 2.0;
    S gs = S(0.0);
    """, """
    float f = modf(uv.x * 3.0, gw);
    vec2 v = vec2(0.0);
    float g = modf(uv.y * 5.0, v.y) + modf(1.5, gs.w);
    float a[2] = float[2](0.0, 0.0);
    int i = 0;
    float h = modf(uv.x * 7.0, a[i++]);
    return vec3(f + gw * 0.1, g + v.y * 0.1 + gs.w * 0.1, h + a[0] * 0.1 + float(i) * 0.1);
    """)
    body = text.split("fn plate")[1]
    assert "forma_modf_f32(uv.x * 3.0, &forma_p0);" in body and "gw = forma_p0;" in body
    assert "gs.w = forma_p" in body and "v.y = forma_p" in body
    assert "&gw" not in body and "&gs" not in body
    assert renders_as_gl(tmp_path)


def test_a_continue_reaches_a_for_step_or_a_do_while_test_with_side_effects(tmp_path):
    """WGSL's continuing block is GLSL's for step and do-while test: what a continue
    runs. A for whose step is several statements is a loop with them there; the body's
    own x (which GLSL's step does not see) in a block of its own."""
    text = plate_with(tmp_path, "", """
    float x = 0.0;
    for (int i = 0; i < 4; x += float(i++) * 0.1) { if (x > 0.3) continue; x += 0.05; }
    float y = uv.x;
    do { y += 0.5; if (y > 1.0) continue; y += 0.1; } while ((y += 0.25) < 2.0);
    float z = 0.0;
    for (int j = 0; j < 3; z += float(j++)) { float z = 5.0; if (z > 1.0) continue; }
    return vec3(x, y * 0.2, z * 0.1);
    """)
    body = text.split("fn plate")[1]
    assert "if (!(i < 4)) {" in body and "continuing {" in body
    assert "break if !(forma_v" in body
    assert "for (" not in body  # each of these loops needs its continuing block
    assert renders_as_gl(tmp_path)


def test_a_simple_for_stays_a_for(tmp_path):
    text = plate_with(tmp_path, "", """
    float x = 0.0;
    for (int i = 0; i < 4; i++) { if (x > 0.3) continue; x += 0.1; }
    return vec3(x);
    """)
    assert "for (var i: i32 = 0; i < 4; i++) {" in text and "loop {" not in text


def test_a_do_while_test_reads_the_outer_name_the_body_shadows(tmp_path):
    """GLSL's do body is a scope of its own, ended before the test, and a for's step was
    read before its body declared anything; WGSL's continuing block sees the body's
    names, as does a test or step moved into the body: the body is a block there."""
    text = plate_with(tmp_path, "", """
    float x = 0.0;
    int n = 0;
    do { float x = 5.0; n++; } while (x < 1.0 && n < 3);
    float m = 0.0;
    do { float m = 4.0; x += m * 0.01; } while (++m < 3.0 && m < 2.0);
    float w = 0.0;
    for (int i = 0; i < 3; i++, w += 0.1) { float w = 0.5; x += w * 0.1; }
    return vec3(float(n) * 0.25 + m * 0.1, x, w);
    """)
    assert "loop {\n        {\n" in text
    body = text.split("fn plate")[1]
    # the do-while testing last in a while (true), the for's step ending its body
    assert body.count("while (true) {\n        {\n") == 1 and body.count("    {\n") >= 3
    assert renders_as_gl(tmp_path)


def test_a_shift_by_a_constant_vectors_component_past_32_bits(tmp_path):
    text = plate_with(tmp_path, "const ivec2 K = ivec2(3, 30);", """
    uint c = 5u << K.y;
    uvec2 d = uvec2(7u) << (ivec4(30, -9, 4, 31).wx & ivec2(31));
    return vec3(float(c >> 28u) / 16.0, float(d.x >> 28u) / 16.0, float(d.y >> 28u) / 16.0);
    """)
    assert "let c: u32 = 1073741824u;" in text
    assert "let d: vec2<u32> = vec2<u32>(2147483648u, 3221225472u);" in text
    # a quotient of constant vectors, shifted past 32 bits (progen)
    text = plate_with(tmp_path, "", """
    uvec2 q = (uvec2(1u, 0x9E3779B9u) / uvec2(4u, 2u)) << ivec2(27, 24);
    return vec3(float(q.x), float(q.y >> 24u) / 255.0, uv.x);
    """)
    assert "vec2<u32>(0u, 3690987520u)" in text
    assert renders_as_gl(tmp_path)
    assert renders_as_gl(tmp_path)


def test_a_case_that_falls_through_ends_with_the_next_ones_statements(tmp_path):
    """WGSL's clauses never fall through: one that does ends with a copy of what it
    falls into, along a chain, up to the break."""
    text = plate_with(tmp_path, """
    float f(int i) {
        float r = 0.1;
        switch (i) {
        case 0: r += 0.2;
        case 1: r += 0.3;
        case 2: { r *= 2.0; } break;
        case 3: r = 0.9;
        default: r -= 0.05;
        }
        return r;
    }
    """, "return vec3(f(int(uv.x * 5.0)), f(int(uv.y * 5.0)) * 0.5, 0.0);")
    fn = text.split("fn f(")[1].split("\n}")[0]
    assert fn.count("r *= 2.0;") == 3 and fn.count("r += 0.3;") == 2 and fn.count("r -= 0.05;") == 2
    assert renders_as_gl(tmp_path)


def test_a_less_than_before_a_greater_than_is_no_template_list(tmp_path):
    """WGSL reads `g1 < ... g2 > ...` in one argument list as a template list (progen:
    bvec2[2](lessThan(g1, k), greaterThan(g2, k)) failed to parse): a `<` after a name
    that a `>` follows at its level has the name in parentheses."""
    text = plate_with(tmp_path, """
    ivec2 g1 = ivec2(12, 28);
    ivec2 g2 = ivec2(-1, -2);
    """, """
    bvec2 l[2] = bvec2[2](lessThan(g1, ivec2(20, 33)), greaterThan(g2, ivec2(13, 33)));
    uint a = uint(uv.x * 9.0);
    uint b = 5u;
    bool t = a < b >> 1u;
    vec2 v = vec2(a < b ? 1.0 : 0.0, b > a ? 1.0 : 0.0);
    return vec3(float(l[0].x) * 0.5 + float(l[1].y) * 0.25, float(t), v.x * 0.5 + v.y * 0.25);
    """)
    assert "array<vec2<bool>, 2>((g1) < vec2<i32>(20, 33), g2 > vec2<i32>(13, 33))" in text
    assert "let t: bool = (a) < b >> 1u;" in text
    assert "select(0.0, 1.0, a < b)" in text  # the last argument: nothing follows it
    assert renders_as_gl(tmp_path)


def test_comparisons_of_comparisons_are_grouped(tmp_path):
    """equal(lessThan(v, w), greaterThan(v, w)) was `v < w == v > w`: a template list to
    WGSL, and its comparisons do not chain."""
    text = plate_with(tmp_path, "", """
    vec2 v = uv;
    vec2 w = vec2(0.5);
    bvec2 r = equal(lessThan(v, w), greaterThan(v, w));
    bvec2 n = notEqual(lessThanEqual(v, w), not(greaterThan(w, v)));
    return vec3(float(r.x), float(r.y), float(n.x) * 0.5 + float(n.y) * 0.25);
    """)
    assert "let r: vec2<bool> = (v < w) == (v > w);" in text
    assert "let n: vec2<bool> = (v <= w) != !(w > v);" in text
    assert renders_as_gl(tmp_path)


def test_a_constant_past_32_bits_through_a_feature_switch_keeps_the_switch(tmp_path):
    """naga evaluates `F ? a : b` of a const switch when compiling; past 32 bits at one
    setting (progen) it refused the port. Both settings are folded, so the user can
    still flip the switch in the port."""
    text = plate_with(tmp_path, """
    const bool F_glow = true;  // {"FEATURE": "glow", "LABEL": "switch glow"}
    """, """
    uvec2 l = uvec2(2891336453u, 255u) << ((F_glow ? uvec2(255u, 747796405u) : uvec2(0u, 7u))
                                          & uvec2(31u));
    return vec3(float(l.x >> 28u) / 16.0, float(l.y >> 24u) / 255.0, uv.x);
    """)
    assert ("select(vec2<u32>(2891336453u, 32640u), vec2<u32>(2147483648u, 534773760u), "
            "F_glow)") in text
    assert renders_as_gl(tmp_path)
    flipped = text.replace("const F_glow: bool = true;", "const F_glow: bool = false;")
    assert flipped != text
    webgpu.context().module(flipped, "flipped.wgsl")


def test_a_vector_built_of_a_vector_is_flattened_for_nagas_select(tmp_path):
    """naga 29 aborted the process (a panic in its constant evaluator) on select() of a
    constant vector built of a vector (progen, a baked param): its scalars, in a child
    process so a regression fails the test rather than the run."""
    import subprocess
    import sys
    src = tmp_path / "w.glsl"
    plate_src = "\n".join([
        "#version 300 es", "precision highp float;", "precision highp int;",
        '/*{"FORMA": 1, "PLATE": 991, "TITLE": "wgsl", "CREDIT": "test", "FORMULA": [],'
        ' "PALETTE": "FRACTALS", "PHASE": 0.5}*/', kit_text("head").rstrip("\n"),
        "vec3 plate(vec2 uv) {",
        "    vec3 c = mix(vec3(vec2(-1.375, 1.625), 0.3), vec3(1.0, vec2(0.5)), bvec3(false, true, false));",
        "    vec4 d = mix(vec4(vec3(vec2(0.5, 0.25), 0.75), 1.0), vec4(0.0), bvec4(false));",
        "    return c * 0.25 + d.xyz * 0.5 + uv.x;", "}", kit_text("main").rstrip("\n"), ""])
    src.write_text(plate_src, encoding="utf-8")
    port = TARGETS["wgsl"].emit(load_plate(src))
    assert "select(vec3<f32>(-1.375, 1.625, 0.3), vec3<f32>(1.0, 0.5, 0.5)" in port
    assert "vec4<f32>(0.5, 0.25, 0.75, 1.0)" in port
    (tmp_path / "w.wgsl").write_text(port, encoding="utf-8")
    code = ("import sys; from harness import webgpu; "
            "webgpu.context().module(open(sys.argv[1]).read(), 'w.wgsl')")
    run = subprocess.run([sys.executable, "-c", code, str(tmp_path / "w.wgsl")], cwd=ROOT,
                         capture_output=True, text=True, timeout=120)
    assert run.returncode == 0, run.stderr[-2000:]
    assert renders_as_gl(tmp_path)


NESTED = ROOT / "tests" / "plates" / "nested_ternaries.glsl"


def test_a_ternary_with_calls_inside_another_branches_where_it_is_evaluated():
    """A ?: whose sides call functions, inside another ?:'s side or condition, the right
    of && / || or a loop's test (tests/plates/nested_ternaries.glsl): ifs where it is
    evaluated, never select() of a call (it was refused by name: "a ?: whose sides call
    functions ..., inside ... another ?:")."""
    plate = load_plate(NESTED)
    text = TARGETS["wgsl"].emit(plate)
    TARGETS["wgsl"].validate(text, "nested_ternaries.wgsl", plate)  # naga
    body = text.split("fn plate(")[1].split("\n}\n")[0]
    for line in body.splitlines():
        assert not ("select(" in line and ("up(" in line or "mark(" in line)), line
    # three deep: one variable, set in an else-if chain
    assert "    } else if (k > 0.2) {\n        forma_t0 = up(&k, 0.05);" in body
    # the argument before the ?: is held first, and the ?:'s calls follow it
    assert body.index("let forma_v0: f32 = up(&k, 0.05);") < body.index("up(&k, 0.15)")
    assert "let c: f32 = pair(forma_v0, forma_t3);" in body
    # a do-while's test, which a continue reaches: in continuing, its ?: there too
    assert "continuing {\n            var forma_t6: bool;" in body
    # a condition that calls, on a side: first, in the side's branch, then select()
    assert "let forma_c2: bool = mark(0.15) > 0.1;" in body
    assert "select(1.0 - g, g, forma_c2)" in body


def wrong_sides(monkeypatch):
    """every ?: of scalars a select(): both sides' calls run"""
    monkeypatch.setattr(wgsl.lowering, "pure", lambda e: True)


def wrong_order(monkeypatch):
    """a ?:'s calls before the arguments written before it, as hoisting to the
    statement's start did"""
    from transpile.passes import sequence
    monkeypatch.setattr(sequence.Sequence, "after",
                        lambda self, done, x, setter, lower=None: (lower or self.lin)(x))


@pytest.mark.parametrize("wrong", [wrong_sides, wrong_order], ids=lambda f: f.__name__)
def test_the_nested_ternaries_plate_sees_a_wrong_lowering(monkeypatch, wrong):
    """The plate's picture depends on which calls run and in what order: a port that
    runs a side GLSL skips, or runs a ?:'s calls before an argument written before it,
    draws another picture (and the right one draws the canonical exactly)."""
    plate = load_plate(NESTED)
    ref = render.render_canonical(plate, plate.defaults(), (32, 32))[0][..., :3]
    right = TARGETS["wgsl"].render(plate, plate.defaults(), (32, 32))[0][..., :3]
    assert np.array_equal(right, ref)
    wrong(monkeypatch)
    port = TARGETS["wgsl"].emit(plate)
    TARGETS["wgsl"].validate(port, "nested_ternaries.wgsl", plate)
    got = TARGETS["wgsl"].render(plate, plate.defaults(), (32, 32))[0][..., :3]
    changed = np.any(np.abs(got - ref) > 1e-3, axis=-1).mean()
    assert changed > 0.1, f"{wrong.__doc__}: {changed:.3f} of the pixels moved"


def test_a_void_ternary_statement_is_an_if_of_statements(tmp_path):
    """`c ? f(k) : (d ? g(k) : f(k));` of void calls: no temporary of type void, each
    side a statement, a nested one an else if."""
    text = plate_with(tmp_path, """
    void bump(inout float k) { k += 0.25; }
    void drop(inout float k) { k -= 0.125; }
    """, """
    float k = uv.x;
    uv.x > 0.5 ? bump(k) : (uv.y > 0.5 ? drop(k) : bump(k));
    return vec3(k * 0.5);
    """)
    assert ("if (uv.x > 0.5) {\n        bump(&k);\n    } else if (uv.y > 0.5) {\n"
            "        drop(&k);\n    } else {\n        bump(&k);\n    }") in text
    assert renders_as_gl(tmp_path)


def test_a_ternary_with_calls_in_a_for_step_and_test(tmp_path):
    """A for's test and step each holding a ?: with calls inside another, and a continue:
    the test's ifs before the test in the body, the step's in continuing."""
    text = plate_with(tmp_path, """
    float up(inout float k, float by) { k = k * 1.25 + by; return k; }
    float h(inout float k) { k = k * 0.5 + 0.2; return k; }
    """, """
    float k = uv.x; float acc = 0.0;
    for (int i = 0; (i < 2 ? up(k, 0.1) : (uv.x > 0.5 ? h(k) : 0.0)) < 3.0 && i < 8;
         i += (uv.y > 0.5 ? (k > 1.0 ? int(up(k, 0.0)) : 1) : 1)) {
        if (k > 2.5) continue;
        acc += k;
    }
    return vec3(acc * 0.1, k * 0.1, 0.0);
    """)
    assert "continuing {" in text and "i += forma_t" in text
    assert renders_as_gl(tmp_path)


def test_an_int_literal_a_float_constructor_converts_is_written_as_its_value(tmp_path):
    # Danil's "Lissajous curves" writes vec3(0x1a, 0x13, 0x21): "0x1a.0" is no literal,
    # and "010.0" would be ten where GLSL's octal 010 is eight
    text = plate_with(tmp_path, "", """
    vec3 c = vec3(0x1a, 010, 0xFF) / float(0xff);
    return c * vec3(uv, 1.0);""")
    assert "vec3<f32>(26.0, 8.0, 255.0)" in text
    assert renders_as_gl(tmp_path)


def test_an_int_literal_past_int_max_converts_as_its_bits(tmp_path):
    """GLSL ES reads an int literal 0xFFFFFFFF as its 32 bits, -1, and 0x80000000 as
    -2147483648: a float constructor of it is that value, not 4294967295.0."""
    text = plate_with(tmp_path, "", """
    vec3 c = vec3(0xFFFFFFFF, 0x80000000, 1.0) * 1e-10 + vec3(0.5);
    return c * vec3(uv, 1.0);""")
    assert "vec3<f32>(-1.0, -2147483648.0, 1.0)" in text
    assert renders_as_gl(tmp_path)


def test_a_scalar_non_square_matrix_is_the_spec_s_in_the_ports_where_mesa_folds_it_wrong(tmp_path):
    """GLSL ES 3.00 5.4.2: mat4x2(-1.0) is -1 on the diagonal, 0 elsewhere, so column 3 is
    (0, 0). The generator's program 1703 (docs/difftest.md) found Mesa 22.3.6 folding the
    constant to (-1, 0) there, while a uniform's is right: the Blink and WGSL ports follow
    the spec. The finding is held as measured here; a Mesa that folds it right passes too."""
    from harness.gl import ES_VERTEX, context
    plate_with(tmp_path, "", """
    mat4x2 m = mat4x2(-1.0);
    return vec3(m[3] + 0.5, 0.5);""", name="m42")
    plate = load_plate(tmp_path / "m42.glsl")
    size = (4, 4)
    for name in ("blink", "wgsl"):
        img = TARGETS[name].render(plate, plate.defaults(), size, 0.0)[0]
        assert np.allclose(img[..., :3], 0.5), name  # column 3 of the diagonal matrix is (0, 0)

    def probe(arg: str):
        src = ("#version 300 es\nprecision highp float;\nuniform float u;\nout vec4 o;\n"
               f"void main() {{ mat4x2 m = mat4x2({arg}); o = vec4(m[3], m[1]); }}\n")
        return context().render(ES_VERTEX, src, (2, 2), {"u": 0.0}, what="probe")[0][0, 0]
    assert np.array_equal(probe("-1.0 + u"), [0, 0, 0, -1])  # Mesa's run-time constructor
    assert probe("-1.0")[:2].tolist() in ([0, 0], [-1, 0])  # its folding: (-1, 0) on 22.3.6


def test_a_struct_declared_with_several_variables_is_declared_once_on_every_target(tmp_path):
    """`struct L { ... } la, lb[2];` (a pasted shader's): the type checker declared the
    struct once per declarator, and refused the second as a redeclaration."""
    text = plate_with(tmp_path, """
    struct L { vec3 c; float w; } la, lb[2];""", """
    la.c = vec3(0.2); la.w = 0.5; lb[1].c = vec3(uv.x); lb[0].w = uv.y;
    return la.c * la.w + lb[1].c + vec3(lb[0].w);""")
    assert text.count("struct L {") == 1 and "var<private> lb: array<L, 2>;" in text
    plate = load_plate(tmp_path / "w.glsl")
    for target in ("td", "blink"):
        TARGETS[target].validate(TARGETS[target].emit(plate), f"w.{target}", plate)
    with pytest.raises(FormaError, match="expected a struct name, found 'L'"):  # two of one name
        plate_with(tmp_path, "struct L { float a; } la;\nstruct L { float b; } lb;",
                   "return vec3(la.a + lb.b);", name="v")


def test_a_variable_named_like_its_struct_hides_the_type_to_its_blocks_end(tmp_path):
    """`material material;` (pasted shaders' habit): GLSL ES hides the type in that
    block (ES 3.00 4.2, scoping); the parser took the name for the type and refused it."""
    text = plate_with(tmp_path, """
    struct material { vec3 albedo; float rough; };
    material pick(float x) { material m; m.albedo = vec3(x); m.rough = 0.5; return m; }""", """
    vec3 c = vec3(0.0);
    {
        material material = pick(uv.x);
        material.albedo += vec3(0.1);
        c = material.albedo * material.rough;
    }
    material again = pick(uv.y);  // the type's name again, past the block
    return c + again.albedo;""")
    assert "var material: material = pick(uv.x);" in text
    plate = load_plate(tmp_path / "w.glsl")
    for target in ("td", "blink"):
        TARGETS[target].validate(TARGETS[target].emit(plate), f"w.{target}", plate)


def test_a_parameter_named_like_its_struct_hides_the_type_in_its_body(tmp_path):
    """`void bump(inout rng rng)` (PCG Random's): the parameter hides the type in the
    function's body, as a variable does in its block; past the function it is the type
    again, and the parser took the name for the type and refused it."""
    text = plate_with(tmp_path, """
    struct rng { uint s; };
    void bump(inout rng rng) { rng.s = rng.s * 747796405u + 2891336453u; }
    float first(rng rng);
    float first(rng rng) { return float(rng.s >> 8u) / 16777216.0; }""", """
    rng r = rng(uint(uv.x * 318.0));  // the type's name again, past the functions
    bump(r);
    return vec3(first(r));""")
    assert "fn bump(rng: ptr<function, rng>)" in text
    plate = load_plate(tmp_path / "w.glsl")
    for target in ("td", "blink"):
        TARGETS[target].validate(TARGETS[target].emit(plate), f"w.{target}", plate)
