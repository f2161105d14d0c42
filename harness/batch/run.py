"""`shadergrade batch`: grade a class in parallel, one JSON line per student as each finishes.

Each worker process owns one render server (its own GL context) and a reference cache that
lives for the whole batch, so a scene's reference and mistake renders are made once per worker
(and once per machine, through the disk cache). The parent only writes: a line is appended,
flushed when a student is done, so a batch killed half-way loses nothing, and
`--resume` grades only the students that have no line yet.
"""

from __future__ import annotations

import concurrent.futures as cf
import hashlib
import json
import multiprocessing as mp
import os
import sys
import threading
import time
from dataclasses import dataclass, replace
from pathlib import Path
from typing import TYPE_CHECKING, Any

from ..children import as_helper
from ..errors import MACHINE_ERRNOS, MachineError
from ..gl.server import process_context
from ..report.json_report import batch_row_from_dict, batch_row_to_dict
from ..results import BatchRow
from ..safefile import shown
from .intake import Entry, discover, named_assignment
from .lines import read_jsonl
from .lock import lock
from .progress import Progress

if TYPE_CHECKING:
    from ..assignment import Assignment

_worker: Any = None  # this process's grading Worker, made on first use
_assignments: dict[str, Any] = {}  # loaded once per worker process


def shard_of(student: str, n: int) -> int:
    """Deterministic 1..n: the same student lands in the same shard on every machine."""
    return int(hashlib.sha256(student.encode()).hexdigest(), 16) % n + 1


def graded(rows: list[BatchRow]) -> set[str]:
    """The students with a result: those with none (a fault of ours) are graded again by --resume."""
    return {row.student for row in rows if row.result is not None}


def _same_assignment(rows: list[BatchRow], assignment: Assignment, jsonl: Path) -> None:
    """--resume adds to lines graded against this very assignment only: a class graded half against
    one assignment and half against another (or an edited copy of it) would be one report of two."""
    from ..errors import InputError

    for row in rows:
        r = row.result
        if r is None:
            continue
        other = r.assignment != assignment.id or (r.assignment_sha256 and assignment.digest
                                                  and r.assignment_sha256 != assignment.digest)
        if other:
            what = f"`{r.assignment}`" + (" with other files" if r.assignment == assignment.id else "")
            raise InputError(f"--resume: {jsonl} holds results graded against {what} (student {row.student}), "
                             f"not against this `{assignment.id}`",
                             hint="resume with the assignment those were graded against, or grade into another "
                                  "--out folder (or without --resume, which starts the folder afresh)")


def kept(rows: list[BatchRow], entries: list[Entry]) -> set[str]:
    """The students --resume keeps: their last line is a result, of the same source as now (an id
    is derived from its source, but a line written by an older shadergrade, or one whose source
    changed, is graded again rather than handed to whoever has that id now)."""
    last = {row.student: row for row in rows}
    now = {e.student: e.source for e in entries}
    # a line without a source (an older shadergrade's) is kept for the id alone, as it was then
    return {s for s, row in last.items() if row.result is not None and s in now and row.source in ("", now[s])}


class NotSaved(Exception):
    """A student's pictures could not be written: a fault of the output folder, not a grade."""

    def __init__(self, filename: str, strerror: str) -> None:
        super().__init__(filename, strerror)
        self.filename, self.strerror = filename, strerror


