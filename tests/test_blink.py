"""The BlinkScript port: its shape, the strict emulation, single exit, uint, the node."""
from __future__ import annotations

import numpy as np
import pytest
from conftest import shared_text, PLATES, ROOT, TEST_PLATES, published_values

from harness import blink as harness_blink
from harness import images, render
from harness.gl import ES_VERTEX, context
from harness.targets import TARGETS
from transpile import ast as A
from transpile.backends import blink
from transpile.backends.blink import nk, ui
from transpile.backends.common import Options, prepare
from transpile.errors import FormaError
from transpile.backends.blink.lowering import single_exit
from transpile.passes import base
from transpile.plate import load_plate
from transpile.writer import Writer

ALL_PLATES = PLATES + TEST_PLATES


def test_kernel_shape(bulb):
    text = blink.emit(bulb)
    lines = text.splitlines()
    assert lines[0].startswith("// FORMA -- PL. 148 . MANDELBULB")  # in ASCII (encode.ascii_text)
    assert any("Paste into a BlinkScript node's Kernel" in l for l in lines)
    assert any("press Recompile" in l for l in lines)
    assert "kernel Forma_mandelbulb : ImageComputationKernel<ePixelWise>" in lines
    assert "    Image<eWrite> dst;" in lines
    assert "    float p_power;    // n -- power of the triplex map . live 2 .. 12" in lines
    assert '        defineParam(p_power, "p_power", 8.0f);' in lines
    assert '        defineParam(p_lightaz, "p_lightaz", -36.0f);' in lines
    assert "        u_res = float2(float(dst.bounds.width()), float(dst.bounds.height()));" in lines
    assert "    void process(int2 pos) {" in lines
    assert "        dst() = float4(c.x, c.y, c.z, 1.0f);" in lines
    assert "float bulb_de(float3 pos, float& trap) {" in text  # out -> reference
    assert lines[-1] == "};"
    # nothing at file scope: after the header comment, everything is inside the kernel
    body = lines[lines.index("kernel Forma_mandelbulb : ImageComputationKernel<ePixelWise>"):]
    assert all(l.startswith((" ", "{", "}", "param:", "local:")) or not l for l in body[1:])


def test_kernel_carries_only_the_helpers_it_uses(bulb):
    text = blink.emit(bulb)
    for used in ("forma_min", "forma_max", "forma_clamp"):
        assert f"float {used}(float " in text
    for unused in ("forma_fract", "forma_mod", "forma_step", "forma_shr", "float u_t",
                   "defineParam(u_t", "u_phase", "cycle(", "pingpong("):
        assert unused not in text


def test_a_plate_that_reads_time_gets_a_u_t_knob(tmp_path, bulb):
    src = bulb.source.replace("float DEG = 0.017453292519943295;",
                              "float DEG = 0.017453292519943295 + 0.0 * cycle(u_t, 4.0);")
    p = tmp_path / "timed.glsl"
    p.write_text(src, encoding="utf-8")
    plate = load_plate(p)
    text = blink.emit(plate)
    assert "    float u_t;        // seconds; 0 is the still frame" in text.splitlines()
    assert 'defineParam(u_t, "u_t", 0.0f);' in text and "frame/24" in text
    assert "u_phase = 0.3758f;" in text and "forma_fract" in text
    assert ui.links(plate, prepare(plate, Options(), "live"), {})[0] == ("u_t", "frame/24")
    # the Group links it on creation
    group = dict(next(s[2] for s in nk.read_nodes(nk.emit(plate, text)) if s[:2] == ("node", "Group")))
    assert "('u_t', 'frame/24')" in group["onCreate"]


@pytest.mark.parametrize("path", ALL_PLATES, ids=lambda p: p.stem)
def test_every_function_of_every_kernel_has_one_exit(path):
    """What the kernel is printed from: at most one return, and it is the last statement
    (exactly one for a function that returns a value)."""
    plate = load_plate(path)
    decls, _, _ = blink.lower(prepare(plate, Options(), "live"))
    for fn in (d for d in decls if isinstance(d, A.FunctionDef) and d.body is not None):
        rets = [n for n in fn.body.walk() if isinstance(n, A.Return)]
        if fn.ret.name != "void":
            assert len(rets) == 1, fn.name
        assert len(rets) <= 1 and (not rets or fn.body.stmts[-1] is rets[0]), fn.name


def test_the_sdf_kernel_declares_no_struct_and_renders_as_the_page():
    """Issue 15: no public kernel declares a struct, so SdfHit and the matrices travel as
    their members; the kernel renders as the canonical source does, at every tuple."""
    from harness import kernel_check
    plate = load_plate(ROOT / "shaders" / "sdf_scene.glsl")
    text = blink.emit(plate)
    words = {t.text for t in kernel_check.tokens(text) if t.kind == "ident"}
    assert "struct" not in words and "SdfHit" not in words and "forma_mat2" not in words
    assert "void sdf_union(float a_d, int a_id, float b_d, int b_id, float& out_d, int& out_id) {" in text
    for values in plate.tuples():
        canon, _ = render.render_canonical(plate, values)
        kernel, _ = TARGETS["blink"].render(plate, values)
        assert images.compare(canon, kernel).failures(images.THRESHOLDS) == [], values
    assert images.compare(canon, np.zeros_like(canon)).mean > 10  # not a black frame


def single_exit_glsl(plate) -> str:
    """The plate as GLSL, with only the single-exit pass applied to every function (to
    the declarations every reference render compiles: ints highp, render.canonical_decls)."""
    decls = render.canonical_decls(plate)
    single_exit.run(decls, base.Namer(decls))
    w = Writer()
    for d in decls:
        w.decl(d)
    return w.text()


def test_early_returns_render_the_same_before_and_after():
    plate = load_plate(ROOT / "tests" / "plates" / "early_returns.glsl")
    after = single_exit_glsl(plate)
    assert "forma_once" in after and after.count("return") < plate.source.count("return")
    for values in plate.tuples():
        uniforms = render.canonical_uniforms(plate, values, render.CARD)
        before, _ = render.render_canonical(plate, values)
        rewritten, _ = context().render(ES_VERTEX, after, render.CARD, uniforms, "single-exit GLSL")
        assert np.array_equal(before, rewritten), values
        kernel, _ = TARGETS["blink"].render(plate, values)
        assert images.compare(before, kernel).failures(images.THRESHOLDS) == [], values
    assert images.compare(before, np.zeros_like(before)).mean > 10  # not a black frame


def exact_hash2(x: int, y: int) -> float:
    def h(v):
        v &= 0xFFFFFFFF
        v ^= v >> 16
        v = (v * 0x7FEB352D) & 0xFFFFFFFF
        v ^= v >> 15
        v = (v * 0x846CA68B) & 0xFFFFFFFF
        return v ^ (v >> 16)
    return float(np.float32(h((x + 4096) ^ h(y + 4096 + 0x9E3779B9)))) / 4294967296.0


def test_uint_hash_is_exact_in_every_path():
    plate = load_plate(ROOT / "tests" / "plates" / "uint_hash.glsl")
    for values in plate.tuples():
        canon, _ = render.render_canonical(plate, values)
        kernel, _ = TARGETS["blink"].render(plate, values)
        assert np.array_equal(canon[..., :3], kernel[..., :3]), values
    # and the GLSL render is the exact uint32 hash, computed here independently
    canon, _ = render.render_canonical(plate, plate.defaults())
    cells = plate.defaults()["p_cells"]
    w, h = render.CARD
    for px, py in [(5, 7), (100, 200), (317, 0), (160, 128)]:
        cx = np.float32((px + 0.5) / w) * np.float32(cells)
        cy = np.float32((py + 0.5) / h) * np.float32(cells)  # uv runs y-down, row 0 on top
        want = exact_hash2(int(np.floor(cx)), int(np.floor(cy)))
        assert canon[py, px, 0] == pytest.approx(want, abs=1e-7)


