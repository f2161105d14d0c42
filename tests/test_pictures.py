"""The pictures students see: the difference picture colours exactly the pixels scored as wrong,
and the strip is labelled with the picture's legend."""

from __future__ import annotations

import numpy as np
import pytest

from conftest import SUBMISSIONS
from shadergrade.assignment import load_assignment
from shadergrade.grading.compare import COVERAGE, MATCHED, NONFINITE
from shadergrade.grading.worker import grade_inline
from shadergrade.submission import load_submission

NEUTRAL = [(0, 0, 0), MATCHED]  # outside both renders, and matching


def coloured(diff: np.ndarray) -> np.ndarray:
    flat = diff.reshape(-1, 3)
    neutral = np.zeros(len(flat), bool)
    for c in NEUTRAL:
        neutral |= (flat == c).all(axis=1)
    return ~neutral.reshape(diff.shape[:2])


@pytest.mark.parametrize("fixture", ["reflect_sign_flipped", "pow_of_negative_base", "light_moved_by_model_matrix",
                                     "correct_gl120"])
def test_the_difference_picture_colours_exactly_the_pixels_that_count_as_wrong(session, fixture):
    a = load_assignment("phong")
    result, images = grade_inline(a, load_submission(SUBMISSIONS / fixture, a.spec.files), session=session,
                                  images=True)
    for case in result.cases:
        diff = images[case.id]["diff"]
        wrong = case.pixels - round(case.match_fraction * case.pixels)
        assert int(coloured(diff).sum()) == wrong, (fixture, case.id)
        if case.nonfinite_pixels:
            assert int((diff == NONFINITE).all(axis=-1).sum()) == case.nonfinite_pixels
        blue = int((diff == COVERAGE).all(axis=-1).sum())
        assert blue == case.coverage_errors or (case.nonfinite_pixels and blue <= case.coverage_errors)


def test_within_the_tolerance_is_not_coloured_and_just_beyond_it_is():
    from shadergrade.frame import Frame
    from shadergrade.grading.compare import diff_heatmap

    covered = np.ones((4, 4), bool)
    reference = np.full((3, 4, 4), 100, np.uint8)
    student = reference.copy()
    student[:, 0, 0] = 104  # within 4/255
    student[:, 1, 1] = 105  # just beyond
    student[:, 2, 2] = 200  # far off
    diff = diff_heatmap(Frame.from_planes(student, covered, ~covered), Frame.from_planes(reference, covered, ~covered),
                        tolerance=4, silhouette=False)
    assert tuple(diff[0, 0]) == MATCHED and tuple(diff[3, 3]) == MATCHED
    assert coloured(diff).sum() == 2
    assert diff[1, 1, 0] > 0 and diff[1, 1, 1] == 0  # dark red, just off
    assert tuple(diff[2, 2]) == (255, 255, 0)  # yellow: 100/255 off


def test_the_strip_is_labelled_and_carries_the_legend():
    from shadergrade.report.artifacts import _FOOT, _HEAD, strip

    pics = {k: np.zeros((64, 64, 3), np.uint8) for k in ("student", "reference", "diff")}
    image = np.asarray(strip(pics))
    assert image.shape[0] == _HEAD + 64 + _FOOT and image.shape[1] >= 3 * 64 + 8
    head, foot = image[:_HEAD], image[_HEAD + 64:]
    assert (head < 128).any() and (foot < 128).any()  # text drawn above and below
    for colour in (MATCHED, COVERAGE, NONFINITE):  # each legend swatch
        assert (foot == colour).all(axis=-1).any(), colour
