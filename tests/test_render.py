"""Render agreement: every port against the canonical render at every tuple, and the
published ports as baselines. Every image here was really rendered."""
from __future__ import annotations

import re

import numpy as np
import pytest
from conftest import shared_text, PLATES, PUBLIC_PLATES, ROOT, TEST_PLATES, published_values

from harness.check import Checker, thresholds
from harness import images, render
from harness.targets import TARGETS
from transpile.backends import td
from transpile.backends.common import Options
from transpile.plate import load_plate


@pytest.mark.parametrize("path", PLATES + TEST_PLATES + PUBLIC_PLATES, ids=lambda p: p.stem)
def test_check_passes_at_every_tuple(path, tmp_path):
    """Every port of every plate, of every test plate, and of every public shader wrapped
    as a plate (tests/public/; their ports are emitted here rather than committed),
    renders what the canonical source renders."""
    plate = load_plate(path)
    ports = ROOT / "ports"
    if path not in PLATES:
        ports = tmp_path / "ports"
        for t in TARGETS.values():
            t.path(plate, ports).parent.mkdir(exist_ok=True)
            t.path(plate, ports).write_text(t.emit(plate, Options()), encoding="utf-8")
    checker = Checker(tmp_path, ports=ports, quiet=True)
    checker.plate(plate, list(TARGETS.values()))
    rows = checker.report.rows
    bad = [r for r in rows if r.verdict != "ok"]
    assert not bad, "\n".join(f"{r.target} {r.tuple}: {r.note}" for r in bad)
    rendered = [t for t in TARGETS.values() if t.render is not None]
    assert sum(r.tuple.startswith("#") for r in rows) == len(plate.tuples()) * len(rendered)


MEDIUMP_INT = ROOT / "tests" / "plates" / "mediump_int.glsl"


def test_ints_with_no_precision_are_highp_on_every_path():
    """A GLSL ES 3.00 fragment shader's ints default to mediump: desktop GPUs, the
    page's, run them in 32 bits, llvmpipe in 16, and float() of one as a half float.
    The reference compiles them highp (render.canonical_source), the sensitivity map's
    renders too, and it and every port draw x * 1000 + y whole."""
    from harness.gl import ES_VERTEX, context
    plate = load_plate(MEDIUMP_INT)
    size = (64, 32)
    x = np.floor((np.arange(size[0]) + 0.5) / size[0] * 318.0)[None, :]
    y = np.floor((np.arange(size[1]) + 0.5) / size[1] * 255.0)[:, None]  # top row first
    n = (x * 1000 + y).astype(np.float32)  # float32's arithmetic, as the shader's
    want = np.stack(np.broadcast_arrays(n / np.float32(318256), (n * np.float32(0.001)) % 1,
                                        (n % 97) / np.float32(96)), -1)
    assert n.max() > 2 ** 16  # past a 16-bit int, and a float16
    ref = render.render_canonical(plate, plate.defaults(), size)[0]
    assert np.abs(ref[..., :3] - want).max() < 1e-6
    uniforms = render.canonical_uniforms(plate, plate.defaults(), size)
    assert np.array_equal(render.render_perturbed(plate, uniforms, size), ref)
    for t in ("td", "blink", "wgsl"):
        assert np.abs(TARGETS[t].render(plate, plate.defaults(), size)[0] - ref).max() < 1e-6, t
    # the file as written, on llvmpipe: 16-bit ints, which is why the harness says highp
    as_written, _ = context().render(ES_VERTEX, plate.source, size, uniforms, what="as written")
    assert np.abs(as_written[..., :3] - want).max() > 0.5


def test_a_plate_stating_its_int_precision_is_compiled_as_written():
    for path in PLATES:
        plate = load_plate(path)
        states = "precision highp int;" in plate.source
        assert (render.canonical_source(plate) is plate.source) == states, path.name
    head = render.canonical_source(load_plate(MEDIUMP_INT)).splitlines()[:3]
    assert head == ["#version 300 es", "precision highp int;", "precision highp float;"]


def test_a_printed_reference_is_printed_once_a_plate(monkeypatch):
    """A plate whose reference is printed from the tree (here its ints made highp) is
    printed once for every render that asks, again for another plate; the text is the
    one printed afresh."""
    plate = load_plate(MEDIUMP_INT)
    printed = []
    real = render.canonical_without
    monkeypatch.setattr(render, "canonical_without",
                        lambda p, off: printed.append(off) or real(p, off))
    texts = [render.canonical_source(plate) for _ in range(3)]
    assert len(printed) == 1 and texts[0] == real(plate, frozenset())
    again = load_plate(MEDIUMP_INT)
    assert render.canonical_source(again) == texts[0] and len(printed) == 2


