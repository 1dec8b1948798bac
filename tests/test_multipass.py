"""Multipass plates: a Shadertoy export imported as a manifest and a plate per pass,
and the chain of passes rendered frame by frame on every path (harness/multipass.py)."""
from __future__ import annotations

import json
import subprocess

import numpy as np
import pytest

from conftest import ROOT
from forma.cli import main
from harness import images, multipass as chain
from harness.check import thresholds
from harness.targets import TARGETS
from transpile.errors import FormaError
from transpile.multipass import load

EXPORTS = ROOT / "tests" / "multipass"
SMALL = (48, 32)


def run(argv, capsys):
    status = main(argv)
    out, err = capsys.readouterr()
    return status, out, err


def imported(tmp_path, capsys, name: str, doc: dict | None = None):
    src = EXPORTS / f"{name}.json"
    if doc is not None:
        src = tmp_path / f"{name}.json"
        src.write_text(json.dumps(doc), encoding="utf-8")
    out = tmp_path / f"{name}.passes.json"
    status, _, err = run(["import", "shadertoy", str(src), "-o", str(out), "--plate", "1050",
                          "--licence", "CC0-1.0"], capsys)
    assert status == 0, err
    return load(out)


def agree(mp, ref: dict, got: dict) -> list:
    return [f"{p.name}: {f}" for p in mp.passes
            for f in images.compare(ref[p.name], got[p.name]).failures(thresholds(p.plate))]


def test_a_buffer_reading_its_last_frame_steps_frames_and_every_port_matches(tmp_path, capsys):
    mp = imported(tmp_path, capsys, "trail")
    assert [p.name for p in mp.passes] == ["buffer_a", "image"] and mp.feedback
    assert [(c.name, c.previous) for c in mp.get("buffer_a").channels] == [("buffer_a", True)]
    assert [(c.name, c.previous) for c in mp.get("image").channels] == [("buffer_a", False)]
    assert "float dotAt(" in mp.get("image").plate.source  # the Common tab, in each pass
    first = chain.run(mp, chain.canonical, SMALL, 0.0)
    later = chain.run(mp, chain.canonical, SMALL, 0.25)
    assert np.abs(later["image"] - first["image"]).max() > 0.2
    # the trail is the frames before: the buffer pass alone at 0.25 draws the dot only
    buffer = mp.get("buffer_a").plate
    alone = chain.canonical(buffer, SMALL, 0.25, [np.zeros((SMALL[1], SMALL[0], 4), np.float32)])
    trail = later["buffer_a"][..., :3].sum(-1) - alone[..., :3].sum(-1)
    assert (trail > 0.1).sum() > 10
    for name in ("td", "blink", "wgsl"):
        got = chain.run(mp, chain.port(TARGETS[name]), SMALL, 0.25)
        assert not agree(mp, later, got), name


def test_a_feed_forward_chain_renders_the_frame_at_t_only(tmp_path, capsys):
    mp = imported(tmp_path, capsys, "blur")
    assert not mp.feedback
    drawn = []

    def counting(plate, size, t, inputs):
        drawn.append((plate.name, t))
        return chain.canonical(plate, size, t, inputs)
    ref = chain.run(mp, counting, SMALL, 0.5)
    assert drawn == [("blur_buffer_a", 0.5), ("blur_image", 0.5)]
    got = chain.run(mp, chain.port(TARGETS["wgsl"]), SMALL, 0.5)
    assert not agree(mp, ref, got)
    # the blur really reads the buffer: it is not the buffer itself
    assert np.abs(ref["image"] - ref["buffer_a"]).max() > 0.1


def test_the_frame_budget_is_one_line(tmp_path, capsys, monkeypatch):
    mp = imported(tmp_path, capsys, "trail")
    monkeypatch.setenv("FORMA_MULTIPASS_FRAMES", "10")
    with pytest.raises(FormaError, match="t = 0.25 is frame 15 at 60 fps, past the budget of 10"):
        chain.run(mp, chain.canonical, SMALL, 0.25)


def _export(buffer_code: str, image_code: str, buffer_inputs=(), image_inputs=None, extra=()):
    image_inputs = [{"id": 257, "channel": 0, "ctype": "buffer"}] if image_inputs is None \
        else image_inputs
    return {"Shader": {"info": {"name": "t"}, "renderpass": [
        {"type": "image", "name": "Image", "inputs": list(image_inputs), "code": image_code},
        {"type": "buffer", "name": "Buffer A", "inputs": list(buffer_inputs),
         "outputs": [{"id": 257, "channel": 0}], "code": buffer_code}, *extra]}}


PLAIN = "void mainImage(out vec4 o, in vec2 p) { o = vec4(p.x / iResolution.x, 0.5, 0.2, 1.0); }"
READ = "void mainImage(out vec4 o, in vec2 p) { o = vec4(texture(iChannel0, p / iResolution.xy).rgb, 1.0); }"


def test_a_pass_reading_a_later_buffer_reads_its_previous_frame(tmp_path, capsys):
    b = {"type": "buffer", "name": "Buffer B", "inputs": [], "outputs": [{"id": 258, "channel": 0}],
         "code": PLAIN}
    doc = _export(READ, READ, buffer_inputs=[{"id": 258, "channel": 0, "ctype": "buffer"}],
                  extra=[b])
    mp = imported(tmp_path, capsys, "later", doc)
    assert [p.name for p in mp.passes] == ["buffer_a", "buffer_b", "image"]
    assert [(c.name, c.previous) for c in mp.get("buffer_a").channels] == [("buffer_b", True)]


@pytest.mark.parametrize("doc, message", [
    (_export(READ, READ, buffer_inputs=[{"id": 1, "channel": 0, "ctype": "keyboard"}]),
     "Buffer A reads iChannel0, the keyboard (keyboard)"),
    (_export(PLAIN, READ, extra=[{"type": "cubemap", "name": "Cube A", "code": PLAIN}]),
     "its pass Cube A is a cube map pass (a plate's image inputs are 2D), which is not carried"),
    (_export(PLAIN, READ, image_inputs=[{"id": 257, "channel": 0, "ctype": "buffer",
                                         "sampler": {"filter": "nearest"}}]),
     "Image, line 1:50: Image reads iChannel0 (filter nearest) by texture(): a plate's image "
     "input is read bilinear"),
    (_export("void mainImage(out vec4 o, in vec2 p) { o = vec4(0.5); }",
             "void mainImage(out vec4 o, in vec2 p) { int i = 0; o = texelFetch(iChannel0, "
             "ivec2(p) + ivec2(i++), 0).aaaa; }"),
     "Image reads iChannel0 whole (texelFetch()) with an argument that has an effect"),
    (_export(READ, READ, buffer_inputs=[{"id": 999, "channel": 0, "ctype": "buffer"}]),
     "Buffer A's iChannel0 reads buffer id 999, which no pass of the export outputs"),
])
def test_what_a_multipass_plate_cannot_carry_is_refused_by_name(tmp_path, capsys, doc, message):
    src = tmp_path / "bad.json"
    src.write_text(json.dumps(doc), encoding="utf-8")
    status, _, err = run(["import", "shadertoy", str(src), "-o", str(tmp_path / "bad.passes.json")],
                         capsys)
    assert status == 2 and message in err.splitlines()[0], err
    assert list(tmp_path.iterdir()) == [src]


def test_a_nearest_buffer_read_by_texel_fetch_and_an_alpha_the_buffer_writes_as_1_are_carried(
        tmp_path, capsys):
    fetch = ("void mainImage(out vec4 o, in vec2 p) { vec4 c = texelFetch(iChannel0, ivec2(p), 0);"
             " o = vec4(c.rgb * c.a, 1.0); }")
    doc = _export(PLAIN, fetch, image_inputs=[{"id": 257, "channel": 0, "ctype": "buffer",
                                               "sampler": {"filter": "nearest"}}])
    mp = imported(tmp_path, capsys, "fetch", doc)
    ref = chain.run(mp, chain.canonical, SMALL, 0.0)
    assert np.abs(ref["image"][..., :3] - ref["buffer_a"][..., :3]).max() < 1e-3
    assert not agree(mp, ref, chain.run(mp, chain.port(TARGETS["blink"]), SMALL, 0.0))


