"""`shadergrade validate`: would this assignment's scenes catch the known mistakes?

Each mistake the assignment counts is rendered by the reference shaders with its MISTAKE_*
switches, then graded like a student's submission. A mistake is *caught* when it scores below
the assignment's passing score. The reference itself must score 100 %.
"""

from __future__ import annotations

from dataclasses import dataclass

from .assignment import Assignment
from .mistakes import Mistake
from .reference import reference_sources, variants
from .renderer import Renderer
from .results import GradeResult
from .submission import Submission
from .worker import grade_inline

SCHEMA = "shadergrade.validate/1"


@dataclass(frozen=True)
class MistakeRow:
    mistake: Mistake
    result: GradeResult

    @property
    def caught(self) -> bool:
        return not self.result.passed

    def credit(self, scene_id: str) -> float:
        case = next(c for c in self.result.cases if c.id == scene_id)
        return case.points / case.max_points if case.max_points else 0.0


@dataclass(frozen=True)
class Validation:
    assignment: Assignment
    reference: GradeResult
    rows: tuple[MistakeRow, ...]

    @property
    def ok(self) -> bool:
        return self.reference.score >= 1.0 - 1e-9 and all(r.caught for r in self.rows)


def _as_submission(label: str, sources: tuple[object, object]) -> Submission:
    vs, fs = sources
    return Submission(folder=label, vertex=vs, fragment=fs)  # type: ignore[arg-type]


def validate_assignment(assignment: Assignment, renderer: Renderer) -> Validation:
    spec = assignment.spec
    default = variants(spec)[0]
    ref = _as_submission("reference", reference_sources(spec.model, default, diffuse_only=spec.diffuse_only))
    reference, _ = grade_inline(assignment, ref, renderer=renderer)
    rows = []
    for mistake in assignment.mistakes:
        sub = _as_submission(f"mistake:{mistake.id}", mistake.sources(spec.model, default,
                                                                     diffuse_only=spec.diffuse_only))
        result, _ = grade_inline(assignment, sub, renderer=renderer)
        rows.append(MistakeRow(mistake, result))
    return Validation(assignment, reference, tuple(rows))