KERNEL = """kernel K : ImageComputationKernel<ePixelWise>
{
    Image<eWrite> dst;
    void define() {}
    void init() {}
    void process(int2 pos) {
        float3 v = float3(0.5f);
        BODY
        dst() = float4(v.x, v.y, v.z, 1.0f);
    }
};
"""


@pytest.mark.parametrize("body, why, says", [
    ("v.x = fract(v.x);", "a builtin Blink lacks", "fract"),
    ("v.x = tanh(v.x);", "a C maths function Blink lacks", "tanh"),
    ("float2 s = v.xy; v.x = s.x;", "a multi-component swizzle", "xy"),
    ("v = min(v, 0.25f);", "a mixed scalar/vector min", "min"),
    ("v = clamp(v, 0.0f, 1.0f);", "a mixed scalar/vector clamp", "clamp"),
    ("unsigned int u = 3; v.x = float(u);", "an unsigned type", "UNSIGNED"),
    ("uint u = 3; v.x = float(u);", "GLSL's uint", "UNSIGNED"),
    ("v.x = abs(v.x);", "abs of a float (fabs)", "abs"),
    ("double d = 1.0f; v.x = d;", "a double", "DOUBLES"),
    ("v.x = v.y * 0.5;", "an unsuffixed (double) literal in float arithmetic", "double"),
    ("float h = 0.1; v.x = h;", "a double literal narrowed to a float", "'0.1' is a double"),
    ("int2 q = int2(3, 5) * 0.5f; v.x = float(q.x);", "a float truncated into an int", "int"),
    ("long n = 3; v.x = float(n);", "long", "long"),
    ("short n = 3; v.x = float(n);", "short", "short"),
    ("char c = 3; v.x = float(c);", "char", "char"),
    ("static float s = 1.0f; v.x = s;", "static", "static"),
    ("float q = 1.0f; v.x = q; new float(2.0f);", "new", "new"),
    ("float q = 1.0f; v.x = q; delete 0;", "delete", "delete"),
    ("int n{1.5f}; v.x = float(n);", "a braced narrowing", "narrowing"),
    ("int n = 2; float a[n]; a[0] = 1.0f; v.x = a[0];", "a variable-length array", "variable length"),
    # found in the kernel's tokens (harness/kernel_check.py): no macro can name these
    ("float* p = &v.x; v.y = 1.0f;", "a pointer", "pointer type 'float*'"),
    ("float q = 1.0f; v.x = *&q;", "taking an address", "'&q' is taking an address"),
    ("float q = 1.0f; v.x = (*q);", "dereferencing", "'*q' is dereferencing a pointer"),
    ("auto f = [](float a) { return a; }; v.x = f(1.0f);", "a lambda", "a lambda"),
    ("float3 w = v; v.x = (&w)->x;", "'->'", "taking an address"),
    ("struct P { float a; }; P p; p.a = 1.0f; v.x = p.a;", "a struct", "a struct (no public kernel"),
    ("v.x = static_cast<float>(1);", "a cast keyword", "static_cast"),
    ("class C { public: float a; }; C c; c.a = 1.0f; v.x = c.a;", "a class", "a class"),
    ("union U { float a; int b; }; U u; u.a = 1.0f; v.x = u.a;", "a union", "a union"),
    ("int i = 1; v.x = reinterpret_cast<float&>(i);", "reinterpret_cast", "reinterpret_cast"),
    ("const float c = 1.0f; v.x = const_cast<float&>(c);", "const_cast", "const_cast"),
    ("try { v.x = 1.0f; } catch (...) {}", "try", "try"),
    ("float3 w = v; v.x = dynamic_cast<float3&>(w).x;", "dynamic_cast", "dynamic_cast"),
    ("virtual float f(); v.x = 1.0f;", "virtual", "virtual"),
    ("if (v.x > 2.0f) throw 1; v.x = 1.0f;", "throw", "throw"),
    ("v.x = 1e-3;", "an unsuffixed exponent literal", "'1e-3' is a double"),
    ("goto done; done: v.x = 1.0f;", "goto", "goto"),
    # constructs the Blink table marks unverified (CONSTRUCTS), refused by the token check
    ("switch (1) { default: v.x = 1.0f; }", "switch", "written with switch / case"),
    ("do { v.x += 1.0f; } while (v.x < 1.0f);", "do-while", "written with do ... while"),
])
def test_the_emulation_refuses_what_blink_lacks(body, why, says):
    text = KERNEL.replace("BODY", body)
    with pytest.raises(FormaError) as e:
        harness_blink.compile_kernel(text, "K", "k.blink")
    assert e.value.file == "k.blink" and e.value.pos.line == 8, why  # the port's own line
    assert says in e.value.message, (why, e.value.message)  # and the reason is its own


def test_a_text_the_token_check_passed_passes_in_another_process_by_its_marker(
        tmp_path, monkeypatch):
    # the setup scripts' children compile the kernel again (Nuke's Recompile): a marker
    # in the cache, named by the text, the flag and the checker's and table's sources,
    # answers there; another text, or the same as a port, is checked
    from harness import kernel_check
    monkeypatch.setenv("FORMA_CACHE", str(tmp_path / "cache"))
    text = KERNEL.replace("BODY", "v.x = 1.0f;")
    kernel_check.check(text, "k.blink")
    monkeypatch.setattr(kernel_check, "_PASSED", set())  # as a new process
    asked = []
    monkeypatch.setattr(kernel_check, "_check", lambda t, f, port=False: asked.append(port))
    kernel_check.check(text, "k.blink")
    assert asked == []
    kernel_check.check(text, "k.blink", port=True)
    kernel_check.check(text.replace("1.0f", "2.0f"), "k.blink")
    assert asked == [True, False]


FUNCTIONS = """kernel K : ImageComputationKernel<ePixelWise>
{
    Image<eWrite> dst;
    void define() {}
    void init() {}
    FUNCTIONS
    void process(int2 pos) {
        dst() = float4(f(0.5f), 0.0f, 0.0f, 1.0f);
    }
};
"""


@pytest.mark.parametrize("functions, line, says", [
    # GLSL forbids recursion and so does Blink (targets.md); g++ compiles it
    ("float f(float x){ return x > 1.0f ? f(x * 0.5f) : x; }", 6, "recursion: f() calls itself"),
    ("float g(float x);\n    float f(float x){ return g(x); }\n    float g(float x){ return x < 1.0f ? f(x + 1.0f) : x; }",
     7, "recursion: f() calls itself"),
    # the expression-template ambiguity, measured in Nuke 17.1 (the published port's comment)
    ("float len(float2 v){ return v.x; }\n    float len(float3 v){ return v.y; }\n"
     "    float f(float x){ return len(float2(x) + float2(1.0f)); }", 8,
     "overloaded on float2/float3 and called with an expression"),
])
def test_the_emulation_refuses_what_blink_lacks_across_functions(functions, line, says):
    text = FUNCTIONS.replace("FUNCTIONS", functions)
    with pytest.raises(FormaError) as e:
        harness_blink.compile_kernel(text, "K", "k.blink")
    assert e.value.file == "k.blink" and e.value.pos.line == line
    assert says in e.value.message, e.value.message


@pytest.mark.parametrize("text, line, says", [
    (KERNEL.replace("BODY", "v.x = 1.0f; // caf\u00e9"), 8, "outside printable ASCII"),
    (FUNCTIONS.replace("FUNCTIONS", "template <class T> T h(T x){ return x; }\n"
                       "    float h(float x){ return x; }\n    float f(float x){ return h(x); }"),
     7, "a template beside a non-template function"),
])
def test_a_port_is_refused_what_only_the_published_port_shows(text, line, says):
    """Issue 22: non-ASCII text and a template beside a same-name function compiled in
    Nuke 17.1 only as the published port has them (AVOIDED): a port never has them."""
    with pytest.raises(FormaError) as e:
        harness_blink.compile_kernel(text, "K", "k.blink", port=True)
    assert e.value.pos.line == line and says in e.value.message, e.value.message
    assert "only the published port" in e.value.message
    harness_blink.compile_kernel(text, "K", "k.blink")  # as the published one, it compiles


