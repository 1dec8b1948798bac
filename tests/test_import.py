"""forma import shadertoy: a Shadertoy shader becomes a plate through the front end."""
from __future__ import annotations

import json

import numpy as np
import pytest

from conftest import ROOT
from forma.cli import main
from harness import render
from transpile import ast as A
from transpile.plate import load_plate

WAVES = """// colour waves, after Shadertoy's new-shader template
#define PI 3.14159265
float ramp(float x) { return fract(x); }   // the kit has a ramp of its own
void mainImage( out vec4 fragColor, in vec2 fragCoord )
{
    vec2 uv = fragCoord/iResolution.xy;
    vec3 col = 0.5 + 0.5*cos(iTime+uv.xyx+vec3(0,2,4));
    col *= 0.75 + 0.25 * ramp(uv.x * 4.0 + iMouse.x / iResolution.x + float(iFrame) * 0.0);
    fragColor = vec4(col,1.0);
}
"""


def run(argv, capsys):
    status = main(argv)
    out = capsys.readouterr()
    return status, out.out, out.err


def test_an_image_shader_becomes_a_plate_every_path_draws(tmp_path, capsys):
    src = tmp_path / "waves.glsl"
    src.write_text(WAVES, encoding="utf-8")
    out = tmp_path / "plates" / "waves.glsl"
    status, _, err = run(["import", "shadertoy", str(src), "-o", str(out), "--author", "A. Person",
                          "--licence", "MIT", "--source", "https://example.org/waves"], capsys)
    assert status == 0, err
    text = out.read_text(encoding="utf-8")
    plate = load_plate(out)
    assert plate.header["CREDIT"] == "A. Person" and plate.header["LICENCE"] == "MIT"
    assert [p.name for p in plate.params] == ["p_mouse_x", "p_mouse_y"]
    # on the tree: the kit's own names, a comment where each changed, the clash renamed
    assert "fragCoord / u_res;" in text and "cos(u_t + uv.xyx" in text and "p_mouse_x / u_res.x" in text
    assert "iTime" not in text.split("*/", 1)[1].replace("iTime is u_t", "")
    assert "// forma import: ramp is ramp_ here" in text and "float ramp_(float x)" in text
    assert "int(floor(u_t * 60.0))" in text
    assert "// the kit has a ramp of its own" in text  # the shader's comments kept
    # the page's uv and Shadertoy's fragCoord: the same picture as the original's maths
    img, _ = render.render_canonical(plate, plate.defaults(), (64, 48), t=1.5)
    h, w = 48, 64
    y, x = np.mgrid[0:h, 0:w]
    u, v = (x + 0.5) / w, (h - 1 - y + 0.5) / h   # fragCoord / iResolution, rows top first
    want = 0.5 + 0.5 * np.cos(1.5 + np.stack([u, v, u], -1) + np.array([0, 2, 4]))
    want *= (0.75 + 0.25 * np.mod(u * 4.0, 1.0))[..., None]
    assert np.abs(img[..., :3] - want).max() < 1e-3
    assert status == 0 and main(["port", str(out), "--out", str(tmp_path / "ports")]) == 0


FRAGCOORD = """float grain(vec2 p) { return fract(sin(dot(p, vec2(12.9898, 78.233))) * 43758.5); }
float shade() { return grain(floor(gl_FragCoord.xy / 4.0)) * 0.5 + gl_FragCoord.w * 0.25; }
void mainImage(out vec4 fragColor, in vec2 fragCoord)
{
    vec2 uv = gl_FragCoord.xy / iResolution.xy;
    fragColor = vec4(uv, shade(), 1.0);
}
"""


def test_gl_fragcoord_outside_the_entry_is_a_parameter_every_port_carries(tmp_path, capsys):
    """A pixelwise kernel and a WGSL helper have no gl_FragCoord: each function that reads
    it (or calls one that does) takes it as a parameter, which the entry gives as
    Shadertoy has it; the picture is the maths' (uv, and w = 1), on every target."""
    from harness import images
    from harness.targets import TARGETS
    src = tmp_path / "grain.glsl"
    src.write_text(FRAGCOORD, encoding="utf-8")
    out = tmp_path / "plates" / "grain.glsl"
    status, _, err = run(["import", "shadertoy", str(src), "-o", str(out)], capsys)
    assert status == 0, err
    text = out.read_text(encoding="utf-8")
    shader = text.split("*/", 1)[1].split("// @kit main")[0]  # the kit's main() has its own
    assert "gl_FragCoord." not in shader
    assert "float shade(vec4 st_FragCoord) {" in text and "grain(floor(st_FragCoord.xy / 4.0))" in text
    assert "in vec2 fragCoord, vec4 st_FragCoord) {" in text and "shade(st_FragCoord)" in text
    assert "mainImage(colour, fragCoord, vec4(fragCoord, 0.0, 1.0));" in text
    plate = load_plate(out)
    canon, _ = render.render_canonical(plate, plate.defaults(), (64, 48))
    y, x = np.mgrid[0:48, 0:64]
    assert np.abs(canon[..., 0] - (x + 0.5) / 64).max() < 1e-6
    assert np.abs(canon[..., 1] - (48 - 1 - y + 0.5) / 48).max() < 1e-6
    assert canon[..., 2].min() >= 0.25  # w is 1
    for t in ("td", "blink", "wgsl"):
        port = TARGETS[t].emit(plate)
        TARGETS[t].validate(port, f"grain.{t}", plate)
        img = TARGETS[t].render(plate, plate.defaults(), (64, 48), 0.0)[0]
        assert images.compare(canon, img).ch1 < 0.5, t
    # two overloads, the one that reads the pixel first: each told apart (the review's)
    src.write_text("float h(vec2 p) { return p.x + gl_FragCoord.x; }\nfloat h(float x) { return x; }\n"
                   "void mainImage(out vec4 o, in vec2 u) { o = vec4(h(u) * 0.0 + h(0.5)); }\n",
                   encoding="utf-8")
    status, _, err = run(["import", "shadertoy", str(src), "-o", str(out), "--force"], capsys)
    assert status == 0, err
    text = out.read_text(encoding="utf-8")
    assert "float h(vec2 p, vec4 st_FragCoord)" in text and "float h(float x) {" in text
    assert "h(u, st_FragCoord) * 0.0 + h(0.5)" in text


