"""The command line: bad input gets one located error line, exit 2, nothing written."""
from __future__ import annotations

import subprocess
import sys

import pytest
from conftest import ROOT

BULB = (ROOT / "shaders" / "mandelbulb.glsl").read_text(encoding="utf-8")


def forma(*args, cwd=None):
    return subprocess.run([sys.executable, "-m", "forma.cli", *args], capture_output=True,
                          text=True, cwd=cwd or ROOT)


def line_of(text: str, needle: str) -> int:
    return next(i for i, l in enumerate(text.splitlines(), 1) if needle in l)


def edit(old: str, new: str) -> str:
    assert old in BULB
    return BULB.replace(old, new, 1)


CASES = {
    "syntax": (edit("float dist = bound * BULB_FRAMING;", "float dist = bound * ;"),
               "float dist = bound * ;", "expected an expression"),
    "type": (edit("float dist = bound * BULB_FRAMING;", "float dist = bound * 2;"),
             "float dist = bound * 2;", "operator '*' cannot take float and int"),
    "unknown-param-key": (edit('"MIN": 2, "MAX": 12}', '"MIN": 2, "MAX": 12, "STEP": 1}'),
                          '"STEP"', "param 'p_power': unknown key 'STEP'"),
    "malformed-param": (edit('"DEFAULT": 22,', '"DEFAULT": ,'), '"DEFAULT": ,',
                        "malformed metadata"),
    "default-out-of-range": (edit('"DEFAULT": 160,', '"DEFAULT": 400,'), '"DEFAULT": 400',
                             "lies outside MIN..MAX"),
    "no-metadata": (edit('uniform float p_iter;     // {"LABEL": "iteration ceiling", '
                         '"DEFAULT": 12, "MIN": 4, "MAX": 16}', "uniform float p_iter;"),
                    "uniform float p_iter;", "has no metadata"),
    "no-plate": (edit("vec3 plate(vec2 uv){", "vec3 scene(vec2 uv){"), None,
                 "no 'vec3 plate(vec2 uv)'"),
    "kit-drift": (edit("    return u < 0.5 ? u * 2.0 : 2.0 - u * 2.0;",
                       "    return u < 0.5 ? u * 2.0 : 1.0;"), "return u < 0.5 ? u * 2.0 : 1.0;",
                  "kit stamp differs"),
    "unknown-header-key": (edit('"PHASE": 0.3758,', '"PHASE": 0.3758, "COLOUR": 1,'),
                           '"COLOUR"', "header: unknown key 'COLOUR'"),
    # GLSL ES 3.00 §6.1: no redefinition nor overload of a builtin (it was glslang's
    # column-less line, and an internal error through forma import)
    "builtin-redefined": (edit("vec3 plate(vec2 uv){", "float sign(float x) { return x; }\n"
                               "vec3 plate(vec2 uv){"), "float sign(float x)",
                          "'sign' is a builtin function"),
    # (a param named as a port keeps a name, e.g. forma_iter in Blink, is that target's
    # refusal, recorded while the others port: tests/test_refusals.py)
    "builtin-overloaded": (edit("vec3 plate(vec2 uv){", "vec2 fract(vec2 x, float k) { return x; }"
                                "\nvec3 plate(vec2 uv){"), "vec2 fract(", "'fract' is a builtin"),
}


@pytest.mark.parametrize("case", list(CASES))
def test_bad_plate_is_one_located_error(case, tmp_path):
    src, needle, message = CASES[case]
    path = tmp_path / "bad.glsl"
    path.write_text(src, encoding="utf-8")
    ports = tmp_path / "ports"
    r = forma("port", str(path), "--ports", str(ports))
    assert r.returncode == 2
    head = r.stderr.splitlines()[0]
    assert head.startswith(f"{path}:") and ": error: " in head and message in head, r.stderr
    assert r.stderr.count("error:") == 1
    if needle is not None:
        where = head[len(str(path)) + 1:].split(": error:")[0].split(":")
        assert int(where[0]) == line_of(src, needle)
    assert not ports.exists() or not any(ports.iterdir())


