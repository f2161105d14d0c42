"""What a line of results.jsonl must hold before the report, --resume or merge trust it.

A line can be valid JSON and still no result: written by another tool, edited by hand, cut and
pasted, forged. Each is checked for the fields and types the readers use (the CSV, the HTML
report, --resume); a picture's path must stay inside the report's folder. Pure functions.
"""

from __future__ import annotations

import re
from functools import lru_cache
from typing import Any

from ..results import BATCH_SCHEMA as SCHEMA
from ..results import Status

_STATUSES = {s.label for s in Status if s is not Status.HIDDEN}  # an instructor's results hide nothing
_ID = re.compile(r"[A-Za-z0-9._-]{1,200}")
_PICTURE = re.compile(r"students/[A-Za-z0-9._-]+/[A-Za-z0-9._-]+\.png")


def _number(x: Any) -> bool:
    return isinstance(x, (int, float)) and not isinstance(x, bool) and x == x and abs(x) < 1e12


def _text(x: Any) -> bool:
    return isinstance(x, str)


def _problems(items: Any) -> str | None:
    if not isinstance(items, list):
        return "not a list"
    for p in items:
        if not (isinstance(p, dict) and _text(p.get("file")) and _text(p.get("message")) and _text(p.get("kind"))
                and (p.get("line") is None or _number(p.get("line")))):
            return "an entry without file, line, message and kind"
    return None


def _case(c: Any) -> str | None:
    if not isinstance(c, dict):
        return "a case that is no object"
    if not (_text(c.get("id")) and c.get("status") in _STATUSES and _number(c.get("points"))
            and _number(c.get("max_points")) and _text(c.get("reason"))):
        return "a case without id, status, points, max_points and reason"
    if not (isinstance(c.get("messages", []), list) and all(_text(m) for m in c.get("messages", []))):
        return f"case {c['id']}: `messages` is not a list of text"
    if not isinstance(c.get("hidden", False), bool):
        return f"case {c['id']}: `hidden` is not true or false"
    pictures = c.get("artifacts") or {}
    if not isinstance(pictures, dict) or not all(_text(v) and _PICTURE.fullmatch(v) for v in pictures.values()):
        return f"case {c['id']}: a picture outside the report's students/ folder"
    return None


def _lms_id(lms: Any) -> bool:
    return (isinstance(lms, dict) and set(lms) == {"lms", "user_id", "submission_id", "late", "name"}
            and lms["lms"] in ("canvas", "moodle", "blackboard") and isinstance(lms["late"], bool)
            and all(isinstance(lms[k], str) for k in ("user_id", "submission_id", "name")))


def problem(row: Any) -> str | None:
    """None for a line the readers can use, else what is wrong with it (never an exception: a
    forged line is that line's problem)."""
    try:
        return _problem(row)
    except (TypeError, ValueError, KeyError, AttributeError, IndexError, RecursionError) as exc:
        return f"not of the published shape ({type(exc).__name__})"


def _problem(row: Any) -> str | None:
    if not isinstance(row, dict) or row.get("schema") != SCHEMA:
        return f"not a line of {SCHEMA}"
    if not (_text(row.get("student")) and _ID.fullmatch(row["student"])):
        return "no valid `student`"
    for key in ("source", "same_as"):
        if key in row and not _text(row[key]):
            return f"`{key}` is not text"
    lms = row.get("lms")
    if lms is not None and not _lms_id(lms):
        return "`lms` is not an LMS identity (lms, user_id, submission_id, late, name)"
    if "result" not in row:
        return None if _text(row.get("error")) else "neither a `result` nor an `error`"
    r = row["result"]
    if not isinstance(r, dict):
        return "`result` is not an object"
    for key, ok in (("assignment", _text), ("score", _number), ("points", _number), ("max_points", _number),
                    ("status", lambda x: x in _STATUSES), ("passed", lambda x: isinstance(x, bool))):
        if not ok(r.get(key)):
            return f"`result.{key}` is missing or of the wrong type"
    for key in ("errors", "warnings"):
        why = _problems(r.get(key, []))
        if why:
            return f"`result.{key}`: {why}"
    diagnosis = r.get("diagnosis", [])
    if not (isinstance(diagnosis, list) and all(
            isinstance(d, dict) and _text(d.get("mistake")) and _text(d.get("title")) and _text(d.get("hint"))
            and isinstance(d.get("scenes", []), list) for d in diagnosis)):
        return "`result.diagnosis` is not a list of diagnoses"
    cases = r.get("cases")
    if not isinstance(cases, list):
        return "`result.cases` is not a list"
    for c in cases:
        why = _case(c)
        if why:
            return f"`result.cases`: {why}"
    return _shape(row)


@lru_cache(maxsize=1)
def _adapter() -> Any:
    from pydantic import TypeAdapter

    from ..report.json_report import BatchRowJSON

    return TypeAdapter(BatchRowJSON)


def _shape(row: dict[str, Any]) -> str | None:
    """Every field, however deep, of the type the published schema gives it (results.BatchRowJSON):
    a line edited by hand or forged deep down (a term that is a list, a pixel that is text) is
    skipped where it is read, never a crash of the report built from it."""
    from pydantic import ValidationError

    try:
        _adapter().validate_python(row, strict=True)
    except ValidationError as exc:
        first = exc.errors()[0]
        where = ".".join(str(p) for p in first["loc"][1:]) or "the line"  # the union's branch apart
        return f"`{where}`: {first['msg'].lower()}"
    except (RecursionError, ValueError, TypeError) as exc:
        return f"not of the published shape ({type(exc).__name__})"
    return None
