"""Grading where courses grade: check, GitHub Actions, GitHub Classroom, JUnit, Gradescope.

Each output is produced by running the real command with the platform's variables set, then
parsed the way the platform would read it.
"""

from __future__ import annotations

import base64
import json
import os
import re
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ET
import zipfile
from pathlib import Path

import numpy as np
import pytest
import yaml

from conftest import ROOT, SUBMISSIONS, actions_env, edited_phong, student_repo
from conftest import cli as run
from shadergrade.report import points

pytestmark = pytest.mark.usefixtures("session")


def classroom(tmp_path: Path) -> dict:
    [line] = [x for x in (tmp_path / "output.txt").read_text().splitlines() if x.startswith("result=")]
    return json.loads(base64.b64decode(line.removeprefix("result=")))


def test_check_on_actions_writes_annotations_summary_and_classroom_result(tmp_path):
    repo = student_repo(tmp_path)
    proc = run("check", "--junit", str(tmp_path / "junit.xml"), cwd=repo, env=actions_env(tmp_path, repo))
    assert proc.returncode == 1  # the template is below the passing score: the job fails
    warnings = [x for x in proc.stdout.splitlines() if x.startswith("::warning ")]
    assert any(x.startswith("::warning file=phong.frag,line=16,") and "specularColor" in x for x in warnings)
    assert any(x.startswith("::error title=shadergrade::") for x in proc.stdout.splitlines())
    summary = (tmp_path / "summary.md").read_text()
    assert "| 01-sphere-front |" in summary and "specular term missing" in summary
    assert "Specular term missing" in summary and "**Total:" in summary
    result = classroom(tmp_path)  # read as the Classroom reporter reads it: tests/test_classroom.py
    assert result["version"] == 1 and result["status"] == "fail" and 0.3 < result["max_score"] / 80 < 0.8
    assert len(result["tests"]) == 8 and all(t["status"] == "pass" for t in result["tests"])
    assert any(t["score"] != int(t["score"]) for t in result["tests"])  # fractional


def test_a_compile_error_is_annotated_on_its_line_and_carried_into_junit(tmp_path):
    repo = student_repo(tmp_path, "compile_error_vec4_to_vec3")
    proc = run("check", "--junit", str(tmp_path / "junit.xml"), cwd=repo, env=actions_env(tmp_path, repo))
    assert proc.returncode == 1
    errors = [x for x in proc.stdout.splitlines() if x.startswith("::error file=")]
    assert errors and errors[0].startswith("::error file=phong.vert,line=12,title=shadergrade%3A compile::")
    assert "vec4" in errors[0]
    suite = ET.parse(tmp_path / "junit.xml").getroot()
    cases = suite.findall("testcase")
    assert suite.get("errors") == "8" and len(cases) == 8
    assert cases[0].get("file") == "phong.vert" and cases[0].get("line") == "12"
    assert "phong.vert:12" in cases[0].find("error").text
    assert classroom(tmp_path)["status"] == "error"


def test_junit_has_a_testcase_per_scene_with_the_reason(tmp_path):
    repo = student_repo(tmp_path, "reflect_sign_flipped")
    run("check", "--junit", str(tmp_path / "j.xml"), cwd=repo)
    suite = ET.parse(tmp_path / "j.xml").getroot()
    assert suite.get("name") == "shadergrade.phong" and suite.get("tests") == "8"
    failure = suite.find("testcase/failure")
    assert failure is not None and "specular term wrong" in failure.get("message")
    assert "reflect() with the wrong sign" in failure.text


def test_gradescope_results_have_a_test_per_scene_and_term(tmp_path):
    out = tmp_path / "results.json"
    proc = run("grade", str(SUBMISSIONS / "correct_gl120"), "--format", "gradescope", "--output", str(out),
               cwd=tmp_path)
    assert proc.returncode == 0
    r = json.loads(out.read_text())
    assert r["score"] == 80 and r["execution_time"] >= 0 and r["output_format"] == "md"
    scenes = [t for t in r["tests"] if t["max_score"] > 0]
    terms = [t for t in r["tests"] if t["name"].endswith(" term")]
    assert len(scenes) == 8 and len(terms) == 24
    assert all(t["status"] == "passed" and t["score"] == t["max_score"] for t in scenes)
    assert {"name", "score", "max_score", "status", "output", "visibility"} <= set(scenes[0])