@pytest.mark.parametrize("content, message", [
    (b"", "empty file"), (b"\x7fELF\x02\x01\x01\x00\x00\x00garbage", "binary data"),
    (b"#version 300 es\n\xff\xfe\xfa", "not UTF-8"), (None, "no such file"),
])
def test_not_a_shader_is_one_error(content, message, tmp_path):
    path = tmp_path / "plate.glsl"
    if content is not None:
        path.write_bytes(content)
    ports = tmp_path / "ports"
    r = forma("port", str(path), "--ports", str(ports))
    assert r.returncode == 2
    assert r.stderr.startswith(f"{path}") and message in r.stderr.splitlines()[0]
    assert not ports.exists()


def test_good_plate_is_written(tmp_path):
    ports = tmp_path / "ports"
    r = forma("port", "mandelbulb", "--ports", str(ports))
    assert r.returncode == 0, r.stderr
    assert (ports / "mandelbulb.td.glsl").read_text(encoding="utf-8") == \
        (ROOT / "ports" / "mandelbulb.td.glsl").read_text(encoding="utf-8")


def test_render_and_diff(tmp_path):
    a, b = tmp_path / "a.exr", tmp_path / "b.exr"
    assert forma("render", "mandelbulb", "-o", str(a), "--size", "64x48").returncode == 0
    r = forma("render", "mandelbulb", "--target", "td", "-o", str(b), "--size", "64x48")
    assert r.returncode == 0 and "GLSL" in r.stderr
    assert (tmp_path / "a.png").exists()
    r = forma("diff", str(a), str(b), "-o", str(tmp_path / "d.png"), "--json")
    assert r.returncode == 0 and '"mean"' in r.stdout and (tmp_path / "d.png").exists()
    r = forma("render", "mandelbulb", "--set", "p_nope=1")
    assert r.returncode == 2 and "no param p_nope" in r.stderr


def test_check_json(tmp_path):
    r = forma("check", "mandelbulb", "--json", "--out", str(tmp_path))
    assert r.returncode == 0, r.stdout[-2000:]
    import json
    rows = json.loads(r.stdout)
    assert all(row["verdict"] == "ok" for row in rows) and len(rows) >= 21


@pytest.mark.parametrize("args, hint", [
    (["port", "mandelbul", "--out", "x"], "did you mean 'mandelbulb'?"),
    (["render", "mandelbulb", "--set", "p_powr=3"], "did you mean 'p_power'?"),
    (["port", "mandelbulb", "--off", "shadw", "--out", "x"], "did you mean 'shadow'?"),
    (["port", "mandelbulb", "--target", "tdd", "--out", "x"], "did you mean 'td'?"),
    (["port", "mandelbulb", "--live", "p_azz", "--out", "x"], "did you mean 'p_az'?"),
    (["render", "mandelbulb", "--target", "canonicl", "-o", "x.png"], "did you mean 'canonical'?"),
    (["check", "mandelbulb", "--page", "--angle", "swiftshadr"], "did you mean 'swiftshader'?"),
    (["bench", "mandelbulb", "--sizes", "cards"], "did you mean 'card'?"),
])
def test_a_name_that_is_nearly_right_gets_a_did_you_mean(args, hint, tmp_path):
    r = forma(*args, "--bundled", cwd=tmp_path)  # outside any project: the shipped plates
    assert r.returncode == 2 and hint in r.stderr and len(r.stderr.strip().splitlines()) == 1
    assert not (tmp_path / "x").exists()