@pytest.mark.parametrize("alpha, carried", [("1", False), ("(1)", False), ("0x1", False),
                                            ("1.0f", False), ("0", True), ("0.5", True)])
def test_a_buffer_writing_alpha_1_as_an_int_literal_needs_no_alpha_pass(tmp_path, capsys, alpha,
                                                                         carried):
    # vec4(c, 1) is alpha 1.0 as vec4(c, 1.0) is (as mrange's "A bit blurry" writes it)
    buffer = ("void mainImage(out vec4 o, in vec2 p) { o = vec4(vec3(p.x / iResolution.x), "
              + alpha + "); }")
    whole = ("void mainImage(out vec4 o, in vec2 p) { vec4 c = texture(iChannel0, p / iResolution.xy);"
             " o = vec4(c.rgb * c.a, 1.0); }")
    mp = imported(tmp_path, capsys, "ones", _export(buffer, whole))
    assert [p.name for p in mp.passes] == (["buffer_a", "buffer_a_alpha", "image"] if carried
                                           else ["buffer_a", "image"])


ALPHA_RAMP = "void mainImage(out vec4 o, in vec2 p) { o = vec4(0.2, 0.4, 0.6, p.x / iResolution.x); }"
GET = "vec4 get(sampler2D s, vec2 uv) { return texture(s, uv); }\n"


@pytest.mark.parametrize("image, passes", [
    # a sample held in a variable read as RGB only never shows its alpha
    ("void mainImage(out vec4 o, in vec2 p) { vec4 c = texture(iChannel0, p / iResolution.xy);"
     " o = vec4(c.rgb, 1.0); }", ["buffer_a", "image"]),
    # the channel handed to a function of the shader (Hex wave equation's fetch()) that
    # returns its sample: the call is judged where its result is used
    (GET + "void mainImage(out vec4 o, in vec2 p) { vec4 c = get(iChannel0, p / iResolution.xy);"
     " o = vec4(c.zyx, 1.0); }", ["buffer_a", "image"]),
    ("vec3 rgb(vec2 uv, sampler2D s) { return texture(s, uv).rgb; }\n"
     "void mainImage(out vec4 o, in vec2 p) { o = vec4(rgb(p / iResolution.xy, iChannel0), 1.0); }",
     ["buffer_a", "image"]),
    # whole, the alpha reaching RGB: the alpha pass, as before
    ("void mainImage(out vec4 o, in vec2 p) { vec4 c = texture(iChannel0, p / iResolution.xy);"
     " o = vec4(c.aaa, 1.0); }", ["buffer_a", "buffer_a_alpha", "image"]),
])
def test_what_a_pass_does_with_a_sample_decides_whether_its_alpha_is_carried(tmp_path, capsys,
                                                                               image, passes):
    mp = imported(tmp_path, capsys, "reads", _export(ALPHA_RAMP, image))
    assert [p.name for p in mp.passes] == passes
    if "aaa" not in image:  # and the image is the buffer's RGB, as Shadertoy draws it
        want = [0.6, 0.4, 0.2] if "zyx" in image else [0.2, 0.4, 0.6]
        ref = chain.run(mp, chain.canonical, SMALL, 0.0)
        assert np.abs(ref["image"][..., :3] - want).max() < 2e-3


def test_a_sample_whose_alpha_a_function_of_the_shader_hands_back_is_refused_by_name(tmp_path,
                                                                                     capsys):
    # carried silently before: the alpha pass could not be split in, so the image drew
    # alpha 1 where Shadertoy draws the buffer's ramp
    image = (GET + "void mainImage(out vec4 o, in vec2 p) { vec4 c = get(iChannel0, "
             "p / iResolution.xy); o = vec4(c.aaa, 1.0); }")
    src = tmp_path / "bad.json"
    src.write_text(json.dumps(_export(ALPHA_RAMP, image)), encoding="utf-8")
    status, _, err = run(["import", "shadertoy", str(src), "-o", str(tmp_path / "bad.passes.json")],
                         capsys)
    assert status == 2 and "Image hands iChannel0 to get(), whose result may be a sample of it " \
        "with its alpha" in err.splitlines()[0], err
    # a buffer that writes alpha 1 has no alpha to carry: the same read is sound
    ones = ALPHA_RAMP.replace("p.x / iResolution.x", "1.0")
    assert [p.name for p in imported(tmp_path, capsys, "ones", _export(ones, image)).passes] == [
        "buffer_a", "image"]


@pytest.mark.parametrize("helper, refused", [
    ("vec2 warp(vec2 uv) { vec2 w = uv; w.x = 1.0 - w.x; return w; }", False),
    ("int n = 0;\nvec2 warp(vec2 uv) { n++; return uv; }", True),
])
def test_a_sample_split_into_its_alpha_pass_may_call_a_pure_function_twice(tmp_path, capsys,
                                                                             helper, refused):
    image = (helper + "\nvoid mainImage(out vec4 o, in vec2 p) { vec4 c = texture(iChannel0, "
             "warp(p / iResolution.xy)); o = vec4(c.aaa, 1.0); }")
    if refused:  # its write would run twice
        src = tmp_path / "bad.json"
        src.write_text(json.dumps(_export(ALPHA_RAMP, image)), encoding="utf-8")
        status, _, err = run(["import", "shadertoy", str(src), "-o",
                              str(tmp_path / "bad.passes.json")], capsys)
        assert status == 2 and "with an argument that has an effect" in err.splitlines()[0], err
        return
    mp = imported(tmp_path, capsys, "warp", _export(ALPHA_RAMP, image))
    assert [p.name for p in mp.passes] == ["buffer_a", "buffer_a_alpha", "image"]
    ref = chain.run(mp, chain.canonical, SMALL, 0.0)
    x = (np.arange(SMALL[0]) + 0.5) / SMALL[0]  # the buffer's alpha ramp, mirrored
    assert np.abs(ref["image"][0, :, 0] - x[::-1]).max() < 2e-3


@pytest.mark.parametrize("edit, message", [
    (lambda m: m["PASSES"][0]["CHANNELS"][0].update(FRAME="this"),
     "channel iChannel0 of pass buffer_a reads this frame of itself"),
    (lambda m: m["PASSES"][1]["CHANNELS"].clear(),
     "pass image's CHANNELS are [], but its plate trail_image.glsl reads the image inputs "
     "['iChannel0']"),
    (lambda m: m.update(OUTPUT="buffer_c"), "OUTPUT buffer_c is none of the passes"),
    (lambda m: m["PASSES"][1]["CHANNELS"][0].update(IMAGE="ramp"), "$.PASSES[1].CHANNELS[0]"),
])
def test_a_manifest_is_checked_where_it_is_wrong(tmp_path, capsys, edit, message):
    mp = imported(tmp_path, capsys, "trail")
    doc = json.loads(mp.path.read_text(encoding="utf-8"))
    edit(doc)
    mp.path.write_text(json.dumps(doc, indent=2), encoding="utf-8")
    with pytest.raises(FormaError) as e:
        load(mp.path)
    assert message in e.value.headline() and "trail.passes.json:" in e.value.headline()


def test_forma_check_of_a_manifest_compares_every_pass_at_its_times(tmp_path, capsys):
    mp = imported(tmp_path, capsys, "trail")
    ports = tmp_path / "ports"
    argv = ["check", str(mp.path), "--target", "wgsl", "--json", "--ports", str(ports)]
    # before forma port, each pass plate's port is missing: the chain's check says so
    status, out, _ = run(argv, capsys)
    missing = [(r["pass"], r["verdict"]) for r in json.loads(out) if r["t"] is None]
    assert status == 1 and missing == [("buffer_a", "FAIL"), ("image", "FAIL")]
    assert run(["port", str(mp.path), "--out", str(ports)], capsys)[0] == 0
    status, out, err = run(argv, capsys)
    rows = json.loads(out)
    assert status == 0, err
    statics = [r for r in rows if r["t"] is None]
    assert [(r["pass"], r["note"]) for r in statics] == [
        ("buffer_a", "golden text, validates"), ("image", "golden text, validates")]
    rows = [r for r in rows if r["t"] is not None]
    assert {(r["pass"], r["t"], r["frame"]) for r in rows} == {
        ("buffer_a", 0.0, 0), ("image", 0.0, 0), ("buffer_a", 0.25, 15), ("image", 0.25, 15)}
    # and the page's chain on each of ANGLE's back ends, wherever chromium is
    from harness import page
    pages = set() if page.missing() else {f"page/{a}" for a in page.ANGLES}
    assert all(r["verdict"] == "ok" for r in rows)
    assert {r["target"] for r in rows} == {"wgsl", *pages}


