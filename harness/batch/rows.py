"""What a line of results.jsonl must hold before the report, --resume or merge trust it.

A line can be valid JSON and still no result: written by another tool, edited by hand, cut and
pasted, forged. Each is read by the result model's own description (jsonshape.py), which checks
every field's type; what the readers need beyond types is checked here: a student id that is a
folder name, points that are numbers a grade can be, pictures inside the report's folder.
"""

from __future__ import annotations

import re
from typing import Any

from ..jsonshape import ShapeError
from ..results import BATCH_SCHEMA as SCHEMA
from ..results import BatchRow, Status

_ID = re.compile(r"[A-Za-z0-9._-]{1,200}")
_PICTURE = re.compile(r"students/[A-Za-z0-9._-]+/[A-Za-z0-9._-]+\.png")


def _number(x: Any) -> bool:
    return isinstance(x, (int, float)) and not isinstance(x, bool) and x == x and abs(x) < 1e12


def problem(row: Any) -> str | None:
    """None for a line the readers can use, else what is wrong with it (never an exception: a
    forged line is that line's problem)."""
    return checked(row)[0]


def checked(row: Any) -> tuple[str | None, BatchRow | None]:
    """(`problem`, the line read into the model when it has none): the model is made once, for the
    check and the reader alike."""
    try:
        return _problem(row)
    except (TypeError, ValueError, KeyError, AttributeError, IndexError, RecursionError) as exc:
        return f"not of the published shape ({type(exc).__name__})", None


def _problem(row: Any) -> tuple[str | None, BatchRow | None]:
    if not isinstance(row, dict) or row.get("schema") != SCHEMA:
        return f"not a line of {SCHEMA}", None
    if not (isinstance(row.get("student"), str) and _ID.fullmatch(row["student"])):
        return "no valid `student`", None
    if "result" not in row and not isinstance(row.get("error"), str):
        return "neither a `result` nor an `error`", None
    why, model = _shape(row)
    if why or "result" not in row:
        return why, model
    r = row["result"]
    for key in ("score", "points", "max_points"):  # what the CSV and the report add up
        if not _number(r[key]):
            return f"`result.{key}` is not a number a grade can be", None
    for c in r["cases"]:
        if not (_number(c["points"]) and _number(c["max_points"])):
            return f"`result.cases`: case {c['id']}'s points are not a number a grade can be", None
        if not all(isinstance(v, str) and _PICTURE.fullmatch(v) for v in _pictures(c["artifacts"] or {})):
            return f"`result.cases`: case {c['id']}: a picture outside the report's students/ folder", None
    return None, model


def _pictures(artifacts: dict[str, Any]) -> list[Any]:
    """Every picture path of a case's `artifacts`, its term checks' (`terms`: by term) among them."""
    paths = [v for k, v in artifacts.items() if k != "terms"]
    for term in (artifacts.get("terms") or {}).values():
        paths += [v for k, v in term.items() if k != "term"] if isinstance(term, dict) else [term]
    return paths


def _shape(row: dict[str, Any]) -> tuple[str | None, BatchRow | None]:
    """Every field, however deep, of the type the published schema gives it (the result model's
    own description, jsonshape.py): a line edited by hand or forged deep down (a term that is a
    list, a pixel that is text) is skipped where it is read, never a crash of the report built
    from it. An instructor's results hide nothing: a hidden status is no status of theirs."""
    from ..report.json_report import batch_row_from_dict

    try:
        model = batch_row_from_dict(row)
    except ShapeError as exc:
        return str(exc), None
    except (RecursionError, ValueError, TypeError) as exc:
        return f"not of the published shape ({type(exc).__name__})", None
    if model.result is not None and any(c.status is Status.HIDDEN for c in model.result.cases):
        return "`result.cases`: a hidden case in an instructor's results", None
    return None, model