def _grade_one(entry: Entry, assignment_ref: str, out: str, images: bool, software: bool) -> dict[str, Any]:
    global _worker
    from ..assignment import load_assignment
    from ..glsl import SourceProblem
    from ..grading.worker import Worker
    from ..report.artifacts import write_artifacts
    from ..submission import Submission, load_submission
    from ..version import tool_version

    if _worker is None:
        _worker = Worker(software=software).start()
    if assignment_ref not in _assignments:
        _assignments[assignment_ref] = load_assignment(assignment_ref)
    assignment = _assignments[assignment_ref]
    if entry.folder is None:
        sub = Submission(folder=entry.student, vertex=None, fragment=None,
                         problems=(SourceProblem(entry.student, None, entry.problem, "input"),))
    else:
        try:
            sub = load_submission(entry.folder, assignment.spec.files)
        except Exception as exc:  # an unreadable folder is this student's result, not the batch's end
            sub = Submission(folder=entry.student, vertex=None, fragment=None,
                             problems=(SourceProblem(entry.student, None, str(exc), "input"),))
    if entry.note:
        sub = replace(sub, notes=(*sub.notes, entry.note))
    try:  # staged in the report's .work/ (a zip, an LMS's flat files): named in the report folder, so
        # that a shard's line and a whole batch's are the same wherever --out is
        sub = replace(sub, folder=str(Path(sub.folder).relative_to(out)))
    except ValueError:
        pass
    result, pictures = _worker.grade(assignment, sub, images=images)
    if images and pictures:
        folder = Path(out) / "students" / entry.student
        try:
            result = write_artifacts(result, pictures, folder, prefix=f"students/{entry.student}/")
        except OSError as exc:  # a full disk is no grade: the batch stops, --resume grades this student again
            raise NotSaved(str(exc.filename or folder), exc.strerror or str(exc)) from None
    return batch_row_to_dict(BatchRow(entry.student, result, lms=entry.lms, source=entry.source),
                             tool_version=tool_version())


def _end_last_line(jsonl: Path) -> None:
    """A line cut off by a crash or a full disk ends here, so the next line appended is whole."""
    if jsonl.exists() and jsonl.stat().st_size:
        with jsonl.open("rb+") as fh:
            fh.seek(-1, os.SEEK_END)
            if fh.read(1) != b"\n":
                fh.write(b"\n")


def _collect(futures: dict[cf.Future[dict[str, Any]], Entry], sink: Any, bar: Progress,
             same: dict[str, list[tuple[Entry, str]]]) -> tuple[int, int]:
    """Write each student's line as it finishes, and the lines of the students whose submission is
    byte-identical to theirs (`same`); the number of students not graded (a dead worker, a fault
    of ours or of the machine), whom --resume grades again, and of those the machine's faults."""
    broken = machine = 0
    for future in cf.as_completed(futures):
        entry = futures.pop(future)  # its result is written below, then freed: memory flat in the class size
        copies = same.get(entry.student, [])
        for e in (entry, *(c for c, _ in copies)):
            bar.advance(e.student)
        try:
            row = future.result()
        except cf.process.BrokenProcessPool:
            broken += 1 + len(copies)  # no line: --resume grades these students again
            continue
        except NotSaved as exc:
            raise OSError(28, exc.strerror, exc.filename) from None  # as a full disk: stop, --resume
        except Exception as exc:  # a fault of ours (or the machine's) for one student: say so, go on, --resume retries
            broken += 1 + len(copies)
            machine += isinstance(exc, MachineError)
            row = batch_row_to_dict(BatchRow(entry.student, None, f"{type(exc).__name__}: {exc}", lms=entry.lms,
                                             source=entry.source))
        lines = [row, *(_copy(row, entry.student, e, folder) for e, folder in copies)]
        data = memoryview("".join(json.dumps(r) + "\n" for r in lines).encode())
        while data:  # unbuffered: in the OS's hands now, and nothing left over to fail again at close
            data = data[sink.write(data):]
    return broken, machine


def _copy(row: dict[str, Any], graded_as: str, entry: Entry, folder: str) -> dict[str, Any]:
    """The line of a student whose submission is byte-identical to `graded_as`'s: that result, with
    this student's folder as its submission, marked as reused."""
    from ..version import tool_version

    other = batch_row_from_dict(row)
    result = replace(other.result, submission=folder) if other.result is not None else None
    return batch_row_to_dict(BatchRow(entry.student, result, other.error, lms=entry.lms, same_as=graded_as,
                                      source=entry.source), tool_version=tool_version())


