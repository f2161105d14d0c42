"""Grade results: the one typed model every output is made from (frozen, versioned, JSON-able).

It imports nothing of the grading above it. Explanations are structured: a case's `why` and
`details` are `Phrase`s (a kind and its parameters); the words a student reads are rendered from
them by the reporters (report/words.py). What is worked out from the cases (points, score,
status, the findings) are fields with `init=False`: set once when a result is made, again by
`dataclasses.replace`, so never stale. These classes are also the one description of their JSON
(schema `shadergrade.grade/1` and `shadergrade.batch/1`): jsonshape.py writes it, reads it back
and makes its JSON Schema from the fields and their `shape()` marks; report/json_report.py adds
the words.
"""

from __future__ import annotations

import enum
from collections.abc import Callable
from dataclasses import dataclass, field, replace
from typing import Any, Final, Literal

from . import jsonshape
from .glsl import SourceProblem
from .jsonshape import shape

SCHEMA: Final = "shadergrade.grade/1"
BATCH_SCHEMA: Final = "shadergrade.batch/1"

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


# The codec's helpers are module functions, not closures: a nested function that calls itself
# is a reference cycle (it holds the cell that holds it), garbage only the cyclic collector
# frees, made for every phrase of every row a batch writes and a report reads.
def _phrase_json(p: Phrase) -> dict[str, Any]:
    return {"kind": p.kind, "params": {k: _param_json(v) for k, v in p.params}}


def _param_json(v: Any) -> Any:
    if isinstance(v, Phrase):
        return _phrase_json(v)
    if isinstance(v, tuple):
        return [_param_json(x) for x in v]
    return v


def _phrase_read(d: Any) -> Phrase:
    if not (isinstance(d, dict) and isinstance(d.get("kind"), str) and isinstance(d.get("params"), dict)):
        raise ValueError("not a phrase (kind and params)")
    return Phrase(d["kind"], tuple((str(k), _param_read(v)) for k, v in d["params"].items()))


def _param_read(v: Any) -> Any:
    if isinstance(v, dict) and set(v) == {"kind", "params"}:
        return _phrase_read(v)
    if isinstance(v, list):
        return tuple(_param_read(x) for x in v)
    if isinstance(v, dict):
        raise ValueError("a phrase's parameter is an object but no phrase")
    return v


# a phrase's parameters are open (numbers, text, lists of them, phrases): its own codec
jsonshape.register(Phrase, jsonshape.Codec(_phrase_json, _phrase_read, {
    "title": "Phrase", "type": "object", "required": ["kind", "params"],
    "properties": {"kind": {"type": "string"}, "params": {"type": "object"}}}))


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
    """A known mistake the student's render looks like. The catalogue's title and advice are its
    text; an input the student's program ignores, fitted (diagnosis/fitting.py), adds the value it
    behaves as if fixed at, as a phrase (`fit`). The JSON's `hint` is the words of both
    (report/words.py `hint_words`); the advice alone is its `advice`."""

    mistake: str  # id in reference_shaders/mistakes.yaml, or ignored-ROLE
    title: str
    # the catalogue's advice; before `fit`, results held the whole sentence as `hint` (its words the same)
    hint: str = field(metadata=shape(name="advice", older="hint"))
    confidence: float  # share of the pixels that differ from the reference which the mistake explains
    match_fraction: float  # how much of the student's render matches the mistake's render
    fit: Phrase | None = field(default=None, metadata=shape(omit=None))  # the fitted value


@dataclass(frozen=True)
class TermPictures:
    """A term check that cost points: the student's render of that term alone, the reference's, and
    what differs."""

    term: str
    student: str
    reference: str
    diff: str


@dataclass(frozen=True)
class Artifacts:
    student: str  # paths relative to the output folder
    reference: str
    diff: str
    strip: str
    terms: tuple[TermPictures, ...] = field(default=(), metadata=shape(keyed_by="term", omit=(), optional=True))

    def paths(self) -> tuple[str, ...]:
        """Every picture's path."""
        return (self.student, self.reference, self.diff, self.strip,
                *(p for t in self.terms for p in (t.student, t.reference, t.diff)))

    def mapped(self, f: Callable[[str], str]) -> Artifacts:
        """The same pictures, each path put through `f` (a prefix, a data URI)."""
        return Artifacts(f(self.student), f(self.reference), f(self.diff), f(self.strip),
                         tuple(TermPictures(t.term, f(t.student), f(t.reference), f(t.diff)) for t in self.terms))


@dataclass(frozen=True)
class BoundName:
    """Which of the student's names a role was bound to (`b.role`; `b["role"]` reads the same)."""

    role: str
    name: str
    type: str
    alias: bool
    adapted: bool
    inferred: bool = field(default=False, metadata=shape(omit=False))  # bound by the render (grading/infer.py)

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
    terms: tuple[TermResult, ...] = field(default=(), metadata=shape(keyed_by="term"))
    why: Phrase | None = None  # the one-line reason, as data
    details: tuple[Phrase, ...] = ()  # the further messages, as data
    diagnosis: tuple[Diagnosis, ...] = ()
    error_kind: ErrorKind | None = None
    artifacts: Artifacts | None = field(default=None, metadata=shape(none_as={}))
    elapsed_s: float = 0.0


