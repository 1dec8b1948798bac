"""The variants the measurements render: a reference march past the declared ranges
(loop ceilings lifted), and the hit distance as the output. Every image here is
really rendered."""
from __future__ import annotations

import numpy as np
import pytest

from harness import render
from harness.stress import hit_mask
from harness.targets import TARGETS
from harness.variant import variant
from transpile.errors import FormaError

SIZE = (96, 77)
REFERENCE = {"p_relax": 0.25, "p_steps": 2400, "p_iter": 24}


def loop_bounds(plate, function: str) -> list[str]:
    body = plate.function(function).body
    return [line.strip() for line in plate.source.splitlines()[body.pos.line - 1:]
            if line.strip().startswith("for (")][:1]


def test_a_baked_value_past_the_ceiling_lifts_it_only_when_asked(bulb):
    lifted = variant(bulb, bake=REFERENCE, lift=True)
    kept = variant(bulb, bake=REFERENCE)
    assert loop_bounds(lifted, "bulb_march") == ["for (int i = 0; i < 2400; i++) {"]
    assert loop_bounds(kept, "bulb_march") == ["for (int i = 0; i < 192; i++) {"]
    # p_iter reaches its loop through a local (it = floor(p_iter + 0.5)): lifted too
    assert loop_bounds(lifted, "bulb_de") == ["for (int i = 0; i < 24; i++) {"]
    assert loop_bounds(kept, "bulb_de") == ["for (int i = 0; i < 16; i++) {"]
    assert {p.name for p in lifted.params} == {p.name for p in bulb.params} - set(REFERENCE)


def test_the_depth_variant_gives_the_hit_distance_on_every_path(bulb):
    colour, _ = render.render_canonical(bulb, bulb.defaults(), SIZE)
    depth = variant(bulb, depth="bulb_march")
    maps = {"canonical": render.render_canonical(depth, bulb.defaults(), SIZE)[0],
            "td": TARGETS["td"].render(depth, bulb.defaults(), SIZE)[0],
            "blink": TARGETS["blink"].render(depth, bulb.defaults(), SIZE)[0]}
    lit = hit_mask(colour, bulb.header["BACKGROUND"])
    bound = 2.0 ** (1.0 / 7.0)
    for path, m in maps.items():
        d = m[..., 0]
        assert np.array_equal(d, m[..., 1]) and np.array_equal(d, m[..., 2]), path
        assert np.all(d[~lit] == -1.0), path          # a miss is -1, exactly
        assert np.mean(lit != (d > 0)) < 0.002, path   # every lit pixel is a hit
        hits = d[d > 0]
        # inside the bounding sphere the camera sits 2.9 radii from
        assert hits.min() >= 1.9 * bound - 1e-3 and hits.max() <= 3.9 * bound + 1e-3, path
    both = (maps["canonical"][..., 0] > 0) & (maps["blink"][..., 0] > 0)
    rel = np.abs(maps["canonical"][..., 0] - maps["blink"][..., 0])[both] / maps["blink"][..., 0][both]
    assert np.median(rel) < 1e-5  # the same march in two float32 implementations


def test_the_reference_march_stops_closer_to_the_surface(bulb):
    """Quarter steps stop nearer the surface than the shipped 0.75, so shorter."""
    shipped = TARGETS["blink"].render(variant(bulb, depth="bulb_march"), bulb.defaults(),
                                      SIZE, double=True)[0][..., 0]
    ref = variant(bulb, bake=REFERENCE, lift=True, depth="bulb_march")
    fine = TARGETS["blink"].render(ref, bulb.defaults(), SIZE, double=True)[0][..., 0]
    both = (shipped > 0) & (fine > 0)
    assert both.mean() > 0.3
    assert np.mean(shipped[both] - fine[both]) > 0  # a sphere trace stops short


def test_a_depth_function_the_plate_lacks_is_an_error(bulb):
    with pytest.raises(FormaError, match="not a function of the plate"):
        variant(bulb, depth="bulb_nothing")
    with pytest.raises(FormaError, match="never calls 'bulb_de'"):
        variant(bulb, depth="bulb_de")
