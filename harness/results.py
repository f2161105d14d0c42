"""Grade results: frozen, versioned, JSON-serialisable values.

Reporters read these; nothing here knows how it is shown.
"""

from __future__ import annotations

import dataclasses
import enum
from dataclasses import dataclass
from typing import Any

from harness.compare import WorstPixel
from harness.glsl import SourceProblem

SCHEMA = "shadergrade.grade/1"


class Status(enum.IntEnum):
    """Ordered: when results roll up, the worst wins (piglit)."""

    PASS = 0
    PARTIAL = 1
    FAIL = 2
    ERROR = 3

    @property
    def label(self) -> str:
        return self.name.lower()


@dataclass(frozen=True)
class TermResult:
    term: str  # ambient | diffuse | specular
    exercised: bool  # False when the scene gives this term nothing to light
    present: bool  # the student's render lights anything with only this term on
    match_fraction: float
    credit: float
    status: Status


@dataclass(frozen=True)
class Diagnosis:
    mistake: str  # id in reference_shaders/mistakes.yaml
    title: str
    hint: str
    confidence: float  # share of the pixels that differ from the reference which the mistake explains
    match_fraction: float  # how much of the student's render matches the mistake's render


@dataclass(frozen=True)
class Artifacts:
    student: str  # paths relative to the output folder
    reference: str
    diff: str
    strip: str


@dataclass(frozen=True)
class CaseResult:
    id: str
    title: str
    status: Status
    points: float
    max_points: float
    hidden: bool = False
    match_fraction: float = 0.0
    pixels: int = 0
    coverage_errors: int = 0
    nonfinite_pixels: int = 0
    mean_abs_error: float = 0.0
    max_abs_error: int = 0
    rmse: float = 0.0
    worst_pixel: WorstPixel | None = None
    variant: str = ""  # the accepted reference variant that scored best
    terms: tuple[TermResult, ...] = ()
    reason: str = ""  # one line for the table
    messages: tuple[str, ...] = ()
    diagnosis: tuple[Diagnosis, ...] = ()
    error_kind: str | None = None  # compile | contract | input | timeout | crash
    artifacts: Artifacts | None = None
    elapsed_s: float = 0.0


@dataclass(frozen=True)
class GradeResult:
    assignment: str
    submission: str
    cases: tuple[CaseResult, ...]
    errors: tuple[SourceProblem, ...]  # compile, link, contract and input problems
    warnings: tuple[SourceProblem, ...]  # likely bugs: unused uniforms, unknown names
    bindings: tuple[dict[str, Any], ...]  # role -> student's name, for "which alias was bound"
    passing_score: float
    environment: dict[str, str]
    elapsed_s: float = 0.0
    schema: str = SCHEMA

    @property
    def points(self) -> float:
        return round(sum(c.points for c in self.cases), 4)

    @property
    def max_points(self) -> float:
        return round(sum(c.max_points for c in self.cases), 4)

    @property
    def score(self) -> float:
        return self.points / self.max_points if self.max_points else 0.0

    @property
    def passed(self) -> bool:
        return self.score + 1e-9 >= self.passing_score

    @property
    def status(self) -> Status:
        return max((c.status for c in self.cases), default=Status.ERROR)


def to_jsonable(obj: Any) -> Any:
    if isinstance(obj, Status):
        return obj.label
    if dataclasses.is_dataclass(obj) and not isinstance(obj, type):
        return {f.name: to_jsonable(getattr(obj, f.name)) for f in dataclasses.fields(obj)}
    if isinstance(obj, (list, tuple)):
        return [to_jsonable(x) for x in obj]
    if isinstance(obj, dict):
        return {str(k): to_jsonable(v) for k, v in obj.items()}
    if isinstance(obj, float):
        return round(obj, 6)
    return obj
