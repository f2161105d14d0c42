"""Run a grade in a child process with a wall-clock timeout and a memory cap (design §6).

The child owns the GL context and streams events back as they happen; the parent assembles the
result. A shader that loops forever, or a driver that aborts, costs the cases not yet finished,
never the run. The child is forked (not spawned) so it inherits the parsed assignment and the
imported modules: isolation costs a fork, not a second Python start-up.
"""

from __future__ import annotations

import multiprocessing as mp
import os
import resource
import signal
import time
import traceback
from dataclasses import dataclass
from typing import Any

import numpy as np

from harness.assignment import Assignment
from harness.grade import CaseDone, CaseStarted, Event, Header, error_case, iter_grade
from harness.results import GradeResult
from harness.submission import Submission

DEFAULT_MEMORY_MB = 2048


@dataclass(frozen=True)
class Limits:
    case_timeout_s: float = 20.0  # per case, from its start; compile time counts towards the first
    memory_mb: int = DEFAULT_MEMORY_MB  # address-space cap of the worker


def assemble(assignment: Assignment, submission: Submission, events: list[Event],
             elapsed_s: float) -> tuple[GradeResult, dict[str, dict[str, np.ndarray]]]:
    header = next((e for e in events if isinstance(e, Header)), None)
    done = {e.index: e for e in events if isinstance(e, CaseDone)}
    cases = []
    images: dict[str, dict[str, np.ndarray]] = {}
    for i, scene in enumerate(assignment.scenes):
        if i in done:
            cases.append(done[i].result)
            if done[i].images is not None:
                images[scene.id] = done[i].images
        else:  # the worker never finished it; the caller put the reason in a synthetic CaseDone
            cases.append(error_case(scene, "crash", "not graded: the grading process stopped early"))
    notes = tuple(submission.notes)
    warnings = (header.warnings if header else ())
    result = GradeResult(
        assignment=assignment.id, submission=submission.folder, cases=tuple(cases),
        errors=header.errors if header else (), warnings=warnings,
        bindings=header.bindings if header else (), passing_score=assignment.spec.passing_score,
        environment={**(header.environment if header else {}), **({"notes": "; ".join(notes)} if notes else {})},
        elapsed_s=elapsed_s,
    )
    return result, images


def grade_inline(assignment: Assignment, submission: Submission, *, software: bool = False,
                 images: bool = False) -> tuple[GradeResult, dict[str, dict[str, np.ndarray]]]:
    """No isolation: for trusted input (the reference self-test) and debugging."""
    t0 = time.perf_counter()
    events = list(iter_grade(assignment, submission, software=software, images=images))
    return assemble(assignment, submission, events, time.perf_counter() - t0)


def _child(conn: Any, assignment: Assignment, submission: Submission, software: bool, images: bool,
           memory_mb: int) -> None:
    from harness.render import GLContext

    GLContext._instance = None  # a context inherited through fork is unusable; make our own
    try:
        limit = memory_mb * 1024 * 1024
        resource.setrlimit(resource.RLIMIT_AS, (limit, limit))
    except (ValueError, OSError):
        pass
    try:
        for event in iter_grade(assignment, submission, software=software, images=images):
            conn.send(event)
        conn.send("end")
    except MemoryError:
        conn.send(("fault", "memory", f"the grader ran out of memory (cap {memory_mb} MB)"))
    except BaseException as exc:  # anything else is a fault of ours or of the driver; report it
        conn.send(("fault", "crash", f"{type(exc).__name__}: {exc}\n{traceback.format_exc(limit=4)}"))
    finally:
        conn.close()


def grade_isolated(assignment: Assignment, submission: Submission, *, software: bool = False,
                   images: bool = False, limits: Limits | None = None
                   ) -> tuple[GradeResult, dict[str, dict[str, np.ndarray]]]:
    limits = limits or Limits(case_timeout_s=assignment.spec.case_timeout_s)
    t0 = time.perf_counter()
    ctx = mp.get_context("fork")
    parent, child = ctx.Pipe(duplex=False)
    proc = ctx.Process(target=_child, args=(child, assignment, submission, software, images, limits.memory_mb),
                       daemon=True)
    proc.start()
    child.close()
    events: list[Event] = []
    current: CaseStarted | None = None
    deadline = time.monotonic() + limits.case_timeout_s
    fault: tuple[str, str] | None = None
    while True:
        remaining = deadline - time.monotonic()
        if remaining <= 0 or not parent.poll(remaining):
            fault = ("timeout", f"took longer than {limits.case_timeout_s:g} s"
                     + (f" on case {current.id}" if current else " to compile") +
                     ": is there a loop that never ends in your shader?")
            break
        try:
            msg = parent.recv()
        except (EOFError, OSError):
            proc.join(1)
            code = proc.exitcode
            how = f"signal {-code}" if code is not None and code < 0 else f"exit code {code}"
            fault = ("crash", f"the GL driver crashed ({how})" + (f" on case {current.id}" if current else ""))
            break
        if msg == "end":
            break
        if isinstance(msg, tuple) and msg and msg[0] == "fault":
            fault = (msg[1], msg[2])
            break
        events.append(msg)
        if isinstance(msg, CaseStarted):
            current = msg
            deadline = time.monotonic() + limits.case_timeout_s
    if fault and proc.is_alive():
        proc.kill()
    proc.join(5)
    if proc.is_alive():
        os.kill(proc.pid, signal.SIGKILL)
        proc.join()
    parent.close()
    if fault:
        kind, message = fault
        finished = {e.index for e in events if isinstance(e, CaseDone)}
        for i, scene in enumerate(assignment.scenes):
            if i in finished:
                continue
            if current is not None and i == current.index or current is None and i == min(
                    set(range(len(assignment.scenes))) - finished, default=-1):
                events.append(CaseDone(i, error_case(scene, kind, message.splitlines()[0], (message,)), None))
            else:
                events.append(CaseDone(i, error_case(scene, kind, "not graded: " + message.splitlines()[0]), None))
    return assemble(assignment, submission, events, time.perf_counter() - t0)
