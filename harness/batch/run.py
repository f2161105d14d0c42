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
import time
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

from harness.batch.intake import Entry, discover
from harness.batch.progress import Progress
from harness.children import as_helper

SCHEMA = "shadergrade.batch/1"
_worker: Any = None  # this process's grading Worker, made on first use
_assignments: dict[str, Any] = {}  # loaded once per worker process


def shard_of(student: str, n: int) -> int:
    """Deterministic 1..n: the same student lands in the same shard on every machine."""
    return int(hashlib.sha256(student.encode()).hexdigest(), 16) % n + 1


def read_jsonl(path: Path) -> list[dict[str, Any]]:
    """Every complete line; a line cut off by a crash is ignored (it will be graded again)."""
    rows = []
    if not path.exists():
        return rows
    for line in path.read_text(encoding="utf-8", errors="replace").splitlines():
        try:
            row = json.loads(line)
        except json.JSONDecodeError:
            continue
        if isinstance(row, dict) and row.get("schema") == SCHEMA:
            rows.append(row)
    return rows


def _grade_one(entry: Entry, assignment_ref: str, out: str, images: bool, software: bool) -> dict[str, Any]:
    global _worker
    from harness.assignment import load_assignment
    from harness.glsl import SourceProblem
    from harness.report import json_report
    from harness.report.artifacts import write_artifacts
    from harness.submission import Submission, load_submission
    from harness.worker import Worker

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
    result, pictures = _worker.grade(assignment, sub, images=images)
    if images and pictures:
        folder = Path(out) / "students" / entry.student
        result = write_artifacts(result, pictures, folder, prefix=f"students/{entry.student}/")
    return {"schema": SCHEMA, "student": entry.student, "result": json_report.as_dict(result)}


def _end_last_line(jsonl: Path) -> None:
    """A line cut off by a crash or a full disk ends here, so the next line appended is whole."""
    if jsonl.exists() and jsonl.stat().st_size:
        with jsonl.open("rb+") as fh:
            fh.seek(-1, os.SEEK_END)
            if fh.read(1) != b"\n":
                fh.write(b"\n")


def _collect(futures: dict[cf.Future[dict[str, Any]], Entry], sink: Any, bar: Progress) -> int:
    """Write each student's line as it finishes; the number of students lost with a dead worker."""
    broken = 0
    for future in cf.as_completed(futures):
        entry = futures[future]
        bar.advance(entry.student)
        try:
            row = future.result()
        except cf.process.BrokenProcessPool:
            broken += 1  # no line: --resume grades these students again
            continue
        except Exception as exc:  # a fault of ours for one student: record it, keep going
            row = {"schema": SCHEMA, "student": entry.student, "error": f"{type(exc).__name__}: {exc}"}
        data = memoryview((json.dumps(row) + "\n").encode())
        while data:  # unbuffered: in the OS's hands now, and nothing left over to fail again at close
            data = data[sink.write(data):]
    return broken


@dataclass(frozen=True)
class BatchRun:
    jsonl: Path
    graded: int
    skipped: int
    elapsed_s: float


def run_batch(*, submissions: Path, assignment: str, out: Path, jobs: int | None = None, resume: bool = False,
              shard: tuple[int, int] | None = None, images: bool = True, software: bool = False,
              progress: bool = True) -> BatchRun:
    from harness.assignment import load_assignment, resolve
    from harness.errors import OutputError, SubmissionError

    if not submissions.is_dir():
        raise SubmissionError(f"{submissions}: not a folder of submissions")
    load_assignment(assignment)  # invalid YAML stops here, before any student
    assignment_ref = str(resolve(assignment))
    out.mkdir(parents=True, exist_ok=True)
    entries, skipped = discover(submissions, out / ".work")
    if progress:  # what the instructor may not expect
        for e in entries:
            if e.note:
                sys.stderr.write(f"note: {e.note}\n")
        if skipped:
            sys.stderr.write(f"not graded (not a folder, a zip or an LMS file name): {', '.join(skipped)}\n")
    if shard:
        k, n = shard
        entries = [e for e in entries if shard_of(e.student, n) == k]
    jsonl = out / "results.jsonl"
    done = {row["student"] for row in read_jsonl(jsonl)} if resume else set()
    if not resume and jsonl.exists():
        jsonl.unlink()
    todo = [e for e in entries if e.student not in done]
    jobs = max(1, min(jobs or os.cpu_count() or 1, len(todo) or 1))
    if jobs > 1:
        # each worker's llvmpipe would start a thread per core: with a worker per core they only
        # fight over the cores, so every render server rasterises on one thread
        os.environ.setdefault("LP_NUM_THREADS", "1")
    t0 = time.monotonic()
    def cannot_write(exc: OSError) -> OutputError:
        return OutputError(f"cannot write {jsonl}: {exc.strerror}",
                           hint="free some space (or fix the folder's permissions) and run the same command "
                                "with --resume: the students already in it are kept")

    try:
        _end_last_line(jsonl)
    except OSError as exc:
        raise cannot_write(exc) from None
    with jsonl.open("ab", buffering=0) as sink, cf.ProcessPoolExecutor(
            max_workers=jobs, mp_context=mp.get_context("fork"), initializer=as_helper) as pool:
        # with fork, the first submit starts every worker: before the progress bar's thread runs,
        # so no worker inherits a lock that thread held
        futures = {pool.submit(_grade_one, e, assignment_ref, str(out), images, software): e for e in todo}
        bar = Progress(len(todo), enabled=progress)
        try:
            with bar:
                broken = _collect(futures, sink, bar)
        except BaseException as exc:  # Ctrl-C, a full disk: stop now rather than grade students nobody saves
            # the pool's workers (their render servers die with them); the pool then fails the
            # students not done yet, which have no line and are graded again by --resume
            for worker in mp.active_children():
                worker.kill()
            if isinstance(exc, KeyboardInterrupt):
                saved = len(read_jsonl(jsonl))
                sys.stderr.write(f"\ninterrupted: {saved} of {len(entries)} students are graded and saved in "
                                 f"{jsonl}. Run the same command with --resume to grade the rest.\n")
            if isinstance(exc, OSError):
                raise cannot_write(exc) from None
            raise
        os.fsync(sink.fileno())
    if broken:
        sys.stderr.write(f"{broken} students were not graded: a worker process died. Run the same command "
                         "with --resume to grade them.\n")
    return BatchRun(jsonl, len(todo) - broken, len(done), time.monotonic() - t0)
