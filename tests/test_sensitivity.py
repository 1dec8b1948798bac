"""The sensitivity map (harness/sensitivity.py): a chaotic plate's right ports pass with
no hand threshold, and a wrong one still fails, however chaotic the rest of the image.
Every image here was really rendered."""
from __future__ import annotations

import numpy as np
import pytest
from conftest import PLATES, PUBLIC_PLATES, ROOT, TEST_PLATES

from harness import cache, images, mutants, render, sensitivity
from harness.check import Checker, judge
from harness.targets import TARGETS
from transpile.plate import load_plate

HASH = ROOT / "tests" / "plates" / "sine_hash.glsl"


@pytest.fixture(scope="module")
def hashed():
    return load_plate(HASH)


def tuple_of(plate, i=0):
    values = plate.tuples()[i]
    return values, values.pop("u_t", 0.0)


def test_the_map_marks_the_hash_strip_and_nothing_of_the_ramp(hashed):
    values, t = tuple_of(hashed)
    m = sensitivity.sensitivity(hashed, values, render.CARD, t)
    w = render.CARD[0]
    edge = int(values["p_edge"] * w)
    assert m.unstable[:, :edge - 1].mean() > 0.5  # the hash: float32 cannot hold it
    assert not m.unstable[:, edge + 1:].any()     # the ramp: every pixel stable
    assert 0 < m.share < sensitivity.MOST_UNSTABLE


def test_the_perturbed_renders_are_cached(hashed, tmp_path, monkeypatch):
    monkeypatch.setenv("FORMA_CACHE", str(tmp_path))
    values, t = tuple_of(hashed, 1)
    before = cache.COUNT["renders"]
    first = sensitivity.sensitivity(hashed, values, render.CARD, t)
    drawn = cache.COUNT["renders"] - before
    assert drawn == 1 + 2 + 2 + 1  # the canonical, two nudges of uniforms, two of sin, precise
    again = sensitivity.sensitivity(hashed, values, render.CARD, t)
    assert cache.COUNT["renders"] - before == drawn
    assert np.array_equal(first.unstable, again.unstable)


def test_right_ports_of_the_chaotic_plates_pass_with_no_hand_threshold(hashed, tmp_path):
    """Blink's sinf is not llvmpipe's: over the whole image its port of the hash fails
    the defaults; on the stable pixels it passes, and the row says where it differed."""
    values, t = tuple_of(hashed)
    canon, _ = render.render_canonical(hashed, values, render.CARD, t)
    blink = TARGETS["blink"].render(hashed, values, render.CARD, t)[0]
    assert images.compare(canon, blink).failures(images.THRESHOLDS)  # the old verdict
    checker = Checker(tmp_path, ports=ROOT / "tests" / "ports", quiet=True)
    checker.plate(hashed, list(TARGETS.values()))
    rows = [r for r in checker.report.rows if r.tuple.startswith("#")]
    assert rows and all(r.verdict == "ok" for r in rows), [r.note for r in rows]
    assert any(r.target == "blink" and r.note.endswith("all differences there") for r in rows)
    every = PLATES + TEST_PLATES + PUBLIC_PLATES
    assert every and not [p.name for p in every if "THRESHOLDS" in load_plate(p).header]
    # of the imported, only the two docs/checking.md names, each loosening with its WHY: a
    # product's rounding (film grain), a frame that is a hash of time (shake)
    imported = sorted((ROOT / "tests" / "imported" / "plates").glob("*.glsl"))
    assert len(imported) > 10
    assert [p.stem for p in imported if "THRESHOLDS" in load_plate(p).header] == \
        ["isf_shake", "noby_film_grain"]


