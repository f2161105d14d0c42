"""Grades back into the LMS: the file each LMS's own grade import reads, by the rules it reads with.

- Canvas, Gradebook "Import" (canvas-lms lib/gradebook_importer.rb): a header row whose first
  column says Student and second ID, the student columns ending with Section (`Student, ID,
  SIS User ID, SIS Login ID, Section`); an optional `Points Possible` row; then a column per
  assignment, `Title (assignment id)` for an existing one, a plain title for a new one. A row is
  matched by its ID, Canvas's user id (the one a submissions download names), before the SIS
  ids and, last, the name; so every row here carries the ID, and a student without one is left
  out, never matched by name.
- Moodle, the assignment's offline grading worksheet (mod/assign/feedback/offline
  importgradeslib.php): the columns `Identifier`, `Grade` and `Last modified (grade)` must all be
  there, found by those names; the identifier is `Participant N`, N the participant id that
  "Download all submissions" names (the assignment's unique id for the user, not the user id);
  a grade is skipped when Moodle's was modified more than a minute after `Last modified (grade)`;
  `Feedback comments` (HTML) is read when the comments plugin is on.
- Blackboard Learn, Grade Center "Work Offline > Upload" ("Uploading External Grade Center
  Items"): a header row; students by `Username`; an existing column by its Column ID
  (`Lab 3 [Total Pts: 100 Score] |123456`), a column without one is created; comma-delimited
  files have every value in quotes, tab-delimited ones (Blackboard's own `.xls` download) not.

With the file the LMS exported (`sheet`), its rows and columns are kept as they came and only the
grades (and Moodle's feedback) are filled in: the LMS then sees a change in that column alone.
"""

from __future__ import annotations

import csv
import html
import io
import re
from collections.abc import Iterable
from dataclasses import dataclass
from datetime import datetime, timezone
from pathlib import Path

from ..errors import InputError
from ..report import points
from ..report.redact import for_students
from ..report.words import reason_words
from ..results import BatchRow, GradeResult, Status
from .report import cell

KINDS = ("canvas", "moodle", "blackboard")
FILES = {"canvas": "canvas-gradebook-import.csv", "moodle": "moodle-grading-worksheet.csv",
         "blackboard": "blackboard-grade-center-upload.csv"}
MAX_SHEET_BYTES = 50 * 2**20  # a gradebook of thousands of students and columns
PARTICIPANT = "Participant "  # Moodle's get_string('hiddenuser', 'assign'), which the import strips
_CANVAS_STUDENT = ("Student", "ID", "SIS User ID", "SIS Login ID", "Section")


@dataclass(frozen=True)
class Export:
    path: Path
    written: int  # students whose grade is in the file
    unmatched: tuple[str, ...]  # graded students the file has no row for: "who (why)", never guessed
    not_graded: tuple[str, ...]  # the sheet's students nobody here graded: their rows are left as they came


@dataclass
class _Sheet:
    rows: list[list[str]]
    delimiter: str
    encoding: str  # as read: utf-8, utf-8-sig (a BOM) or utf-16 (Blackboard's .xls)


def _read_sheet(path: Path) -> _Sheet:
    if not path.is_file():
        raise InputError(f"--lms-sheet {path}: no such file", hint="give the file the LMS exported")
    if path.stat().st_size > MAX_SHEET_BYTES:
        raise InputError(f"--lms-sheet {path}: over {MAX_SHEET_BYTES // 2**20} MB, not a gradebook export")
    data = path.read_bytes()
    if data.startswith((b"\xff\xfe", b"\xfe\xff")):
        encoding = "utf-16"
    else:
        encoding = "utf-8-sig" if data.startswith(b"\xef\xbb\xbf") else "utf-8"
    try:
        text = data.decode(encoding)
    except UnicodeDecodeError as exc:
        raise InputError(f"{path}: not text in UTF-8 or UTF-16 ({exc.reason} at byte {exc.start})",
                         hint="give the file as the LMS exported it") from None
    text = text.lstrip("\ufeff")
    head = text.splitlines()[:3]
    # the delimiter that splits the first lines into the most fields, the same number on each (as Canvas decides)
    counts = {d: {len(next(csv.reader([line], delimiter=d), [])) for line in head} for d in (",", ";", "\t")}
    delimiter = max((d for d, c in counts.items() if len(c) == 1), key=lambda d: min(counts[d]), default=",")
    rows = [list(r) for r in csv.reader(io.StringIO(text, newline=""), delimiter=delimiter)]
    if not rows:
        raise InputError(f"{path}: empty", hint="give the file as the LMS exported it")
    return _Sheet(rows, delimiter, encoding)


