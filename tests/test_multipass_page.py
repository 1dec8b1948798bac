"""The page as a multipass path (harness/page.py run_multipass): the chain drawn in
headless chromium's WebGL2, in framebuffers of its own, against the moderngl chain of
harness/multipass.py, every pass at each of a manifest's TIMES.

Without chromium these tests skip, naming the package; under CI=true, where .ci/run
installs it, a missing browser fails them (test_page.need_page).
"""
from __future__ import annotations

import json
import shutil

import numpy as np
import pytest

from test_multipass import EXPORTS, SMALL, _export, agree, imported, run
from test_page import need_page

from harness import multipass as chain, page
from harness.check import thresholds
from harness.images import compare
from harness.inputs import as_input
from transpile.multipass import load

MANIFESTS = sorted((EXPORTS / "plates").glob("*.passes.json"))
SIZE = (96, 64)


@pytest.mark.parametrize("path", MANIFESTS, ids=lambda p: p.name.split(".")[0])
def test_the_pages_chain_is_the_moderngl_chain_on_every_pass_at_every_time(path):
    """Within each pass plate's thresholds on both of ANGLE's back ends (its PAGE ones on
    SwiftShader), as `forma check` holds them; over Mesa, the same llvmpipe as moderngl,
    bit for bit (measured), so every buffer is rounded to float16 as numpy rounds it."""
    need_page()
    mp = load(path)
    rows = chain.check(path, [], size=SIZE, angles=list(page.ANGLES))
    assert {(r["pass"], r["t"], r["target"]) for r in rows} == {
        (p.name, t, f"page/{a}") for p in mp.passes for t in mp.times for a in page.ANGLES}
    assert all(r["verdict"] == "ok" for r in rows), [r for r in rows if r["verdict"] != "ok"]
    for t in mp.times:
        ref = chain.run(mp, chain.canonical, SIZE, t)
        got = page.run_multipass(mp, SIZE, t, "gl")
        for p in mp.passes:
            assert np.array_equal(got[p.name], ref[p.name], equal_nan=True), (p.name, t)
            assert np.array_equal(as_input(got[p.name]), got[p.name], equal_nan=True)


def _no_ping_pong(monkeypatch):
    """The page as it would be with one buffer a pass: a previous frame read from the
    buffer this frame has already written."""
    real = page.Page.chain

    def single(self, passes, images, size, times):
        return real(self, [dict(p, double=False) for p in passes], images, size, times)
    monkeypatch.setattr(page.Page, "chain", single)


def test_a_previous_frame_is_read_from_the_other_buffer(tmp_path, monkeypatch):
    """The trail with its image pass reading Buffer A's previous frame: the frame before
    is what Buffer A's other buffer holds; a page with one buffer a pass shows this
    frame's instead, and fails (Buffer A itself reads its own last frame before writing,
    so only a later reader tells)."""
    need_page()
    for f in EXPORTS.glob("plates/trail*"):
        shutil.copy(f, tmp_path)
    doc = json.loads((tmp_path / "trail.passes.json").read_text(encoding="utf-8"))
    doc["PASSES"][1]["CHANNELS"][0]["FRAME"] = "previous"
    (tmp_path / "trail.passes.json").write_text(json.dumps(doc), encoding="utf-8")
    mp = load(tmp_path / "trail.passes.json")
    t = 0.25
    ref = chain.run(mp, chain.canonical, SIZE, t)
    for angle in page.ANGLES:
        got = page.run_multipass(mp, SIZE, t, angle)
        assert not agree(mp, ref, got), angle
    assert np.array_equal(page.run_multipass(mp, SIZE, t, "gl")["image"], ref["image"])
    # the frame before, really: this frame's buffer through the image pass differs
    now = chain.run(load(EXPORTS / "plates" / "trail.passes.json"), chain.canonical, SIZE, t)
    assert compare(ref["image"], now["image"]).failures(thresholds(mp.get("image").plate))
    _no_ping_pong(monkeypatch)
    flat = page.run_multipass(mp, SIZE, t, "gl")
    assert np.array_equal(flat["image"], now["image"])
    assert agree(mp, ref, flat)


def test_a_feedback_chain_later_on_is_the_frames_before_it(monkeypatch):
    """Cellular fractal at t = 0.25 (frame 15) is its 15 frames before; the page steps
    them (a page that drew frame 15 alone, its buffer fed zeros, would fail)."""
    need_page()
    mp = load(EXPORTS / "plates" / "cellular_fractal.passes.json")
    assert mp.feedback
    ref = chain.run(mp, chain.canonical, SIZE, 0.25)
    assert not agree(mp, ref, page.run_multipass(mp, SIZE, 0.25, "gl"))
    real = page.Page.chain
    monkeypatch.setattr(page.Page, "chain",
                        lambda self, passes, images, size, times:
                        real(self, passes, images, size, times[-1:]))
    assert agree(mp, ref, page.run_multipass(mp, SIZE, 0.25, "gl"))


