"""Images in and out through OpenImageIO, and the agreement metrics of
../shared/docs/measuring.md between two renders."""
from __future__ import annotations

from dataclasses import asdict, dataclass
from functools import cached_property
from pathlib import Path

import numpy as np
import OpenImageIO as oiio

from transpile.errors import FormaError
from transpile.files import write_atomic

# measuring.md's defaults; a plate may override one in its header with a reason
THRESHOLDS = {"mean": 0.05, "ch>1": 0.5, "px>16": 0.05, "nonfinite": 0}


@dataclass
class Agreement:
    mean: float        # mean absolute channel difference, levels of 255
    ch1: float         # % of channels differing by more than 1 level
    px16: float        # % of pixels whose largest channel difference exceeds 16 levels
    max: float         # largest channel difference, levels
    nonfinite: int     # NaN/Inf values in either render (measuring.md's count)
    oiio_mean: float   # OpenImageIO's compare() mean error, levels (a cross-check)
    oiio_max: float
    # values the reference itself leaves non-finite (a source's own 0/0): the page shows
    # them too, so the check holds a port to the same class on exactly those
    source_nonfinite: int = 0
    nonfinite_apart: int = 0  # values of another class in each: finite, NaN, +Inf, -Inf

    def failures(self, limits: dict, own_nonfinite: bool = False) -> list[str]:
        """The metrics past `limits`; with `own_nonfinite` (the check's reading), a
        non-finite value counts only where the two renders' classes differ."""
        out = []
        nonfinite = self.nonfinite_apart if own_nonfinite else self.nonfinite
        for key, value in (("mean", self.mean), ("ch>1", self.ch1), ("px>16", self.px16),
                           ("nonfinite", nonfinite)):
            if value > limits[key]:
                out.append(f"{key} {value:.4g} > {limits[key]:g}")
        return out

    def as_dict(self) -> dict:
        return asdict(self)


def clamped(img: np.ndarray) -> np.ndarray:
    """RGB as float32 in [0, 1]: NaN as 0 and Inf as its end."""
    rgb = np.nan_to_num(img[..., :3], nan=0.0, posinf=1.0, neginf=0.0)
    return np.clip(rgb, 0.0, 1.0, out=rgb)


def levels(c: np.ndarray) -> np.ndarray:
    """Clamped float32 values as levels of 255 in float64, where each is exact."""
    return c.astype(np.float64) * 255.0


def rgb8(img: np.ndarray) -> np.ndarray:
    """RGB in levels of 255, clamped, NaN as 0 and Inf as its end."""
    return levels(clamped(img))


def buf(img: np.ndarray) -> oiio.ImageBuf:
    h, w, c = img.shape
    b = oiio.ImageBuf(oiio.ImageSpec(w, h, c, oiio.FLOAT))
    b.set_pixels(oiio.ROI(0, w, 0, h, 0, 1, 0, c), np.ascontiguousarray(img, dtype=np.float32))
    return b


class Side:
    """One render as every comparison of it reads it, each array made once: its clamped
    RGB, their levels, its finiteness and OpenImageIO's buffer of it. A check's canonical
    render is one side of its row and of each of the map's nudges (harness/check.py)."""

    def __init__(self, img: np.ndarray):
        self.img = img

    @cached_property
    def clamped(self) -> np.ndarray:
        return clamped(self.img)

    @cached_property
    def levels(self) -> np.ndarray:
        return levels(self.clamped)

    @cached_property
    def finite(self) -> np.ndarray:
        return np.isfinite(self.img[..., :3])

    @cached_property
    def buf(self) -> oiio.ImageBuf:
        return buf(self.clamped)


def side(img) -> Side:
    """A render as a Side: as it is where it is one (shared), else its own."""
    return img if isinstance(img, Side) else Side(img)


