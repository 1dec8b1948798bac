"""Image inputs: a plate's `uniform sampler2D`, read the same way by every path.

The TD port reads sTD2DInputs[i]; the Blink kernel an Image<eRead, eAccessRandom,
eEdgeClamped> through helpers that sample as GL does; the WGSL port a texture and a
sampler. The harness feeds every path the same images (harness/inputs.py).
"""
from __future__ import annotations

import textwrap

import numpy as np
import pytest

from conftest import ROOT
from forma.cli import main
from harness import images, inputs, render, setup_run
from harness.targets import TARGETS
from transpile.backends.blink import nk
from transpile.errors import FormaError
from transpile.plate import kit_text, load_plate

PATHS = ("td", "blink", "wgsl")


def image_plate(tmp_path, body: str, decls: str = "", name="img", head="precision highp sampler2D;",
                meta='{"LABEL": "first", "DEFAULT": "noise"}'):
    src = "\n".join([
        "#version 300 es", "precision highp float;", head,
        '/*{"FORMA": 1, "PLATE": 992, "TITLE": "images", "CREDIT": "test", "FORMULA": [],'
        ' "PALETTE": "FRACTALS", "PHASE": 0.5}*/',
        kit_text("head").rstrip("\n"),
        f'uniform sampler2D i_a;  // {meta}',
        textwrap.dedent(decls),
        "vec3 plate(vec2 uv) {", textwrap.indent(textwrap.dedent(body), "    "), "}",
        kit_text("main").rstrip("\n"), ""])
    path = tmp_path / f"{name}.glsl"
    path.write_text(src, encoding="utf-8")
    return path


def every_path(plate, size, given=None):
    images = inputs.for_plate(plate, given)
    out = {"canonical": render.render_canonical(plate, plate.defaults(), size, inputs=images)[0]}
    for t in PATHS:
        out[t] = TARGETS[t].render(plate, plate.defaults(), size, inputs=images)[0]
    return out


def test_an_image_read_at_its_pixel_centres_is_the_image_upright_on_every_path(tmp_path):
    """At the image's own size, texture() at each pixel's centre gives that pixel: the
    image comes back exactly, top row first, so no path flips or shifts it."""
    plate = load_plate(image_plate(tmp_path, "return texture(i_a, vec2(uv.x, 1.0 - uv.y)).rgb;"))
    img = inputs.noise((40, 30))
    for name, got in every_path(plate, (40, 30), {0: img}).items():
        assert np.abs(got[..., :3] - img[..., :3]).max() < 1e-5, name  # float rounding of st


def gl_bilinear(img: np.ndarray, s: np.ndarray, t: np.ndarray, wrap="clamp") -> np.ndarray:
    """GL's LINEAR, CLAMP_TO_EDGE (or REPEAT) sample of an image stored bottom row first,
    in float64."""
    rows = img[::-1].astype(np.float64)
    h, w = rows.shape[:2]
    x, y = s * w - 0.5, t * h - 0.5
    x0, y0 = np.floor(x), np.floor(y)
    ax, ay = (x - x0)[..., None], (y - y0)[..., None]

    def at(i, j):
        if wrap == "repeat":
            return rows[np.mod(j, h).astype(int), np.mod(i, w).astype(int)]
        return rows[np.clip(j, 0, h - 1).astype(int), np.clip(i, 0, w - 1).astype(int)]
    below = at(x0, y0) * (1 - ax) + at(x0 + 1, y0) * ax
    above = at(x0, y0 + 1) * (1 - ax) + at(x0 + 1, y0 + 1) * ax
    return below * (1 - ay) + above * ay


@pytest.mark.parametrize("wrap", ["clamp", "repeat"])
def test_texture_is_bilinear_and_clamped_or_repeating_on_every_path(tmp_path, wrap):
    """A magnified, shifted read that runs past every edge, against GL's rule in numpy;
    the page's own too (harness/page.js binds the same), where chromium is here."""
    meta = '{"LABEL": "first", "WRAP": "%s"}' % wrap
    plate = load_plate(image_plate(tmp_path, "vec2 st = vec2(uv.x, 1.0 - uv.y) * 1.6 - 0.3;\n"
                                             "return texture(i_a, st).rgb;", meta=meta))
    assert plate.images[0].wrap == wrap
    img = inputs.checker((24, 16), cells=4)
    size = (64, 48)
    y, x = np.mgrid[0:size[1], 0:size[0]]
    s, t = (x + 0.5) / size[0] * 1.6 - 0.3, (size[1] - 1 - y + 0.5) / size[1] * 1.6 - 0.3
    want = gl_bilinear(img, s, t, wrap)[..., :3]
    results = every_path(plate, size, {0: img})
    from harness import page
    if page.missing() is None:
        results["page"] = page.render_page(plate, plate.defaults(), size, angle="gl",
                                           inputs=[img])[0]
    for name, got in results.items():
        assert np.abs(got[..., :3] - want).max() < 2e-3, name