def test_the_check_passes_what_blink_has():
    """References, arrays, member templates, overloads by arity, `template <class T>`:
    all in the published kernel or a public one."""
    functions = ("template <class T> T twice(T x){ return x + x; }\n"
                 "    float h(float2 a, float2 b){ return a.x + b.y; }\n"
                 "    float h(float3 a){ return a.z; }\n"
                 "    void out2(float x, float& r){ float w[2]; w[0] = x; r = w[0]; }\n"
                 "    float n(float2 v){ return v.x; }\n"
                 "    float n(float3 v){ return v.y; }\n"
                 "    float s(float v){ return v; }\n"
                 "    float s(float2 v){ return v.x; }\n"
                 "    float s(float3 v){ return v.y; }\n"
                 # one overload of an arity calling another is no recursion (mrange's egg)
                 "    float e(float2 p, float2 d){ return p.x - d.x; }\n"
                 "    float e(float3 p, float3 d){ return e(float2(p.x, p.y), float2(d.x, d.y)); }\n"
                 "    float f(float x){ float r; out2(twice(x), r); float3 q = float3(x);"
                 " return r + (h(float3(x)) + n(q) + n(float2(x + 1.0f)) + s(x * 2.0f)) * 0.0f; }")
    binary = harness_blink.compile_kernel(FUNCTIONS.replace("FUNCTIONS", functions), "K", "k.blink")
    img = harness_blink.run_kernel(binary, (2, 2), {})
    assert img[0, 0, 0] == pytest.approx(1.0)


def test_the_emulation_compiles_what_blink_has():
    body = ("v = clamp(v, float3(0.0f), float3(1.0f)) + min(v, float3(0.25f)) * fabs(v.x);"
            " int i = abs(-2); v.x += float(i) + atan2(v.y, v.z) + rsqrt(v.z);"
            " float1 one = float1(1.0f); int1 k = int1(2); v.x += one.x + float(k.x);"
            # the Matrices Specification Kernel's own forms (F 16.0)
            " float3x3 m3 = {1.0f, 2.0f, 3.0f, 4.0f, 5.0f, 6.0f, 7.0f, 8.0f, 9.0f};"
            " float4x4 m4(1.0f, 2.0f, 3.0f, 4.0f, 5.0f, 6.0f, 7.0f, 8.0f, 9.0f, 10.0f, 11.0f,"
            " 12.0f, 13.0f, 14.0f, 15.0f, 16.0f); float c01 = m3[0][1]; m3.transpose(); float t01 = m3[0][1];"
            " float a[3*3] = {2.0f, 3.0f, 4.0f, 5.0f, 6.0f, 7.0f, 8.0f, 9.0f, 10.0f};"
            " m3.setArray(a); m3[1][1] = 3.4f; m4.setElements(0.0f, 1.0f, 2.0f, 3.0f, 4.0f, 5.0f,"
            " 6.0f, 7.0f, 8.0f, 9.0f, 10.0f, 11.0f, 12.0f, 13.0f, 14.0f, 15.0f);"
            " v.y = (c01 * 10.0f + t01 + m3[1][1] + m4[3][2]) / 100.0f;")
    binary = harness_blink.compile_kernel(KERNEL.replace("BODY", body), "K", "k.blink")
    img = harness_blink.run_kernel(binary, (4, 3), {})
    assert img.shape == (3, 4, 4) and np.isfinite(img).all()
    # row-major: [0][1] is 2, 4 once transposed; [1][1] set to 3.4; m4's [3][2] is 14
    assert img[0, 0, 1] == pytest.approx((20 + 4 + 3.4 + 14) / 100)


def test_a_served_render_is_the_render_of_a_process_of_its_own_and_survives_a_failed_one(
        bulb, monkeypatch):
    """blink.serving: one process a binary for every render in the block, the same
    bytes a process of its own writes, knobs set afresh each time (a render leaves
    nothing to the next), and a failing render says why and does not end the rest."""
    monkeypatch.setenv("FORMA_NO_CACHE", "1")  # else the second render is the first's
    binary = harness_blink.compile_kernel(blink.emit(bulb), "Forma_mandelbulb", "mandelbulb.blink")
    knobs = [{}, {"p_power": 5.0}, {}]
    alone = [harness_blink.run_kernel(binary, (24, 16), k) for k in knobs]
    started = []
    monkeypatch.setattr(harness_blink, "Server", lambda b, made=harness_blink.Server:
                        started.append(b) or made(b))
    with harness_blink.serving():
        served = [harness_blink.run_kernel(binary, (24, 16), k) for k in knobs]
        with pytest.raises(FormaError, match="no knob for p_nothing"):
            harness_blink.run_kernel(binary, (24, 16), {"p_nothing": 1.0})
        again = harness_blink.run_kernel(binary, (24, 16), {})
    assert started == [binary]
    assert not np.array_equal(alone[0], alone[1])  # the knob moved the picture
    for a, b in zip(alone + alone[:1], served + [again]):
        assert np.array_equal(a, b, equal_nan=True)
    assert harness_blink._SERVERS is None  # every process ended with the block


PROBE = """kernel Probe : ImageComputationKernel<ePixelWise>
{
    Image<eRead, eAccessRandom, eEdgeNone> src;
    Image<eWrite> dst;
param:
    float p_a;
    int p_far;
local:
    float kept;
    void define() {
        defineParam(p_a, "p_a", 0.0f);
        defineParam(p_far, "p_far", 0);
    }
    void init() {
        if (p_a > 0.0f) kept = p_a;
    }
    void process(int2 pos) {
        float4 s = src(pos.x + p_far * 100000000, pos.y);
        dst() = float4(kept, s.x, 0.0f, 1.0f);
    }
};
"""


def test_a_served_render_keeps_nothing_of_the_last_and_a_crash_ends_only_its_own(monkeypatch):
    """A member init() leaves unset is 0 at every render, served or not (the kernel is
    value-initialised), and a render that crashes the served process fails alone: the
    next starts another process and renders as a process of its own would."""
    monkeypatch.setenv("FORMA_NO_CACHE", "1")
    binary = harness_blink.compile_kernel(PROBE, "Probe", "probe.blink")
    src = [np.full((4, 4, 4), 0.5, np.float32)]
    alone = [harness_blink.run_kernel(binary, (4, 4), k, src) for k in ({"p_a": 7.0}, {})]
    assert alone[0][0, 0, 0] == 7.0 and alone[1][0, 0, 0] == 0.0
    with harness_blink.serving():
        served = [harness_blink.run_kernel(binary, (4, 4), k, src) for k in ({"p_a": 7.0}, {})]
        first = harness_blink._SERVERS[binary]
        with pytest.raises(FormaError, match="failed to run"):
            harness_blink.run_kernel(binary, (4, 4), {"p_far": 1}, src)  # far off its input
        after = harness_blink.run_kernel(binary, (4, 4), {}, src)
        assert first.ended and harness_blink._SERVERS[binary] is not first
    for a, b in zip(alone + alone[1:], served + [after]):
        assert np.array_equal(a, b)


def test_compiles_are_cached_by_content(bulb):
    text = blink.emit(bulb)
    a = harness_blink.compile_kernel(text, "Forma_mandelbulb", "mandelbulb.blink")
    b = harness_blink.compile_kernel(text, "Forma_mandelbulb", "mandelbulb.blink")
    # the SIMT build is compiled from the kernel's tokens: a blank line is the same binary
    same = harness_blink.compile_kernel(text + "\n", "Forma_mandelbulb", "mandelbulb.blink")
    c = harness_blink.compile_kernel(text.replace('"p_relax", 0.75f', '"p_relax", 0.5f'),
                                     "Forma_mandelbulb", "mandelbulb.blink")
    d = harness_blink.compile_kernel(text, "Forma_mandelbulb", "mandelbulb.blink", double=True)
    assert a == b == same and len({a, c, d}) == 3