def test_params_lists_each_param_with_its_label_range_and_mode_per_target():
    r = forma("params", "mandelbulb", "--live", "p_az")
    assert r.returncode == 0, r.stderr
    lines = r.stdout.splitlines()
    assert lines[0].startswith("mandelbulb: 7 params") and "shadow (BULB_SHADOW)" in lines[0]
    az = next(l for l in lines if l.split()[0] == "p_az")
    assert "-180..180" in az and "td live" in az and "view azimuth" in az
    power = next(l for l in lines if l.split()[0] == "p_power")
    assert "2..12" in power and "td baked" in power and "blink baked" in power
    assert "td const" in forma("params", "mandelbulb").stdout


def test_import_of_a_builtin_redefinition_is_located_in_the_shader(tmp_path):
    src = tmp_path / "toy.glsl"
    src.write_text("float sign(float x) { return x; }\n"
                   "void mainImage(out vec4 fragColor, in vec2 fragCoord) {\n"
                   "    fragColor = vec4(sign(fragCoord.x), 0.0, 0.0, 1.0);\n}\n", encoding="utf-8")
    r = forma("import", "shadertoy", str(src), "-o", str(tmp_path / "toy_plate.glsl"))
    assert r.returncode == 2, r.stderr
    assert r.stderr.startswith(f"{src}:1:7: error: 'sign' is a builtin function"), r.stderr
    assert not (tmp_path / "toy_plate.glsl").exists()


@pytest.mark.parametrize("error", ["internal", "unexpected"])
def test_a_bug_in_forma_is_exit_3(error, monkeypatch, capsys):
    """Exit 3 for forma's own fault, located (InternalError) or not; 2 is the input's."""
    import forma.cli as cli
    from transpile.errors import InternalError, Pos

    def broken(args):
        if error == "internal":
            raise InternalError("internal error: a lowered tree broke a rule", "p.glsl", Pos(3, 4))
        raise KeyError("oops")
    monkeypatch.setattr(cli, "cmd_port", broken)
    assert cli.main(["port", "mandelbulb"]) == 3
    err = capsys.readouterr().err
    assert err.startswith("p.glsl:3:4: error: internal error" if error == "internal"
                          else "forma: internal error"), err


# ---- the check at scale: the verdict cache, workers, shards and merge ---------------

def check_run(cache, *args):
    """`forma check` on its own cache, its --json rows (a list) or its exit status."""
    import json
    import os
    env = dict(os.environ, FORMA_CACHE=str(cache))
    r = subprocess.run([sys.executable, "-m", "forma.cli", "check", *args], capture_output=True,
                       text=True, cwd=ROOT, env=env, timeout=900)
    if "--json" not in args:
        return r
    assert r.returncode in (0, 1), r.stderr
    return json.loads(r.stdout)


def judged(rows: list) -> list:
    """The rows as verdicts, whether judged now or replayed."""
    return [{k: v for k, v in row.items() if k != "cached"} for row in rows]


def test_a_second_check_replays_every_row_and_a_changed_plate_runs_again(tmp_path):
    src = (ROOT / "tests" / "plates" / "early_returns.glsl").read_text(encoding="utf-8")
    a, b = tmp_path / "a.glsl", tmp_path / "b.glsl"
    a.write_text(src, encoding="utf-8")
    b.write_text(src.replace("vec3(m * 0.5, classify(uv.x), 0.2)",
                             "vec3(m * 0.5, classify(uv.x), 0.3)"), encoding="utf-8")
    ports, cache = tmp_path / "ports", tmp_path / "cache"
    assert forma("port", str(a), str(b), "--out", str(ports)).returncode == 0
    args = (str(a), str(b), "--ports", str(ports), "--target", "td,nk,wgsl", "--json",
            "--out", str(tmp_path / "out"))
    cold = check_run(cache, *args)
    assert cold and all(r["verdict"] == "ok" and not r["cached"] for r in cold)
    warm = check_run(cache, *args)
    assert all(r["cached"] for r in warm) and judged(warm) == judged(cold)
    table = check_run(cache, *(x for x in args if x != "--json"))  # the table says so too
    assert table.returncode == 0 and "ok (cached)" in table.stdout and \
        f"({len(cold)} of {len(cold)} replayed" in table.stdout
    # b's plate (and so its ports) changes: b's rows are judged again, a's replayed
    b.write_text(b.read_text(encoding="utf-8").replace("0.3)", "0.35)"), encoding="utf-8")
    assert forma("port", str(b), "--out", str(ports)).returncode == 0
    changed = check_run(cache, *args)
    assert all(r["cached"] == (r["plate"] == "a") for r in changed)
    assert all(r["verdict"] == "ok" for r in changed) and len(changed) == len(cold)
    assert judged([r for r in changed if r["plate"] == "a"]) == \
        judged([r for r in cold if r["plate"] == "a"])
    # --no-cache judges every row again
    assert not any(r["cached"] for r in check_run(cache, *args, "--no-cache"))