class Pair:
    """Two renders compared, each array derived from them made once however many
    figures are asked of the pair (a check row's whole image, its stable pixels, its
    differing pixels; a sensitivity map's nudge, its instability and its floor); either
    may be a Side shared with other pairs."""

    def __init__(self, a, b):
        self.sa, self.sb = side(a), side(b)
        self.a, self.b = self.sa.img, self.sb.img
        self._d = self._oiio = None

    @property
    def d(self) -> np.ndarray:
        """|a - b| per channel in levels of 255, clamped (H x W x 3): each level exact,
        their difference rounded once."""
        if self._d is None:
            self._d = np.abs(self.sa.levels - self.sb.levels)
        return self._d

    @property
    def finite(self) -> tuple[np.ndarray, np.ndarray]:
        return self.sa.finite, self.sb.finite

    def differing(self, by: float = 1.0) -> np.ndarray:
        """Pixels where any channel differs by more than `by` levels (bool, H x W)."""
        d = self.d
        return (d[..., 0] > by) | (d[..., 1] > by) | (d[..., 2] > by)

    def finite_apart(self) -> np.ndarray:
        """Pixels finite in one render and not in the other (bool, H x W)."""
        fa, fb = self.finite
        return (fa[..., 0] & fa[..., 1] & fa[..., 2]) != (fb[..., 0] & fb[..., 1] & fb[..., 2])

    def mean(self, where: np.ndarray | None = None) -> float:
        """The mean difference alone (a map's floor), levels, 0 over no pixel."""
        d = self.d[where] if where is not None else self.d
        return float(d.mean()) if d.size else 0.0

    def agreement(self, where: np.ndarray | None = None) -> Agreement:
        """The metrics over every pixel, or over the pixels `where` is True (the stable
        ones of a sensitivity map, harness/sensitivity.py); OpenImageIO's cross-check is
        always over the whole image."""
        d = self.d
        if self._oiio is None:
            res = oiio.ImageBufAlgo.compare(self.sa.buf, self.sb.buf, 1.0 / 255.0, 1.0 / 255.0)
            self._oiio = float(res.meanerror * 255.0), float(res.maxerror * 255.0)
        fa, fb = self.finite
        apart = apart_classes(self.a[..., :3], self.b[..., :3], fa, fb)
        d = d[where] if where is not None else d.reshape(-1, 3)  # pixels x channels
        own = counted(~fa, where)
        figures = dict(nonfinite=own + counted(~fb, where), source_nonfinite=own,
                       nonfinite_apart=counted(apart, where),
                       oiio_mean=self._oiio[0], oiio_max=self._oiio[1])
        if d.size == 0:  # no stable pixel at all: nothing to tell the port by
            return Agreement(0.0, 0.0, 0.0, 0.0, **figures)
        worst = np.maximum(np.maximum(d[:, 0], d[:, 1]), d[:, 2])  # a pixel's largest channel
        return Agreement(
            mean=float(d.mean()), ch1=float(np.count_nonzero(d > 1.0) / d.size * 100.0),
            px16=float(np.count_nonzero(worst > 16.0) / len(d) * 100.0), max=float(worst.max()),
            **figures)


def compare(a: np.ndarray, b: np.ndarray, where: np.ndarray | None = None) -> Agreement:
    """The metrics of two renders (Pair.agreement)."""
    return Pair(a, b).agreement(where)


def counted(values: np.ndarray, where: np.ndarray | None) -> int:
    """How many of `values` (H x W x C, bool) are True at the pixels `where` is True (all
    pixels without it); most images have none at all, which is the quick answer."""
    if not values.any():
        return 0
    return int(np.count_nonzero(values[where] if where is not None else values))


def value_class(v: np.ndarray) -> np.ndarray:
    """0 finite, 1 NaN, 2 +Inf, 3 -Inf, per value."""
    return np.select([np.isnan(v), v == np.inf, v == -np.inf], [1, 2, 3], 0)


def apart_classes(a: np.ndarray, b: np.ndarray, fa: np.ndarray, fb: np.ndarray) -> np.ndarray:
    """Where a and b are values of different classes (value_class), given where each is
    finite: two finite values never are, so only the rest is classed."""
    apart = fa != fb
    both = ~(fa | fb)  # both non-finite: NaN, +Inf or -Inf each
    if both.any():
        apart[both] = value_class(a[both]) != value_class(b[both])
    return apart


