"""The program generator (harness/progen.py), the differential runner
(harness/difftest.py) and the reducer (harness/reduce.py). scripts/difftest.py runs
thousands; these are a few, fast."""
from __future__ import annotations

import pytest

from harness import difftest, reduce
from harness.progen import generate, program
from transpile import glslang
from transpile.backends import td
from transpile.plate import load_plate

SEED = 5


def test_a_seed_and_index_are_always_the_same_program():
    texts = [program(SEED, k) for k in range(4)]
    assert texts == [program(SEED, k) for k in range(4)]
    assert len(set(texts)) == 4  # and programs of one seed differ


@pytest.mark.parametrize("k", range(12))
def test_every_generated_program_is_valid_glsl_and_passes_our_front_end(tmp_path, k):
    text = program(SEED, k)
    path = tmp_path / f"gen_{k}.glsl"
    path.write_text(text, encoding="utf-8")
    glslang.check_es(text, str(path))
    plate = load_plate(path)
    assert plate.function("plate") is not None


def test_the_generator_covers_the_language():
    seen = set()
    for k in range(200):  # generating only: aliased arguments are the rarest
        seen |= generate(SEED, k)[1]
    wanted = {"for", "while", "do-while", "switch", "fall-through", "break", "continue",
              "?:", "struct", "local array", "const array", "call", "aliased args",
              "++/-- in expr", "compound assignment", "shift", "bitop", "int/", "int%",
              "mat*vec", "swizzle", "call in loop condition", "&&", "||", "dynamic index",
              "sin", "floor", "fract", "int(float)", "floatBitsToUint", "early return",
              "modf", "faceforward", "packHalf2x16", "isnan", "isinf", "not", "float[n] x", "dot(float)",
              "nested swizzle lvalue", "nested swizzle out", "two outs on one variable",
              "precision on a return"}
    assert wanted <= seen, sorted(wanted - seen)


def test_no_program_has_a_constructor_the_reference_itself_builds_wrong(tmp_path):
    """mat4x2(s) is folded wrong by Mesa 22.3.6 (progen_expr.REFERENCE_WRONG): the
    generator spells it column by column, and still builds mat4x2 that way."""
    from transpile import ast as A
    from harness.progen_expr import REFERENCE_WRONG
    spelled = 0
    for k in range(60):
        path = tmp_path / f"gen_{k}.glsl"
        path.write_text(program(SEED, k), encoding="utf-8")
        for fn in load_plate(path).unit.decls:
            for n in fn.walk():
                if isinstance(n, A.Call) and n.name in REFERENCE_WRONG:
                    assert len(n.args) > 1, f"program {k}: {n.name} of one argument"
                    spelled += 1
    assert spelled  # the generator still makes them


def test_a_switched_off_feature_is_one_literal_changed_on_the_tree(tmp_path):
    k = next(k for k in range(60) if "const bool F_" in program(SEED, k))
    plate = difftest.load_text(program(SEED, k), "gen", tmp_path)
    off = difftest.source_without(plate, frozenset(f.key for f in plate.features))
    for f in plate.features:
        assert f"const bool {f.name} = false;" in off and f"const bool {f.name} = true;" not in off
    assert off.count("true") == plate.source.count("true") - len(plate.features)


def miscompile_plus(monkeypatch):
    """TD's writer prints one `+` of each sum as `-`: a silent miscompile to find."""
    real = td.TDWriter.expr_Binary

    def wrong(self, e):
        text = real(self, e)
        return text.replace(" + ", " - ", 1) if e.op == "+" else text
    monkeypatch.setattr(td.TDWriter, "expr_Binary", wrong)


def test_the_runner_and_reducer_catch_and_shrink_an_injected_miscompile(monkeypatch, tmp_path):
    miscompile_plus(monkeypatch)
    plates = (difftest.load_text(program(SEED, k), f"gen_{k}", tmp_path) for k in range(8))
    plate = next(p for p in plates if difftest.judge(p, "td", "plain").cls == "differs")

    def fails(p):
        return difftest.judge(p, "td", "plain").cls == "differs"
    small = reduce.Reducer(fails, budget=150).reduce(plate)
    assert fails(small)
    body = reduce.text_of(small).split("vec3 plate(vec2 uv) {")[1].split("\n}")[0]
    assert len([line for line in body.splitlines() if line.strip()]) <= 4, body
    assert reduce.size(small) < reduce.size(plate) / 4
    monkeypatch.undo()
    assert difftest.judge(small, "td", "plain").cls == "ok"  # the back end's, not the plate's


def test_a_short_differential_run_finds_no_bug():
    """Every port of a few dozen programs is right or refused by name."""
    runs = [difftest.run(12, SEED, targets=("td",), variants="rotate"),
            difftest.run(2, SEED, start=12, targets=("blink", "wgsl"), variants="rotate")]
    bugs = [b for r in runs for b in r.bugs()]
    assert sum(r.programs for r in runs) == 14
    assert not bugs, "\n".join(f"seed {SEED} program {b.k}: {b.target}/{b.variant} "
                               f"{b.outcome.cls}: {b.outcome.reason[:200]}" for b in bugs)


def test_the_reducer_never_touches_what_keeps_a_program_defined(tmp_path):
    """No loop may lose its counter step or condition, no divisor or index its guard."""
    from transpile import ast as A
    k = next(k for k in range(60) if "while (" in program(SEED, k) and " / ((" in program(SEED, k))
    plate = difftest.load_text(program(SEED, k), "gen", tmp_path)
    loops = [s for fn in reduce.own_functions(plate.unit, plate) for s in fn.walk()
             if isinstance(s, (A.While, A.DoWhile))]
    steps = {id(s.body.stmts[0]) for s in loops}
    assert steps and not steps & {id(s) for _, s in reduce.slots(plate)}
    replaceable = {id(e) for *_, e in reduce.exprs(plate.unit, plate)}
    for n in plate.unit.walk():
        if isinstance(n, (A.While, A.DoWhile)):
            assert not {id(x) for x in n.cond.walk()} & replaceable
            assert not {id(x) for x in n.body.stmts[0].walk()} & replaceable
        if isinstance(n, A.Binary) and n.op in ("/", "%", "<<", ">>"):
            assert not {id(x) for x in n.right.walk()} & replaceable
        if isinstance(n, A.Index):
            assert not {id(x) for x in n.index.walk()} & replaceable


def test_two_out_arguments_of_one_variable_share_no_component():
    """progen's apart(): the places two out/inout arguments may be, and may not."""
    import random
    from harness.progen_expr import Gen, Var
    g = Gen(random.Random(0))
    v = Var("v", "vec4")
    nested = g.swizzled("v", "zyx.yz", "yx", "f", v)[0]
    plain = g.swizzled("v", "wz", "wz", "f", v)[0]
    assert g.nested(nested) and not g.nested(plain)
    x = g.swizzled("v", "x", "x", "f", v)[0]
    assert g.apart(nested, plain) and g.apart(x, plain) and not g.apart(x, nested)
    assert g.apart("a[0]", "a[1]") and g.apart("s.a", "s.c")
    assert g.apart("g1", "g10.x") and g.apart("v.x", "w.x")
    assert not g.apart(nested, "v.x") and not g.apart(nested, "v")
    assert not g.apart("s", "s.c") and not g.apart("a[1].c", "a[1]") and not g.apart("v", "v")
