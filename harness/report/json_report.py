"""The versioned JSON of the result model: schema shadergrade.grade/1 (one submission) and
shadergrade.batch/1 (a line of results.jsonl), and reading them back.

`to_dict` gives the model's fields plus what is derived from them for its readers (score,
passed, status, the diagnosis summary, each case's words); `from_dict` reads the fields back into
the same values and derives the rest again, so a report rebuilt from results.jsonl is built from
the model, never from raw dicts. The JSON shape is described by the TypedDicts at the end, from
which report/schema.py generates the shipped JSON Schemas.
"""

from __future__ import annotations

import json
from typing import Any, Literal

from typing_extensions import NotRequired, TypedDict  # pydantic makes the schemas from these on 3.11 too

from ..glsl import SourceProblem
from ..results import (
    BATCH_SCHEMA,
    SCHEMA,
    Artifacts,
    BatchRow,
    BoundName,
    CaseResult,
    Diagnosis,
    ErrorKind,
    GradeResult,
    LmsId,
    Phrase,
    Status,
    TermResult,
    WorstPixel,
)
from ..version import tool_version
from .words import detail_words, reason_words


def as_dict(result: GradeResult) -> dict[str, Any]:
    return to_dict(result, tool_version=tool_version())


def dumps(result: GradeResult) -> str:
    return json.dumps(as_dict(result), indent=2, allow_nan=False)


# -- to JSON and back -----------------------------------------------------------------------------------

def _data(obj: Any) -> Any:
    from .. import dataio

    return dataio.to_data(obj)


def _phrase_data(p: Phrase) -> dict[str, Any]:
    def value(v: Any) -> Any:
        if isinstance(v, Phrase):
            return _phrase_data(v)
        if isinstance(v, tuple):
            return [value(x) for x in v]
        return v

    return {"kind": p.kind, "params": {k: value(v) for k, v in p.params}}


def _phrase_from(d: dict[str, Any]) -> Phrase:
    def value(v: Any) -> Any:
        if isinstance(v, dict) and set(v) == {"kind", "params"}:
            return _phrase_from(v)
        if isinstance(v, list):
            return tuple(value(x) for x in v)
        return v

    return Phrase(d["kind"], tuple((k, value(v)) for k, v in d["params"].items()))


def _problem(p: SourceProblem) -> dict[str, Any]:
    return {"file": p.file, "line": p.line, "message": p.message, "kind": p.kind}


def _term(t: TermResult) -> dict[str, Any]:
    return {"term": t.term, "exercised": t.exercised, "present": t.present, "match_fraction": t.match_fraction,
            "credit": t.credit, "status": t.status.label}


def case_to_dict(c: CaseResult) -> dict[str, Any]:
    return {
        "id": c.id, "title": c.title, "status": c.status.label, "points": c.points, "max_points": c.max_points,
        "hidden": c.hidden, "match_fraction": c.match_fraction, "pixels": c.pixels,
        "coverage_errors": c.coverage_errors, "nonfinite_pixels": c.nonfinite_pixels,
        "mean_abs_error": c.mean_abs_error, "max_abs_error": c.max_abs_error, "rmse": c.rmse,
        "worst_pixel": _data(c.worst_pixel), "variant": c.variant, "terms": {t.term: _term(t) for t in c.terms},
        "reason": reason_words(c), "messages": list(detail_words(c)),
        "why": _phrase_data(c.why) if c.why else None, "details": [_phrase_data(p) for p in c.details],
        "diagnosis": [_data(d) for d in c.diagnosis], "error_kind": c.error_kind,
        "artifacts": _data(c.artifacts) if c.artifacts else {}, "elapsed_s": c.elapsed_s,
    }


