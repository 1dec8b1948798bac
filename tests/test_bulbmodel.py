"""The numpy model of PL. 148 is the plate: held to the Blink kernel's own float64
render, ray for ray, before any study is made with it."""
from __future__ import annotations

import numpy as np
import pytest

from harness import bulbmodel as M
from harness.targets import TARGETS
from harness.variant import variant

SIZE = (80, 64)


@pytest.mark.parametrize("values", [{}, {"p_power": 3.0, "p_elev": 90.0}, {"p_relax": 0.5, "p_iter": 6.0}])
def test_the_model_marches_as_the_kernel_does(bulb, values):
    v = dict(bulb.defaults(), **values)
    depth = variant(bulb, depth="bulb_march")
    kernel = TARGETS["blink"].render(depth, v, SIZE, double=True)[0][..., 0].reshape(-1)
    n = int(v["p_power"])
    rays = M.camera(n, v["p_elev"], v["p_az"], SIZE)
    m = M.march(rays.ro, rays.rd, n, int(v["p_iter"]), int(v["p_steps"]), v["p_relax"], rays.pxa)
    assert np.array_equal(m.hit > 0, kernel > 0)
    both = m.hit > 0
    assert both.mean() > 0.1
    # the kernel writes float32, so agreement is to its rounding
    assert np.max(np.abs(m.hit[both] - kernel[both]) / m.hit[both]) < 1e-6


def test_a_step_through_the_solid_is_caught_and_one_outside_is_not():
    starts = np.array([[-1.5, 0.0, 0.0], [0.0, 2.0, 0.5]])
    dirs = np.array([[1.0, 0.0, 0.0], [1.0, 0.0, 0.0]])
    steps = [(starts, dirs, np.array([3.0, 0.5]))]
    assert M.penetrating(steps, 8) == (1, 2)
    assert M.member(np.zeros((1, 3)), 8)[0] and not M.member(np.array([[1.5, 0, 0]]), 8)[0]


def test_the_containment_radius_contains_and_is_reached():
    radius, missed = M.containment(8, rays=600)
    assert missed == 0 and 0.95 < radius <= 1.0
    radius2, _ = M.containment(2, rays=600)
    assert radius2 < radius  # the triplex squaring sits well inside its bound


def test_the_estimate_is_zero_inside_and_grows_outside():
    d = M.estimate(np.array([[0.0, 0.0, 0.0], [0.5, 0.0, 0.0], [1.5, 0.0, 0.0], [3.0, 0.0, 0.0]]), 8, 12)
    assert d[0] == pytest.approx(0.0, abs=1e-6) and d[1] < 1e-3
    assert 0 < d[2] < d[3]
