"""Student code runs in a worker: a hang or a driver crash costs that submission's cases, not the run."""

from __future__ import annotations

import json
import os
import shutil
import signal
import subprocess
import sys
import textwrap
import threading
import time
from pathlib import Path

import pytest

from conftest import ROOT, SUBMISSIONS, process_alive, says
from shadergrade.gl.server import cpu_seconds
from shadergrade.grading.worker import Worker
from shadergrade.limits import Budget
from shadergrade.report.words import reason_words
from shadergrade.results import Status
from shadergrade.submission import load_submission

pytestmark = pytest.mark.usefixtures("session")


def test_a_shader_that_runs_too_long_times_out_and_the_worker_grades_the_next_one(assignments, tmp_path,
                                                                                  monkeypatch):
    # a cold cache: the references are in flight when the render server is killed, and the next
    # grade must render them again on the fresh server rather than wait for the dead one
    monkeypatch.setenv("SHADERGRADE_CACHE", str(tmp_path / "cache"))
    a = assignments["phong"]
    slow = load_submission(SUBMISSIONS / "infinite_loop", a.spec.files)
    good = load_submission(SUBMISSIONS / "correct_gl120", a.spec.files)
    threads = threading.active_count()
    with Worker(limits=Budget(request_cpu_s=2.0, total_cpu_s=30.0)).start() as worker:
        t0 = time.monotonic()
        result, _ = worker.grade(a, slow)
        assert time.monotonic() - t0 < 20
        # the killed server's reader and writer threads are gone: the next server is forked from a
        # process with no other threads (Python 3.12+ warns about fork with threads, and rightly)
        assert threading.active_count() == threads
        first, *rest = result.cases
        assert first.status is Status.ERROR and first.error_kind == "timeout" and first.points == 0
        assert says(first, "timeout", message="stopped after 2 s (and after 4 s on a second try)",
                    case="01-sphere-front")
        assert "loop" in reason_words(first)  # the words test of a timeout: they name the likely cause
        assert all(c.error_kind == "timeout" and says(c, "not-graded") for c in rest)
        assert result.score == 0.0 and not result.passed
        again, _ = worker.grade(a, good)  # a fresh process took over
        assert again.score == 1.0


def test_a_driver_crash_keeps_the_cases_already_graded(tmp_path):
    # A fresh interpreter (no GL in it, so the render server is forked and inherits the patch) in
    # which the render server aborts on its fifth draw call, as a driver assertion would: the
    # student's and the reference's renders of scenes 1 and 2 come first, then scene 3's.
    script = textwrap.dedent(f"""
        import json, os, pathlib
        import shadergrade.gl.context as render
        real, calls = render.GLContext.render_passes, []
        def crashing(self, *args, **kw):
            calls.append(1)
            if len(calls) == 5:
                os.abort()
            return real(self, *args, **kw)
        render.GLContext.render_passes = crashing
        from shadergrade.assignment import load_assignment
        from shadergrade.submission import load_submission
        from shadergrade.grading.worker import grade_isolated
        a = load_assignment("phong")
        s = load_submission(pathlib.Path({str(SUBMISSIONS / 'correct_gl120')!r}), a.spec.files)
        r, _ = grade_isolated(a, s)
        print(json.dumps([[c.id, c.status.label, c.error_kind, c.why.kind, c.why.get("message"), c.why.get("case")]
                          for c in r.cases]))
    """)
    env = {**os.environ, "SHADERGRADE_CACHE": str(tmp_path / "cache")}  # cold: references are rendered too
    proc = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, timeout=120, cwd=ROOT,
                          env=env)
    assert proc.returncode == 0, proc.stderr
    cases = json.loads(proc.stdout.strip().splitlines()[-1])
    assert [c[1] for c in cases[:2]] == ["pass", "pass"]
    crashed = cases[2]
    assert crashed[1] == "error" and crashed[2] == "crash"
    assert crashed[3:] == ["fault", "the GL driver crashed (signal 6)", "03-ellipsoid-nonuniform-scale"]
    assert all(c[1] == "error" and c[3] == "not-graded" for c in cases[3:])


