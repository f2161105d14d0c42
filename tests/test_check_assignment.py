"""`check` grades the course's assignment, never one the student chose (issue 23, point 3).

A student's repository holds its `shadergrade.yaml` and anything else the student likes: a copy
of an assignment whose cameras look away from the object passes any shader. So the file may only
name a shipped assignment; a course's own folder is pinned by its workflow (`--assignment` or
SHADERGRADE_ASSIGNMENT), outside the repository; and the result records which assignment, by
content, graded it.
"""

from __future__ import annotations

import json
import os
import shutil

import pytest

from conftest import ROOT, SUBMISSIONS, cli, edited_phong, student_repo

pytestmark = pytest.mark.usefixtures("session")

MAGENTA = ("#version 120\nvarying vec3 lPos;\nvarying vec3 vPos;\nvarying vec3 vNorm;\n"
           "void main() { gl_FragColor = vec4(1.0, 0.0, 1.0, 1.0); }\n")


def rigged(folder):
    """A copy of phong that passes anything: every camera looks away, and no points are needed.
    Two of its scenes: the one test that grades on it renders every known mistake there."""
    import yaml

    shutil.copytree(ROOT / "cases" / "phong", folder)
    for extra in sorted((folder / "scenes").glob("*.yaml"))[2:]:
        extra.unlink()
    spec = folder / "assignment.yaml"
    spec.write_text(spec.read_text().replace("passing_score: 0.8", "passing_score: 0.0"))
    for scene in (folder / "scenes").glob("*.yaml"):
        data = yaml.safe_load(scene.read_text())
        data.pop("matrices", None)
        data["camera"] = {"eye": [0, 0, 3], "target": [0, 0, 9], "up": [0, 1, 0]}
        scene.write_text(yaml.safe_dump(data))
    return folder


def test_the_rigged_copy_would_pass_a_magenta_shader(tmp_path):
    repo = magenta_repo(tmp_path)
    rigged(tmp_path / "course")
    proc = cli("grade", str(repo), "--assignment", str(tmp_path / "course"), "--format", "json", cwd=tmp_path)
    assert proc.returncode == 0 and json.loads(proc.stdout)["passed"]  # what `check` must never take from a student


def magenta_repo(tmp_path):
    repo = student_repo(tmp_path)
    (repo / "phong.frag").write_text(MAGENTA)
    return repo


@pytest.mark.parametrize("named", ["./course", "course/", "phong/", "../course", "ABSOLUTE", "course/assignment.yaml",
                                   "course\\\\x"])
def test_a_folder_named_by_the_students_own_file_is_refused(tmp_path, named):
    repo = magenta_repo(tmp_path)
    rigged(repo / "course")
    rigged(repo / "phong")
    rigged(tmp_path / "course")
    named = str(repo / "course") if named == "ABSOLUTE" else named
    (repo / "shadergrade.yaml").write_text(f"assignment: '{named}'\n")
    proc = cli("check", "--format", "json", cwd=repo)
    assert proc.returncode == 2, proc.stdout[-500:]
    assert "may only name a shipped assignment" in proc.stderr and "SHADERGRADE_ASSIGNMENT" in proc.stderr
    assert proc.stdout == ""  # no result at all, let alone 80/80


def test_a_shipped_name_grades_the_shipped_assignment_whatever_folder_the_repository_holds(tmp_path):
    repo = magenta_repo(tmp_path)
    rigged(repo / "phong")
    proc = cli("check", "--format", "json", cwd=repo)
    result = json.loads(proc.stdout)
    assert proc.returncode == 1 and result["points"] == 0 and result["assignment"] == "phong"