def to_dict(result: GradeResult, *, tool_version: str = "") -> dict[str, Any]:
    """The JSON of schema shadergrade.grade/1: the model's fields, plus what is derived from them
    (score, passed, status, the diagnosis summary, the words of each case) for its readers."""
    from ..diagnosis.rules import summarise

    return {
        "schema": result.schema,
        "tool": {"name": "shadergrade", "version": tool_version},
        "assignment": result.assignment,
        "assignment_sha256": result.assignment_sha256,
        "submission": result.submission,
        "score": round(result.score, 6),
        "points": result.points,
        "max_points": result.max_points,
        "passed": result.passed,
        "passing_score": result.passing_score,
        "status": result.status.label,
        "environment": dict(result.environment),
        "elapsed_s": result.elapsed_s,
        "errors": [_problem(e) for e in result.errors],
        "warnings": [_problem(w) for w in result.warnings],
        "bindings": [_data(b) for b in result.bindings],
        "diagnosis": [{"mistake": f.mistake, "title": f.title, "hint": f.hint, "scenes": list(f.scenes),
                       "graded": f.graded, "match_fraction": round(f.match_fraction, 4)}
                      for f in summarise(result.cases)],
        "cases": [case_to_dict(c) for c in result.cases],
    }


def _problem_from(d: dict[str, Any]) -> SourceProblem:
    return SourceProblem(d["file"], d["line"], d["message"], d["kind"])


def case_from_dict(d: dict[str, Any]) -> CaseResult:
    w = d.get("worst_pixel")
    return CaseResult(
        id=d["id"], title=d["title"], status=Status.of(d["status"]), points=d["points"],
        max_points=d["max_points"], hidden=d["hidden"], match_fraction=d["match_fraction"], pixels=d["pixels"],
        coverage_errors=d["coverage_errors"], nonfinite_pixels=d["nonfinite_pixels"],
        mean_abs_error=d["mean_abs_error"], max_abs_error=d["max_abs_error"], rmse=d["rmse"],
        worst_pixel=WorstPixel(w["x"], w["y"], tuple(w["expected"]), tuple(w["actual"])) if w else None,
        variant=d["variant"],
        terms=tuple(TermResult(t["term"], t["exercised"], t["present"], t["match_fraction"], t["credit"],
                               Status.of(t["status"])) for t in d["terms"].values()),
        why=_phrase_from(d["why"]) if d.get("why") else None,
        details=tuple(_phrase_from(p) for p in d.get("details", [])),
        diagnosis=tuple(Diagnosis(**x) for x in d["diagnosis"]), error_kind=d["error_kind"],
        artifacts=Artifacts(**d["artifacts"]) if d.get("artifacts") else None, elapsed_s=d["elapsed_s"],
    )


def from_dict(d: dict[str, Any]) -> GradeResult:
    """The model back from its JSON (what is derived is derived again, not read)."""
    if d.get("schema") != SCHEMA:
        raise ValueError(f"not a {SCHEMA} result")
    return GradeResult(
        assignment=d["assignment"], submission=d["submission"],
        cases=tuple(case_from_dict(c) for c in d["cases"]),
        errors=tuple(_problem_from(e) for e in d["errors"]), warnings=tuple(_problem_from(w) for w in d["warnings"]),
        bindings=tuple(BoundName(**b) for b in d["bindings"]), passing_score=d["passing_score"],
        environment=dict(d["environment"]), elapsed_s=d["elapsed_s"], schema=d["schema"],
        assignment_sha256=d.get("assignment_sha256", ""),
    )


def batch_row_to_dict(row: BatchRow, *, tool_version: str = "") -> dict[str, Any]:
    out: dict[str, Any] = {"schema": BATCH_SCHEMA, "student": row.student}
    if row.lms is not None:
        out["lms"] = {"lms": row.lms.lms, "user_id": row.lms.user_id, "submission_id": row.lms.submission_id,
                      "late": row.lms.late, "name": row.lms.name}
    if row.result is not None:
        out["result"] = to_dict(row.result, tool_version=tool_version)
    else:
        out["error"] = row.error or ""
    if row.same_as is not None:
        out["same_as"] = row.same_as
    if row.source:
        out["source"] = row.source
    return out


