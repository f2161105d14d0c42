"""compare and score are pure: synthetic frames, exact numbers."""

from __future__ import annotations

import numpy as np
import pytest

from shadergrade.frame import Frame
from shadergrade.grading.compare import compare
from shadergrade.grading.score import case_credit, curve, status_for, term_result
from shadergrade.results import Status
from shadergrade.scene import CreditSpec


def frame(value=0.5, size=16, covered=None) -> Frame:
    size = size if covered is None else covered.shape[0]
    rgb = np.full((size, size, 3), value, np.float32)
    cov = np.ones((size, size), bool) if covered is None else covered
    rgb[~cov] = 0.0
    return Frame(rgb, cov, cov & ~np.isfinite(rgb.sum(-1)))


def test_identical_frames_match_fully():
    c = compare(frame(), frame())
    assert (c.pixels, c.matched, c.coverage_errors, c.max_abs_error) == (256, 256, 0, 0)


def test_difference_within_tolerance_matches_and_beyond_does_not():
    assert compare(frame(0.5), frame(0.5 + 4 / 255), tolerance=4).match_fraction == 1.0
    c = compare(frame(0.5), frame(0.5 + 5 / 255), tolerance=4)
    assert c.match_fraction == 0.0 and c.max_abs_error == 5
    assert c.worst is not None and c.worst.expected == (133, 133, 133) and c.worst.actual == (128, 128, 128)


def test_nan_pixels_are_counted_and_never_match():
    s = frame()
    s.rgb[2, 3] = np.nan
    s = Frame(s.rgb, s.covered, s.covered & ~np.isfinite(s.rgb.sum(-1)))
    c = compare(s, frame(), silhouette=False)
    assert c.nonfinite == 1 and c.matched == 255


def test_pixels_covered_by_one_render_only_are_coverage_errors():
    half = np.zeros((16, 16), bool)
    half[:, :8] = True
    c = compare(frame(covered=half), frame(), silhouette=True)
    assert c.pixels == 256 and c.reference_only == 128
    # the student's own edge runs through the reference's inside, where the reference has no
    # silhouette: nothing there is excused
    assert c.coverage_errors == 128 and c.matched == 128
    c = compare(frame(), frame(covered=half), silhouette=True)  # the other way round, the edge is the reference's
    assert c.student_only == 128 and c.coverage_errors == 128 - 16 and c.matched == 128 + 16


@pytest.mark.parametrize("keep", ["stipple", "checkerboard", "columns"])
def test_holes_get_no_silhouette_allowance_and_are_counted_as_holes(keep):
    """Only the reference's outline is excused: a pixel beside a hole the student cut is not
    (every pixel of a stipple is on the student's own outline)."""
    ref = np.zeros((32, 32), bool)
    ref[4:28, 4:28] = True
    y, x = np.mgrid[:32, :32]
    kept = {"stipple": (x % 2 == 0) & (y % 2 == 0), "checkerboard": (x + y) % 2 == 0, "columns": x % 4 == 0}[keep]
    c = compare(frame(covered=ref & kept), frame(covered=ref))
    assert c.match_fraction < kept.mean() + 0.2  # the outline's band apart, as many as are kept
    assert c.student_only == 0 and c.holes > 0.75 * c.coverage_errors


def test_a_shifted_outline_is_no_hole():
    ref = np.zeros((32, 32), bool)
    ref[8:24, 8:24] = True
    c = compare(frame(covered=np.roll(ref, 4, axis=1)), frame(covered=ref))
    assert c.reference_only > 0 and c.holes == 0


def test_a_comparison_over_no_pixels_matches_nothing():
    from shadergrade.grading.compare import match_fractions

    empty = frame(covered=np.zeros((16, 16), bool))
    assert compare(empty, empty).match_fraction == 0.0
    assert compare(frame(1.0), empty, active_only=True).pixels == 256  # the student's lit pixels are the set
    assert match_fractions(empty, [empty, frame()]) == [0.0, 0.0]
    assert match_fractions(frame(), [empty]) == [0.0]


