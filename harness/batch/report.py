"""The class report, built from results.jsonl alone: grades.csv and index.html.

Both are made from the result model (results.BatchRow, read back by read_jsonl), never from raw
JSON. HTML is rendered by Jinja2 with autoescaping on, so everything a student wrote (file
names, compile logs, comments that end up in messages) reaches the page as text, never as markup.

A class's rows are not all held at once (`ClassRows`): what the totals, grades.csv and the page's
table read of a row is kept as its `Summary`, a few kilobytes; the whole rows, for the page's
sections and the hand-back pages, are read again from results.jsonl one at a time. Without
likeness flags, a report of 500 students peaks at 38.9 MB, one of 50 at 36.8 MB.
"""

from __future__ import annotations

import csv
import functools
import os
from collections import Counter
from collections.abc import Callable, Iterable, Iterator, Sequence
from dataclasses import dataclass
from pathlib import Path
from sys import intern
from typing import Any

from ..errors import InputError
from ..report import points as points_text
from ..report.words import detail_words, reason_words, story_words
from ..results import BatchRow, LmsId, Status
from .lines import At, read_at, scan_jsonl


@dataclass(frozen=True)
class CaseSummary:
    id: str
    status: Status
    points: float
    error_kind: str | None
    pictures: tuple[str, ...]  # every picture's path


@dataclass(frozen=True)
class GradeSummary:
    """What the totals, grades.csv and the page's table read of a result: its fields' names as the
    result's (`GradeResult`) where it has them."""

    assignment: str
    score: float
    points: float
    max_points: float
    passed: bool
    status: Status
    cases: tuple[CaseSummary, ...]
    errors: tuple[str, ...]  # each error's kind (compile, link, contract, input)
    findings: tuple[tuple[str, str], ...]  # (mistake, title)
    inferred: tuple[tuple[str, str], ...]  # (name, role) of the names bound by the render


@dataclass(frozen=True)
class Summary:
    """A row as the report keeps it while it goes through the class."""

    student: str
    source: str
    lms: LmsId | None
    result: GradeSummary | None


def summary(row: BatchRow) -> Summary:
    """The row's summary. The text every student's row repeats (scene ids, the assignment, error
    kinds, findings, names) is interned, held once for the class: each line read makes its own
    copies of it."""
    r = row.result
    if r is None:
        return Summary(row.student, row.source, row.lms, None)
    cases = tuple(CaseSummary(intern(c.id), c.status, c.points, None if c.error_kind is None else intern(c.error_kind),
                              c.artifacts.paths() if c.artifacts else ()) for c in r.cases)
    return Summary(row.student, row.source, row.lms, GradeSummary(
        intern(r.assignment), r.score, r.points, r.max_points, r.passed, r.status, cases,
        tuple(intern(e.kind) for e in r.errors), tuple((intern(f.mistake), intern(f.title)) for f in r.findings),
        tuple((intern(b.name), intern(b.role)) for b in r.bindings if b.inferred)))


@dataclass(frozen=True)
class ClassRows:
    """A class's rows, one a student, by student: their summaries held, the whole rows read (again)
    each time the rows are gone through."""

    summaries: tuple[Summary, ...]
    again: Callable[[], Iterator[BatchRow]]

    def __iter__(self) -> Iterator[BatchRow]:
        return self.again()

    def __len__(self) -> int:
        return len(self.summaries)

    @classmethod
    def held(cls, rows: Iterable[BatchRow]) -> ClassRows:
        """Rows already in memory (a test's, a caller's), as a class's."""
        kept = sorted(rows, key=lambda r: r.student)
        return cls(tuple(summary(r) for r in kept), lambda: iter(kept))


def read_rows(jsonl: Path) -> ClassRows:
    """Each student's latest line of a results.jsonl, by student. A source graded later under
    another id (its id changed: a folder that clashes with it arrived) is that id's alone: the
    line of its old id goes."""
    stamp = _stamp(jsonl)  # before the first read: a line added while it is read is a change too
    latest: dict[str, tuple[At, Summary]] = {}
    owner: dict[str, str] = {}  # source -> the id its latest line has
    for at, row in scan_jsonl(jsonl):
        latest[row.student] = (at, summary(row))  # a student graded twice: the last line wins
        if row.source:
            before = owner.get(row.source)
            if before is not None and before != row.student and before in latest \
                    and latest[before][1].source == row.source:
                del latest[before]
            owner[row.source] = row.student
    order = sorted(latest)
    where = [latest[k][0] for k in order]

    def again() -> Iterator[BatchRow]:
        if not where:  # no rows (or no file): nothing to read again
            return
        with jsonl.open("rb") as fh:
            if _stamp(jsonl) != stamp:
                raise _changed(jsonl)
            for at in where:
                row = read_at(fh, at)
                if row is None:
                    raise _changed(jsonl)
                yield row

    return ClassRows(tuple(latest[k][1] for k in order), again)


