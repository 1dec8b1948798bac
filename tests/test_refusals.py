"""A target that refuses a plate by name is an outcome of its own, committed beside the
ports as PLATE<ext>.refused and held by forma check like a port; and a multipass
chain's pass plates port, and are checked, the one way whichever command reaches them
(transpile/backends/refusal.py, transpile/multipass.py headers)."""
from __future__ import annotations

import json

import pytest
from conftest import ROOT

from forma.cli import main
from transpile import project

EXPORTS = ROOT / "tests" / "multipass"
WALL = "float wall = 1.0 - smoothstep(0.0, p_wall, edge);"
AA_WALL = "float wall = 1.0 - smoothstep(0.0, p_wall + fwidth(edge), edge);"
FWIDTH = "the GLSL builtin fwidth() cannot be carried to Blink"
STATIC = "blink,nk,nukesetup,tdsetup"  # the rows that render nothing: a cheap check
SIX = (".td.glsl", ".td.py", ".blink", ".nk", ".nuke.py", ".wgsl")


@pytest.fixture
def folder(tmp_path, monkeypatch):
    """A `forma init` project, the working directory; the active project put back after."""
    before = list(project._ACTIVE)
    monkeypatch.chdir(tmp_path)
    assert main(["init"]) == 0
    yield tmp_path
    project._ACTIVE[:] = before


def run(capsys, *argv):
    status = main(list(argv))
    out, err = capsys.readouterr()
    return status, out, err


def plate_from_worley(folder, name: str, old: str, new: str, number: int):
    """shaders/NAME.glsl: the example plate with `old` made `new`; (path, line of `new`)."""
    text = (folder / "shaders" / "worley.glsl").read_text(encoding="utf-8")
    assert old in text
    text = text.replace(old, new).replace('"PLATE": 151', f'"PLATE": {number}')
    path = folder / "shaders" / f"{name}.glsl"
    path.write_text(text, encoding="utf-8")
    line = next(i for i, l in enumerate(text.splitlines(), 1) if new.split("\n")[0] in l)
    return path, line


def rows(capsys, *argv):
    status, out, err = run(capsys, "check", *argv, "--json", "-j", "1")
    return status, json.loads(out), err


def test_a_refused_target_leaves_its_record_and_every_other_port_is_written(folder, capsys):
    _, line = plate_from_worley(folder, "aa", WALL, AA_WALL, 152)
    col = AA_WALL.index("fwidth") + 1 + 4  # the plate indents it 4 spaces
    status, out, err = run(capsys, "port")
    assert status == 0, err
    ports = folder / "ports"
    want = f"shaders/aa.glsl:{line}:{col}: error: {FWIDTH}"
    assert (ports / "aa.blink.refused").read_text(encoding="utf-8") == want + "\n"
    # the family follows its kernel: no .blink, .nk or Nuke script, and no record of theirs
    assert sorted(p.name for p in ports.glob("aa.*")) == \
        ["aa.blink.refused", "aa.td.glsl", "aa.td.py", "aa.wgsl"]
    assert all((ports / f"worley{ext}").is_file() for ext in SIX)  # the other plate whole
    assert f"blink, nk, nukesetup refused (recorded in {ports / 'aa.blink.refused'}): {want}" in err
    assert "9 ports: 9 written, 0 already as emitted; 1 refused by name" in out
    # again: nothing changes, the same note
    status, out, err2 = run(capsys, "port")
    assert status == 0 and "9 ports: 0 written, 9 already as emitted" in out and err2 == err
    # forma check: the recorded refusal is a verdict that passes, on every file of the family
    status, got, err = rows(capsys, "aa", "--target", STATIC)
    assert status == 0, err
    assert [(r["target"], r["verdict"], r["note"]) for r in got] == \
        [(t, "refused", want) for t in ("blink", "nk", "nukesetup")] + \
        [("tdsetup", "ok", "golden text, validates")]
    # a TD port of it still renders, and passes
    status, got, _ = rows(capsys, "aa", "--target", "td")
    assert status == 0 and len(got) > 2 and all(r["verdict"] == "ok" for r in got)


def fails(capsys, target: str, *words: str) -> str:
    status, got, _ = rows(capsys, "aa", "--target", target)
    assert status == 1 and [r["verdict"] for r in got] == ["FAIL"], got
    assert all(w in got[0]["note"] for w in words), got[0]["note"]
    return got[0]["note"]