CHEAP = [str(ROOT / "tests" / "plates" / f"{n}.glsl") for n in ("self_reads", "int_constants")]
CHEAP_ARGS = (*CHEAP, "--ports", str(ROOT / "tests" / "ports"), "--no-cache")


def test_two_workers_print_the_bytes_one_does(tmp_path):
    one = check_run(tmp_path / "cache", *CHEAP_ARGS, "-j", "1", "--out", str(tmp_path / "o"))
    two = check_run(tmp_path / "cache", *CHEAP_ARGS, "-j", "2", "--out", str(tmp_path / "o"))
    assert one.returncode == 0 and one.stdout.count(" ok ") >= 30
    assert two.stdout == one.stdout
    js = [check_run(tmp_path / "cache", *CHEAP_ARGS, "-j", j, "--json", "--out",
                    str(tmp_path / "o")) for j in ("1", "2")]
    assert js[0] == js[1]


def test_four_shards_merged_are_one_run_row_for_row(tmp_path):
    cache, out = tmp_path / "cache", str(tmp_path / "o")
    whole = check_run(cache, *CHEAP_ARGS, "--json", "--out", out)
    files = []
    for k in range(1, 5):
        rows = check_run(cache, *CHEAP_ARGS, "--shard", f"{k}/4", "--json", "--out", out)
        assert rows and len(rows) < len(whole)
        files.append(tmp_path / f"shard{k}.json")
        files[-1].write_text(__import__("json").dumps(rows), encoding="utf-8")
    merged = check_run(cache, "--merge", *map(str, files), "--json")
    assert judged(merged) == judged(whole)
    table = check_run(cache, "--merge", *map(str, files), "--report", str(tmp_path / "r"))
    assert table.returncode == 0 and f"{len(whole)} passed, 0 failed" in table.stdout
    assert "self_reads" in (tmp_path / "r" / "index.html").read_text(encoding="utf-8")
    twice = check_run(cache, "--merge", str(files[0]), str(files[0]))
    assert twice.returncode == 2 and "both hold the rows of unit" in twice.stderr


def test_bench_atlas_times_each_plate_and_target_cold_warm_and_transpiled(tmp_path):
    """A benchmark's shape, not its times: a row per plate and target, each unit judged
    from an empty cache and then replayed."""
    import json
    out = tmp_path / "atlas.json"
    r = forma("bench", "--atlas", str(ROOT / "tests" / "plates" / "self_reads.glsl"), "--target",
              "td,nk", "--repeat", "1", "--json", str(out))
    assert r.returncode == 0, r.stderr
    assert r.stdout.startswith("device: GL: ") and "per target, median over plates:" in r.stdout
    doc = json.loads(out.read_text(encoding="utf-8"))
    assert [(x["plate"], x["target"]) for x in doc["rows"]] == [("self_reads", "td"),
                                                               ("self_reads", "nk")]
    assert all(x["verdict"] == "ok" and x["replayed"] and x["rows"] >= 1 and x["cold_s"] > 0
               and x["transpile_ms"] > 0 for x in doc["rows"])
    assert set(doc["per_target_median"]) == {"td", "nk"} and "self_reads" in doc["per_plate_sum"]