def _stamp(path: Path) -> tuple[int, int] | None:
    try:
        st = os.stat(path)
    except FileNotFoundError:
        return None
    return st.st_size, st.st_mtime_ns


def _changed(jsonl: Path) -> InputError:
    return InputError(f"{jsonl} changed while the report was made from it",
                      hint="run `shadergrade report` on it again once nothing writes to it")


_ERROR_GROUPS = (("compile", "with compile or link errors"), ("contract", "with contract errors (names, types)"),
                 ("input", "with missing or unreadable files"), ("fault", "whose shaders hung or crashed"))


def _error_kinds(results: list[GradeSummary]) -> list[tuple[int, str]]:
    """The students whose submission could not be graded on some scene, by why: each once, by its
    first cause (a compile error before a timeout)."""
    counts: Counter[str] = Counter()
    for r in results:
        kinds = [*r.errors, *(c.error_kind for c in r.cases if c.error_kind)]
        group = next((g for g, _ in _ERROR_GROUPS for k in kinds
                      if k == g or (g == "compile" and k == "link") or (g == "fault" and k in ("timeout", "crash",
                                                                                               "memory"))), None)
        if group is not None:
            counts[group] += 1
    return [(counts[g], words) for g, words in _ERROR_GROUPS if counts[g]]


def cell(value: Any) -> Any:
    """A spreadsheet never runs a cell as a formula: text starting with = + - @ (or a tab or a
    carriage return) gets the usual neutralising apostrophe (OWASP, "CSV Injection")."""
    return "'" + value if isinstance(value, str) and value[:1] in ("=", "+", "-", "@", "\t", "\r") else value


# who the student is in the LMS the submissions were downloaded from, to take the grades back
# (empty for a folder that came from none)
LMS_COLUMNS = ("lms", "lms_user_id", "lms_submission_id", "late", "lms_name")


def _lms_cells(row: Summary) -> list[Any]:
    who = row.lms
    if who is None:
        return ["", "", "", "", ""]
    return [who.lms, cell(who.user_id), cell(who.submission_id), who.late, cell(who.name)]


def write_csv(rows: Iterable[Summary], path: Path) -> None:
    case_ids: list[str] = []
    for row in rows:
        for case in row.result.cases if row.result else ():
            if case.id not in case_ids:
                case_ids.append(case.id)
    with path.open("w", newline="", encoding="utf-8") as fh:
        w = csv.writer(fh)
        w.writerow([cell(x) for x in ("student", "source", *LMS_COLUMNS, "points", "max_points", "percent", "passed",
                                       "status", *case_ids)])
        for row in rows:
            r = row.result
            who = [cell(row.source), *_lms_cells(row)]
            if r is None:  # a fault of ours: no grade at all, --resume grades the student again
                w.writerow([cell(row.student), *who, "", "", "", "", "not graded"] + [""] * len(case_ids))
                continue
            points = {c.id: c.points for c in r.cases}
            w.writerow([cell(row.student), *who, points_text(r.points), points_text(r.max_points),
                        round(100 * round(r.score, 6), 2), r.passed,
                        cell(r.status.label), *[points.get(c, "") for c in case_ids]])