def test_texel_fetch_and_texture_size_read_whole_pixels(tmp_path):
    plate = load_plate(image_plate(tmp_path, """
        ivec2 n = textureSize(i_a, 0);
        ivec2 p = ivec2(vec2(uv.x, 1.0 - uv.y) * vec2(n));
        return texelFetch(i_a, p, 0).rgb * 0.5 + vec3(float(n.x) / 64.0, float(n.y) / 64.0, 0.0);
    """))
    img = inputs.noise((20, 12))
    results = every_path(plate, (40, 24), {0: img})
    for name, got in results.items():
        assert np.abs(got - results["canonical"]).max() < 1e-6, name
    assert abs(results["canonical"][0, 0, 0] - (img[0, 0, 0] * 0.5 + 20 / 64)) < 1e-6


def test_the_image_warp_plate_reads_a_file_given_with_input(tmp_path, capsys):
    from harness import images
    path = tmp_path / "in.exr"
    images.write_image(inputs.ramp((50, 30)), path)
    plate = load_plate(ROOT / "tests" / "plates" / "image_warp.glsl")
    default = render.render_canonical(plate, plate.defaults())[0]
    given = inputs.parse([f"0={path}"])
    assert np.array_equal(given[0], inputs.ramp((50, 30)))
    other = render.render_canonical(plate, plate.defaults(), inputs=inputs.for_plate(plate, given))[0]
    assert np.abs(default - other).max() > 0.1  # the input is really read
    status = main(["check", str(ROOT / "tests" / "plates" / "image_warp.glsl"), "--ports",
                   str(ROOT / "tests" / "ports"), "--input", f"0={path}", "--out", str(tmp_path / "co")])
    assert status == 0, capsys.readouterr().out


@pytest.mark.parametrize("decls, body, message", [
    ("", "sampler2D s = i_a; return vec3(0.0);", "a sampler2D is an image input"),
    ("vec4 get(inout sampler2D s) { return texture(s, vec2(0.5)); }", "return get(i_a).rgb;",
     "a sampler2D parameter cannot be inout"),
    ("void get(out sampler2D s) { }", "return vec3(0.0);", "a sampler2D parameter cannot be out"),
    ("vec4 get(sampler2D s[2]) { return texture(s[0], vec2(0.5)); }", "return vec3(0.0);",
     "an array of sampler2D parameters is not carried"),
    ("vec4 get(sampler2D s) { return texture(s, vec2(0.5)); }",
     "return get(uv.x < 0.5 ? i_a : i_a).rgb;", "?: cannot choose between samplers"),
    ('uniform sampler2D i_b; // {"LABEL": "b", "DEFAULT": "ramp"}',
     "return texture(uv.x < 0.5 ? i_a : i_b, uv).rgb;", "?: cannot choose between samplers"),
    ('uniform sampler2D i_b;', "return texture(i_b, uv).rgb;", "image 'i_b' has no metadata"),
])
def test_what_an_image_input_cannot_be_is_one_located_line(tmp_path, decls, body, message):
    with pytest.raises(FormaError) as e:
        load_plate(image_plate(tmp_path, body, decls))
    assert message in e.value.headline() and e.value.pos is not None


def test_a_lowp_sampler_is_refused_because_llvmpipe_reads_it_in_half_precision(tmp_path):
    with pytest.raises(FormaError) as e:
        load_plate(image_plate(tmp_path, "return texture(i_a, uv).rgb;", head=""))
    assert "precision highp sampler2D" in e.value.headline()