def test_double_precision_renders_the_same_kernel_in_float64(bulb):
    f32, _ = TARGETS["blink"].render(bulb, bulb.defaults())
    f64, _ = TARGETS["blink"].render(bulb, bulb.defaults(), double=True)
    agreement = images.compare(f64, f32)
    assert 0 < agreement.mean < 0.05  # different arithmetic, the same picture
    assert agreement.failures(images.THRESHOLDS) == []


def test_published_blink_port_is_a_baseline(bulb):
    published = shared_text("reference/mandelbulb.blink")
    theirs_bin = harness_blink.compile_kernel(published, "Forma_mandelbulb", "published.blink")
    for values in bulb.tuples():
        theirs = harness_blink.run_kernel(theirs_bin, render.CARD, published_values(published, values))
        ours, _ = TARGETS["blink"].render(bulb, values)
        assert images.compare(ours, theirs).failures(images.THRESHOLDS) == [], values


def test_nk_reads_back_whole_in_tcl(bulb):
    kernel = blink.emit(bulb)
    text = nk.emit(bulb, kernel)
    knobs = nk.read_back(text)
    assert knobs["kernelSource"] == kernel
    assert knobs["name"] == "Forma_mandelbulb" and knobs["recompileCount"] == "1"
    # the param values are the Group's, its own knobs; the kernel's follow them
    group = dict(next(s[2] for s in nk.read_nodes(text) if s[:2] == ("node", "Group")))
    assert not any(k.startswith("Forma_mandelbulb_") for k in knobs)
    for p in bulb.params:
        assert float(group[p.name]) == p.default


def test_nk_escapes_every_tcl_special(bulb):
    tricky = 'a "quote" \\ back $var [cmd] {brace} }unbalanced\n\ttab ₖ°\n'
    assert nk.read_back(nk.emit(bulb, tricky))["kernelSource"] == tricky


def test_a_refused_construct_names_itself_the_target_and_the_line(tmp_path, bulb):
    src = bulb.source.replace("float bound = bulb_bound(n);",
                              "float bound = bulb_bound(n) + 0.0 * dFdx(n);")
    p = tmp_path / "refused.glsl"
    p.write_text(src, encoding="utf-8")
    with pytest.raises(FormaError) as e:
        blink.emit(load_plate(p))
    line = next(i for i, l in enumerate(src.splitlines(), 1) if "dFdx(n)" in l)
    assert e.value.message == "the GLSL builtin dFdx() cannot be carried to Blink"
    assert e.value.pos.line == line


@pytest.mark.parametrize("path", PLATES + TEST_PLATES, ids=lambda p: p.stem)
def test_every_helper_comes_after_the_helpers_it_calls(path):
    """As the published kernel orders its templates: nothing calls a helper defined below."""
    from transpile.backends.blink import lowering, table as blink_table
    text = blink.emit(load_plate(path))
    helpers = {**blink_table.HELPERS, **lowering.matrices.HELPERS}
    first = {}
    for key, (body, _) in helpers.items():
        at = text.find(body.split("\n")[0])
        if at >= 0:
            first[key] = at
    for key, at in first.items():
        for dep in helpers[key][1]:
            assert dep in first and first[dep] < at, (key, dep)


@pytest.mark.parametrize("path", PLATES, ids=lambda p: p.stem)
def test_every_nk_has_the_public_nodes_form(path):
    """Read back in safe Tcl: the knobs in the order public BlinkScript nodes have them,
    with no `<Kernel>_<label>` line (without a KernelDescription those knobs do not exist
    at paste: docs/nuke-kernel-description.md); each param is a knob of the Group."""
    plate = load_plate(path)
    text = TARGETS["nk"].emit(plate)
    knobs = list(nk.read_back(text))
    name = blink.kernel_name(plate)
    assert knobs == ["inputs", "recompileCount", "ProgramGroup", "kernelSource", "rebuild",
                     "specifiedFormat", "format", "rebuild_finalise", "name"]
    group = dict(next(s[2] for s in nk.read_nodes(text) if s[:2] == ("node", "Group")))
    assert {p.name for p in plate.params} <= set(group)
    assert not any(k.startswith(name + "_") for k in knobs)
    assert "KernelDescription" not in knobs  # its hash is not known: not guessed


def test_isnan_and_isinf_of_a_scalar_agree_with_gl(tmp_path):
    """A scalar isnan/isinf (WGSL has neither, so this plate is Blink's and TD's only):
    the kernel tells infinity from an ordinary value as GL does. A NaN made at run time
    is not compared: GLSL ES lets a compiler fold x - x to 0 (llvmpipe does), so where a
    NaN arises is the implementation's."""
    src = (ROOT / "tests" / "plates" / "special_values.glsl").read_text(encoding="utf-8")
    start, end = src.index("vec3 plate(vec2 uv) {"), src.index("// @kit main")
    body = ("vec3 plate(vec2 uv) {\n    int col = int(floor(uv.x * 10.0));\n"
            "    float x = sv_value(col);\n"
            "    return vec3(isinf(x) ? 1.0 : 0.0, isnan(x) ? 1.0 : 0.0, 0.5);\n}\n\n")
    path = tmp_path / "nanplate.glsl"
    path.write_text(src[:start] + body + src[end:], encoding="utf-8")
    plate = load_plate(path)
    canon, _ = render.render_canonical(plate, plate.defaults())
    kernel, _ = TARGETS["blink"].render(plate, plate.defaults())
    td_img, _ = TARGETS["td"].render(plate, plate.defaults())
    assert images.compare(canon, kernel).max == 0.0 and images.compare(canon, td_img).max == 0.0
    assert canon[..., 0].max() == 1.0 and canon[..., 0].min() == 0.0  # inf and not were met


def test_the_bit_cast_helpers_are_exact_against_the_bits_themselves(tmp_path):
    """forma_f2bits and forma_bits2f (Blink's bit casts, in arithmetic) against memcpy of
    the float, for ±0, subnormals, normals from the least to the greatest, infinities, a
    NaN, and 20,000 seeded bit patterns there and back."""
    import subprocess
    from harness.blink import compiler
    from transpile.backends.blink import table
    src = ("#include <cmath>\n#include <cstdio>\n#include <cstring>\n#include <random>\n"
           "using std::fabs;\n" + table.F2BITS + "\n" + table.BITS2F + r'''
int bits(float v) { int b; std::memcpy(&b, &v, 4); return b; }
int main() {
    float vals[] = {0.0f, -0.0f, 1.0f, -1.0f, 0.5f, 3.0f, 1e-45f, -1.4e-45f, 1e-40f, 6e-39f,
                    1.1754942e-38f, 1.17549435e-38f, 3.4028235e38f, -3.4028235e38f, 1e30f,
                    -2.5e-30f, 0.1f, 123456.789f, INFINITY, -INFINITY};
    int bad = 0;
    for (float v : vals) bad += forma_f2bits(v) != bits(v);
    bad += forma_f2bits(NAN) != 0x7fc00000;
    std::mt19937 rng(931);
    for (int i = 0; i < 20000; i++) {
        int b = (int)rng();
        float f; std::memcpy(&f, &b, 4);
        if (f != f) continue;  // a NaN's payload is the hardware's
        bad += bits(forma_bits2f(b)) != b;
        bad += forma_f2bits(f) != b;
    }
    std::printf("%d\n", bad);
    return 0;
}''')
    (tmp_path / "t.cpp").write_text(src)
    subprocess.run(compiler() + ["-O2", "-o", str(tmp_path / "t"), str(tmp_path / "t.cpp")], check=True)
    out = subprocess.run([str(tmp_path / "t")], capture_output=True, text=True, check=True).stdout
    assert out.strip() == "0"