def test_a_file_scope_initialiser_that_is_no_constant_runs_first_in_mainimage(tmp_path, capsys):
    """WebGL's compilers take `float s = sin(iTime);` at file scope, GLSL ES 3.00 does not
    (glslang refuses it): declared without it, assigned first thing in mainImage, in
    order, which is when the host runs it; the picture is the same."""
    src = tmp_path / "spin.glsl"
    src.write_text("const float K = 2.0;\nfloat s = sin(iTime) * K;\nvec2 r = vec2(s, cos(iTime));\n"
                   "void mainImage(out vec4 o, in vec2 u) { o = vec4(u / iResolution.xy * r.y, s, 1.0); }\n",
                   encoding="utf-8")
    out = tmp_path / "plates" / "spin.glsl"
    status, _, err = run(["import", "shadertoy", str(src), "-o", str(out)], capsys)
    assert status == 0, err
    text = out.read_text(encoding="utf-8")
    assert "const float K = 2.0;" in text and "\nfloat s;\n" in text and "\nvec2 r;\n" in text
    body = text.split("void mainImage(out vec4 o, in vec2 u) {")[1]
    assert body.index("s = sin(u_t) * K;") < body.index("r = vec2(s, cos(u_t));") < body.index("o = ")
    plate = load_plate(out)
    img, _ = render.render_canonical(plate, plate.defaults(), (32, 16), t=0.5)
    assert abs(img[0, 0, 2] - np.sin(0.5) * 2.0) < 1e-6
    # a parameter named as a global the moved initialiser reads takes another name; one
    # declared after mainImage is refused at its line (the review's)
    src.write_text("vec2 U = vec2(3.0, 4.0);\nfloat k = length(U) + iTime * 0.0;\n"
                   "void mainImage(out vec4 O, in vec2 U) { O = vec4(vec3(k / 10.0), 1.0); }\n",
                   encoding="utf-8")
    status, _, err = run(["import", "shadertoy", str(src), "-o", str(out), "--force"], capsys)
    assert status == 0, err
    assert "in vec2 U_) {" in out.read_text(encoding="utf-8")
    img, _ = render.render_canonical(load_plate(out), {}, (32, 16))
    assert np.allclose(img[..., 0], 0.5)
    src.write_text("float f();\nvoid mainImage(out vec4 O, in vec2 u) { O = vec4(f()); }\n"
                   "float s = sin(iTime);\nfloat f() { return s; }\n", encoding="utf-8")
    status, _, err = run(["import", "shadertoy", str(src), "-o", str(out), "--force"], capsys)
    assert status != 0 and "spin.glsl:3:7: error: 's' is initialised at file scope" in err


def test_notes_say_what_is_missing_at_its_header_line(tmp_path, capsys):
    src = tmp_path / "plain.glsl"
    src.write_text("void mainImage(out vec4 c, in vec2 p){ c = vec4(p / iResolution.xy, 0.0, 1.0); }\n")
    out = tmp_path / "plain_out.glsl"
    status, _, err = run(["import", "shadertoy", str(src), "-o", str(out)], capsys)
    assert status == 0
    lines = out.read_text(encoding="utf-8").split("\n")
    notes = err.strip().splitlines()
    assert len(notes) == 3
    for note, key in zip(notes, ("CREDIT", "LICENCE", "SOURCE")):
        where, _, message = note.partition(": note: ")
        line = int(where.split(":")[1])
        assert f'"{key}"' in lines[line - 1] and message


def test_the_export_json_gives_title_author_and_address(tmp_path, capsys):
    doc = {"Shader": {"info": {"id": "Xs3Bz8", "name": "Tiny */ gradient", "username": "someone",
                               "description": "a gradient\nsecond line"},
                      "renderpass": [{"type": "image", "name": "Image", "inputs": [],
                                      "code": "void mainImage(out vec4 o, in vec2 p)"
                                              "{ o = vec4(p.x / iResolution.x); }"}]}}
    src = tmp_path / "tiny.json"
    src.write_text(json.dumps(doc), encoding="utf-8")
    out = tmp_path / "tiny.glsl"
    status, _, err = run(["import", "shadertoy", str(src), "-o", str(out), "--licence", "CC0-1.0"],
                         capsys)
    assert status == 0, err
    h = load_plate(out).header
    assert h["TITLE"] == "Tiny */ gradient" and h["CREDIT"] == "someone"
    assert h["SOURCE"] == "https://www.shadertoy.com/view/Xs3Bz8" and h["FORMULA"] == ["a gradient"]


@pytest.mark.parametrize("passes, message, at", [
    ([{"type": "buffer", "name": "Buffer A", "code": "void mainImage(out vec4 o, in vec2 p)"
       "{ o = vec4(1.0); }"}, {"type": "sound", "name": "Sound"}],
     "its pass Sound is a sound pass (Shadertoy's audio output: a plate draws a picture), which "
     "is not carried: forma carries a Common tab, Buffer A-D and Image", '{"type": "sound"'),
    # a sound pass beside the image alone: the same reason, not "multipass is not carried"
    ([{"type": "sound", "name": "Sound", "code": "vec2 mainSound(int s, float t) { return "
       "vec2(0.0); }"}], "its pass Sound is a sound pass", '{"type": "sound"'),
    ([{"type": "common", "name": "Common", "code": ""}, {"type": "common", "name": "Common",
                                                         "code": ""}],
     "the export has Common twice", '{"type": "common", "name": "Common", "code": ""}]'),
    ([], "the export's renderpass list is empty: it has no Image pass to import", '"renderpass"'),
])
def test_what_multipass_cannot_carry_is_refused_in_one_line_naming_the_pass(tmp_path, capsys, passes,
                                                                            message, at):
    image = [{"type": "image", "name": "Image", "inputs": [], "code": "void mainImage(out vec4 o, in vec2 p){ o = vec4(1.0); }"}]
    doc = {"Shader": {"info": {}, "renderpass": (image if passes else []) + passes}}
    src = tmp_path / "multi.json"
    src.write_text(json.dumps(doc), encoding="utf-8")
    buffers = any(p["type"] == "buffer" for p in passes)
    out = tmp_path / ("m.passes.json" if buffers else "m.glsl")  # a multipass plate's manifest
    status, _, err = run(["import", "shadertoy", str(src), "-o", str(out)], capsys)
    col = src.read_text(encoding="utf-8").index(at) + 1  # json.dumps writes one line
    assert status == 2 and len(err.splitlines()) == 1, err
    assert err.startswith(f"{src}:1:{col}: error: {message}"), err
    assert list(tmp_path.iterdir()) == [src]


def test_an_image_channel_becomes_an_image_input_every_path_reads(tmp_path, capsys):
    from harness import inputs
    from harness.targets import TARGETS
    src = tmp_path / "chan.glsl"
    src.write_text("void mainImage(out vec4 o, in vec2 p)\n{\n"
                   "    vec2 uv = p / iChannelResolution[1].xy;\n"
                   "    o = texture(iChannel1, uv) * 0.5 + texture(iChannel0, p / iResolution.xy);\n}\n")
    out = tmp_path / "chan_out.glsl"
    status, _, err = run(["import", "shadertoy", str(src), "-o", str(out)], capsys)
    assert status == 0, err
    text = out.read_text(encoding="utf-8")
    plate = load_plate(out)
    assert [im.name for im in plate.images] == ["iChannel0", "iChannel1"]
    assert "precision highp sampler2D;" in text
    assert "p / vec3(vec2(textureSize(iChannel1, 0)), 1.0).xy" in text
    given = inputs.for_plate(plate, {0: inputs.noise((32, 20)), 1: inputs.checker((16, 16))})
    ref = render.render_canonical(plate, plate.defaults(), (48, 32), inputs=given)[0]
    for t in ("td", "blink", "wgsl"):
        got = TARGETS[t].render(plate, plate.defaults(), (48, 32), inputs=given)[0]
        assert np.abs(got - ref).max() < 2e-3, t


