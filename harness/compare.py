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
    mean_abs_error: float  # 8-bit units, largest channel per pixel, over pixels both renders cover
    max_abs_error: int
    rmse: float
    worst: WorstPixel | None

    @property
    def match_fraction(self) -> float:
        return self.matched / self.pixels if self.pixels else 1.0


def _channel_max_abs(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Largest per-channel |a - b| of (3, ...) arrays."""
    d = np.abs(a - b)
    return np.maximum(np.maximum(d[0], d[1]), d[2])


def compare(student: Frame, reference: Frame, *, tolerance: float = 4.0, silhouette: bool = True,
            active_only: bool = False, stats: bool = True, nan_matches_nan: bool = False) -> Comparison:
    """Compare two frames in 8-bit units.

    The pixel set is the union of both coverages (or, with `active_only`, the covered pixels where
    either render is brighter than the tolerance: what a single lighting term lights). A pixel
    matches when every channel is within `tolerance`; with `silhouette`, a pixel on the edge of
    either coverage may match a neighbour one pixel away, which absorbs rasterisation differences
    between two algebraically equal transforms. `nan_matches_nan` (for comparing with a
    mistake's render, never for grading) lets NaN in both renders count as the same.
    """
    s, r = student.planes, reference.planes
    s_ok = student.covered & ~student.nonfinite
    r_ok = reference.covered & ~reference.nonfinite
    union = student.covered | reference.covered
    if active_only:
        union = (student.covered & (student.brightest > tolerance)) | (
            reference.covered & (reference.brightest > tolerance))
    both = s_ok & r_ok
    diff = _channel_max_abs(s, r)
    ok = both & (diff <= tolerance)

    if silhouette:
        todo = union & ~ok
        if todo.any():  # usually a few pixels: look at their neighbourhoods only
            ok |= _silhouette_matches(student, reference, todo, s_ok, r_ok, tolerance)

    if nan_matches_nan:
        ok |= student.nonfinite & reference.nonfinite
    ok &= union
    only_s = union & student.covered & ~reference.covered
    only_r = union & reference.covered & ~student.covered
    worst = None
    if stats and both.any():
        d = np.where(both, diff, -1)
        y, x = np.unravel_index(int(np.argmax(d)), d.shape)
        worst = WorstPixel(int(x), int(y), tuple(int(c) for c in r[:, y, x]), tuple(int(c) for c in s[:, y, x]))
        err = diff[both].astype(np.float64)  # per pixel, the largest channel error
        mean, mx, rmse = float(err.mean()), int(err.max()), float(np.sqrt((err ** 2).mean()))
    else:
        mean, mx, rmse = 0.0, 0, 0.0
    return Comparison(
        pixels=int(np.count_nonzero(union)), matched=int(np.count_nonzero(ok)),
        coverage_errors=int(np.count_nonzero((only_s | only_r) & ~ok)),
        student_only=int(np.count_nonzero(only_s)), reference_only=int(np.count_nonzero(only_r)),
        nonfinite=int(np.count_nonzero(student.nonfinite & union)),
        mean_abs_error=mean, max_abs_error=mx, rmse=rmse, worst=worst,
    )


def _silhouette_matches(student: Frame, reference: Frame, todo: np.ndarray, s_ok: np.ndarray, r_ok: np.ndarray,
                        tolerance: float) -> np.ndarray:
    """Edge pixels that match the other render one pixel away (sparse: only the `todo` pixels)."""
    h, w = todo.shape
    ys, xs = np.nonzero(todo & (student.edge | reference.edge))  # only silhouette pixels get the allowance
    hit = np.zeros(len(ys), bool)
    s_here, r_here = student.planes[:, ys, xs], reference.planes[:, ys, xs]
    s_cov_here = s_ok[ys, xs]
    r_cov_here = r_ok[ys, xs] & ~student.covered[ys, xs]
    for dy, dx in _OFFSETS:
        ny, nx = np.clip(ys + dy, 0, h - 1), np.clip(xs + dx, 0, w - 1)
        inside = (ys + dy == ny) & (xs + dx == nx)
        # the student's pixel against the reference one step away, and the reverse for pixels
        # only the reference covers
        hit |= inside & s_cov_here & r_ok[ny, nx] & (
            _channel_max_abs(s_here, reference.planes[:, ny, nx]) <= tolerance)
        hit |= inside & r_cov_here & s_ok[ny, nx] & (
            _channel_max_abs(r_here, student.planes[:, ny, nx]) <= tolerance)
    out = np.zeros_like(todo)
    out[ys[hit], xs[hit]] = True
    return out


def match_fractions(student: Frame, others: list[Frame], *, tolerance: float = 4.0,
                    nan_matches_nan: bool = False) -> list[float]:
    """The exact match fraction (no silhouette allowance) of `student` against each of `others`.

    One vectorised pass over all of them: what the variant search and diagnosis need to rank
    candidates, at a fraction of the cost of a full `compare` each.
    """
    if not others:
        return []
    anywhere = student.covered.copy()
    for o in others:
        anywhere |= o.covered
    rows, cols = np.flatnonzero(anywhere.any(axis=1)), np.flatnonzero(anywhere.any(axis=0))
    if len(rows) == 0:
        return [1.0] * len(others)
    box = (slice(rows[0], rows[-1] + 1), slice(cols[0], cols[-1] + 1))  # only where something is drawn
    planes = np.stack([o.planes[(slice(None), *box)] for o in others])  # (k, 3, h', w')
    covered = np.stack([o.covered[box] for o in others])
    nonfinite = np.stack([o.nonfinite[box] for o in others])
    s_planes, s_covered, s_nonfinite = student.planes[(slice(None), *box)], student.covered[box], student.nonfinite[box]
    d = np.abs(planes - s_planes[None])
    ok = np.maximum(np.maximum(d[:, 0], d[:, 1]), d[:, 2]) <= tolerance
    ok &= covered & s_covered[None] & ~nonfinite & ~s_nonfinite[None]
    if nan_matches_nan:
        ok |= nonfinite & s_nonfinite[None]
    union = covered | s_covered[None]
    pixels = union.sum(axis=(1, 2))
    matched = (ok & union).sum(axis=(1, 2))
    return [float(m) / float(p) if p else 1.0 for m, p in zip(matched, pixels, strict=True)]


def diff_heatmap(student: Frame, reference: Frame) -> np.ndarray:
    """An RGB u8 image: black where equal, through red to yellow as the error grows; blue where
    only one render covers the pixel; magenta for NaN/Inf."""
    err = _channel_max_abs(student.planes, reference.planes).astype(np.float32) / 255.0
    t = np.clip(err * 4.0, 0.0, 1.0)  # a quarter of the range is already full heat
    out = np.zeros((*err.shape, 3), np.uint8)
    out[..., 0] = np.where(err > 0, 64 + 191 * np.clip(t * 2, 0, 1), 0).astype(np.uint8)
    out[..., 1] = (255 * np.clip(t * 2 - 1, 0, 1)).astype(np.uint8)
    out[student.covered != reference.covered] = (40, 90, 255)
    out[student.nonfinite] = (255, 0, 255)
    return out