def _named_other(entry: Entry, assignment: Assignment) -> str:
    """What to warn of when the student's repository names another assignment than the one the
    batch grades (in its shadergrade.yaml): the batch's own stands. '' when it names none or this one."""
    named = named_assignment(entry.folder) if entry.folder is not None else None
    if named is None or named == assignment.id:
        return ""
    return (f"its shadergrade.yaml names the assignment `{shown(named)}`; graded against `{assignment.id}`, "
            "the batch's")


def identical(entries: list[Entry], assignment: Assignment) -> dict[str, list[tuple[Entry, str]]]:
    """Byte-identical submissions, read as grading reads them (the files the assignment's names
    pick, decoded, with every note that goes into the result): the first student of each group
    -> the others, with the folder their result names. Each group is graded once."""
    from ..submission import load_submission

    first: dict[str, str] = {}
    out: dict[str, list[tuple[Entry, str]]] = {}
    for e in entries:
        if e.folder is None:
            continue
        try:
            sub = load_submission(e.folder, assignment.spec.files)
        except Exception:  # unreadable: graded on its own, which says why
            continue
        key = hashlib.sha256(repr((sub.vertex, sub.fragment, sub.problems, sub.notes, e.note)).encode()).hexdigest()
        if key in first:
            out.setdefault(first[key], []).append((e, sub.folder))
        else:
            first[key] = e.student
    return out


class _Aside:
    """The parent's own share of a batch, done in a thread while the workers grade (its main
    thread only waits for them then), rather than after the last student, with one core idle:
    fingerprinting the class for the similarity flags, and compiling the report's template."""

    def __init__(self, entries: list[tuple[str, Path | None]], assignment: Assignment) -> None:
        self._prints: tuple[dict[str, str], list[str], str] | None = None
        self._error: BaseException | None = None
        self._thread = threading.Thread(target=self._work, args=(entries, assignment), name="shadergrade-aside",
                                        daemon=True)  # an interrupted batch never waits for it
        self._thread.start()

    def _work(self, entries: list[tuple[str, Path | None]], assignment: Assignment) -> None:
        from . import report
        from .similarity import class_prints

        try:
            self._prints = class_prints(entries, assignment)
        except BaseException as exc:  # raised where the result is asked for
            self._error = exc
            return
        try:
            report.template()
        except Exception:  # a broken template fails the report itself, where it says so
            pass

    def result(self) -> tuple[dict[str, str], list[str], str]:
        self._thread.join()
        if self._error is not None:
            raise self._error
        assert self._prints is not None
        return self._prints


@dataclass(frozen=True)
class BatchRun:
    jsonl: Path
    graded: int
    skipped: int
    elapsed_s: float
    not_graded: int = 0  # students --resume must grade again
    machine_faults: int = 0  # of those, the ones the machine failed (a full disk, a killed render process)


def run_batch(*, submissions: Path, assignment: str, out: Path, jobs: int | None = None, resume: bool = False,
              shard: tuple[int, int] | None = None, images: bool = True, software: bool = False,
              progress: bool = True) -> BatchRun:
    from ..assignment import load_assignment, resolve
    from ..errors import SubmissionError

    if not submissions.is_dir():
        raise SubmissionError(f"{submissions}: not a folder of submissions")
    spec = load_assignment(assignment)  # invalid YAML stops here, before any student
    assignment_ref = str(resolve(assignment))
    out.mkdir(parents=True, exist_ok=True)
    with lock(out):
        return _run(submissions, assignment_ref, out, jobs, resume, shard, images, software, progress, spec)