def test_silhouette_allowance_absorbs_a_one_pixel_shift_only():
    ref = np.zeros((32, 32), bool)
    ref[8:24, 8:24] = True
    shifted = np.roll(ref, 1, axis=1)
    assert compare(frame(covered=shifted), frame(covered=ref)).match_fraction == 1.0
    assert compare(frame(covered=shifted), frame(covered=ref), silhouette=False).match_fraction < 0.95
    far = np.roll(ref, 3, axis=1)
    assert compare(frame(covered=far), frame(covered=ref)).match_fraction < 0.9


def test_active_only_counts_just_the_lit_pixels():
    ref = frame(0.0)
    ref.rgb[:4] = 1.0
    stu = frame(0.0)
    c = compare(stu, ref, active_only=True)
    assert c.pixels == 64 and c.matched == 0


@pytest.mark.parametrize("fraction, credit", [(1.0, 1.0), (0.99, 1.0), (0.895, 0.5), (0.80, 0.0), (0.5, 0.0)])
def test_credit_curve_is_linear_between_zero_and_full(fraction, credit):
    assert curve(fraction, CreditSpec()) == pytest.approx(credit)


def test_case_credit_blends_full_render_and_terms():
    spec = CreditSpec()
    full = compare(frame(), frame())
    good = term_result("ambient", full, exercised=True, present=True, credit=spec)
    bad = term_result("specular", compare(frame(0.0), frame(1.0)), exercised=True, present=False, credit=spec)
    unused = term_result("diffuse", full, exercised=False, present=False, credit=spec)
    assert case_credit(full, (good, unused), spec) == 1.0
    # a perfect image with a wrong term cannot get full marks: 0.5 * 1 + 0.5 * mean(1, 0)
    assert case_credit(full, (good, bad), spec) == pytest.approx(0.75)
    assert status_for(0.75) is Status.PARTIAL and status_for(0.0) is Status.FAIL and status_for(1.0) is Status.PASS


def test_huge_finite_colours_are_not_nan_and_opposite_infinities_raise_no_warning():
    import warnings

    rgb = np.zeros((4, 4, 3), np.float32)
    rgb[0, 0] = (3e38, 3e38, 3e38)  # finite: clamps to white, as a window shows it
    rgb[1, 1] = (np.inf, -np.inf, 0)  # what undefined inputs can read
    rgb[2, 2] = (0, np.nan, 0)
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # as pytest runs: a warning is a failure
        frame = Frame.from_rgb(rgb, np.ones((4, 4), bool))
    assert sorted(zip(*np.nonzero(frame.nonfinite), strict=True)) == [(1, 1), (2, 2)]
    assert tuple(frame.planes[:, 0, 0]) == (255, 255, 255)


@pytest.mark.parametrize("active_only", [False, True])
@pytest.mark.parametrize("stats", [False, True])
def test_frames_alike_to_the_bit_compare_as_the_full_search_would(active_only, stats, monkeypatch):
    """compare's shortcut for two NaN-free frames with the same pixels (most term renders of a
    batch) gives the Comparison the full search gives for the same frames, worst pixel included."""
    import shadergrade.grading.compare as cmp

    rng = np.random.default_rng(7)
    planes = rng.integers(0, 256, (3, 30, 40)).astype(np.uint8)
    planes[:, :, :12] //= 64  # a dark part, under the tolerance: out of an active-only set
    covered = np.zeros((30, 40), bool)
    covered[5:27, 3:33] = rng.uniform(size=(22, 30)) > 0.15

    def pair(shared: bool) -> tuple[Frame, Frame]:  # two frames, same bytes; shared NaN masks or not
        return tuple(Frame.from_planes(planes.copy(), covered.copy(), None if shared else np.zeros((30, 40), bool))
                     for _ in range(2))  # type: ignore[return-value]

    slow = compare(*pair(False), tolerance=4, active_only=active_only, stats=stats)
    monkeypatch.setattr(cmp, "_judged", lambda *a, **k: pytest.fail("the full search ran"))
    fast = compare(*pair(True), tolerance=4, active_only=active_only, stats=stats)
    assert fast == slow
    assert fast.matched == fast.pixels > 0 and (fast.worst is not None) == stats
    assert (fast.pixels == covered.sum()) == (not active_only)  # the set each option asks for


