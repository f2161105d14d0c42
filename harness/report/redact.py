"""The student's view of a result: the hidden scenes only as "hidden: N points".

Student-facing outputs (the `check` table, JSON with --student, the CI summary and annotations,
the Classroom results, Gradescope's visible output, the single page) pass the result through
`for_students` first; instructor outputs use it as it is. The hidden scenes become one case
with status `hidden`: their points together (the total holds them, so they say nothing more),
no status, match, reason, terms or picture of any one of them, and no timing.
"""

from __future__ import annotations

import dataclasses

from ..results import CaseResult, GradeResult, Status, phrase

HIDDEN_ID = "hidden"


def hidden_case(hidden: list[CaseResult]) -> CaseResult:
    most = round(sum(c.max_points for c in hidden), 4)
    return CaseResult(id=HIDDEN_ID, title="", status=Status.HIDDEN, points=round(sum(c.points for c in hidden), 4),
                      max_points=most, hidden=True, why=phrase("hidden", points=most, scenes=len(hidden)))


def for_students(result: GradeResult) -> GradeResult:
    """The result as a student may see it. With hidden scenes, timings are left out too (0): a
    hidden scene's render time would show in the total, and its hang or its load on the machine
    in the others'."""
    hidden = [c for c in result.cases if c.hidden]
    if not hidden:
        return result
    shown = [dataclasses.replace(c, elapsed_s=0.0) for c in result.cases if not c.hidden]
    return dataclasses.replace(result, cases=(*shown, hidden_case(hidden)), elapsed_s=0.0)