def _run(submissions: Path, assignment_ref: str, out: Path, jobs: int | None, resume: bool,
         shard: tuple[int, int] | None, images: bool, software: bool, progress: bool,
         assignment: Assignment) -> BatchRun:
    from ..errors import OutputError

    entries, skipped = discover(submissions, out / ".work")
    named = {e.student: _named_other(e, assignment) for e in entries}
    if progress:  # what the instructor may not expect
        for e in entries:
            if named[e.student]:
                sys.stderr.write(f"warning: {e.student}: {named[e.student]}\n")
            if e.note:
                sys.stderr.write(f"note: {e.note}\n")
        if skipped:
            sys.stderr.write(f"not graded (not a folder, a zip or an LMS file name): {', '.join(skipped)}\n")
    entries = [replace(e, note="; ".join(filter(None, (e.note, named[e.student])))) for e in entries]
    if shard:
        k, n = shard
        entries = [e for e in entries if shard_of(e.student, n) == k]
    jsonl = out / "results.jsonl"
    stored = read_jsonl(jsonl) if resume else []
    _same_assignment(stored, assignment, jsonl)
    done = kept(stored, entries)
    if not resume and jsonl.exists():
        jsonl.unlink()
    todo = [e for e in entries if e.student not in done]
    jobs = max(1, min(jobs or os.cpu_count() or 1, len(todo) or 1))
    if jobs > 1:
        # each worker's llvmpipe would start a thread per core: with a worker per core they only
        # fight over the cores, so every render server rasterises on one thread
        os.environ.setdefault("LP_NUM_THREADS", "1")
    t0 = time.monotonic()
    same = identical(todo, assignment)  # byte-identical submissions: graded once
    copies = {e.student for group in same.values() for e, _ in group}

    def cannot_write(exc: OSError) -> OutputError | MachineError:
        # a full disk is the machine's (exit 3); a folder one cannot write to, the user's (exit 2)
        kind = MachineError if exc.errno in MACHINE_ERRNOS else OutputError
        return kind(f"cannot write {exc.filename or jsonl}: {exc.strerror}",
                    hint="free some space (or fix the folder's permissions) and run the same command "
                         "with --resume: the students already in it are kept")

    try:
        _end_last_line(jsonl)
    except OSError as exc:
        raise cannot_write(exc) from None
    with jsonl.open("ab", buffering=0) as sink, cf.ProcessPoolExecutor(
            max_workers=jobs, mp_context=process_context(), initializer=as_helper) as pool:
        # with fork, the first submit starts every worker: before the progress bar's thread runs,
        # so no worker inherits a lock that thread held
        futures = {pool.submit(_grade_one, e, assignment_ref, str(out), images, software): e for e in todo
                   if e.student not in copies}
        aside = _Aside([(e.student, e.folder) for e in entries], assignment)  # every worker is forked by now
        bar = Progress(len(todo), enabled=progress)
        try:
            with bar:
                broken, machine = _collect(futures, sink, bar, same)
        except BaseException as exc:  # Ctrl-C, a full disk: stop now rather than grade students nobody saves
            # the pool's workers (their render servers die with them); the pool then fails the
            # students not done yet, which have no line and are graded again by --resume
            for worker in mp.active_children():
                worker.kill()
            if isinstance(exc, KeyboardInterrupt):
                saved = len(graded(read_jsonl(jsonl, warn=False)))
                sys.stderr.write(f"\ninterrupted: {saved} of {len(entries)} students are graded and saved in "
                                 f"{jsonl}. Run the same command with --resume to grade the rest.\n")
            if isinstance(exc, OSError):
                raise cannot_write(exc) from None
            raise
        os.fsync(sink.fileno())
    from .similarity import write

    students, reference, template = aside.result()  # the whole class (this shard)
    write(out / "similarity.json", students, reference=reference, template=template)
    if broken:
        sys.stderr.write(f"{broken} students were not graded (a worker process died, or a fault of shadergrade's "
                         "own, in results.jsonl). Run the same command with --resume to grade them.\n")
    return BatchRun(jsonl, len(todo) - broken, len(done), time.monotonic() - t0, broken, machine)
