"""Per-pixel comparison of two frames. Pure numpy: no GL, no scoring policy.

Planes are uint8, so a difference is max - min, never a - b. All work stays inside the
bounding box of what the frames cover: outside it every frame shows background, and no pixel
there is counted. A batch compares every student with the same reference frames, so what
depends on a frame alone (its box, edge and valid pixels) is cached on the frame.
"""

from __future__ import annotations

import weakref
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from functools import cached_property

import numpy as np

from ..frame import SKETCH_BLOCK, TOLERANCE, Frame, Sketch, block_counts, block_range, is_shared
from ..results import WorstPixel

_DY, _DX = (np.array(d)[:, None] for d in zip(*[(dy, dx) for dy in (-1, 0, 1) for dx in (-1, 0, 1)
                                                   if (dy, dx) != (0, 0)], strict=True))  # (8, 1) each
Box = tuple[slice, slice]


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
    holes: int = 0  # of the reference-only pixels, those inside the student's outline, away from the reference's

    @property
    def match_fraction(self) -> float:
        """0 for a comparison over no pixels: nothing compared earns nothing (a NaN or a discard
        that empties a comparison must never read as a perfect match)."""
        return self.matched / self.pixels if self.pixels else 0.0


def _box(frames: Sequence[Frame], pad: int) -> Box | None:
    """The union of the frames' covered boxes, grown by `pad` pixels inside the image."""
    boxes = [f.box for f in frames if f.box is not None]
    if not boxes:
        return None
    h, w = frames[0].covered.shape
    return (slice(max(0, min(b[0] for b in boxes) - pad), min(h, max(b[1] for b in boxes) + pad)),
            slice(max(0, min(b[2] for b in boxes) - pad), min(w, max(b[3] for b in boxes) + pad)))


