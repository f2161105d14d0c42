"""Grade results: the one typed model every output is made from (frozen, versioned, JSON-able).

It imports nothing of the grading above it. Explanations are structured: a case's `why` and
`details` are `Phrase`s (a kind and its parameters); the words a student reads are rendered from
them by the reporters (report/words.py). The JSON of schema `shadergrade.grade/1` and
`shadergrade.batch/1`, and reading it back, is report/json_report.py's.
"""

from __future__ import annotations

import enum
from dataclasses import dataclass, field
from typing import Any, Literal

from .glsl import SourceProblem

SCHEMA = "shadergrade.grade/1"
BATCH_SCHEMA = "shadergrade.batch/1"

ErrorKind = Literal["compile", "link", "contract", "input", "timeout", "crash", "memory"]


class Status(enum.IntEnum):
    """Ordered: when results roll up, the worst wins (piglit). HIDDEN is the student's view of
    the hidden scenes (report/redact.py): no status at all, so it never wins."""

    HIDDEN = -1
    PASS = 0
    PARTIAL = 1
    FAIL = 2
    ERROR = 3

    @property
    def label(self) -> str:
        return self.name.lower()

    @classmethod
    def of(cls, label: str) -> Status:
        return cls[label.upper()]


@dataclass(frozen=True)
class Phrase:
    """One statement about a case, as data: report/words.py renders it. `params` hold numbers,
    text, tuples of them, or other phrases (the causes of an unlit render)."""

    kind: str
    params: tuple[tuple[str, Any], ...] = ()

    def get(self, key: str, default: Any = None) -> Any:
        return next((v for k, v in self.params if k == key), default)


def phrase(kind: str, **params: Any) -> Phrase:
    return Phrase(kind, tuple((k, tuple(v) if isinstance(v, list) else v) for k, v in params.items()))


@dataclass(frozen=True)
class WorstPixel:
    x: int
    y: int  # row from the top of the image
    expected: tuple[int, int, int]
    actual: tuple[int, int, int]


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
class BoundName:
    """Which of the student's names a role was bound to (`b.role`; `b["role"]` reads the same)."""

    role: str
    name: str
    type: str
    alias: bool
    adapted: bool

    def __getitem__(self, key: str) -> Any:  # the mapping view earlier releases gave
        return getattr(self, key)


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
    why: Phrase | None = None  # the one-line reason, as data
    details: tuple[Phrase, ...] = ()  # the further messages, as data
    diagnosis: tuple[Diagnosis, ...] = ()
    error_kind: ErrorKind | None = None
    artifacts: Artifacts | None = None
    elapsed_s: float = 0.0



@dataclass(frozen=True)
class GradeResult:
    assignment: str
    submission: str
    cases: tuple[CaseResult, ...]
    errors: tuple[SourceProblem, ...]  # compile, link, contract and input problems
    warnings: tuple[SourceProblem, ...]  # likely bugs: unused uniforms, unknown names
    bindings: tuple[BoundName, ...]  # which alias was bound
    passing_score: float
    environment: dict[str, str] = field(default_factory=dict)  # versions of the GL stack and ours, notes
    elapsed_s: float = 0.0
    schema: str = SCHEMA
    assignment_sha256: str = ""  # the content of the assignment that graded it (Assignment.digest)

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


@dataclass(frozen=True)
class LmsId:
    """Who a submission is in the LMS it was downloaded from, as the download's file names say
    (batch/intake.py), so that grades go back to the right person."""

    lms: Literal["canvas", "moodle", "blackboard"]
    user_id: str  # Canvas's user id, Moodle's participant id, Blackboard's user name
    submission_id: str = ""  # Canvas's submission (attachment) id; Blackboard's attempt time
    late: bool = False  # Canvas's LATE mark
    name: str = ""  # the name the LMS wrote (Canvas: lastfirst; Moodle: the full name)


@dataclass(frozen=True)
class BatchRow:
    """A line of results.jsonl: a student's result, or why they were not graded (a fault of ours)."""

    student: str
    result: GradeResult | None = None
    error: str | None = None
    lms: LmsId | None = None
    same_as: str | None = None  # the student whose byte-identical submission was graded for this one
    source: str = ""  # what in the submissions folder the student's files came from (batch/intake.py)