def test_check_fails_a_refusal_that_changed_went_missing_or_no_longer_holds(folder, capsys):
    path, _ = plate_from_worley(folder, "aa", WALL, AA_WALL, 152)
    assert run(capsys, "port")[0] == 0
    ports = folder / "ports"
    record = ports / "aa.blink.refused"
    good = record.read_text(encoding="utf-8")
    assert rows(capsys, "aa", "--target", "nk")[0] == 0  # and its verdict is cached now
    record.write_text(good.replace("Blink", "Nuke"), encoding="utf-8")  # another refusal
    fails(capsys, "nk", "is not the refusal forma gives now", f"+{good.strip()}")
    record.unlink()
    fails(capsys, "blink", f"{record} is missing: {good.strip()}", "forma port")
    record.write_text(good, encoding="utf-8")
    (ports / "aa.nuke.py").write_text("# an old port\n", encoding="utf-8")  # a stale port
    fails(capsys, "nukesetup", f"{ports / 'aa.nuke.py'} is left from a port", "remove it")
    status, _, err = run(capsys, "port", "aa")  # port names it, removes nothing
    assert status == 0 and f"{ports / 'aa.nuke.py'} left from a port" in err
    (ports / "aa.nuke.py").unlink()
    assert rows(capsys, "aa", "--target", "nukesetup")[0] == 0
    # the plate no longer uses fwidth: Blink ports it, and the record is stale
    path.write_text(path.read_text(encoding="utf-8").replace(AA_WALL, WALL), encoding="utf-8")
    fails(capsys, "blink", f"{record} records a refusal, but blink ports aa now", "remove")
    status, out, err = run(capsys, "port", "aa")
    assert status == 0 and (ports / "aa.blink").is_file() and (ports / "aa.nk").is_file()
    assert f"note: {record} is left from a refusal, but blink ports aa now: remove it" in err
    fails(capsys, "nk", "records a refusal")  # until it is removed
    record.unlink()
    status, got, _ = rows(capsys, "aa", "--target", STATIC)
    assert status == 0 and {r["verdict"] for r in got} == {"ok"}


@pytest.mark.parametrize("name, files, record, message", [
    # TD keeps `precise`, and WGSL (a reserved word): their families refused, Blink's ported
    ("precise", ["worley.td.glsl.refused", "worley.blink", "worley.nk", "worley.nuke.py",
                 "worley.wgsl.refused"], "worley.td.glsl.refused",
     "param 'precise' is a name TouchDesigner keeps"),
    # Blink keeps its helpers' forma_ names (and WGSL its own): the kernel, the .nk and the
    # Nuke script refused under one record, TD's ported
    ("forma_wall", ["worley.td.glsl", "worley.td.py", "worley.blink.refused",
                    "worley.wgsl.refused"], "worley.blink.refused",
     "param 'forma_wall' is a name Blink keeps"),
])
def test_a_name_a_target_keeps_is_that_target_s_refusal_at_the_param(folder, capsys, name,
                                                                     files, record, message):
    text = (folder / "shaders" / "worley.glsl").read_text(encoding="utf-8")
    (folder / "shaders" / "worley.glsl").write_text(text.replace("p_wall", name),
                                                    encoding="utf-8")
    status, _, err = run(capsys, "port")
    assert status == 0, err
    ports = folder / "ports"
    assert sorted(p.name for p in ports.iterdir()) == sorted(files)
    line = next(i for i, l in enumerate(text.splitlines(), 1) if "uniform float p_wall" in l)
    record = (ports / record).read_text(encoding="utf-8")
    assert record.startswith(f"shaders/worley.glsl:{line}:") and message in record


def test_a_load_error_or_a_port_that_fails_validation_still_writes_nothing(folder, capsys,
                                                                          monkeypatch):
    plate_from_worley(folder, "aa", WALL, AA_WALL, 152)
    bad, line = plate_from_worley(folder, "bad", WALL, "float wall = 1.0 - ;", 153)
    status, _, err = run(capsys, "port")
    assert status == 2 and err.startswith(f"{bad}:{line}:") and "error:" in err.splitlines()[0]
    assert not (folder / "ports").exists()
    bad.unlink()
    from harness.targets import Target
    from transpile.errors import FormaError
    real = Target.validate

    def invalid(self, text, file, plate):
        if self.name == "wgsl" and plate.name == "worley":
            raise FormaError("naga says no", file)
        return real(self, text, file, plate)
    monkeypatch.setattr(Target, "validate", invalid)
    status, _, err = run(capsys, "port")
    assert status == 2 and "worley.wgsl: error: naga says no" in err
    assert not (folder / "ports").exists()


def test_an_option_naming_no_param_is_no_refusal_but_an_error(folder, capsys):
    plate_from_worley(folder, "aa", WALL, AA_WALL, 152)
    status, _, err = run(capsys, "port", "--bake", "p_nope=1", "--out", "special")
    assert status == 2 and "has no param 'p_nope'" in err and not (folder / "special").exists()
    # a specialised port's refusal is recorded where it is written, and checked as a verdict
    status, _, err = run(capsys, "port", "aa", "--live", "p_wall", "--out", "special")
    assert status == 0 and (folder / "special" / "aa.blink.refused").is_file()
    status, got, _ = rows(capsys, "aa", "--live", "p_wall", "--ports", "special",
                          "--target", "blink")
    assert status == 0 and [r["verdict"] for r in got] == ["refused"]