@dataclass(frozen=True)
class Finding:
    """A known mistake, with the scenes whose (first) diagnosis it is: the submission's story."""

    mistake: str
    title: str
    hint: str = field(metadata=shape(name="advice", older="hint"))  # the catalogue's advice (as Diagnosis)
    fit: Phrase | None = field(metadata=shape(omit=None))  # the first scene's fitted value (as Diagnosis)
    scenes: tuple[str, ...]  # where it is the case's first diagnosis
    graded: int  # cases graded (not errors), hidden ones left out
    match_fraction: float  # mean over those scenes (4 digits)
    # the graded scenes where the render differs from the reference (not passed), hidden ones left out
    differing: int = field(default=0, metadata=shape(optional=True))
    # whether it explains most of those: only then is it the submission's story; otherwise it is
    # what some scenes look like, said so ("on scene X it looks like ...")
    explains: bool = field(default=False, metadata=shape(optional=True))


def _status(cases: tuple[CaseResult, ...], passed: bool) -> Status:
    """The worst case's status; a submission that passes is "pass" (not "partial") unless a case
    could not be graded at all."""
    worst = max((c.status for c in cases), default=Status.ERROR)
    return Status.PASS if passed and worst in (Status.PARTIAL, Status.FAIL) else worst


Story = Literal["none", "known", "unknown"]


def story(cases: tuple[CaseResult, ...], found: tuple[Finding, ...]) -> Story:
    """What the diagnosis can say of the submission: "none" where no graded scene differs from the
    reference, "known" where a known mistake explains most of the scenes that do, "unknown" where
    none does (every channel then says it is not a mistake shadergrade knows)."""
    if not any(c.status in (Status.PARTIAL, Status.FAIL) and not c.hidden for c in cases):
        return "none"
    return "known" if any(f.explains for f in found) else "unknown"


def findings(cases: tuple[CaseResult, ...]) -> tuple[Finding, ...]:
    """The cases' first diagnoses grouped by mistake, most scenes first (hidden scenes left out)."""
    graded = sum(1 for c in cases if c.status is not Status.ERROR and not c.hidden)
    by_id: dict[str, list[tuple[CaseResult, Diagnosis]]] = {}
    for case in cases:
        if case.diagnosis and not case.hidden:
            by_id.setdefault(case.diagnosis[0].mistake, []).append((case, case.diagnosis[0]))
    differing = sum(1 for c in cases if c.status in (Status.PARTIAL, Status.FAIL) and not c.hidden)
    found = [
        Finding(hits[0][1].mistake, hits[0][1].title, hits[0][1].hint, hits[0][1].fit, tuple(c.id for c, _ in hits),
                graded, sum(d.match_fraction for _, d in hits) / len(hits), differing, 2 * len(hits) > differing)
        for hits in by_id.values()
    ]
    ranked = sorted(found, key=lambda f: (-len(f.scenes), -f.match_fraction))
    return tuple(replace(f, match_fraction=round(f.match_fraction, 4)) for f in ranked)


@dataclass(frozen=True, kw_only=True)
class GradeResult:
    """One submission's grade. The fields are in the order its JSON has them."""

    schema: Literal["shadergrade.grade/1"] = SCHEMA
    assignment: str
    assignment_sha256: str = field(default="", metadata=shape(optional=True))  # Assignment.digest (absent before)
    submission: str
    score: float = field(init=False)  # points / max_points (6 digits)
    points: float = field(init=False)
    max_points: float = field(init=False)
    passed: bool = field(init=False)
    passing_score: float
    status: Status = field(init=False)  # the worst case's; "pass" for a submission that passes (_status)
    environment: dict[str, str] = field(default_factory=dict)  # versions of the GL stack and ours, notes
    elapsed_s: float = 0.0
    errors: tuple[SourceProblem, ...]  # compile, link, contract and input problems
    warnings: tuple[SourceProblem, ...]  # likely bugs: unused uniforms, unknown names
    bindings: tuple[BoundName, ...]  # which alias was bound
    findings: tuple[Finding, ...] = field(init=False, metadata=shape(name="diagnosis"))
    story: Story = field(init=False)  # story(): whether a known mistake explains the scenes that differ
    cases: tuple[CaseResult, ...]
    # how the submission was read (a file used under another name, an encoding fixed up): every
    # channel that shows the result shows these too; the JSON holds them in `environment`
    notes: tuple[str, ...] = field(init=False, metadata=shape(written=False))

    def __post_init__(self) -> None:
        points = round(sum(c.points for c in self.cases), 4)
        max_points = round(sum(c.max_points for c in self.cases), 4)
        score = points / max_points if max_points else 0.0
        found = findings(self.cases)
        derived = {"points": points, "max_points": max_points, "score": round(score, 6),
                   "passed": score + 1e-9 >= self.passing_score,
                   "status": _status(self.cases, score + 1e-9 >= self.passing_score),
                   "findings": found, "story": story(self.cases, found),
                   "notes": tuple(n for n in self.environment.get("notes", "").split("; ") if n)}
        for name, value in derived.items():
            object.__setattr__(self, name, value)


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

    schema: Literal["shadergrade.batch/1"] = field(default=BATCH_SCHEMA, init=False)
    student: str
    result: GradeResult | None = field(default=None, metadata=shape(omit=None))
    error: str | None = field(default=None, metadata=shape(omit=None))
    lms: LmsId | None = field(default=None, metadata=shape(omit=None))  # from an LMS's download
    # the student whose byte-identical submission was graded for this one: the result is theirs,
    # with this student's folder as its submission
    same_as: str | None = field(default=None, metadata=shape(omit=None))
    source: str = field(default="", metadata=shape(omit=""))  # what in the submissions folder it came from
