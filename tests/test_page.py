"""The page as a render path (harness/page.py): the canonical source in headless
chromium's WebGL2, against the moderngl render every check takes as the reference.

Without chromium these tests skip, naming the package; under CI=true, where .ci/run
installs it, a missing browser fails them.
"""
from __future__ import annotations

import json
import os
import subprocess
import sys

import numpy as np
import pytest

from conftest import PLATES, PUBLIC_PLATES, ROOT, TEST_PLATES
from harness import images, page, render
from harness.check import Checker, thresholds
from transpile.errors import FormaError
from transpile.plate import load_plate


def need_page():
    why = page.missing()
    if why:
        if os.environ.get("CI") == "true":
            pytest.fail(why)
        pytest.skip(why)


@pytest.mark.parametrize("path", PLATES + TEST_PLATES + PUBLIC_PLATES, ids=lambda p: p.stem)
def test_the_page_over_mesa_draws_what_moderngl_draws(path):
    """ANGLE over Mesa's GL runs the same llvmpipe as moderngl: the page's source, set
    as the page sets it, gives the same floats (measured: bit for bit)."""
    need_page()
    plate = load_plate(path)
    got, _ = page.render_page(plate, plate.defaults(), angle="gl")
    ref, _ = render.render_canonical(plate, plate.defaults())
    assert got.shape == ref.shape == (render.CARD[1], render.CARD[0], 4)
    assert np.allclose(got, ref, rtol=0, atol=1e-6, equal_nan=True)


def test_check_page_passes_every_plate_on_both_angles(tmp_path):
    """forma check --page: every plate, every tuple, both of ANGLE's back ends, within
    the default thresholds or the plate's own PAGE thresholds (each with its reason)."""
    need_page()
    checker = Checker(tmp_path, quiet=True)
    expected = 0
    for path in PLATES:
        plate = load_plate(path)
        for angle in page.ANGLES:
            checker.page(plate, angle)
            expected += len(plate.tuples())
    rows = checker.report.rows
    assert len(rows) == expected
    bad = [(r.plate, r.target, r.tuple, r.note) for r in rows if r.verdict != "ok"]
    assert not bad
    # the route over Mesa needs no threshold of its own: it is exact at every tuple
    assert all(r.metrics["max"] == 0.0 for r in rows if r.target == "page/gl")


def test_swiftshader_differs_where_its_sines_do():
    """The PAGE thresholds' reason, measured: SwiftShader's sin, cos, asin and acos are
    hundreds of ulps from Mesa's, while its sqrt and division are exact; over Mesa, the
    page's functions are moderngl's."""
    need_page()
    sw = {name: (med, top) for name, med, top, _ in page.precision("swiftshader")}
    gl = page.precision("gl")
    assert all(top == 0.0 for _, _, top, _ in gl)
    assert all(sw[f][0] > 100 for f in ("sin", "cos", "asin", "acos"))
    assert all(sw[f][1] == 0.0 for f in ("sqrt", "inversesqrt", "division"))


def test_page_thresholds_are_the_plates_own_and_only_for_their_angle():
    bulb = load_plate(ROOT / "shaders" / "mandelbulb.glsl")
    assert thresholds(bulb, page="swiftshader")["mean"] > images.THRESHOLDS["mean"]
    assert thresholds(bulb, page="gl") == thresholds(bulb) == images.THRESHOLDS


def test_a_shader_the_page_rejects_is_one_line_naming_the_renderer():
    need_page()
    with pytest.raises(FormaError) as e:
        page.page("gl").render("#version 300 es\nvoid main(){ nope(); }\n", (4, 4), {})
    line = e.value.headline()
    assert "\n" not in line and "rejected" in line and "llvmpipe" in line


