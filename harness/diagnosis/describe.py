"""What differs in a failing term, in the picture's terms and with numbers, from the renders
alone (issue 27, point 2). Pure: numpy over the term renders the judge already has.

A TA looking at a wrong specular term says "your highlight covers half the sphere: it behaves like
an exponent below 1", not the name of an unrelated mistake. For each term the term checks found
wrong, these compare the student's term render with the reference's:
- an overall factor: the student's term is the reference's times k nearly everywhere;
- channels swapped: it is the reference's with its colour channels in another order;
- the lit and the dark side: lit where the light cannot reach, or lit and dark the wrong way round;
- the highlight (specular term): its size as the exponent it behaves like (a Phong lobe's area at
  half its peak goes as 1/n), where it sits against the reference's, its peak and its colour.
Nothing here knows the catalogue: it says what the pictures show, for mistakes no one wrote down.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from ..frame import Frame
from ..results import Phrase, Status, TermResult, phrase

AGREE = 0.9  # the share of lit pixels a description must explain, to be said
FACTOR = 0.06  # an overall factor this far from 1 is worth saying
SIZE = 1.5  # a highlight this many times larger (or smaller) than the reference's
PEAK = 0.15  # a peak this much brighter or darker
COLOUR = 0.12  # a highlight colour this far apart (the channels' shares)
_CHANNELS = ("red", "green", "blue")


def describe(terms: tuple[TermResult, ...], student: Sequence[Frame], reference: Sequence[Frame], *,
             shininess: float, tolerance: float) -> tuple[Phrase, ...]:
    """The descriptions of each exercised term that is not right, in the order of `terms`."""
    out: list[Phrase] = []
    for t, s, r in zip(terms, student, reference, strict=True):
        if not t.exercised or t.status is Status.PASS or not t.present:
            continue
        out += describe_term(t.term, s, r, shininess=shininess, tolerance=tolerance)
    return tuple(out)


def fed_elsewhere(terms: tuple[TermResult, ...], frame: Frame, student: Sequence[Frame], reference: Sequence[Frame],
                  *, tolerance: float) -> tuple[str, ...]:
    """The terms whose own render shows nothing while the full render has them: what the full render
    holds beyond the other terms' renders lights where the reference's term does (a highlight in
    the diffuse colour vanishes when the diffuse inputs are switched off for the term render)."""
    out = []
    for i, t in enumerate(terms):
        if not t.exercised or t.present or t.status is Status.PASS:
            continue
        box = _box(reference[i].valid)  # only pixels the reference's term covers are looked at
        if box is None:
            continue
        full = _rgb(frame, box)
        rest = full - sum((_rgb(f, box) for j, f in enumerate(student) if j != i), np.zeros_like(full))
        lit_r = reference[i].valid[box] & (_lum(_rgb(reference[i], box)) > 2 * tolerance)
        if lit_r.sum() >= 20 and float((rest.max(axis=0) > 2 * tolerance)[lit_r].mean()) > 0.5:
            out.append(t.term)
    return tuple(out)


def describe_render(student: Frame, reference: Frame, *, tolerance: float) -> tuple[Phrase, ...]:
    """Without term renders (an assignment without term checks): what the full renders show, an
    overall factor or channels swapped (the lit side has ambient light on the full render)."""
    valid = student.valid & reference.valid
    box = _box(valid)  # every measure below is over pixels both cover
    if box is None:
        return ()
    both = valid[box]
    s, r = _planes(student, box), _planes(reference, box)
    over = _sum_over(tolerance)
    lit_r, lit_s = both & (_sums(r) >= over), both & (_sums(s) >= over)
    if lit_r.sum() < 20:
        return ()
    lit = _Lit.of(s, r, lit_r, lit_s)
    found = _swapped("render", lit, tolerance) or _factor("render", lit, tolerance)
    return (found,) if found is not None else ()


def _digits(x: float) -> float:
    """Three significant digits: a ratio far from 1 keeps its size (0.004, not 0.0)."""
    return float(f"{x:.3g}")


Box = tuple[slice, slice]


def _box(mask: np.ndarray) -> Box | None:
    """The rows and columns that hold the mask's pixels (None: it has none): a crop that leaves
    every masked measure as it is, and a centroid's offset too."""
    rows, cols = np.flatnonzero(mask.any(axis=1)), np.flatnonzero(mask.any(axis=0))
    if not len(rows):
        return None
    return slice(int(rows[0]), int(rows[-1]) + 1), slice(int(cols[0]), int(cols[-1]) + 1)