def _write_sheet(sheet: _Sheet, path: Path, *, quote_all: bool = False) -> None:
    buffer = io.StringIO()
    csv.writer(buffer, delimiter=sheet.delimiter, quoting=csv.QUOTE_ALL if quote_all else csv.QUOTE_MINIMAL,
               lineterminator="\r\n").writerows(sheet.rows)
    path.write_bytes(buffer.getvalue().encode(sheet.encoding))  # utf-16 and utf-8-sig write their BOM


@dataclass(frozen=True)
class _Grade:
    """What the import file takes of a graded student's row: a class's rows are gone through one
    at a time, and only this of each is kept."""

    student: str
    name: str  # the name the LMS wrote (`_name`)
    points: float
    max_points: float
    feedback: str  # Moodle's feedback comment ("" for the others)


def _graded(rows: Iterable[BatchRow], kind: str) -> tuple[dict[str, _Grade], list[str]]:
    """The graded students by their id in `kind`, and those without one (why)."""
    ids: dict[str, _Grade] = {}
    missing: list[str] = []
    for row in rows:
        if row.result is None:
            missing.append(f"{row.student} (not graded: run batch --resume)")
        elif row.lms is None or row.lms.lms != kind or not row.lms.user_id:
            came = f"a {row.lms.lms} download" if row.lms else (row.source or "a folder")
            missing.append(f"{row.student} (no {kind.capitalize()} id: graded from {came})")
        else:
            r = row.result
            ids[row.lms.user_id] = _Grade(row.student, _name(row), r.points, r.max_points,
                                          feedback(r) if kind == "moodle" else "")
    return ids, missing


def feedback(result: GradeResult) -> str:
    """Moodle's feedback comment: the student's view, one paragraph of escaped HTML."""
    shown = for_students(result)
    parts = [f"shadergrade: {points(result.points)}/{points(result.max_points)} points"]
    parts += [reason_words(c) if c.status is Status.HIDDEN else f"{c.id}: {c.status.label}, "
              f"{points(c.points)}/{points(c.max_points)}" for c in shown.cases]
    return html.escape("; ".join(parts))


def _column(header: list[str], name: str, title_of: re.Pattern[str]) -> int | None:
    """The column of assignment `name`: its header exactly, or its title before the LMS's id."""
    if not name:
        return None
    found = [i for i, h in enumerate(header) if h.strip() == name
             or ((m := title_of.match(h.strip())) is not None and m.group(1).strip() == name)]
    if len(found) > 1:
        raise InputError(f"the sheet has {len(found)} columns for {name!r}: {', '.join(header[i] for i in found)}",
                         hint="give the one to fill with --lms-column, as its header reads")
    return found[0] if found else None


def _canvas_own(row: list[str]) -> bool:
    """Canvas's rows that are no student's: Points Possible, and the muted (manual posting) row."""
    first = row[0] if row else ""
    return "Points Possible" in first or all(re.fullmatch(r"\s*(Muted|Manual Posting.*)?\s*", c, re.I) for c in row)


def _fill(sheet: _Sheet, key: int, value: int, graded: dict[str, _Grade],
          key_of: re.Pattern[str], comments: int | None, kind: str) -> tuple[int, set[str], list[str]]:
    """Put each graded student's grade in their row (found by column `key`): how many, whose, and
    the rows nobody graded."""
    written, seen, idle = 0, set(), []
    width = max(value, comments if comments is not None else 0) + 1
    for row in sheet.rows[1:]:
        if kind == "canvas" and _canvas_own(row) or not any(cell.strip() for cell in row):
            continue
        row.extend([""] * (width - len(row)))
        m = key_of.fullmatch(row[key].strip())
        if m is None or m.group(1) not in graded:
            idle.append(row[key].strip() or row[0].strip())
            continue
        grade = graded[m.group(1)]
        row[value] = points(grade.points)
        if comments is not None:
            row[comments] = grade.feedback
        written += 1
        seen.add(m.group(1))
    return written, seen, idle


@dataclass
class _Layout:
    """Where an exported sheet has what its LMS's import reads."""

    table: _Sheet
    key: int  # the column that says who a row is
    key_of: re.Pattern[str]  # that column's value: the id in its group 1
    grade: int | None  # the assignment's column; None: a new one
    comments: int | None  # Moodle's feedback comments


