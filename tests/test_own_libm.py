"""Our own asin, acos and atan (harness/own_libm.py), the map's model of a libm that is
not the reference's: within 3 ulps of correctly rounded on the reference's own driver,
where its builtins are hundreds to thousands off; and the map with them judges a Blink
port of an atan/acos lattice hash on its other pixels, and a wrong port still fails.
Every value here was really rendered."""
from __future__ import annotations

import numpy as np
import pytest
from conftest import ROOT

from harness import images, own_libm, render, sensitivity
from harness.check import judge
from harness.gl import ES_VERTEX, context
from harness.own_libm import helpers, source
from harness.targets import TARGETS
from transpile.plate import load_plate

SIDE = 128
PLATE = ROOT / "tests" / "plates" / "invtrig_hash.glsl"
# (the call, its domain, numpy's in float64)
CALLS = [("forma_asin(v.x)", "asin(v.x)", (-1.0, 1.0), lambda x, y: np.arcsin(x)),
         ("forma_acos(v.x)", "acos(v.x)", (-1.0, 1.0), lambda x, y: np.arccos(x)),
         ("forma_atan(v.x)", "atan(v.x)", (-40.0, 40.0), lambda x, y: np.arctan(x)),
         ("forma_atan(v.y, v.x)", "atan(v.y, v.x)", (-8.0, 8.0), lambda x, y: np.arctan2(y, x))]


def drawn(expr: str, x: np.ndarray, y: np.ndarray) -> np.ndarray:
    """expr of each (x, y), rendered on the reference's driver, float32."""
    gl = context()
    gl.current()
    ctx = gl.ctx
    fragment = ("#version 300 es\nprecision highp float;\nprecision highp int;\n" + helpers() +
                "uniform highp sampler2D s;\nout vec4 o;\nvoid main() {\n"
                "    vec4 v = texelFetch(s, ivec2(gl_FragCoord.xy), 0);\n"
                f"    o = vec4({expr}, 0.0, 0.0, 1.0);\n}}\n")
    prog = ctx.program(vertex_shader=ES_VERTEX, fragment_shader=fragment)
    data = np.stack([x, y, np.zeros_like(x), np.zeros_like(x)], -1).reshape(SIDE, SIDE, 4).astype(np.float32)
    tex = ctx.texture((SIDE, SIDE), 4, data=data.tobytes(), dtype="f4")
    out = ctx.texture((SIDE, SIDE), 4, dtype="f4")
    fbo = ctx.framebuffer([out])
    vao = ctx.vertex_array(prog, [(gl.vbo, "2f", "a_pos")])
    try:
        fbo.use()
        tex.use(0)
        vao.render()
        got = np.frombuffer(fbo.read(components=4, dtype="f4"), np.float32)
        return got.reshape(SIDE * SIDE, 4)[:, 0].copy()
    finally:
        for obj in (vao, fbo, out, tex, prog):
            obj.release()