def test_the_half_float_helpers_round_as_ieee(tmp_path):
    """forma_f2h (packHalf2x16's) against numpy's float16, round to nearest even, over
    seeded floats across the half range, its subnormals and past its largest; forma_h2f
    back for every one of the 65,536 halves but NaNs."""
    import subprocess
    from harness.blink import compiler
    from transpile.backends.blink import table
    shr = table.HELPERS["forma_shr"][0]
    src = ("#include <cmath>\n#include <cstdio>\n#include <cstring>\nusing std::fabs;\n" + shr + "\n"
           + table.F2BITS + "\n" + table.BITS2F + "\n" + table.F2H + "\n" + table.H2F + r'''
int main(int argc, char** argv) {
    FILE* in = std::fopen(argv[1], "rb");
    float x;
    while (std::fread(&x, 4, 1, in) == 1) std::printf("%d\n", forma_f2h(x));
    for (int h = 0; h < 65536; h++) { float f = forma_h2f(h); int b; std::memcpy(&b, &f, 4); std::printf("%d\n", b); }
    return 0;
}''')
    (tmp_path / "t.cpp").write_text(src)
    subprocess.run(compiler() + ["-O2", "-o", str(tmp_path / "t"), str(tmp_path / "t.cpp")], check=True)
    rng = np.random.default_rng(932)
    xs = np.concatenate([rng.uniform(-70000, 70000, 4000), rng.uniform(-1e-4, 1e-4, 4000),
                         rng.uniform(-1e-7, 1e-7, 2000), [0.0, -0.0, 65504, 65519.99, 65520, 1e9, -1e9,
                                                          np.inf, -np.inf, 5.96e-8, 2.98e-8]]).astype(np.float32)
    xs.tofile(tmp_path / "in.raw")
    out = subprocess.run([str(tmp_path / "t"), str(tmp_path / "in.raw")], capture_output=True,
                         text=True, check=True).stdout.split()
    got = np.array([int(v) for v in out[:len(xs)]], dtype=np.int64) & 0xffff
    with np.errstate(over="ignore"):
        want = xs.astype(np.float16).view(np.uint16).astype(np.int64)
    assert np.array_equal(got, want)
    halves = np.arange(65536, dtype=np.uint16).view(np.float16)
    back = np.array([int(v) for v in out[len(xs):]], dtype=np.int64).astype(np.uint32).view(np.float32)
    ok = ~np.isnan(halves)
    assert np.array_equal(back[ok], halves[ok].astype(np.float32))
    assert np.isnan(back[~ok]).all()


@pytest.mark.parametrize("path", ALL_PLATES, ids=lambda p: p.stem)
def test_every_word_a_kernel_is_written_with_has_its_source_in_the_table(path):
    """Issue 15: a construct a kernel uses is in the published kernel, a public one or
    Foundry's pages, cited in the Blink table (EVIDENCE); what is not stays marked."""
    from harness import kernel_check
    from transpile.backends.blink import table
    text = blink.emit(load_plate(path))
    frame = {w for w in table.EVIDENCE if not w.islower() or w in table.BLINK_NAMES}
    words = {t.text for t in kernel_check.tokens(text) if t.kind == "ident"}
    used = {w for w in words if w in table.CPP_KEYWORDS or w in table.BLINK_NAMES or w in frame}
    maths = table.MATHS | {f"{t}{n}" for t in ("float", "int") for n in (1, 2, 3, 4)}  # F 15.1, 16.1
    assert used - maths - set(table.EVIDENCE) == set()


def aggregates_with(tmp_path, name: str, body: str):
    """The aggregates test plate with `body` for its functions and plate()."""
    src = (ROOT / "tests" / "plates" / "aggregates.glsl").read_text(encoding="utf-8")
    start, end = src.index("vec3 plate(vec2 uv){"), src.index("// @kit main")
    path = tmp_path / f"{name}.glsl"
    path.write_text(src[:start] + body + src[end:], encoding="utf-8")
    return load_plate(path)


def test_a_continue_still_runs_a_step_with_side_effects(tmp_path):
    """for (...; x += float(i++) * 0.04) with a continue taken: passes/sequence.py puts
    the step in a `continuing` block, which Blink (no such block) runs after the body's
    own loop (lowering/control.py), so the continue reaches it, as in GLSL; printed as
    the body's last block, the continue skipped it and i never grew."""
    body = ("vec3 plate(vec2 uv){\n    float x = 0.0;\n"
            "    for (int i = 0; i < 6; x += float(i++) * 0.04) {\n"
            "        if (i == 2 || uv.x > 0.5 && i == 4) continue;\n        x += 0.01;\n    }\n"
            "    return vec3(x, uv);\n}\n\n")
    plate = aggregates_with(tmp_path, "continuing", body)
    canon, _ = render.render_canonical(plate, plate.defaults(), (16, 8))
    for name in ("blink", "wgsl", "td"):
        img, _ = TARGETS[name].render(plate, plate.defaults(), (16, 8))
        agreement = images.compare(canon, img)  # float rounding only: a skipped step hangs
        assert agreement.max < 0.1 and not agreement.failures(images.THRESHOLDS), name


def test_struct_equality_and_a_struct_call_in_a_loop_condition_render_as_gl(tmp_path):
    """Whole-struct == (leaf by leaf in Blink, member by member in WGSL, which has none)
    and a while whose condition calls a function returning a struct (tested in the body)."""
    body = ("struct Step { float at; int n; };\n"
            "Step step_of(float t) { return Step(t * t, int(t * 4.0)); }\n"
            "vec3 plate(vec2 uv){\n    float t = 0.0;\n    int n = 0;\n"
            "    while (step_of(t).at < uv.x) { t += 0.05; n++; }\n"
            "    Step a = step_of(t), b = Step(t * t, n / 4);\n"
            "    return vec3(t, a == b ? 1.0 : 0.0, a != step_of(uv.y) ? 0.5 : 0.0);\n}\n\n")
    plate = aggregates_with(tmp_path, "structeq", body)
    text = blink.emit(plate)
    from harness import kernel_check
    assert "while (true) {" in text
    assert "struct" not in {t.text for t in kernel_check.tokens(text)}
    canon, _ = render.render_canonical(plate, plate.defaults())
    kernel, _ = TARGETS["blink"].render(plate, plate.defaults())
    td_img, _ = TARGETS["td"].render(plate, plate.defaults())
    wgsl_img, _ = TARGETS["wgsl"].render(plate, plate.defaults())
    for img in (kernel, td_img, wgsl_img):
        assert images.compare(canon, img).max == 0.0
    assert 0.0 < canon[..., 1].mean() < 1.0  # equal somewhere, not everywhere


def test_a_global_passed_to_inout_of_a_function_that_reads_it_is_copied_in_and_out(tmp_path):
    """GLSL copies an inout argument in and out; C++ binds a reference. f(acc), where f
    also reads the per-pixel acc it is passed down, must not alias the two (found by
    review; WGSL refuses the call by name, so Blink's and TD's)."""
    body = ("float acc = 0.1;\n"
            "void f(inout float x) { x += 0.25; x += acc; }\n"
            "vec3 plate(vec2 uv){\n    acc = uv.x * 0.5;\n    f(acc);\n"
            "    return vec3(acc, uv.y, 0.5);\n}\n\n")
    plate = aggregates_with(tmp_path, "aliasing", body)
    text = blink.emit(plate)  # the copy is the sequencing pass's (lowering/conditional.py)
    assert "float forma_p0 = acc;" in text and "f(forma_p0, acc);" in text \
        and "acc = forma_p0;" in text
    canon, _ = render.render_canonical(plate, plate.defaults())
    for t in ("blink", "td"):
        img, _ = TARGETS[t].render(plate, plate.defaults())
        assert images.compare(canon, img).max == 0.0, t
    assert canon[..., 0].std() > 0.05  # acc varies across the frame


