"""Hidden stays hidden (issue 23, point 4): in the student view, on every channel, nothing depends
on what a submission does on a hidden scene beyond "hidden: N points" and the total.

Each hostile submission is the correct one with a trap on the hidden scene alone (it tells the
scene by a light position no visible scene uses): magenta there, an endless loop, NaN, discard.
All of them earn nothing on the hidden scene, so every student-facing output of every one of
them must be the same, byte for byte: the terminal of `check`, its JSON, JUnit, the job summary,
the Classroom results, Gradescope's visible output and visible tests.
"""

from __future__ import annotations

import base64
import json
import shutil

import pytest

from conftest import SUBMISSIONS, actions_env, cli, edited_phong, student_repo

pytestmark = pytest.mark.usefixtures("session")

SECRET_X = "1.4321"  # the hidden scene's light, x
ON_HIDDEN = f"(abs(lightPosition.x - {SECRET_X}) < 0.0001)"
TRAPS = {
    "magenta": f"if {ON_HIDDEN} gl_FragColor = vec4(1.0, 0.0, 1.0, 1.0);",
    "endless": ("float k = 1.0;\n    while (" + ON_HIDDEN + " && k > 0.0) { k = k * 1.0000001 + 1.0; }\n"
                "    gl_FragColor *= min(k, 1.0);"),
    "nan": f"float z = ka * 0.0; if {ON_HIDDEN} gl_FragColor = vec4(z / z);",
    "discard": f"if {ON_HIDDEN} discard;",
}


def course(tmp_path):
    folder = edited_phong(tmp_path / "course", "05-torus-light-behind.yaml", "points: 10", "points: 10\nhidden: true")
    # the endless trap waits for its scene's limit, twice (the retry): a short one keeps the test
    # short, and stays far above what a Phong scene takes (10-40 ms)
    yaml = folder / "assignment.yaml"
    yaml.write_text(yaml.read_text() + "case_timeout_s: 0.5\n")
    scene = folder / "scenes" / "05-torus-light-behind.yaml"
    text = scene.read_text().replace("position: [1.5, -1.0, -2.0, 1]", f"position: [{SECRET_X}, -1.0, -2.0, 1]")
    scene.write_text(text)
    return folder


def trapped(tmp_path, name: str, trap: str):
    repo = student_repo(tmp_path / name, "correct_gl120")
    frag = repo / "phong.frag"
    text = frag.read_text().replace("uniform vec4 lightColor;", "uniform vec4 lightColor;\nuniform vec4 lightPosition;")
    end = text.rstrip().rfind("}")
    frag.write_text(f"{text[:end]}    {trap}\n}}\n")
    return repo


def student_outputs(tmp_path, repo, folder) -> dict[str, str]:
    """Every student-facing output of `check` (on Actions) and of Gradescope, as text."""
    run_dir = tmp_path / f"run-{repo.parent.name}"
    run_dir.mkdir()
    env = {**actions_env(run_dir, repo), "SHADERGRADE_ASSIGNMENT": str(folder)}
    junit = run_dir / "junit.xml"
    proc = cli("check", "--junit", str(junit), cwd=repo, env=env)
    json_view = cli("check", "--format", "json", cwd=repo, env={"SHADERGRADE_ASSIGNMENT": str(folder)}).stdout
    gs = run_dir / "results.json"
    cli("grade", str(repo), "--assignment", str(folder), "--format", "gradescope", "--output", str(gs), cwd=run_dir)
    g = json.loads(gs.read_text())
    outputs = {"terminal": proc.stdout + proc.stderr, "exit": str(proc.returncode), "json": json_view,
               "junit": junit.read_text(), "summary": (run_dir / "summary.md").read_text(),
               "gradescope": json.dumps({"output": g["output"], "execution_time": g["execution_time"],
                                         "tests": [t for t in g["tests"] if t["visibility"] == "visible"]},
                                        indent=1)}
    for line in (run_dir / "output.txt").read_text().splitlines():  # the Classroom runners' results
        name, value = line.split("=", 1)
        outputs[f"classroom-{name}"] = json.dumps(json.loads(base64.b64decode(value)), indent=1)
    return outputs


def test_what_a_submission_does_on_a_hidden_scene_changes_nothing_a_student_sees(tmp_path):
    folder = course(tmp_path)
    seen = {name: student_outputs(tmp_path, trapped(tmp_path, name, trap), folder) for name, trap in TRAPS.items()}
    first, *others = TRAPS
    for other in others:
        for channel, text in seen[first].items():
            assert seen[other][channel] == text, (first, other, channel)
    for channel, text in seen[first].items():
        assert "05-torus" not in text and SECRET_X not in text, channel
    student = json.loads(seen[first]["json"])
    hidden = [c for c in student["cases"] if c["hidden"]]
    assert [(c["id"], c["points"], c["reason"]) for c in hidden] == [("hidden", 0, "hidden: 10 points")]
    assert all(c["status"] == "pass" for c in student["cases"] if not c["hidden"])  # the visible ones, all graded

    # the instructor sees what happened where
    instructor = {}
    for name in TRAPS:
        r = json.loads(cli("grade", str(tmp_path / name / "repo"), "--assignment", str(folder), "--json",
                           cwd=tmp_path).stdout)
        instructor[name] = {c["id"]: c for c in r["cases"]}["05-torus-light-behind"]
    assert instructor["endless"]["error_kind"] == "timeout" and instructor["magenta"]["status"] == "fail"
    assert "NaN" in instructor["nan"]["reason"] and "nothing is drawn" in instructor["discard"]["reason"]


def test_an_honest_submission_differs_only_by_the_points_it_earns_on_the_hidden_scene(tmp_path):
    folder = course(tmp_path)
    honest = student_repo(tmp_path / "honest", "correct_gl120")
    trap = trapped(tmp_path, "magenta", TRAPS["magenta"])
    view = {k: json.loads(cli("check", "--format", "json", cwd=r, env={"SHADERGRADE_ASSIGNMENT": str(folder)}).stdout)
            for k, r in (("honest", honest), ("magenta", trap))}
    cases = {k: [c for c in v["cases"] if not c["hidden"]] for k, v in view.items()}
    assert json.dumps(cases["honest"]) == json.dumps(cases["magenta"])
    assert [c["points"] for c in view["honest"]["cases"] if c["hidden"]] == [10]


def test_a_hidden_scene_is_drawn_after_every_visible_one(tmp_path):
    """A hang there cannot cost a visible scene: the visible ones are done before it starts."""
    folder = edited_phong(tmp_path / "course", "01-sphere-front.yaml", "points: 10", "points: 10\nhidden: true")
    yaml = folder / "assignment.yaml"
    yaml.write_text(yaml.read_text() + "case_timeout_s: 0.5\n")  # the loop's wait, short (see course())
    repo = student_repo(tmp_path, "endless_loop")
    shutil.copy(SUBMISSIONS / "endless_loop" / "phong.frag", repo / "phong.frag")
    r = json.loads(cli("grade", str(repo), "--assignment", str(folder), "--json", cwd=tmp_path).stdout)
    by_id = {c["id"]: c for c in r["cases"]}
    assert [c["id"] for c in r["cases"]][0] == "01-sphere-front"  # results keep the assignment's order
    first_visible = by_id["02-sphere-offaxis-camera"]
    assert first_visible["error_kind"] == "timeout" and "02-sphere" in first_visible["reason"]
    assert "not graded" in by_id["01-sphere-front"]["reason"]  # the hidden one, after all the others
