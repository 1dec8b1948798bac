"""Skip what a scene doesn't need: reachability, baking, scene switches, --explain; the
folder folds only what is sound, and the check of a specialised port never trusts it."""
from __future__ import annotations

import subprocess
import sys

import pytest
from conftest import ROOT

from harness.check import Checker
from harness import images, render
from harness.targets import TARGETS
from transpile import ast as A
from transpile.backends import blink, td
from transpile.backends.common import Options
from transpile.errors import FormaError
from transpile.explain import explain
from transpile.parser import parse
from transpile.passes import constant, specialise
from transpile.typecheck import check
from transpile.writer import Writer

LIVE = Options(live=frozenset({"p_az", "p_elev"}))


def test_live_params_are_uniforms_and_the_rest_are_baked(bulb):
    text = td.emit(bulb, LIVE)
    lines = [" ".join(l.split()) for l in text.splitlines()]
    assert "uniform float p_az; // view azimuth ° · live -180 .. 180" in lines
    assert "uniform float p_elev; // view elevation ° · live -75 .. 75" in lines
    for baked in ("p_power", "p_iter", "p_steps", "p_lightaz"):
        assert f"float {baked}" not in text and f"{baked} *" not in text
    assert "p_power = 8, p_lightaz = -36, p_iter = 12, p_steps = 160" in text  # the header says so
    # loops bounded by a baked value get it as their bound
    assert "for (int i = 0; i < 160; i++) {" in text and "float(i) >= p_steps" not in text
    assert "for (int i = 0; i < 12; i++) {" in text and "for (int j = 0; j < 8; j++) {" in text


def test_blink_bakes_what_is_not_live(bulb):
    text = blink.emit(bulb, Options(bake={"p_power": 5.0}))
    assert "float p_power;" not in text and 'defineParam(p_power' not in text
    assert 'defineParam(p_iter, "p_iter", 12.0f);' in text  # the rest stay knobs
    assert "float n = floor(5.0f + 0.5f);" in text
    assert "for (int j = 0; j < 5; j++) {" in text


def test_defaults_stay_what_users_expect(bulb):
    assert td.emit(bulb, Options()) == (ROOT / "ports" / "mandelbulb.td.glsl").read_text(encoding="utf-8")
    text = td.emit(bulb)
    assert "const float p_steps = 160.0;" in text and "if (float(i) >= p_steps) break;" in text
    assert 'defineParam(p_steps, "p_steps", 160.0f);' in blink.emit(bulb)


@pytest.mark.parametrize("feature, gone", [
    ("shadow", ["bulb_shadow(", "BULB_SHADOW"]),
    ("obscurance", ["bulb_obscurance(", "BULB_OBSCURANCE"]),
    ("specular", ["BULB_SPECULAR", "pow(max(0.0, dot(nm, hv)), 36.0)"]),
])
def test_a_switched_off_feature_is_removed_from_the_code(bulb, feature, gone):
    on, off = td.emit(bulb), td.emit(bulb, Options(off=frozenset({feature})))
    kernel = blink.emit(bulb, Options(off=frozenset({feature})))
    for g in gone:
        assert g in on and g not in off
        assert g.replace("0.0", "0.0f").replace("36.0", "36.0f").replace("max(", "forma_max(") \
            not in kernel
    assert "(0.0 *" not in off  # removed, not multiplied by zero


def test_switching_a_feature_off_changes_the_image(bulb):
    on, _ = render.render_canonical(bulb, bulb.defaults())
    for key in ("shadow", "obscurance", "specular"):
        off, _ = render.render_canonical(bulb, bulb.defaults(), off=frozenset({key}))
        assert images.compare(on, off).mean > 0.5, key


@pytest.mark.parametrize("options", [
    LIVE, Options(bake={"p_power": 5.0}, off=frozenset({"specular", "obscurance"})),
    Options(live=frozenset(), off=frozenset({"shadow"})),
], ids=["live-view", "bake-power-no-lights", "all-baked-no-shadow"])
def test_check_passes_on_specialised_ports(bulb, tmp_path, options):
    checker = Checker(tmp_path, quiet=True, options=options)
    checker.plate(bulb, [TARGETS["td"], TARGETS["blink"]])
    bad = [r for r in checker.report.rows if r.verdict != "ok"]
    assert not bad, [(r.target, r.tuple, r.note) for r in bad]
    assert len(checker.report.rows) == 2 * (1 + len(bulb.tuples()))