@pytest.mark.parametrize("tolerance", [0, 1, 3, 4.5, 127, 128, 255])
def test_match_fractions_is_compare_without_the_silhouette_allowance(tolerance):
    """The ranking shortcut (one wrapped difference per channel) counts exactly what compare does,
    also where the tolerance band is cut off at 0 or 255."""
    from shadergrade.grading.compare import match_fractions

    rng = np.random.default_rng(int(tolerance * 10))
    cov = rng.uniform(size=(24, 24)) > 0.2
    base = rng.integers(0, 256, (24, 24, 3)) / 255.0
    base[:4] = 0.0
    base[4:8] = 1.0  # the band's ends
    student = Frame.from_rgb(base.astype(np.float32), cov)
    others = []
    for shift in (-6, -5, -4, 0, 1, 4, 5, 200, -200):
        noisy = base + rng.integers(-abs(shift), abs(shift) + 1, base.shape) / 255.0
        others.append(Frame.from_rgb(noisy.astype(np.float32), rng.uniform(size=(24, 24)) > 0.1))
    got = match_fractions(student, others, tolerance=tolerance)
    want = [compare(student, o, tolerance=tolerance, silhouette=False).match_fraction for o in others]
    assert got == pytest.approx(want, abs=1e-12)
    assert len(set(got)) > 3  # the cases differ: a test that can fail


def _ranked_frames(seed: int) -> tuple[Frame, list[Frame]]:
    """A student and frames that match it from not at all to every pixel, some with NaN."""
    rng = np.random.default_rng(seed)
    cov = rng.uniform(size=(30, 30)) > 0.15
    base = rng.integers(0, 256, (30, 30, 3)) / 255.0
    base[rng.uniform(size=(30, 30)) < 0.03] = np.nan
    student = Frame.from_rgb(base.astype(np.float32), cov)
    others = []
    for share in (0.0, 0.2, 0.5, 0.85, 0.89, 0.9, 0.91, 0.95, 0.99, 1.0):
        off = np.where(rng.uniform(size=(30, 30, 1)) < share, base, rng.integers(0, 256, (30, 30, 3)) / 255.0)
        others.append(Frame.from_rgb(off.astype(np.float32), cov | (rng.uniform(size=(30, 30)) > 0.97)))
    return student, others


@pytest.mark.parametrize("nan_matches_nan", [False, True])
@pytest.mark.parametrize("floor", [0.5, 0.9, 0.95])
def test_a_floor_only_cuts_short_the_fractions_below_it(floor, nan_matches_nan):
    """With a floor, a fraction at or above it is exact and one below it comes back as an upper
    bound still below it: whether a frame reaches the floor, and which frame is best, come out
    as without it (diagnosis's bar, MIN_MATCH; the variant search's best so far)."""
    from shadergrade.grading.compare import Matching, match_fractions

    student, others = _ranked_frames(int(floor * 100) + nan_matches_nan)
    exact = match_fractions(student, others, nan_matches_nan=nan_matches_nan)
    cut = match_fractions(student, others, nan_matches_nan=nan_matches_nan, floor=floor)
    for e, c in zip(exact, cut, strict=True):
        assert c == e if e >= floor else e <= c < floor
    assert any(c != e for e, c in zip(exact, cut, strict=True))  # the floor cut some short: a test that can fail
    # float64, as they always were: round(m, 4) of a diagnosis rounds numpy's way (a finding's
    # mean of 0.96375 is 0.9638 so, 0.9637 as a Python float)
    assert all(type(e) is np.float64 for e in exact if e)
    assert sum(e >= floor for e in exact) >= 2
    m = Matching.of(student)
    assert Matching.of(student) is m  # one band a frame and tolerance, asked again and again
    assert [m.fraction(o, nan_matches_nan=nan_matches_nan) for o in others] == exact