def imported(folder, capsys, export: str, name: str):
    status, _, err = run(capsys, "import", "shadertoy", str(EXPORTS / f"{export}.json"), "-o",
                         f"shaders/{name}.passes.json", "--licence", "CC0-1.0")
    assert status == 0, err


def test_a_chain_s_passes_port_one_way_whichever_command_reaches_them(folder, capsys, tmp_path):
    (folder / "shaders" / "worley.glsl").unlink()
    imported(folder, capsys, "trail", "feedback")
    ports = folder / "ports"
    status, out, err = run(capsys, "port")  # no plate named: every plate and every chain
    assert status == 0, err
    made = {p.name: p.read_bytes() for p in ports.iterdir()}
    assert "feedback.passes.td.py" in made  # the chain's own network too
    assert made["feedback_buffer_a.wgsl"].decode().startswith(
        "// FORMA multipass feedback (feedback.passes.json): pass 1 of 2, buffer_a\n")
    for argv in (["port", "shaders/feedback.passes.json"], ["port", "feedback_image"], ["port"]):
        status, out, _ = run(capsys, *argv)
        assert status == 0 and " 0 written" in out, (argv, out)
    assert {p.name: p.read_bytes() for p in ports.iterdir()} == made
    # the chain's command into a folder of its own writes the same bytes
    assert run(capsys, "port", "shaders/feedback.passes.json", "--out", str(tmp_path / "o"))[0] == 0
    assert {p.name: p.read_bytes() for p in (tmp_path / "o").iterdir()} == made
    # forma check, none named: each pass's static rows once, its renders the chain's
    status, got, err = rows(capsys, "--target", "tdsetup,wgsl")
    assert status == 0, err
    assert [(r["plate"], r["target"], r["tuple"]) for r in got] == [
        ("feedback_buffer_a", "tdsetup", "static"), ("feedback_buffer_a", "wgsl", "static"),
        ("feedback_image", "tdsetup", "static"), ("feedback_image", "wgsl", "static"),
        ("feedback.passes.json", "tdsetup", "static")] + [  # the chain's own network
        ("feedback.passes.json", "wgsl", f"{p} t={t}") for t in ("0", "0.25")
        for p in ("buffer_a", "image")]
    assert all(r["verdict"] == "ok" for r in got)
    # a pass plate named alone is checked whole, under the same header
    status, got, _ = rows(capsys, "feedback_image", "--target", "wgsl")
    assert status == 0 and len(got) > 1 and got[0]["note"] == "golden text, validates"
    # its header stripped, as plain forma port used to: the golden row fails
    wgsl = ports / "feedback_image.wgsl"
    wgsl.write_text(wgsl.read_text(encoding="utf-8").split("\n", 3)[3], encoding="utf-8")
    status, got, _ = rows(capsys, "--target", "wgsl")
    assert status == 1 and [(r["plate"], r["tuple"]) for r in got if r["verdict"] != "ok"] == \
        [("feedback_image", "golden")]


def test_a_pass_a_target_refuses_leaves_no_chain_of_it_and_checks_as_refused(folder, capsys):
    (folder / "shaders" / "worley.glsl").unlink()
    imported(folder, capsys, "blur", "blur")
    image = folder / "shaders" / "blur_image.glsl"
    old = "fragColor = vec4(sum / 25.0, 1.0);"
    text = image.read_text(encoding="utf-8")
    assert old in text
    image.write_text(text.replace(old, "fragColor = vec4(sum / 25.0 + fwidth(px.x), 1.0);"),
                     encoding="utf-8")
    status, out, err = run(capsys, "port")
    assert status == 0, err
    names = {p.name for p in (folder / "ports").iterdir()}
    assert "blur_image.blink.refused" in names and "blur.passes.td.py" in names
    assert not names & {"blur_image.blink", "blur.passes.nk", "blur.passes.nuke.py"}
    assert "note: no Nuke chain: pass image's port is refused: shaders/blur_image.glsl:" in err
    status, got, err = rows(capsys, "--target", "blink,nk")
    assert status == 0, err
    assert [(r["plate"], r["target"], r["verdict"]) for r in got] == [
        ("blur_buffer_a", "blink", "ok"), ("blur_buffer_a", "nk", "ok"),
        ("blur_image", "blink", "refused"), ("blur_image", "nk", "refused"),
        ("blur.passes.json", "nk", "refused"), ("blur.passes.json", "blink", "refused")]
    assert got[-2]["note"].startswith("no Nuke chain: pass image's port is refused")
    assert FWIDTH in got[-1]["note"] and got[-1]["tuple"] == "image"


