"""Mutation testing (harness/mutants.py, forma check --mutants): mutants made on the
tree, and the share of them the check catches. Every image here was really rendered."""
from __future__ import annotations

from conftest import ROOT

from forma.cli import main
from harness import mutants
from harness.check import Checker, thresholds
from harness.targets import TARGETS
from transpile.plate import load_plate
from transpile.writer import Writer

WORLEY = ROOT / "shaders" / "worley.glsl"


def test_a_mutant_changes_one_site_of_a_copy():
    plate = load_plate(WORLEY)
    before = Writer().unit(plate.unit)
    every = mutants.sites(plate)
    assert {s.kind for s in every} >= {"operator", "constant", "statement"}
    for site in every[:12]:
        wrong = mutants.mutate(plate, site)
        assert wrong.source != before and wrong.unit is not plate.unit
        # one change: the printed tree differs from the plate's in one line
        changed = [a for a, b in zip(before.splitlines(), wrong.source.splitlines()) if a != b]
        assert len(changed) == 1 or site.kind == "statement", (site, changed)
    assert Writer().unit(plate.unit) == before  # the plate itself is untouched


def test_no_mutant_touches_a_loop_header_or_the_kit():
    plate = load_plate(ROOT / "shaders" / "sdf_scene.glsl")  # has while loops
    lines = plate.source.splitlines()
    for site in mutants.sites(plate):
        text = lines[site.line - 1].strip()
        assert not text.startswith(("while", "for", "} while")), site
        assert not any(a <= site.line <= b for a, b in plate.kit_lines), site


def test_the_check_catches_the_mutants_of_a_small_plate(tmp_path):
    plate = load_plate(WORLEY)
    checker = Checker(tmp_path, quiet=True)
    chosen = [TARGETS[n] for n in ("td", "blink", "wgsl")]
    tallies = mutants.run(checker, plate, chosen, 5, 7, thresholds(plate))
    for name, tally in tallies.items():
        assert tally.judged + tally.equivalent == 5, name
        assert tally.judged >= 3 and tally.share >= 95.0, tally.line(name)


def test_check_mutants_reports_a_share_per_target(tmp_path, capsys):
    assert main(["check", str(WORLEY), "--target", "td", "--mutants", "3", "--seed", "2",
                 "--out", str(tmp_path)]) == 0
    out = capsys.readouterr().out
    assert "mutants of worley (3 asked, seed 2):" in out
    assert "td     caught 100.0 % of" in out