def test_gradescope_gives_a_timeout_zero_and_a_message(tmp_path):
    folder = tmp_path / "assignment"
    (folder / "scenes").mkdir(parents=True)
    shutil.copy(ROOT / "cases/phong/scenes/01-sphere-front.yaml", folder / "scenes")
    shutil.copy(ROOT / "cases/phong/scenes/08-flat-cube.yaml", folder / "scenes")
    text = (ROOT / "cases/phong/assignment.yaml").read_text()
    text = text.replace('scenes: "scenes/*.yaml"', 'scenes: "scenes/*.yaml"\ncase_timeout_s: 0.5')  # short: a loop
    (folder / "assignment.yaml").write_text(text)
    out = tmp_path / "results.json"
    run("grade", str(SUBMISSIONS / "infinite_loop"), "--assignment", str(folder), "--format", "gradescope",
        "--output", str(out), cwd=tmp_path)
    r = json.loads(out.read_text())
    assert r["score"] == 0
    scenes = [t for t in r["tests"] if t["max_score"] > 0]
    assert all(t["status"] == "failed" and t["score"] == 0 for t in scenes)
    assert "stopped after 0.5 s" in scenes[0]["output"]


def test_gradescope_build_makes_a_zip_whose_run_autograder_grades_a_submission(tmp_path):
    zip_path = tmp_path / "autograder.zip"
    proc = run("gradescope", "build", "--assignment", "gouraud-diffuse", "--output", str(zip_path),
               "--hidden-tests", "hidden", "--total", "after_due_date", cwd=tmp_path)
    assert proc.returncode == 0, proc.stderr
    refused = run("gradescope", "build", "--assignment", "gouraud-diffuse", "--output", str(tmp_path / "no.zip"),
                  "--total", "visible", cwd=tmp_path)
    assert refused.returncode == 2 and "cannot be visible while the hidden scenes' tests are after_due_date" in \
        refused.stderr and not (tmp_path / "no.zip").exists()
    root = tmp_path / "autograder"  # laid out like Gradescope's /autograder
    with zipfile.ZipFile(zip_path) as z:
        names = set(z.namelist())
        assert {"setup.sh", "run_autograder"} <= names and any(n.endswith(".whl") for n in names)
        z.extractall(root / "source")
    setup = (root / "source" / "setup.sh").read_text()
    flags = "--gradescope-hidden hidden --gradescope-total after_due_date"
    assert flags in (root / "source/run_autograder").read_text()
    assert "libegl-mesa0" in setup and "pip install -q /autograder/source/shadergrade-" in setup
    assert "http" not in setup  # nothing of ours is downloaded
    (root / "submission" / "my-upload").mkdir(parents=True)  # an uploaded folder, as students do
    for f in (SUBMISSIONS / "lecture_gouraud_diffuse").iterdir():
        shutil.copy(f, root / "submission" / "my-upload" / f.name)
    shim = tmp_path / "shadergrade"
    shim.write_text(f"#!/bin/sh\nexec {sys.executable} -m shadergrade \"$@\"\n")
    shim.chmod(0o755)
    script = root / "source" / "run_autograder"
    script.chmod(0o755)
    done = subprocess.run([str(script)], env={**os.environ, "AUTOGRADER_ROOT": str(root), "SHADERGRADE": str(shim)},
                          capture_output=True, text=True, timeout=300, cwd=ROOT)
    assert done.returncode == 0, done.stderr
    r = json.loads((root / "results" / "results.json").read_text())
    scenes = [t for t in r["tests"] if t["max_score"] > 0]
    assert len(scenes) == 7 and r["score"] == sum(t["max_score"] for t in scenes) == 70
    assert all(t["visibility"] == "visible" and t["status"] == "passed" for t in scenes)
    # and when the grader cannot even start, run_autograder still leaves a results.json
    broken = subprocess.run([str(script)], env={**os.environ, "AUTOGRADER_ROOT": str(root),
                                                 "SHADERGRADE": str(tmp_path / "missing")},
                            capture_output=True, text=True, timeout=60)
    assert broken.returncode == 0
    fallback = json.loads((root / "results" / "results.json").read_text())
    assert fallback["score"] == 0 and "could not grade" in fallback["output"]