def test_the_render_server_runs_under_the_memory_cap():
    with Worker(limits=Budget(memory_mb=1536)).start() as worker:
        env = worker.gl.environment()  # waits until the server has made its GL context
        assert env["renderer"]
        limits = Path(f"/proc/{worker.gl._proc.pid}/limits").read_text()
        line = next(row for row in limits.splitlines() if row.startswith("Max address space"))
        assert line.split()[3] == str(1536 * 1024 * 1024), line


def test_a_process_holding_much_memory_still_starts_its_render_server_under_the_cap(tmp_path):
    # A notebook that loaded its data before grading: 1.9 GB of address space reserved (never
    # touched, so it costs no memory). A render server forked from it would inherit that, and the
    # driver could not start under the 2 GB cap; one from a clean interpreter can, and grades.
    script = textwrap.dedent(f"""
        import json, mmap, pathlib
        from shadergrade.gl.server import address_space_mb
        from shadergrade.assignment import load_assignment
        from shadergrade.submission import load_submission
        from shadergrade.grading.worker import Worker
        held = mmap.mmap(-1, 1900 * 2**20)
        a = load_assignment("phong")
        s = load_submission(pathlib.Path({str(SUBMISSIONS / 'correct_gl120')!r}), a.spec.files)
        with Worker().start() as worker:
            result, _ = worker.grade(a, s)
            limit = next(row for row in open(f"/proc/{{worker.gl._proc.pid}}/limits")
                         if row.startswith("Max address space")).split()[3]
        print(json.dumps([address_space_mb(), result.passed, [c.status.label for c in result.cases], limit]))
    """)
    env = {**os.environ, "SHADERGRADE_CACHE": str(tmp_path / "cache")}
    proc = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, timeout=180, cwd=ROOT,
                          env=env)
    assert proc.returncode == 0, proc.stderr
    held, passed, statuses, limit = json.loads(proc.stdout.strip().splitlines()[-1])
    assert held > 1900 and passed and statuses == ["pass"] * 8, (held, statuses, proc.stderr[-2000:])
    assert limit == str(2048 * 1024 * 1024)  # the cap is the same


def test_a_render_server_stuck_in_a_shader_dies_with_the_process_that_started_it(tmp_path):
    # the server never reads again while the endless loop runs, so only the kernel can tell it that
    # its parent (a batch worker, a `grade` run) was killed
    endless = tmp_path / "endless"
    shutil.copytree(SUBMISSIONS / "correct_gl120", endless)
    frag = endless / "phong.frag"
    text = frag.read_text()
    assert "    gl_FragColor = " in text
    # finite, so the compiler keeps it, and hours long (an obviously endless loop may be removed)
    frag.write_text(text.replace("    gl_FragColor = ", "    float k = 0.0;\n"
                                 "    for (int i = 0; i < 2000000000; i++) { k = fract(k * 1.0001 + 0.37); }\n"
                                 "    gl_FragColor = vec4(k) + ", 1))
    script = textwrap.dedent(f"""
        import pathlib
        from shadergrade.assignment import load_assignment
        from shadergrade.submission import load_submission
        from shadergrade.grading.worker import Worker
        from shadergrade.limits import Budget
        a = load_assignment("phong")
        slow = load_submission(pathlib.Path({str(endless)!r}), a.spec.files)
        worker = Worker(limits=Budget(request_cpu_s=300, total_cpu_s=300)).start()
        worker.gl.environment()
        print(worker.gl._proc.pid, flush=True)
        worker.grade(a, slow)
    """)
    proc = subprocess.Popen([sys.executable, "-c", script], cwd=ROOT, stdout=subprocess.PIPE, text=True)
    server = int(proc.stdout.readline())
    # wait until the server has computed for a second: it is in the student's loop, not reading its
    # pipe, so only the kernel's parent-death signal can end it once its parent is killed
    deadline = time.monotonic() + 60
    while (cpu_seconds(server) or 0) < 1.0 and time.monotonic() < deadline:
        time.sleep(0.05)
    busy = cpu_seconds(server) or 0
    assert busy >= 1.0 and process_alive(server), busy
    proc.kill()
    proc.wait()
    proc.stdout.close()
    deadline = time.monotonic() + 5
    while process_alive(server) and time.monotonic() < deadline:
        time.sleep(0.05)
    alive = process_alive(server)
    if alive:
        os.kill(server, signal.SIGKILL)  # don't leave it spinning for hours
    assert not alive


