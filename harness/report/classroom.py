"""GitHub Classroom: the results classroom-resources/autograding-grading-reporter@v1 reads.

The reporter (src/console-results.js, src/helpers/test-helpers.js, src/notify-classroom.js)
prints a runner's total as (passing tests / tests) x max_score, but records the grade as the sum
of the tests' `score` over the sum of the runners' `max_score`. Partial credit fits neither one
runner's pass count nor a failed test's zero, so there are two runners, and both numbers come out
as our points:
- `shadergrade`: what was earned. max_score = the points, every test passes, and a test's score is
  what its scene earned.
- `missed`: what was not. max_score = the rest, every test fails with score 0 and says why.
Hidden scenes are one test in each runner: "hidden scenes: 6.67 of 20 points" earned, "hidden
scenes: 13.33 of 20 points missed" (their points are in the totals anyway; what they test is not shown).
The workflow template names both (`runners: shadergrade,missed`). The runner's own status is the
verdict (pass at or above the passing score), so the job's colour agrees with `check`'s exit code.
The reporter prints names, messages and test code into the job log as they are, so all student
text goes through runner.inert.
"""

from __future__ import annotations

import math
from typing import Any

from ..results import CaseResult, GradeResult, Status
from . import hundredths, points
from .runner import inert
from .words import reason_words

RUNNERS = ("shadergrade", "missed")  # the workflow's `runners:`, in this order


def _test(name: str, status: str, *, score: float = 0.0, message: str = "", test_code: str = "",
          filename: str = "", line_no: int = 0, seconds: float = 0.0) -> dict[str, Any]:
    # the fields and types of autograding-command-grader's tests (src/main.js, generateResult)
    return {"name": inert(name), "status": status, "score": score, "message": inert(message),
            "test_code": inert(test_code), "filename": inert(filename), "line_no": line_no,
            "duration": round(1000 * seconds)}


def _runner(status: str, max_score: float, tests: list[dict[str, Any]]) -> dict[str, Any]:
    return {"version": 1, "status": status, "max_score": max_score, "tests": tests}


def _completing(head: float, total: float) -> float:
    """x such that head + x is `total` exactly in IEEE doubles (JavaScript's numbers, as Python's
    floats): total - head, nudged by an ulp or two when that sum rounds off."""
    x = total - head
    for _ in range(64):
        got = head + x
        if got == total:
            break
        x = math.nextafter(x, math.inf if got < total else -math.inf)
    return x


def _exact_sum(scores: list[float], total: float) -> list[float]:
    """`scores` with the last one nudged so that adding them up in order, as the reporter does (a
    reduce from 0), gives `total` exactly: the grade it records reads as ours, not
    47.893600000000006."""
    if not scores:
        return scores
    head = 0.0
    for s in scores[:-1]:
        head += s
    return [*scores[:-1], _completing(head, total)]


def _visible(cases: tuple[CaseResult, ...]) -> tuple[list[CaseResult], list[CaseResult]]:
    return [c for c in cases if not c.hidden], [c for c in cases if c.hidden]


def results(result: GradeResult) -> dict[str, dict[str, Any]]:
    """The two runners' results, by runner name."""
    verdict = "error" if result.errors else ("pass" if result.passed else "fail")
    shown, hidden = _visible(result.cases)
    earned: list[tuple[str, float, float]] = []  # (name, score, seconds)
    missed: list[dict[str, Any]] = []
    for e in result.errors:  # nothing was graded: each error where it is, once
        where = f"{e.file}:{e.line}" if e.line else e.file
        missed.append(_test(f"{where}: {e.kind} error", "error", message=f"{where}: {e.message}",
                            filename=e.file, line_no=e.line or 0))
    for c in shown:
        if c.points > 0:
            earned.append((f"{c.id}: {points(c.points)}/{points(c.max_points)} points", c.points, c.elapsed_s))
        rest = c.max_points - c.points
        if rest > 1e-9 and not (result.errors and c.status is Status.ERROR):
            name = f"{c.id}: {points(rest)} of {points(c.max_points)} points missed"
            if c.status is Status.ERROR:  # the reporter shows an error's message alone: it names the scene
                missed.append(_test(name, "error", message=f"{c.id}: {reason_words(c)}", seconds=c.elapsed_s))
            else:
                missed.append(_test(name, "fail", test_code=reason_words(c), seconds=c.elapsed_s))
    if hidden:  # together, as their points and nothing more of them: earned in one runner, missed in the other
        h_max, h_got = sum(c.max_points for c in hidden), sum(c.points for c in hidden)
        if h_got > 0:
            earned.append((f"hidden scenes: {points(h_got)} of {points(h_max)} points", h_got, 0.0))
        if h_max - h_got > 1e-9:
            missed.append(_test(f"hidden scenes: {points(h_max - h_got)} of {points(h_max)} points missed", "fail",
                                test_code="what the hidden scenes test is not shown"))
    total = hundredths(result.points)  # what the reporter records and prints, as the terminal says it
    scores = _exact_sum([s for _, s, _ in earned], total)
    earned_tests = [_test(name, "pass", score=s, seconds=t) for (name, _, t), s in zip(earned, scores, strict=True)]
    # a runner needs a test: with none, the reporter's pass share is 0/0 and its table says NaN
    earned_tests = earned_tests or [_test("points earned: none yet", "fail")]
    if not missed:
        missed = [_test("nothing missed", "pass")]
    rest = _completing(total, result.max_points)  # the missed runner's max: the sums are the max
    return {RUNNERS[0]: _runner(verdict, total, earned_tests),
            RUNNERS[1]: _runner(verdict, rest, missed)}


def failure(message: str, *, max_points: float = 0.0) -> dict[str, dict[str, Any]]:
    """When `check` cannot grade: 0 points (of the assignment's, if it could be read) and what to do."""
    told = _test("shadergrade could not grade this repository", "error", message=message)
    lost = _test(f"{points(max_points)} points: nothing was graded" if max_points else "nothing was graded", "fail")
    return {RUNNERS[0]: _runner("error", 0.0, [told]), RUNNERS[1]: _runner("error", max_points, [lost])}