def _rgb(frame: Frame, box: Box) -> np.ndarray:
    """The box of the frame's 8-bit planes, a channel a plane (3, h, w), as int16: differences and
    sums of a few frames stay exact, and every mean or ratio below is the float64 one of those
    integers, so the descriptions are the same as over float64 copies, for a fraction of the work."""
    return frame.planes[:, box[0], box[1]].astype(np.int16)


def _lum(rgb: np.ndarray) -> np.ndarray:
    """The mean of the channels, as float64 (the same values as `mean` over them)."""
    out: np.ndarray = (rgb[0] + rgb[1] + rgb[2]) / 3.0
    return out


def _planes(frame: Frame, box: Box) -> np.ndarray:
    """The box of the frame's 8-bit planes (3, h, w), as they are: what is taken out of them is
    made int16 when it is differenced (`_Lit`)."""
    return frame.planes[:, box[0], box[1]]


def _sums(planes: np.ndarray) -> np.ndarray:
    """The sum of the channels (h, w) u16: three times `_lum`, in integers. A brightness compared
    with a value goes through `_sum_over`, and a mean is its sum / 3.0: the same float64 values."""
    out: np.ndarray = np.add(planes[0], planes[1], dtype=np.uint16)
    out += planes[2]
    return out


def _sum_over(x: float, *, strict: bool = True) -> int:
    """The least sum of channels whose mean (sum / 3.0, as `_lum` works it out) is over `x` (or at
    least `x`): the mean grows with the sum, so `lum > x` is `sum >= _sum_over(x)` exactly."""
    n = max(0, math.floor(3 * x) - 2)
    while not (n / 3.0 > x if strict else n / 3.0 >= x):
        n += 1
    return n


def describe_term(term: str, student: Frame, reference: Frame, *, shininess: float, tolerance: float
                  ) -> list[Phrase]:
    valid = student.valid & reference.valid
    box = _box(valid)  # every measure below is over pixels both cover
    if box is None:
        return []
    both = valid[box]
    s, r = _planes(student, box), _planes(reference, box)
    sum_s, sum_r = _sums(s), _sums(r)
    over = _sum_over(tolerance)
    lit_r, lit_s = both & (sum_r >= over), both & (sum_s >= over)
    out: list[Phrase] = []
    # the dark side is where N.L < 0: the diffuse term's (a highlight's surroundings are dark too)
    side = _sides(term, lit_s, lit_r, both) if term == "diffuse" else None
    if side is not None:
        out.append(side)
        return out  # a term lit on the wrong side has no factor or highlight to compare
    if lit_r.sum() < 20:
        return out
    lit = _Lit.of(s, r, lit_r, lit_s)
    swapped = _swapped(term, lit, tolerance)
    if swapped is not None:
        return [swapped]
    factor = _factor(term, lit, tolerance)
    if factor is not None:
        out.append(factor)
    if term == "specular":
        out += _highlight(s, r, sum_s, sum_r, both, shininess=shininess, tolerance=tolerance)
    return out