def test_whether_a_reference_is_printed_is_decided_once_a_plate(monkeypatch):
    """The walk deciding whether a plate is compiled as written runs once for every
    render that asks, and the answer is the file itself while its source is the same."""
    plate = load_plate(next(p for p in PLATES if "precision highp int;" in p.read_text()))
    asked = []
    real = render.asks_lower_precision
    monkeypatch.setattr(render, "asks_lower_precision", lambda p: asked.append(p) or real(p))
    texts = [render.canonical_source(plate) for _ in range(3)]
    assert len(asked) == 1 and all(t is plate.source for t in texts)
    plate.source = plate.source + "\n"  # another text: decided again
    assert render.canonical_source(plate) is plate.source and len(asked) == 2


def test_bulb_tuples_are_the_seeds_twenty(bulb):
    tuples = bulb.tuples()
    assert len(tuples) == 20
    assert [t["p_power"] for t in tuples[:11]] == list(range(2, 13))
    for t in tuples[11:]:
        assert t["p_power"] == 8
        for name in ("p_elev", "p_az", "p_lightaz", "p_iter", "p_steps"):
            p = bulb.param(name)
            assert p.min <= t[name] <= p.max
    assert tuples == load_plate(bulb.path).tuples()  # seeded


def set_consts(text: str, values: dict) -> str:
    """Set a tuple in a published TD port by replacing its const values (the test's own
    substitution: the published text is not something our front end parses)."""
    for name, v in published_values(text, values).items():
        text, n = re.subn(rf"(const float {name} = )[^;]+;", rf"\g<1>{float(v)!r};", text)
        assert n == 1, name
    return text


def test_published_td_port_is_a_baseline(bulb):
    published = shared_text("reference/mandelbulb.td.glsl")
    limits = thresholds(bulb)
    for values in bulb.tuples():
        theirs, _ = render.render_td(set_consts(published, values), what="published TD port")
        ours, _ = render.render_td(td.emit(bulb, td.Options(values=values)))
        agreement = images.compare(ours, theirs)
        assert agreement.failures(limits) == [], values


def test_canonical_render_is_the_bulb(bulb):
    """Not an empty frame: the bulb is lit, framed, and the background is the page's."""
    img, _ = render.render_canonical(bulb, bulb.defaults())
    assert img.shape == (256, 318, 4) and render.nonfinite(img) == 0
    background = np.array([4.0, 6.0, 10.0]) / 255.0
    lit = np.abs(img[..., :3] - background).max(axis=2) > 1e-3
    assert 0.3 < lit.mean() < 0.6  # the seed measured 41 % of pixels lit at 2.9 radii
    assert np.allclose(img[0, 0, :3], background, atol=1e-6)


def test_a_wrong_port_fails_the_check(bulb, tmp_path):
    """The check can fail: a port whose light moved is caught and its images kept."""
    canon, _ = render.render_canonical(bulb, bulb.defaults())
    wrong = td.emit(bulb).replace("vec3 kc = vec3(sin(la) * 0.7762", "vec3 kc = vec3(sin(la) * 0.6")
    port, _ = render.render_td(wrong)
    fails = images.compare(canon, port).failures(thresholds(bulb))
    assert fails and any(f.startswith("mean") for f in fails)
    d = Checker(tmp_path, quiet=True).keep(bulb, "td", 0, canon, port)
    assert {p.name for p in d.iterdir()} >= {"canonical.png", "port.png", "diff.png", "port.exr"}
    assert images.read_image(d / "port.exr").shape == (256, 318, 4)


def test_the_td_pixel_centre_is_the_pages_where_interpolated_vuv_is_not():
    """The pixel-hash plate tells them apart: the TD port's floored vUV matches the
    canonical render exactly; the old entry, uv straight from the interpolated vUV,
    hashes the neighbouring pixel along whole rows or columns."""
    from transpile.backends import td
    plate = load_plate(ROOT / "tests" / "plates" / "pixel_hash.glsl")
    canon, _ = render.render_canonical(plate, plate.defaults())
    text = td.emit(plate)
    port, _ = render.render_td(text)
    assert images.compare(canon, port).max == 0.0
    old_entry = text.replace("vec2 fc = floor(vUV.st * u_res) + 0.5;", "vec2 fc = vUV.st * u_res;")
    assert old_entry != text
    interpolated, _ = render.render_td(old_entry)
    assert images.compare(canon, interpolated).px16 > 1.0  # percent of pixels


def test_int_params_are_drawn_as_ints_and_a_small_range_is_covered():
    """An int param is never drawn as 7.62 (its branches would go unrendered), and a mode
    of a few values has each value in some tuple; stress draws it whole too."""
    from harness import stress
    plate = load_plate(ROOT / "tests" / "plates" / "prototypes.glsl")
    tuples = plate.tuples()
    assert all(isinstance(t["p_tone"], int) for t in tuples)
    assert {t["p_tone"] for t in tuples} == {0, 1, 2, 3}
    cases = stress.cases(plate, 20, 1)
    assert all(float(c.values["p_tone"]).is_integer() for c in cases)