def overview(rows: Sequence[Summary]) -> dict[str, Any]:
    results = [r.result for r in rows if r.result is not None]
    bins = [0] * 10
    for r in results:
        bins[min(int(round(r.score, 6) * 10), 9)] += 1
    case_ids = list(dict.fromkeys(c.id for r in results for c in r.cases))
    pass_rate = {cid: sum(1 for r in results for c in r.cases if c.id == cid and c.status is Status.PASS)
                 / max(1, len(results)) for cid in case_ids}
    who: dict[str, list[str]] = {}
    titles: dict[str, str] = {}
    for row in rows:
        for mistake, title in row.result.findings if row.result else ():
            who.setdefault(mistake, []).append(row.student)
            titles[mistake] = title
    mistakes = sorted(who.items(), key=lambda kv: -len(kv[1]))
    bound: dict[tuple[str, str], list[str]] = {}  # (name, role) -> the students whose render showed it
    for row in rows:
        for name, role in row.result.inferred if row.result else ():
            bound.setdefault((name, role), []).append(row.student)
    return {
        "students": len(rows), "passed": sum(1 for r in results if r.passed),
        "histogram": bins, "histogram_max": max(bins) or 1,
        "pass_rate": pass_rate,
        "mistakes": [{"id": k, "title": titles[k], "students": v} for k, v in mistakes],
        # names nothing set, bound by the renders: candidates for the assignment's `aliases:`
        "inferred": [{"name": n, "role": r, "students": v}
                     for (n, r), v in sorted(bound.items(), key=lambda kv: (-len(kv[1]), kv[0]))],
        "compile_errors": sum(1 for r in results if any(k in ("compile", "link") for k in r.errors)),
        "error_kinds": _error_kinds(results),
        "errors": sum(1 for row in rows if row.result is None),
        "statuses": Counter(r.status.label for r in results),
    }


@functools.cache
def template() -> Any:
    """The page's Jinja2 template, compiled once a process (importing Jinja2 and compiling it cost
    about 0.1 s: a batch has it made while its students are graded)."""
    from jinja2 import Environment, PackageLoader, select_autoescape

    from ..report import points

    package = __name__.rpartition(".")[0]  # shadergrade.batch (harness.batch by its old name)
    env = Environment(loader=PackageLoader(package, "templates"), autoescape=select_autoescape(["html"]))
    env.filters["points"] = points
    env.filters["reason"] = reason_words
    env.filters["messages"] = detail_words
    env.filters["story"] = story_words
    return env.get_template("report.html")


def write_html(rows: ClassRows, path: Path, flags: Sequence[Any] | None = None) -> None:
    """The page: the totals and the table from the rows' summaries, a section a student from the
    whole rows, read one at a time as the page is written."""
    summaries = rows.summaries
    assignment = next((r.result.assignment for r in summaries if r.result is not None), "")
    from ..grading.compare import HEAT_HIGH, HEAT_LOW
    from ..report.artifacts import legend

    # streamed to the file as it is made: the page of a class of 500 is 13 MB of text, and as one
    # string (with the pieces it is joined from) it was most of a report's memory, growing with the class
    stream = template().stream(summaries=summaries, rows=rows, o=overview(summaries), assignment=assignment,
                               flags=flags or [], key=legend(), ramp=(HEAT_LOW, HEAT_HIGH))
    stream.enable_buffering(256)
    with path.open("w", encoding="utf-8") as fh:
        stream.dump(fh)


def bring_pictures(rows: Iterable[Summary], source: Path, out: Path) -> int:
    """Copy the pictures the rows name from the folder of their results.jsonl (their paths are
    relative to it, inside students/: rows.py checks) into `out`, so a report rebuilt elsewhere
    shows them. Regular files only; one already there is kept. Returns how many were copied."""
    import shutil

    if source.resolve() == out.resolve():
        return 0
    copied = 0
    for row in rows:
        for case in row.result.cases if row.result else ():
            for rel in case.pictures:
                src, dst = source / rel, out / rel
                if src.is_symlink() or not src.is_file() or dst.exists():
                    continue
                dst.parent.mkdir(parents=True, exist_ok=True)
                shutil.copyfile(src, dst)
                copied += 1
    return copied


def build(jsonl: Path, out: Path, rows: ClassRows | None = None) -> tuple[Path, Path]:
    """grades.csv and index.html in `out` from `jsonl` (`rows`: its rows, when the caller has read
    them already: a class's lines are read and checked once)."""
    from . import similarity

    rows = read_rows(jsonl) if rows is None else rows
    out.mkdir(parents=True, exist_ok=True)
    bring_pictures(rows.summaries, jsonl.parent, out)
    fingerprints, reference, template = similarity.read(jsonl.parent / "similarity.json")
    if fingerprints and jsonl.parent.resolve() != out.resolve():  # the report's own copy, for a later rebuild
        similarity.write(out / "similarity.json", fingerprints, reference=reference, template=template)
    present = {r.student for r in rows.summaries}
    flags = similarity.flags({s: fp for s, fp in fingerprints.items() if s in present}, reference=reference,
                             template=template)
    write_csv(rows.summaries, out / "grades.csv")
    write_html(rows, out / "index.html", flags)
    return out / "index.html", out / "grades.csv"
