"""What differs, in the picture's terms (diagnosis/describe.py): pure, on drawn-by-numpy term
renders of a lit disc whose answer is known (no GL)."""

from __future__ import annotations

import numpy as np
import pytest

from shadergrade.diagnosis.describe import describe_render, describe_term
from shadergrade.frame import Frame

N = 96
yy, xx = np.mgrid[0:N, 0:N]
DISC = (xx - N / 2) ** 2 + (yy - N / 2) ** 2 < (0.45 * N) ** 2


def _frame(rgb: np.ndarray) -> Frame:
    return Frame.from_rgb(np.clip(rgb, 0, 1).astype(np.float32), DISC)


def _diffuse(light_x: float = 1.0) -> np.ndarray:
    """A sphere seen from the front lit from the side light_x points to: N.L, clamped."""
    nx = (xx - N / 2) / (0.45 * N)
    ndotl = np.clip(nx * light_x, 0, 1) * DISC
    return ndotl[..., None] * np.array([0.9, 0.3, 0.1])


def _highlight(width: float, cx: float = N / 2, cy: float = N / 2, colour=(1.0, 1.0, 1.0)) -> np.ndarray:
    lobe = np.exp(-((xx - cx) ** 2 + (yy - cy) ** 2) / (2 * width ** 2)) * DISC
    return lobe[..., None] * np.array(colour)


def _kinds(found):
    return {p.kind: p for p in found}


def test_a_term_a_factor_off_everywhere_is_said_with_the_factor():
    [p] = describe_term("diffuse", _frame(0.65 * _diffuse()), _frame(_diffuse()), shininess=32, tolerance=4)
    assert p.kind == "term-factor" and p.get("term") == "diffuse" and abs(p.get("factor") - 0.65) < 0.01


def test_channels_in_another_order_are_named():
    ref = _diffuse()
    [p] = describe_term("diffuse", _frame(ref[..., ::-1]), _frame(ref), shininess=32, tolerance=4)
    assert p.kind == "channels-swapped" and set(p.get("channels")) == {"red <- blue", "blue <- red"}


def test_a_light_from_the_other_side_and_a_dark_side_lit():
    ref = _diffuse(1.0)
    [p] = describe_term("diffuse", _frame(_diffuse(-1.0)), _frame(ref), shininess=32, tolerance=4)
    assert p.kind == "lit-wrong-side" and p.get("dark") > 0.9 and p.get("lit") < 0.1
    both_sides = _diffuse(1.0) + _diffuse(-1.0)  # abs(N.L)
    [p] = describe_term("diffuse", _frame(both_sides), _frame(ref), shininess=32, tolerance=4)
    assert p.kind == "lit-dark-side" and p.get("dark") > 0.9
    # a highlight's surroundings are dark in the reference too: no "dark side" for the specular term
    assert all(p.kind != "lit-dark-side" for p in describe_term("specular", _frame(both_sides), _frame(ref),
                                                                shininess=32, tolerance=4))


@pytest.mark.parametrize(("width", "exponent"), [(12.0, 8.0), (3.0, 128.0)])
def test_a_highlight_of_another_size_behaves_like_another_exponent(width, exponent):
    """A Phong lobe's area at half its peak goes as 1/n: four times the area, a quarter of n."""
    found = _kinds(describe_term("specular", _frame(_highlight(width)), _frame(_highlight(6.0)), shininess=32,
                                 tolerance=4))
    p = found["highlight-size"]
    assert abs(p.get("exponent") - exponent) / exponent < 0.15 and p.get("shininess") == 32
    assert "highlight-moved" not in found


def test_a_highlight_elsewhere_its_peak_and_its_colour():
    found = _kinds(describe_term("specular", _frame(0.5 * _highlight(6.0, cx=30, cy=60, colour=(1.0, 0.2, 0.1))),
                                 _frame(0.8 * _highlight(6.0)), shininess=32, tolerance=4))
    moved = found["highlight-moved"]
    assert (moved.get("dx"), moved.get("dy")) == (-18, 12)
    assert abs(found["highlight-peak"].get("factor") - 0.5 * 1.3 / 3 / 0.8) < 0.02  # in luminance
    assert found["highlight-colour"].get("colour")[0] > 3 * found["highlight-colour"].get("colour")[1]
    assert "highlight-size" not in found


def test_a_right_term_or_an_unrelated_difference_says_nothing():
    ref = _diffuse()
    assert describe_term("diffuse", _frame(ref), _frame(ref), shininess=32, tolerance=4) == []
    noisy = ref * np.random.default_rng(1).uniform(0.7, 1.3, ref.shape)  # wrong, but in no one way
    assert describe_term("diffuse", _frame(noisy), _frame(ref), shininess=32, tolerance=4) == []


def test_without_term_renders_the_full_render_gets_a_factor():
    ref = _diffuse() + 0.1 * DISC[..., None]
    [p] = describe_render(_frame(1.3 * ref), _frame(ref), tolerance=4)
    assert p.kind == "term-factor" and p.get("term") == "render" and abs(p.get("factor") - 1.3) < 0.02


def test_the_factors_lookup_table_answers_as_working_out_each_pixel_does():
    """`_agrees` finds, for each 8-bit r, the run of s with |s - clip(k r, 0, 255)| <= tolerance from
    a few s around k r: the runs must hold what the float64 formula gives for every pair,
    for factors near 1, near whole numbers (where a difference lands on the tolerance) and any."""
    from shadergrade.diagnosis.describe import _agrees

    rng = np.random.default_rng(29)
    values = np.arange(256, dtype=np.int64)
    factors = [*rng.uniform(0, 3, 300), *rng.uniform(0.9, 1.1, 300), *(rng.integers(0, 4, 100) + 1e-12),
               0.5, 1.0, 2.0, 1 / 3, 255.0, 1e-6]
    for k in factors:
        for tolerance in (2.0, 2.5, 3.0, 4.0, float(rng.uniform(2, 12))):
            direct = np.abs(values[None, :] - np.clip(k * values[:, None], 0, 255)) <= tolerance
            first, last = _agrees(float(k), tolerance)
            table = (values[None, :] >= first[:, None]) & (values[None, :] <= last[:, None])  # [r, s]
            assert np.array_equal(table, direct), (k, tolerance)


def test_brightness_thresholds_in_integer_sums_are_the_float_means_ones():
    """describe compares the channels' integer sums with `_sum_over(x)` where it compared their
    float64 means (sum / 3.0) with x: every sum 0..765 must fall on the same side, for x on the
    thirds (where a mean lands on x), just beside them, and anywhere."""
    from shadergrade.diagnosis.describe import _sum_over

    sums = np.arange(766)
    means = sums / 3.0
    rng = np.random.default_rng(3)
    xs = [*(k / 3.0 for k in range(0, 766, 7)), *(np.nextafter(k / 3.0, 300) for k in range(0, 766, 11)),
          *(np.nextafter(k / 3.0, -1) for k in range(1, 766, 13)), *rng.uniform(0, 255, 200), 0.0, 4.0, 4.5, 127.5]
    for x in xs:
        x = float(x)
        assert np.array_equal(sums >= _sum_over(x), means > x), x
        assert np.array_equal(sums >= _sum_over(x, strict=False), means >= x), x