@pytest.mark.parametrize("code, message", [
    ("void mainImage(out vec4 o, in vec2 p){\n  o = vec4(iChannelTime[0]); }",
     "2:12: error: iChannelTime (a channel's playback time: a plate's images are stills) is not carried"),
    ("void mainImage(out vec4 o, in vec2 p){\n  int k = 1; o = vec4(iChannelResolution[k], 1.0); }",
     "2:23: error: iChannelResolution[i] with an index that is not a literal 0..3"),
])
def test_what_a_channel_cannot_be_is_refused_at_its_line(tmp_path, capsys, code, message):
    src = tmp_path / "chan.glsl"
    src.write_text(code + "\n")
    status, _, err = run(["import", "shadertoy", str(src), "-o", str(tmp_path / "c.glsl")], capsys)
    assert status == 2 and message in err.splitlines()[0], err
    assert not (tmp_path / "c.glsl").exists()


def test_a_buffer_or_cubemap_channel_in_the_export_is_refused(tmp_path, capsys):
    doc = {"Shader": {"info": {}, "renderpass": [{"type": "image", "name": "Image", "code":
           "void mainImage(out vec4 o, in vec2 p){ o = vec4(1.0); }",
           "inputs": [{"channel": 0, "ctype": "texture"}, {"channel": 1, "ctype": "cubemap"}]}]}}
    src = tmp_path / "cube.json"
    src.write_text(json.dumps(doc), encoding="utf-8")
    status, _, err = run(["import", "shadertoy", str(src), "-o", str(tmp_path / "c.glsl")], capsys)
    assert status == 2 and "Image reads iChannel1, a cube map (cubemap): forma carries buffers " \
        "and image (texture) inputs only" in err, err


@pytest.mark.parametrize("code, message", [
    ("void mainImage(out vec4 o, in vec2 p)\n{\n    vec3 d = normalize(vec3(p, 1.0));\n"
     "    o = textureLod(iChannel2, d, 0.0);\n}\n",
     ":4:9: error: textureLod(iChannel2, vec3) reads a cube map, and cube maps are not carried"),
    ("vec3 sky(samplerCube s, vec3 d) { return texture(s, d).rgb; }\n"
     "void mainImage(out vec4 o, in vec2 p) { o = vec4(sky(iChannel0, vec3(p, 1.0)), 1.0); }\n",
     ":1:10: error: samplerCube is a cube map, and cube maps are not carried: a plate's image "
     "inputs are 2D images"),
])
def test_a_cube_map_in_the_code_alone_is_refused_by_name(tmp_path, capsys, code, message):
    """Pasted code has no export to say a channel is a cube map: its reads say so."""
    src = tmp_path / "cube.glsl"
    src.write_text(code, encoding="utf-8")
    status, _, err = run(["import", "shadertoy", str(src), "-o", str(tmp_path / "c.glsl")], capsys)
    assert status == 2 and err.startswith(f"{src}{message}"), err
    assert list(tmp_path.iterdir()) == [src]


@pytest.mark.parametrize("code, message", [
    ("void main(){ }", "no mainImage(out vec4, in vec2)"),
    ("void mainImage(out vec4 o, in vec2 p){ o = vec4(p, 0.0); ", "error:"),
    ("void mainImage(out vec4 o, in vec2 p){ o = vec4(nope); }", "nope"),
])
def test_a_shader_that_is_not_one_is_one_located_line(tmp_path, capsys, code, message):
    src = tmp_path / "bad.glsl"
    src.write_text(code + "\n")
    status, _, err = run(["import", "shadertoy", str(src), "-o", str(tmp_path / "b.glsl")], capsys)
    assert status == 2 and message in err.splitlines()[0] and err.startswith(str(src))
    assert not (tmp_path / "b.glsl").exists()


def test_an_existing_plate_is_not_replaced_without_force(tmp_path, capsys):
    src = tmp_path / "w.glsl"
    src.write_text(WAVES)
    out = tmp_path / "w_out.glsl"
    out.write_text("mine\n")
    status, _, err = run(["import", "shadertoy", str(src), "-o", str(out)], capsys)
    assert status == 2 and "exists" in err and out.read_text() == "mine\n"
    assert run(["import", "shadertoy", str(src), "-o", str(out), "--force"], capsys)[0] == 0


def test_hostile_credit_reads_back_exactly(tmp_path, capsys):
    src = tmp_path / "w.glsl"
    src.write_text(WAVES)
    out = tmp_path / "h.glsl"
    nasty = 'x */ #error "no"\u2028 \u202e [exec rm]\\'
    assert run(["import", "shadertoy", str(src), "-o", str(out), "--author", nasty, "--title",
                nasty, "--licence", nasty], capsys)[0] == 0
    h = load_plate(out).header
    assert h["CREDIT"] == h["TITLE"] == h["LICENCE"] == nasty
    assert main(["port", str(out), "--out", str(tmp_path / "ports")]) == 0


def test_importing_twice_gives_the_same_bytes(tmp_path, capsys):
    src = tmp_path / "w.glsl"
    src.write_text(WAVES)
    a, b = tmp_path / "a" / "w.glsl", tmp_path / "b" / "w.glsl"
    for out in (a, b):
        assert run(["import", "shadertoy", str(src), "-o", str(out), "--plate", "777"], capsys)[0] == 0
    assert a.read_bytes() == b.read_bytes()
    assert (ROOT / "shaders").is_dir()


# ---- ISF -------------------------------------------------------------------------------

ISF = """/*{
    "DESCRIPTION": "a test: a ring on an image",
    "CREDIT": "by a tester",
    "ISFVSN": "2.0",
    "INPUTS": [
        {"NAME": "inputImage", "TYPE": "image"},
        {"NAME": "level", "TYPE": "float", "DEFAULT": 0.5, "MIN": 0.0, "MAX": 1.0, "LABEL": "Level"},
        {"NAME": "tint", "TYPE": "color", "DEFAULT": [1.0, 0.5, 0.25, 1.0]},
        {"NAME": "centre", "TYPE": "point2D", "DEFAULT": [0.5, 0.5]},
        {"NAME": "invert", "TYPE": "bool", "DEFAULT": true},
        {"NAME": "mode", "TYPE": "long", "VALUES": [0, 1, 2], "LABELS": ["a", "b", "c"], "DEFAULT": 1}
    ]
}*/
float ring(vec2 p) { return smoothstep(0.2, 0.21, length(p - isf_FragNormCoord * 0.0)); }
float edge() { return ring(isf_FragNormCoord - centre); }

void main() {
    vec4 src = IMG_NORM_PIXEL(inputImage, isf_FragNormCoord);
    vec4 px = IMG_PIXEL(inputImage, gl_FragCoord.xy);
    vec4 c = mix(src, tint, edge() * level) + px * 0.1 + vec4(IMG_SIZE(inputImage).x / RENDERSIZE.x * 0.01);
    if (invert) c.rgb = 1.0 - c.rgb;
    if (mode == 2) { gl_FragColor = vec4(0.0, sin(TIME), 0.0, 1.0); return; }
    gl_FragColor = c;
}
"""