def test_the_td_network_is_the_chain_the_manifest_says(tmp_path, capsys):
    from harness import setup_run
    from transpile.backends import td
    from transpile.backends.td import network
    mp = imported(tmp_path, capsys, "trail")
    built = setup_run.run(network.emit(mp), "trail.passes.td.py")
    comp = built["children"]["trail"]["children"]
    a, image = comp["pass_buffer_a"], comp["pass_image"]
    clear, last = comp["clear_buffer_a"], comp["last_buffer_a"]
    assert comp["pass_buffer_a_pixel"]["text"] == td.emit(mp.get("buffer_a").plate)
    assert comp["pass_image_pixel"]["text"] == td.emit(mp.get("image").plate)
    assert a["par"]["pixeldat"]["val"].endswith("/pass_buffer_a_pixel")
    # Buffer A reads its last frame through a Feedback TOP targeting it, fed zeros
    assert a["inputs"] == [last["path"]] and last["par"]["top"]["val"] == a["path"]
    assert last["inputs"] == [clear["path"]] and last["par"]["reset"]["val"] == 0
    assert [clear["par"][c]["val"] for c in ("colorr", "colorg", "colorb", "alpha")] == [0.0] * 4
    assert image["inputs"] == [a["path"]] and comp["out1"]["inputs"] == [image["path"]]
    for top in (a, image, clear, last):
        assert top["par"]["format"]["val"] == "rgba32float"
        assert (top["par"]["resolutionw"]["val"], top["par"]["resolutionh"]["val"]) == (318, 256)
    assert (a["par"]["vec0name"]["val"], a["par"]["vec0valuex"]["expr"]) == ("u_t", "absTime.seconds")
    assert image["par"]["vec0name"]["val"] is None  # the image pass reads no time


def test_forma_port_of_a_manifest_writes_each_pass_alone_and_the_network(tmp_path, capsys):
    from transpile.backends import td
    mp = imported(tmp_path, capsys, "blur")
    out = tmp_path / "ports"
    status, _, err = run(["port", str(mp.path), "--out", str(out)], capsys)
    assert status == 0, err
    names = sorted(p.name for p in out.iterdir())
    assert {"blur.passes.td.py", "blur.passes.nuke.py", "blur.passes.nk"} <= set(names)
    for p in mp.passes:  # every port of every pass; the TD port as pasted alone
        assert {f"{p.plate.name}{ext}" for ext in (".td.glsl", ".td.py", ".blink", ".nk",
                                                   ".nuke.py", ".wgsl")} <= set(names)
        assert (out / f"{p.plate.name}.td.glsl").read_text(encoding="utf-8") == td.emit(p.plate)
    head = (out / "blur_image.wgsl").read_text(encoding="utf-8").split("\n")[:3]
    assert head == ["// FORMA multipass blur (blur.passes.json): pass 2 of 2, image",
                    "// each frame runs buffer_a -> image; image is the image",
                    "// image input 0 (iChannel0): buffer_a's output of this frame"]


def test_the_nuke_chain_wires_a_node_a_pass_and_refuses_feedback_by_name(tmp_path, capsys):
    from harness import nuke_run
    from transpile.backends.blink import chain
    blur = imported(tmp_path, capsys, "blur")
    built = nuke_run.run(chain.emit(blur), "blur.passes.nuke.py")["nodes"]
    # each pass is its own Group (blink/setup.py), wired Group to Group
    assert built["blur_image"]["inputs"] == ["blur_buffer_a"]
    kernel = built["blur_buffer_a"]["children"]["Forma_blur_buffer_a"]
    assert kernel["knobs"]["kernelName"]["value"] == "Forma_blur_buffer_a"
    trail = imported(tmp_path, capsys, "trail")
    with pytest.raises(FormaError, match="pass buffer_a reads buffer_a's previous frame: a Nuke "
                                         "script is a graph evaluated a frame at a time"):
        chain.emit(trail)
    out = tmp_path / "ports"
    status, _, err = run(["port", str(trail.path), "--out", str(out)], capsys)
    assert status == 0 and "note: no Nuke chain: pass buffer_a reads" in err
    assert not (out / "trail.passes.nuke.py").exists() and (out / "trail.passes.td.py").exists()
    # the .nk chain is refused alike, in the same words (chain.REFUSED)
    from transpile.backends.blink import chain_nk
    with pytest.raises(FormaError, match="pass buffer_a reads buffer_a's previous frame: a Nuke "
                                         "script is a graph evaluated a frame at a time"):
        chain_nk.emit(trail)
    assert not (out / "trail.passes.nk").exists()


FORK = ("void mainImage(out vec4 o, in vec2 p) { vec2 uv = p / iResolution.xy; "
        "o = vec4(0.5 * (texture(iChannel0, uv).rgb + texture(iChannel1, uv).rgb), 1.0); }")


def test_the_nk_chain_reads_back_wired_as_the_manifest_says_and_a_miswired_one_fails(
        tmp_path, capsys):
    from harness import nuke_paste
    from transpile.backends.blink import chain_nk, nk
    # Buffer A feeds Buffer B and the image, which reads A as input 0 and B as input 1
    b = {"type": "buffer", "name": "Buffer B", "inputs": [{"id": 257, "channel": 0, "ctype": "buffer"}],
         "outputs": [{"id": 258, "channel": 0}], "code": READ}
    doc = _export(PLAIN, FORK, extra=[b], image_inputs=[{"id": 257, "channel": 0, "ctype": "buffer"},
                                                        {"id": 258, "channel": 1, "ctype": "buffer"}])
    mp = imported(tmp_path, capsys, "fork", doc)
    text = chain_nk.emit(mp)
    chain_nk.validate(text, "fork.passes.nk", mp, nuke_paste.run)
    plate = {p.name: p.plate.name for p in mp.passes}
    read = [(name, reads) for name, reads, _ in chain_nk.wiring(nk.read_nodes(text))]
    assert read == [(p.plate.name, [plate[c.name] for c in p.channels]) for p in mp.passes]
    assert read[-1] == ("fork_image", ["fork_buffer_a", "fork_buffer_b"])
    # Nuke's own form: B takes A from the stack; A is kept by set for the image's push
    root = [line for line in text.splitlines() if line.startswith(("set ", "push ", "Group {"))]
    assert root == ["set cut_paste_input [stack 0]", "Group {", "set N_fork_buffer_a [stack 0]",
                    "Group {", "push $N_fork_buffer_a", "Group {"]
    groups = [dict(s[2]) for s in nk.read_nodes(text) if s[:2] == ("node", "Group")]
    assert [(g["xpos"], g["ypos"]) for g in groups] == [("0", "0"), ("0", "72"), ("0", "144")]
    pasted = nuke_paste.run(text, "fork.passes.nk")["nodes"]
    assert pasted["fork_buffer_b"]["inputs"] == ["fork_buffer_a"]
    assert pasted["fork_image"]["inputs"] == ["fork_buffer_a", "fork_buffer_b"]
    # miswired: the image's input 0 empty, or A in both its inputs; the fake pastes the same
    twice = text.replace("push $N_fork_buffer_a\n", "push $N_fork_buffer_a\npush $N_fork_buffer_a\n")
    for wrong, inputs in ((text.replace("push $N_fork_buffer_a\n", "push 0\n"), [None, "fork_buffer_b"]),
                          (twice, ["fork_buffer_a", "fork_buffer_a"])):
        with pytest.raises(FormaError, match="fork_image's inputs read"):
            chain_nk.validate(wrong, "fork.passes.nk", mp)
        assert nuke_paste.run(wrong, "w.nk", on_create=False)["nodes"]["fork_image"]["inputs"] == inputs
    with pytest.raises(FormaError, match=r"fork_image is placed at \['0', '14'\], not \[0, 144\]"):
        chain_nk.validate(text.replace(" ypos 144\n", " ypos 14\n"), "fork.passes.nk", mp)
    with pytest.raises(FormaError, match="fork_buffer_a's Group is not its own .nk's"):
        chain_nk.validate(text.replace("recompileCount 1", "recompileCount 2", 1), "fork.passes.nk", mp)
    # a push of a name no set gave: Tcl itself refuses it
    with pytest.raises(FormaError, match='Tcl cannot read the chain back: can.t read "N_fork_buffer_b"'):
        chain_nk.validate(text.replace("$N_fork_buffer_a", "$N_fork_buffer_b"), "fork.passes.nk", mp)