def _channel_max_abs(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Largest per-channel |a - b| of (3, ...) uint8 arrays."""
    d = np.maximum(a, b)
    d -= np.minimum(a, b)
    out: np.ndarray = np.maximum(np.maximum(d[0], d[1]), d[2])
    return out


def _judged(student: Frame, reference: Frame, box: Box, *, tolerance: float, silhouette: bool,
            active_only: bool, nan_matches_nan: bool) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(the compared pixels, those that match, the largest channel difference), all within `box`,
    the box around both renders (`_box(..., pad=1)`: the silhouette search looks one pixel out)."""
    t = int(tolerance)  # integer differences: d <= t is d <= floor(tolerance)
    s, r = student.planes[(slice(None), *box)], reference.planes[(slice(None), *box)]
    s_cov, r_cov = student.covered[box], reference.covered[box]
    s_nan = student.nonfinite[box]
    s_ok, r_ok = student.valid[box], reference.valid[box]
    if active_only:
        union = (s_cov & ((student.brightest[box] > t) | s_nan)) | (r_cov & (reference.brightest[box] > t))
    else:
        union = s_cov | r_cov
    diff = _channel_max_abs(s, r)
    ok = s_ok & r_ok & (diff <= t)
    if silhouette:
        todo = union & ~ok
        if todo.any():  # usually a few pixels: look at their neighbourhoods only
            # only the reference's silhouette (the pixels within one pixel of its outline) gets the
            # allowance: the student's own outline would excuse every pixel beside a hole it cut
            ok |= _silhouette_matches(student, reference, todo & reference.edge[box], box, t)
    if nan_matches_nan:
        ok |= s_nan & reference.nonfinite[box]
    return union, ok & union, diff


def compare(student: Frame, reference: Frame, *, tolerance: float = TOLERANCE, silhouette: bool = True,
            active_only: bool = False, stats: bool = True, nan_matches_nan: bool = False) -> Comparison:
    """Compare two frames in 8-bit units.

    The pixel set is the union of both coverages (or, with `active_only`, the covered pixels where
    either render is brighter than the tolerance: what a single lighting term lights). A pixel
    matches when every channel is within `tolerance`; with `silhouette`, a pixel within one pixel
    of the reference's outline may match a neighbour one pixel away, which absorbs rasterisation differences
    between two algebraically equal transforms. `nan_matches_nan` (for comparing with a
    mistake's render, never for grading) lets NaN in both renders count as the same. With
    `active_only`, a NaN the student wrote is always in the set (it is no value the reference
    has).
    """
    box = _box((student, reference), pad=1)
    if box is None:
        return Comparison(0, 0, 0, 0, 0, 0, 0.0, 0, 0.0, None)
    s_cov, r_cov = student.covered[box], reference.covered[box]
    finite = is_shared(student.nonfinite) and is_shared(reference.nonfinite)
    same_cover = np.array_equal(s_cov, r_cov)  # most renders: the same outline, other colours
    if tolerance >= 0 and finite and same_cover and _same_planes(student, reference, box):
        return _agreement(student, reference, box, tolerance=tolerance, active_only=active_only, stats=stats)
    union, ok, diff = _judged(student, reference, box, tolerance=tolerance, silhouette=silhouette,
                              active_only=active_only, nan_matches_nan=nan_matches_nan)
    s, r = student.planes[(slice(None), *box)], reference.planes[(slice(None), *box)]
    both = s_cov if finite and same_cover else student.valid[box] & reference.valid[box]
    holes = student_only = reference_only = coverage_errors = 0
    if not same_cover:  # else no pixel is covered by one render only
        only_s = union & s_cov & ~r_cov
        only_r = union & r_cov & ~s_cov
        missing = only_r & ~ok
        if stats and missing.any():
            holes = int(np.count_nonzero(missing & ~reference.edge[box] & _enclosed(s_cov)))
        student_only, reference_only = int(np.count_nonzero(only_s)), int(np.count_nonzero(only_r))
        coverage_errors = int(np.count_nonzero((only_s | only_r) & ~ok))
    worst = None
    if stats and both.any():
        d = np.where(both, diff.astype(np.int16), -1)  # the worst pixel is one both renders cover
        y, x = np.unravel_index(int(np.argmax(d)), d.shape)
        expected, actual = r[:, y, x], s[:, y, x]
        worst = WorstPixel(int(x) + box[1].start, int(y) + box[0].start,
                           (int(expected[0]), int(expected[1]), int(expected[2])),
                           (int(actual[0]), int(actual[1]), int(actual[2])))
        err = diff[both].astype(np.float64)  # per pixel, the largest channel error
        mean, mx, rmse = float(err.mean()), int(err.max()), float(np.sqrt((err ** 2).mean()))
    else:
        mean, mx, rmse = 0.0, 0, 0.0
    return Comparison(
        pixels=int(np.count_nonzero(union)), matched=int(np.count_nonzero(ok)), coverage_errors=coverage_errors,
        student_only=student_only, reference_only=reference_only,
        nonfinite=0 if is_shared(student.nonfinite) else int(np.count_nonzero(student.nonfinite[box] & union)),
        mean_abs_error=mean, max_abs_error=mx, rmse=rmse, worst=worst, holes=holes,
    )


def _enclosed(covered: np.ndarray) -> np.ndarray:
    """(h, w) bool: pixels with covered pixels on both sides along their row, their column or one of
    their diagonals: where a pixel the render lacks is a hole it cut (a `discard`), not a shifted
    outline, which leaves the missing pixels on one side. The diagonals find the holes of a
    stipple, whose missing rows and columns hold nothing."""
    h, w = covered.shape
    out: np.ndarray = _between(covered, 0) | _between(covered, 1)
    rows, cols = np.mgrid[:h, :w]
    for shear in (cols + rows, cols - rows + h - 1):  # each diagonal becomes a column
        sheared = np.zeros((h, w + h), bool)
        sheared[rows, shear] = covered
        out |= _between(sheared, 0)[rows, shear]
    return out


def _between(covered: np.ndarray, axis: int) -> np.ndarray:
    """Covered pixels strictly before and strictly after each pixel along `axis`."""
    before = np.logical_or.accumulate(covered, axis=axis)
    after = np.flip(np.logical_or.accumulate(np.flip(covered, axis=axis), axis=axis), axis=axis)
    out = np.zeros_like(covered)
    if axis == 0:
        out[1:-1] = before[:-2] & after[2:]
    else:
        out[:, 1:-1] = before[:, :-2] & after[:, 2:]
    return out


def _same_planes(student: Frame, reference: Frame, box: Box) -> bool:
    """Whether two frames without NaN that cover the same pixels have the same colours in `box`:
    most term renders of a batch are the reference's to the bit (a correct term, or one a mistake
    leaves alone), and then there is nothing to search."""
    return np.array_equal(student.planes[(slice(None), *box)], reference.planes[(slice(None), *box)])


def _agreement(student: Frame, reference: Frame, box: Box, *, tolerance: float, active_only: bool, stats: bool
               ) -> Comparison:
    """What `compare` finds for frames `_same_planes` says are alike: every pixel of the set
    matches, with no error; the worst pixel (an error of 0) is the first one covered."""
    covered = reference.covered[box]
    union = covered & (reference.brightest[box] > int(tolerance)) if active_only else covered
    n = int(np.count_nonzero(union))
    worst = None
    if stats and covered.any():
        y, x = np.unravel_index(int(np.argmax(covered)), covered.shape)
        r, g, b = (int(c) for c in reference.planes[:, y + box[0].start, x + box[1].start])
        worst = WorstPixel(int(x) + box[1].start, int(y) + box[0].start, (r, g, b), (r, g, b))
    return Comparison(pixels=n, matched=n, coverage_errors=0, student_only=0, reference_only=0, nonfinite=0,
                      mean_abs_error=0.0, max_abs_error=0, rmse=0.0, worst=worst)


def mismatches(student: Frame, reference: Frame, *, tolerance: float = TOLERANCE, silhouette: bool = True
               ) -> np.ndarray:
    """(h, w) bool: the pixels `compare` counts as not matching, as they are scored."""
    out = np.zeros(student.covered.shape, bool)
    box = _box((student, reference), pad=1)
    if box is not None:
        union, ok, _ = _judged(student, reference, box, tolerance=tolerance, silhouette=silhouette,
                               active_only=False, nan_matches_nan=False)
        out[box] = union & ~ok
    return out


def _silhouette_matches(student: Frame, reference: Frame, todo: np.ndarray, box: Box, t: int) -> np.ndarray:
    """The `todo` pixels (in `box`, on the reference's outline) that match the other render one
    pixel away. Sparse: each pixel and its eight neighbours are read from the whole frames by their
    flat index (one `take` each, where a box's rows would be read one at a time)."""
    h, w = student.covered.shape
    ys, xs = np.nonzero(todo)
    ys += box[0].start
    xs += box[1].start
    at = ys * w + xs  # (n,) in the frame
    near = at + (_DY * w + _DX)  # (8, n): the eight neighbours of every pixel
    inside = None  # every neighbour is in the image, unless a pixel is on its border
    if len(ys) and (ys[0] == 0 or ys[-1] == h - 1 or int(xs.min()) == 0 or int(xs.max()) == w - 1):
        ny, nx = ys + _DY, xs + _DX
        inside = (ny >= 0) & (ny < h) & (nx >= 0) & (nx < w)
        near = np.where(inside, near, at)  # a pixel in the image, which `inside` leaves out
    sp, rp = student.planes.reshape(3, -1), reference.planes.reshape(3, -1)
    s_ok, r_ok = student.valid.ravel(), reference.valid.ravel()
    # the student's pixel against the reference one step away, and the reverse for pixels only
    # the reference covers
    s_hit = r_ok.take(near) & (_channel_max_abs(sp.take(at, axis=1)[:, None], rp.take(near, axis=1)) <= t)
    r_hit = s_ok.take(near) & (_channel_max_abs(rp.take(at, axis=1)[:, None], sp.take(near, axis=1)) <= t)
    if inside is not None:
        s_hit &= inside
        r_hit &= inside
    hit = (s_ok.take(at) & s_hit.any(axis=0)) | (r_ok.take(at) & ~student.covered.ravel().take(at) & r_hit.any(axis=0))
    out = np.zeros_like(todo)
    out[ys[hit] - box[0].start, xs[hit] - box[1].start] = True
    return out


@dataclass(frozen=True, eq=False)
class Deferred:
    """A frame not read yet, with its sketch: `Matching.fraction` tells it to be below a floor from
    the sketch alone where it can, and calls `frame` (which reads it) only where it cannot."""

    sketch: Sketch
    frame: Callable[[], Frame]


def match_fractions(student: Frame, others: Sequence[Frame | Deferred], *, tolerance: float = TOLERANCE,
                    nan_matches_nan: bool = False, floor: float = 0.0) -> list[float]:
    """The exact match fraction (no silhouette allowance) of `student` against each of `others`
    (`Matching.fraction` each, with `floor`)."""
    m = Matching.of(student, tolerance=tolerance)
    return [m.fraction(o, floor=floor, nan_matches_nan=nan_matches_nan) for o in others]


@dataclass(frozen=True, eq=False)
class Matching:
    """The student's side of exact match fractions: what the variant search and diagnosis need to
    rank candidates, at a fraction of the cost of a full `compare` each.

    The tolerance band of the student's pixels is worked out once, in the student's box, and kept
    while the frame lives (a case ranks the variants, the mistakes and the fitted values against
    the same frame). Each other frame is only read where its box meets the student's (no pixel
    outside both can match, or be covered by both), from the cache's crop when it was loaded
    (Frame.planes_in): never copied, never made whole. It holds the student's arrays, never the
    frame: the cache that keeps it lets it go with the frame."""

    box: tuple[int, int, int, int] | None  # the student's covered box
    covered_count: int
    covered: np.ndarray  # (H, W) the student's masks, whole
    valid: np.ndarray  # `covered` itself when the student has no NaN
    nonfinite: np.ndarray | None  # None: the student has no NaN
    lo: np.ndarray  # (3, h, w) u8: the band's low end, in the student's box
    span: np.ndarray  # (3, h, w) u8: its width (hi - lo)

    @classmethod
    def of(cls, student: Frame, *, tolerance: float = TOLERANCE) -> Matching:
        made = _matchings.setdefault(student, {})
        t = int(tolerance)  # integer differences: d <= tolerance is d <= floor(tolerance)
        if t not in made:
            top, bottom, left, right = student.box or (0, 0, 0, 0)
            wide = student.planes[:, top:bottom, left:right].astype(np.int16)
            lo, hi = np.clip(wide - t, 0, 255).astype(np.uint8), np.clip(wide + t, 0, 255).astype(np.uint8)
            made[t] = cls(student.box, student.covered_count, student.covered, student.valid,
                          None if is_shared(student.nonfinite) else student.nonfinite, lo, hi - lo)
        return made[t]

    def fraction(self, other: Frame | Deferred, *, floor: float = 0.0, nan_matches_nan: bool = False) -> float:
        """The share of the pixels either frame covers where they match (0 over no pixels);
        `nan_matches_nan` (a mistake's render): NaN in both counts as a match.

        A fraction below `floor` is only told to be below it: the count stops once the pixels still
        matching cannot reach `floor`, and what comes back is that share, an upper bound of the
        fraction and below `floor`. A caller that only asks whether a frame reaches `floor`, or
        which frame matches best (with the best so far as `floor`), gets the same answer. A
        `Deferred` frame whose sketch bounds it below `floor` is never read: that bound comes back."""
        if isinstance(other, Deferred):
            if floor > 0 and (bound := self.bound(other.sketch)) < floor:
                return bound
            other = other.frame()
        if other.box is None or self.box is None:  # nothing covered by one: nothing matches
            return 0.0
        (top, bottom, left, right), (s_top, s_bottom, s_left, s_right) = other.box, self.box
        top, bottom, left, right = max(top, s_top), min(bottom, s_bottom), max(left, s_left), min(right, s_right)
        if top >= bottom or left >= right:  # the boxes do not meet: no pixel both cover
            return 0.0
        own = (slice(top, bottom), slice(left, right))  # in the frame
        mine = (slice(top - s_top, bottom - s_top), slice(left - s_left, right - s_left))  # in the student's box
        both = other.covered[own] & self.covered[own]
        pixels = self.covered_count + other.covered_count - int(np.count_nonzero(both))
        # NaN against NaN: pixels no channel's test holds (a NaN pixel is not valid)
        both_nan = 0 if not nan_matches_nan or self.nonfinite is None or is_shared(other.nonfinite) else \
            int(np.count_nonzero(other.nonfinite[own] & self.nonfinite[own]))
        # frames without NaN: valid is covered, so the pixels both cover are those both hold valid
        ok = both if other.valid is other.covered and self.valid is self.covered else other.valid[own] & self.valid[own]
        # lo <= p <= hi as one test: (p - lo) mod 256 <= hi - lo, since a p below lo wraps past hi - lo
        planes, d = other.planes_in(top, bottom, left, right), np.empty(ok.shape, np.uint8)
        for c in range(3):
            ok &= np.subtract(planes[c], self.lo[c][mine], out=d) <= self.span[c][mine]
            if floor > 0 and c < 2:
                bound = np.float64(int(np.count_nonzero(ok)) + both_nan) / pixels
                if bound < floor:
                    return bound
        # a float64, as match fractions always were: what rounds them (round(m, 4) in diagnosis, the
        # findings' means) rounds numpy's way, and the results stay as they were
        return np.float64(int(np.count_nonzero(ok)) + both_nan) / pixels

    def bound(self, sketch: Sketch) -> float:
        """An upper bound of `fraction` against the frame `sketch` is of, from the sketch alone.
        In a block where, in some channel, no value of the student's tolerance bands meets the
        block's range, no pixel matches; in any other, at most as many as both hold valid. The
        pixels both cover are at most the smaller of their counts in each block, so the pixels
        either covers are at least what that leaves. A frame with a sketch has no NaN: no NaN pair
        adds a match. Block against block, not pixel against block: a case's bounds then cost
        less than reading the few frames they leave."""
        if sketch.box is None or self.box is None:
            return 0.0
        (sy, sx), (low, high, valid, covered) = self._blocks
        (oy, ox), (ny, nx) = sketch.origin, sketch.counts.shape
        top, bottom = max(sy, oy), min(sy + valid.shape[0], oy + ny)
        left, right = max(sx, ox), min(sx + valid.shape[1], ox + nx)
        if top >= bottom or left >= right:  # no block in common: no pixel both cover
            return 0.0
        mine = (slice(top - sy, bottom - sy), slice(left - sx, right - sx))
        theirs = (slice(top - oy, bottom - oy), slice(left - ox, right - ox))
        counts = sketch.counts[theirs].astype(np.int64)
        meets = (low[(slice(None), *mine)] <= sketch.hi[(slice(None), *theirs)]) & \
            (high[(slice(None), *mine)] >= sketch.lo[(slice(None), *theirs)])
        matched = int(np.minimum(np.where(meets.all(axis=0), valid[mine], 0), counts).sum())
        both = int(np.minimum(covered[mine], counts).sum())
        pixels = self.covered_count + sketch.covered_count - both
        return np.float64(matched) / pixels if pixels > 0 else 0.0

    @cached_property
    def _blocks(self) -> tuple[tuple[int, int], tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]]:
        """The student's side of `bound`, per block of the image's grid over its box (made when a
        sketch is first bounded): the first block, then per channel the lowest and the highest end
        of the valid pixels' bands (255 and 0 in a block with none), and the valid and the covered
        pixels."""
        assert self.box is not None
        b, (top, bottom, left, right) = SKETCH_BLOCK, self.box
        (by, bx), (ey, ex) = (top // b, left // b), (-(-bottom // b), -(-right // b))
        ny, nx = ey - by, ex - bx
        inside = (slice(top - by * b, bottom - by * b), slice(left - bx * b, right - bx * b))
        valid, covered = np.zeros((ny * b, nx * b), bool), np.zeros((ny * b, nx * b), bool)
        valid[inside], covered[inside] = self.valid[top:bottom, left:right], self.covered[top:bottom, left:right]
        lo, hi = np.zeros((3, ny * b, nx * b), np.uint8), np.zeros((3, ny * b, nx * b), np.uint8)
        lo[(slice(None), *inside)], hi[(slice(None), *inside)] = self.lo, self.lo + self.span
        return (by, bx), (*block_range(lo, hi, valid), block_counts(valid), block_counts(covered))


# the bands of the frames being ranked, by tolerance, let go with the frame
_matchings: weakref.WeakKeyDictionary[Frame, dict[int, Matching]] = weakref.WeakKeyDictionary()


HEAT_FULL = 64  # 8-bit error at which the heat map is fully yellow
# The difference picture's colours: Okabe and Ito's palette ("Color Universal Design", 2002), whose
# colours stay apart for each kind of colour blindness; the wrong pixels' ramp grows in lightness
# too, so it reads in grey (tests/test_pictures.py checks them through the Machado 2009 simulation).
MATCHED = (64, 64, 64)  # covered pixels that cost nothing: grey, so the object's shape shows
HEAT_LOW = (213, 94, 0)  # vermillion: just over the tolerance
HEAT_HIGH = (240, 228, 66)  # yellow: HEAT_FULL/255 off and more
COVERAGE = (0, 114, 178)  # blue: drawn by one render only
NONFINITE = (204, 121, 167)  # reddish purple: NaN or Inf


def heat(error: np.ndarray, tolerance: float) -> np.ndarray:
    """(..., 3) u8 colours for 8-bit errors above the tolerance: vermillion just above it, to yellow
    at HEAT_FULL and beyond."""
    lo = int(tolerance) + 1
    t = np.clip((error.astype(np.float32) - lo) / max(HEAT_FULL - lo, 1), 0.0, 1.0)[..., None]
    low, high = np.array(HEAT_LOW, np.float32), np.array(HEAT_HIGH, np.float32)
    return np.rint(low + (high - low) * t).astype(np.uint8)


def diff_heatmap(student: Frame, reference: Frame, *, tolerance: float = TOLERANCE, silhouette: bool = True,
                 costs: bool = True) -> np.ndarray:
    """An RGB u8 image of what costs points: black outside both renders, grey where the pixels
    match (within the tolerance, or by the silhouette allowance), and only the pixels that count
    as wrong in colour: vermillion to yellow as the error grows, blue where one render alone
    covers the pixel, purple for NaN/Inf. `costs` False: the comparison costs no points (it
    matches well enough for full marks), so no pixel of it is in colour."""
    wrong = mismatches(student, reference, tolerance=tolerance, silhouette=silhouette)
    if not costs:
        wrong[:] = False
    out = np.zeros((*wrong.shape, 3), np.uint8)
    out[(student.covered | reference.covered) & ~wrong] = MATCHED
    err = _channel_max_abs(student.planes, reference.planes)
    out[wrong] = heat(err[wrong], tolerance)
    out[wrong & (student.covered != reference.covered)] = COVERAGE
    out[wrong & student.nonfinite] = NONFINITE
    return out