def test_an_isf_shader_becomes_a_plate_every_path_draws(tmp_path, capsys):
    from harness import inputs
    from harness.targets import TARGETS
    src = tmp_path / "ring.fs"
    src.write_text(ISF, encoding="utf-8")
    out = tmp_path / "ring.glsl"
    status, _, err = run(["import", "isf", str(src), "-o", str(out), "--licence", "MIT"], capsys)
    assert status == 0, err
    plate = load_plate(out)
    text = out.read_text(encoding="utf-8")
    assert plate.header["CREDIT"] == "by a tester" and plate.header["FORMULA"] == ["a test: a ring on an image"]
    params = {p.name: p for p in plate.params}
    assert list(params) == ["level", "tint_r", "tint_g", "tint_b", "tint_a", "centre_x", "centre_y",
                            "invert", "mode"]
    assert params["level"].label == "Level" and (params["level"].min, params["level"].max) == (0.0, 1.0)
    assert params["invert"].type.name == "int" and params["invert"].default == 1
    assert (params["mode"].min, params["mode"].max, params["mode"].default) == (0, 2, 1)
    assert params["mode"].label == "mode: 0 a, 1 b, 2 c"  # its LABELS, what each value means
    assert [im.name for im in plate.images] == ["inputImage"]
    # the pixel reaches the helpers that read it as parameters; the outputs, a return
    assert "float edge(vec2 isf_FragNormCoord) {" in text and "edge(isf_FragNormCoord)" in text
    assert "vec4 isf_main(vec2 isf_FragNormCoord, vec4 isf_FragCoord) {" in text
    assert "return isf_FragColor; }" in text and "if (invert != 0)" in text
    assert "texture(inputImage, isf_FragCoord.xy / vec2(textureSize(inputImage, 0)))" in text
    for values in (plate.defaults(), dict(plate.defaults(), mode=2, invert=0)):
        given = inputs.for_plate(plate, {0: inputs.noise((40, 30))})
        ref = render.render_canonical(plate, values, (48, 32), t=0.7, inputs=given)[0]
        for t in ("td", "blink", "wgsl"):
            got = TARGETS[t].render(plate, values, (48, 32), 0.7, inputs=given)[0]
            assert np.abs(got - ref).max() < 2e-3, (t, values)
    assert abs(ref[0, 0, 1] - np.sin(0.7)) < 1e-5  # mode 2: the green of sin(TIME)


@pytest.mark.parametrize("header, body, message", [
    ('"PASSES": [{"TARGET": "buf"}, {}]', "", "a multipass export imports as a manifest: give "
     "-o NAME.passes.json"),
    ('"IMPORTED": {"a": {"PATH": "a.png"}}', "", "IMPORTs images from files"),
    ('"INPUTS": [{"NAME": "go", "TYPE": "event"}]', "", "INPUT 'go' is an event input"),
    ("", "vec4 f() { gl_FragColor = vec4(1.0); return vec4(0.0); }",
     "gl_FragColor written outside main() is not carried"),
])
def test_what_isf_cannot_carry_is_one_line(tmp_path, capsys, header, body, message):
    src = tmp_path / "bad.fs"
    src.write_text("/*{" + header + "}*/\n" + body + "\nvoid main() { gl_FragColor = vec4(1.0); }\n")
    status, _, err = run(["import", "isf", str(src), "-o", str(tmp_path / "b.glsl")], capsys)
    assert status == 2 and message in err.splitlines()[0], err
    assert not (tmp_path / "b.glsl").exists()


def test_an_isf_file_without_its_header_or_main_is_refused(tmp_path, capsys):
    for text, message in (("void main() {}\n", "no /*{ ... }*/ JSON header"),
                          ("/*{}*/\nvoid f() {}\n", "no main()"),
                          ('/*{"INPUTS": [}*/\nvoid main() {}\n', "malformed JSON")):
        src = tmp_path / "x.fs"
        src.write_text(text)
        status, _, err = run(["import", "isf", str(src), "-o", str(tmp_path / "x.glsl")], capsys)
        assert status == 2 and message in err, err


def test_a_licence_in_the_shaders_own_comments_is_pointed_at_not_assumed(tmp_path, capsys):
    src = ROOT / "tests" / "imported" / "originals" / "iq_palettes.glsl"
    out = tmp_path / "pal.glsl"
    status, _, err = run(["import", "shadertoy", str(src), "-o", str(out)], capsys)
    assert status == 0
    note = next(line for line in err.splitlines() if "no licence given" in line)
    assert f"{src}:1" in note and "The MIT License" in note
    assert load_plate(out).header["LICENCE"] == "not given at import"


# ---- inputs of the wrong kind, the wrong importer, a BOM -------------------------------

IMAGE = "void mainImage(out vec4 o, in vec2 p){ o = vec4(p.x / iResolution.x); }"


def export(**pass_fields) -> dict:
    image = dict({"type": "image", "name": "Image", "inputs": [], "code": IMAGE}, **pass_fields)
    return {"Shader": {"info": {"id": "abc", "name": "n"}, "renderpass": [image]}}


@pytest.mark.parametrize("doc, message", [
    (export(inputs="s"), "$.Shader.renderpass[0].inputs: 's' is not of type 'array'"),
    (export(inputs=[{"channel": None, "ctype": "texture"}]),
     "$.Shader.renderpass[0].inputs[0].channel: None is not of type 'integer'"),
    (export(code=None), "$.Shader.renderpass[0].code: None is not of type 'string'"),
    (export(code=["a"]), "$.Shader.renderpass[0].code: ['a'] is not of type 'string'"),
    ({"Shader": {"info": {"description": 5}, "renderpass": []}},
     "$.Shader.info.description: 5 is not of type 'string'"),
])
def test_an_export_field_of_the_wrong_kind_is_one_line_at_its_json_path(tmp_path, capsys, doc,
                                                                        message):
    src = tmp_path / "bad.json"
    src.write_text(json.dumps(doc, indent=1), encoding="utf-8")
    status, _, err = run(["import", "shadertoy", str(src), "-o", str(tmp_path / "b.glsl")], capsys)
    head = err.splitlines()[0]
    assert status == 2 and message in head, err
    line = int(head.split(":")[1])  # the line of the offending key in the file
    key = message.split(":")[0].rsplit(".", 1)[-1].split("[")[0]
    assert f'"{key}"' in src.read_text().split("\n")[line - 1]


ISF_ONE = '/*{"ISFVSN": "2.0", "INPUTS": [%s]}*/\nvoid main() { gl_FragColor = vec4(level); }\n'


@pytest.mark.parametrize("given, message", [
    ('{"NAME": "level", "TYPE": "float", "DEFAULT": {}}', "$.INPUTS[0].DEFAULT: {} is not of type 'number'"),
    ('{"NAME": "level", "TYPE": "float", "MIN": [1]}', "$.INPUTS[0].MIN: [1] is not of type 'number'"),
    ('{"NAME": "level", "TYPE": "float", "MAX": ""}', "$.INPUTS[0].MAX: '' is not of type 'number'"),
    ('{"NAME": "level", "TYPE": "long", "VALUES": null}', "$.INPUTS[0].VALUES: None is not of type 'array'"),
    ('{"NAME": "level", "TYPE": "float", "MIN": 3, "MAX": 1}', "INPUT 'level': its MIN 3 is above its MAX 1"),
    ('{"NAME": "level", "TYPE": "long", "DEFAULT": 4294967296}',  # a plate's int is 32 bits
     "$.INPUTS[0].DEFAULT: 4294967296 is greater than the maximum of 2147483647"),
])
def test_an_isf_header_value_of_the_wrong_kind_is_one_located_line(tmp_path, capsys, given, message):
    src = tmp_path / "bad.fs"
    src.write_text(ISF_ONE % given, encoding="utf-8")
    status, _, err = run(["import", "isf", str(src), "-o", str(tmp_path / "b.glsl")], capsys)
    assert status == 2 and message in err.splitlines()[0] and err.startswith(f"{src}:1:"), err