def test_the_host_files_wire_each_input(tmp_path):
    plate = load_plate(ROOT / "tests" / "plates" / "image_warp.glsl")
    knobs = nk.read_back(TARGETS["nk"].emit(plate))
    assert knobs["inputs"] == "2"
    built = setup_run.run(TARGETS["tdsetup"].emit(plate), "image_warp.td.py")
    comp = built["children"]["image_warp"]
    assert comp["children"]["glsl1"]["inputs"] == ["/project1/image_warp/in1",
                                                   "/project1/image_warp/in2"]
    assert comp["children"]["in1"]["kind"] == "inTOP"
    blink = TARGETS["blink"].emit(plate)
    assert blink.index("Image<eRead, eAccessRandom, eEdgeClamped> i_src;") < \
        blink.index("Image<eRead, eAccessRandom, eEdgeClamped> i_over;") < blink.index("Image<eWrite> dst;")
    wgsl = TARGETS["wgsl"].emit(plate)
    assert "@group(0) @binding(1) var i_src: texture_2d<f32>;" in wgsl
    assert "@group(0) @binding(4) var i_over_sampler: sampler;" in wgsl
    td = TARGETS["td"].emit(plate)
    assert "#define i_src sTD2DInputs[0]" in td and "#define i_over sTD2DInputs[1]" in td


def test_a_kernel_given_the_wrong_number_of_inputs_says_so(tmp_path):
    from harness import blink
    plate = load_plate(ROOT / "tests" / "plates" / "image_warp.glsl")
    binary = blink.compile_kernel(TARGETS["blink"].emit(plate), "Forma_image_warp", "w.blink")
    with pytest.raises(FormaError) as e:
        blink._run(binary, (8, 8), {}, [inputs.ramp((4, 4))])
    assert "reads 2 inputs, given 1" in e.value.headline()


@pytest.mark.parametrize("pairs, message", [
    (["0=ramp", "0=noise"], "--input gives image input 0 twice"),
    (["0=/nonexistent.png"], "no such image file (the generated ones are ramp, checker"),
    (["zero=ramp"], "--input takes INDEX=FILE"),
])
def test_input_arguments_are_checked(pairs, message):
    with pytest.raises(FormaError) as e:
        inputs.parse(pairs)
    assert message in e.value.headline()


def test_a_missing_port_is_said_missing_with_the_command_that_makes_it(tmp_path):
    from harness.check import Checker
    plate = load_plate(ROOT / "tests" / "plates" / "image_warp.glsl")
    checker = Checker(tmp_path, ports=tmp_path / "none", quiet=True)
    checker.plate(plate, [TARGETS["td"]])
    note = checker.report.rows[0].note
    assert note == (f"{tmp_path / 'none' / 'image_warp.td.glsl'} is missing (run 'forma port "
                    f"{plate.path} --out {tmp_path / 'none'}')")


SAMPLERS = ROOT / "tests" / "plates" / "image_samplers.glsl"


def test_a_sampler_parameter_becomes_one_function_per_image_on_every_path():
    """image_samplers' helpers take a sampler2D, called with both inputs and through
    another helper: each port reads each image where the canonical source does. The
    inputs swapped draw another picture, so no copy reads the other's image."""
    plate = load_plate(SAMPLERS)
    a, b = inputs.noise((24, 20)), inputs.ramp((24, 20))
    for given in ({0: a, 1: b}, {0: b, 1: a}):
        got = every_path(plate, (24, 20), given)
        for t in PATHS:
            assert np.abs(got[t] - got["canonical"]).max() < 1e-5, t
    assert np.abs(got["canonical"] - every_path(plate, (24, 20), {0: a, 1: b})["canonical"]).max() > 0.1
    text = (ROOT / "tests" / "ports" / "image_samplers.td.glsl").read_text(encoding="utf-8")
    assert "vec4 taps_i_src(vec2 p)" in text and "vec4 taps_i_over(vec2 p)" in text
    assert "soft_i_src(st, 0.2)" in text and "return mix(taps_i_src(p), px, k);" in text
    assert "sampler2D t" not in text and text.count("the image t is a parameter") == 2


TAP = """vec4 tap(sampler2D t, vec2 uv) { return texture(t, uv); }
void mainImage(out vec4 o, in vec2 f) { o = tap(iChannel0, f / iResolution.xy); }
"""


def test_the_shadertoy_sampler_parameter_reproducer_imports_and_draws_its_channel(tmp_path, capsys):
    src, out = tmp_path / "tap.glsl", tmp_path / "tap_plate.glsl"
    src.write_text(TAP, encoding="utf-8")
    assert main(["import", "shadertoy", str(src), "-o", str(out)]) == 0, capsys.readouterr().err
    plate = load_plate(out)
    img = inputs.noise((32, 24))
    got = every_path(plate, (32, 24), {0: img})
    for name, pic in got.items():  # fragCoord / iResolution at each pixel centre: the image
        assert np.abs(pic[..., :3] - img[..., :3]).max() < 1e-5, name