def test_a_wrong_port_of_the_chaotic_plate_fails(hashed):
    """One operator changed in the ramp (stable): the check sees it through the hash."""
    ramp_line = 1 + hashed.source.splitlines().index("    float t = 0.6 * uv.x + 0.3 * uv.y;")
    site = next(s for s in mutants.sites(hashed) if s.line == ramp_line and s.what == "+ -> -")
    wrong = mutants.mutate(hashed, site)
    values, t = tuple_of(hashed)
    canon, _ = render.render_canonical(hashed, values, render.CARD, t)
    smap = sensitivity.sensitivity(hashed, values, render.CARD, t, base=canon)
    for name in ("td", "blink", "wgsl"):
        port = TARGETS[name].render(wrong, values, render.CARD, t)[0]
        row = judge(hashed.name, name, "#1", values, canon, port, smap, images.THRESHOLDS)
        assert row.verdict == "FAIL" and "on the stable pixels" in row.note, (name, row.note)


def test_a_difference_only_where_float32_is_unstable_passes_and_says_so():
    canon = np.zeros((8, 8, 4), np.float32)
    port = canon.copy()
    port[:2, :, :3] = 1.0              # a quarter of the pixels, all unstable
    unstable = np.zeros((8, 8), bool)
    unstable[:2] = True
    row = judge("p", "td", "#1", {}, canon, port, sensitivity.Map(unstable), images.THRESHOLDS)
    assert row.verdict == "ok" and row.note == "25 % of pixels unstable in float32, all differences there"
    port[5, 5, 0] = 0.1                # one stable pixel off by 25 levels: fails
    row = judge("p", "td", "#1", {}, canon, port, sensitivity.Map(unstable), images.THRESHOLDS)
    assert row.verdict == "FAIL" and row.note.startswith("mean") and "px>16" in row.note


def test_a_render_mostly_unstable_is_judged_on_the_whole_image():
    """Too few stable pixels to judge by: the whole image must agree at the plate's
    thresholds, as the check did before the map (isf_shake: its whole frame shakes by a
    hash of time, with a measured WHY for its thresholds)."""
    canon = np.zeros((4, 4, 4), np.float32)
    everywhere = sensitivity.Map(np.ones((4, 4), bool))
    row = judge("p", "td", "#1", {}, canon, canon, everywhere, images.THRESHOLDS)
    assert row.verdict == "ok" and "judged on the whole image" in row.note
    port = canon.copy()
    port[0, 0, 0] = 0.5
    row = judge("p", "td", "#1", {}, canon, port, everywhere, images.THRESHOLDS)
    assert row.verdict == "FAIL" and "too few stable ones" in row.note
    loose = dict(images.THRESHOLDS, mean=10.0, **{"ch>1": 10.0, "px>16": 10.0})
    assert judge("p", "td", "#1", {}, canon, port, everywhere, loose).verdict == "ok"


def test_the_builtin_nudge_wraps_each_transcendental_call_and_renders(hashed):
    """The map's libm model: every sin (and the like) of a function body is wrapped in a
    one-ulp nudge, const initialisers are left constant, and the source compiles."""
    from harness import ulp_nudge
    called, up = ulp_nudge.source(hashed, frozenset(), 1)
    assert "sin" in called  # and the kit's ramp's cos
    from transpile import ast as A
    calls = sum(isinstance(n, A.Call) and n.name == "sin" for n in hashed.unit.walk())
    assert calls and up.count("forma_ulp_up(sin(") == calls
    values, t = tuple_of(hashed)
    uniforms = render.canonical_uniforms(hashed, values, render.CARD, t)
    canon, _ = render.render_canonical(hashed, values, render.CARD, t)
    nudged = render.render_perturbed(hashed, uniforms, render.CARD, source=up)
    moved = sensitivity.unstable(canon, nudged)
    edge = canon.shape[1] // 2
    assert moved[:, :edge - 1].mean() > 0.3 and not moved[:, edge + 1:].any()