@pytest.mark.parametrize("label", ["a\\b", "a\u0085b", "a\u2028b\u202e", "x *\\/ y"])
def test_a_label_with_a_backslash_or_a_line_break_reads_back_exactly(tmp_path, capsys, label):
    src = tmp_path / "l.fs"
    src.write_text(ISF_ONE % json.dumps({"NAME": "level", "TYPE": "float", "LABEL": label}),
                   encoding="utf-8")
    out = tmp_path / "l.glsl"
    status, _, err = run(["import", "isf", str(src), "-o", str(out)], capsys)
    assert status == 0, err
    assert load_plate(out).params[0].label == label


SANDBOX = """// rings about the pointer, GLSL Sandbox style
#ifdef GL_ES
precision mediump float;
#endif
#extension GL_OES_standard_derivatives : enable

uniform float time;
uniform vec2 mouse;
uniform vec2 resolution;
varying vec2 surfacePosition;

float ring(vec2 p) { return 0.5 + 0.5 * sin(length(p) * 40.0 - time * 2.0); }

void main( void ) {
    vec2 position = gl_FragCoord.xy / resolution.xy;
    float r = ring(position - mouse);
    gl_FragColor = vec4(r, position.x, position.y * r, 1.0);
}
"""


@pytest.mark.parametrize("kind, text, says", [
    ("shadertoy", ISF, "this is an ISF shader"),
    ("shadertoy", SANDBOX, "this is a GLSL Sandbox shader"),
    ("isf", WAVES, "this is a Shadertoy image shader"),
    ("isf", SANDBOX, "this is a GLSL Sandbox shader"),
    ("glslsandbox", WAVES, "this is a Shadertoy image shader"),
    ("glslsandbox", ISF, "this is an ISF shader"),
])
def test_a_file_given_to_the_wrong_importer_names_the_right_one(tmp_path, capsys, kind, text, says):
    src = tmp_path / "x.txt"
    src.write_text(text, encoding="utf-8")
    status, _, err = run(["import", kind, str(src), "-o", str(tmp_path / "x.glsl")], capsys)
    right = {"ISF": "isf", "GLSL Sandbox": "glslsandbox", "Shadertoy": "shadertoy"}
    want = next(v for k, v in right.items() if k in says)
    assert status == 2 and len(err.splitlines()) <= 3 and says in err.splitlines()[0], err
    assert f"use `forma import {want} x.txt`" in err.splitlines()[0]


def test_a_main_without_mainimage_points_at_the_importers_that_take_one(tmp_path, capsys):
    src = tmp_path / "m.glsl"
    src.write_text("void main(){ gl_FragColor = vec4(1.0); }\n")  # no uniform says which host
    status, _, err = run(["import", "shadertoy", str(src), "-o", str(tmp_path / "m_out.glsl")], capsys)
    head = err.splitlines()[0]
    assert status == 2 and "not a Shadertoy image shader; it has a main()" in head
    assert "`forma import glslsandbox`" in head and "gl_FragColor' is not declared" not in err


def test_a_byte_order_mark_is_stripped_with_a_note(tmp_path, capsys):
    src = tmp_path / "bom.glsl"
    src.write_bytes(b"\xef\xbb\xbf" + WAVES.encode("utf-8"))
    out = tmp_path / "bom_out.glsl"
    status, _, err = run(["import", "shadertoy", str(src), "-o", str(out)], capsys)
    assert status == 0, err
    assert f"{src}:1:1: note: a UTF-8 byte-order mark (U+FEFF) stripped" in err
    assert not out.read_bytes().startswith(b"\xef\xbb\xbf") and "\ufeff" not in out.read_text()
    load_plate(out)


# ---- Shadertoy's prefix and Common tab ---------------------------------------------------

def test_hw_performance_is_1_as_shadertoy_defines_it_on_a_desktop(tmp_path, capsys):
    src = tmp_path / "hw.glsl"
    src.write_text("#if HW_PERFORMANCE == 0\n#define K 0.25\n#else\n#define K 0.75\n#endif\n"
                   "void mainImage(out vec4 o, in vec2 p){\n  o = vec4(K + float(HW_PERFORMANCE) * 0.0); }\n")
    out = tmp_path / "hw_out.glsl"
    status, _, err = run(["import", "shadertoy", str(src), "-o", str(out)], capsys)
    assert status == 0, err
    plate = load_plate(out)
    assert "const int HW_PERFORMANCE = 1;" in out.read_text(encoding="utf-8")
    img, _ = render.render_canonical(plate, plate.defaults(), (8, 8))
    assert abs(img[0, 0, 0] - 0.75) < 1e-3
    bad = tmp_path / "hw_bad.glsl"  # the prefix shifts no line: an error is where it was
    bad.write_text("void mainImage(out vec4 o, in vec2 p){\n  o = vec4(nope * float(HW_PERFORMANCE)); }\n")
    status, _, err = run(["import", "shadertoy", str(bad), "-o", str(tmp_path / "x.glsl")], capsys)
    assert status == 2 and err.startswith(f"{bad}:2:") and "nope" in err.splitlines()[0]


def test_the_common_tab_comes_before_the_image_pass(tmp_path, capsys):
    doc = export(code="void mainImage(out vec4 o, in vec2 p){ o = vec4(shade(p.x / iResolution.x)); }")
    doc["Shader"]["renderpass"].append({"type": "common", "name": "Common",
                                        "code": "float shade(float x) { return x * 0.5; }"})
    src = tmp_path / "common.json"
    src.write_text(json.dumps(doc), encoding="utf-8")
    out = tmp_path / "common.glsl"
    status, _, err = run(["import", "shadertoy", str(src), "-o", str(out)], capsys)
    assert status == 0, err
    text = out.read_text(encoding="utf-8")
    assert text.index("float shade(float x)") < text.index("void mainImage(")
    plate = load_plate(out)
    img, _ = render.render_canonical(plate, plate.defaults(), (16, 4))
    assert abs(img[0, 15, 0] - 0.5 * 15.5 / 16) < 1e-3


def json_place(text: str, code: str, line: int, col: int) -> str:
    """LINE:COL in the JSON text (written by json.dumps) of the code's line:col: the
    longest stretch of the string's raw text that json decodes to the characters before
    it (the test's own count, apart from the importer's)."""
    i = text.index(json.dumps(code)) + 1
    target = sum(len(x) + 1 for x in code.split("\n")[:line - 1]) + col - 1
    j = i
    for k in range(i, len(text)):
        try:
            if len(json.loads('"' + text[i:k] + '"')) == target:
                j = k
        except ValueError:  # the middle of an escape
            pass
    before = text[:j]
    return f"{before.count(chr(10)) + 1}:{j - before.rfind(chr(10))}"


