"""Reading results.jsonl back: every line checked (batch/rows.py), read into the model, and what
the readers derive from it worked out once, so that a line no reader can use is skipped with a
warning where it is read (`--resume`, `report`, `merge`), never a crash later."""

from __future__ import annotations

import json
import sys
from pathlib import Path

from ..results import BatchRow
from ..safefile import shown
from .rows import checked


def read_jsonl(path: Path, *, warn: bool = True) -> list[BatchRow]:
    """Every line that is a student's result (or a student not graded), read into the model; any
    other line, a line cut off by a crash or one that is valid JSON but no result, is skipped with
    a warning (and graded again by --resume)."""
    rows: list[BatchRow] = []
    if not path.exists():
        return rows
    for n, line in enumerate(path.read_text(encoding="utf-8", errors="replace").splitlines(), 1):
        if not line.strip():
            continue
        why: str | None
        model: BatchRow | None = None
        try:
            row = json.loads(line)
        except (json.JSONDecodeError, RecursionError):
            row, why = None, "not complete JSON (cut off?)"
        else:
            why, model = checked(row)
        if why is None and model is not None:
            try:
                rows.append(_read_back(model))
                continue
            except Exception as exc:  # whatever a forged line makes the model raise: that line's, not the run's
                why = f"not a result ({type(exc).__name__}: {shown(str(exc))[:200]})"
        if warn:
            sys.stderr.write(f"warning: {path} line {n}: {why}; skipped\n")
    return rows


def _read_back(model: BatchRow) -> BatchRow:
    """The model of a line, with everything the readers derive from it worked out once here (the
    words of every reason and message; the totals and the summary are the model's own), so that a value no reader can
    use fails on its line rather than in the report."""
    from ..report.json_report import to_dict

    if model.result is not None:
        r = model.result
        to_dict(r)  # every case's words and status label
    return model