def test_a_measured_float32_floor_raises_the_mean_and_nothing_else():
    """A field whose every pixel moves by a fraction of a level with a last bit of sin
    holds a port to that floor on the mean; a stable pixel over a level still fails."""
    canon = np.zeros((4, 4, 4), np.float32)
    port = canon + 0.2 / 255.0              # a fifth of a level everywhere: mean 0.2
    nowhere = np.zeros((4, 4), bool)
    assert judge("p", "td", "#1", {}, canon, port, sensitivity.Map(nowhere), images.THRESHOLDS).verdict == "FAIL"
    row = judge("p", "td", "#1", {}, canon, port, sensitivity.Map(nowhere, 0.3), images.THRESHOLDS)
    assert row.verdict == "ok" and "float32's own mean 0.3" in row.note
    # float32's own mean in place of the plate's, not on top of it: 0.33 fails
    shifted = canon + 0.33 / 255.0
    assert judge("p", "td", "#1", {}, canon, shifted, sensitivity.Map(nowhere, 0.3),
                 images.THRESHOLDS).verdict == "FAIL"
    port[1, 1, 0] = 0.1                     # 25 levels on one stable pixel
    row = judge("p", "td", "#1", {}, canon, port, sensitivity.Map(nowhere, 30.0), images.THRESHOLDS)
    assert row.verdict == "FAIL" and "px>16" in row.note


def test_the_floor_is_each_pixel_s_largest_move_of_any_nudge():
    """Two nudges moving the two halves of a field by 0.3 levels each: each alone moves
    the whole by 0.15 on average, float32 moves every pixel by 0.3, and the floor is that
    (a right port is all of them at once: iq's Bandlimited fbm's Blink port differs by
    the libm and the compiler's rewrites together)."""
    base = np.zeros((4, 4, 4), np.float32)
    left, right = base.copy(), base.copy()
    left[:, :2, :3] = right[:, 2:, :3] = 0.3 / 255.0
    m = sensitivity.measured(base, [left, right], True)
    assert not m.unstable.any() and m.floor == pytest.approx(0.3, abs=1e-3)
    assert images.Pair(base, left).mean() == pytest.approx(0.15, abs=1e-3)


def test_a_knife_edge_floor_in_a_const_port_passes_on_the_stable_pixels():
    """tests/plates/knife_edge.glsl: the TD port's p_scale is a const, and where a pixel
    centre times 0.4 lands on a whole number its floor goes the other way (llvmpipe folds
    the const): over the whole image the port fails, yet every pixel it differs at is one
    the map measured unstable, and it passes with no threshold."""
    plate = load_plate(ROOT / "tests" / "plates" / "knife_edge.glsl")
    values, t = tuple_of(plate)
    canon, _ = render.render_canonical(plate, values, render.CARD, t)
    port = TARGETS["td"].render(plate, values, render.CARD, t)[0]
    differ = images.differing(canon, port)
    assert differ.any() and images.compare(canon, port).failures(images.THRESHOLDS)
    smap = sensitivity.sensitivity(plate, values, render.CARD, t, base=canon, libm=False)
    assert not (differ & smap.stable).any()
    row = judge(plate.name, "td", "#1", values, canon, port, smap, images.THRESHOLDS)
    assert row.verdict == "ok" and row.note.endswith("all differences there")


OWN_NAN = ROOT / "tests" / "plates" / "own_nan.glsl"


def test_a_source_that_is_nan_itself_passes_ports_that_are_nan_exactly_there(tmp_path):
    """own_nan divides 0 by 0 on its left at u_t 0, as a pasted posterise does: the page
    shows that NaN too, so a right port passes and the row says whose NaN it is."""
    plate = load_plate(OWN_NAN)
    checker = Checker(tmp_path, ports=ROOT / "tests" / "ports", quiet=True)
    checker.plate(plate, [TARGETS["td"], TARGETS["blink"]])
    rows = [r for r in checker.report.rows if r.tuple.startswith("#")]
    assert rows and all(r.verdict == "ok" for r in rows), [r.note for r in rows]
    assert all("the canonical render itself has" in r.note for r in rows)