def test_explain_says_what_was_dropped_and_why(bulb):
    lines = explain(bulb, "td", Options(off=frozenset({"shadow"}), bake={"p_iter": 8.0}))
    text = "\n".join(lines)
    assert "dropped kit helper cycle() (line" in text and "not reached from plate()" in text
    assert "dropped function bulb_shadow()" in text and "baked or switched off" in text
    assert "dropped uniform u_t" in text and "dropped uniform p_iter" in text and "baked in at 8" in text
    assert "dropped feature shadow" in text
    kernel = "\n".join(explain(bulb, "blink", Options()))
    assert "forma_ helpers carried: forma_clamp, forma_max, forma_min" in kernel


def test_bad_options_are_one_error(bulb):
    with pytest.raises(FormaError, match="has no param 'p_nope'"):
        td.emit(bulb, Options(bake={"p_nope": 1.0}))
    with pytest.raises(FormaError, match="has no feature 'fog'"):
        blink.emit(bulb, Options(off=frozenset({"fog"})))
    r = subprocess.run([sys.executable, "-m", "forma.cli", "port", "mandelbulb", "--off", "shadow"],
                       capture_output=True, text=True, cwd=ROOT)
    assert r.returncode == 2 and "give --out ANOTHER_DIR" in r.stderr


@pytest.mark.parametrize("path", sorted((ROOT / "shaders").glob("*.glsl")), ids=lambda p: p.stem)
def test_every_plate_specialises_and_still_passes(path, tmp_path):
    """On every plate: one param live, the rest baked, every feature off — and the
    specialised TD and Blink ports still render what the canonical source renders."""
    from transpile.plate import load_plate
    plate = load_plate(path)
    options = Options(live=frozenset({plate.params[0].name}),
                      off=frozenset(f.key for f in plate.features))
    assert any("baked in at" in l for l in explain(plate, "blink", options))
    checker = Checker(tmp_path, quiet=True, options=options)
    checker.plate(plate, [TARGETS["td"], TARGETS["blink"]])
    bad = [(r.target, r.tuple, r.note) for r in checker.report.rows if r.verdict != "ok"]
    assert not bad


# ---- the folder folds only what is sound ------------------------------------------
FOLD_PLATES = sorted((ROOT / "tests" / "plates").glob("fold_*.glsl"))


def _main(body: str, head: str = "") -> tuple[list, A.FunctionDef]:
    unit = parse("#version 300 es\nprecision highp float;\nprecision highp int;\n"
                 f"uniform float p_k;\nfloat g;\nbool bump() {{ g += 1.0; return g > 0.0; }}\n"
                 f"{head}\nvoid main() {{\n{body}\n}}\n")
    check(unit)
    return unit.decls, next(d for d in unit.decls if isinstance(d, A.FunctionDef) and d.name == "main")


def _values(body: str) -> dict:
    """Each local of main's body by name: the value the folder gives its initialiser."""
    _, main = _main(body)
    return {x.name: specialise.value_of(x.init, {}) for s in main.body.stmts
            for x in s.decl.declarators}


def test_ints_and_uints_fold_as_the_gpu_wraps_them():
    v = _values("""bool a = 65536 * 65536 == 0; int b = 2147483647 + 1; int c = -7 / 2;
        int d = 7 / -2; int e = 1 << 31; int f = -8 >> 1; uint h = 0xFFFFFFFFu + 2u;
        uint i = 0u - 1u; uint j = 0x80000000u >> 31; int k = int(0xFFFFFFFFu);
        uint l = uint(-1); int m = -(-2147483647 - 1); int n = ~0; int o = 7 % 3;
        int q = int(-2.75); bool r = 3000000000u > 2000000000u;""")
    assert v == {"a": True, "b": -2 ** 31, "c": -3, "d": -3, "e": -2 ** 31, "f": -4, "h": 1,
                 "i": 2 ** 32 - 1, "j": 1, "k": -1, "l": 2 ** 32 - 1, "m": -2 ** 31, "n": -1,
                 "o": 1, "q": -2, "r": True}


def test_what_glsl_leaves_undefined_is_never_folded():
    v = _values("""int a = 5 / 0; int b = 5 % 0; int c = -5 % 3; int d = 1 << 32;
        int e = (-2147483647 - 1) / -1; uint f = 4u / 0u; int h = int(3.0e9); uint i = uint(-1.0);""")
    assert all(x is None for x in v.values()), v


