"""The pictures students see: the difference picture colours exactly the pixels that cost points,
in colours that stay apart for colour-blind readers; a term check that cost points adds that
term's pictures; and the strip is labelled with the picture's legend."""

from __future__ import annotations

import numpy as np
import pytest

from conftest import SUBMISSIONS
from shadergrade.assignment import load_assignment
from shadergrade.grading import score
from shadergrade.grading.compare import COVERAGE, HEAT_HIGH, HEAT_LOW, MATCHED, NONFINITE, heat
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
        costs = score.curve(case.match_fraction, a.spec.credit) < score.FULL
        wrong = case.pixels - round(case.match_fraction * case.pixels) if costs else 0  # full marks: nothing costs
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
    assert tuple(diff[1, 1]) == HEAT_LOW  # vermillion, just off
    assert tuple(diff[2, 2]) == HEAT_HIGH  # yellow: 100/255 off
    same = diff_heatmap(Frame.from_planes(student, covered, ~covered), Frame.from_planes(reference, covered, ~covered),
                        tolerance=4, silhouette=False, costs=False)
    assert coloured(same).sum() == 0  # a comparison that costs nothing colours nothing


def test_points_lost_only_on_a_term_check_show_that_terms_pictures_and_no_colour_in_the_full_render(session):
    """The ambient drawn only while the diffuse coefficient is on: the full render is right, the
    ambient term alone is empty. The full difference costs nothing; the ambient term's does."""
    from dataclasses import replace

    a = load_assignment("phong")
    sub = load_submission(SUBMISSIONS / "correct_gl120", a.spec.files)
    text = sub.fragment.text.replace("ambientLight * ka * ambientColor;",
                                     "ambientLight * ka * ambientColor * step(0.0001, kd);")
    assert text != sub.fragment.text
    tricky = replace(sub, fragment=replace(sub.fragment, text=text))
    result, images = grade_inline(a, tricky, session=session, images=True)
    losing = [c for c in result.cases if c.points < c.max_points]
    assert losing
    for case in losing:
        assert score.curve(case.match_fraction, a.spec.credit) >= score.FULL  # the full render: right
        pics = images[case.id]
        assert coloured(pics["diff"]).sum() == 0
        [ambient] = [t for t in case.terms if t.term == "ambient"]
        assert ambient.credit < score.FULL
        assert {"ambient.student", "ambient.reference", "ambient.diff"} <= set(pics)
        assert not pics["ambient.student"].any() and pics["ambient.reference"].any()  # empty, and what it should be
        assert coloured(pics["ambient.diff"]).sum() > 0
        assert not any(k.startswith(("diffuse.", "specular.")) for k in pics)  # only the term that cost points


# Colour blindness, simulated: Machado, Oliveira and Fernandes, "A Physiologically-based Model for
# Simulation of Color Vision Deficiency" (IEEE TVCG 15(6), 2009), Table 1 at severity 1.0, applied
# to linear RGB; distances in CIELAB (D65), ΔE*76. Each pair of the picture's categories must stay
# at least 20 apart (a clearly visible difference) for every kind, and for normal vision too.
MACHADO = {
    "normal": np.eye(3),
    "protanopia": np.array([[0.152286, 1.052583, -0.204868], [0.114503, 0.786281, 0.099216],
                            [-0.003882, -0.048116, 1.051998]]),
    "deuteranopia": np.array([[0.367322, 0.860646, -0.227968], [0.280085, 0.672501, 0.047413],
                              [-0.011820, 0.042940, 0.968881]]),
    "tritanopia": np.array([[1.255528, -0.076749, -0.178779], [-0.078411, 0.930809, 0.147602],
                            [0.004733, 0.691367, 0.303900]]),
}


def lab(rgb: tuple[int, int, int], kind: str) -> np.ndarray:
    c = np.array(rgb, float) / 255
    linear = np.where(c <= 0.04045, c / 12.92, ((c + 0.055) / 1.055) ** 2.4)
    seen = np.clip(MACHADO[kind] @ linear, 0, 1)
    xyz = np.array([[0.4124, 0.3576, 0.1805], [0.2126, 0.7152, 0.0722], [0.0193, 0.1192, 0.9505]]) @ seen
    t = xyz / np.array([0.95047, 1.0, 1.08883])
    f = np.where(t > (6 / 29) ** 3, np.cbrt(t), t / (3 * (6 / 29) ** 2) + 4 / 29)
    return np.array([116 * f[1] - 16, 500 * (f[0] - f[1]), 200 * (f[1] - f[2])])


@pytest.mark.parametrize("kind", list(MACHADO))
def test_the_difference_pictures_colours_stay_apart_for_colour_blind_readers(kind):
    categories = {"outside": (0, 0, 0), "costs nothing": MATCHED, "just over the tolerance": HEAT_LOW,
                  "far off": HEAT_HIGH, "one render only": COVERAGE, "NaN or Inf": NONFINITE}
    names = list(categories)
    for i, x in enumerate(names):
        for y in names[i + 1:]:
            if {x, y} == {"just over the tolerance", "far off"}:
                continue  # the two ends of one ramp: they differ by lightness, below
            gap = float(np.linalg.norm(lab(categories[x], kind) - lab(categories[y], kind)))
            assert gap >= 20, (kind, x, y, round(gap, 1))
    ramp = [lab(tuple(int(v) for v in heat(np.array([e]), 4.0)[0]), kind)[0] for e in range(5, 65, 5)]
    assert all(b > a for a, b in zip(ramp, ramp[1:], strict=False))  # the ramp brightens as the error grows


def test_the_strip_is_labelled_and_carries_the_legend():
    from shadergrade.report.artifacts import _FOOT, _HEAD, strip

    pics = {k: np.zeros((64, 64, 3), np.uint8) for k in ("student", "reference", "diff")}
    image = np.asarray(strip(pics))
    assert image.shape[0] == _HEAD + 64 + _FOOT and image.shape[1] >= 3 * 64 + 8
    head, foot = image[:_HEAD], image[_HEAD + 64:]
    assert (head < 128).any() and (foot < 128).any()  # text drawn above and below
    for colour in (MATCHED, COVERAGE, NONFINITE):  # each legend swatch
        assert (foot == colour).all(axis=-1).any(), colour