def test_geometric_builtins_of_a_float_render_as_gl(tmp_path):
    """genType includes float: Blink's dot, normalize and the rest take vectors, so of a
    float they are written out as GLSL defines them (lowering/scalars.py); the WGSL port
    emits these invalid, so they are tested here rather than on a plate."""
    body = ("vec3 plate(vec2 uv){\n    float x = uv.x - 0.5, y = uv.y - 0.5;\n"
            "    float n = normalize(x + 0.001) * 0.2 + dot(x, y);\n"
            "    float r = reflect(x, y) + faceforward(0.4, x, y);\n"
            "    float t = refract(x, 1.0, uv.y * 2.0);\n"
            "    return vec3(n + 0.5, r * 0.5 + 0.5, t * 0.5 + 0.5);\n}\n\n")
    plate = aggregates_with(tmp_path, "floatgeom", body)
    text = blink.emit(plate)
    assert "dot(" not in text and "normalize(" not in text and "forma_refract" not in text
    canon, _ = render.render_canonical(plate, plate.defaults())
    for t in ("blink", "td"):
        img, _ = TARGETS[t].render(plate, plate.defaults())
        assert images.compare(canon, img).failures(images.THRESHOLDS) == [], t
    assert canon[..., 2].std() > 0.05  # refract bends and fails across the frame


def test_a_vector_min_inside_a_condition_reads_components_or_goes_into_a_temporary(tmp_path):
    """min of a float vector goes component by component (NaN as GL gives it). Inside
    ?: an operand without side effects is read a component at a time; one with a side
    effect goes into a temporary, and the ?: becomes ifs so it runs only where GLSL runs
    it; in a do-while's test, the test moves to the end of the body first. All render as
    GL."""
    pure = ("vec3 plate(vec2 uv){\n    vec2 v = uv.x > 0.5 ? min(uv * 2.0, vec2(0.7)) : uv;\n"
            "    return vec3(v, 0.5);\n}\n\n")
    head = "float cnt = 0.0;\nvec2 next() { cnt += 1.0; return vec2(cnt); }\n"
    effect = (head + "vec3 plate(vec2 uv){\n    vec2 v = uv.x > 0.5 ? min(next() * 0.1, uv) : uv;\n"
              "    return vec3(v, cnt);\n}\n\n")
    looped = (head + "vec3 plate(vec2 uv){\n    do {\n        uv *= 0.5;\n"
              "    } while (min(next() * 0.1, vec2(1.0)).x < 0.3);\n    return vec3(uv, cnt * 0.25);\n}\n\n")
    for name, src in (("minpure", pure), ("mineffect", effect), ("minlooped", looped)):
        plate = aggregates_with(tmp_path, name, src)
        canon, _ = render.render_canonical(plate, plate.defaults())
        img, _ = TARGETS["blink"].render(plate, plate.defaults())
        assert images.compare(canon, img).max == 0.0, name
        if name == "mineffect":
            assert "if (uv.x > 0.5f) {" in blink.emit(plate)


def test_the_emulation_min_gives_the_nan_first_operand_and_the_kernel_does_not_lean_on_it(tmp_path):
    """What Blink's own min gives for a NaN is unknown (table.BOUNDS): the emulation's is
    std::min's, so a kernel calling it on a NaN renders black where GL does not; the
    port's forma_min is GL's minNum (tests/plates/nan_bounds is the image test)."""
    from transpile.backends.blink import table
    ours = table.HELPERS["forma_min"][0].replace("float forma_min", "float ours")
    kernel = ("kernel K : ImageComputationKernel<ePixelWise>\n{\n    Image<eWrite> dst;\n"
              f"    void define() {{}}\n    void init() {{}}\n    {ours}\n"
              "    void process(int2 pos) {\n        float z = float(pos.x) * 0.0f;\n"
              "        float nan = z / z;\n"
              "        dst() = float4(min(nan, 0.5f), ours(nan, 0.5f), min(0.5f, nan), 1.0f);\n"
              "    }\n};\n")
    binary = harness_blink.compile_kernel(kernel, "K", "nan.blink")
    img = harness_blink.run_kernel(binary, (4, 4), {})
    assert np.isnan(img[..., 0]).all() and (img[..., 1] == 0.5).all() and (img[..., 2] == 0.5).all()


def test_a_written_file_scope_array_started_from_a_constant_array_renders_as_gl(tmp_path):
    """A written file-scope array is a pixel's own, declared in process() (per_pixel.py);
    one that starts from a constant array takes it element by element, as does one only
    read (`r = K;` in init() did not compile). The WGSL port emits both invalid, so
    they are tested here rather than on a plate."""
    body = ("const float K[3] = float[3](0.3, 0.2, 0.1);\nfloat h[3] = K;\nfloat r[3] = K;\n"
            "void add(float by) { h[1] += by; h[2] = h[0] * by; }\n"
            "vec3 plate(vec2 uv){\n    add(uv.x);\n    return vec3(h[1], h[2], h[0] + uv.y * 0.5 + r[2]);\n}\n\n")
    plate = aggregates_with(tmp_path, "arrayfromk", body)
    text = blink.emit(plate)
    assert "h[0] = K[0];" in text and "void add(float by, float& h_0, float& h_1, float& h_2)" in text
    assert "r[2] = K[2];" in text  # read only: a local set in init(), C++ assigns no array whole
    canon, _ = render.render_canonical(plate, plate.defaults())
    for t in ("blink", "td"):
        img, _ = TARGETS[t].render(plate, plate.defaults())
        assert images.compare(canon, img).failures(images.THRESHOLDS) == [], t
    assert canon[..., 0].std() > 0.05  # h[1] follows uv.x: each pixel its own


CONTROL_WORDS = {"switch", "case", "default", "do"}  # table.EVIDENCE: no public kernel has one


@pytest.mark.parametrize("path", ALL_PLATES, ids=lambda p: p.stem)
def test_no_kernel_uses_switch_or_do(path):
    """switch and do-while are lowered to ifs and while loops (lowering/control.py)."""
    from harness import kernel_check
    words = {t.text for t in kernel_check.tokens(blink.emit(load_plate(path))) if t.kind == "ident"}
    assert not words & CONTROL_WORDS


def test_a_switch_that_falls_through_breaks_inside_an_if_and_continues_renders_as_gl(tmp_path):
    """Fall-through runs the next case's statements, default between cases falls into
    the next, a break inside an if leaves, a continue in a switch continues the loop,
    a return inside a case returns; WGSL refuses a fall-through by name, so this is
    tested here rather than on a plate."""
    body = ("float pick(int m, float x) {\n    float r = 0.0;\n    switch (m) {\n"
            "    case 0: r += 0.1;\n    case 1: r += 0.2;\n        if (x > 0.5) break;\n"
            "        r += 0.3;\n    default: r += 0.05;\n    case 4: r *= 2.0; break;\n"
            "    case 5: return x;\n    }\n    return r;\n}\n"
            "vec3 plate(vec2 uv){\n    float s = 0.0;\n    int i = 0;\n"
            "    do {\n        i++;\n        switch (i % 3) {\n        case 0: if (uv.y > 0.5) continue;\n"
            "        case 1: s += 0.05; break;\n        default: s += 0.02;\n        }\n"
            "        s += 0.01;\n    } while (i < 9);\n"
            "    int m = int(uv.x * 6.0);\n"
            "    return vec3(pick(m, uv.y) * 0.5, s, pick(5 - m, uv.x) * 0.5);\n}\n\n")
    plate = aggregates_with(tmp_path, "fallthrough", body)
    from harness import kernel_check
    words = {t.text for t in kernel_check.tokens(blink.emit(plate)) if t.kind == "ident"}
    assert not words & CONTROL_WORDS
    canon, _ = render.render_canonical(plate, plate.defaults())
    for t in ("blink", "td"):
        img, _ = TARGETS[t].render(plate, plate.defaults())
        assert images.compare(canon, img).max == 0.0, t
    assert len(np.unique(canon[..., 0])) > 4 and canon[..., 1].std() > 0.01