def _shaded_frames(seed: int, shape: tuple[int, int]) -> tuple[Frame, list[Frame]]:
    """A smoothly shaded student (a block's values lie close together, as a lit surface's do) and
    frames that match it nowhere, in part or everywhere: shifted colours, a moved outline, a box of
    their own, one covering nothing."""
    rng = np.random.default_rng(seed)
    h, w = shape
    y, x = np.mgrid[:h, :w] / max(h, w)
    cov = (y - 0.5) ** 2 + (x - 0.5) ** 2 < 0.16
    shade = np.stack([0.2 + 0.6 * x, 0.1 + 0.8 * y, 0.5 + 0.3 * x * y], axis=-1)
    student = shade.copy()
    student[rng.uniform(size=shape) < 0.02] = np.nan
    others = []
    for i, (shift, share) in enumerate(((0, 1.0), (3, 1.0), (5, 1.0), (12, 1.0), (40, 0.5), (0, 0.93), (0, 0.6),
                                        (90, 0.95))):
        off = np.where(rng.uniform(size=(h, w, 1)) < share, shade + shift / 255.0, 1.0 - shade)
        moved = np.roll(cov, int(rng.integers(-2, 3)) if i > 1 else 0, axis=int(rng.integers(0, 2)))
        others.append(Frame.from_rgb(off.astype(np.float32), moved))
    corner = np.zeros(shape, bool)
    corner[-5:, -7:] = True
    others += [Frame.from_rgb(shade.astype(np.float32), corner), Frame.from_rgb(shade.astype(np.float32),
                                                                              np.zeros(shape, bool))]
    return Frame.from_rgb(student.astype(np.float32), cov), others


@pytest.mark.parametrize("tolerance", [0, 4, 8.5, 130])
@pytest.mark.parametrize("shape", [(64, 64), (37, 53), (200, 90)])
def test_a_sketch_bounds_the_fraction_from_above(tolerance, shape):
    """A frame's sketch (per block of the image's grid: its covered count and each channel's range)
    bounds its exact match fraction from above, for any student and tolerance, on images whose
    sides are no multiple of the block. A Deferred frame is then read only when the bound does not
    put it below the floor, and the fraction that comes back is as for the frame itself: exact at
    or above the floor, below it otherwise."""
    from shadergrade.frame import Sketch
    from shadergrade.grading.compare import Deferred, Matching, match_fractions

    student, others = _shaded_frames(int(tolerance) + shape[1], shape)
    m = Matching.of(student, tolerance=tolerance)
    exact = match_fractions(student, others, tolerance=tolerance, nan_matches_nan=True)
    sketches = [Sketch.of(o) for o in others]
    bounds = [m.bound(s) for s in sketches if s is not None]
    assert all(b >= e for b, e in zip(bounds, exact, strict=True)), (bounds, exact)
    read = []
    for floor in (0.5, 0.9, 0.99):
        deferred = [Deferred(s, lambda o=o: read.append(o) or o) for s, o in zip(sketches, others, strict=True)]
        got = [m.fraction(d, floor=floor, nan_matches_nan=True) for d in deferred]
        for e, g in zip(exact, got, strict=True):
            assert g == e if e >= floor else g < floor
    assert 0 < len(read) < 3 * len(others)  # some read, some told apart by their sketch alone: a test that can fail
    assert sum(e >= 0.9 for e in exact) >= 1 and sum(0 < e < 0.9 for e in exact) >= 1


def test_a_frame_with_nan_has_no_sketch_and_a_cached_frame_the_same_one():
    """A frame with NaN is always read whole (a sketch knows no NaN); a frame back from the cache's
    crop (Frame.from_window) has the sketch of the frame it was made from."""
    from shadergrade.frame import Sketch

    student, others = _shaded_frames(1, (40, 40))
    assert Sketch.of(student) is None
    frame = others[1]
    top, bottom, left, right = frame.box
    back = Frame.from_window(frame.covered, None, frame.box, frame.planes[:, top:bottom, left:right].copy(),
                             frame.planes[:, 0, 0].copy(), exact=True)
    a, b = Sketch.of(frame), Sketch.of(back)
    assert (a.box, a.covered_count, a.origin) == (b.box, b.covered_count, b.origin)
    for x, y in ((a.counts, b.counts), (a.lo, b.lo), (a.hi, b.hi)):
        assert np.array_equal(x, y)
    assert int(a.counts.sum()) == frame.covered_count and a.lo.shape[1:] == a.counts.shape


