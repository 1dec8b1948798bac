"""PL. 148 written again in numpy float64, from the plate's formulae, for the studies a
render cannot make: penetration (every march step subdivided and tested for membership
of the set), containment (rays marched inward from a far sphere) and estimates a ray.

It mirrors shaders/mandelbulb.glsl step for step (the estimate, the bounding sphere,
the march, its tolerance), and tests/test_bulbmodel.py holds it to the Blink kernel's
own float64 render, so a study made with it is a study of the plate.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

DEG = 0.017453292519943295
HTAN = 0.4142135623730951   # tan of half the 45 degree field
BAILOUT = 4.0


def triplex_pow(v: np.ndarray, n: int) -> np.ndarray:
    """vⁿ = rⁿ(cos nθ·cos nφ, sin nθ·cos nφ, −sin nφ), with the cosines and sines of θ and
    φ taken as (x, y)/ρ and (ρ, z)/r, as the plate does, and the n-fold angles by n
    complex multiplications."""
    x, y, z = v[..., 0], v[..., 1], v[..., 2]
    rho = np.hypot(x, y)
    r = np.sqrt(x * x + y * y + z * z)
    axis = (rho == 0).astype(v.dtype)
    orig = (r == 0).astype(v.dtype)
    az = (x + axis + 1j * y) / (rho + axis)
    el = (rho + 1j * z) / (r + orig)
    a, e = np.ones_like(az), np.ones_like(el)
    for _ in range(n):
        a, e = a * az, e * el
    rn = r ** n
    return np.stack([rn * a.real * e.real, rn * a.imag * e.real, -rn * e.imag], axis=-1)


def bound(n: int) -> float:
    """The containment radius: |c|^(n-1) > 2 sends the orbit away, as in the plane."""
    return 2.0 ** (1.0 / (n - 1.0))


def estimate(pos: np.ndarray, n: int, iters: int, parts: bool = False):
    """bulb_de: 0.5·r·ln r / dr after at most `iters` steps, each orbit stopping at r > 4.
    In the dtype of `pos` (float32 gives correctly rounded float32, a lower bound on a
    GPU's error). With `parts`, also the final r and dr."""
    v = pos.copy()
    dr = np.ones(len(pos), dtype=pos.dtype)
    r = np.linalg.norm(v, axis=-1)
    live = np.ones(len(pos), dtype=bool)
    for _ in range(iters):
        live &= r <= BAILOUT
        if not live.any():
            break
        vl, rl = v[live], r[live]
        orig = (rl == 0).astype(pos.dtype)
        rn = rl ** n
        dr[live] = n * (rn / (rl + orig)) * dr[live] + 1.0
        v[live] = triplex_pow(vl, n) + pos[live]
        r[live] = np.linalg.norm(v[live], axis=-1)
    d = 0.5 * r * np.log(np.maximum(r, 1.0000001)) / dr
    return (d, r, dr) if parts else d


def normal(pos: np.ndarray, e: np.ndarray, n: int, iters: int) -> np.ndarray:
    """bulb_normal: the central-difference gradient of the estimate, normalised."""
    g = np.empty_like(pos)
    for k in range(3):
        off = np.zeros_like(pos)
        off[:, k] = e
        g[:, k] = estimate(pos + off, n, iters) - estimate(pos - off, n, iters)
    return g / np.linalg.norm(g, axis=-1, keepdims=True)


def member(pos: np.ndarray, n: int, iters: int = 12) -> np.ndarray:
    """In the `iters`-iteration set: the orbit has not passed the bailout by then."""
    v = pos.copy()
    inside = np.ones(len(pos), dtype=bool)
    for _ in range(iters):
        idx = np.flatnonzero(inside)
        if not len(idx):
            break
        v[idx] = triplex_pow(v[idx], n) + pos[idx]
        inside[idx] = np.linalg.norm(v[idx], axis=-1) <= BAILOUT
    return inside


@dataclass
class Rays:
    ro: np.ndarray    # (3,) the eye
    rd: np.ndarray    # (N, 3) unit directions, the frame's rows top first
    pxa: float        # the pixel's angular size, for the march's tolerance
    shape: tuple


def camera(n: int, elev: float, az: float, size: tuple[int, int], framing: float = 2.9) -> Rays:
    """plate()'s eye and one ray through each pixel centre."""
    w, h = size
    dist = bound(n) * framing
    a, e = az * DEG, elev * DEG
    ro = dist * np.array([np.cos(e) * np.cos(a), np.cos(e) * np.sin(a), np.sin(e)])
    fw = -ro / dist
    rt = np.array([-np.sin(a), np.cos(a), 0.0])
    up = np.cross(rt, fw)
    u = (np.arange(w) + 0.5) / w
    v = (np.arange(h) + 0.5) / h
    sx, sy = np.meshgrid(u * 2.0 - 1.0, 1.0 - v * 2.0)
    rd = fw + rt * (sx[..., None] * HTAN * (w / h)) + up * (sy[..., None] * HTAN)
    rd /= np.linalg.norm(rd, axis=-1, keepdims=True)
    return Rays(ro, rd.reshape(-1, 3), 2.0 * HTAN / h, (h, w))


@dataclass
class March:
    hit: np.ndarray        # t at the hit, -1 elsewhere
    status: np.ndarray     # 0 missed the sphere, 1 hit, 2 left the sphere, 3 budget spent
    estimates: np.ndarray  # estimates each ray made
    steps: list            # with record: (start points, directions, lengths) per iteration


def march(ro: np.ndarray, rd: np.ndarray, n: int, iters: int, budget: int, relax: float,
          pxa: float | None, eps: float | None = None, record: bool = False) -> March:
    """bulb_march from where each ray enters the bounding sphere; `ro` is one eye or one
    origin a ray. Tolerance max(2e-6, 0.30·t·pxa), or a fixed `eps`."""
    m = len(rd)
    ro = np.broadcast_to(ro, (m, 3))
    b = bound(n)
    bq = np.einsum("ij,ij->i", ro, rd)
    disc = bq * bq - (np.einsum("ij,ij->i", ro, ro) - b * b)
    sq = np.sqrt(np.maximum(disc, 0.0))
    t0, t1 = np.maximum(0.0, -bq - sq), -bq + sq
    active = (disc > 0) & (t1 > 0)
    out = March(np.full(m, -1.0), np.where(active, 2, 0), np.zeros(m, dtype=int), [])
    tt = t0.copy()
    for _ in range(budget):
        idx = np.flatnonzero(active)
        if not len(idx):
            break
        d = estimate(ro[idx] + rd[idx] * tt[idx, None], n, iters)
        out.estimates[idx] += 1
        tol = eps if eps is not None else np.maximum(2.0e-6, 0.30 * tt[idx] * pxa)
        done = d < tol
        out.hit[idx[done]] = tt[idx[done]]
        out.status[idx[done]] = 1
        go = idx[~done]
        step = d[~done] * relax
        if record:
            out.steps.append((ro[go] + rd[go] * tt[go, None], rd[go], step))
        tt[go] += step
        active[idx[done]] = False
        active[go[tt[go] > t1[go]]] = False
    out.status[active] = 3
    return out


def penetrating(steps: list, n: int, parts: int = 24, iters: int = 12,
                chunk: int = 20_000) -> tuple[int, int]:
    """(steps that pass through the set, steps): each step cut into `parts`, each cut
    point tested for membership of the `iters`-iteration set."""
    starts = np.concatenate([s for s, _, _ in steps])
    dirs = np.concatenate([d for _, d, _ in steps])
    lengths = np.concatenate([l for _, _, l in steps])
    frac = np.arange(1, parts + 1) / parts
    through = 0
    for i in range(0, len(starts), chunk):
        s, d, l = starts[i:i + chunk], dirs[i:i + chunk], lengths[i:i + chunk]
        pts = s[:, None, :] + d[:, None, :] * (l[:, None] * frac)[..., None]
        inside = member(pts.reshape(-1, 3), n, iters).reshape(len(s), parts)
        through += int(inside.any(axis=1).sum())
    return through, len(starts)


def fibonacci_sphere(k: int) -> np.ndarray:
    i = np.arange(k) + 0.5
    z = 1.0 - 2.0 * i / k
    phi = np.pi * (3.0 - np.sqrt(5.0)) * i
    rho = np.sqrt(1.0 - z * z)
    return np.stack([rho * np.cos(phi), rho * np.sin(phi), z], axis=-1)


def containment(n: int, rays: int = 12_000, iters: int = 12, budget: int = 2400,
                far: float = 2.9, eps: float = 1e-4) -> tuple[float, int]:
    """(furthest surface as a share of the containment radius, rays that found none):
    rays from the sphere of `far` radii, where the camera sits, straight at the centre,
    marched at quarter steps to a fixed tolerance `eps`."""
    dirs = fibonacci_sphere(rays)
    ro = dirs * (far * bound(n))
    m = march(ro, -dirs, n, iters, budget, 0.25, None, eps=eps)
    found = m.status == 1
    radius = np.linalg.norm(ro[found] - dirs[found] * m.hit[found, None], axis=-1)
    return float(radius.max() / bound(n)), int((~found).sum())


LOG_ERROR = 2.0 ** -21   # GLSL ES 3.00's allowed absolute error of log() in [0.5, 2]


@dataclass
class Hazards:
    estimates: int       # estimates the march made
    near_one: int        # of them, final r in (1, 1.001), where log's allowed error matters
    flips: int           # march decisions (d < tolerance) that log's allowed error can flip
    hits: int
    angle_median: float  # float32 against float64 normal, degrees
    angle_p99: float
    angle_max: float
    nonfinite: int       # non-finite float32 normals


def hazards(n: int, elev: float, az: float, size, iters: int, budget: int, relax: float) -> Hazards:
    """The log near 1 and the central differences, measured over one frame's march."""
    rays = camera(n, elev, az, size)
    m = march(rays.ro, rays.rd, n, iters, budget, relax, rays.pxa, record=True)
    hit = m.hit > 0
    pts = np.concatenate([s for s, _, _ in m.steps] + [rays.ro + rays.rd[hit] * m.hit[hit, None]])
    t = np.linalg.norm(pts - rays.ro, axis=-1)
    tol = np.maximum(2.0e-6, 0.30 * t * rays.pxa)
    _, r, dr = estimate(pts, n, iters, parts=True)
    lr = np.log(np.maximum(r, 1.0000001))
    flips = ((0.5 * r * (lr + LOG_ERROR) / dr < tol) != (0.5 * r * (lr - LOG_ERROR) / dr < tol))
    at = pts[-int(hit.sum()):]
    e = 1.2 * np.maximum(2.0e-6, 0.30 * m.hit[hit] * rays.pxa)
    n64 = normal(at, e, n, iters)
    n32 = normal(at.astype(np.float32), e.astype(np.float32), n, iters).astype(np.float64)
    bad = ~np.isfinite(n32).all(axis=1)
    ang = np.degrees(np.arccos(np.clip(np.einsum("ij,ij->i", n64[~bad], n32[~bad]), -1.0, 1.0)))
    return Hazards(len(pts), int(((r > 1) & (r < 1.001)).sum()), int(flips.sum()), int(hit.sum()),
                   float(np.median(ang)), float(np.percentile(ang, 99)), float(ang.max()),
                   int(bad.sum()))