def test_a_buffer_alpha_is_carried_by_an_alpha_pass_through_feedback(tmp_path, capsys):
    # Buffer A starts as (x, 0, 0, y) and moves each channel one place each frame, alpha
    # among them; the image shows (a, r, g): at frame 3 the buffer is (y, x, 0, 0), so
    # the image is (0, y, x), y running up from the bottom
    mp = imported(tmp_path, capsys, "alpha")
    assert [p.name for p in mp.passes] == ["buffer_a", "buffer_a_alpha", "image"]
    assert [(c.input, c.name, c.previous) for c in mp.get("image").channels] == [
        ("iChannel0", "buffer_a", False), ("iChannel0_alpha", "buffer_a_alpha", False)]
    w, h = SMALL
    x = (np.arange(w) + 0.5) / w
    y = (h - np.arange(h) - 0.5) / h
    want = np.stack([np.zeros((h, w)), np.repeat(y[:, None], w, 1), np.repeat(x[None], h, 0)], -1)
    ref = chain.run(mp, chain.canonical, SMALL, 3 / 60)
    assert np.abs(ref["image"][..., :3] - want).max() < 2e-3
    for name in ("td", "blink", "wgsl"):
        got = chain.run(mp, chain.port(TARGETS[name]), SMALL, 3 / 60)
        assert np.abs(got["image"][..., :3] - want).max() < 2e-3, name


def _script(name: str, path):
    import importlib.util
    import sys
    spec = importlib.util.spec_from_file_location(name, path)
    module = importlib.util.module_from_spec(spec)
    sys.modules[name] = module
    spec.loader.exec_module(module)
    return module


def test_the_committed_multipass_plates_and_ports_are_what_their_commands_make(tmp_path):
    # by path, under names of their own: tests/imported/ has an imports.py too, and a
    # module of that name imported earlier in the run would be taken for this one
    exports, imports = (_script(f"multipass_{n}", EXPORTS / f"{n}.py") for n in ("exports", "imports"))
    for name in exports.SHADERS:  # each public export is its original's tabs, verbatim
        committed = json.loads((EXPORTS / f"{name}.json").read_text(encoding="utf-8"))
        assert committed == exports.export(name)
        original = (EXPORTS / "originals" / f"{name}.glsl").read_text(encoding="utf-8")
        for p in committed["Shader"]["renderpass"]:
            assert p["code"].strip("\n") in original
    for name, blob in exports.VERBATIM.items():  # each copied export is its source's bytes
        assert exports.blob_id((EXPORTS / name).read_bytes()) == blob, name
    assert imports.run(tmp_path) == 0
    # the ports name their plate by its path in the repository: emitted from the committed
    for name, *_ in imports.IMPORTS:
        assert main(["port", str(EXPORTS / "plates" / f"{name}.passes.json"), "--out",
                     str(tmp_path / "committed")]) == 0
    for folder, made in (("plates", tmp_path / "plates"), ("ports", tmp_path / "committed")):
        names = sorted(p.name for p in made.iterdir())
        assert names == sorted(p.name for p in (EXPORTS / folder).iterdir())
        for n in names:
            assert (made / n).read_bytes() == (EXPORTS / folder / n).read_bytes(), n


@pytest.mark.parametrize("name, feedback, common", [
    ("cellular_fractal", True, True), ("hue_rounding", False, True), ("a_bit_blurry", False, True),
    ("hex_wave_equation", True, True), ("lissajous_curves", True, False)])
def test_the_public_multipass_shaders_check_at_two_times_on_every_path(name, feedback, common):
    mp = load(EXPORTS / "plates" / f"{name}.passes.json")
    assert mp.feedback == feedback and bool(mp.doc["COMMON"]) == common
    rows = chain.check(mp.path, [TARGETS[t] for t in ("td", "blink", "wgsl")], size=(96, 64))
    assert rows and all(r["verdict"] == "ok" for r in rows), [r for r in rows if r["verdict"] != "ok"]
    assert {r["frame"] for r in rows} == {0, 15}
    runs = [r["target"] for r in rows]  # path by path: each shown once its chain has run
    assert [t for i, t in enumerate(runs) if i == 0 or runs[i - 1] != t] == ["td", "blink", "wgsl"]
    first, later = (chain.run(mp, chain.canonical, (96, 64), t) for t in mp.times)
    assert np.abs(later["image"] - first["image"]).max() > 0.1  # it moved: frames really ran


def test_a_manifest_name_that_no_pass_plate_could_take_is_refused(tmp_path, capsys):
    status, _, err = run(["import", "shadertoy", str(EXPORTS / "trail.json"), "-o",
                          str(tmp_path / "a-b.passes.json")], capsys)
    assert status == 2 and "a plate's file name is its name in every port" in err
    assert not list(tmp_path.iterdir())


def test_isf_passes_with_a_persistent_buffer_draw_what_the_shadertoy_trail_draws(tmp_path, capsys):
    out = tmp_path / "isf_trail.passes.json"
    status, _, err = run(["import", "isf", str(EXPORTS / "isf_trail.fs"), "-o", str(out),
                          "--plate", "1068"], capsys)
    assert status == 0, err
    mp = load(out)
    assert [(p.name, [(c.input, c.name, c.previous) for c in p.channels]) for p in mp.passes] == [
        ("pass0", [("trailBuffer", "pass0", True)]), ("pass1", [("trailBuffer", "pass0", False)])]
    got = chain.run(mp, chain.canonical, SMALL, 0.25)
    # the same trail as trail.json's Shadertoy passes, through the other importer
    same = chain.run(imported(tmp_path, capsys, "trail"), chain.canonical, SMALL, 0.25)
    assert np.abs(got["pass1"][..., :3] - same["image"][..., :3]).max() < 2e-3
    assert np.abs(got["pass1"] - chain.run(mp, chain.canonical, SMALL, 0.0)["pass1"]).max() > 0.2
    for name in ("td", "blink", "wgsl"):
        assert not agree(mp, got, chain.run(mp, chain.port(TARGETS[name]), SMALL, 0.25)), name


@pytest.mark.parametrize("passes, main, message", [
    ('[{"TARGET": "b", "WIDTH": "$WIDTH/2"}, {}]', "IMG_NORM_PIXEL(b, isf_FragNormCoord).rgb",
     "PASSES[0]'s WIDTH '$WIDTH/2' is not carried: every pass renders at the plate's own size"),
    ('[{"TARGET": "b"}, {}]', "IMG_NORM_PIXEL(b, isf_FragNormCoord).rgb",
     "pass 0 reads b before pass 0 writes it this frame, and b is not PERSISTENT"),
    ('[{"TARGET": "b", "PERSISTENT": true}, {}]', "IMG_NORM_PIXEL(b, isf_FragNormCoord).aaa",
     "pass 0 reads b whole (texture(), not .rgb): a pass plate carries RGB between passes"),
])
def test_what_isf_passes_cannot_carry_is_refused_by_name(tmp_path, capsys, passes, main, message):
    src = tmp_path / "bad.fs"
    src.write_text('/*{"ISFVSN": "2", "PASSES": ' + passes + '}*/\n'
                   "void main() { gl_FragColor = vec4(" + main + ", 1.0); }\n")
    status, _, err = run(["import", "isf", str(src), "-o", str(tmp_path / "bad.passes.json")],
                         capsys)
    assert status == 2 and message in err.splitlines()[0], err
    assert list(tmp_path.iterdir()) == [src]