def test_a_variable_one_case_declares_and_a_later_case_reads_is_refused_by_name(tmp_path):
    line = "    case 1: r = t; break;"
    body = ("vec3 plate(vec2 uv){\n    float r = 0.0;\n    switch (int(uv.x * 2.0)) {\n"
            "    case 0: float t = uv.y; r = t; break;\n" + line + "\n    }\n"
            "    return vec3(r);\n}\n\n")
    plate = aggregates_with(tmp_path, "casescope", body)
    with pytest.raises(FormaError, match="declared in one case of a switch") as e:
        blink.emit(plate)
    assert e.value.pos.line == plate.source.splitlines().index(line) + 1


KERNELS = sorted((ROOT / "ports").glob("*.blink")) + sorted((ROOT / "tests" / "ports").glob("*.blink")) \
    + sorted((ROOT / "tests" / "imported" / "ports").glob("*.blink"))


@pytest.mark.parametrize("path", KERNELS, ids=lambda p: f"{p.parent.name}-{p.stem}")
def test_every_committed_kernel_is_printable_ascii(path):
    """A kernel is pasted into a knob and saved in a .nk: its comments are transliterated
    (encode.ascii_text), so every line is printable ASCII."""
    for n, line in enumerate(path.read_text(encoding="utf-8").splitlines(), 1):
        assert all(" " <= c <= "~" for c in line), f"{path.name}:{n}: {line!r}"


def test_ascii_comments_close_nothing_and_read_as_the_plate_wrote(tmp_path):
    """A transliteration never makes `*/` or a line-continuing backslash out of what
    stands beside it; a plate's own block comment keeps its text in ASCII."""
    from transpile.encode import ascii_text
    for c in "·—°→²₁θ½ℝ©\u0302\u4e2d\u2044":
        for text in (f"*{c}/", f"{c}/", f"*{c}"):
            out = ascii_text(text)
            assert out.isascii() and "*/" not in out and not out.endswith("\\"), c
            assert not (text.startswith("*") and out[1:].startswith("/")), c
            assert not (text.endswith("/") and out[:-1].endswith("*")), c
    assert ascii_text("vₖ₊₁ = vₖⁿ, θ·φ — 45°") == "v_k+1 = v_k^n, theta.phi -- 45 deg"
    body = ("/* rotation by θ — in degrees° */\nvec3 plate(vec2 uv){\n"
            "    return vec3(uv, 0.5);  // ½ · x²\n}\n\n")
    text = blink.emit(aggregates_with(tmp_path, "unicode", body))
    assert text.isascii()
    assert "/* rotation by theta -- in degrees deg */" in text and "// 1/2 . x^2" in text


def test_an_expression_the_plate_wrapped_keeps_its_line_breaks_in_ascii(tmp_path):
    """A wrapped condition's line breaks are breaks in the kernel, not escapes: the trial's
    ISF toon shader (`||` on new lines) printed `\\x0a` and did not compile."""
    from forma.cli import main
    out = tmp_path / "trial_isf_toon.glsl"
    assert main(["import", "isf", str(ROOT / "tests" / "trial" / "originals" / "isf_toon.fs"),
                 "--name", "trial_isf_toon", "--licence", "MIT", "-o", str(out)]) == 0
    plate = load_plate(out)
    text = blink.emit(plate)
    assert "\\x0a" not in text and text.isascii()
    harness_blink.compile_kernel(text, blink.kernel_name(plate), "trial_isf_toon.blink")


def test_the_inverse_hyperbolic_helpers_are_accurate_near_0_near_1_and_far(tmp_path):
    """asinh, acosh and atanh as log formulas through log1p (table.HELPERS): within a few
    float ulps of float64's near 0 (asinh, atanh), near 1 (acosh) and past 1e18, where
    the plain formulas lose every digit (log(1 + 1e-8) is 0 in float) or overflow."""
    from transpile.backends.blink import table
    xs = [1e-30, -3e-8, 1e-4, 0.3, -0.9, 2.0, 37.0, -5e9, 3e20, 1e30]
    cases = [("asinh", np.arcsinh, xs), ("acosh", np.arccosh, [1.0 + 3e-7, 1.0 + 1e-4, 1.5, 10.0,
                                                              7e12, 3e20, 1e30, 1.0, 2.0, 1e3]),
             ("atanh", np.arctanh, [1e-30, -3e-8, 1e-4, 0.3, -0.9, 0.999, -0.5, 0.01, 2e-20, 0.75])]
    helpers = "\n".join(table.HELPERS[k][0] for k in ("forma_log1p", "forma_asinh", "forma_acosh",
                                                       "forma_atanh"))
    tables = "".join(f"    float {n}_x[10];\n" for n, _, _ in cases)
    sets = "".join(f"        {n}_x[{i}] = {float(np.float32(x))!r}f;\n"
                   for n, _, values in cases for i, x in enumerate(values))
    kernel = ("kernel K : ImageComputationKernel<ePixelWise>\n{\n    Image<eWrite> dst;\n"
              f"local:\n{tables}    void define() {{}}\n    void init() {{\n{sets}    }}\n"
              f"{helpers}\n    void process(int2 pos) {{\n"
              "        dst() = float4(forma_asinh(asinh_x[pos.x]), forma_acosh(acosh_x[pos.x]), "
              "forma_atanh(atanh_x[pos.x]), 1.0f);\n    }\n};\n")
    img = harness_blink.run_kernel(harness_blink.compile_kernel(kernel, "K", "hyp.blink"), (10, 1), {})
    for k, (name, exact, values) in enumerate(cases):
        want = exact(np.float32(values).astype(np.float64))
        got = img[0, :, k].astype(np.float64)
        assert np.all(np.abs(got - want) <= 4 * np.abs(np.spacing(np.float32(want))).astype(np.float64)), \
            (name, got, want)


def test_a_swizzled_constructor_at_file_scope_is_folded_and_renders_as_gl(tmp_path):
    """A file-scope initialiser has no statement for a temporary: `vec3(..).xxx` there
    is the constructor of the components it picks (lowering/constants.py)."""
    body = ("const vec3 C = vec3(0.5 / 2.0, 0.2, 1.0).xxx;\nconst vec2 D = vec2(0.3, 0.7).yx * 2.0;\n"
            "vec3 plate(vec2 uv){\n    return C + vec3(uv, D.x * 0.1 + D.y);\n}\n\n")
    plate = aggregates_with(tmp_path, "globalpick", body)
    text = blink.emit(plate)
    assert "C = float3(0.5f / 2.0f, 0.5f / 2.0f, 0.5f / 2.0f);" in text
    assert "D = float2(0.7f, 0.3f) * 2.0f;" in text  # the picked order, not the written one
    canon, _ = render.render_canonical(plate, plate.defaults())
    for t in ("blink", "td"):
        img, _ = TARGETS[t].render(plate, plate.defaults())
        assert images.compare(canon, img).max == 0.0, t