def ulps(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """How many float32 values apart a and b are."""
    def ordered(v):
        i = v.astype(np.float32).view(np.int32).astype(np.int64)
        return np.where(i < 0, -(i & 0x7FFFFFFF), i)
    return np.abs(ordered(a) - ordered(b))


@pytest.mark.parametrize("ours,builtin,domain,truth", CALLS, ids=[c[1] for c in CALLS])
def test_ours_within_3_ulps_where_the_drivers_are_not(ours, builtin, domain, truth):
    rng = np.random.default_rng(7)
    x, y = (rng.uniform(*domain, SIDE * SIDE).astype(np.float32) for _ in range(2))
    exact = truth(x.astype(np.float64), y.astype(np.float64)).astype(np.float32)
    sized = np.abs(exact) >= 1e-3  # a fixed absolute error is many ulps of a tiny result
    assert ulps(drawn(ours, x, y), exact)[sized].max() <= 3
    # what ours is for: llvmpipe's own is further off than that (measured; another
    # driver's may not be, and the render is then only another evaluation)
    if "llvmpipe" in context().device.renderer:
        assert ulps(drawn(builtin, x, y), exact)[sized].max() > 3


def test_outside_the_domain_the_builtins_own_value_stays():
    x = np.array([1.5, -2.0, np.inf, np.nan] * (SIDE * SIDE // 4), np.float32)
    for ours, builtin in (("forma_asin(v.x)", "asin(v.x)"), ("forma_acos(v.x)", "acos(v.x)")):
        a, b = drawn(ours, x, x), drawn(builtin, x, x)
        assert np.array_equal(a, b, equal_nan=True)
    # atan on an axis (a zero's sign picks the side), of a NaN or an infinity
    edge = np.array([0.0, -0.0, 1.0, -1.0, np.inf, -np.inf, np.nan, 2.0], np.float32)
    y, x = (a.ravel() for a in np.meshgrid(edge, edge))
    y, x = np.resize(y, SIDE * SIDE), np.resize(x, SIDE * SIDE)
    odd = ~np.isfinite(x) | ~np.isfinite(y) | (x == 0) | (y == 0)
    assert odd.any() and not odd.all()
    assert np.array_equal(drawn("forma_atan(v.y, v.x)", x, y)[odd],
                          drawn("atan(v.y, v.x)", x, y)[odd], equal_nan=True)
    odd = ~np.isfinite(x)
    assert np.array_equal(drawn("forma_atan(v.x)", x, y)[odd], drawn("atan(v.x)", x, y)[odd],
                          equal_nan=True)


def test_a_vector_is_ours_a_component_at_a_time():
    rng = np.random.default_rng(3)
    x, y = (rng.uniform(-1.0, 1.0, SIDE * SIDE).astype(np.float32) for _ in range(2))
    for vector, scalar in (("forma_acos(v.xy).y", "forma_acos(v.y)"),
                           ("forma_atan(v.xyx, v.yxy).y", "forma_atan(v.y, v.x)"),
                           ("forma_asin(v.xyxy).w", "forma_asin(v.y)")):
        assert np.array_equal(drawn(vector, x, y), drawn(scalar, x, y)), vector


def test_a_plate_with_a_helper_s_name_of_its_own_keeps_it_moved_aside(tmp_path):
    """Its own forma_atan would clash with ours: it is moved out of the helpers' way, as
    every back end moves it, and the render is made (it crashed the map once)."""
    text = PLATE.read_text()
    mine = "float forma_atan(float y, float x){ return atan(y, x); }\n\nvec3 plate(vec2 uv){"
    path = tmp_path / "mine.glsl"
    path.write_text(text.replace("vec3 plate(vec2 uv){", mine).replace(
        "vec2(atan(q.x, q.z)", "vec2(forma_atan(q.x, q.z)"))
    plate = load_plate(path)
    called, text = source(plate)
    assert called == {"acos", "atan"}
    assert "float plate_forma_atan(float y, float x)" in text
    assert "vec2(plate_forma_atan(q.x, q.z), forma_acos(q.y))" in text
    assert "return forma_atan(y, x);" in text  # its own body's atan is ours now
    values = plate.tuples()[0]
    t = values.pop("u_t", 0.0)
    assert 0 < sensitivity.sensitivity(plate, values, render.CARD, t).share < 10.0


def test_the_source_replaces_each_call():
    plate = load_plate(PLATE)
    called, text = source(plate)
    assert called == {"acos", "atan"}
    assert "forma_acos(q.y)" in text and "forma_atan(q.x, q.z)" in text


@pytest.fixture(scope="module")
def row():
    """The plate's first tuple: its canonical render, its Blink port's."""
    plate = load_plate(PLATE)
    values = plate.tuples()[0]
    t = values.pop("u_t", 0.0)
    canon, _ = render.render_canonical(plate, values, render.CARD, t)
    blink = TARGETS["blink"].render(plate, values, render.CARD, t)[0]
    return plate, values, t, canon, blink


def verdict(plate, values, canon, port, smap) -> str:
    return judge(plate.name, "blink", "#1", values, canon, port, smap, images.THRESHOLDS).verdict


def test_the_blink_port_passes_on_the_cells_the_two_libms_agree_on(row, monkeypatch):
    """Without ours the map (every other nudge, the precise render) sees too little of
    it, and the right port fails on llvmpipe's atan and acos; with ours it passes."""
    plate, values, t, canon, blink = row
    differ = images.differing(canon, blink)
    smap = sensitivity.sensitivity(plate, values, render.CARD, t, base=canon)
    assert differ.any() and not (differ & smap.stable).any()
    assert 0 < smap.share < 10.0
    assert verdict(plate, values, canon, blink, smap) == "ok"
    monkeypatch.setattr(own_libm, "ours", lambda e: None)  # the map as it was
    without = sensitivity.sensitivity(plate, values, render.CARD, t, base=canon)
    assert verdict(plate, values, canon, blink, without) == "FAIL"


def test_a_wrong_port_still_fails_on_them(row, tmp_path):
    """The lattice scaled by 1.00025 (40.01 for 40): cells' edges move onto pixels
    both libms hold still, and the port fails."""
    plate, values, t, canon, _ = row
    smap = sensitivity.sensitivity(plate, values, render.CARD, t, base=canon)
    text = PLATE.read_text()
    assert text.count("40.0 * vec2(") == 1
    path = tmp_path / "invtrig_hash.glsl"
    path.write_text(text.replace("40.0 * vec2(", "40.01 * vec2("))
    wrong = TARGETS["blink"].render(load_plate(path), values, render.CARD, t)[0]
    assert verdict(plate, values, canon, wrong, smap) == "FAIL"


REM = ROOT / "tests" / "plates" / "signed_remainder.glsl"


def test_a_signed_remainder_is_cs_in_ours_where_llvmpipe_floors_it():
    """GLSL ES leaves % of a negative operand undefined; llvmpipe takes the unsigned
    remainder of its bits (-8 % 3 is 2: 2^32 - 8 = 3 k + 2), neither C's -2 nor a floored
    1; C (and the Blink kernel) truncates: ours is C's."""
    x = np.arange(-8, 8, dtype=np.float32).repeat(SIDE * SIDE // 16)
    rem = drawn("float(int(v.x) % 3)", x, x)
    assert rem[x == -8][0] == 2.0 and rem[x == -1][0] == 0.0
    ours = drawn("float(forma_rem(int(v.x), 3))", x, x)
    assert np.array_equal(ours, np.fmod(x, 3.0))
    plate = load_plate(REM)
    called, text = source(plate)
    assert called == {"%"} and "forma_rem(h, 2) < 1" in text


def test_the_blink_port_passes_where_the_remainders_agree_and_a_wrong_one_fails(monkeypatch,
                                                                                 tmp_path):
    plate = load_plate(REM)
    values = plate.tuples()[0]
    t = values.pop("u_t", 0.0)
    canon, _ = render.render_canonical(plate, values, render.CARD, t)
    blink = TARGETS["blink"].render(plate, values, render.CARD, t)[0]
    differ = images.differing(canon, blink)
    smap = sensitivity.sensitivity(plate, values, render.CARD, t, base=canon)
    assert differ.mean() > 0.1 and not (differ & smap.stable).any()
    assert smap.share < sensitivity.MOST_UNSTABLE
    assert verdict(plate, values, canon, blink, smap) == "ok"
    text = REM.read_text()
    path = tmp_path / "signed_remainder.glsl"
    path.write_text(text.replace("h % 2 < 1", "h % 3 < 1"))
    wrong = TARGETS["blink"].render(load_plate(path), values, render.CARD, t)[0]
    assert verdict(plate, values, canon, wrong, smap) == "FAIL"
    monkeypatch.setattr(own_libm, "ours", lambda e: None)  # the map as it was
    without = sensitivity.sensitivity(plate, values, render.CARD, t, base=canon)
    assert verdict(plate, values, canon, blink, without) == "FAIL"