def test_an_image_channel_is_an_in_top_of_the_network_and_the_nuke_chain_takes_it_unwired():
    from harness import nuke_run, setup_run
    from transpile.backends.blink import chain as nuke_chain
    from transpile.backends.td import network
    mp = load(EXPORTS / "plates" / "hue_rounding.passes.json")
    assert [(c.source, c.name) for c in mp.get("buffer_a").channels] == [("image", "ramp")]
    comp = setup_run.run(network.emit(mp), "hue_rounding.passes.td.py")["children"]["hue_rounding"][
        "children"]
    assert comp["in1"]["kind"] == "inTOP"
    assert comp["pass_buffer_a"]["inputs"] == [comp["in1"]["path"]]
    assert comp["pass_image"]["inputs"] == [comp["pass_buffer_a"]["path"]]
    nodes = nuke_run.run(nuke_chain.emit(mp), "hue_rounding.passes.nuke.py", {"Read1": 0})["nodes"]
    assert nodes["hue_rounding_image"]["inputs"] == ["hue_rounding_buffer_a"]  # Groups
    assert nodes["hue_rounding_buffer_a"]["inputs"] == ["Read1"]  # the selection, as alone


# feedback (trail), an image channel (hue_rounding), alpha passes (alpha)
SOME_CHAINS = ("trail", "hue_rounding", "alpha")


def assert_same_chain(one, other, names) -> None:
    """Two render paths' chains the same bit for bit, every pass at every time, on the
    committed chains named."""
    for name in names:
        mp = load(EXPORTS / "plates" / f"{name}.passes.json")
        a = chain.at_times(mp, one, SMALL, mp.times)
        b = chain.at_times(mp, other, SMALL, mp.times)
        for t in mp.times:
            for p in mp.passes:
                assert np.array_equal(a[t][p.name], b[t][p.name], equal_nan=True), \
                    (one.name, mp.name, t, p.name)


@pytest.mark.parametrize("path", ["canonical", "td", "wgsl", "blink"])
def test_the_chain_on_the_device_is_the_per_pass_chain_bit_for_bit(path):
    # every committed chain: ping-pong (trail, cellular_fractal), an image channel
    # (hue_rounding), alpha passes, a later buffer's last frame; TD's sampler array;
    # WGSL's through wgpu (harness/wgpuchain.py), the GL paths' through moderngl,
    # Blink's in one process (harness/blinkchain.py) against a process a pass a frame
    draw = chain.canonical if path == "canonical" else chain.port(TARGETS[path])
    assert (draw.shader if path in ("canonical", "td") else draw.chain) is not None
    assert_same_chain(draw, chain.per_pass(draw), [m.name.split(".")[0] for m in
                                                    sorted((EXPORTS / "plates").glob("*.passes.json"))])


def test_the_blink_chain_served_by_one_process_a_pass_is_the_chain_of_a_process_a_render(
        monkeypatch):
    monkeypatch.setenv("FORMA_NO_CACHE", "1")  # else the second chain is the first's renders
    port = chain.port(TARGETS["blink"])
    assert port.session is not None
    draw = chain.RenderPath("blink", port.draw, session=port.session)  # a render a pass
    assert_same_chain(draw, chain.per_pass(draw), SOME_CHAINS)


def rounding_cases() -> np.ndarray:
    """Where rounding to float16 is decided: every float16, the midpoints between
    neighbours and a float32 step either side, subnormal float16s, overflow, infinities,
    NaN; and random float32 bits."""
    halves = np.unique(np.arange(65536, dtype=np.uint16).view(np.float16).astype(np.float64))
    halves = halves[np.isfinite(halves)]
    mid = ((halves[:-1] + halves[1:]) / 2).astype(np.float32)
    return np.concatenate([
        halves.astype(np.float32), mid, np.nextafter(mid, np.float32(np.inf)),
        np.nextafter(mid, np.float32(-np.inf)),
        np.random.default_rng(3).integers(0, 2 ** 32, 100_000, dtype=np.uint64)
        .astype(np.uint32).view(np.float32),
        np.array([65504, 65519.996, 65520, 1e30, np.inf, -np.inf, np.nan, 2 ** -25, -2 ** -25,
                  2 ** -26, 1e-40, -1e-40, 0.0, -0.0], np.float32)])


# a pass handing its input on, as a pass's own draw rounds it (harness/handon.in_draw)
PASS_ON = """#version 300 es
precision highp float;
uniform highp sampler2D src;
layout(location = 0) out highp vec4 forma_half;  // the rounding's own name, taken
void main() { forma_half = texelFetch(src, ivec2(gl_FragCoord.xy), 0); }
"""


