"""GitHub Classroom reads `check`'s results the way its reporter's code reads them.

`reporter` below is a port of classroom-resources/autograding-grading-reporter at tag v1
(dist/main.js, built from src/ of the same commit), rule by rule:
- src/main.js: `runners` is split at ","; each runner's results are the environment variable
  `${runner.trim().toUpperCase()}_RESULTS`, base64-decoded and JSON.parse'd (a missing variable
  throws, an empty one is "Unexpected end of JSON input"). The job fails ("Some tests failed.")
  when any runner's `status` is "fail", or ("Some tests errored.") "error".
- src/console-results.js: a test with status "pass" prints `✅ {name}`, one with "error" prints
  `Error: {message || "Failed to run test '{name}'"}`, any other `❌ {name}`; pass and fail add
  ` - line {line_no}` whenever `line_no !== 0` (so a missing line_no prints "line undefined");
  then `Test code:\n{test_code}` when test_code is truthy. After a runner's tests, when its
  max_score !== 0: `Total points for {runner}: {score.toFixed(2)}/{max_score}`.
- src/helpers/test-helpers.js, getTestScore: a runner's score is
  (tests with status "pass" / tests) x (max_score || 0): test scores are not read here.
- src/aggregate-results.js: a table of (runner, score, max_score) and a row
  `Total: ${sum of scores} ${sum of max_scores}`.
- src/notify-classroom.js: for each runner with a truthy max_score, maxPoints += max_score and
  totalPoints += each test's score; if maxPoints, the notice `Points ${totalPoints}/${maxPoints}`
  (title "Autograding complete"): the grade Classroom records.
JavaScript's number formatting is ported as `js` (shortest round trip, integers without ".0")
and `to_fixed` (the exact value rounded half up, as Number.prototype.toFixed does).
"""

from __future__ import annotations

import base64
import json
import math
import re
from decimal import ROUND_HALF_UP, Decimal
from typing import Any

import pytest
import yaml

from conftest import ROOT, actions_env, edited_phong, student_repo
from conftest import cli as run
from shadergrade.report.classroom import _completing, _exact_sum
from shadergrade.report.classroom import results as classroom_results

pytestmark = pytest.mark.usefixtures("session")

UNDEFINED = object()


def js(x: Any) -> str:
    if x is UNDEFINED:
        return "undefined"
    if isinstance(x, float) and math.isnan(x):
        return "NaN"
    if isinstance(x, (int, float)) and not isinstance(x, bool) and float(x).is_integer() and abs(x) < 1e21:
        return str(int(x))
    return str(x) if isinstance(x, str) else repr(x)


def to_fixed(x: float, digits: int = 2) -> str:
    return str(Decimal(x).quantize(Decimal(1).scaleb(-digits), rounding=ROUND_HALF_UP))


def reporter(runners: str, env: dict[str, str]) -> dict[str, Any]:
    """What the reporter prints, the grade it records and whether it fails the job."""
    loaded = []
    for runner in runners.split(","):
        encoded = env.get(f"{runner.strip().upper()}_RESULTS")
        if encoded is None:
            raise TypeError("The first argument must be of type string")  # Buffer.from(undefined)
        text = base64.b64decode(encoded).decode()
        if not text:
            raise ValueError("Unexpected end of JSON input")
        loaded.append((runner, json.loads(text)))
    lines: list[str] = []
    table = []
    for runner, results in loaded:
        lines.append(f"🔄 Processing: {runner}")
        for t in results["tests"]:
            line = "" if t.get("line_no", UNDEFINED) == 0 else f" - line {js(t.get('line_no', UNDEFINED))}"
            if t["status"] == "pass":
                lines.append(f"✅ {js(t.get('name', UNDEFINED))}{line}")
            elif t["status"] == "error":
                lines.append(f"Error: {t.get('message') or 'Failed to run test ' + repr(t.get('name'))}")
            else:
                lines.append(f"❌ {js(t.get('name', UNDEFINED))}{line}")
            if t.get("test_code"):
                lines.append(f"Test code:\n{t['test_code']}")
        most = results.get("max_score") or 0
        passed = sum(t["status"] == "pass" for t in results["tests"])
        score = passed / len(results["tests"]) * most if results["tests"] else math.nan
        if most != 0:
            lines.append(f"Total points for {runner}: {to_fixed(score)}/{js(most)}")
        table.append((runner, score, most))
    total = 0.0
    for _, score, _ in table:
        total += score
    most_total = 0.0
    for _, _, most in table:
        most_total += most
    lines.append(f"Total: {js(total)} {js(most_total)}")
    points, max_points = 0.0, 0.0
    for _, results in loaded:
        if not results.get("max_score"):
            continue
        max_points += results["max_score"]
        for t in results["tests"]:
            points += t.get("score", math.nan)
    notice = f"Points {js(points)}/{js(max_points)}" if max_points else None
    failed = any(r["status"] == "fail" for _, r in loaded) or any(r["status"] == "error" for _, r in loaded)
    return {"console": "\n".join(lines), "notice": notice, "failed": failed, "results": dict(loaded)}


