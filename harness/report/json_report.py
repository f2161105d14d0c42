"""The versioned JSON of the result model: schema shadergrade.grade/1 (one submission) and
shadergrade.batch/1 (a line of results.jsonl), reading them back, and their JSON Schemas.

The result model's classes (results.py) are the one description of the JSON: jsonshape.py
writes their fields, reads them back and makes the schema. This module adds what the reporters'
layer owns, the words: the tool's name and version on a result, each case's `reason` and
`messages`, and each diagnosis's `hint`, rendered from their phrases. Reading ignores the words
and works out what is derived again, so a report rebuilt from results.jsonl is built from the
model, never from raw dicts.
"""

from __future__ import annotations

import json
from typing import Any

from .. import jsonshape
from ..results import BATCH_SCHEMA, SCHEMA, BatchRow, CaseResult, Diagnosis, Finding, GradeResult
from ..version import tool_version
from .words import detail_words, hint_words, reason_words


def as_dict(result: GradeResult) -> dict[str, Any]:
    return to_dict(result, tool_version=tool_version())


def dumps(result: GradeResult) -> str:
    return json.dumps(as_dict(result), indent=2, allow_nan=False)


def _words(version: str) -> jsonshape.Extra:
    """The keys the reporters' layer adds: after which field, and what."""
    return {
        GradeResult: ("schema", lambda r: {"tool": {"name": "shadergrade", "version": version}}),
        CaseResult: ("terms", lambda c: {"reason": reason_words(c), "messages": list(detail_words(c))}),
        Diagnosis: ("title", lambda d: {"hint": hint_words(d)}),
        Finding: ("title", lambda f: {"hint": hint_words(f)}),
    }


_STRING = {"type": "string"}
WORDS_SCHEMA: dict[type, dict[str, dict[str, Any]]] = {  # the schemas of the keys `_words` adds
    GradeResult: {"tool": {"type": "object", "required": ["name", "version"],
                           "properties": {"name": _STRING, "version": _STRING}}},
    CaseResult: {"reason": _STRING, "messages": {"type": "array", "items": _STRING}},
    Diagnosis: {"hint": _STRING},  # the advice, after the fitted value's words
    Finding: {"hint": _STRING},
}


def case_to_dict(c: CaseResult) -> dict[str, Any]:
    data: dict[str, Any] = jsonshape.to_json(c, _words(""))
    return data


def to_dict(result: GradeResult, *, tool_version: str = "") -> dict[str, Any]:
    """The JSON of schema shadergrade.grade/1: the model's fields (those it derives too), and
    the words of each case for its readers."""
    data: dict[str, Any] = jsonshape.to_json(result, _words(tool_version))
    return data


def case_from_dict(d: dict[str, Any]) -> CaseResult:
    case: CaseResult = jsonshape.from_json(CaseResult, d)
    return case


def from_dict(d: dict[str, Any]) -> GradeResult:
    """The model back from its JSON (what is derived is derived again, not read); a ValueError
    (jsonshape.ShapeError, which says where) for JSON of another shape."""
    if not isinstance(d, dict) or d.get("schema") != SCHEMA:
        raise ValueError(f"not a {SCHEMA} result")
    result: GradeResult = jsonshape.from_json(GradeResult, d)
    return result


def batch_row_to_dict(row: BatchRow, *, tool_version: str = "") -> dict[str, Any]:
    data: dict[str, Any] = jsonshape.to_json(row, _words(tool_version))
    return data


def batch_row_from_dict(d: dict[str, Any]) -> BatchRow:
    if not isinstance(d, dict) or d.get("schema") != BATCH_SCHEMA:
        raise ValueError(f"not a line of {BATCH_SCHEMA}")
    row: BatchRow = jsonshape.from_json(BatchRow, d)
    return row