def own_row(r: dict) -> bool:
    """A row of the chain's own files: a named chain's check (multipass.check's rows) or
    one in a check of everything (a Row of the manifest)."""
    return r["plate"] in ("blur", "blur.passes.json") and "static" in (r.get("pass"),
                                                                        r.get("tuple"))


def test_a_chain_s_own_files_are_held_to_what_forma_port_writes(folder, capsys):
    """The TD network and the Nuke chain beside a chain's passes' ports fail a check,
    named or not, where they are stale or missing, as a plate's port does (a stale .nk
    passed every check before)."""
    (folder / "shaders" / "worley.glsl").unlink()
    imported(folder, capsys, "blur", "blur")
    assert run(capsys, "port")[0] == 0
    nk, network = folder / "ports" / "blur.passes.nk", folder / "ports" / "blur.passes.td.py"
    own = "tdsetup,nk,nukesetup"
    for argv in ([], ["shaders/blur.passes.json"]):
        status, got, err = rows(capsys, *argv, "--target", own)
        mine = [(r["target"], r["verdict"]) for r in got if own_row(r)]
        assert status == 0 and mine == [("nk", "ok"), ("nukesetup", "ok"), ("tdsetup", "ok")], \
            (argv, got, err)
    nk.write_text(nk.read_text(encoding="utf-8") + "# edited by hand\n", encoding="utf-8")
    network.unlink()
    for argv in ([], ["shaders/blur.passes.json"]):
        status, got, _ = rows(capsys, *argv, "--target", own)
        bad = {r["target"]: r["note"] for r in got if r["verdict"] != "ok"}
        assert status == 1 and sorted(bad) == ["nk", "tdsetup"], (argv, got)
        assert all(own_row(r) for r in got if r["verdict"] != "ok")
        assert "is not what forma emits now" in bad["nk"] and "+# edited by hand" not in \
            bad["nk"] and "-# edited by hand" in bad["nk"]
        assert "blur.passes.td.py is missing (run 'forma port " in bad["tdsetup"] and \
            bad["tdsetup"].endswith("shaders/blur.passes.json')")
    # a pass Blink refuses now: the Nuke chain of the earlier port is left, not refused
    assert run(capsys, "port")[0] == 0
    image = folder / "shaders" / "blur_image.glsl"
    old = "fragColor = vec4(sum / 25.0, 1.0);"
    image.write_text(image.read_text(encoding="utf-8").replace(
        old, "fragColor = vec4(sum / 25.0 + fwidth(px.x), 1.0);"), encoding="utf-8")
    status, _, err = run(capsys, "port")
    assert status == 0 and "ports/blur.passes.nk, " in err and "blur.passes.nuke.py left " \
        "from an earlier port: remove them" in err, err
    for argv in ([], ["shaders/blur.passes.json"]):
        status, got, _ = rows(capsys, *argv, "--target", own)
        bad = {r["target"]: r["note"] for r in got if own_row(r) and r["verdict"] != "ok"}
        assert status == 1 and sorted(bad) == ["nk", "nukesetup"], (argv, got)
        assert "blur.passes.nk is left from an earlier port: remove it (no Nuke chain: pass " \
            "image's port is refused" in bad["nk"]
    nk.unlink()
    (folder / "ports" / "blur.passes.nuke.py").unlink()
    status, got, _ = rows(capsys, "shaders/blur.passes.json", "--target", own)
    assert [(r["target"], r["verdict"]) for r in got if own_row(r)] == [
        ("nk", "refused"), ("nukesetup", "refused"), ("tdsetup", "ok")], got


def test_a_manifest_that_does_not_load_is_one_located_error_for_port_and_a_row_for_check(
        folder, capsys):
    (folder / "shaders" / "worley.glsl").unlink()
    imported(folder, capsys, "trail", "feedback")
    manifest = folder / "shaders" / "feedback.passes.json"
    manifest.write_text(manifest.read_text(encoding="utf-8").replace('"FPS": 60', '"FPS": 0'),
                        encoding="utf-8")
    status, _, err = run(capsys, "port")
    assert status == 2 and err.startswith(f"{manifest}:") and len(err.splitlines()) <= 3
    assert not (folder / "ports").exists()
    status, got, _ = rows(capsys, "--target", "tdsetup,wgsl")
    assert status == 1 and [r for r in got if r["tuple"] == "load"][0]["plate"] == \
        "feedback.passes.json"
    status, _, err = run(capsys, "check", "feedback_image", "shaders/feedback.passes.json")
    assert status == 2 and "not both" in err
