"""Grade in a child process with a wall-clock timeout and a memory cap (design §6).

The child owns the GL context and streams events back as they happen; the parent assembles the
result. A shader that loops forever, or a driver that aborts, costs the cases not yet finished,
never the run. The child is forked, not spawned, so it costs no second Python start-up, and it is
started *before* the parent parses the assignment: creating the EGL context overlaps with YAML
validation. A worker serves many grades in a row (batch), keeping its reference-render cache.
"""

from __future__ import annotations

import multiprocessing as mp
import os
import resource
import sys
import time
import traceback
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

# Kept light on purpose: the worker is forked before the heavy modules load (see the docstring).
if TYPE_CHECKING:
    import numpy as np

    from harness.assignment import Assignment
    from harness.grade import CaseStarted, Event, Renderer
    from harness.results import GradeResult
    from harness.submission import Submission

DEFAULT_MEMORY_MB = 2048
Images = dict[str, dict[str, "np.ndarray"]]


@dataclass(frozen=True)
class Limits:
    case_timeout_s: float | None = None  # per case, from its start; None: the assignment's value
    total_timeout_s: float = 120.0  # the whole submission, so eight slow cases cannot take minutes
    memory_mb: int = DEFAULT_MEMORY_MB  # address-space cap of the worker process
    start_timeout_s: float = 60.0  # creating the GL context


def assemble(assignment: Assignment, submission: Submission, events: list[Event],
             elapsed_s: float) -> tuple[GradeResult, Images]:
    from harness.grade import CaseDone, Header, error_case
    from harness.results import GradeResult

    header = next((e for e in events if isinstance(e, Header)), None)
    done = {e.index: e for e in events if isinstance(e, CaseDone)}
    cases = []
    images: Images = {}
    for i, scene in enumerate(assignment.scenes):
        if i in done:
            cases.append(done[i].result)
            if done[i].images is not None:
                images[scene.id] = done[i].images
        else:
            cases.append(error_case(scene, "crash", "not graded: the grading process stopped early"))
    env = dict(header.environment) if header else {}
    if submission.notes:
        env["notes"] = "; ".join(submission.notes)
    result = GradeResult(
        assignment=assignment.id, submission=submission.folder, cases=tuple(cases),
        errors=header.errors if header else (), warnings=header.warnings if header else (),
        bindings=header.bindings if header else (), passing_score=assignment.spec.passing_score,
        environment=env, elapsed_s=elapsed_s,
    )
    return result, images


def grade_inline(assignment: Assignment, submission: Submission, *, software: bool = False,
                 images: bool = False, renderer: Renderer | None = None) -> tuple[GradeResult, Images]:
    """No isolation: for trusted input (the references grading themselves), tests and debugging."""
    from harness.grade import iter_grade

    t0 = time.perf_counter()
    events = list(iter_grade(assignment, submission, software=software, images=images, renderer=renderer))
    return assemble(assignment, submission, events, time.perf_counter() - t0)


def _serve(conn: Any, software: bool, memory_mb: int) -> None:
    """The child: make the GL context, then grade whatever the parent sends until told to stop."""
    from harness.render import GLContext

    GLContext._instance = None  # a context inherited through fork would be unusable
    try:
        limit = memory_mb * 1024 * 1024
        resource.setrlimit(resource.RLIMIT_AS, (limit, limit))
    except (ValueError, OSError):
        pass
    try:
        gl = GLContext.get(software=software)
        conn.send(("ready", gl.environment()))
        from harness.grade import Renderer, iter_grade  # while the parent is still parsing YAML

        renderer = Renderer(gl)
    except BaseException as exc:
        conn.send(("fault", "environment", str(exc)))
        return
    while True:
        try:
            job = conn.recv()
        except (EOFError, OSError):
            job = None
        if job is None:
            conn.close()
            os._exit(0)  # skip interpreter and driver teardown: nothing is left to flush
        kind, assignment, submission, images = job
        try:
            if kind == "paths":  # load here, so the parent need not wait for pydantic and YAML
                from harness.assignment import load_assignment
                from harness.errors import HarnessError
                from harness.submission import load_submission

                try:
                    assignment = load_assignment(assignment)
                    submission = load_submission(submission, assignment.spec.files)
                except HarnessError as exc:
                    conn.send(("input_error", exc))
                    continue
                conn.send(("loaded", assignment, submission))
            for event in iter_grade(assignment, submission, images=images, renderer=renderer):
                conn.send(event)
            conn.send(("end",))
        except MemoryError:
            conn.send(("fault", "memory", f"the grader ran out of memory (cap {memory_mb} MB)"))
            return
        except BaseException as exc:  # a fault of ours or of the driver: report it, then die
            conn.send(("fault", "crash", f"{type(exc).__name__}: {exc}\n{traceback.format_exc(limit=4)}"))
            return