def test_a_frames_band_is_let_go_with_the_frame():
    """The band kept for a frame ranked against many must not keep the frame: a batch worker ranks
    some 30 frames a student, and each held on would grow it by megabytes a student."""
    import gc
    import weakref

    from shadergrade.grading import compare as cmp

    student, others = _ranked_frames(5)
    before = len(cmp._matchings)
    m = cmp.Matching.of(student)
    assert [m.fraction(o) for o in others] == cmp.match_fractions(student, others)
    alive = weakref.ref(student)
    del student, m
    assert alive() is None  # gone at once, without waiting for the cycle collector
    gc.collect()
    assert len(cmp._matchings) == before


def test_the_variant_search_with_its_floor_picks_as_the_plain_maximum_does():
    """best_variant asks each frame with the best so far as its floor; the frame it picks is the
    first of the best, as `max` over the exact fractions picks it, ties included."""
    from shadergrade.grading import judge
    from shadergrade.grading.compare import compare, match_fractions

    rules = judge.Rules(tolerance=4.0, silhouette=False, credit=CreditSpec())
    student, others = _ranked_frames(3)
    for order in ([0, 3, 9, 5, 9], [9, 1, 2], [4, 4, 2, 6], [8, 0, 9, 9, 1], [2, 1, 0]):
        refs = [others[i] for i in order]
        exact = match_fractions(student, refs)
        want = max(range(len(refs)), key=lambda i: exact[i])
        first = compare(student, refs[0], tolerance=4.0, silhouette=False)
        k, full = judge.best_variant(student, first, refs, rules)
        better = compare(student, refs[want], tolerance=4.0, silhouette=False)
        assert (k, full) == ((want, better) if want and better.matched > first.matched else (0, first)), order


def _silhouette_by_definition(student: Frame, reference: Frame, tolerance: int) -> np.ndarray:
    """compare's pixels that do not match, worked out pixel by pixel from its docstring: in either
    coverage and off by more than the tolerance in a channel (NaN never matches), unless the pixel
    is on the reference's outline and matches the other render one pixel away (a pixel only the
    reference covers: the reference's against the student's neighbour)."""
    h, w = student.covered.shape
    s, r = student.planes.astype(int), reference.planes.astype(int)
    s_ok, r_ok, s_cov = student.valid, reference.valid, student.covered
    wrong = np.zeros((h, w), bool)
    for y in range(h):
        for x in range(w):
            if not (s_cov[y, x] or reference.covered[y, x]):
                continue
            if s_ok[y, x] and r_ok[y, x] and np.abs(s[:, y, x] - r[:, y, x]).max() <= tolerance:
                continue
            near = [(y + dy, x + dx) for dy in (-1, 0, 1) for dx in (-1, 0, 1) if (dy, dx) != (0, 0)
                    and 0 <= y + dy < h and 0 <= x + dx < w]
            if reference.edge[y, x] and (
                    (s_ok[y, x] and any(r_ok[q] and np.abs(s[:, y, x] - r[:, q[0], q[1]]).max() <= tolerance
                                        for q in near))
                    or (r_ok[y, x] and not s_cov[y, x]
                        and any(s_ok[q] and np.abs(r[:, y, x] - s[:, q[0], q[1]]).max() <= tolerance
                                for q in near))):
                continue
            wrong[y, x] = True
    return wrong