def _sides(term: str, lit_s: np.ndarray, lit_r: np.ndarray, both: np.ndarray) -> Phrase | None:
    """Lit where the reference is dark: on the wrong side altogether, or on the dark side too."""
    dark = both & ~lit_r
    if dark.sum() < 20 or lit_r.sum() < 20:
        return None
    on_dark = float((lit_s & dark).sum() / dark.sum())
    on_lit = float((lit_s & lit_r).sum() / lit_r.sum())
    if on_dark > 0.5 and on_lit < 0.5:
        return phrase("lit-wrong-side", term=term, dark=round(on_dark, 3), lit=round(on_lit, 3))
    if on_dark > 0.25 and on_lit > 0.8:
        return phrase("lit-dark-side", term=term, dark=round(on_dark, 3))
    return None


@dataclass(frozen=True)
class _Lit:
    """The pixels either render lights (`_pixels` of them, a channel a row), for the channel and
    factor checks: taken out once for both."""

    s: np.ndarray  # (3, n) int16: the student's
    r: np.ndarray  # (3, n) int16: the reference's
    by_reference: np.ndarray  # (n,) bool: those the reference lights
    extra: int  # pixels the student lights and the reference does not

    @classmethod
    def of(cls, s: np.ndarray, r: np.ndarray, lit_r: np.ndarray, lit_s: np.ndarray) -> _Lit:
        lit = (lit_r | lit_s).ravel()
        return cls(_pixels(s, lit).astype(np.int16), _pixels(r, lit).astype(np.int16), lit_r.ravel().compress(lit),
                   int(np.count_nonzero(lit_s & ~lit_r)))


def _pixels(rgb: np.ndarray, mask: np.ndarray) -> np.ndarray:
    """The masked pixels of a (3, h, w) array, a channel a row (3, n): `compress` of the flat
    planes, several times faster than indexing by the 2-d mask."""
    return rgb.reshape(3, -1).compress(mask.ravel(), axis=1)


def _swapped(term: str, lit: _Lit, tolerance: float) -> Phrase | None:
    """The student's term as the reference's with its colour channels in another order, where that
    explains nearly every lit pixel (and the order they have does not)."""
    s, r = lit.s, lit.r
    n = s.shape[1]
    if not n:
        return None
    near: dict[tuple[int, int], np.ndarray] = {}

    def share(order: tuple[int, ...]) -> float:
        """The share of the pixels whose channel i is within the tolerance of the reference's order[i]."""
        for i, o in enumerate(order):
            if (i, o) not in near:  # each pair of channels worked out once, for the orders that ask
                near[i, o] = np.abs(s[i] - r[o]) <= tolerance
        return float(np.count_nonzero(near[0, order[0]] & near[1, order[1]] & near[2, order[2]]) / n)

    if share((0, 1, 2)) >= AGREE:
        return None
    for order in itertools.permutations(range(3)):
        if order != (0, 1, 2) and share(order) >= AGREE:
            # a channel that is not where it was in the reference: the student's `order[i]`
            moved = [(_CHANNELS[i], _CHANNELS[o]) for i, o in enumerate(order) if i != o]
            return phrase("channels-swapped", term=term, channels=tuple(f"{a} <- {b}" for a, b in moved))
    return None


def _factor(term: str, lit: _Lit, tolerance: float) -> Phrase | None:
    """The student's term as the reference's times k, where that explains nearly every lit pixel."""
    lit_r = int(np.count_nonzero(lit.by_reference))
    if lit.extra > 0.1 * lit_r:
        return None
    room = lit.by_reference & (lit.s.max(axis=0) < 254.5)  # a saturated pixel (255) cannot show the factor
    s_room, r_room = lit.s.compress(room, axis=1), lit.r.compress(room, axis=1)
    r_flat = r_room.ravel().astype(np.int64)  # integer sums: exact, as the float64 ones were (no BLAS threads)
    rr = float(np.dot(r_flat, r_flat))
    if rr <= 0 or s_room.shape[1] < 0.5 * lit_r:
        return None
    k = float(np.dot(s_room.ravel().astype(np.int64), r_flat)) / rr
    if abs(k - 1) < FACTOR or k <= 0:
        return None
    first, last = _agrees(k, max(tolerance, 2.0))  # looked up by r
    both = (s_room >= first.take(r_room)) & (s_room <= last.take(r_room))
    if float((both[0] & both[1] & both[2]).mean()) < AGREE:
        return None
    return phrase("term-factor", term=term, factor=round(k, 3))


