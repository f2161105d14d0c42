"""Realistic buggy submissions score below full credit, and the term checks name the right term."""

from __future__ import annotations

import pytest

from conftest import says
from shadergrade.results import Status

# fixture -> the terms that must be reported wrong on at least one scene (and no other term may be)
MISTAKES = {
    "light_not_in_eye_space": {"diffuse", "specular"},
    "light_moved_by_model_matrix": {"diffuse", "specular"},
    "normal_not_transformed": {"diffuse", "specular"},
    "normal_not_renormalised": {"diffuse", "specular"},
    "reflect_sign_flipped": {"specular"},
    "blinn_instead_of_phong": {"specular"},
    "per_vertex_lighting_in_phong": {"diffuse", "specular"},
    "ambient_times_ndotl": {"ambient"},
    "specular_without_light_color": {"specular"},
    "shininess_ignored": {"specular"},
    "diffuse_term_dropped": {"diffuse"},
}
ONLY_THIS_TERM = {"reflect_sign_flipped", "blinn_instead_of_phong", "ambient_times_ndotl",
                  "specular_without_light_color", "shininess_ignored", "diffuse_term_dropped"}


@pytest.mark.parametrize("fixture", sorted(MISTAKES))
def test_buggy_submission_scores_below_full_credit_with_the_right_term_wrong(fixture, grade):
    result = grade(fixture)
    assert result.errors == ()
    assert result.score < 0.95, result.score
    wrong = {t.term for c in result.cases for t in c.terms if t.exercised and t.status is not Status.PASS}
    assert MISTAKES[fixture] <= wrong, wrong
    if fixture in ONLY_THIS_TERM:
        assert wrong == MISTAKES[fixture]
    failing = [c for c in result.cases if c.status is not Status.PASS]
    assert failing and all(c.points < c.max_points for c in failing)
    for case in failing:  # the one-line reason names a wrong term or the match
        named = [t.term for t in case.terms if t.exercised and t.status is not Status.PASS]
        why = case.why
        assert why is not None and why.kind in ("terms-wrong", "partly-matches"), why
        assert why.kind == "partly-matches" or set(why.get("terms")) == set(named), (why, named)


def test_most_mistakes_fail_the_assignment(grade):
    failed = [f for f in MISTAKES if not grade(f).passed]
    # the light colour one is caught by two coloured-light scenes only; the rest fail outright
    assert set(MISTAKES) - set(failed) <= {"specular_without_light_color", "normal_not_renormalised"}


def test_pow_of_a_negative_base_gives_nan_pixels_that_never_match(grade):
    result = grade("pow_of_negative_base")
    assert result.score < 0.6
    nan_cases = [c for c in result.cases if c.nonfinite_pixels > 0]
    assert nan_cases
    assert any(says(c, "nan-pixels") for c in nan_cases)
    # the specular term's NaN shows in every term render (0 x NaN is NaN), and counts in each: a
    # NaN pixel is never worth more than a wrong colour there; the reason says what it is
    for c in nan_cases:
        assert c.status is not Status.PASS and c.why is not None and c.why.kind == "mostly-nan"
        terms = {t.term: t for t in c.terms}
        assert terms["ambient"].match_fraction < 1.0 and terms["diffuse"].match_fraction < 1.0, c.terms


def test_missing_specular_is_missing_and_wrong_specular_is_wrong(grade):
    shininess = grade("shininess_ignored")
    reasons = [c.why for c in shininess.cases if c.status is not Status.PASS]
    assert reasons and all(r is not None and r.kind == "terms-wrong" and r.get("terms") == ("specular",)
                           and not r.get("missing") for r in reasons), reasons