def test_a_port_that_is_nan_elsewhere_or_finite_there_fails():
    plate = load_plate(OWN_NAN)
    values, t = tuple_of(plate)
    canon, _ = render.render_canonical(plate, values, render.CARD, t)
    own = ~np.isfinite(canon[..., :3]).all(axis=2)
    assert 0 < own.mean() < 1  # the left only
    cured = np.nan_to_num(canon, nan=0.0)  # a port that "fixed" the 0/0: not the page's picture
    extra = canon.copy()
    extra[~own] = np.where(np.arange(int((~own).sum()))[:, None] == 7, np.nan, extra[~own])
    infinite = np.where(np.isnan(canon), -np.inf, canon)  # non-finite there, of another kind
    for wrong in (cured, extra, infinite):
        row = judge("own_nan", "blink", "#1", values, canon, wrong, None, images.THRESHOLDS)
        assert row.verdict == "FAIL" and "nonfinite" in row.note, row.note
    same = judge("own_nan", "blink", "#1", values, canon, canon.copy(), None, images.THRESHOLDS)
    assert same.verdict == "ok" and same.metrics["source_nonfinite"] == int((~np.isfinite(canon[..., :3])).sum())
    # measuring.md's own count is kept for every other caller: NaN in either render
    assert images.compare(canon, canon.copy()).failures(images.THRESHOLDS)


def test_a_dot_summed_in_another_order_is_float32s_and_a_wrong_star_still_fails(tmp_path):
    """tests/plates/hoskins_hash.glsl: llvmpipe sums a vec3 dot in another order than the
    Blink emulation, and at a lattice point only that moves Hoskins' hash12, a star in
    one render and not the other. The uniforms' nudges cannot see it (the old FAIL); with
    dot's result nudged an ulp the port's every difference is float32's, and it passes.
    A star drawn where neither render has one still fails."""
    from harness import ulp_nudge
    plate = load_plate(ROOT / "tests" / "plates" / "hoskins_hash.glsl")
    values, t = tuple_of(plate)
    canon, _ = render.render_canonical(plate, values, render.CARD, t)
    blink = TARGETS["blink"].render(plate, values, render.CARD, t)[0]
    differ = images.differing(canon, blink)
    assert differ.any() and images.compare(canon, blink).failures(images.THRESHOLDS)
    uniforms_only = sensitivity.sensitivity(plate, values, render.CARD, t, base=canon, libm=False)
    assert (differ & uniforms_only.stable).any()
    called, _ = ulp_nudge.source(plate, frozenset(), 1)
    assert "dot" in called
    smap = sensitivity.sensitivity(plate, values, render.CARD, t, base=canon)
    assert not (differ & smap.stable).any() and smap.share < 5.0
    assert judge(plate.name, "blink", "#1", values, canon, blink, smap,
                 images.THRESHOLDS).verdict == "ok"
    wrong = blink.copy()
    cell = (slice(0, 6), slice(0, 8))  # one lattice cell's star (318 / 40 by 256 / 40)
    assert smap.stable[cell].all() and canon[cell][..., 0].max() < 0.2
    wrong[cell + (slice(0, 3),)] = 1.0
    assert judge(plate.name, "blink", "#1", values, canon, wrong, smap,
                 images.THRESHOLDS).verdict == "FAIL"