@pytest.mark.parametrize("common, image, tab, line, col", [
    ("float shade(float x) {\n  return x * nope; }", "o = vec4(shade(1.0));", "Common", 2, 14),
    ("float shade(float x) {\n  return x * ; }", "o = vec4(shade(1.0));", "Common", 2, 14),
    ("float shade(float x) {\n  return x; }", "o = vec4(shade(nope));", "Image", 2, 17),
    # escapes before the place: a tab, an e acute, an emoji (a surrogate pair with ASCII)
    ("float shade(float x) {\n  return x; }", "\to = vec4(shade(1.0)) /* \u00e9 \U0001f600 */ "
     "+ nope;", "Image", 2, 36),
])
@pytest.mark.parametrize("indent", [None, 2])
def test_an_error_in_an_export_is_at_its_place_in_the_json_naming_the_tab(
        tmp_path, capsys, common, image, tab, line, col, indent):
    """The code is a JSON string: its line:col is the place of that character in the
    file, each escape counted as the file spells it (\\n, \\t, \\u00e9, a surrogate pair),
    the tab and its own line named, that line shown under the error."""
    doc = export(code="void mainImage(out vec4 o, in vec2 p){\n " + image + " }")
    doc["Shader"]["renderpass"].append({"type": "common", "name": "Common", "code": common})
    src = tmp_path / "c.json"
    src.write_text(json.dumps(doc, indent=indent), encoding="utf-8")
    status, _, err = run(["import", "shadertoy", str(src), "-o", str(tmp_path / "c.glsl")], capsys)
    text = src.read_text(encoding="utf-8")
    code = doc["Shader"]["renderpass"][0 if tab == "Image" else 1]["code"]
    assert status == 2 and err.startswith(
        f"{src}:{json_place(text, code, line, col)}: error: {tab}, line {line}:{col}: "), err
    shown, caret = err.splitlines()[1:3]
    assert shown == "    " + code.split("\n")[line - 1] and caret.index("^") == 4 + col - 1
    assert not (tmp_path / "c.glsl").exists()


def test_an_error_in_a_buffer_pass_names_it_at_its_place(tmp_path, capsys):
    """A multipass export: the pass named, its line at the file's place."""
    buffer = "void mainImage(out vec4 o, in vec2 p)\n{\n    vec2 q = (2.0 * p - iResolution.xy;\n" \
             "    o = vec4(q, 0.0, 1.0);\n}\n"
    doc = {"Shader": {"info": {"name": "t"}, "renderpass": [
        {"type": "image", "name": "Image", "inputs": [{"id": 257, "channel": 0, "ctype": "buffer"}],
         "code": "void mainImage(out vec4 o, in vec2 p) { o = texture(iChannel0, p); }"},
        {"type": "buffer", "name": "Buffer A", "inputs": [], "outputs": [{"id": 257, "channel": 0}],
         "code": buffer}]}}
    src = tmp_path / "two.json"
    src.write_text(json.dumps(doc, indent=1), encoding="utf-8")
    status, _, err = run(["import", "shadertoy", str(src), "-o", str(tmp_path / "two.passes.json")],
                         capsys)
    assert status == 2 and err.startswith(
        f"{src}:{json_place(src.read_text(), buffer, 3, 39)}: error: Buffer A, line 3:39: "
        "expected ')'"), err
    assert list(tmp_path.iterdir()) == [src]


# ---- ISF's desktop GLSL ------------------------------------------------------------------

def test_isf_implicit_conversions_are_written_out_on_the_tree(tmp_path, capsys):
    src = tmp_path / "conv.fs"
    src.write_text('/*{"ISFVSN": "2.0", "INPUTS": []}*/\n'
                   "float half_of(float x) { return x / 2; }\n"
                   "void main() {\n    float one = 1;\n"
                   "    vec2 size = RENDERSIZE / uvec2(2u, 2u);\n"
                   "    float k = pow(gl_FragCoord.x / size.x, 2) * half_of(1) + (one > 0 ? 0 : 0.5);\n"
                   "    gl_FragColor = vec4(k, 0.0, 0.0, 1.0);\n}\n", encoding="utf-8")
    out = tmp_path / "conv.glsl"
    status, _, err = run(["import", "isf", str(src), "-o", str(out)], capsys)
    assert status == 0, err
    text = out.read_text(encoding="utf-8")
    for written in ("return x / float(2);", "float one = float(1);", "u_res / vec2(uvec2(2u, 2u))",
                    "pow(isf_FragCoord.x / size.x, float(2)) * half_of(float(1))",
                    "one > float(0) ? float(0) : 0.5"):
        assert written in text
    assert "implicit conversions of desktop GLSL (which ISF hosts compile) written out" in text
    assert f"{src}:2:37: note: 7 implicit conversions" in err
    plate = load_plate(out)
    img, _ = render.render_canonical(plate, plate.defaults(), (8, 4))
    x = 7.5 / 4.0  # the last column: gl_FragCoord.x / (RENDERSIZE.x / 2)
    assert abs(img[0, 7, 0] - x * x * 0.5) < 1e-3


# ---- GLSL Sandbox --------------------------------------------------------------------------

def test_a_glsl_sandbox_shader_becomes_a_plate_that_ports_and_checks(tmp_path, capsys):
    src = tmp_path / "rings.glsl"
    src.write_text(SANDBOX, encoding="utf-8")
    out = tmp_path / "rings.glsl.d" / "rings.glsl"
    status, _, err = run(["import", "glslsandbox", str(src), "-o", str(out), "--licence", "MIT"],
                         capsys)
    assert status == 0, err
    text = out.read_text(encoding="utf-8")
    plate = load_plate(out)
    assert [p.name for p in plate.params] == ["p_mouse_x", "p_mouse_y"]
    assert "sin(length(p) * 40.0 - u_t * 2.0)" in text and "isf_FragCoord.xy / u_res;" in text
    assert "ring(position - vec2(p_mouse_x, p_mouse_y))" in text
    assert "mediump" not in text and "surfacePosition" not in text and "varying" not in text
    assert "// rings about the pointer, GLSL Sandbox style" in text
    img, _ = render.render_canonical(plate, plate.defaults(), (32, 16), t=0.5)
    h, w = 16, 32
    y, x = np.mgrid[0:h, 0:w]
    u, v = (x + 0.5) / w, (h - 1 - y + 0.5) / h
    r = 0.5 + 0.5 * np.sin(np.hypot(u - 0.5, v - 0.5) * 40.0 - 1.0)
    assert np.abs(img[..., 0] - r).max() < 2e-3 and np.abs(img[..., 1] - u).max() < 2e-3
    ports = tmp_path / "ports"
    assert main(["port", str(out), "--out", str(ports)]) == 0
    assert main(["check", str(out), "--ports", str(ports), "--out", str(tmp_path / "c")]) == 0


@pytest.mark.parametrize("change, message", [
    (("    float r = ring(position - mouse);", "    float r = ring(surfacePosition);"),
     "16:20: error: surfacePosition (GLSL Sandbox's pan and zoom of the page) is not carried"),
    (("uniform vec2 resolution;", "uniform vec2 resolution;\nuniform sampler2D backbuffer;"),
     None),
    (("    gl_FragColor = vec4(r,", "    gl_FragColor = texture2D(backbuffer, position) + vec4(r,"),
     "backbuffer (the previous frame: feedback is multipass) is not carried"),
    (("uniform float time;", "uniform float time;\nuniform float speed;"),
     "8:15: error: uniform 'speed' is not one GLSL Sandbox gives"),
    (("uniform vec2 mouse;", "uniform vec4 mouse;"), "GLSL Sandbox's 'mouse' is a vec2"),
])
def test_what_glsl_sandbox_has_and_a_plate_does_not_is_refused_by_name(tmp_path, capsys, change,
                                                                        message):
    text = SANDBOX.replace(*change)
    if "texture2D(backbuffer" in text:
        text = text.replace("uniform vec2 resolution;", "uniform vec2 resolution;\nuniform sampler2D backbuffer;")
    src = tmp_path / "s.glsl"
    src.write_text(text, encoding="utf-8")
    status, _, err = run(["import", "glslsandbox", str(src), "-o", str(tmp_path / "s_out.glsl")], capsys)
    if message is None:  # declared and never read: dropped
        assert status == 0, err
        return
    assert status == 2 and message in err.splitlines()[0], err