def test_a_render_that_needs_more_memory_than_the_cap_is_an_error_result_not_a_hang(assignments, monkeypatch):
    # a 2048 x 2048 scene with term checks needs an 8192 x 2048 float framebuffer: under a 900 MB
    # cap the driver cannot have it, and whether it says so or dies, the case is an error result
    from dataclasses import replace

    monkeypatch.setenv("SHADERGRADE_CACHE", "off")
    a = assignments["phong"]
    huge = replace(a, scenes=(replace(a.scenes[0], size=(2048, 2048)), a.scenes[1]))
    good = load_submission(SUBMISSIONS / "correct_gl120", a.spec.files)
    with Worker(limits=Budget(memory_mb=900)).start() as worker:
        t0 = time.monotonic()
        result, _ = worker.grade(huge, good)
        assert time.monotonic() - t0 < 30
        first, second = result.cases
        assert first.status is Status.ERROR and first.error_kind in ("crash", "memory")
        assert first.why is not None and first.why.get("case") == "01-sphere-front"
        assert second.status is Status.ERROR and says(second, "not-graded")


def test_the_command_line_leaves_no_render_server_behind(tmp_path):
    """`grade` does not wait for its render server's teardown: the server ends by itself, or with
    the command (parent-death signal). Every process the run started carries a marker in its
    environment; none is left a moment after the command has returned."""
    marker = f"shadergrade-test-{os.getpid()}-{time.monotonic_ns()}"
    proc = subprocess.run([sys.executable, "-m", "shadergrade", "grade", str(SUBMISSIONS / "correct_gl120"), "--json"],
                          cwd=ROOT, capture_output=True, text=True, timeout=120,
                          env={**os.environ, "SHADERGRADE_TEST_MARKER": marker})
    assert proc.returncode == 0 and json.loads(proc.stdout)["passed"], proc.stderr

    def marked() -> list[int]:
        found = []
        for entry in Path("/proc").iterdir():
            if entry.name.isdigit():
                try:
                    if marker.encode() in (entry / "environ").read_bytes():
                        found.append(int(entry.name))
                except OSError:
                    continue
        return found

    deadline = time.monotonic() + 5
    while marked() and time.monotonic() < deadline:
        time.sleep(0.05)
    assert marked() == []


