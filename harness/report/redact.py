"""The student's view of a result: a hidden scene shows only its status and points.

Student-facing outputs (the `check` table, JSON with --student, the CI summary and annotations,
Gradescope's visible output) pass the result through `for_students` first; instructor outputs
use it as it is.
"""

from __future__ import annotations

import dataclasses

from ..results import CaseResult, GradeResult, Status, phrase

HIDDEN_REASON = "hidden scene"


def hide_case(case: CaseResult, number: int) -> CaseResult:
    return CaseResult(
        id=f"hidden-{number}", title="", status=Status.PASS if case.status is Status.PASS else Status.FAIL,
        points=case.points, max_points=case.max_points, hidden=True,
        why=phrase("hidden", passed=case.status is Status.PASS),
    )


def for_students(result: GradeResult) -> GradeResult:
    cases, n = [], 0
    for case in result.cases:
        if case.hidden:
            n += 1
            cases.append(hide_case(case, n))
        else:
            cases.append(case)
    return dataclasses.replace(result, cases=tuple(cases))
