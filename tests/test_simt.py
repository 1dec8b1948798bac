"""The Blink emulation's SIMT build (harness/simt.py, harness/blink/simt.h) renders what
its scalar build renders, byte for byte: every committed port, kernels written to
strain the masks (loops left by some lanes, sides of ?:, && and || with effects, a
guarded division), generated programs, a multipass chain; and where it cannot run a
kernel side by side it says so and the scalar build renders."""
from __future__ import annotations

import ctypes
import ctypes.util
from pathlib import Path

import numpy as np
import pytest

from harness import blink, blinkchain, simt, simt_equal
from harness.progen import program
from transpile.errors import FormaError
from transpile.multipass import load
from transpile.plate import load_plate

ROOT = Path(__file__).resolve().parent.parent
PLATES = simt_equal.committed_plates(ROOT)
FAST = {ROOT / "shaders", ROOT / "tests" / "imported" / "plates"}  # bundled, and pasted


@pytest.mark.parametrize("path", PLATES, ids=[p.stem for p in PLATES])
def test_every_committed_port_renders_the_same_bytes_in_both_builds(path):
    outcome = simt_equal.compare(load_plate(path))
    assert outcome.same, outcome
    if path.parent in FAST:  # carried, and run side by side to its end
        assert outcome.build == "simt", outcome
    else:  # a test plate straining the language: carried, or refused by name
        assert outcome.build != "scalar" or outcome.why, outcome


KERNEL = """kernel K : ImageComputationKernel<ePixelWise>
{
    Image<eWrite> dst;

param:
    float p_a;

    void define() {
        defineParam(p_a, "p_a", 1.5f);
    }

local:
    void init() {}

    FUNCTIONS

    void process(int2 pos) {
        BODY
    }
};
"""


def both(functions: str, body: str, size=(13, 7), knobs=None):
    """(SIMT render, scalar render, the binary the render used, the scalar one) of a kernel."""
    text = KERNEL.replace("FUNCTIONS", functions).replace("BODY", body)
    binary = blink.compile_kernel(text, "K", "k.blink")
    scalar = blink.scalar_binary(text, "K", "k.blink")
    return (blink.render(binary, size, knobs or {}), blink.render(scalar, size, knobs or {}),
            binary, scalar)


def test_loops_some_lanes_leave_by_break_or_continue_run_the_others_on():
    ours, theirs, binary, scalar = both("", """
        float s = 0.0f;
        int n = 0;
        for (int i = 0; i < 10; i++) {
            if (i == pos.x) continue;
            for (int j = 0; j < 5; j++) {
                if (j > pos.y) break;
                s += float(i * j);
                n++;
            }
            if (s > 40.0f) break;
        }
        int k = 0;
        while (k < pos.x + pos.y) {
            k += 2;
            if (k == 6) continue;
            s -= 0.5f;
        }
        while (true) {
            k--;
            if (k <= pos.y) break;
        }
        dst() = float4(s, float(n), float(k), 1.0f);""")
    assert binary != scalar and not blink.diverged(binary)
    assert ours.tobytes() == theirs.tobytes()
    assert len(np.unique(ours[..., 0])) > 5  # the lanes really went their own ways


def test_each_side_of_a_condition_runs_on_its_own_lanes_after_the_condition():
    functions = """
    bool bump(int& c) { c += 1; return c > 2; }
    float tick(float& g) { g += 0.25f; return g; }"""
    ours, theirs, binary, _ = both(functions, """
        int c = pos.x % 3;
        float g = float(pos.y);
        bool a = pos.x > 3 && bump(c);
        bool b = pos.y < 2 || bump(c);
        float v = tick(g) > 1.0f ? g : tick(g) + 1.0f;
        int q = pos.x != 0 ? 100 / pos.x : -1;
        if (pos.y > 0) q += 7 % pos.y;
        dst() = float4(float(c) + (a ? 0.5f : 0.0f), b ? v : -v, g, float(q));""")
    assert not blink.diverged(binary)
    assert ours.tobytes() == theirs.tobytes()


