"""Map-level checks of PL. 148, as the seed ran them: on the mathematics in float64,
not on a picture. The triplex power here is written from the plate's own formula
(de Moivre on the azimuth pair and the elevation pair), independently of its GLSL."""
from __future__ import annotations

import numpy as np
import pytest

RNG = np.random.default_rng(148)


def triplex_pow(v: np.ndarray, n: int) -> np.ndarray:
    """vⁿ = rⁿ(cos nθ·cos nφ, sin nθ·cos nφ, −sin nφ), with the cosines and sines of θ and
    φ taken as (x, y)/ρ and (ρ, z)/r, as the plate does, and the n-fold angles by n
    complex multiplications."""
    x, y, z = v[..., 0], v[..., 1], v[..., 2]
    rho = np.hypot(x, y)
    r = np.sqrt(x * x + y * y + z * z)
    axis = (rho == 0).astype(float)
    orig = (r == 0).astype(float)
    az = (x + axis + 1j * y) / (rho + axis)
    el = (rho + 1j * z) / (r + orig)
    a, e = np.ones_like(az), np.ones_like(el)
    for _ in range(n):
        a, e = a * az, e * el
    rn = r ** n
    return np.stack([rn * a.real * e.real, rn * a.imag * e.real, -rn * e.imag], axis=-1)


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