def test_the_students_program_is_compiled_once_and_ahead_of_everything_else(assignments, monkeypatch):
    """Worker.grade sends the student's program before the grading modules load and the scenes
    are planned; binding takes that answer instead of compiling again."""
    from shadergrade.gl.protocol import Compile, Release, Render
    from shadergrade.gl.server import RemoteGL

    a = assignments["phong"]
    good = load_submission(SUBMISSIONS / "correct_gl120", a.spec.files)
    sent: list[object] = []
    real = RemoteGL._send
    monkeypatch.setattr(RemoteGL, "_send", lambda self, message, *args, **kw: (sent.append(message),
                                                                              real(self, message, *args, **kw))[1])
    import shadergrade.grading.run

    planned = shadergrade.grading.run.iter_grade

    def iter_grade(*args, **kw):
        sent.append("grading")
        yield from planned(*args, **kw)

    monkeypatch.setattr(shadergrade.grading.run, "iter_grade", iter_grade)
    from shadergrade.grading.session import Session

    build = Session.mesh
    monkeypatch.setattr(Session, "mesh", lambda self, scene: (sent.append(("mesh", scene.id)), build(self, scene))[1])
    with Worker().start() as worker:
        result, _ = worker.grade(a, good)
        assert result.score == 1.0
        student = [m for m in sent if isinstance(m, Compile) and m.fragment == good.fragment]
        assert len(student) == 1 and sent[:2] == [student[0], "grading"]  # before any mesh, render or reference
        # the first scene is drawn while the others are planned: its render goes before their meshes
        first_render = next(i for i, m in enumerate(sent) if isinstance(m, Render))
        assert first_render < sent.index(("mesh", a.scenes[1].id))
        assert not any(isinstance(m, Release) and m.program == student[0].rid for m in sent[:-1])  # it was used
        renders = [m for m in sent if isinstance(m, Render) and m.program == student[0].rid]
        assert len(renders) == len(a.scenes)

        # a program compiled ahead and never asked for is released in the child, and the same
        # sources asked for later are compiled afresh (and work)
        sent.clear()
        worker.gl.compile_ahead(good.vertex, good.fragment)
        worker.gl.drop_ahead()
        (ahead,), (released,) = ([m for m in sent if isinstance(m, t)] for t in (Compile, Release))
        assert released.program == ahead.rid
        again = worker.gl.compile(good.vertex, good.fragment)
        assert not isinstance(again, list) and again.gl != ahead.rid
        again_result, _ = worker.grade(a, good)
        assert again_result.score == 1.0

        # sent ahead while the assignment is validated (`grade`'s files_known), then by Worker.grade:
        # one compile, and the grade takes its answer
        sent.clear()
        worker.gl.compile_ahead(good.vertex, good.fragment)
        early, _ = worker.grade(a, good)
        compiles = [m for m in sent if isinstance(m, Compile) and m.fragment == good.fragment]
        assert early.score == 1.0 and len(compiles) == 1
        assert any(isinstance(m, Render) and m.program == compiles[0].rid for m in sent)


def test_messages_carry_large_arrays_as_they_lie_and_small_ones_in_the_pickle():
    """protocol.send/receive over a real pipe: frame-sized arrays travel out of band (one
    send_bytes each after the pickle, never copied into it), uniform-sized ones inside the pickle;
    everything comes back equal, and the arrays read-only (frames are never written to)."""
    import multiprocessing as mp

    import numpy as np

    from shadergrade.gl import protocol

    def round_trip(message: object) -> tuple[object, list[int]]:
        parent, child = mp.Pipe()
        writes: list[int] = []

        class Counting:  # the connection as `send` sees it
            def send_bytes(self, data: object) -> None:
                writes.append(memoryview(data).nbytes)  # type: ignore[arg-type]
                child.send_bytes(data)  # type: ignore[arg-type]

        writer = threading.Thread(target=protocol.send, args=(Counting(), message))  # a pipe holds less than a frame
        writer.start()
        try:
            return protocol.receive(parent), writes
        finally:
            writer.join()
            parent.close()
            child.close()

    planes = np.arange(3 * 256 * 256, dtype=np.uint32).astype(np.uint8).reshape(3, 256, 256)
    flags = (np.arange(256 * 256) % 3).astype(np.uint8).reshape(256, 256)
    strided = np.zeros((256, 512), np.uint8)[:, ::2]  # not contiguous: pickled in-band, as a copy
    got, writes = round_trip(protocol.Frames(7, [(planes, flags, (0, 256, 1, 255)),
                                                 (strided, {"u": np.float32([1, 2, 3])}, None)]))
    assert isinstance(got, protocol.Frames) and writes[1:] == [planes.nbytes, flags.nbytes]
    (p, f, box), (s, extra, _) = got.frames
    assert got.rid == 7 and (p == planes).all() and (f == flags).all() and (s == strided).all()
    assert box == (0, 256, 1, 255)
    assert (extra["u"] == np.float32([1, 2, 3])).all()
    assert not p.flags.writeable and not f.flags.writeable
    for small in (None, protocol.Release(3)):  # the writer's stop, a request without arrays
        got, writes = round_trip(small)
        assert got == small and len(writes) == 1