def test_a_maths_call_is_libm_s_in_both_builds_never_the_compiler_s_fold():
    # g++ folds a builtin pow(x, 2.0f) into x * x and sin(0.3f) into its exact value, a
    # lane at a time or not depending on what it inlines; libm's powf is an ulp above
    # x * x at 0x1.3d1p-1, so each build must give libm's answer there
    libm = ctypes.CDLL(ctypes.util.find_library("m"))
    libm.powf.restype, libm.powf.argtypes = ctypes.c_float, [ctypes.c_float, ctypes.c_float]
    x = np.float32(0.6192626953125)
    assert libm.powf(x, 2.0) != x * x  # the input tells the two apart
    ours, theirs, _, _ = both("", """
        float x = p_a + float(pos.x) * 0.0f;
        dst() = float4(pow(x, 2.0f), pow(x, -1.0f), sin(0.3f) * x + exp(1.7f),
                       pow(cos(x), 12.0f));""", size=(3, 2), knobs={"p_a": float(x)})
    assert ours.tobytes() == theirs.tobytes()
    assert ours[0, 0, 0] == np.float32(libm.powf(x, 2.0))


def test_a_statement_indexing_apart_runs_a_pass_for_each_index_its_lanes_name():
    ours, theirs, binary, _ = both("", """
        float a[4];
        float3 v[3];
        for (int i = 0; i < 4; i++) a[i] = float(i) * p_a;
        for (int i = 0; i < 3; i++) v[i] = float3(float(i), 0.5f, -float(i));
        int k = (pos.x + pos.y) & 3;
        float b = a[pos.x & 3] + a[k] * 2.0f;             // a declaration, two indices
        a[k] += b;                                         // a compound store
        a[(b > 1.0f ? k : 3 - k)] -= 0.5f;                 // a ?: choosing the index
        int n[4];
        for (int i = 0; i < 4; i++) n[i] = i;
        n[k]++;                                            // a step of the whole
        --n[(k + 2) & 3];
        v[pos.y % 3].y = a[(k + 1) & 3] > 1.0f ? b : -b;   // a component, a ?: in it
        if (a[k] > 2.0f) b -= v[k % 3].x;                  // a condition
        float c = a[k] + float(n[k] * 10 + n[(k + 2) & 3]);
        float d = v[pos.y % 3].y;
        dst() = float4(b, c, d, 1.0f);""")
    assert not blink.diverged(binary)  # every index apart was a statement of passes
    assert ours.tobytes() == theirs.tobytes()


def test_an_index_the_lanes_differ_on_falls_back_to_the_scalar_build_and_says_so():
    text = KERNEL.replace("FUNCTIONS", "float twice(float x) { return x + x; }").replace("BODY", """
        float a[4];
        for (int i = 0; i < 4; i++) a[i] = float(i) * p_a;
        float b = twice(a[pos.x & 3]);  // a call: the statement is not run in passes
        dst() = float4(b, 0.0f, 0.0f, 1.0f);""")
    simt_build = blink.simt_binary([(text, "K", "k.blink")])
    blink._diverged(simt_build).unlink(missing_ok=True)  # as on a cold cache
    ours = blink.render(blink.compile_kernel(text, "K", "k.blink"), (13, 7), {})
    scalar = blink.scalar_binary(text, "K", "k.blink")
    assert ours.tobytes() == blink.render(scalar, (13, 7), {}).tobytes()
    assert blink.diverged(simt_build)  # a marker later runs read: they go there at once
    assert blink.compile_kernel(text, "K", "k.blink") == scalar


def test_a_choice_written_to_stores_each_side_on_its_own_lanes():
    # (c ? x : y).z = v, as the back end writes a matrix column or struct array member at
    # an index: each lane's names another variable; the value is read before the choice
    body = """
        float3 x = float3(0.0f);
        float3 y = float3(1.0f);
        float3 z = float3(2.0f);
        int k = (pos.x + pos.y) % 3;
        (k == 0 ? x : k == 1 ? y : z).z = float(pos.x);
        (pos.y > 2 ? x : y).x -= x.z * 0.5f;
        dst() = float4(x.z + x.x, y.z + y.x, z.z, 1.0f);"""
    ours, theirs, binary, scalar = both("", body)
    assert binary != scalar and ours.tobytes() == theirs.tobytes()
    stepped = KERNEL.replace("FUNCTIONS", "").replace("BODY", """
        int3 x = int3(0);
        int3 y = int3(1);
        (pos.x > 3 ? x : y).z++;
        dst() = float4(float(x.z), float(y.z), 0.0f, 1.0f);""")
    with pytest.raises(simt.Unsupported, match=r"a \?: stepped"):  # (the scalar build renders)
        simt.translation_unit(stepped)