def test_webgl_refuses_a_struct_ternary_and_so_does_the_front_end(tmp_path):
    """The rule check_webgl enforces is the page's: glslang passes ?: on a struct, ANGLE
    does not; the front end refuses it at its line and column."""
    need_page()
    src = (ROOT / "tests" / "plates" / "aggregates.glsl").read_text(encoding="utf-8")
    body = ("struct Pick { float d; };\n"
            "Pick nearer(Pick a, Pick b){ return a.d < b.d ? a : b; }\n")
    at = src.index("vec3 plate(")
    text = src[:at] + body + src[at:]
    with pytest.raises(FormaError) as e:
        page.page("swiftshader").render(text, (4, 4), {})
    assert "ternary" in e.value.headline()
    bad = tmp_path / "struct_ternary.glsl"
    bad.write_text(text, encoding="utf-8")
    with pytest.raises(FormaError) as e:
        load_plate(bad)
    line = src[:at].count("\n") + 2
    assert f"struct_ternary.glsl:{line}:" in e.value.headline()
    assert "WebGL refuses ?: on a struct" in e.value.headline()


def test_an_array_chosen_by_a_ternary_is_refused_as_the_page_refuses_it(tmp_path):
    """ANGLE: "ternary operator is not allowed for arrays in ESSL 1.0 and webgl"; the
    front end says so at the ?:, as for a struct."""
    need_page()
    src = (ROOT / "tests" / "plates" / "aggregates.glsl").read_text(encoding="utf-8")
    body = ("float pick(float a[2], float b[2], bool c){\n"
            "    float r[2] = c ? a : b;\n    return r[0];\n}\n")
    at = src.index("vec3 plate(")
    text = src[:at] + body + src[at:]
    with pytest.raises(FormaError) as e:
        page.page("swiftshader").render(text, (4, 4), {})
    assert "ternary" in e.value.headline()
    bad = tmp_path / "array_ternary.glsl"
    bad.write_text(text, encoding="utf-8")
    with pytest.raises(FormaError) as e:
        load_plate(bad)
    line = src[:at].count("\n") + 2
    assert f"array_ternary.glsl:{line}:" in e.value.headline()
    assert "WebGL refuses ?: on an array" in e.value.headline()


def test_without_a_browser_page_commands_fail_in_one_line_naming_the_package(tmp_path):
    env = dict(os.environ, FORMA_CHROMIUM=str(tmp_path / "no-chromium"))
    for args in (["render", "mandelbulb", "--target", "page", "-o", str(tmp_path / "x.exr")],
                 ["check", "mandelbulb", "--page", "--target", "none"]):
        proc = subprocess.run([sys.executable, "-m", "forma.cli", *args], cwd=ROOT, env=env,
                              capture_output=True, text=True, timeout=120)
        assert proc.returncode == 2, proc.stderr
        lines = proc.stderr.strip().splitlines()
        assert len(lines) == 1 and "chromium" in lines[0] and "apt-get install" in lines[0]
    assert not (tmp_path / "x.exr").exists()


