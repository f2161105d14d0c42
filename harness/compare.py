"""Per-pixel comparison of two frames (design §7). Pure numpy: no GL, no scoring policy."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from harness.frame import Frame

_OFFSETS = [(dy, dx) for dy in (-1, 0, 1) for dx in (-1, 0, 1) if (dy, dx) != (0, 0)]


@dataclass(frozen=True)
class WorstPixel:
    x: int
    y: int  # row from the top of the image
    expected: tuple[int, int, int]
    actual: tuple[int, int, int]


@dataclass(frozen=True)
class Comparison:
    pixels: int  # pixels in the compared set
    matched: int
    coverage_errors: int  # covered by one render only (and not excused as silhouette)
    student_only: int
    reference_only: int
    nonfinite: int  # student pixels holding NaN/Inf: they never match
    mean_abs_error: float  # 8-bit units, over pixels both renders cover
    max_abs_error: int
    rmse: float
    worst: WorstPixel | None

    @property
    def match_fraction(self) -> float:
        return self.matched / self.pixels if self.pixels else 1.0


def _shift(a: np.ndarray, dy: int, dx: int, fill: object) -> np.ndarray:
    """a[y + dy, x + dx] at (y, x), `fill` outside the image."""
    h, w = a.shape[:2]
    out = np.full_like(a, fill)
    ys, yd = (slice(dy, h), slice(0, h - dy)) if dy >= 0 else (slice(0, h + dy), slice(-dy, h))
    xs, xd = (slice(dx, w), slice(0, w - dx)) if dx >= 0 else (slice(0, w + dx), slice(-dx, w))
    out[yd, xd] = a[ys, xs]
    return out


def compare(student: Frame, reference: Frame, *, tolerance: float = 4.0, silhouette: bool = True,
            active_only: bool = False) -> Comparison:
    """Compare two frames in 8-bit units.

    The pixel set is the union of both coverages (or, with `active_only`, the covered pixels where
    either render is brighter than the tolerance: what a single lighting term lights). A pixel
    matches when every channel is within `tolerance`; with `silhouette`, a pixel on the edge of
    either coverage may match a neighbour one pixel away, which absorbs rasterisation differences
    between two algebraically equal transforms.
    """
    s, r = student.to_u8().astype(np.int16), reference.to_u8().astype(np.int16)
    s_ok = student.covered & ~student.nonfinite
    r_ok = reference.covered & ~reference.nonfinite
    union = student.covered | reference.covered
    if active_only:
        union = (student.covered & (s.max(-1) > tolerance)) | (reference.covered & (r.max(-1) > tolerance))
    both = s_ok & r_ok
    diff = np.abs(s - r).max(-1)
    ok = both & (diff <= tolerance)

    if silhouette:
        edge = np.zeros_like(union)
        for cov in (student.covered, reference.covered):
            for dy, dx in _OFFSETS:
                edge |= cov != _shift(cov, dy, dx, False)
        todo = union & edge & ~ok
        if todo.any():
            for dy, dx in _OFFSETS:
                r_n, r_n_ok = _shift(r, dy, dx, 0), _shift(r_ok, dy, dx, False)
                s_n, s_n_ok = _shift(s, dy, dx, 0), _shift(s_ok, dy, dx, False)
                ok |= todo & s_ok & r_n_ok & (np.abs(s - r_n).max(-1) <= tolerance)
                ok |= todo & ~student.covered & r_ok & s_n_ok & (np.abs(r - s_n).max(-1) <= tolerance)

    ok &= union
    only_s = union & student.covered & ~reference.covered
    only_r = union & reference.covered & ~student.covered
    worst = None
    if both.any():
        d = np.where(both, diff, -1)
        y, x = np.unravel_index(int(np.argmax(d)), d.shape)
        worst = WorstPixel(int(x), int(y), tuple(int(c) for c in r[y, x]), tuple(int(c) for c in s[y, x]))
        err = np.abs(s - r)[both].astype(np.float64)
        mean, mx, rmse = float(err.mean()), int(err.max()), float(np.sqrt((err ** 2).mean()))
    else:
        mean, mx, rmse = 0.0, 0, 0.0
    return Comparison(
        pixels=int(union.sum()), matched=int(ok.sum()),
        coverage_errors=int(((only_s | only_r) & ~ok).sum()),
        student_only=int(only_s.sum()), reference_only=int(only_r.sum()),
        nonfinite=int((student.nonfinite & union).sum()),
        mean_abs_error=mean, max_abs_error=mx, rmse=rmse, worst=worst,
    )


def diff_heatmap(student: Frame, reference: Frame) -> np.ndarray:
    """An RGB u8 image: black where equal, through red to yellow as the error grows; blue where
    only one render covers the pixel; magenta for NaN/Inf."""
    s, r = student.to_u8().astype(np.int16), reference.to_u8().astype(np.int16)
    err = np.abs(s - r).max(-1).astype(np.float32) / 255.0
    t = np.clip(err * 4.0, 0.0, 1.0)  # a quarter of the range is already full heat
    out = np.zeros(s.shape, np.uint8)
    out[..., 0] = np.where(err > 0, 64 + 191 * np.clip(t * 2, 0, 1), 0).astype(np.uint8)
    out[..., 1] = (255 * np.clip(t * 2 - 1, 0, 1)).astype(np.uint8)
    out[student.covered != reference.covered] = (40, 90, 255)
    out[student.nonfinite] = (255, 0, 255)
    return out
