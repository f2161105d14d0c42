"""Diagnosis names the student's own mistake, and nothing for a correct submission."""

from __future__ import annotations

from collections import Counter

import pytest

from conftest import ROOT, says
from shadergrade.quality import accuracy
from shadergrade.results import phrase

EXPECTED = accuracy.FIXTURE_MISTAKES  # fixture -> the mistake it makes (ids of mistakes.yaml)


def confusion(grade) -> dict[str, Counter]:
    table = {}
    for fixture in EXPECTED:
        result = grade(fixture)
        table[fixture] = Counter(c.diagnosis[0].mistake if c.diagnosis else "-" for c in result.cases
                                 if c.status.label != "pass")
    return table


def test_each_buggy_fixture_is_diagnosed_as_its_own_mistake(grade):
    table = confusion(grade)
    wrong = {}
    for fixture, counts in table.items():
        named = [m for m in counts if m != "-"]
        top = counts.most_common(1)[0][0] if named else "-"
        if top != EXPECTED[fixture] or any(m != EXPECTED[fixture] for m in named):
            wrong[fixture] = dict(counts)
    lines = [f"{f:32s} expected {EXPECTED[f]:32s} got {dict(table[f])}" for f in table]
    assert not wrong, "confusion table (failing cases per diagnosis):\n" + "\n".join(lines)


def test_the_summary_says_on_how_many_scenes(grade):
    result = grade("reflect_sign_flipped")
    [finding] = result.findings
    assert finding.mistake == "reflect-sign-flipped" and len(finding.scenes) >= 4
    assert finding.match_fraction > 0.95 and "reflect(-L, N)" in finding.hint
    assert any(c.diagnosis and c.diagnosis[0].mistake == "reflect-sign-flipped" for c in result.cases)


@pytest.mark.parametrize("fixture", ["correct_gl120", "correct_gl110_aliases", "correct_double_sign_flip"])
def test_correct_submissions_get_no_diagnosis(fixture, grade):
    assert all(c.diagnosis == () for c in grade(fixture).cases)


def test_the_template_is_told_its_specular_term_is_missing(grade):
    result = grade(ROOT / "student_template")
    findings = result.findings
    assert findings[0].mistake == "specular-dropped"
    assert len(findings[0].scenes) == len([c for c in result.cases if c.status.label != "pass"])


def test_two_mistakes_at_once_never_get_a_confident_wrong_diagnosis(grade):
    # light left in world space AND Blinn's half vector: either may be named, nothing else
    result = grade("two_mistakes_light_world_and_blinn")
    assert result.score < 0.5
    allowed = {"light-not-in-eye-space", "blinn-half-vector"}
    named = [(c.id, d) for c in result.cases for d in c.diagnosis]
    assert any(d.mistake in allowed for _, d in named), named  # the dominant one is found somewhere
    for case_id, d in named:
        assert d.mistake in allowed or d.confidence < 0.8, (case_id, d)


@pytest.mark.parametrize("assignment", ["phong", "gouraud-diffuse"])
def test_generated_single_mistake_submissions_get_their_own_diagnosis(assignment, session, assignments):
    """Every counted catalogue mistake as a submission, and the fixed inputs (an exponent of 10
    or 50, a white light, a white highlight, a fixed light direction): the submission's top
    diagnosis is the mistake it makes. The table is printed (pytest -s) and in the failure."""
    rows = accuracy.trials(assignments[assignment], session)
    text = accuracy.table(rows)
    print(text)
    verdicts = Counter(t.verdict for t in rows)
    misses = {t.label: t for t in rows if t.verdict != "right"}
    if assignment == "gouraud-diffuse":  # the one miss: a flat colour that never reads the normal is unlit
        assert set(misses) == {"catalogue: diffuse-without-ndotl"}, text
        case = next(c for c in misses["catalogue: diffuse-without-ndotl"].result.cases if c.status.label != "pass")
        assert says(case, "no-normal")
        assert misses["catalogue: diffuse-without-ndotl"].verdict == "none"
    labels = {t.label for t in rows}
    assert "fixed input: light from a fixed direction" in labels and any("catalogue" in x for x in labels)
    if assignment == "phong":  # every catalogue mistake and every fixed input, all named right
        assert verdicts == Counter(right=len(rows)) and len(rows) >= 26, text
        exp10 = next(t for t in rows if t.label == "fixed input: exponent hard-coded to 10")
        fits = {c.diagnosis[0].fit for c in exp10.result.cases if c.diagnosis}
        assert phrase("fixed-value", role="shininess", what="exponent", value="10", actual="32") in fits, fits