@pytest.mark.parametrize("name", ["trail", "blur"])
def test_the_page_steps_the_frames_multipass_run_steps(name, monkeypatch):
    """The same u_t a frame, from 0 with feedback, t's frame alone without."""
    need_page()
    mp = load(EXPORTS / "plates" / f"{name}.passes.json")
    drawn: list = []

    def counting(plate, size, t, inputs):
        if plate is mp.passes[0].plate:
            drawn.append(t)
        return chain.canonical(plate, size, t, inputs)
    chain.run(mp, counting, SMALL, 0.25)
    stepped: list = []
    real = page.Page.chain

    def recording(self, passes, images, size, times):
        stepped.extend(times)
        return real(self, passes, images, size, times)
    monkeypatch.setattr(page.Page, "chain", recording)
    page.run_multipass(mp, SMALL, 0.25, "gl")
    assert stepped == drawn and len(drawn) == (16 if mp.feedback else 1)


# Each buffer channel a case float16 rounding must get right, in exact float32
# arithmetic (any IEEE renderer computes the same values): ties between subnormal halves
# and then normal ones ((k + 1/2) 2^-24), ties in [1, 2) (1 + (k + 1/2) 2^-10), the
# largest half and past it (65504, the tie 65520 and on: inf; SwiftShader would write
# inf into an RGBA16F buffer as NaN), negative values from -2^-25 (-0) down.
ROUNDING = ("void mainImage(out vec4 o, in vec2 p) {\n"
            "    float k = floor(p.x) + floor(p.y) * iResolution.x;\n"
            "    o = vec4((k + 0.5) * 5.9604644775390625e-8, 1.0 + (k + 0.5) * 0.0009765625,\n"
            "             65488.0 + k * 4.0, -(k * 3.0517578125e-5 + 2.98023223876953125e-8));\n"
            "}")
LOOK = ("void mainImage(out vec4 o, in vec2 p) { o = vec4(texelFetch(iChannel0, ivec2(p), 0)"
        ".rgb * 0.5, 1.0); }")


@pytest.mark.filterwarnings("ignore:overflow encountered in cast")  # numpy's, to inf: meant
def test_each_buffer_is_rounded_to_float16_as_numpy_rounds_it(tmp_path, capsys):
    need_page()
    mp = imported(tmp_path, capsys, "rounding", _export(ROUNDING, LOOK))
    raw = chain.canonical(mp.get("buffer_a").plate, SMALL, 0.0, [])
    k = np.arange(SMALL[0] * SMALL[1]).reshape(SMALL[1], SMALL[0])[::-1]  # the rows run up
    assert np.array_equal(raw[..., 0], ((k + 0.5) * 2.0 ** -24).astype(np.float32))
    assert (as_input(raw)[..., 2] == np.inf).any() and (as_input(raw)[..., 2] == 65504).any()
    ref = chain.run(mp, chain.canonical, SMALL, 0.0)
    for angle in page.ANGLES:
        got = page.run_multipass(mp, SMALL, 0.0, angle)
        for p in mp.passes:
            assert np.array_equal(got[p.name], ref[p.name]), (angle, p.name)


def test_forma_check_of_a_manifest_has_the_pages_rows_beside_the_ports(capsys):
    need_page()
    path = EXPORTS / "plates" / "blur.passes.json"
    status, out, err = run(["check", str(path), "--target", "none", "--angle", "gl"], capsys)
    assert status == 0, err
    lines = out.splitlines()
    assert lines[0].startswith("page: Chromium ") and "llvmpipe" in lines[0]
    assert sum(" page/gl " in line and line.rstrip().endswith("ok") for line in lines) == 4
    assert lines[-1] == "4 passed, 0 failed"


def test_without_a_browser_a_manifest_check_notes_it_and_has_no_page_rows(tmp_path, capsys,
                                                                          monkeypatch):
    monkeypatch.setenv("FORMA_CHROMIUM", str(tmp_path / "no-chromium"))
    path = str(EXPORTS / "plates" / "blur.passes.json")
    status, out, err = run(["check", path, "--target", "wgsl", "--json",
                            "--ports", str(EXPORTS / "ports")], capsys)
    assert status == 0, err
    assert {r["target"] for r in json.loads(out)} == {"wgsl"}
    assert err.startswith("note: no page rows: ") and "apt-get install" in err
    status, out, err = run(["check", path, "--target", "wgsl", "--page"], capsys)
    lines = err.strip().splitlines()
    assert status == 2 and len(lines) == 1 and "chromium" in lines[0], err
