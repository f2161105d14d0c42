"""Student code runs in a worker: a hang or a driver crash costs that submission's cases, not the run."""

from __future__ import annotations

import json
import subprocess
import sys
import textwrap
import time

import pytest

from conftest import ROOT, SUBMISSIONS
from harness.results import Status
from harness.submission import load_submission
from harness.worker import Limits, Worker

pytestmark = pytest.mark.usefixtures("renderer")


def test_a_shader_that_runs_too_long_times_out_and_the_worker_grades_the_next_one(assignments):
    a = assignments["phong"]
    slow = load_submission(SUBMISSIONS / "infinite_loop", a.spec.files)
    good = load_submission(SUBMISSIONS / "correct_gl120", a.spec.files)
    with Worker(limits=Limits(case_timeout_s=2.0, total_timeout_s=30.0)).start() as worker:
        t0 = time.monotonic()
        result, _ = worker.grade(a, slow)
        assert time.monotonic() - t0 < 20
        first, *rest = result.cases
        assert first.status is Status.ERROR and first.error_kind == "timeout" and first.points == 0
        assert first.reason.startswith("stopped after 2 s on case 01-sphere-front")
        assert "loop" in first.reason
        assert all(c.error_kind == "timeout" and c.reason.startswith("not graded") for c in rest)
        assert result.score == 0.0 and not result.passed
        again, _ = worker.grade(a, good)  # a fresh process took over
        assert again.score == 1.0


def test_a_driver_crash_keeps_the_cases_already_graded():
    # A fresh interpreter (no GL in the parent, so the worker is forked) in which grading the
    # third case aborts the process, as a driver assertion would.
    script = textwrap.dedent(f"""
        import json, os, pathlib
        import harness.grade as g
        real = g.grade_case
        def crashing(r, assignment, scene, student, **kw):
            if scene.id.startswith("03"):
                os.abort()
            return real(r, assignment, scene, student, **kw)
        g.grade_case = crashing
        from harness.assignment import load_assignment
        from harness.submission import load_submission
        from harness.worker import grade_isolated
        a = load_assignment("phong")
        s = load_submission(pathlib.Path({str(SUBMISSIONS / 'correct_gl120')!r}), a.spec.files)
        r, _ = grade_isolated(a, s)
        print(json.dumps([[c.id, c.status.label, c.error_kind, c.reason] for c in r.cases]))
    """)
    proc = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, timeout=120, cwd=ROOT)
    assert proc.returncode == 0, proc.stderr
    cases = json.loads(proc.stdout.strip().splitlines()[-1])
    assert [c[1] for c in cases[:2]] == ["pass", "pass"]
    crashed = cases[2]
    assert crashed[1] == "error" and crashed[2] == "crash"
    assert "the GL driver crashed (signal 6) on case 03-ellipsoid-nonuniform-scale" in crashed[3]
    assert all(c[1] == "error" and c[3].startswith("not graded") for c in cases[3:])