def test_what_needs_a_temporary_inside_a_condition_becomes_ifs_and_renders_as_gl(tmp_path):
    """A swizzle of a call and a call returning a struct, inside ?:, && / || and a loop
    condition (lowering/conditional.py; both were refused: no statement there for the
    temporary): the ?: and && / || become ifs, evaluating one side as GLSL does."""
    body = ("struct H { float d; int id; };\nfloat calls = 0.0;\n"
            "vec2 f(vec2 p) { calls += 0.1; return p * 0.5; }\n"
            "H hit(float x) { calls += 0.05; return H(x * 0.5, int(x * 4.0)); }\n"
            "vec3 plate(vec2 uv){\n    vec2 a = uv.x > 0.5 ? f(uv).yx : uv;\n    float s = 0.0;\n"
            "    while (s < 1.0 && f(uv).yx.x < 0.4) s += 0.3;\n"
            "    float d = uv.y < 0.5 || hit(uv.x).id > 1 ? hit(uv.y).d : 0.0;\n"
            "    return vec3(a.x + d, a.y * 0.5 + s * 0.3, calls * 0.5);\n}\n\n")
    plate = aggregates_with(tmp_path, "condtemps", body)
    text = blink.emit(plate)
    assert "forma_t0 = float2(forma_t2.y, forma_t2.x);" in text
    canon, _ = render.render_canonical(plate, plate.defaults())
    for t in ("blink", "td"):
        img, _ = TARGETS[t].render(plate, plate.defaults())
        assert images.compare(canon, img).max == 0.0, t
    assert len(np.unique(canon[..., 2])) > 2  # how many calls ran differs across the frame


def test_a_group_knob_name_is_neither_a_groups_own_nor_another_params():
    assert ui.knob_name("p_a", {"p_a"}) == "p_a"
    assert ui.knob_name("label", {"label"}) == "label_"
    assert ui.knob_name("label", {"label", "label_", "label__"}) == "label___"


def committed_kernels():
    """Every committed kernel text: each .blink, and each .nk's kernelSource as Tcl reads it."""
    for folder in (ROOT / "ports", ROOT / "tests" / "ports", ROOT / "tests" / "imported" / "ports"):
        for p in sorted(folder.glob("*.blink")):
            yield p, p.read_text(encoding="utf-8")
        for p in sorted(folder.glob("*.nk")):
            yield p, nk.read_back(p.read_text(encoding="utf-8"))["kernelSource"]


def test_no_committed_kernel_has_switch_do_or_a_character_outside_ascii():
    """Issue 22: no public kernel shows switch or do-while (lowering/control.py writes
    if-chains and whiles), and none a non-ASCII character; read by the kernel's tokens."""
    from harness import kernel_check
    kernels = list(committed_kernels())
    assert len(kernels) > 100
    for path, text in kernels:
        words = {t.text for t in kernel_check.tokens(text) if t.kind == "ident"}
        assert not words & {"switch", "case", "do"}, path
        assert all(" " <= c <= "~" or c in "\t\n" for c in text), path


def test_no_committed_kernel_uses_a_construct_the_table_marks_unverified():
    from harness import kernel_check
    from transpile.backends.blink.table import AVOIDED, CONSTRUCTS
    used = set()
    for path, text in committed_kernels():
        found = kernel_check.constructs(text)
        bad = [k for k in found if not CONSTRUCTS[k][2] or k in AVOIDED]
        assert not bad, (path, bad)
        used |= set(found)
    assert {"template", "reference", "array", "overload"} <= used  # the detector sees them


def test_the_construct_finder_names_each_construct_where_it_stands():
    from harness import kernel_check
    from transpile.backends.blink.table import CONSTRUCTS
    text = ("// caf\u00e9\n"
            "template <class T> T f(T& x){ return x; }\n"
            "float f(float x){ return x; }\n"
            "inline int g(int a){ int w[2]; w[0] = a & 3; return w[0] > 1 ? 1 : 0; }\n"
            "int g(float a, uint b){ int s = 0; switch (s) { case 0: s = 1; } do { s++; } while (s < 2); return s; }\n")
    found = {k: (t.line, t.col) for k, t in kernel_check.constructs(text).items()}
    assert found == {"non-ascii": (1, 7), "template": (2, 1), "reference": (2, 25),
                     "template-beside-function": (3, 7), "inline": (4, 1), "array": (4, 27),
                     "conditional": (4, 62),
                     "overload": (5, 5), "uint": (5, 16), "switch": (5, 36), "do": (5, 66)}
    assert set(found) == set(CONSTRUCTS)  # every row of the table is found somewhere
    # `a & 3` is no reference: an operand, not a type, stands before it
    assert "reference" not in kernel_check.constructs("int g(int a){ return a & 3; }")


def test_every_helper_is_one_mechanism_a_template_or_functions():
    """Issue 22: all the forma_ helpers together, whether a plate calls them or not, have
    no template beside a function of its name, and nothing the table does not verify."""
    from harness import kernel_check
    from transpile.backends.blink import table as blink_table
    from transpile.backends.blink.lowering import matrices
    helpers = {**blink_table.HELPERS, **matrices.HELPERS}
    found = kernel_check.constructs("\n".join(body for body, _ in helpers.values()))
    assert "template" in found and "overload" in found  # both mechanisms, each on its own
    assert not set(found) & (blink_table.AVOIDED | {k for k, row in blink_table.CONSTRUCTS.items()
                                                    if not row[2]})


def test_a_check_renders_a_plates_blink_tuples_with_one_process_of_its_binary(tmp_path,
                                                                               monkeypatch):
    """Checker.renders runs a target's tuples in its session: every Blink tuple of a
    plate is a request to one served process of the kernel's binary, not a process a
    tuple, and the rows are the same."""
    from harness.check import Checker
    from harness.targets import TARGETS
    monkeypatch.setenv("FORMA_NO_CACHE", "1")
    plate = load_plate(ROOT / "shaders" / "gabor.glsl")
    started = []
    monkeypatch.setattr(harness_blink, "Server", lambda b, made=harness_blink.Server:
                        started.append(b) or made(b))
    checker = Checker(tmp_path, quiet=True)
    checker.target(plate, TARGETS["blink"])
    rows = [r for r in checker.report.rows if r.tuple.startswith("#")]
    assert len(rows) == len(plate.tuples()) > 1 and all(r.verdict == "ok" for r in rows)
    assert len(started) == 1 and harness_blink._SERVERS is None


def test_the_runner_at_its_level_renders_the_bytes_it_renders_at_o3(bulb, monkeypatch):
    """runner.cpp is compiled at blink.RUNNER_LEVEL, not the kernel's -O3 (a cold check
    compiles it once a set of flags): the same bytes either way."""
    monkeypatch.setenv("FORMA_NO_CACHE", "1")
    text, knobs = blink.emit(bulb), {"p_power": 5.0}
    ours = harness_blink.compile_kernel(text, "Forma_mandelbulb", "mandelbulb.blink")
    monkeypatch.setattr(harness_blink, "RUNNER_LEVEL", "-O3")
    o3 = harness_blink.compile_kernel(text, "Forma_mandelbulb", "mandelbulb.blink")
    assert o3 != ours  # another binary: the runner's level is in its key
    assert np.array_equal(harness_blink.run_kernel(o3, (40, 24), knobs),
                          harness_blink.run_kernel(ours, (40, 24), knobs), equal_nan=True)


def test_the_emulation_is_read_again_when_a_file_of_it_changes(tmp_path, monkeypatch):
    """A binary's key holds the emulation's texts: read once while no file changes (a
    render asks four times), and again when one does, so an edited header is a new key."""
    import os
    import shutil
    here = tmp_path / "blink"
    shutil.copytree(harness_blink.HERE, here)
    monkeypatch.setattr(harness_blink, "HERE", here)
    first = harness_blink._files()
    assert harness_blink._files() is first and first["blink.h"] == (here / "blink.h").read_text()
    key = harness_blink._key("g++", "blink.h")
    with open(here / "blink.h", "a") as f:
        f.write("// edited\n")
    os.utime(here / "blink.h", ns=(1, 1))  # another time even where the clock is coarse
    again = harness_blink._files()
    assert again["blink.h"].endswith("// edited\n") and harness_blink._key("g++", "blink.h") != key