@pytest.mark.parametrize("seed", range(6))
def test_the_silhouette_allowance_is_its_definition_also_at_the_image_border(seed):
    """Shifted discs, some cut by the image's border, with noise and NaN: the pixels compare counts
    as wrong are those its definition gives, pixel by pixel."""
    from shadergrade.grading.compare import mismatches

    rng = np.random.default_rng(seed)
    h, w = 20, 24
    yy, xx = np.mgrid[:h, :w]
    cy, cx = rng.uniform(-2, h + 2), rng.uniform(-2, w + 2)  # the disc may reach past any border
    radius = rng.uniform(5, 11)
    ref_cov = (yy - cy) ** 2 + (xx - cx) ** 2 < radius ** 2
    dy, dx = rng.integers(-1, 2, 2)
    stu_cov = (yy - cy - dy) ** 2 + (xx - cx - dx) ** 2 < radius ** 2
    shade = np.clip(0.2 + 0.05 * xx + 0.03 * yy, 0, 1)[..., None] * np.array([1.0, 0.8, 0.6])
    ref = Frame.from_rgb(np.where(ref_cov[..., None], shade, 0).astype(np.float32), ref_cov)
    stu_rgb = np.where(stu_cov[..., None], shade + rng.integers(-6, 7, shade.shape) / 255.0, 0).astype(np.float32)
    stu_rgb[rng.uniform(size=(h, w)) < 0.02] = np.nan
    stu = Frame.from_rgb(stu_rgb, stu_cov)
    want = _silhouette_by_definition(stu, ref, 4)
    got = mismatches(stu, ref, tolerance=4)
    assert np.array_equal(got, want)
    # the allowance was at work: without it, more pixels are wrong
    assert np.count_nonzero(mismatches(stu, ref, tolerance=4, silhouette=False)) > np.count_nonzero(want)


def test_planes_round_clamp_and_zero_nans_as_a_unorm8_window_shows_them():
    """The 8-bit planes are round(clamp(255 x, 0, 255)) channel by channel, NaN as 0: written
    out here the slow way, on the values where a shortcut could differ."""
    rng = np.random.default_rng(7)
    edges = np.array([np.nan, np.inf, -np.inf, -0.0, 0.0, 1e38, -1e38, 1.0, 2.0, -0.001,
                      0.5 / 255, 1.5 / 255, 254.5 / 255, 0.998, 1.002], np.float32)
    values = np.concatenate([edges, rng.uniform(-0.5, 1.5, 4000).astype(np.float32),
                             (rng.integers(0, 256, 1000) / 255.0 + 0.5 / 255).astype(np.float32)])
    rgb = np.resize(values, 3 * 40 * 42).reshape(40, 42, 3)
    got = Frame.from_rgb(rgb, np.ones((40, 42), bool)).planes
    want = np.zeros((3, 40, 42), np.uint8)
    for c in range(3):
        for y in range(40):
            for x in range(42):
                v = float(rgb[y, x, c])
                if v == v:  # not NaN
                    with np.errstate(over="ignore"):  # 1e38 * 255 is inf, then 255
                        scaled = float(np.float32(np.float32(v) * np.float32(255.0)) + np.float32(0.5))
                    want[c, y, x] = int(min(max(np.float32(scaled), 0.0), 255.0))
    assert got.dtype == np.uint8 and got.shape == (3, 40, 42)
    assert (got == want).all()


def test_planes_equal_the_clip_then_zero_nans_formula_on_every_kind_of_float():
    """Random bit patterns (every exponent, denormals, NaNs with payloads, infinities) and values
    near each 8-bit step: byte for byte what clip, then NaN to 0, gives."""
    rng = np.random.default_rng(11)
    bits = rng.integers(0, 2**32, 3 * 256 * 256, dtype=np.uint64).astype(np.uint32).view(np.float32)
    steps = (rng.integers(0, 256, 3 * 256 * 256) + rng.uniform(0.49, 0.51, 3 * 256 * 256)) / 255.0
    for values in (bits, steps.astype(np.float32)):
        rgb = values.reshape(256, 256, 3)
        with np.errstate(over="ignore", invalid="ignore"):
            x = np.ascontiguousarray(np.moveaxis(rgb, -1, 0)) * 255.0
            x += 0.5
            np.clip(x, 0.0, 255.0, out=x)
        x[np.isnan(x)] = 0.0
        assert (Frame.from_rgb(rgb, np.ones((256, 256), bool)).planes == x.astype(np.uint8)).all()