def test_what_a_review_found_renders_the_same_bytes_or_is_not_carried():
    # a ?: in brackets inside one written to; a hex float literal; a declaration of a
    # template's type in a statement of passes
    functions = """
    template <class T> T look(T base, int k) {
        float tab[4];
        for (int q = 0; q < 4; q++) tab[q] = float(q) + 0.5f;
        T v = tab[k & 3] + base;
        return v;
    }"""
    ours, theirs, binary, scalar = both(functions, """
        int i = 0;
        int j = 0;
        int k = 0;
        (pos.x > 2 ? (pos.y > 4 ? i : j) : k) = 5;
        float a[4];
        for (int q = 0; q < 4; q++) a[q] = float(q);
        float h = 0x1.4p0f * float(pos.x);
        float r = look(a[2], pos.x + pos.y);
        dst() = float4(float(i * 100 + j * 10 + k), h, r, 1.0f);""")
    assert binary != scalar and ours.tobytes() == theirs.tobytes()
    for body, why in (("int x = pos.x * 0x9E3779B9;", "not an int in C++"),
                      ("int x = (pos.x - 7) / 2u;", "not an int in C++"),
                      ("int x = int(sizeof(float));", "sizeof"),
                      ("int x = 0; int y = 0; (pos.x > 5 ? x : y) = 1, x = 7;", r"a \?: written to")):
        with pytest.raises(simt.Unsupported, match=why):
            simt.translation_unit(KERNEL.replace("FUNCTIONS", "").replace("BODY", body))


def test_a_kernel_the_simt_build_does_not_carry_renders_with_the_scalar_build():
    functions = "float f(float x) { if (x > 2.0f) return 1.0f; return x; }"
    ours, theirs, binary, scalar = both(functions, "dst() = float4(f(float(pos.x)), 0.0f, 0.0f, 1.0f);")
    assert binary == scalar and ours.tobytes() == theirs.tobytes()
    with pytest.raises(simt.Unsupported, match="a return before the end"):
        simt.translation_unit(KERNEL.replace("FUNCTIONS", functions).replace("BODY", ""))


def test_a_port_with_an_early_return_is_refused_at_its_line():
    text = KERNEL.replace("FUNCTIONS", "float f(float x) {\n if (x > 2.0f) return 1.0f;\n"
                          " return x; }").replace("BODY", "dst() = float4(f(1.0f));")
    with pytest.raises(FormaError, match=r"k.blink:16:16: .*return before the end of f\(\).*Vectorize"):
        blink.compile_kernel(text, "K", "k.blink", port=True)


@pytest.mark.parametrize("k", range(8))
def test_generated_programs_render_the_same_bytes_in_both_builds(tmp_path, k):
    path = tmp_path / f"gen_{k}.glsl"
    path.write_text(program(11, k), encoding="utf-8")
    outcome = simt_equal.compare(load_plate(path), size=(11, 5))
    assert outcome.same and outcome.build != "scalar", outcome


def test_a_multipass_chain_renders_the_same_bytes_in_both_builds(monkeypatch):
    mp = load(ROOT / "tests" / "multipass" / "plates" / "trail.passes.json")  # feedback
    steps, checked, size = list(range(5)), {4}, (37, 21)
    ours = blinkchain.run(mp, size, steps, checked)
    monkeypatch.setattr(blink, "simt_object", lambda *a: None)  # the scalar build alone
    theirs = blinkchain.run(mp, size, steps, checked)
    assert ours[4].keys() == theirs[4].keys()
    for name in ours[4]:
        assert ours[4][name].tobytes() == theirs[4][name].tobytes(), name