def test_the_gradescope_image_grades_the_template_once_so_a_submission_renders_no_reference(tmp_path):
    """setup.sh's warm-up (the lines from WARM-UP on, as the zip holds them, with this machine's
    shadergrade for the image's) fills the image's cache: run_autograder then grades a correct
    submission from it, rendering no reference frame, with the result a cold grade gives."""
    zip_path = tmp_path / "autograder.zip"
    assert run("gradescope", "build", "--assignment", "phong", "--output", str(zip_path), cwd=tmp_path).returncode == 0
    root = tmp_path / "autograder"
    with zipfile.ZipFile(zip_path) as z:
        z.extractall(root / "source")
    setup = (root / "source" / "setup.sh").read_text()
    warm_up = setup[setup.index("# WARM-UP"):]
    assert "--assignment phong --software" in warm_up
    shim = tmp_path / "shadergrade"
    shim.write_text(f"#!/bin/sh\nexec {sys.executable} -m shadergrade \"$@\"\n")
    shim.chmod(0o755)
    warm_up = warm_up.replace("/autograder/venv/bin/shadergrade", str(shim)).replace(
        "/autograder/venv/bin/python", sys.executable)
    image_cache, cold_cache = tmp_path / "image-cache", tmp_path / "cold-cache"
    done = subprocess.run(["bash", "-euo", "pipefail", "-c", warm_up], env={**os.environ,
                          "SHADERGRADE_CACHE": str(image_cache)}, capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    frames = sorted(image_cache.rglob("*.frame"))
    assert len(frames) > 30  # the references' full and term renders, and the template's mistakes
    shutil.copytree(SUBMISSIONS / "correct_gl120", root / "submission")
    script = root / "source" / "run_autograder"
    script.chmod(0o755)
    results = []
    for cache in (image_cache, cold_cache):
        graded = subprocess.run([str(script)], env={**os.environ, "AUTOGRADER_ROOT": str(root),
                                                     "SHADERGRADE": str(shim), "SHADERGRADE_CACHE": str(cache)},
                                capture_output=True, text=True, timeout=300)
        assert graded.returncode == 0, graded.stderr
        r = json.loads((root / "results" / "results.json").read_text())
        results.append([(t["name"], t["score"], t["status"]) for t in r["tests"]] + [r["score"]])
    assert sorted(image_cache.rglob("*.frame")) == frames  # nothing rendered: all of it was in the image
    assert results[0] == results[1] and results[0][-1] == 80  # as graded from a cold cache


def test_hidden_scenes_show_students_only_hidden_n_points_on_every_channel(tmp_path):
    folder = edited_phong(tmp_path / "assignment", "02-sphere-offaxis-camera.yaml", "points: 10",
                          "points: 10\nhidden: true")
    scene = folder / "scenes" / "05-torus-light-behind.yaml"
    scene.write_text(scene.read_text().replace("points: 10", "points: 10\nhidden: true"))
    secret = ("02-sphere", "05-torus")
    told = "hidden: 20 points (2 scenes)"
    repo = student_repo(tmp_path, "reflect_sign_flipped")
    junit = tmp_path / "junit.xml"
    proc = run("check", "--junit", str(junit), cwd=repo,
               env={**actions_env(tmp_path, repo), "SHADERGRADE_ASSIGNMENT": str(folder)})  # pinned by the workflow
    summary = (tmp_path / "summary.md").read_text()
    classroom_json = json.dumps(classroom(tmp_path)) + (tmp_path / "output.txt").read_text()
    shown_summary = re.sub(r"\\(.)", r"\1", summary)  # as Markdown shows it: escapes read as the character
    for channel, text in (("terminal", proc.stdout), ("summary", shown_summary), ("junit", junit.read_text())):
        assert not any(s in text for s in secret), channel
        assert told in text, channel
    [row] = [x for x in proc.stdout.splitlines() if x.startswith("hidden ")]
    assert not any(w in row for w in ("pass", "fail", "partial", "%")), row  # no status, match or points earned
    assert "| hidden | — | — | — | hidden: 20 points (2 scenes) |" in shown_summary
    assert ET.parse(junit).getroot().find("testcase[@name='hidden']/skipped") is not None
    runners = {k: json.loads(base64.b64decode(v)) for k, v in
               (x.split("=", 1) for x in (tmp_path / "output.txt").read_text().splitlines())}
    [earned] = [t for t in runners["result"]["tests"] if "hidden" in t["name"]]
    [missed] = [t for t in runners["missed"]["tests"] if "hidden" in t["name"]]
    got = float(re.fullmatch(r"hidden scenes: ([\d.]+) of 20 points", earned["name"]).group(1))
    lost = float(re.fullmatch(r"hidden scenes: ([\d.]+) of 20 points missed", missed["name"]).group(1))
    assert abs(got + lost - 20) < 0.011 and abs(earned["score"] - got) < 0.006 and missed["score"] == 0
    assert not any(s in json.dumps(runners) for s in secret) and classroom_json

    out = tmp_path / "student-out"
    r = json.loads(run("grade", str(repo), "--assignment", str(folder), "--student", "--json", "--out", str(out),
                       cwd=tmp_path).stdout)
    [hidden] = [c for c in r["cases"] if c["hidden"]]
    assert (hidden["id"], hidden["status"], hidden["max_points"], hidden["reason"]) == ("hidden", "hidden", 20, told)
    assert hidden["messages"] == [] and hidden["diagnosis"] == [] and hidden["terms"] == {}
    assert hidden["artifacts"] == {} and not list(out.glob("02-*")) and not list(out.glob("05-*"))
    assert not any(s in json.dumps(r) for s in secret)
    assert r["points"] == round(sum(c["points"] for c in r["cases"]), 4)  # the total still holds them

    gs = tmp_path / "results.json"
    run("grade", str(repo), "--assignment", str(folder), "--student", "--format", "gradescope", "--output", str(gs),
        cwd=tmp_path)
    g = json.loads(gs.read_text())
    hidden_tests = [t for t in g["tests"] if t["name"].startswith(secret) and t["max_score"]]
    # shown after the due date, which withholds the total until then (test_gradescope_visibility)
    assert len(hidden_tests) == 2 and all(t["visibility"] == "after_due_date" for t in hidden_tests)
    assert f"/{points(r['max_points'])} points" not in g["output"] and "shown after the due date" in g["output"]
    assert not any(s in g["output"] for s in secret) and told in re.sub(r"\\(.)", r"\1", g["output"])

    instructor = json.loads(run("grade", str(repo), "--assignment", str(folder), "--json", cwd=tmp_path).stdout)
    assert any(c["id"] == "02-sphere-offaxis-camera" and c["messages"] for c in instructor["cases"])


def test_student_text_is_escaped_in_the_summary_and_annotations():
    from shadergrade.glsl import SourceProblem
    from shadergrade.report import github
    from shadergrade.results import GradeResult

    evil = "<script>alert(1)</script> | x\n::error::injected"
    result = GradeResult(assignment="phong", submission="s", cases=(), errors=(SourceProblem("a<b>.frag", 3, evil,
                         "compile"),), warnings=(), bindings=(), passing_score=0.8, environment={})
    summary = github.summary(result)
    assert "<script>" not in summary and "&lt;script&gt;" in summary and "\\|" in summary
    [annotation, _] = github.annotations(result, folder=Path("/r"), workspace=Path("/r"))
    assert "\n" not in annotation and "%0A::error::injected" in annotation


def test_the_template_workflow_runs_the_check_and_reports_to_classroom():
    wf = yaml.safe_load((ROOT / "student_template/.github/workflows/classroom.yml").read_text())
    steps = wf["jobs"]["run-autograding-tests"]["steps"]
    runs = " ".join(s.get("run", "") for s in steps)
    assert "libegl-mesa0" in runs and "shadergrade check" in runs
    check = next(s for s in steps if s.get("id") == "shadergrade")
    reporter = next(s for s in steps if "autograding-grading-reporter" in s.get("uses", ""))
    assert reporter["with"]["runners"] == "shadergrade,missed"  # the two runners of report/classroom.py
    assert reporter["env"]["SHADERGRADE_RESULTS"] == "${{ steps.%s.outputs.result }}" % check["id"]
    assert reporter["env"]["MISSED_RESULTS"] == "${{ steps.%s.outputs.missed }}" % check["id"]
    # the pictures: written by check, uploaded whatever the verdict, linked from the job summary
    folder = check["run"].split("--out ")[1].split()[0]
    upload = next(s for s in steps if s.get("uses", "").startswith("actions/upload-artifact@v4"))
    assert upload["if"] == "always()" and f"{folder}/" in upload["with"]["path"]
    link = next(s for s in steps if "GITHUB_STEP_SUMMARY" in s.get("run", ""))
    assert link["env"]["URL"] == "${{ steps.%s.outputs.artifact-url }}" % upload["id"]
    assert f"{folder}/index.html" in link["run"] and "${{" not in link["run"]  # no expression in the script
    assert (ROOT / "student_template/shadergrade.yaml").read_text().strip().endswith("assignment: phong")
    # the workflow, not the student's own file, names the assignment (docs/ci.md, "What an instructor must pin")
    assert wf["jobs"]["run-autograding-tests"]["env"]["SHADERGRADE_ASSIGNMENT"] == "phong"


def test_gradescope_tests_carry_the_pictures_inline_and_their_words_escaped(tmp_path):
    """Gradescope shows a test's `output` as HTML with `output_format: html` (autograder
    specification, "output_format"); files in /autograder/results are not served to the page, so
    the pictures are PNG data URIs (gradescope/autograder_samples discussion 108)."""
    import html as html_lib
    import re as re_lib

    from shadergrade.report import gradescope
    from shadergrade.results import CaseResult, GradeResult, Status, phrase

    evil = CaseResult(id="a", title="", status=Status.PARTIAL, points=5, max_points=10, match_fraction=0.5,
                      why=phrase("no-parameters", names=("<script>alert(1)</script>",)))
    result = GradeResult(assignment="phong", submission="s", cases=(evil,), errors=(), warnings=(), bindings=(),
                         passing_score=0.8, environment={})
    pics = {"a": {k: np.zeros((256, 256, 3), np.uint8) for k in ("student", "reference", "diff")}}
    [test] = gradescope.results(result, images=pics)["tests"]
    assert test["output_format"] == "html"
    tags = re_lib.findall(r"<(\w+)", test["output"])
    assert set(tags) <= {"p", "strong", "ul", "li", "div", "figure", "img", "figcaption", "small"}, tags
    srcs = re_lib.findall(r'<img src="([^"]+)"', test["output"])
    assert len(srcs) == 3 and all(s.startswith("data:image/png;base64,") for s in srcs)
    assert "&lt;script&gt;" in test["output"] and "<script" not in test["output"]
    assert "alert(1)" in html_lib.unescape(test["output"])

    out = tmp_path / "results.json"
    run("grade", str(SUBMISSIONS / "reflect_sign_flipped"), "--format", "gradescope", "--output", str(out),
        cwd=tmp_path)
    scenes = [t for t in json.loads(out.read_text())["tests"] if t["max_score"] > 0]
    # three pictures a scene, and three more for each term check that cost points (that term alone)
    assert all(t["output_format"] == "html" and t["output"].count("data:image/png;base64,") ==
               3 * (1 + t["output"].count("term alone, which cost points")) for t in scenes)
    assert any("The specular term alone, which cost points" in t["output"] for t in scenes)
    assert out.stat().st_size < 1_000_000  # thumbnails: the whole file stays small