def test_only_sums_of_three_or_four_terms_are_nudged(tmp_path):
    """A vec2 dot has one order of its sum, so it is not nudged; a vec3 dot, a vec4
    length and a vec3 normalize are."""
    from harness import ulp_nudge
    from transpile import ast as A
    text = (ROOT / "tests" / "plates" / "hoskins_hash.glsl").read_text()
    start, end = text.index("vec3 plate(vec2 uv){"), text.index("// @kit main")
    body = ("vec3 plate(vec2 uv){\n    float a = dot(uv, uv) + dot(uv.xyx, uv.yxy);\n"
            "    return normalize(vec3(a, length(uv.xyxy), 1.0));\n}\n\n")
    path = tmp_path / "sums.glsl"
    path.write_text(text[:start] + body + text[end:])
    plate = load_plate(path)
    fn = plate.function("plate")
    calls = {(n.name, n.args[0].ty.name): ulp_nudge.inexact(n) for n in fn.walk()
             if isinstance(n, A.Call) and n.name in ulp_nudge.SUMS}
    assert calls == {("dot", "vec2"): None, ("dot", "vec3"): "dot",
                     ("length", "vec4"): "length", ("normalize", "vec3"): "normalize"}


def test_a_frame_counter_at_its_frame_s_own_time_is_stable(tmp_path):
    """Shadertoy's iFrame is floor(u_t * 60) on every path, exact at a frame's own time
    (t = 1.5 is frame 90): the map moves the clock forward only, so an ulp back, the
    frame before, does not make every pixel that reads it unstable; forward, it still
    moves."""
    text = (ROOT / "tests" / "plates" / "hoskins_hash.glsl").read_text()
    start, end = text.index("// hash12 of"), text.index("// @kit main")
    body = ("vec3 plate(vec2 uv){\n    int frame = int(floor(u_t * 60.0));\n"
            "    return vec3(float(frame & 1), uv);\n}\n\n")
    path = tmp_path / "frames.glsl"
    path.write_text(text[:start] + body + text[end:])
    plate = load_plate(path)
    uniforms = render.canonical_uniforms(plate, plate.defaults(), render.CARD, 1.5)
    nudged = sensitivity.nudged_uniforms(uniforms, sensitivity.float_uniforms(plate, uniforms))
    assert [u["u_t"] > 1.5 for _, u in nudged] == [True, True]
    smap = sensitivity.sensitivity(plate, plate.defaults(), render.CARD, 1.5, libm=False)
    assert smap.share == 0.0


def test_the_compiler_s_rewrites_are_float32_s_and_a_wrong_cell_still_fails(monkeypatch):
    """tests/plates/factored_hash.glsl: llvmpipe factors 50 x' + 50 y' as 50 (x' + y')
    in iq's hash, a last bit apart in a fifth of the cells, where Blink computes it as
    written. The canonical with every variable precise (harness/strict.py) draws what
    Blink draws, bit for bit; the map with it calls every difference float32's, and one
    without it did not. A cell drawn wrong where it is stable still fails."""
    from harness import strict
    from harness.gl import context
    plate = load_plate(ROOT / "tests" / "plates" / "factored_hash.glsl")
    values, t = tuple_of(plate)
    uniforms = render.canonical_uniforms(plate, values, render.CARD, t)
    canon, _ = render.render_canonical(plate, values, render.CARD, t)
    blink = TARGETS["blink"].render(plate, values, render.CARD, t)[0]
    precise, _ = context().render(strict.VERTEX, strict.source(plate), render.CARD, uniforms)
    differ = images.differing(canon, blink)
    assert differ.any() and np.array_equal(precise, blink)
    smap = sensitivity.sensitivity(plate, values, render.CARD, t, base=canon)
    assert not (differ & smap.stable).any() and smap.share < 10.0
    assert judge(plate.name, "blink", "#1", values, canon, blink, smap,
                 images.THRESHOLDS).verdict == "ok"
    monkeypatch.setattr(sensitivity, "strict_render", lambda *a, **k: [])
    without = sensitivity.sensitivity(plate, values, render.CARD, t, base=canon)
    assert (differ & without.stable).any()
    wrong = blink.copy()
    ys, xs = np.nonzero(smap.stable)
    wrong[ys[:200], xs[:200], :3] += 0.5  # 200 stable pixels, half the range off
    assert judge(plate.name, "blink", "#1", values, canon, wrong, smap,
                 images.THRESHOLDS).verdict == "FAIL"
