"""The Python API: grade one submission, or a whole class, as the command line does.

    import shadergrade

    result = shadergrade.grade("my_shaders/")  # against the default assignment
    print(result.points, result.max_points, result.passed)

    rows = shadergrade.grade_class("submissions/", "course2015-phong", out="report/")
    print(sum(r.result is not None and r.result.passed for r in rows), "passed")

Student code runs in a render server of its own (a child process with CPU, wall-clock and memory
limits), as `shadergrade grade` runs it; `isolate=False` renders in this process instead, for
trusted shaders only. Faults of the input raise `shadergrade.errors.HarnessError`'s subclasses
(`SubmissionError`, `SceneError`, ...), each with a message that says what to do; what the
student's shaders do (a compile error, a loop, NaN) is part of the result, never an exception.
"""

from __future__ import annotations

import os
from pathlib import Path

from .assignment import Assignment, load_assignment
from .results import BatchRow, GradeResult
from .submission import Submission, load_submission

PathLike = str | os.PathLike[str]


def grade(submission: PathLike | Submission, assignment: PathLike | Assignment | None = None, *,
          software: bool = False, isolate: bool = True) -> GradeResult:
    """Grade one submission: a folder with the student's shaders (or a `Submission` already read),
    against a shipped assignment's name, an assignment folder, an `Assignment`, or, by default,
    the lecture's (`shadergrade.resources.DEFAULT_ASSIGNMENT`)."""
    from .grading.worker import grade_inline, grade_isolated

    if isinstance(assignment, Assignment):
        spec = assignment
    else:  # a name, or a path: a PathLike is always a path, a str a name unless it looks like one
        spec = load_assignment(Path(assignment) if isinstance(assignment, os.PathLike) else assignment)
    sub = submission if isinstance(submission, Submission) else load_submission(Path(submission), spec.spec.files)
    if isolate:
        return grade_isolated(spec, sub, software=software)[0]
    return grade_inline(spec, sub, software=software)[0]


def grade_class(submissions: PathLike, assignment: PathLike | None = None, *, out: PathLike,
                jobs: int | None = None, resume: bool = False, images: bool = False,
                software: bool = False) -> list[BatchRow]:
    """Grade a class as `shadergrade batch` does: every student of the folder (student folders,
    zips or an LMS bulk download), in parallel, each isolated; results.jsonl, grades.csv and
    index.html written to `out`. Returns one row a student: their result, or why they could not
    be graded (`row.error`, a fault of the machine's or ours, never the student's)."""
    from .batch import report
    from .batch.run import run_batch
    from .resources import DEFAULT_ASSIGNMENT

    if assignment is None:
        name = DEFAULT_ASSIGNMENT
    elif isinstance(assignment, os.PathLike):  # a path, even one that reads like a name
        name = str(Path(assignment).resolve())
    else:
        name = assignment
    run = run_batch(submissions=Path(submissions), assignment=name, out=Path(out), jobs=jobs, resume=resume,
                    images=images, software=software, progress=False)
    rows = report.read_rows(run.jsonl)
    report.build(run.jsonl, Path(out), rows)
    return list(rows)