def test_render_target_page_writes_the_pages_image(tmp_path):
    need_page()
    out = tmp_path / "bulb.page.exr"
    proc = subprocess.run([sys.executable, "-m", "forma.cli", "render", "worley", "--target",
                           "page", "--angle", "gl", "-o", str(out)], cwd=ROOT,
                          capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr
    assert proc.stderr.startswith("page: Chromium ") and "llvmpipe" in proc.stderr
    plate = load_plate(ROOT / "shaders" / "worley.glsl")
    ref, _ = render.render_canonical(plate, plate.defaults())
    assert images.compare(ref, images.read_image(out)).max == 0.0


def test_check_page_names_the_browser_and_renderers_first():
    need_page()
    proc = subprocess.run([sys.executable, "-m", "forma.cli", "check", "worley", "--page",
                           "--target", "none", "--json"], cwd=ROOT, capture_output=True,
                          text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr
    rows = json.loads(proc.stdout)
    assert {r["target"] for r in rows} == {f"page/{a}" for a in page.ANGLES}
    proc = subprocess.run([sys.executable, "-m", "forma.cli", "check", "worley", "--page",
                           "--angle", "gl", "--target", "none"], cwd=ROOT, capture_output=True,
                          text=True, timeout=300)
    first = proc.stdout.splitlines()[0]
    assert first.startswith("page: Chromium ") and page.page("gl").info.renderer in first


def test_bench_page_prints_the_pages_cost_beside_moderngls_and_the_seeds():
    """A benchmark's shape, not its times: for the bulb, a row per power the seed
    measured with the seed's figure, moderngl's and the page's; then the float probe."""
    need_page()
    proc = subprocess.run([sys.executable, "-m", "forma.cli", "bench", "mandelbulb", "--page",
                           "--quick", "--angle", "gl"], cwd=ROOT, capture_output=True,
                          text=True, timeout=600)
    assert proc.returncode == 0, proc.stderr
    lines = proc.stdout.splitlines()
    assert lines[0].startswith("page: Chromium ") and lines[1].startswith("device: GL: ")
    from harness.seed_table import SEED
    for n, ms in SEED["cost by power"].items():
        row = next(line for line in lines if line.startswith(f"p_power = {n} "))
        cells = row.split()
        assert float(cells[4]) == ms and len(cells) == 11  # seed, moderngl, page/gl
    assert [line.split()[0] for line in lines[-len(page.PROBES):]] == [n for n, _ in page.PROBES]


MEDIUMP = ROOT / "tests" / "plates" / "mediump_float.glsl"


def test_mediump_is_highp_on_every_path_as_on_the_page():
    """`precision mediump float;`: the page's desktop GPUs and SwiftShader run it at full
    precision, llvmpipe (moderngl, ANGLE over Mesa) in half floats. Every path draws the
    page's picture: fract(1000 + x) keeps x's fraction (fp16 steps by 0.5 at 1000, so
    half floats leave two values in the red)."""
    from harness.gl import ES_VERTEX, context
    from harness.targets import TARGETS
    need_page()
    plate = load_plate(MEDIUMP)
    size = (64, 32)
    page_img, _ = page.render_page(plate, plate.defaults(), size, angle="swiftshader")
    got = {"canonical": render.render_canonical(plate, plate.defaults(), size)[0],
           "page/gl": page.render_page(plate, plate.defaults(), size, angle="gl")[0]}
    for t in ("td", "blink", "wgsl"):
        got[t] = TARGETS[t].render(plate, plate.defaults(), size)[0]
    u = ((np.arange(size[0]) + 0.5) / size[0]).astype(np.float32)
    assert np.abs(page_img[..., 0] - np.mod(np.float32(1000.0) + u, np.float32(1.0))).max() < 1e-6
    for name, img in got.items():
        assert np.abs(img[..., :3] - page_img[..., :3]).max() < 1e-6, name
    # the file as written, on llvmpipe: mediump honoured, which is why the harness
    # compiles it as highp (harness/render.py canonical_source)
    as_written, _ = context().render(ES_VERTEX, plate.source, size,
                                     render.canonical_uniforms(plate, plate.defaults(), size),
                                     what="mediump as written")
    assert len(np.unique(as_written[..., 0])) <= 3


def test_ints_with_no_precision_are_highp_on_the_page_as_on_every_path():
    """A fragment shader's ints default to mediump; SwiftShader runs them in 32 bits, as
    desktop GPUs do, and the page on ANGLE over Mesa draws the highp source the harness
    gives it (tests/test_render.py holds the canonical render to numpy and the ports)."""
    need_page()
    plate = load_plate(ROOT / "tests" / "plates" / "mediump_int.glsl")
    size = (64, 32)
    ref = render.render_canonical(plate, plate.defaults(), size)[0]
    for angle in ("swiftshader", "gl"):
        img, _ = page.render_page(plate, plate.defaults(), size, angle=angle)
        assert np.abs(img[..., :3] - ref[..., :3]).max() < 1e-6, angle
