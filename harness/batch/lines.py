"""Reading results.jsonl back: every line checked (batch/rows.py), read into the model, and what
the readers derive from it worked out once, so that a line no reader can use is skipped with a
warning where it is read (`--resume`, `report`, `merge`), never a crash later.

The file is read a line at a time, never whole (a class of 500 is 10 MB of text), and each row
comes with where its line lies (`At`), so that a reader may keep only what it needs of a row
and read the whole row again later (batch/report.py's `ClassRows`).
"""

from __future__ import annotations

import json
import sys
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import BinaryIO

from ..results import BatchRow
from ..safefile import shown
from .rows import checked


@dataclass(frozen=True)
class At:
    """Where a row's line lies: the file's line that holds it (offset and length in bytes), and
    which of the pieces `str.splitlines` makes of it (a lone CR or a line separator splits it)."""

    offset: int
    length: int
    piece: int


def read_jsonl(path: Path, *, warn: bool = True) -> list[BatchRow]:
    """Every line that is a student's result (or a student not graded), read into the model; any
    other line, a line cut off by a crash or one that is valid JSON but no result, is skipped with
    a warning (and graded again by --resume)."""
    return [row for _, row in scan_jsonl(path, warn=warn)]


def scan_jsonl(path: Path, *, warn: bool = True) -> Iterator[tuple[At, BatchRow]]:
    """`read_jsonl`'s rows one at a time, each with where its line lies."""
    if not path.exists():
        return
    n = 0
    with path.open("rb") as fh:
        offset = 0
        for raw in fh:
            for piece, line in enumerate(raw.decode("utf-8", errors="replace").splitlines()):
                n += 1
                if not line.strip():
                    continue
                model, why = _row(line)
                if model is not None:
                    yield At(offset, len(raw), piece), model
                elif warn:
                    sys.stderr.write(f"warning: {path} line {n}: {why}; skipped\n")
            offset += len(raw)


def read_at(fh: BinaryIO, at: At) -> BatchRow | None:
    """The row whose line lies `at`, read again (None: that line is no row now). Its words were
    worked out when it was first read (`_read_back`), so only the model is made again."""
    fh.seek(at.offset)
    pieces = fh.read(at.length).decode("utf-8", errors="replace").splitlines()
    return _row(pieces[at.piece], again=True)[0] if at.piece < len(pieces) else None


def _row(line: str, *, again: bool = False) -> tuple[BatchRow | None, str | None]:
    """(the line's row, None), or (None, why it is none)."""
    try:
        row = json.loads(line)
    except (json.JSONDecodeError, RecursionError):
        return None, "not complete JSON (cut off?)"
    why, model = checked(row)
    if why is None and model is not None:
        if again:
            return model, None
        try:
            return _read_back(model), None
        except Exception as exc:  # whatever a forged line makes the model raise: that line's, not the run's
            why = f"not a result ({type(exc).__name__}: {shown(str(exc))[:200]})"
    return None, why


def _read_back(model: BatchRow) -> BatchRow:
    """The model of a line, with everything the readers derive from it worked out once here (the
    words of every reason and message; the totals and the summary are the model's own), so that a value no reader can
    use fails on its line rather than in the report."""
    from ..report.json_report import to_dict

    if model.result is not None:
        r = model.result
        to_dict(r)  # every case's words and status label
    return model
