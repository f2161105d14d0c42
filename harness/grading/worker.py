"""One grading worker: a render server for the student's code, plus the caches that outlive a grade.

The render server (gl/server.py) is the isolation: the student's shaders run only there,
with a per-request timeout, a total timeout per submission and a memory cap. This class ties it
to a Session, so a batch of submissions shares the reference renders, and assembles each
grade's events into a GradeResult.
"""

from __future__ import annotations

import time
from typing import TYPE_CHECKING

from ..gl.server import RemoteGL
from ..limits import Budget

# Kept light on purpose: the CLI starts a worker before the heavy modules are imported, so the
# render server's start-up overlaps with parsing the assignment.
if TYPE_CHECKING:
    import numpy as np

    from ..assignment import Assignment
    from ..results import GradeResult
    from ..submission import Submission
    from .run import Event
    from .session import Session

Images = dict[str, dict[str, "np.ndarray"]]


def assemble(assignment: Assignment, submission: Submission, events: list[Event],
             elapsed_s: float) -> tuple[GradeResult, Images]:
    from ..results import GradeResult, phrase
    from ..version import tool_version as shadergrade_version
    from .run import CaseDone, Header, error_case

    header = next((e for e in events if isinstance(e, Header)), None)
    done = {e.index: e for e in events if isinstance(e, CaseDone)}
    cases = []
    images: Images = {}
    for i, scene in enumerate(assignment.scenes):
        if i in done:
            cases.append(done[i].result)
            pictures = done[i].images
            if pictures is not None:
                images[scene.id] = pictures
        else:
            cases.append(error_case(scene, "crash", phrase("stopped-early")))
    from ..diagnosis.rules import reconcile

    env = dict(header.environment) if header else {}
    env["shadergrade_version"] = shadergrade_version()
    notes = (*submission.notes, *(header.notes if header else ()))
    if notes:
        env["notes"] = "; ".join(notes)
    result = GradeResult(
        assignment=assignment.id, submission=submission.folder, cases=reconcile(tuple(cases)),
        errors=header.errors if header else (), warnings=header.warnings if header else (),
        bindings=header.bindings if header else (), passing_score=assignment.spec.passing_score,
        environment=env, elapsed_s=round(elapsed_s, 3), assignment_sha256=assignment.digest,
    )
    return result, images


def grade_inline(assignment: Assignment, submission: Submission, *, software: bool = False,
                 images: bool = False, session: Session | None = None) -> tuple[GradeResult, Images]:
    """No isolation (this process's GL context): for trusted input, tests and debugging."""
    from .run import iter_grade

    t0 = time.perf_counter()
    events = list(iter_grade(assignment, submission, software=software, images=images, session=session))
    return assemble(assignment, submission, events, time.perf_counter() - t0)


class Worker:
    """Grades submissions one after another through one isolated render server."""

    def __init__(self, *, software: bool = False, limits: Budget | None = None) -> None:
        self.limits = limits or Budget()
        self.gl = RemoteGL(software=software, memory_mb=self.limits.memory_mb,
                           start_timeout_s=self.limits.start_timeout_s)
        self._session: Session | None = None

    def start(self) -> Worker:
        self.gl.start()
        return self

    def close(self, *, wait: bool = True) -> None:
        self.gl.close(wait=wait)

    def __enter__(self) -> Worker:
        return self

    def __exit__(self, *_: object) -> None:
        self.close()

    def grade(self, assignment: Assignment, submission: Submission, *,
              images: bool = False) -> tuple[GradeResult, Images]:
        self.gl.begin(self.limits.of(assignment.spec.case_timeout_s))
        if submission.complete and not submission.problems:  # compiled while the grader's modules load
            assert submission.vertex and submission.fragment
            self.gl.compile_ahead(submission.vertex, submission.fragment)
        from .run import iter_grade
        from .session import Session

        if self._session is None:
            self._session = Session(self.gl)
        t0 = time.perf_counter()
        try:
            events = list(iter_grade(assignment, submission, images=images, session=self._session))
        finally:
            self.gl.drop_ahead()
            self.gl.begin(Budget(total_cpu_s=None, wall_s=None))  # between submissions: only per request
        return assemble(assignment, submission, events, time.perf_counter() - t0)


def grade_isolated(assignment: Assignment, submission: Submission, *, software: bool = False,
                   images: bool = False, limits: Budget | None = None) -> tuple[GradeResult, Images]:
    with Worker(software=software, limits=limits).start() as worker:
        return worker.grade(assignment, submission, images=images)