def test_a_short_import_fuzz_run_never_crashes():
    import importlib.util
    spec = importlib.util.spec_from_file_location("importfuzz", ROOT / "scripts" / "importfuzz.py")
    fuzz = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(fuzz)
    result = fuzz.run(60, seed=7)
    assert result["crashes"] == [] and result.get("refused", 0) > 0
    assert result.get("imported", 0) + result.get("refused", 0) == 60


@pytest.mark.parametrize("name, why", [
    ("float", "a word of GLSL, not a name"), ("gl_X", "a name GLSL reserves"),
    ("u_t", "a name of the plate's kit or of ISF's own"), ("isf_main", "of ISF's own"),
    ("tint_r", "'tint_r' is taken by INPUT 'tint_r'"),
])
def test_an_isf_input_name_the_plate_cannot_take_is_refused_at_it(tmp_path, capsys, name, why):
    inputs = [{"NAME": name, "TYPE": "float"}, {"NAME": "tint", "TYPE": "color"}]
    src = tmp_path / "n.fs"
    src.write_text("/*{\"ISFVSN\": \"2.0\",\n\"INPUTS\": " + json.dumps(inputs) + "}*/\n"
                   "void main() { gl_FragColor = vec4(1.0); }\n", encoding="utf-8")
    status, _, err = run(["import", "isf", str(src), "-o", str(tmp_path / "n.glsl")], capsys)
    assert status == 2 and why in err.splitlines()[0] and err.startswith(f"{src}:2:"), err


def test_what_only_glslang_finds_is_the_shaders_error_not_forma_internal(tmp_path, capsys):
    src = tmp_path / "nr.glsl"
    src.write_text("float f() { }\nvoid mainImage(out vec4 o, in vec2 p) { o = vec4(f()); }\n")
    status, _, err = run(["import", "shadertoy", str(src), "-o", str(tmp_path / "nr_out.glsl")], capsys)
    head = err.splitlines()[0]
    assert status == 2 and head.startswith(f"{src}: error: not valid GLSL ES 3.00 where") and \
        "function does not return a value" in head and "internal" not in head


@pytest.mark.parametrize("kind, text, where", [
    ("shadertoy", "uniform float speed;\n" + IMAGE, "1:15"),
    ("isf", '/*{"ISFVSN": "2.0"}*/\nuniform float extra;\nvoid main() { gl_FragColor = vec4(extra); }\n',
     "2:15"),
])
def test_a_uniform_the_shader_declares_itself_is_refused_at_it(tmp_path, capsys, kind, text, where):
    src = tmp_path / "u.txt"
    src.write_text(text, encoding="utf-8")
    status, _, err = run(["import", kind, str(src), "-o", str(tmp_path / "u.glsl")], capsys)
    assert status == 2 and err.startswith(f"{src}:{where}: error: the shader declares its own "
                                          "uniform"), err


@pytest.mark.parametrize("kind, name, data", [
    ("shadertoy", "empty.glsl", b""), ("shadertoy", "blank.json", b"\n  \n"),
    ("isf", "empty.fs", b""), ("glslsandbox", "bom.glsl", b"\xef\xbb\xbf\n"),
])
def test_an_empty_file_is_said_to_be_empty_not_to_lack_a_version_line(tmp_path, capsys, kind,
                                                                       name, data):
    """A host's code has no #version line to lack: the error says what is wrong."""
    src = tmp_path / name
    src.write_bytes(data)
    status, _, err = run(["import", kind, str(src), "-o", str(tmp_path / "x.glsl")], capsys)
    assert status == 2 and err == f"{src}:1:1: error: empty file: no shader code in it to import\n"
    assert list(tmp_path.iterdir()) == [src]


def test_a_plate_number_is_free_in_the_project_s_shaders_and_beside_the_output(tmp_path, capsys,
                                                                              monkeypatch):
    """A plate written outside shaders/ (-o) takes no number a plate of shaders/ has, nor
    one beside it; a chain's passes take a run of free numbers, one a pass."""
    proj = tmp_path / "proj"
    assert main(["init", str(proj)]) == 0
    monkeypatch.chdir(proj)
    src = tmp_path / "waves.glsl"
    src.write_text(WAVES, encoding="utf-8")
    for argv in (["--name", "a"], ["--name", "b", "--plate", "702"]):  # shaders/: 700 and 702
        assert run(["import", "shadertoy", str(src), *argv], capsys)[0] == 0
    (proj / "work").mkdir()
    monkeypatch.chdir(proj / "work")
    status, out, err = run(["import", "shadertoy", str(src), "-o", "c.glsl"], capsys)
    assert status == 0 and "(PL. 701)" in out, err
    status, out, err = run(["import", "shadertoy", str(ROOT / "tests" / "multipass" / "blur.json"),
                            "-o", "blur.passes.json"], capsys)
    assert status == 0 and "2 pass plates (PL. 703-704)" in out, err
    numbers = {p.name: load_plate(p).number for p in (proj / "work").glob("*.glsl")}
    assert numbers == {"c.glsl": 701, "blur_buffer_a.glsl": 703, "blur_image.glsl": 704}
    assert load_plate(proj / "work" / "blur_image.glsl").header["CHECK"]["SEED"] == 704
    # replaced with --force, a chain keeps its own numbers free for itself
    status, out, err = run(["import", "shadertoy", str(ROOT / "tests" / "multipass" / "blur.json"),
                            "-o", "blur.passes.json", "--force"], capsys)
    assert status == 0 and "(PL. 703-704)" in out, err


@pytest.mark.parametrize("body, note", [
    ("    gl_FragColor = vec4(uv, 0.0, uv.x);\n", "4:5"),
    ("    gl_FragColor = vec4(uv, 0.0, 1.0);\n    gl_FragColor.a *= 0.5;\n", "5:5"),
    ("    gl_FragColor = vec4(uv, 0.0, 1.0);\n    gl_FragColor.rgb *= 0.5;\n", None),
    ("    gl_FragColor = vec4(uv, 0, 1);\n", None),
])
def test_an_isf_alpha_the_plate_drops_is_a_note_at_its_write(tmp_path, capsys, body, note):
    """A plate draws RGB (every port writes alpha 1): an ISF shader's gl_FragColor alpha
    that may be other than 1 is dropped, and a note at the write says so."""
    src = tmp_path / "a.fs"
    src.write_text('/*{"ISFVSN": "2.0", "INPUTS": []}*/\nvoid main() {\n'
                   "    vec2 uv = isf_FragNormCoord;\n" + body + "}\n", encoding="utf-8")
    status, _, err = run(["import", "isf", str(src), "-o", str(tmp_path / "a.glsl"), "--licence",
                          "MIT", "--author", "x", "--source", "y"], capsys)
    assert status == 0, err
    want = [f"{src}:{note}: note: gl_FragColor's alpha here may be other than 1, and it is "
            "dropped: a plate draws RGB, every port writing alpha 1"] if note else []
    assert err.splitlines() == want


