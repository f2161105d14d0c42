"""The command line as a user runs it: real processes, real renders, exit codes, no tracebacks."""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from conftest import ROOT, SUBMISSIONS, copy_submission, edited_phong

pytestmark = pytest.mark.usefixtures("session")  # needs GL: fail loudly in CI without it


def run(*args: str, cwd: Path | None = None) -> subprocess.CompletedProcess[str]:
    env = {**os.environ, "NO_COLOR": "1"}
    proc = subprocess.run([sys.executable, "-m", "shadergrade", *args], capture_output=True, text=True, cwd=cwd,
                          env=env, timeout=300)
    assert "Traceback" not in proc.stderr + proc.stdout, proc.stderr
    return proc


def test_grading_the_template_prints_the_table_and_exits_1(tmp_path):
    proc = run("grade", str(ROOT / "student_template"))
    assert proc.returncode == 1
    out = proc.stdout
    assert "01-sphere-front" in out and "specular term missing" in out and "total:" in out
    assert "NOT PASSED" in out


def test_json_result_is_versioned_and_complete(tmp_path):
    proc = run("grade", str(ROOT / "tests/fixtures/submissions/correct_gl120"), "--json", "--software")
    assert proc.returncode == 0
    r = json.loads(proc.stdout)
    assert r["schema"] == "shadergrade.grade/1"
    assert r["score"] == 1.0 and r["passed"] is True and r["points"] == r["max_points"] == 80
    env = r["environment"]
    assert "llvmpipe" in env["renderer"] and env["mesa_version"] and env["software"] == "true"
    assert env["moderngl_version"] and env["numpy_version"] and env["python_version"] and env["shadergrade_version"]
    case = r["cases"][0]
    for key in ("id", "status", "points", "max_points", "match_fraction", "coverage_errors", "nonfinite_pixels",
                "terms", "diagnosis", "messages", "artifacts", "worst_pixel", "rmse"):
        assert key in case
    assert set(case["terms"]) == {"ambient", "diffuse", "specular"} and case["status"] == "pass"


def test_out_writes_pngs_with_relative_paths(tmp_path):
    out = tmp_path / "out"
    proc = run("grade", str(ROOT / "student_template"), "--out", str(out), "--json")
    r = json.loads(proc.stdout)
    from PIL import Image

    for case in r["cases"]:
        arts = case["artifacts"]
        # the template has no specular term: its term check costs points, so its pictures are there too
        assert set(arts) == {"student", "reference", "diff", "strip", "terms"} and list(arts["terms"]) == ["specular"]
        term = {f"specular.{k}": v for k, v in arts.pop("terms")["specular"].items() if k != "term"}
        for kind, rel in {**arts, **term}.items():
            assert not Path(rel).is_absolute()
            with Image.open(out / rel) as img:  # the strip has its labels above and the legend below
                assert img.size[1] == 256 if kind != "strip" else img.size[1] > 256
    assert json.loads((out / "result.json").read_text())["cases"][0]["artifacts"]


def test_a_compile_error_is_a_graded_result_with_file_and_line():
    proc = run("grade", str(ROOT / "tests/fixtures/submissions/compile_error_vec4_to_vec3"), "--json")
    assert proc.returncode == 1
    r = json.loads(proc.stdout)
    assert r["errors"][0]["file"] == "phong.vert" and r["errors"][0]["line"] == 12
    assert all(c["status"] == "error" and c["points"] == 0 for c in r["cases"])


