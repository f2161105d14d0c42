"""The public API (issue 24, point 6): `shadergrade.grade` and `shadergrade.grade_class` give the
grades the command line gives, take names, paths and loaded objects, and fail on bad input with
the tool's own errors."""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest

import shadergrade
from conftest import ROOT, SUBMISSIONS
from shadergrade.assignment import load_assignment
from shadergrade.errors import SceneError, SubmissionError
from shadergrade.resources import DEFAULT_ASSIGNMENT
from shadergrade.submission import load_submission

pytestmark = pytest.mark.usefixtures("session")  # renders: fails loudly in CI without GL


def _points(result: shadergrade.GradeResult) -> list[tuple[str, str, float]]:
    return [(c.id, c.status.label, c.points) for c in result.cases]


def test_grade_gives_the_grades_of_the_command_line_in_every_form_of_its_arguments(grade):
    expected = grade("shininess_ignored", "phong")  # the suite's in-process grade, as `grade` runs it
    assert 0 < expected.points < expected.max_points
    folder = SUBMISSIONS / "shininess_ignored"
    isolated = shadergrade.grade(folder)  # default assignment, own render server
    assert isolated.assignment == load_assignment(DEFAULT_ASSIGNMENT).spec.id
    assert _points(isolated) == _points(expected)
    a = load_assignment("phong")
    in_process = shadergrade.grade(str(folder), a, isolate=False)
    assert _points(in_process) == _points(expected)
    loaded = shadergrade.grade(load_submission(folder, a.spec.files), ROOT / "cases" / "phong", isolate=False)
    assert _points(loaded) == _points(expected) and loaded.assignment_sha256 == expected.assignment_sha256


def test_a_student_fault_is_a_result_and_an_input_fault_an_error(tmp_path):
    broken = shadergrade.grade(SUBMISSIONS / "compile_error_vec4_to_vec3", "phong", isolate=False)
    assert broken.points == 0 and {c.error_kind for c in broken.cases} == {"compile"}
    with pytest.raises(SubmissionError, match="no such folder"):
        shadergrade.grade(tmp_path / "nothing-here")
    with pytest.raises(SceneError, match="no shipped assignment `no-such-assignment`"):
        shadergrade.grade(SUBMISSIONS / "correct_gl120", "no-such-assignment")


def test_grade_class_grades_each_student_as_grade_does_and_writes_the_reports(tmp_path, grade):
    students = {"ada": "correct_gl120", "bo": "reflect_sign_flipped", "cy": "compile_error_vec4_to_vec3"}
    for name, fixture in students.items():
        shutil.copytree(SUBMISSIONS / fixture, tmp_path / "class" / name)
    out = tmp_path / "report"
    rows = shadergrade.grade_class(tmp_path / "class", out=out, jobs=1)
    assert sorted(r.student for r in rows) == sorted(students)
    for row in rows:
        assert row.error is None and row.result is not None
        assert _points(row.result) == _points(grade(students[row.student], "phong")), row.student
    by_name = {r.student: r.result for r in rows}
    assert by_name["ada"].passed and not by_name["bo"].passed and by_name["cy"].points == 0
    assert {p.name for p in out.iterdir()} >= {"results.jsonl", "grades.csv", "index.html"}


def test_the_package_names_its_api_and_nothing_it_does_not_have():
    assert set(shadergrade.__all__) == {"__version__", "grade", "grade_class", "GradeResult", "CaseResult", "BatchRow"}
    assert all(getattr(shadergrade, name) is not None for name in shadergrade.__all__)
    with pytest.raises(AttributeError):
        _ = shadergrade.no_such_name
    assert Path(shadergrade.__file__).parent.name in ("harness", "shadergrade")