def test_a_glsl_sandbox_alpha_the_plate_drops_is_a_note_at_its_write(tmp_path, capsys):
    """GLSL Sandbox's gl_FragColor alpha is dropped as ISF's is, with the same note."""
    src = tmp_path / "s.glsl"
    src.write_text("precision mediump float;\nuniform vec2 resolution;\nvoid main() {\n"
                   "    vec2 uv = gl_FragCoord.xy / resolution;\n"
                   "    gl_FragColor = vec4(uv, 0.0, uv.y);\n}\n", encoding="utf-8")
    status, _, err = run(["import", "glslsandbox", str(src), "-o", str(tmp_path / "s_plate.glsl"),
                          "--licence", "MIT", "--author", "x", "--source", "y"], capsys)
    assert status == 0, err
    assert err.splitlines() == [f"{src}:5:5: note: gl_FragColor's alpha here may be other than "
                                "1, and it is dropped: a plate draws RGB, every port writing alpha 1"]


def test_a_texture_the_export_filters_nearest_is_read_bilinear_with_a_note_at_its_filter(
        tmp_path, capsys):
    """A plate's image input has no filter but bilinear: a texture the export filters
    nearest (or mipmap) and the shader reads filtered is noted at the export's filter; one
    read by texelFetch alone is read as Shadertoy reads it, and has none."""
    code = ("void mainImage(out vec4 o, in vec2 p)\n{\n"
            "    o = texture(iChannel0, p / iResolution.xy) + texelFetch(iChannel1, ivec2(p), 0);\n}\n")
    doc = export(code=code, inputs=[
        {"id": 1, "channel": 0, "ctype": "texture", "sampler": {"filter": "nearest", "wrap": "repeat"}},
        {"id": 2, "channel": 1, "ctype": "texture", "sampler": {"filter": "mipmap", "wrap": "clamp"}}])
    src = tmp_path / "filt.json"
    src.write_text(json.dumps(doc, indent=1), encoding="utf-8")
    out = tmp_path / "filt.glsl"
    status, _, err = run(["import", "shadertoy", str(src), "-o", str(out), "--licence", "MIT",
                          "--author", "x"], capsys)
    assert status == 0, err
    line = line_of(src.read_text(encoding="utf-8"), '"nearest"')
    at = src.read_text(encoding="utf-8").splitlines()[line - 1].index('"filter"') + 1
    assert err.splitlines() == [
        f"{src}:{line}:{at}: note: iChannel0's filter nearest is not carried: a plate's image "
        "input is read bilinear, and so is the texture() at Image line 3:9 (texelFetch() reads "
        "a pixel unfiltered)"]
    assert "read bilinear (not nearest: a plate's image input has no other filter)" in \
        out.read_text(encoding="utf-8")


def line_of(text: str, needle: str) -> int:
    return next(i for i, l in enumerate(text.splitlines(), 1) if needle in l)


@pytest.mark.parametrize("kind, text", [
    ("isf", '/*{"ISFVSN": "2", "INPUTS": []}*/\nfloat ratio = RENDERSIZE.x / RENDERSIZE.y;\n'
            "void main() {\n    gl_FragColor = vec4(vec3(isf_FragNormCoord.x * ratio * 0.5), 1.0);\n}\n"),
    ("glslsandbox", "uniform vec2 resolution;\nfloat ratio = resolution.x / resolution.y;\n"
                    "void main() {\n    gl_FragColor = vec4(vec3(gl_FragCoord.x / resolution.x "
                    "* ratio * 0.5), 1.0);\n}\n"),
])
def test_a_file_scope_initialiser_no_constant_runs_first_in_isf_and_glsl_sandbox(
        tmp_path, capsys, kind, text):
    """ISF's and GLSL Sandbox's WebGL compilers take `float ratio = RENDERSIZE.x / ...` at
    file scope, GLSL ES 3.00 does not (ISF's Hexagonalize was refused): as Shadertoy's,
    it is declared bare and set first thing in the pixel's function, and draws as the
    host does."""
    from harness import render
    src = tmp_path / ("g.fs" if kind == "isf" else "g.glsl")
    src.write_text(text, encoding="utf-8")
    out = tmp_path / "g_plate.glsl"
    status, _, err = run(["import", kind, str(src), "-o", str(out), "--licence", "MIT",
                          "--author", "x", "--source", "y"], capsys)
    assert status == 0, err
    plate = load_plate(out)
    ratio = next(x for d in plate.unit.decls if isinstance(d, A.VarDecl)
                 for x in d.declarators if x.name == "ratio")
    assert ratio.init is None
    img, _ = render.render_canonical(plate, plate.defaults(), (64, 32))
    x = (np.arange(64) + 0.5) / 64
    assert np.allclose(img[5, :, 0], x * 2.0 * 0.5, atol=1e-6)


@pytest.mark.parametrize("kind, text, host, line", [
    ("isf", '/*{"ISFVSN": "2", "INPUTS": []}*/\nin vec2 left_coord;\n'
            "void main() { gl_FragColor = vec4(left_coord, 0.0, 1.0); }\n", "an ISF host", 2),
    ("shadertoy", "in vec2 left_coord;\nvoid mainImage(out vec4 o, in vec2 p) "
                  "{ o = vec4(left_coord, 0.0, 1.0); }\n", "Shadertoy", 1),
    ("glslsandbox", "in vec2 left_coord;\nvoid main() { gl_FragColor = vec4(left_coord, 0.0, "
                    "1.0); }\n", "GLSL Sandbox", 1),
])
def test_a_file_scope_in_is_refused_by_name_at_its_line(tmp_path, capsys, kind, text, host,
                                                         line):
    """A value a vertex shader hands on (ISF's Edges.vs writes left_coord): a plate has no
    vertex shader of its own, so it is refused where it is declared, not imported into a
    plate no port of which compiles."""
    src = tmp_path / ("e.fs" if kind == "isf" else "e.glsl")
    src.write_text(text, encoding="utf-8")
    out = tmp_path / "e_plate.glsl"
    status, _, err = run(["import", kind, str(src), "-o", str(out)], capsys)
    assert status == 2 and not out.exists()
    assert err.splitlines()[0] == (f"{src}:{line}:9: error: 'left_coord' is a file-scope in, a "
                                   f"value {host}'s vertex shader hands on: not carried (a plate "
                                   "has no vertex shader of its own)"), err


def test_a_licence_named_in_the_common_tab_is_noted_at_its_line_of_the_export(tmp_path, capsys):
    """The note that a shader's comments name a licence points at that comment's line of
    the JSON file, the Common tab's too (it gave the line as the image pass counts, -4)."""
    doc = export()
    doc["Shader"]["renderpass"].insert(0, {"type": "common", "name": "Common", "inputs": [],
                                           "outputs": [], "code": "// The MIT License\n"
                                           "float k() { return 0.5; }\n"})
    text = json.dumps(doc, indent=1)
    src = tmp_path / "lic.json"
    src.write_text(text, encoding="utf-8")
    line = next(i + 1 for i, l in enumerate(text.splitlines()) if "The MIT License" in l)
    status, _, err = run(["import", "shadertoy", str(src), "-o", str(tmp_path / "lic.glsl"),
                          "--author", "x", "--source", "y"], capsys)
    assert status == 0, err
    assert f"its own comments name one at {src}:{line} ('// The MIT License')" in err, err