def workflow_reporter_step() -> tuple[str, dict[str, str]]:
    """The template workflow's reporter step: its `runners` and its env, as step-output names."""
    workflow = yaml.safe_load((ROOT / "student_template/.github/workflows/classroom.yml").read_text())
    [step] = [s for s in workflow["jobs"]["run-autograding-tests"]["steps"]
              if s.get("uses", "").startswith("classroom-resources/autograding-grading-reporter@")]
    outputs = {}
    for var, value in step["env"].items():
        m = re.fullmatch(r"\$\{\{ steps\.shadergrade\.outputs\.(\w+) \}\}", value)
        assert m, value
        outputs[var] = m.group(1)
    return step["with"]["runners"], outputs


def classroom_sees(tmp_path, repo, env_extra: dict[str, str] | None = None):
    env = {**actions_env(tmp_path, repo), **(env_extra or {})}
    proc = run("check", cwd=repo, env=env)
    written = dict(line.split("=", 1) for line in (tmp_path / "output.txt").read_text().splitlines())
    runners, wiring = workflow_reporter_step()
    seen = reporter(runners, {var: written[name] for var, name in wiring.items()})
    return proc, seen


def our_points(repo, env: dict[str, str] | None = None) -> tuple[float, float]:
    r = json.loads(run("check", "--format", "json", cwd=repo, env=env).stdout)
    # the sum to the cases' own 4 decimals: the reporter's totals are made exact the same way
    return round(sum(c["points"] for c in r["cases"]), 4), sum(c["max_points"] for c in r["cases"])


TEST_FIELDS = {"name": str, "status": str, "score": (int, float), "message": str, "test_code": str,
               "filename": str, "line_no": int, "duration": int}  # autograding-command-grader's generateResult


def assert_fields(seen) -> None:
    for results in seen["results"].values():
        assert results["version"] == 1 and results["tests"]
        for t in results["tests"]:
            assert set(t) == set(TEST_FIELDS), t
            assert all(isinstance(t[k], kind) for k, kind in TEST_FIELDS.items()), t
            assert t["status"] in ("pass", "fail", "error")
    assert "undefined" not in seen["console"] and "NaN" not in seen["console"]


def test_partial_credit_totals_read_as_our_points_everywhere_the_reporter_shows_them(tmp_path):
    repo = student_repo(tmp_path)  # the template: ambient and diffuse, no specular
    proc, seen = classroom_sees(tmp_path, repo)
    points, most = our_points(repo)
    assert proc.returncode == 1 and seen["failed"]  # below the passing score: red, like check
    assert_fields(seen)
    assert 0 < points < most == 80
    console = seen["console"]
    shown = round(points, 2)  # to the hundredth, as the terminal says it: 48, not 48.0028 (issue 28)
    assert f"Total points for shadergrade: {to_fixed(shown)}/{js(shown)}" in console
    assert f"Total: {js(shown)} {js(most)}" in console and "48.0028" not in console
    assert seen["notice"] == f"Points {js(shown)}/80"
    # partial credit as partial credit: earned and missed, with the reason
    assert re.search(r"✅ 01-sphere-front: 7\.\d+/10 points", console)
    assert re.search(r"❌ 01-sphere-front: 2\.\d+ of 10 points missed\nTest code:\nspecular term missing", console)


def test_full_marks_pass_the_job_with_nothing_missed(tmp_path):
    repo = student_repo(tmp_path, "correct_gl120")
    proc, seen = classroom_sees(tmp_path, repo)
    assert proc.returncode == 0 and not seen["failed"]
    assert_fields(seen)
    assert seen["notice"] == "Points 80/80" and "✅ nothing missed" in seen["console"]
    assert "Total points for shadergrade: 80.00/80" in seen["console"]


def test_passing_but_not_perfect_is_green(tmp_path):
    repo = student_repo(tmp_path, "blinn_instead_of_phong")
    proc, seen = classroom_sees(tmp_path, repo)
    points, most = our_points(repo)
    assert proc.returncode == (0 if points / most >= 0.8 else 1)
    assert seen["failed"] == (proc.returncode != 0)
    assert seen["notice"] == f"Points {js(round(points, 2))}/80"


def test_a_compile_error_is_an_error_at_its_file_and_line_and_zero_points(tmp_path):
    repo = student_repo(tmp_path, "compile_error_vec4_to_vec3")
    proc, seen = classroom_sees(tmp_path, repo)
    assert proc.returncode == 1 and seen["failed"]
    assert_fields(seen)
    [error] = [t for t in seen["results"]["missed"]["tests"] if t["status"] == "error"]
    assert (error["filename"], error["line_no"]) == ("phong.vert", 12)
    assert "Error: phong.vert:12: " in seen["console"] and "vec4" in seen["console"]
    assert seen["notice"] == "Points 0/80"