def test_a_sampler_helpers_prototype_and_a_name_it_would_take_are_kept_apart(tmp_path):
    """A prototype is copied with its definition; a copy's name the plate already has
    (get_i_a) takes a suffix, and the plate's own get_i_a is still the one it calls."""
    decls = """
        vec4 get(sampler2D s, vec2 p);
        vec4 get_i_a(vec2 p) { return vec4(p, 0.0, 1.0); }
        vec4 get(sampler2D s, vec2 p) { return texture(s, p); }
    """
    plate = load_plate(image_plate(tmp_path, "return (get(i_a, uv) + get_i_a(uv)).rgb;", decls))
    for t in PATHS:
        text = TARGETS[t].emit(plate)
        assert "get_i_a_1(uv) + get_i_a(uv)" in text and "sampler2D s" not in text, t
    td_text = TARGETS["td"].emit(plate)
    assert td_text.count("vec4 get_i_a_1(vec2 p)") == 2  # the prototype and the definition
    got = every_path(plate, (20, 16), {0: inputs.noise((20, 16))})
    for t in PATHS:
        assert np.abs(got[t] - got["canonical"]).max() < 1e-5, t


def test_the_agreement_figures_of_a_small_case_worked_by_hand():
    """compare() on two 2x2 images, worked out by hand: levels clamped and NaN as 0,
    non-finite values classed, and the `where` pixels alone when given."""
    a = np.zeros((2, 2, 4), np.float32)
    b = np.zeros((2, 2, 4), np.float32)
    b[0, 0, :3] = 2.0 / 255.0          # 2 levels on each channel: ch>1, not px>16
    b[0, 1, 0] = 20.0 / 255.0          # one channel 20 levels off: px>16
    a[1, 0, 1] = np.nan                # NaN against 0: its level is 0 in both
    b[1, 0, 1] = np.nan                # ... and the same class: not apart
    a[1, 1, 2] = np.inf                # +Inf (level 255) against 5.0 (clamped to 255)
    b[1, 1, 2] = 5.0
    whole = images.compare(a, b)
    assert whole.mean == pytest.approx((2 * 3 + 20) / 12)
    assert whole.ch1 == pytest.approx(4 / 12 * 100) and whole.px16 == pytest.approx(25.0)
    assert whole.max == pytest.approx(20.0)
    assert (whole.nonfinite, whole.source_nonfinite, whole.nonfinite_apart) == (3, 2, 1)
    top = images.compare(a, b, where=np.array([[True, True], [False, False]]))
    assert top.mean == pytest.approx(26 / 6) and top.px16 == pytest.approx(50.0)
    assert (top.nonfinite, top.source_nonfinite, top.nonfinite_apart) == (0, 0, 0)
    assert images.differing(a, b).tolist() == [[True, True], [False, False]]
    assert images.finite_pixels(a).tolist() == [[True, True], [False, False]]


def test_a_render_shared_by_pairs_is_derived_once_and_gives_each_the_same_figures(monkeypatch):
    """A check's canonical render is one side of its row and of each of the map's nudges
    (images.Side): its clamped levels, finiteness and OpenImageIO buffer are made once,
    and every figure is what a pair of plain arrays gives."""
    rng = np.random.default_rng(5)
    canon = rng.random((6, 5, 4), dtype=np.float32)
    canon[0, 0, 0], canon[1, 1, 1] = np.nan, np.inf
    others = [canon + rng.normal(0, s, canon.shape).astype(np.float32) for s in (0.001, 0.01, 0.1)]
    where = np.ones(canon.shape[:2], bool)
    where[2] = False

    def figures(pair):
        return (pair.agreement(), pair.agreement(where), pair.differing().tolist(),
                pair.finite_apart().tolist(), pair.mean(where))
    alone = [figures(images.Pair(canon, o)) for o in others]
    made = []
    real = images.clamped
    monkeypatch.setattr(images, "clamped", lambda img: made.append(img) or real(img))
    ref = images.Side(canon)
    assert [figures(images.Pair(ref, o)) for o in others] == alone
    assert sum(img is canon for img in made) == 1  # the canonical side, once for three pairs
    assert len(made) == 1 + len(others)