def differing(a: np.ndarray, b: np.ndarray, by: float = 1.0) -> np.ndarray:
    """Pixels where any channel differs by more than `by` levels of 255 (bool, H x W)."""
    return Pair(a, b).differing(by)


def finite_pixels(img: np.ndarray) -> np.ndarray:
    """Pixels whose R, G and B are all finite (bool, H x W)."""
    f = np.isfinite(img[..., :3])
    return f[..., 0] & f[..., 1] & f[..., 2]


def write_image(img: np.ndarray, path: Path) -> None:
    """EXR keeps the float data; PNG (8 bits, clamped) is for looking at."""
    path = Path(path)
    if path.suffix.lower() == ".exr":
        data = np.ascontiguousarray(img, dtype=np.float32)
        fmt = oiio.FLOAT
    else:
        data = np.round(np.clip(np.nan_to_num(img), 0.0, 1.0) * 255.0).astype(np.uint8)
        fmt = oiio.UINT8

    def write(tmp):
        if not buf(data.astype(np.float32) / (255.0 if fmt == oiio.UINT8 else 1.0)).write(tmp, fmt):
            raise OSError(f"OpenImageIO could not write {path}: {' '.join(oiio.geterror().split())}")
    write_atomic(path, write)


def read_image(path: Path) -> np.ndarray:
    if not Path(path).is_file():
        raise FormaError("no such image file", file=str(path))
    b = oiio.ImageBuf(str(path))
    if b.has_error:
        why = " ".join(b.geterror().split())
        raise FormaError(f"OpenImageIO cannot read it: {why}", file=str(path))
    img = b.get_pixels(oiio.FLOAT)
    if img.ndim == 2:
        img = img[..., None]
    if img.shape[2] < 3:  # grey, or grey and alpha: the grey as R, G and B
        grey, alpha = img[..., :1], (img[..., 1:2] if img.shape[2] == 2 else np.ones_like(img[..., :1]))
        img = np.concatenate([grey, grey, grey, alpha], axis=2)
    return img


def check_writable(path: Path) -> None:
    """Refuse an image name OpenImageIO has no writer for, before anything is rendered."""
    out = oiio.ImageOutput.create(str(path))
    if out is None:
        oiio.geterror()  # clear it
        raise FormaError(f"OpenImageIO cannot write a '{Path(path).suffix or 'no extension'}' "
                         "file: name it .exr (float) or .png", file=str(path))


DIFF_GAIN = 16  # a diff image shows one level of 255 as 16: full brightness at 16 levels


def diff_image(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """|a - b| in RGB, scaled so one level of 255 shows as 16 (a visible tint)."""
    d = np.abs(rgb8(a) - rgb8(b)) * (DIFF_GAIN / 255.0)
    out = np.ones(a.shape[:2] + (4,), dtype=np.float32)
    out[..., :3] = np.clip(d, 0.0, 1.0)
    return out


def thumbnail(img: np.ndarray, width: int, keep_peaks: bool = False) -> np.ndarray:
    """`img` shrunk by a whole factor to at most `width` pixels wide, 8-bit RGB. Each block's
    mean, or with `keep_peaks` its brightest value, so that one differing or unstable
    pixel of a diff or map still shows in the thumbnail."""
    k = max(1, -(-img.shape[1] // width))
    x = np.clip(np.nan_to_num(img[..., :3].astype(np.float32)), 0.0, 1.0)
    h, w = -(-x.shape[0] // k) * k, -(-x.shape[1] // k) * k
    x = np.pad(x, ((0, h - x.shape[0]), (0, w - x.shape[1]), (0, 0)), mode="edge")
    blocks = x.reshape(h // k, k, w // k, k, 3)
    small = blocks.max(axis=(1, 3)) if keep_peaks else blocks.mean(axis=(1, 3))
    return (np.round(small * 255.0) / 255.0).astype(np.float32)  # RGB: no alpha to store
