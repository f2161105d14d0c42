"""A fault of the machine is never a grade (issue 23, point 7).

A full disk, a render process killed from outside (the OOM killer, an administrator), an
instructor's mesh no render can use: each is a tool fault (exit 3, or an assignment error when it
is loaded), never stored as a student's result, and --resume grades the student again. Faults
while unpacking a zip are in tests/test_intake.py.
"""

from __future__ import annotations

import base64
import json
import math
import os
import shutil
import signal
import subprocess
import sys
import textwrap
import threading
import time

import pytest

from conftest import ROOT, SUBMISSIONS, cli, student_repo

pytestmark = pytest.mark.usefixtures("session")


def test_a_render_process_killed_from_outside_is_the_machines_fault(assignments):
    from shadergrade.errors import MachineError
    from shadergrade.grading.worker import Worker
    from shadergrade.submission import load_submission

    a = assignments["phong"]
    slow = load_submission(SUBMISSIONS / "endless_loop", a.spec.files)
    with Worker().start() as worker:
        def kill_soon() -> None:
            time.sleep(1.0)  # the render server is busy in the student's loop
            os.kill(worker.gl._proc.pid, signal.SIGKILL)

        killer = threading.Thread(target=kill_soon)
        killer.start()
        with pytest.raises(MachineError, match="killed from outside") as caught:
            worker.grade(a, slow)
        killer.join()
        assert caught.value.exit_code == 3
        good, _ = worker.grade(a, load_submission(SUBMISSIONS / "correct_gl120", a.spec.files))
        assert good.score == 1.0  # a fresh render server took over


def test_a_batch_whose_render_process_is_killed_leaves_the_student_ungraded_with_exit_3(tmp_path):
    root = tmp_path / "class"
    for name in ("ann", "ben"):
        shutil.copytree(SUBMISSIONS / "correct_gl120", root / name)
        (root / name / "phong.frag").write_text((root / name / "phong.frag").read_text() + f"// {name}\n")
    out = tmp_path / "out"
    script = textwrap.dedent(f"""
        import os, signal, sys
        import shadergrade.batch.run as run
        real = run._grade_one
        def killed(entry, *args):
            if entry.student == "ben":  # the OOM killer takes ben's render server mid-grade
                import shadergrade.gl.server as rs
                wait = rs.RemoteGL._wait
                def dying(self, ticket):
                    os.kill(self._proc.pid, signal.SIGKILL)
                    return wait(self, ticket)
                rs.RemoteGL._wait = dying
            return real(entry, *args)
        run._grade_one = killed
        from shadergrade.cli import main
        sys.exit(main(["batch", {str(root)!r}, "--out", {str(out)!r}, "--jobs", "1", "--no-images"]))
    """)
    proc = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, cwd=ROOT, timeout=300)
    assert proc.returncode == 3, proc.stderr
    rows = {json.loads(x)["student"]: json.loads(x) for x in (out / "results.jsonl").read_text().splitlines()}
    assert "result" in rows["ann"] and "result" not in rows["ben"] and "killed from outside" in rows["ben"]["error"]
    resumed = cli("batch", str(root), "--out", str(out), "--jobs", "1", "--no-images", "--resume", cwd=tmp_path)
    assert resumed.returncode == 0 and "(1 already done)" in resumed.stdout


@pytest.mark.parametrize("mesh, said", [
    ("v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n", "line 2: a vertex that is not finite: nan 0 0"),
    ("v 0 0 0\nv 1e39 0 0\nv 0 1 0\nf 1 2 3\n", "line 2: a vertex that is not finite: 1e39 0 0"),
    ("v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 inf\nf 1//1 2//1 3//1\n", "line 4: a normal that is not finite"),
    ("POLYGON", "a polygon of 200,000 vertices (at most 64)"),
    ("v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n", "has no triangle with an area"),
])
def test_an_instructor_mesh_no_render_can_use_is_the_assignments_error_at_load(tmp_path, mesh, said):
    folder = tmp_path / "course"
    shutil.copytree(ROOT / "cases" / "phong", folder)
    for scene in sorted((folder / "scenes").glob("*.yaml"))[1:]:
        scene.unlink()
    if mesh == "POLYGON":
        n = 200_000
        mesh = "".join(f"v {math.cos(i / n * 6.283):.5f} {math.sin(i / n * 6.283):.5f} 0\n" for i in range(n))
        mesh += "f " + " ".join(str(i + 1) for i in range(n)) + "\n"
    (folder / "model.obj").write_text(mesh)
    scene = next((folder / "scenes").glob("*.yaml"))
    text = scene.read_text()
    scene.write_text("\n".join("mesh: {file: ../model.obj}" if line.startswith("mesh:") else line
                               for line in text.splitlines()) + "\n")
    proc = cli("grade", str(SUBMISSIONS / "correct_gl120"), "--assignment", str(folder), cwd=tmp_path)
    assert proc.returncode == 2 and said in proc.stderr and "model.obj" in proc.stderr, proc.stderr
    assert "while running your shader" not in proc.stdout + proc.stderr


@pytest.mark.parametrize("full", ["--junit", "--output", "GITHUB_OUTPUT", "GITHUB_STEP_SUMMARY"])
def test_a_full_disk_under_an_output_is_exit_3_and_classroom_still_gets_the_grade(tmp_path, full):
    """/dev/full answers every write with ENOSPC, as a full disk does."""
    repo = student_repo(tmp_path, "correct_gl120")
    env = {"GITHUB_ACTIONS": "true", "GITHUB_WORKSPACE": str(repo), "GITHUB_OUTPUT": str(tmp_path / "output.txt"),
           "GITHUB_STEP_SUMMARY": str(tmp_path / "summary.md")}
    args = ["--junit", str(tmp_path / "junit.xml")]
    if full == "--junit":
        args = ["--junit", "/dev/full"]
    elif full == "--output":
        args += ["--format", "json", "--output", "/dev/full"]
    else:
        env[full] = "/dev/full"
    proc = cli("check", *args, cwd=repo, env=env)
    assert proc.returncode == 3, proc.stderr
    assert "graded (80/80 points), but could not write" in proc.stderr and "internal error" not in proc.stderr
    if full != "GITHUB_OUTPUT":  # the grade reached Classroom, and nothing overwrote it with a failure
        written = dict(line.split("=", 1) for line in (tmp_path / "output.txt").read_text().splitlines())
        assert list(written) == ["result", "missed"]
        result = json.loads(base64.b64decode(written["result"]))
        assert sum(t["score"] for t in result["tests"]) == pytest.approx(80)
    if full != "GITHUB_STEP_SUMMARY":
        assert "80/80" in (tmp_path / "summary.md").read_text()
    if full != "--junit":
        assert (tmp_path / "junit.xml").is_file()