@pytest.mark.parametrize("content, expect, code", [
    (b"", "is empty", 2),
    (bytes(range(256)) * 40, "binary data", 2),
    (b"// \xe9t\xe9\nvoid main() { gl_FragColor = vec4(1.0) }\n", None, 1),  # latin-1 in a comment: graded
    # a letter GLSL cannot read, in code: the student's compile error, as the compiler would say it
    (b"void main() { float caf\xe9 = 1.0; }\n", "(U+00E9 LATIN SMALL LETTER E WITH ACUTE)", 1),
    (b"// x\n" * (10 * 1024 * 1024 // 5), "10.0 MB", 2),
    (b"void main() { gl_FragColor = vec4(1.0); }\x1b[2J\n", "control character", 2),
])
def test_bad_fragment_files_get_a_clear_message(tmp_path, content, expect, code):
    folder = copy_submission("correct_gl120", tmp_path / "s")
    (folder / "phong.frag").write_bytes(content)
    proc = run("grade", str(folder), "--json")
    r = json.loads(proc.stdout)
    if expect is None:  # decoded and handed to the compiler, which reports the missing semicolon
        assert proc.returncode == 1 and r["errors"][0]["kind"] == "compile"
        assert "not UTF-8" in r["environment"].get("notes", "")
        return
    assert proc.returncode == code
    assert r["errors"] and expect in r["errors"][0]["message"], r["errors"]
    assert all(c["status"] == "error" for c in r["cases"])


def test_a_missing_shader_names_the_expected_file(tmp_path):
    folder = copy_submission("correct_gl120", tmp_path / "s")
    (folder / "phong.frag").unlink()
    proc = run("grade", str(folder))
    assert proc.returncode == 2
    assert "no fragment shader found: expected a file named phong.frag" in proc.stdout


def test_a_nonexistent_folder_exits_2_with_a_message(tmp_path):
    proc = run("grade", str(tmp_path / "nope"))
    assert proc.returncode == 2 and "no such folder" in proc.stderr


def test_a_scene_typo_exits_2_naming_file_key_and_line(tmp_path):
    folder = edited_phong(tmp_path / "assignment", "01-sphere-front.yaml", "material:", "materail:")
    proc = run("grade", str(ROOT / "student_template"), "--assignment", str(folder))
    assert proc.returncode == 2
    assert "01-sphere-front.yaml line" in proc.stderr and "`materail`" in proc.stderr
    assert "did you mean `material`" in proc.stderr


def test_a_scene_with_a_wrong_type_exits_2(tmp_path):
    folder = edited_phong(tmp_path / "assignment", "02-sphere-offaxis-camera.yaml", "shininess: 24",
                          "shininess: [24]")
    proc = run("grade", str(ROOT / "student_template"), "--assignment", str(folder))
    assert proc.returncode == 2 and "`material.shininess`" in proc.stderr


def test_doctor_reports_the_renderer():
    proc = run("doctor")
    assert proc.returncode == 0
    assert "renderer" in proc.stdout and "ok: shadergrade can render here" in proc.stdout


@pytest.mark.parametrize("preset, expect", [(None, "1"), ("3", "3")])
def test_the_command_keeps_openblas_to_one_thread_unless_told_otherwise(preset, expect):
    # Its threads would spin on the core the render server needs; the setting only counts if it is
    # made before numpy is imported, so main() must find numpy not imported yet.
    probe = ("import os, sys\nfrom shadergrade import cli\n"
             "cli.main = lambda argv: print(os.environ.get('OPENBLAS_NUM_THREADS'), 'numpy' in sys.modules) or 0\n"
             "cli.run([])")
    env = {k: v for k, v in os.environ.items() if k != "OPENBLAS_NUM_THREADS"}
    if preset is not None:
        env["OPENBLAS_NUM_THREADS"] = preset
    proc = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True, env=env, timeout=60)
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.split() == [expect, "False"]


def test_grade_forks_its_render_server_before_the_heavy_imports():
    """The render server starts before numpy and the assignment's model are imported here, and
    what it imports leaves out the scene model (pydantic's annotations): each runs on its own core
    while the other imports, instead of one after the other. Not a timing: the modules each side
    holds when the fork happens."""
    probe = ("import sys\nfrom shadergrade.gl import server\nstart = server.RemoteGL.start\n"
             "def seen(self):\n"
             "    print('numpy' in sys.modules, 'shadergrade.scene' in sys.modules, flush=True)\n"
             "    return start(self)\n"
             "server.RemoteGL.start = seen\n"
             "from shadergrade.gl import context\n"
             "print('shadergrade.scene' in sys.modules)\n")
    proc = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True, timeout=60)
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.split() == ["False"]  # the GL module (the child's) without the scene model
    probe = probe.rsplit("from shadergrade.gl import context", 1)[0] + (
        "from shadergrade import cli\n"
        "cli.grade(submission=__import__('pathlib').Path(sys.argv[1]))\n")
    proc = subprocess.run([sys.executable, "-c", probe, str(SUBMISSIONS / "correct_gl120")], capture_output=True,
                          text=True, timeout=120)
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.split()[:2] == ["False", "False"]  # at the fork: neither numpy nor the scene model yet


def test_version_and_module_entry_point():
    proc = run("--version")
    assert proc.returncode == 0 and proc.stdout.startswith("shadergrade ")


def test_shaders_nested_in_single_folders_are_found_a_few_levels_down_only(tmp_path):
    from shadergrade.assignment import load_assignment
    from shadergrade.submission import load_submission

    files = load_assignment("phong").spec.files
    shallow = tmp_path / "a" / "upload" / "inner"
    shutil.copytree(SUBMISSIONS / "correct_gl120", shallow)
    assert load_submission(tmp_path / "a", files).complete
    deep = tmp_path / "b" / "1" / "2" / "3" / "4"
    shutil.copytree(SUBMISSIONS / "correct_gl120", deep)
    sub = load_submission(tmp_path / "b", files)
    assert not sub.complete and "no vertex shader found" in sub.problems[0].message


@pytest.mark.subprocess
def test_the_readmes_sample_output_is_what_its_command_prints(tmp_path):
    """The README's Quick start shows the first command's table: every line of it (a line ending in
    `...` up to there; a line of `...` alone skips rows) is in what that command prints."""
    readme = (ROOT / "README.md").read_text(encoding="utf-8")
    block = readme.split("The first prints a table like this", 1)[1].split("```\n", 2)[1]
    proc = run("grade", "student_template", "--out", str(tmp_path / "grade-out"), cwd=ROOT)
    assert proc.returncode == 1
    printed = proc.stdout.splitlines()
    for line in block.splitlines():
        if line == "...":
            continue
        if line.endswith("..."):
            assert any(p.startswith(line.removesuffix("...")) for p in printed), line
        else:
            assert line in printed, line