def test_the_workflow_pins_the_assignment_outside_the_repository(tmp_path):
    repo = magenta_repo(tmp_path)
    (repo / "phong.frag").write_text((SUBMISSIONS / "correct_gl120" / "phong.frag").read_text())
    course = edited_phong(tmp_path / "course", "08-flat-cube.yaml", "points: 10", "points: 20")
    (repo / "shadergrade.yaml").write_text("assignment: gouraud\n")  # the student's file says otherwise
    for how in ("variable", "flag"):
        env = {"SHADERGRADE_ASSIGNMENT": str(course)} if how == "variable" else {}
        args = ["--assignment", str(course)] if how == "flag" else []
        proc = cli("check", *args, "--format", "json", cwd=repo, env=env)
        result = json.loads(proc.stdout)
        assert proc.returncode == 0, (how, proc.stderr)
        assert result["assignment"] == "phong" and result["max_points"] == 90, how  # the pinned copy's scenes
    # a pin into the repository is no pin: the student can write there
    rigged(repo / "course")
    for pinned in (str(repo / "course"), "./course"):
        proc = cli("check", "--format", "json", cwd=repo, env={"SHADERGRADE_ASSIGNMENT": pinned})
        assert proc.returncode == 2 and "inside the repository being graded" in proc.stderr, pinned
    # nor a pin into the workspace the runner checked the repository out to
    nested = repo / "sub"
    shutil.copytree(repo, nested, ignore=shutil.ignore_patterns("course", "sub"))
    proc = cli("check", str(nested), "--format", "json", cwd=tmp_path,
               env={"SHADERGRADE_ASSIGNMENT": str(repo / "course"), "GITHUB_WORKSPACE": str(repo)})
    assert proc.returncode == 2 and "inside the repository being graded" in proc.stderr


def test_the_result_records_the_assignments_content_hash(tmp_path):
    from shadergrade.assignment import load_assignment

    repo = student_repo(tmp_path, "correct_gl120")
    shipped = json.loads(cli("check", "--format", "json", cwd=repo).stdout)
    assert shipped["assignment_sha256"] == load_assignment("phong").digest and len(shipped["assignment_sha256"]) == 64
    course = edited_phong(tmp_path / "course")
    pin = {"SHADERGRADE_ASSIGNMENT": str(course)}
    same = json.loads(cli("check", "--format", "json", cwd=repo, env=pin).stdout)
    assert same["assignment_sha256"] == shipped["assignment_sha256"]  # the same files, elsewhere: the same hash
    scene = course / "scenes" / "08-flat-cube.yaml"
    st = scene.stat()
    text = scene.read_text()
    edited = text.replace("points: 10", "points: 11")
    assert len(edited) == len(text)
    scene.write_text(edited)
    os.utime(scene, ns=(st.st_atime_ns, st.st_mtime_ns))  # the same size and modification time
    changed = json.loads(cli("check", "--format", "json", cwd=repo, env=pin).stdout)
    assert changed["assignment_sha256"] != shipped["assignment_sha256"]
    assert changed["max_points"] == 81  # the edit is seen, not the validated copy in the cache


def test_batch_warns_when_a_students_repository_names_another_assignment(tmp_path):
    root = tmp_path / "class"
    root.mkdir()
    for name, assignment in (("ana", "phong"), ("ben", "gouraud"), ("cy", None)):
        shutil.copytree(SUBMISSIONS / "correct_gl120", root / name)
        if assignment:
            (root / name / "shadergrade.yaml").write_text(f"assignment: {assignment}\n")
    out = tmp_path / "report"
    proc = cli("batch", str(root), "--out", str(out), "--jobs", "1", cwd=tmp_path)
    assert proc.returncode == 0, proc.stderr
    warnings = [line for line in proc.stderr.splitlines() if line.startswith("warning:")]
    assert warnings == ["warning: ben: its shadergrade.yaml names the assignment `gouraud`; graded against "
                        "`phong`, the batch's"]
    rows = {json.loads(x)["student"]: json.loads(x) for x in (out / "results.jsonl").read_text().splitlines()}
    assert "names the assignment `gouraud`" in rows["ben"]["result"]["environment"]["notes"]
    assert rows["ben"]["result"]["assignment"] == "phong" and rows["ben"]["result"]["passed"]