def test_a_drawn_frame_without_nan_takes_the_one_pass_clamp_and_gets_the_same_bytes():
    """Frame.drawn clamps a frame with no NaN or Inf in one pass (clip) rather than fmax and fmin:
    random finite bit patterns (every exponent, denormals, -0, 3e38 whose 255x overflows) and
    values at each 8-bit step give the bytes of the NaN-proof conversion. (All 2**32 float32
    patterns were compared once: CHANGELOG.)"""
    from shadergrade.frame import _unorm8

    rng = np.random.default_rng(13)
    bits = rng.integers(0, 2**32, 3 * 128 * 128, dtype=np.uint64).astype(np.uint32).view(np.float32)
    bits = np.where(np.isfinite(bits), bits, np.float32(3e38))
    steps = ((rng.integers(0, 256, 3 * 128 * 128) + rng.uniform(0.49, 0.51, 3 * 128 * 128)) / 255.0)
    covered = np.ones((128, 128), bool)
    for values in (bits, steps.astype(np.float32), -bits):
        rgb = values.reshape(128, 128, 3)
        assert (_unorm8(rgb, finite=True) == _unorm8(rgb)).all()
        got, want = Frame.drawn(rgb, covered), Frame.from_rgb(rgb, covered)
        assert (got.planes == want.planes).all() and not got.nonfinite.any()


def test_a_frame_without_nan_shares_one_read_only_mask_and_one_with_nan_has_its_own():
    from shadergrade.frame import is_shared

    cov = np.zeros((8, 9), bool)
    cov[2:6, 3:7] = True
    finite = Frame.from_rgb(np.full((8, 9, 3), 0.5, np.float32), cov)
    assert is_shared(finite.nonfinite) and not finite.nonfinite.any() and finite.valid is cov
    with pytest.raises(ValueError):
        finite.nonfinite[0, 0] = True  # read-only: no frame can change the others' mask
    rgb = np.full((8, 9, 3), 0.5, np.float32)
    rgb[3, 4, 1] = np.nan
    rgb[0, 0, 2] = np.inf  # not covered: not counted
    nan = Frame.from_rgb(rgb, cov)
    assert not is_shared(nan.nonfinite) and np.argwhere(nan.nonfinite).tolist() == [[3, 4]]
    assert nan.valid.sum() == cov.sum() - 1


@pytest.mark.parametrize("where", ["inside", "top-left", "bottom-right", "all", "none", "one-column"])
def test_a_frame_drawn_on_a_cleared_framebuffer_converts_its_box_as_the_whole_frame(where):
    """Frame.drawn looks at the covered box only: around it, GL left the clear colour. Boxes at
    every border (the clear colour is then read from the opposite corner), none, the whole frame;
    NaN and Inf in a covered pixel, and values beyond 0..1."""
    rng = np.random.default_rng(3)
    h, w = 20, 30
    covered = np.zeros((h, w), bool)
    region = {"inside": np.s_[4:15, 6:20], "top-left": np.s_[0:9, 0:11], "bottom-right": np.s_[12:, 17:],
              "all": np.s_[:, :], "none": np.s_[0:0, 0:0], "one-column": np.s_[:, 29:]}[where]
    covered[region] = rng.uniform(size=covered[region].shape) > 0.25
    clear = np.float32([0.2, 0.45, 1.0])
    rgb = np.where(covered[..., None], rng.uniform(-0.5, 1.5, (h, w, 3)), clear).astype(np.float32)
    if where in ("inside", "all"):
        ys, xs = covered.nonzero()
        rgb[ys[0], xs[0]] = (np.nan, np.inf, 0.5)
    got, want = Frame.drawn(rgb, covered), Frame.from_rgb(rgb, covered)
    for x, y in ((got.planes, want.planes), (got.nonfinite, want.nonfinite), (got.valid, want.valid)):
        assert x.shape == y.shape and x.dtype == y.dtype and (x == y).all()
    assert got.box == want.box and (got.box is None) == (where == "none")
    assert bool(got.nonfinite.any()) == (where in ("inside", "all"))