def read_sheet(kind: str, sheet: Path, column: str) -> _Layout:
    """An exported sheet, checked against what `kind`'s import needs (batch checks it before grading)."""
    if kind not in KINDS:
        raise InputError(f"--lms {kind}: give one of {', '.join(KINDS)}")
    table = _read_sheet(sheet)
    header = table.rows[0]
    if kind == "canvas":
        if not (len(header) > 3 and "Student" in header[0] and "ID" in header[1]
                and any("Section" in h for h in header[2:6])):
            raise InputError(f"{sheet}: not a Canvas gradebook export (its header starts {', '.join(header[:5])})",
                             hint="export it from the course's Gradebook: Export > Export Entire Gradebook")
        return _Layout(table, 1, re.compile(r"(\d+)"), _column(header, column, re.compile(r"^(.*)\s\((\d+)\)$")),
                       None)
    if kind == "moodle":
        need = ("Identifier", "Grade", "Last modified (grade)")
        absent = [n for n in need if n not in header]
        if absent:
            raise InputError(f"{sheet}: Moodle's import needs the columns {', '.join(need)}; it has no "
                             f"{', '.join(absent)}", hint="download the assignment's grading worksheet: View all "
                                                         "submissions > Grading action > Download grading worksheet")
        return _Layout(table, header.index("Identifier"), re.compile(re.escape(PARTICIPANT) + r"(\d+)"),
                       header.index("Grade"),
                       header.index("Feedback comments") if "Feedback comments" in header else None)
    if "Username" not in header:
        raise InputError(f"{sheet}: Blackboard's Grade Center finds students by a Username column; this file has "
                         "none", hint="download the Grade Center: Work Offline > Download, Full Grade Center")
    return _Layout(table, header.index("Username"), re.compile(r"(.+)"),
                   _column(header, column, re.compile(r"^(.*?)\s*(?:\[[^\]]*\])?\s*\|\s*(\d+)$")), None)


def export(rows: Iterable[BatchRow], kind: str, out: Path, *, column: str, sheet: Path | None = None) -> Export:
    """Write `kind`'s import file into `out` (FILES[kind]): from the exported `sheet` where given."""
    if kind not in KINDS:
        raise InputError(f"--lms {kind}: give one of {', '.join(KINDS)}")
    graded, missing = _graded(rows, kind)
    maximum = next((points(g.max_points) for g in graded.values()), "")
    path = out / FILES[kind]
    if sheet is None:
        return _fresh(kind, path, graded, missing, column, maximum)
    layout = read_sheet(kind, sheet, column)
    table, at = layout.table, layout.grade
    if at is None:  # a new column: Canvas makes a new assignment of it, Blackboard a new (text) column
        at = len(table.rows[0])
        for r in table.rows:
            r.extend([""] * (at + 1 - len(r)))
        table.rows[0][at] = column
        for r in table.rows[1:]:
            if kind == "canvas" and r and "Points Possible" in r[0]:
                r[at] = maximum
    written, seen, idle = _fill(table, layout.key, at, graded, layout.key_of, layout.comments, kind)
    unmatched = missing + [f"{g.student} ({kind.capitalize()} id {who} is not in {sheet.name})"
                           for who, g in sorted(graded.items()) if who not in seen]
    _write_sheet(table, path, quote_all=kind == "blackboard" and table.delimiter == ",")
    return Export(path, written, tuple(unmatched), tuple(idle))


def _name(row: BatchRow) -> str:
    """The name the LMS wrote, as a cell no spreadsheet runs as a formula (the report's rule)."""
    return str(cell(row.lms.name if row.lms else ""))


def _fresh(kind: str, path: Path, graded: dict[str, _Grade], missing: list[str],
           column: str, maximum: str) -> Export:
    """The import file from what the downloads said of each student, where no exported sheet is given."""
    ordered = sorted(graded.items(), key=lambda kv: kv[1].student)
    if kind == "canvas":
        rows = [[*_CANVAS_STUDENT, column], ["Points Possible", "", "", "", "", maximum]]
        rows += [[g.name, uid, "", "", "", points(g.points)] for uid, g in ordered]
    elif kind == "moodle":
        # the time this file was written: Moodle skips a grade it holds from later than this (its stale check)
        now = datetime.now(timezone.utc).replace(microsecond=0).isoformat()
        rows = [["Identifier", "Full name", "Grade", "Maximum Grade", "Last modified (grade)", "Feedback comments"]]
        rows += [[f"{PARTICIPANT}{uid}", g.name, points(g.points), maximum, now, g.feedback] for uid, g in ordered]
    else:
        rows = [["Username", column]] + [[uid, points(g.points)] for uid, g in ordered]
    _write_sheet(_Sheet(rows, ",", "utf-8"), path, quote_all=kind == "blackboard")
    return Export(path, len(ordered), tuple(missing), ())