class Worker:
    """One isolated grading process with its own GL context."""

    def __init__(self, *, software: bool = False, limits: Limits | None = None) -> None:
        self.software = software
        self.limits = limits or Limits()
        self._proc: Any = None
        self._conn: Any = None
        self.environment: dict[str, str] = {}
        self.start_error: str | None = None
        self._ready = False

    def start(self) -> Worker:
        # fork is cheap but only safe before this process has touched GL: a child forked from a
        # process with a live EGL context hangs in the driver. Then pay for a clean interpreter.
        # (Checked through sys.modules: importing the renderer here would delay the fork.)
        render = sys.modules.get("harness.render")
        has_gl = render is not None and render.GLContext._instance is not None
        ctx = mp.get_context("forkserver" if has_gl else "fork")
        self._conn, child = ctx.Pipe()
        self._proc = ctx.Process(target=_serve, args=(child, self.software, self.limits.memory_mb), daemon=True)
        self._proc.start()
        child.close()
        self._ready = False
        return self

    def _await_ready(self) -> bool:
        if self._ready:
            return True
        if self._proc is None:
            self.start()
        if not self._conn.poll(self.limits.start_timeout_s):
            self.start_error = "the GL context took too long to start"
            self._kill()
            return False
        try:
            msg = self._conn.recv()
        except (EOFError, OSError):
            self.start_error = "the grading process died while starting GL"
            self._kill()
            return False
        if msg[0] == "ready":
            self.environment = msg[1]
            self._ready = True
            return True
        self.start_error = msg[2]
        self._kill()
        return False

    def _kill(self) -> None:
        if self._proc is not None:
            if self._proc.is_alive():
                self._proc.kill()
            self._proc.join(5)
        if self._conn is not None:
            self._conn.close()
        self._proc = self._conn = None
        self._ready = False

    def close(self) -> None:
        if self._conn is not None and self._proc is not None and self._proc.is_alive():
            try:
                self._conn.send(None)
                self._proc.join(2)
            except OSError:
                pass
        self._kill()

    def __enter__(self) -> Worker:
        return self

    def __exit__(self, *_: object) -> None:
        self.close()

    def grade(self, assignment: Assignment, submission: Submission, *,
              images: bool = False) -> tuple[GradeResult, Images]:
        return self._grade(("objects", assignment, submission, images))

    def grade_paths(self, assignment: str | Path | None, submission: Path, *,
                    images: bool = False) -> tuple[GradeResult, Images]:
        """Let the worker read the assignment and the submission too: the quickest single grade.

        Input errors (bad YAML, no such folder) are raised here, as `load_assignment` would.
        """
        return self._grade(("paths", assignment, submission, images))

    def _grade(self, job: tuple[Any, ...]) -> tuple[GradeResult, Images]:
        from harness.grade import CaseDone, CaseStarted, error_case

        t0 = time.perf_counter()
        if not self._await_ready():
            _, assignment, submission, _ = job
            if job[0] == "paths":
                from harness.assignment import load_assignment
                from harness.submission import load_submission

                assignment = load_assignment(assignment)
                submission = load_submission(submission, assignment.spec.files)
            events: list[Event] = [CaseDone(i, error_case(s, "environment", f"GL unavailable: {self.start_error}"),
                                            None) for i, s in enumerate(assignment.scenes)]
            return assemble(assignment, submission, events, time.perf_counter() - t0)
        self._conn.send(job)
        _, assignment, submission, _ = job
        if job[0] == "paths":
            reply = self._conn.recv() if self._conn.poll(self.limits.start_timeout_s) else ("fault",)
            if reply[0] == "input_error":
                raise reply[1]
            if reply[0] != "loaded":
                self._kill()
                from harness.errors import GLEnvironmentError

                raise GLEnvironmentError("the grading process stopped while reading the assignment")
            _, assignment, submission = reply
        timeout = self.limits.case_timeout_s or assignment.spec.case_timeout_s
        events = []
        current: CaseStarted | None = None
        fault: tuple[str, str] | None = None
        overall = time.monotonic() + self.limits.total_timeout_s
        deadline = time.monotonic() + timeout
        while True:
            remaining = min(deadline, overall) - time.monotonic()
            if remaining <= 0 or not self._conn.poll(remaining):
                where = f"on case {current.id}" if current else "while compiling"
                limit = timeout if deadline <= overall else self.limits.total_timeout_s
                fault = ("timeout", f"stopped after {limit:g} s {where}: does your shader have a loop that "
                                    "never ends, or an enormous one?")
                break
            try:
                msg = self._conn.recv()
            except (EOFError, OSError):
                self._proc.join(1)
                code = self._proc.exitcode
                how = f"signal {-code}" if code is not None and code < 0 else f"exit code {code}"
                where = f" on case {current.id}" if current else ""
                fault = ("crash", f"the GL driver crashed ({how}){where} while running your shader")
                break
            if isinstance(msg, tuple) and msg[0] == "end":
                break
            if isinstance(msg, tuple) and msg[0] == "fault":
                fault = (msg[1], msg[2])
                break
            events.append(msg)
            if isinstance(msg, CaseStarted):
                current = msg
                deadline = time.monotonic() + timeout
        if fault:
            self._kill()  # the next grade starts a fresh process
            events += _fault_cases(assignment, events, current, *fault)
        return assemble(assignment, submission, events, time.perf_counter() - t0)


def _fault_cases(assignment: Assignment, events: list[Event], current: CaseStarted | None, kind: str,
                 message: str) -> list[Event]:
    """Error results for the cases a dead or stuck worker did not finish."""
    from harness.grade import CaseDone, error_case

    finished = {e.index for e in events if isinstance(e, CaseDone)}
    pending = [i for i in range(len(assignment.scenes)) if i not in finished]
    culprit = current.index if current is not None else (pending[0] if pending else -1)
    first_line = message.splitlines()[0]
    out: list[Event] = []
    for i in pending:
        scene = assignment.scenes[i]
        if i == culprit:
            out.append(CaseDone(i, error_case(scene, kind, first_line, (message,)), None))
        else:
            out.append(CaseDone(i, error_case(scene, kind, f"not graded: {first_line}"), None))
    return out


def grade_isolated(assignment: Assignment, submission: Submission, *, software: bool = False,
                   images: bool = False, limits: Limits | None = None) -> tuple[GradeResult, Images]:
    with Worker(software=software, limits=limits).start() as worker:
        return worker.grade(assignment, submission, images=images)