@pytest.mark.parametrize("why", ["no shadergrade.yaml", "no GL"])
def test_when_check_cannot_grade_classroom_still_gets_a_result_a_summary_and_an_annotation(tmp_path, why):
    repo = student_repo(tmp_path)
    env = {}
    if why == "no shadergrade.yaml":
        (repo / "shadergrade.yaml").unlink()
    else:
        env = {"__EGL_VENDOR_LIBRARY_FILENAMES": str(tmp_path / "none.json")}  # EGL finds no driver
    proc, seen = classroom_sees(tmp_path, repo, env)
    assert proc.returncode == (2 if why == "no shadergrade.yaml" else 3)
    assert seen["failed"]
    assert_fields(seen)
    what = "shadergrade.yaml: not found" if why == "no shadergrade.yaml" else "cannot render"
    assert re.search(rf"Error: .*{re.escape(what)}", seen["console"]), seen["console"]
    assert seen["notice"] == (None if why == "no shadergrade.yaml" else "Points 0/80")  # 0 of the known total
    assert "could not grade" in (tmp_path / "summary.md").read_text()
    assert any(x.startswith("::error title=shadergrade could not grade::") and what in x
               for x in proc.stdout.splitlines())


def test_hidden_scenes_show_together_never_one_by_one(tmp_path):
    repo = student_repo(tmp_path)
    # the course's own scenes, outside the repository, pinned by the workflow
    folder = edited_phong(tmp_path / "course", "08-flat-cube.yaml", "points: 10", "points: 10\nhidden: true")
    pin = {"SHADERGRADE_ASSIGNMENT": str(folder)}
    _, seen = classroom_sees(tmp_path, repo, pin)
    assert (folder / "scenes" / "08-flat-cube.yaml").is_file()
    assert "08-flat-cube" not in seen["console"]
    # the hidden scene's earned points in the earned runner, its missed ones in the other (issue 28: it read
    # "hidden: 10 points" among the earned while 3.33 were earned)
    earned, missed = seen["console"].split("Processing: missed")
    assert re.search(r"✅ hidden scenes: 3\.33 of 10 points\n", earned), earned
    assert re.search(r"❌ hidden scenes: 6\.67 of 10 points missed\n", missed), missed
    points, _ = our_points(repo, pin)
    assert seen["notice"] == f"Points {js(round(points, 2))}/80"


def test_the_recorded_sum_is_exact_in_doubles():
    scores = [7.0712, 7.2501, 7.1009, 5.3333, 6.6667, 7.9999, 0.1, 0.2]
    total = round(sum(scores), 4)
    naive = 0.0
    for s in scores:
        naive += s
    fixed = _exact_sum(scores, total)
    acc = 0.0
    for s in fixed:
        acc += s
    assert acc == total and abs(fixed[-1] - scores[-1]) < 1e-12
    assert naive != total or fixed == scores  # the case this is for, or nothing to mend
    for earned in (0.1, 31.7, 47.8936, 79.99):
        assert earned + _completing(earned, 80.0) == 80.0


@pytest.mark.parametrize(("case_points", "shown"), [((7.0712, 7.2501, 15.5388), 29.86),
                                                    ((15.9999, 15.9999, 15.9999), 48.0)])
def test_totals_carry_no_float_noise_on_any_platform(case_points, shown, tmp_path):
    """29.860100000000003 and 47.9997 read as 29.86 and 48: the Classroom runners' totals (and the
    sum the reporter records), Gradescope's score and grades.csv, as the terminal says them."""
    from shadergrade.batch import report
    from shadergrade.report import gradescope
    from shadergrade.results import BatchRow, CaseResult, GradeResult, Status

    cases = tuple(CaseResult(f"0{i}", "", Status.PARTIAL, p, 20.0) for i, p in enumerate(case_points))
    result = GradeResult(assignment="phong", submission="s", cases=cases, errors=(), warnings=(), bindings=(),
                         passing_score=0.8)
    runners = classroom_results(result)
    earned, missed = runners["shadergrade"], runners["missed"]
    total = 0.0
    for t in earned["tests"]:
        total += t["score"]  # as the reporter adds them (a reduce from 0)
    assert earned["max_score"] == total == shown and earned["max_score"] + missed["max_score"] == 60.0
    assert gradescope.results(result)["score"] == shown
    report.write_csv([report.summary(BatchRow(student="s", result=result))], tmp_path / "grades.csv")
    assert f",{shown:g},60," in (tmp_path / "grades.csv").read_text()