def _agrees(k: float, tolerance: float) -> tuple[np.ndarray, np.ndarray]:
    """(first, last), (256,) int16 each: for each r, the s with |s - clip(k r, 0, 255)| <= tolerance
    as float64 works it out for a pixel are those from first[r] to last[r] (none where first >
    last). For each r they are a run (the rounded difference grows with s), so each run's ends are
    found among the few s around k r, by the same steps: the same answers as working out every
    pixel, for a fraction of the work."""
    c = np.clip(k * np.arange(256, dtype=np.float64), 0, 255)
    near = (np.floor(c - tolerance) - 1)[:, None] + np.arange(int(2 * tolerance) + 4)  # every s that may agree
    ok = (np.abs(near - c[:, None]) <= tolerance) & (near >= 0) & (near <= 255)
    found = ok.any(axis=1)
    rows = np.arange(256)
    first = np.where(found, near[rows, ok.argmax(axis=1)], 1).astype(np.int16)  # whole numbers, 0 to 255
    last = np.where(found, near[rows, ok.shape[1] - 1 - ok[:, ::-1].argmax(axis=1)], 0).astype(np.int16)
    return first, last


def _highlight(s: np.ndarray, r: np.ndarray, sum_s: np.ndarray, sum_r: np.ndarray, both: np.ndarray, *,
               shininess: float, tolerance: float) -> list[Phrase]:
    """The highlight's size, place, peak and colour against the reference's; `sum_s` and `sum_r`
    the channels' sums (`_sums`): the lit pixels' means are those over 3.0."""
    # sums are >= 0, so the largest over `both` (which holds pixels) is that of the sums kept there
    top_s, top_r = int(np.where(both, sum_s, 0).max()), int(np.where(both, sum_r, 0).max())
    peak_s, peak_r = top_s / 3.0, top_r / 3.0
    if peak_r <= 2 * tolerance or peak_s <= 2 * tolerance:
        return []
    spot_s = both & (sum_s >= _sum_over(peak_s / 2, strict=False))
    spot_r = both & (sum_r >= _sum_over(peak_r / 2, strict=False))
    area_s, area_r = int(spot_s.sum()), int(spot_r.sum())
    out: list[Phrase] = []
    ratio = area_s / area_r
    if ratio >= SIZE or ratio <= 1 / SIZE:  # a lobe cos^n: its area at half the peak goes as 1/n
        out.append(phrase("highlight-size", ratio=_digits(ratio), exponent=_digits(shininess / ratio),
                          shininess=shininess))
    ys, xs = np.nonzero(spot_s)
    yr, xr = np.nonzero(spot_r)
    ws, wr = sum_s[spot_s] / 3.0, sum_r[spot_r] / 3.0
    dx = float((xs * ws).sum() / ws.sum() - (xr * wr).sum() / wr.sum())
    dy = float((ys * ws).sum() / ws.sum() - (yr * wr).sum() / wr.sum())
    if np.hypot(dx, dy) > max(3.0, 0.5 * np.sqrt(area_r)):
        out.append(phrase("highlight-moved", dx=round(dx), dy=round(dy)))
    if abs(peak_s / peak_r - 1) > PEAK and max(peak_s, peak_r) < 254:
        out.append(phrase("highlight-peak", factor=round(peak_s / peak_r, 2)))
    col_s, col_r = _pixels(s, spot_s).sum(axis=1) / area_s, _pixels(r, spot_r).sum(axis=1) / area_r
    share_s, share_r = col_s / max(col_s.sum(), 1e-9), col_r / max(col_r.sum(), 1e-9)
    if float(np.abs(share_s - share_r).max()) > COLOUR:
        out.append(phrase("highlight-colour", colour=tuple(int(round(c)) for c in col_s),
                          reference=tuple(int(round(c)) for c in col_r)))
    return out