def test_floats_fold_only_where_every_gpu_gives_the_same():
    v = _values("""float a = 0.5 + 0.25; float b = 0.1 + 0.2; float c = sqrt(4.0); float d = 3.0 / 3.0;
        float e = 1.0 / 4.0; float f = 1.0e-30 * 1.0e-10; float h = fract(-1.0e-10); float i = floor(2.5);
        float j = float(16777217); bool k = 0.1 + 0.2 == 0.3;""")
    assert v["a"] == 0.75 and v["e"] == 0.25 and v["i"] == 2.0
    for name in "bcdfhjk":  # rounded, sqrt, a divide by 3, a denormal, fract's rounding, 2**24 + 1
        assert v[name] is None, name


def test_a_side_effect_is_never_folded_away():
    v = _values("""bool a = bump() && false; bool b = bump() || true; bool c = false && bump();
        bool d = true || bump(); bool e = (g += 1.0) > 0.0 && false; bool f = (g++ > 0.0) || true;
        float h = (bump() && false) ? 1.0 : 2.0; float i = (false && bump()) ? 1.0 : 2.0;""")
    assert v == {"a": None, "b": None, "c": False, "d": True, "e": None, "f": None, "h": None, "i": 2.0}


def test_an_if_whose_condition_calls_keeps_the_call():
    decls, main = _main("if (bump() && false) g = 5.0;\nif (false && bump()) g = 6.0;")
    specialise.run(decls, {"p_k": 1.0})
    text = Writer().unit(A.Unit(decls))
    assert "bump() && false" in text and "6.0" not in text


def test_locals_written_by_modf_or_a_swizzle_or_a_call_are_not_constants():
    decls, main = _main("""float whole = 2.0; float part = modf(p_k, whole);
        int w = int(whole); if (w == 2) g = 1.0;
        vec2 v = vec2(1.0); float n = 1.0; set(n); v.y = n; if (n < 2.0) g = 2.0;
        float m = 1.0; if (m < 2.0) g = 3.0;""", head="void set(out float x) { x = 4.0; }")
    specialise.run(decls, {"p_k": 3.5})
    text = Writer().unit(A.Unit(decls))
    assert "if (w == 2)" in text and "if (n < 2.0)" in text
    assert "if (m < 2.0)" not in text and "g = 3.0;" in text  # m is constant: folded


def _loop_bound(loop: str, k: float) -> tuple:
    decls, main = _main(f"float acc = 0.0;\n{loop}")
    specialise.run(decls, {"p_k": k})
    fors = [n for n in main.walk() if isinstance(n, A.For)]
    return specialise.value_of(fors[0].cond.right, {}), Writer().unit(A.Unit(decls))


@pytest.mark.parametrize("start, op, k", [(-2, ">=", -1.5), (-4, ">", -1.5), (0, ">=", 5.0),
                                           (3, ">=", -7.25), (-2, ">", 2.0)])
def test_a_loop_bound_is_exact_for_any_start(start, op, k):
    """The bound a baked K gives runs the loop as often as the break did."""
    loop = f"for (int i = {start}; i < 8; i++) {{ if (float(i) {op} p_k) break; acc += 1.0; }}"
    bound, text = _loop_bound(loop, k)
    broke = next(i for i in range(start, 9) if i == 8 or (i >= k if op == ">=" else i > k))
    assert len(range(start, min(8, bound))) == len(range(start, broke))
    assert "break" not in text


@pytest.mark.parametrize("loop", [
    "for (int i = 0; i < 8; i++) { acc += 1.0; if (float(i) >= p_k) break; }",  # not first
    "for (int i = 0, j = 0; i < 8; i++) { if (float(j) >= p_k) break; j++; }",  # another variable
    "for (int i = 0; i < 8; i++) { if (float(i) >= p_k) { acc = 1.0; break; } }",  # not a bare break
])
def test_a_loop_bound_is_left_where_it_is_not_proven(loop):
    bound, text = _loop_bound(loop, 5.0)
    assert bound == 8 and "break" in text


def test_a_local_named_like_a_param_is_not_baked():
    decls, main = _main("float p_k = 2.0; if (p_k > 1.0) g = 1.0;")
    specialise.run(decls, {"p_k": 0.0})
    assert "g = 1.0;" in Writer().unit(A.Unit(decls)) and "if (" not in Writer().unit(A.Unit([main]))


# ---- the check's reference does not go through the specialiser ---------------------
def _fold_options(plate) -> list:
    off = frozenset(f.key for f in plate.features)
    # the first param live (fold_int_wrap's is an int: TD's uniform takes an int)
    return [Options(live=frozenset(), off=off), Options(live=frozenset({plate.params[0].name}), off=off),
            Options(bake={plate.params[-1].name: plate.params[-1].default})]


