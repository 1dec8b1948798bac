"""Map-level checks of PL. 148, as the seed ran them: on the mathematics in float64,
not on a picture. The triplex power (harness/bulbmodel.py) is written from the plate's own formula
(de Moivre on the azimuth pair and the elevation pair), independently of its GLSL."""
from __future__ import annotations

import numpy as np
import pytest

from harness.bulbmodel import triplex_pow

RNG = np.random.default_rng(148)


@pytest.mark.parametrize("n", [2, 3, 5, 8, 12])
def test_the_triplex_power_multiplies_lengths_exactly(n):
    v = RNG.normal(size=(40_000, 3)) * RNG.uniform(0.1, 1.5, size=(40_000, 1))
    got = np.linalg.norm(triplex_pow(v, n), axis=-1)
    want = np.linalg.norm(v, axis=-1) ** n
    assert np.max(np.abs(got - want) / want) <= 1e-14  # the seed measured 5.2e-15


@pytest.mark.parametrize("n", [2, 3, 8, 12])
def test_the_equatorial_plane_is_invariant(n):
    c = np.concatenate([RNG.uniform(-1.5, 1.5, size=(50_000, 2)), np.zeros((50_000, 1))], axis=1)
    v = np.zeros_like(c)
    live = np.ones(len(c), dtype=bool)
    for _ in range(16):  # the plate's ceiling; an escaped orbit stops, as it does there
        v[live] = triplex_pow(v[live], n) + c[live]
        assert np.all(v[live, 2] == 0.0)  # zero, not small
        live &= np.linalg.norm(v, axis=-1) <= 4.0


@pytest.mark.parametrize("n", [2, 3, 8, 12])
def test_on_the_plane_the_orbit_is_the_complex_multibrot(n):
    """Escape counts of the triplex orbit against an independently written z ↦ zⁿ + c."""
    pts = 50_000
    c3 = np.concatenate([RNG.uniform(-1.6, 1.6, size=(pts, 2)), np.zeros((pts, 1))], axis=1)
    cz = c3[:, 0] + 1j * c3[:, 1]
    v, z = np.zeros_like(c3), np.zeros_like(cz)
    esc_v = np.full(pts, -1)
    esc_z = np.full(pts, -1)
    for k in range(24):
        live_v, live_z = esc_v < 0, esc_z < 0
        v[live_v] = triplex_pow(v[live_v], n) + c3[live_v]
        z[live_z] = z[live_z] ** n + cz[live_z]
        esc_v[live_v & (np.linalg.norm(v, axis=-1) > 4.0)] = k
        esc_z[live_z & (np.abs(z) > 4.0)] = k
    assert np.count_nonzero(esc_v != esc_z) == 0
    assert 0.05 < np.mean(esc_v >= 0) < 0.95  # both kinds of point were tried


def test_the_estimate_is_finite_on_the_axis_and_at_the_origin(bulb):
    """The plate's own bulb_de, compiled on GL, at the two degenerate directions its
    guards handle: rho = 0 (the polar axis) and r = 0 (the origin)."""
    from harness.gl import ES_VERTEX, context
    from transpile import ast as A
    from transpile.writer import Writer
    de = Writer().unit(A.Unit([bulb.function("bulb_de")]))
    probe = ("#version 300 es\nprecision highp float;\nuniform float p_power;\n"
             "uniform float p_iter;\n" + de + "\nout vec4 o;\nvoid main(){\n    float tr;\n"
             "    float z = (floor(gl_FragCoord.x) - 16.0) / 8.0;\n"
             "    o = vec4(bulb_de(vec3(0.0, 0.0, z), tr), tr, bulb_de(vec3(0.0), tr), tr);\n}\n")
    for n in (2, 8, 12):
        img, _ = context().render(ES_VERTEX, probe, (33, 1), {"p_power": float(n), "p_iter": 12.0},
                                  what="bulb_de probe")
        assert np.isfinite(img).all(), n
        axis = img[0, :, 0]
        assert np.all(axis >= 0) and img[0, 16, 0] == 0.0  # z = 0 is the origin: inside
        assert axis[0] > 0 and axis[-1] > 0   # z = +-2 lies outside the solid
        assert np.all(img[0, :, 2] == 0.0)    # the origin: an orbit that stays at 0