def test_workers_take_the_rendering_units_first_a_target_across_the_plates():
    """checkrun.side_by_side: a target across the plates (so two workers draw different
    plates), the targets that render before the text-only ones, which then fill the
    time one worker would wait for the other's last render."""
    from pathlib import Path
    from harness import checkrun
    table = {"td": [".td.glsl", True], "tdsetup": [".td.py", False], "blink": [".blink", True],
             "nk": [".nk", False]}
    todo = checkrun.units([Path("a.glsl"), Path("b.glsl")], list(table), ["swiftshader"])
    order = [(u.path.stem, u.target) for u in checkrun.side_by_side(todo, table)]
    assert order == [("a", "td"), ("b", "td"), ("a", "blink"), ("b", "blink"),
                     ("a", "page/swiftshader"), ("b", "page/swiftshader"),
                     ("a", "tdsetup"), ("b", "tdsetup"), ("a", "nk"), ("b", "nk")]


def test_a_rendered_fail_says_where_its_images_are_and_how_a_plate_accepts_one(capsys):
    """Under a rendered FAIL (not a golden row's), one line: where the images are, and
    that a difference of float32's own is stated with THRESHOLDS and a WHY."""
    from types import SimpleNamespace as Row
    from forma import cli
    args = Row(json=False, report=None)
    golden = Row(verdict="FAIL", tuple="static", cached=False)
    assert cli.check_output(args, [golden]) == 1
    assert cli.RENDERED_FAIL not in capsys.readouterr().out
    rendered = Row(verdict="FAIL", tuple="#1/2", cached=False)
    assert cli.check_output(args, [golden, rendered]) == 1
    assert cli.RENDERED_FAIL in capsys.readouterr().out


@pytest.mark.parametrize("args, message", [
    (["nosuch.passes.json"], "nosuch.passes.json: error: no such file"),
    (["nosuch.glsl"], "nosuch.glsl: error: no such file"),
    ([str(ROOT / "tests" / "multipass" / "plates" / "blur.passes.json"), "--input", "0=ramp"],
     "forma: error: --input is for a plate's image inputs; a chain's channels read the "
     "images its manifest names (docs/importers.md)"),
    ([str(ROOT / "tests" / "multipass" / "plates" / "blur.passes.json"), "--bake", "p_x=1"],
     "forma: error: --live, --bake and --off specialise a plate's ports; a chain's are its "
     "plain ones: name a pass plate to check it specialised"),
    (["mandelbrot", "--target", "wgsl", "--input", "3=ramp"],
     "forma: error: --input 3: mandelbrot has 0 image input(s), numbered from 0"),
])
def test_the_check_s_bad_input_is_one_line_and_exit_2_before_anything_starts(tmp_path, args,
                                                                             message):
    """A missing manifest and an --input index the plate lacks are the command line's
    mistakes, not failed rows: nothing is drawn (no page line, no table) before them."""
    r = forma("check", *args, "--out", str(tmp_path / "out"), cwd=ROOT)
    assert r.returncode == 2 and r.stderr == message + "\n", r.stderr
    assert r.stdout == "" and not (tmp_path / "out").exists()


def test_every_argument_of_every_command_says_what_it_is():
    """--help describes each argument and option, the positional ones too."""
    from forma.cli import build_parser
    sub = next(a for a in build_parser()._actions if a.choices and "port" in a.choices)
    bare = [f"{name} {a.option_strings[0] if a.option_strings else a.dest}"
            for name, p in sub.choices.items() for a in p._actions if not a.help]
    assert bare == []


def test_render_s_unknown_target_lists_every_target_it_renders(capsys):
    from forma.cli import main
    assert main(["render", "mandelbrot", "--target", "nuke", "-o", "x.png"]) == 2
    assert capsys.readouterr().err == ("forma: error: cannot render target 'nuke' (canonical, "
                                       "page, td, blink, wgsl)\n")