@pytest.mark.parametrize("path", FOLD_PLATES, ids=lambda p: p.stem)
def test_fold_plates_specialised_render_what_the_canonical_source_renders(path, tmp_path):
    """All baked, one live, one baked, with every feature off: TD, Blink and WGSL
    against the canonical source with the features' initialisers false."""
    from transpile.plate import load_plate
    plate = load_plate(path)
    for options in _fold_options(plate):
        checker = Checker(tmp_path, quiet=True, options=options)
        checker.plate(plate, [TARGETS["td"], TARGETS["blink"], TARGETS["wgsl"]])
        bad = [(r.target, r.tuple, r.note) for r in checker.report.rows if r.verdict != "ok"]
        assert not bad, options
        assert sum(r.tuple.startswith("#") for r in checker.report.rows) == 3 * len(plate.tuples())


def test_the_reference_changes_only_the_switched_off_initialisers(bulb):
    text = render.canonical_without(bulb, frozenset({"shadow"}))
    assert "const bool BULB_SHADOW = false;" in text and "const bool BULB_SPECULAR = true;" in text
    assert "if (BULB_SHADOW)" in text or "BULB_SHADOW ?" in text or "BULB_SHADOW &&" in text


def _side_effects_check(tmp_path) -> list:
    from transpile.plate import load_plate
    plate = load_plate(ROOT / "tests" / "plates" / "fold_side_effects.glsl")
    checker = Checker(tmp_path, quiet=True, options=Options(
        live=frozenset({"p_mix"}), off=frozenset(f.key for f in plate.features)))
    checker.plate(plate, [TARGETS["td"]])
    return [r for r in checker.report.rows if r.tuple.startswith("#")]


def test_a_wrong_fold_fails_the_check(tmp_path, monkeypatch):
    """The check trusts no fold: made to drop a call (as the folder once did), or to
    fold a condition the wrong way, the specialised port fails it."""
    assert all(r.verdict == "ok" for r in _side_effects_check(tmp_path))
    monkeypatch.setattr(constant, "pure", lambda e: True)
    assert all(r.verdict == "FAIL" for r in _side_effects_check(tmp_path))
    monkeypatch.undo()
    real = specialise.value_of

    def flipped(e, known):
        v = real(e, known)
        return (not v) if isinstance(v, bool) and isinstance(e, A.Binary) and e.op == "&&" else v
    monkeypatch.setattr(specialise, "value_of", flipped)
    assert any(r.verdict == "FAIL" for r in _side_effects_check(tmp_path))


MODF_PLATE = (ROOT / "tests" / "plates" / "fold_out_writes.glsl")


def test_a_local_modf_writes_keeps_no_stale_value(tmp_path):
    """modf's whole part through a local initialised otherwise, specialised: on TD and
    Blink (the WGSL port declares such a local a let today, which naga refuses)."""
    from transpile.plate import load_plate
    text = MODF_PLATE.read_text(encoding="utf-8").replace(
        "    float part = fract(p_x + 3.0);\n",
        "    float whole = 2.0;\n    float part = modf(p_x + 3.0, whole);\n"
        "    if (int(whole) == 2) col.r += 0.4;\n")
    assert "modf(" in text
    path = tmp_path / "fold_modf.glsl"
    path.write_text(text, encoding="utf-8")
    plate = load_plate(path)
    checker = Checker(tmp_path, quiet=True, options=Options(live=frozenset(), off=frozenset({"glow"})))
    checker.plate(plate, [TARGETS["td"], TARGETS["blink"]])
    bad = [(r.target, r.tuple, r.note) for r in checker.report.rows if r.verdict != "ok"]
    assert not bad
    assert "int(whole) == 2" in td.emit(plate, Options(live=frozenset(), off=frozenset({"glow"})))


def test_a_folded_block_that_declares_keeps_its_scope():
    decls, main = _main("float x = 1.0;\nif (p_k > 0.5) { float x = 2.0; g = x; }\ng += x;")
    specialise.run(decls, {"p_k": 1.0})
    text = Writer().unit(A.Unit([main]))
    assert "if (" not in text and "{ float x = 2.0; g = x; }" in " ".join(text.split())


def test_the_reference_never_calls_the_specialiser(bulb, monkeypatch):
    def refused(*args, **kwargs):
        raise AssertionError("the check's reference went through the specialiser")
    monkeypatch.setattr(specialise, "run", refused)
    monkeypatch.setattr(specialise.Specialise, "run", refused)
    assert "const bool BULB_OBSCURANCE = false;" in render.canonical_without(
        bulb, frozenset({"obscurance"}))
