"""Gradescope's totals tell the truth (issue 28, point 3): what a student sees of results.json,
before the due date, after it and once the grades are published, read by Gradescope's own rules.

The rules, from the autograder spec (gradescope/autograder_samples docs/specs.md, "Controlling
Test Case Visibility", served at gradescope-autograders.readthedocs.io/en/latest/specs/):
- a test's `visibility` is `hidden` ("never shown to students"), `after_due_date`,
  `after_published` ("only when the assignment is explicitly published") or `visible` (the
  default); the top-level `visibility` is the default of tests without one;
- "If test cases are hidden, students will not be able to see their total score. Test cases with
  visibility set to `hidden` don't affect this";
- the top-level `output` is shown to students (its own top-level visibility aside).
"""

from __future__ import annotations

import pytest

from shadergrade.errors import InputError
from shadergrade.report import gradescope
from shadergrade.report.visibility import Visibility
from shadergrade.results import CaseResult, GradeResult, Status

PHASES = ("before the due date", "after the due date", "published")  # grades are published after the due date
SHOWN_IN = {"visible": PHASES, "after_due_date": PHASES[1:], "after_published": PHASES[2:], "hidden": ()}


def student_sees(results: dict, phase: str) -> dict:
    """What Gradescope shows a student of `results` in `phase`, by the spec's rules above."""
    default = results.get("visibility", "visible")
    tests = [t for t in results["tests"] if phase in SHOWN_IN[t.get("visibility", default)]]
    withheld = any(phase not in SHOWN_IN[t.get("visibility", default)] for t in results["tests"]
                   if t.get("visibility", default) != "hidden")
    return {"output": results["output"] if phase in SHOWN_IN[default] else "",
            "tests": tests, "total": None if withheld else results["score"]}


def graded(hidden_earned: float = 6.67) -> GradeResult:
    cases = (CaseResult("01-sphere", "front", Status.PASS, 20.0, 20.0, match_fraction=1.0),
             CaseResult("02-torus", "", Status.PARTIAL, 8.5, 20.0, match_fraction=0.6),
             CaseResult("03-secret", "", Status.PARTIAL, hidden_earned, 20.0, hidden=True, match_fraction=0.4))
    return GradeResult(assignment="phong", submission="s", cases=cases, errors=(), warnings=(), bindings=(),
                       passing_score=0.8)


@pytest.mark.parametrize("setting", [Visibility(), Visibility("after_published"), Visibility("hidden"),
                                     Visibility("hidden", "after_due_date"),
                                     Visibility("after_due_date", "after_published")])
def test_no_student_can_tell_the_hidden_points_before_they_are_shown(setting):
    """Two submissions that differ only on the hidden scene look the same to a student until the
    hidden tests or the total are shown, and the visible output holds no total to subtract from."""
    low, high = (gradescope.results(graded(x), visibility=setting) for x in (0.0, 20.0))
    for phase in PHASES:
        a, b = student_sees(low, phase), student_sees(high, phase)
        hidden_shown = phase in SHOWN_IN[setting.hidden_tests]
        total_shown = a["total"] is not None
        if not hidden_shown and not total_shown:
            assert a == b, phase
        assert a["output"] == b["output"]  # never the total while hidden points exist
    before = student_sees(low, PHASES[0])
    assert before["total"] is None and "28.5/40" in before["output"] and "/60" not in before["output"]
    published = student_sees(low, "published")
    assert published["total"] == 28.5  # and once published, the total is there
    total_test = [t for t in low["tests"] if t["name"].startswith("total")]
    assert bool(total_test) == (setting.hidden_tests == "hidden"
                                or setting.when_total() != setting.hidden_tests)


def test_the_visible_output_says_when_the_total_is_shown():
    assert "shown after the due date" in gradescope.results(graded())["output"]
    hidden = gradescope.results(graded(), visibility=Visibility("hidden"))
    assert "shown when the grades are published" in hidden["output"]
    [total] = [t for t in hidden["tests"] if t["name"].startswith("total")]
    assert total["visibility"] == "after_published" and total["max_score"] == 0 and "35.17/60" in total["output"]
    # the later of the two wins: tests shown when published withhold the total until then too
    later = Visibility("after_published", "after_due_date")
    assert later.when_total() == "after_published"
    assert "when the grades are published" in gradescope.results(graded(), visibility=later)["output"]


def test_hidden_scenes_tests_take_the_setting_and_visible_ones_stay_visible():
    for setting in ("after_due_date", "after_published", "hidden"):
        r = gradescope.results(graded(), visibility=Visibility(setting))
        by_name = {t["name"].split(":")[0]: t["visibility"] for t in r["tests"] if t["max_score"]}
        assert by_name == {"01-sphere": "visible", "02-torus": "visible", "03-secret": setting}


def test_without_hidden_scenes_the_total_is_shown_as_before():
    result = GradeResult(assignment="phong", submission="s", cases=graded().cases[:2], errors=(), warnings=(),
                         bindings=(), passing_score=0.8)
    r = gradescope.results(result)
    assert r["output"].startswith("**28.5/40 points (71.2 %)**")
    assert student_sees(r, PHASES[0])["total"] == 28.5 and not any(t["name"].startswith("total") for t in r["tests"])


def test_a_total_shown_while_hidden_tests_withhold_it_is_refused_with_what_to_set():
    with pytest.raises(InputError, match="cannot be visible while the hidden scenes' tests are after_due_date"):
        Visibility("after_due_date", "visible")
    with pytest.raises(InputError, match="give one of after_due_date, after_published, hidden"):
        Visibility("later")
    shown = gradescope.results(graded(), visibility=Visibility("hidden", "visible"))  # asked for: anyone may subtract
    assert student_sees(shown, PHASES[0])["total"] == 35.17 and "35.17/60" in shown["output"]