def test_an_ignored_input_is_named_with_the_value_it_behaves_like(grade, tmp_path):
    """A white highlight hard-coded while `specularColor` is declared: the unused declaration
    and the render fixed at white agree, and the diagnosis says so."""
    from conftest import copy_submission

    folder = copy_submission("correct_gl120", tmp_path / "white")
    frag = next(folder.glob("*.frag"))
    text = frag.read_text()
    assert "ks * specularColor * spec" in text
    frag.write_text(text.replace("ks * specularColor * spec", "ks * vec4(1.0) * spec"))
    result = grade(folder)
    assert not result.passed
    tops = Counter(c.diagnosis[0].mistake for c in result.cases if c.diagnosis)
    assert tops.most_common(1)[0][0] == "specular-colour-ignored", tops
    fit = next(c.diagnosis[0].fit for c in result.cases if c.diagnosis)
    assert fit is not None and (fit.kind, fit.get("role"), fit.get("value")) == ("fixed-value", "specularColor",
                                                                               "(1, 1, 1, 1)")


def test_inputs_of_a_term_the_render_lacks_are_not_fitted(grade, assignments):
    """The template draws no highlight and reads neither the exponent, the specular colour nor
    ks. Every fitted value would only change the missing highlight, and the faintest would win
    ("behaves like a fixed 256"): the term missing is the story, told alone for those inputs."""
    from conftest import ROOT

    result = grade(ROOT / "student_template")
    assert not result.passed
    assert all(c.diagnosis and c.diagnosis[0].mistake == "specular-dropped" for c in result.cases)
    fits = [d.fit for c in result.cases for d in c.diagnosis if d.fit is not None]
    assert fits == [], fits


def test_fitting_leaves_out_only_the_inputs_of_absent_terms():
    from shadergrade.diagnosis.fitting import ignored
    from shadergrade.results import Status, TermResult

    def term(name, present, exercised=True):
        return TermResult(name, exercised, present, 0.0, 0.0, Status.FAIL)

    reference = {"shininess", "ks", "lightColor", "lightPosition", "kd"}
    student = {"kd"}
    every = ("ks", "lightColor", "lightPosition", "shininess")
    assert set(ignored(reference, student)) == set(every)
    no_highlight = (term("ambient", True), term("diffuse", True), term("specular", False))
    assert set(ignored(reference, student, no_highlight)) == {"lightColor", "lightPosition"}  # they feed diffuse too
    unlit = (term("diffuse", False), term("specular", False))
    assert ignored(reference, student, unlit) == ()
    not_exercised = (term("specular", False, exercised=False),)  # a scene without a highlight says nothing
    assert set(ignored(reference, student, not_exercised)) == set(every)


def test_below_the_bar_no_story_is_named_and_just_above_it_one_is():
    """Diagnosis and fitting rank mistakes' renders against `bar(m_ref)` and let a render below it
    stop counting early: every fraction below the bar must fail `confidence` by its own
    arithmetic (so the early stop changes nothing), and the bar must be the real one, not a
    loose bound (a story a hair above it is named)."""
    import numpy as np

    from shadergrade.diagnosis.rules import bar, confidence

    rng = np.random.default_rng(18)
    refs = [0.0, 0.5, 0.8, 0.85, 0.89, 0.9, 0.91, 0.95, 0.98, 0.99, 0.999, 1.0, *rng.uniform(0, 1, 300)]
    for m_ref in map(float, refs):
        b = bar(m_ref)
        below = [np.nextafter(b, 0.0), b - 1e-12, b - 1e-6, *rng.uniform(0, b, 20)]
        assert all(confidence(m_ref, float(m), ("specular",), set()) is None for m in below), m_ref
        if b + 1e-8 <= 1.0:
            assert confidence(m_ref, b + 1e-8, ("specular",), set()) is not None, m_ref