def batch_row_from_dict(d: dict[str, Any]) -> BatchRow:
    lms = LmsId(**d["lms"]) if d.get("lms") else None
    same_as, source = d.get("same_as"), d.get("source", "")
    if "result" in d:
        return BatchRow(d["student"], from_dict(d["result"]), lms=lms, same_as=same_as, source=source)
    return BatchRow(d["student"], None, d["error"], lms=lms, same_as=same_as, source=source)


# -- the JSON's shape, for the schemas (report/schema.py) ----------------------------------------------------

StatusLabel = Literal["hidden", "pass", "partial", "fail", "error"]


class ProblemJSON(TypedDict):
    file: str
    line: int | None
    message: str
    kind: str


class WorstPixelJSON(TypedDict):
    x: int
    y: int
    expected: list[int]
    actual: list[int]


class TermJSON(TypedDict):
    term: str
    exercised: bool
    present: bool
    match_fraction: float
    credit: float
    status: StatusLabel


class PhraseJSON(TypedDict):
    kind: str
    params: dict[str, Any]


class DiagnosisJSON(TypedDict):
    mistake: str
    title: str
    hint: str
    confidence: float
    match_fraction: float


class ArtifactsJSON(TypedDict, total=False):
    student: str
    reference: str
    diff: str
    strip: str


class CaseJSON(TypedDict):
    id: str
    title: str
    status: StatusLabel
    points: float
    max_points: float
    hidden: bool
    match_fraction: float
    pixels: int
    coverage_errors: int
    nonfinite_pixels: int
    mean_abs_error: float
    max_abs_error: int
    rmse: float
    worst_pixel: WorstPixelJSON | None
    variant: str
    terms: dict[str, TermJSON]
    reason: str
    messages: list[str]
    why: PhraseJSON | None
    details: list[PhraseJSON]
    diagnosis: list[DiagnosisJSON]
    error_kind: ErrorKind | None
    artifacts: ArtifactsJSON
    elapsed_s: float


class BindingJSON(TypedDict):
    role: str
    name: str
    type: str
    alias: bool
    adapted: bool


class FindingJSON(TypedDict):
    mistake: str
    title: str
    hint: str
    scenes: list[str]
    graded: int
    match_fraction: float


class ToolJSON(TypedDict):
    name: str
    version: str


class GradeJSON(TypedDict):
    schema: Literal["shadergrade.grade/1"]
    tool: ToolJSON
    assignment: str
    assignment_sha256: NotRequired[str]  # SHA-256 of the assignment's files (absent in older results)
    submission: str
    score: float
    points: float
    max_points: float
    passed: bool
    passing_score: float
    status: StatusLabel
    environment: dict[str, str]
    elapsed_s: float
    errors: list[ProblemJSON]
    warnings: list[ProblemJSON]
    bindings: list[BindingJSON]
    diagnosis: list[FindingJSON]
    cases: list[CaseJSON]


class LmsJSON(TypedDict):
    lms: Literal["canvas", "moodle", "blackboard"]
    user_id: str
    submission_id: str
    late: bool
    name: str


class _BatchRowBase(TypedDict):
    schema: Literal["shadergrade.batch/1"]
    student: str
    lms: NotRequired[LmsJSON]  # when the submission came from an LMS download
    # the student whose byte-identical submission was graded once for both: the result is theirs,
    # with this student's folder as its submission
    same_as: NotRequired[str]
    source: NotRequired[str]  # the folder, zip or LMS files in the submissions folder the student's files came from


class BatchGradedJSON(_BatchRowBase):
    result: GradeJSON


class BatchNotGradedJSON(_BatchRowBase):
    error: str


BatchRowJSON = BatchGradedJSON | BatchNotGradedJSON