@pytest.mark.parametrize("way", ["a draw of its own", "in the pass's draw"])
def test_the_gpu_hands_on_float16_rounded_as_numpy_rounds_it(way):
    # harness/handon.py's rounding, both ways, on the values where rounding is decided:
    # every float16, the midpoints between neighbours and a float32 step either side,
    # subnormal float16s, overflow, infinities, NaN; and random float32 bits.
    # (llvmpipe's own conversion of a float written to RGBA16F truncates toward zero.)
    from harness import handon
    from harness.gl import ES_VERTEX, context
    values = rounding_cases()
    w = 512
    v = np.zeros(-(-len(values) // (4 * w)) * 4 * w, np.float32)
    v[:len(values)] = values
    gl = context()
    gl.current()
    ctx = gl.ctx
    src = ctx.texture((w, len(v) // (4 * w)), 4, data=v.tobytes(), dtype="f4")
    dst = ctx.texture(src.size, 4, dtype="f2")
    fbo = ctx.framebuffer([dst])
    text = handon.ROUND if way == "a draw of its own" else handon.in_draw(PASS_ON)
    prog = gl.program(ES_VERTEX, text, "float16 hand-on")
    vao = ctx.vertex_array(prog, [(gl.vbo, "2f", "a_pos")])
    try:
        src.use(location=0)
        prog["src"].value = 0
        fbo.use()
        vao.render()
        got = np.frombuffer(fbo.read(components=4, dtype="f2"), np.uint16)
    finally:
        for obj in (vao, fbo, dst, src):
            obj.release()
    with np.errstate(over="ignore"):
        want = v.astype(np.float16)
    nan = np.isnan(v)
    assert np.isnan(got.view(np.float16)[nan]).all()
    assert np.array_equal(got[~nan], want.view(np.uint16)[~nan])


def test_a_pass_rounds_in_its_own_draw_where_its_one_output_is_found():
    from harness import handon
    text = handon.in_draw(PASS_ON)
    # the pass's text as it is, after its #version line; its main renamed by the
    # preprocessor; the rounding's names clear of the pass's
    assert text.startswith("#version 300 es\n#define main forma_pass_main\n#line 2\n"
                           + PASS_ON.partition("\n")[2])
    assert "vec4 forma_half_(vec4 v)" in text
    assert text.endswith("forma_pass_main();\n    forma_half = forma_half_(forma_half);\n}\n")
    # no output to name, or not one: None, and the chain draws the rounding apart
    body = "void main() { o = vec4(1.0); }\n"
    for decls in ["out vec4 o[1];\n",                                    # an array
                  "#ifdef A\nout vec4 o;\n#else\nout vec4 p;\n#endif\n",  # two
                  "out vec3 o;\n",                                       # not a vec4
                  ""]:
        assert handon.in_draw("#version 300 es\n" + decls + body) is None, decls
    assert handon.in_draw("out vec4 o;\n" + body) is None              # no #version line
    # a function's out parameter is not the output
    two = "out vec4 o;\nvoid f(out vec4 x) { x = vec4(0.0); }\n" + body
    assert handon.in_draw("#version 300 es\n" + two).endswith("o = forma_half(o);\n}\n")
    # a name a directive spells is taken too
    macro = "#version 300 es\n#define forma_pass_main 1\nout vec4 o;\n" + body
    assert "#define main forma_pass_main_\n" in handon.in_draw(macro)
    # a directive naming main could undo the rename: the rounding is drawn apart
    for directive in ("#undef main", "#define main2 main", "#if defined(main)\n#endif"):
        assert handon.in_draw(f"#version 300 es\n{directive}\nout vec4 o;\n" + body) is None


def test_every_committed_chain_rounds_in_its_passes_own_draws():
    # what the bit-for-bit tests above hold is the chain a frame a draw a pass: every
    # pass some channel reads has its rounding program, and the driver builds it
    from harness import handon, wgpuchain
    from harness.gl import context
    for manifest in sorted((EXPORTS / "plates").glob("*.passes.json")):
        mp = load(manifest)
        for p in mp.passes:
            if p.name in mp.read:
                for path in (chain.canonical, chain.port(TARGETS["td"])):
                    shader = path.shader(p.plate, SMALL, 0.0)
                    fused = handon.in_draw(shader.fragment)
                    assert fused is not None, (mp.name, p.name)
                    context().program(shader.vertex, fused, f"{mp.name} {p.name}")
                assert wgpuchain.rounds_in_draw(p.plate), (mp.name, p.name)


def drawn(text: str, values: np.ndarray, dtype: str) -> np.ndarray:
    """A pass's text drawn over `values` (its src texture, RGBA32F, 512 wide) into a
    target of `dtype` ("f4", "f2"), read back as that."""
    from harness.gl import ES_VERTEX, context
    gl = context()
    gl.current()
    ctx = gl.ctx
    src = ctx.texture((512, len(values) // 2048), 4, data=values.tobytes(), dtype="f4")
    dst = ctx.texture(src.size, 4, dtype=dtype)
    fbo = ctx.framebuffer([dst])
    prog = gl.program(ES_VERTEX, text, "pass")
    vao = ctx.vertex_array(prog, [(gl.vbo, "2f", "a_pos")])
    try:
        src.use(location=0)
        if "src" in prog:
            prog["src"].value = 0
        fbo.use()
        fbo.clear(0.0, 0.0, 0.0, 0.0)
        vao.render()
        return np.frombuffer(fbo.read(components=4, dtype=dtype), np.float16 if dtype == "f2"
                             else np.float32).copy()
    finally:
        for obj in (vao, fbo, dst, src):
            obj.release()


PASS_HEAD = "#version 300 es\nprecision highp float;\nuniform highp sampler2D src;\nout vec4 o;\n"
PASS_MAIN = "void main() { o = texelFetch(src, ivec2(gl_FragCoord.xy), 0) * 1.5; }\n"
# what the pass's own text may hold that the rounding appended after it must survive
# (review: a plate's macros rewrote the rounding's words, one silently)
PASSES = {
    "a macro named as a local": PASS_HEAD + "#define b (uvec4(0))\n#define x 2.0\n" + PASS_MAIN,
    "a macro for a builtin": PASS_HEAD + "#define lessThan greaterThan\n" + PASS_MAIN,
    "a macro for a precision": "#version 300 es\n#define highp mediump\nprecision highp float;\n"
                               "uniform highp sampler2D src;\nout vec4 o;\n" + PASS_MAIN,
    "a tab in a define": PASS_HEAD + "#define\troundEven(a) (a)\n" + PASS_MAIN,
    "a last line continued": PASS_HEAD + PASS_MAIN + "// the end \\",
    "a comment opened on the version line": "#version 300 es /* the\n plate */\n"
                                            + PASS_HEAD.partition("\n")[2] + PASS_MAIN,
    "a discard and an early return": PASS_HEAD + "void main() {\n"
        "    o = texelFetch(src, ivec2(gl_FragCoord.xy), 0);\n"
        "    if (gl_FragCoord.x < 8.0) discard;\n    if (gl_FragCoord.y < 2.0) return;\n"
        "    o *= 3.0;\n}\n",
}


@pytest.mark.parametrize("name", sorted(PASSES))
def test_a_pass_rounding_in_its_draw_is_the_pass_alone_rounded_by_numpy(name):
    from harness import handon
    values = rounding_cases()
    v = np.zeros(-(-len(values) // 2048) * 2048, np.float32)
    v[:len(values)] = values
    alone = drawn(PASSES[name], v, "f4")
    fused = handon.in_draw(PASSES[name])
    if fused is None:  # drawn apart: the draw of its own's test above holds that
        assert name == "a comment opened on the version line"
        return
    got = drawn(fused, v, "f2")
    with np.errstate(over="ignore", invalid="ignore"):
        want = alone.astype(np.float16)
    nan = np.isnan(alone)
    assert np.isnan(got[nan]).all()
    assert np.array_equal(got[~nan].view(np.uint16), want[~nan].view(np.uint16))


def test_the_gl_chain_draws_the_rounding_apart_where_the_pass_s_rounding_draw_fails(
        monkeypatch):
    # a rounding text the driver refuses (no such one is known): the pass alone and
    # handon.ROUND, the same numbers
    from harness import glchain
    monkeypatch.setattr(glchain, "in_draw", lambda fragment: "#version 300 es\nbroken\n")
    monkeypatch.setenv("FORMA_NO_CACHE", "1")
    assert_same_chain(chain.canonical, chain.per_pass(chain.canonical), ["hue_rounding"])


def test_the_driver_reports_a_pass_s_error_at_its_own_line_in_the_rounding_draw():
    from harness import handon
    from harness.gl import ES_VERTEX, context
    bad = ("#version 300 es\nprecision highp float;\nout vec4 o;\nvoid main() {\n"
           "    o = vec4(1.0);\n    undeclared_name;\n}\n")
    for text in (bad, handon.in_draw(bad)):
        with pytest.raises(FormaError) as e:
            context().program(ES_VERTEX, text, "pass")
        assert "0:6(" in str(e.value), str(e.value)


def test_the_gl_chain_rounding_in_a_draw_of_its_own_is_the_per_pass_chain_bit_for_bit(
        monkeypatch):
    # where a pass's output is not found (handon.in_draw gives None), handon.ROUND draws
    # after it: the same numbers
    from harness import glchain
    monkeypatch.setattr(glchain, "in_draw", lambda fragment: None)
    monkeypatch.setenv("FORMA_NO_CACHE", "1")
    for path in (chain.canonical, chain.port(TARGETS["td"])):
        assert_same_chain(path, chain.per_pass(path), SOME_CHAINS)


# a port handing its input on (forma_pixel at the pixel asked), as a pass's own draw
# rounds it (wgpuchain.IN_DRAW)
WGSL_PASS_ON = """
@group(0) @binding(0) var src: texture_2d<SCALAR>;

@vertex
fn vs_main(@builtin(vertex_index) i: u32) -> @builtin(position) vec4<f32> {
    let p = vec2<f32>(f32((i << 1u) & 2u), f32(i & 2u));
    return vec4<f32>(p * 2.0 - 1.0, 0.0, 1.0);
}

fn forma_pixel(position: vec4<f32>) -> vec4<f32> {
    return bitcast<vec4<f32>>(BITS(textureLoad(src, vec2<i32>(position.xy), 0)));
}
"""


@pytest.mark.parametrize("way", ["a draw of its own", "in the pass's draw"])
def test_the_wgpu_chain_hands_on_float16_rounded_as_numpy_rounds_it(way):
    # wgpuchain's rounding, both ways, on the same values as the GL test above, read
    # from the adapter's own target format (float32, or its bits as uint), row order
    # flipped (by the draw of its own as it reads, by the pass's draw as it asks)
    from harness import webgpu, wgpuchain
    values = rounding_cases()
    w = 512
    v = np.zeros(-(-len(values) // (4 * w)) * 4 * w, np.float32)
    v[:len(values)] = values
    h = len(v) // (4 * w)
    ctx = webgpu.context()
    wgpu, dev = ctx.wgpu, ctx.device
    use = wgpu.TextureUsage
    src = dev.create_texture(size=(w, h, 1), format=ctx.format, usage=use.TEXTURE_BINDING | use.COPY_DST)
    dev.queue.write_texture({"texture": src}, v.tobytes(), {"bytes_per_row": w * 16, "rows_per_image": h},
                            (w, h, 1))
    dst = dev.create_texture(size=(w, h, 1), format=wgpu.TextureFormat.rgba16float,
                             usage=use.RENDER_ATTACHMENT | use.COPY_SRC)
    if way == "a draw of its own":
        pipeline = ctx.pipeline(wgpuchain.round_source(ctx.float_target), "round.wgsl",
                                wgpu.TextureFormat.rgba16float)
    else:
        scalar, bits = ("f32", "bitcast<vec4<u32>>") if ctx.float_target else ("u32", "")
        text = (WGSL_PASS_ON.replace("SCALAR", scalar).replace("BITS", bits)
                + wgpuchain.IN_DRAW.replace("HEIGHT", f"{float(h)!r}"))
        pipeline = ctx.pipeline(text, "pass_on.wgsl", wgpu.TextureFormat.rgba16float,
                                "forma_chain_hand_on")
    group = dev.create_bind_group(layout=pipeline.get_bind_group_layout(0),
                                  entries=[{"binding": 0, "resource": src.create_view()}])
    enc = dev.create_command_encoder()
    rp = enc.begin_render_pass(color_attachments=[{
        "view": dst.create_view(), "load_op": wgpu.LoadOp.clear, "store_op": wgpu.StoreOp.store,
        "clear_value": (0, 0, 0, 0)}])
    rp.set_pipeline(pipeline)
    rp.set_bind_group(0, group)
    rp.draw(3)
    rp.end()
    dev.queue.submit([enc.finish()])
    raw = dev.queue.read_texture({"texture": dst}, {"bytes_per_row": w * 8}, (w, h, 1))
    got = np.frombuffer(raw, np.uint16).reshape(h, w * 4)[::-1].reshape(-1)
    with np.errstate(over="ignore"):
        want = v.astype(np.float16)
    nan = np.isnan(v)
    assert np.isnan(got.view(np.float16)[nan]).all()
    assert np.array_equal(got[~nan], want.view(np.uint16)[~nan])


def test_the_wgpu_chain_rounding_in_a_draw_of_its_own_is_the_per_pass_chain_bit_for_bit(
        monkeypatch):
    # a pass taking derivatives rounds in a draw of its own (wgpuchain.rounds_in_draw): the
    # same numbers as the per-pass path
    from harness import wgpuchain
    monkeypatch.setattr(wgpuchain, "rounds_in_draw", lambda plate: False)
    monkeypatch.setenv("FORMA_NO_CACHE", "1")
    path = chain.port(TARGETS["wgsl"])
    assert_same_chain(path, chain.per_pass(path), SOME_CHAINS)


def test_a_wgsl_chain_taking_derivatives_is_the_per_pass_chain_bit_for_bit(tmp_path,
                                                                          monkeypatch):
    # trail's buffer, read by itself and by the image, with a dFdy in its colour (whose
    # sign the in-draw rounding's flipped rows would turn): drawn, then rounded apart
    import shutil
    from harness import wgpuchain
    for f in (EXPORTS / "plates").glob("trail*"):
        shutil.copy(f, tmp_path / f.name)
    plate = tmp_path / "trail_buffer_a.glsl"
    line = "    fragColor = vec4(max(last, vec3(d, d * 0.6, 0.2 * d)), 1.0);"
    assert line in plate.read_text()
    plate.write_text(plate.read_text().replace(line, line.replace(
        "1.0);", "1.0) + vec4(0.0, 0.0, 8.0 * dFdy(d), 0.0);")))
    monkeypatch.setenv("FORMA_NO_CACHE", "1")
    mp = load(tmp_path / "trail.passes.json")
    assert [wgpuchain.rounds_in_draw(p.plate) for p in mp.passes] == [False, True]
    path = chain.port(TARGETS["wgsl"])
    gpu = chain.at_times(mp, path, SMALL, mp.times)
    cpu = chain.at_times(mp, chain.per_pass(path), SMALL, mp.times)
    for t in mp.times:
        for p in mp.passes:
            assert np.array_equal(gpu[t][p.name], cpu[t][p.name], equal_nan=True), (t, p.name)


def test_a_wgsl_pass_taking_derivatives_rounds_in_a_draw_of_its_own(tmp_path, capsys):
    from harness import wgpuchain
    from transpile.plate import load_plate
    for src, rounds in (("o = vec4(fwidth(p.x), 0.0, 0.0, 1.0);", False),
                        ("o = vec4(p.x, 0.0, 0.0, 1.0);", True)):
        (tmp_path / "d.glsl").write_text("void mainImage(out vec4 o, in vec2 p) {\n    "
                                         + src + "\n}\n")
        assert main(["import", "shadertoy", str(tmp_path / "d.glsl"), "-o",
                     str(tmp_path / "plate.glsl"), "--plate", "1103", "--force"]) == 0
        assert wgpuchain.rounds_in_draw(load_plate(tmp_path / "plate.glsl")) is rounds, src


def test_the_blink_chain_hands_on_float16_rounded_as_numpy_rounds_it(tmp_path):
    # runner.cpp's half(), which the Blink chain hands each pass on through, on the same
    # values as handon's test above
    from harness import blink
    from transpile.backends import blink as blink_port
    plate = load(EXPORTS / "plates" / "trail.passes.json").passes[0].plate
    port = blink_port.port(plate)
    binary = blink.compile_kernel(port.text, port.interface.entry, "trail.blink")
    v = rounding_cases()
    v.tofile(tmp_path / "in.raw")
    subprocess.run([str(binary), "--half", str(tmp_path / "in.raw"), str(tmp_path / "out.raw")],
                   check=True)
    got = np.fromfile(tmp_path / "out.raw", np.float32)
    with np.errstate(over="ignore"):
        want = v.astype(np.float16).astype(np.float32)
    # every bit, a NaN's payload too: a later pass may read it (floatBitsToUint), and the
    # per-pass chain it must equal rounds through numpy
    assert np.isnan(v).sum() > 100  # the random bits hold NaNs of many payloads
    assert np.array_equal(got.view(np.uint32), want.view(np.uint32))


def twice_manifest(folder):
    """trail's chain with a buffer b drawn by buffer a's plate too, read by the image."""
    import shutil
    for name in ("trail_buffer_a.glsl", "trail_image.glsl"):
        shutil.copy(EXPORTS / "plates" / name, folder / name)
    doc = {"FORMA_PASSES": 1, "TITLE": "one plate twice", "FPS": 60, "OUTPUT": "image",
           "COMMON": True, "CREDIT": "FORMA test", "LICENCE": "CC0-1.0", "TIMES": [0.0, 0.1],
           "PASSES": [
               {"NAME": "buffer_a", "PLATE": "trail_buffer_a.glsl", "HOST": "Buffer A",
                "CHANNELS": [{"INPUT": "iChannel0", "PASS": "buffer_a", "FRAME": "previous"}]},
               {"NAME": "buffer_b", "PLATE": "trail_buffer_a.glsl", "HOST": "Buffer B",
                "CHANNELS": [{"INPUT": "iChannel0", "PASS": "buffer_a", "FRAME": "previous"}]},
               {"NAME": "image", "PLATE": "trail_image.glsl", "HOST": "Image",
                "CHANNELS": [{"INPUT": "iChannel0", "PASS": "buffer_b", "FRAME": "this"}]}]}
    (folder / "forma.toml").write_text("")
    (folder / "twice.passes.json").write_text(json.dumps(doc))
    return folder / "twice.passes.json"


def test_a_blink_chain_drawing_one_plate_in_two_passes_links_its_kernel_once(tmp_path,
                                                                           monkeypatch):
    # one object, its table listed for each pass: the per-pass chain's picture
    from harness import blink
    monkeypatch.setenv("FORMA_NO_CACHE", "1")
    draw = chain.port(TARGETS["blink"])
    mp = load(twice_manifest(tmp_path))
    one = chain.at_times(mp, draw, SMALL, mp.times)
    alone = chain.at_times(mp, chain.per_pass(draw), SMALL, mp.times)
    for t in mp.times:
        for p in mp.passes:
            assert np.array_equal(one[t][p.name], alone[t][p.name], equal_nan=True), (t, p.name)
    with pytest.raises(RuntimeError, match="two kernels named Forma_x"):  # cannot link
        blink.compile_chain([("kernel Forma_x {};", "Forma_x", "a.blink"),
                             ("kernel Forma_x { };", "Forma_x", "b.blink")])


UNREAD = ('uniform sampler2D iChannel1;  // {"LABEL": "unread", "WRAP": "clamp"}\n'
          'vec3 unread() { return texture(iChannel1, vec2(0.5)).rgb; }\n')


def test_a_channel_only_unreached_code_reads_is_no_input_on_either_blink_path(tmp_path,
                                                                            monkeypatch):
    """The image pass given a second channel (Buffer A's last frame) that only a
    function nobody calls reads: its kernel has one input, and the chain and the
    per-pass path give it that one, drawing the same picture."""
    monkeypatch.setenv("FORMA_NO_CACHE", "1")
    manifest = twice_manifest(tmp_path)
    image = (tmp_path / "trail_image.glsl").read_text(encoding="utf-8")
    (tmp_path / "trail_image.glsl").write_text(image.replace("void mainImage(", UNREAD + "void mainImage(", 1),
                                               encoding="utf-8")
    doc = json.loads(manifest.read_text())
    doc["PASSES"][2]["CHANNELS"].append({"INPUT": "iChannel1", "PASS": "buffer_a", "FRAME": "previous"})
    manifest.write_text(json.dumps(doc))
    mp = load(manifest)
    draw = chain.port(TARGETS["blink"])
    one = chain.at_times(mp, draw, SMALL, mp.times)
    alone = chain.at_times(mp, chain.per_pass(draw), SMALL, mp.times)
    for t in mp.times:
        assert np.array_equal(one[t]["image"], alone[t]["image"], equal_nan=True), t


def test_the_nuke_chain_wires_a_node_input_by_the_kernels_inputs_not_the_channels(tmp_path):
    """blur's image pass given a channel before its own that only unreached code reads:
    the node has one input (what the kernel reads), so Buffer A is wired to input 0."""
    import shutil
    from transpile.backends.blink import chain as nuke_chain
    for name in ("blur_buffer_a.glsl", "blur_image.glsl", "blur.passes.json"):
        shutil.copy(EXPORTS / "plates" / name, tmp_path / name)
    (tmp_path / "forma.toml").write_text("")
    image = (tmp_path / "blur_image.glsl").read_text(encoding="utf-8")
    unread = ('uniform sampler2D iChannelZ;  // {"LABEL": "unread", "WRAP": "clamp"}\n'
              'vec3 unread() { return texture(iChannelZ, vec2(0.5)).rgb; }\n')
    at = image.index("uniform sampler2D iChannel0;")
    (tmp_path / "blur_image.glsl").write_text(image[:at] + unread + image[at:], encoding="utf-8")
    doc = json.loads((tmp_path / "blur.passes.json").read_text())
    doc["PASSES"][1]["CHANNELS"].insert(0, {"INPUT": "iChannelZ", "PASS": "buffer_a", "FRAME": "this"})
    (tmp_path / "blur.passes.json").write_text(json.dumps(doc))
    script = nuke_chain.emit(load(tmp_path / "blur.passes.json"))
    assert "    ('image', 0, 'buffer_a')," in script and "('image', 1," not in script


def test_the_blink_chain_says_what_its_process_says_on_a_bad_line(tmp_path):
    # a line the runner does not read fails in one line, its own words in it
    from harness import blink, blinkchain
    from transpile.backends import blink as blink_port
    mp = load(EXPORTS / "plates" / "trail.passes.json")
    ports = [blink_port.port(p.plate) for p in mp.passes]
    binary = blink.compile_chain([(po.text, po.interface.entry, f"{p.plate.name}.blink")
                                  for p, po in zip(mp.passes, ports)])
    c = blinkchain.Chain(binary, SMALL, [], [])
    try:
        with pytest.raises(FormaError, match="not a chain line: nonsense"):
            c.ask(["nonsense"])
        with pytest.raises(FormaError, match="the binary holds 2 passes"):
            for _ in range(3):
                c.ask(["pass", "1", "0", "-"])
    finally:
        c.release()


def test_a_pass_shader_differs_between_frames_in_its_clock_only():
    # the GPU chain makes a pass's Shader once a run and sets only its clock each frame
    mp = load(EXPORTS / "plates" / "cellular_fractal.passes.json")
    for p in mp.passes:
        for make in (chain.canonical.shader, chain.port(TARGETS["td"]).shader):
            a, b = make(p.plate, SMALL, 0.0), make(p.plate, SMALL, 0.25)
            assert (a.vertex, a.fragment, a.samplers) == (b.vertex, b.fragment, b.samplers)
            assert {k: v for k, v in a.uniforms.items() if k != a.clock} == \
                {k: v for k, v in b.uniforms.items() if k != b.clock}
            assert (a.uniforms[a.clock], b.uniforms[b.clock]) == (0.0, 0.25)


def test_one_run_steps_to_the_last_time_and_draws_an_unread_pass_at_the_compared_frames(
        tmp_path, capsys):
    mp = imported(tmp_path, capsys, "trail")
    drawn = []

    def counting(plate, size, t, inputs):
        drawn.append((plate.name, round(t * mp.fps)))
        return chain.canonical(plate, size, t, inputs)
    got = chain.at_times(mp, counting, SMALL, [0.25, 0.0, 0.25])
    assert [f for n, f in drawn if n == "trail_buffer_a"] == list(range(16))
    assert [f for n, f in drawn if n == "trail_image"] == [0, 15]
    assert set(got) == {0.0, 0.25}
    assert not agree(mp, got[0.25], chain.run(mp, chain.canonical, SMALL, 0.25))


def test_the_chains_sensitivity_map_judges_a_hashed_buffer_on_its_stable_pixels():
    """hash_chain's Buffer A is a strip of sine hashes: Blink's sinf moves it, which fails
    the whole image; the nudged chains mark the strip in both passes (the Image pass reads
    it), and there every difference lies, so the rows pass; a port wrong by 3 levels on
    the ramp, the stable part, still fails."""
    mp = load(EXPORTS / "plates" / "hash_chain.passes.json")
    size = (96, 64)
    rows = chain.check(mp.path, [TARGETS["blink"]], size=size)
    assert rows and all(r["verdict"] == "ok" for r in rows), [r["note"] for r in rows]
    assert all("unstable in float32" in r["note"] for r in rows)
    ref = chain.at_times(mp, chain.canonical, size, mp.times)
    got = chain.at_times(mp, chain.port(TARGETS["blink"]), size, mp.times)
    t = mp.times[0]
    assert images.compare(ref[t]["image"], got[t]["image"]).failures(images.THRESHOLDS)
    maps = chain.chain_map(mp, ref, size)
    for p in mp.passes:
        m = maps[t][p.name].unstable
        strip = int(0.3 * size[0])
        assert m[:, :strip - 1].mean() > 0.5 and not m[:, strip + 1:].any(), p.name
    wrong = got[t]["image"].copy()
    wrong[:, size[0] // 2:, 0] += 3.0 / 255.0
    row = chain._row(mp, mp.passes[-1], "blink", t, ref[t]["image"], wrong,
                     thresholds(mp.passes[-1].plate), maps[t]["image"])
    assert row["verdict"] == "FAIL" and "on the stable pixels" in row["note"], row["note"]


def test_an_older_export_s_buf_a_is_buffer_a_by_its_output_id(tmp_path, capsys):
    """Older Shadertoy exports name a buffer pass "Buf A": its output's id, which
    Shadertoy fixes a buffer, says which it is, and it imports as Buffer A does."""
    doc = json.loads((EXPORTS / "blur.json").read_text(encoding="utf-8"))
    renamed = 0
    for p in doc["Shader"]["renderpass"]:
        if p.get("name", "").startswith("Buffer "):
            p["name"] = "Buf " + p["name"][len("Buffer "):]
            p["outputs"] = [{"id": "4dXGR8", "channel": 0}]
            renamed += 1
    assert renamed == 1
    src = tmp_path / "old.json"
    src.write_text(json.dumps(doc), encoding="utf-8")
    out = tmp_path / "old.passes.json"
    assert main(["import", "shadertoy", str(src), "-o", str(out), "--licence", "CC0",
                 "--author", "x", "--source", "y"]) == 0, capsys.readouterr().err
    assert [p["NAME"] for p in load(out).doc["PASSES"]] == ["buffer_a", "image"]


def test_a_failing_chain_row_leaves_its_pass_s_images(tmp_path, monkeypatch):
    """As a plate's failing row does: the pass's canonical, port and diff images (and its
    map) under the check's out folder, the row saying where."""
    mp = load(EXPORTS / "plates" / "blur.passes.json")
    wrong = chain.RenderPath("td", lambda plate, size, t, inputs: np.clip(
        chain.canonical(plate, size, t, inputs) + 0.25, 0.0, 1.0))
    monkeypatch.setattr(chain, "port", lambda target: wrong)
    rows = chain.check(mp.path, [TARGETS["td"]], size=SMALL, out_dir=tmp_path)
    failed = [r for r in rows if r["verdict"] == "FAIL"]
    assert failed and len(failed) == len(rows)
    for r in failed:
        d = tmp_path / mp.name / r["pass"] / "td" / f"t-{r['t']:g}"
        assert r["note"].endswith(f" — images in {d}"), r["note"]
        assert {p.name for p in d.iterdir()} == {"canonical.exr", "canonical.png", "port.exr",
                                                 "port.png", "diff.png", "map.png"}
