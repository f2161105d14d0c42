"""The result model: one typed value every output is made from, read back losslessly, and
every output valid against the JSON Schemas generated from it (harness/schemas/)."""

from __future__ import annotations

import json
import shutil
import subprocess
import sys
from pathlib import Path

import jsonschema
import pytest

from conftest import ROOT, SUBMISSIONS
from shadergrade.report import schema
from shadergrade.report.json_report import batch_row_from_dict, batch_row_to_dict, from_dict, to_dict
from shadergrade.report.redact import for_students
from shadergrade.results import BatchRow


def validator(name: str) -> jsonschema.Draft202012Validator:
    return jsonschema.Draft202012Validator(schema.shipped(name))


def test_the_shipped_schemas_are_the_ones_the_model_generates():
    for name, generated in schema.generate().items():
        assert schema.shipped(name) == json.loads(schema.text(generated)), (
            f"{name}: run `python -m shadergrade.report.schema` and ship the result")
        jsonschema.Draft202012Validator.check_schema(generated)


FIXTURES = {  # fixture -> assignment: a pass, partial credit, a diagnosis, an unlit render, errors of each kind
    "correct_gl120": "phong", "reflect_sign_flipped": "phong", "compile_error_vec4_to_vec3": "phong",
    "missing_vposition": "phong", "lecture_phong_as_printed": "phong-diffuse",
    "course2013_phong_unknown_light_colour_name": "course2013-phong", "course2015_phong_correct": "course2013-phong",
    "endless_loop": "phong", "correct_gl110_aliases": "phong",
}


@pytest.mark.parametrize("fixture", sorted(FIXTURES))
def test_a_result_reads_back_from_its_json_unchanged(fixture, grade):
    result = grade(fixture, FIXTURES[fixture]) if fixture != "endless_loop" else None
    if result is None:  # a timeout through the render server, as `grade` runs it
        from shadergrade.assignment import load_assignment
        from shadergrade.grading.worker import grade_isolated
        from shadergrade.limits import Budget
        from shadergrade.submission import load_submission

        a = load_assignment("phong")
        result, _ = grade_isolated(a, load_submission(SUBMISSIONS / fixture, a.spec.files),
                                   limits=Budget(request_cpu_s=0.5))
    for r in (result, for_students(result)):
        data = json.loads(json.dumps(to_dict(r, tool_version="t")))
        back = from_dict(data)
        assert back == r
        assert to_dict(back, tool_version="t") == data  # the words too: rendered from the same phrases
        validator("shadergrade.grade/1").validate(data)
    row = BatchRow("someone", result)
    assert batch_row_from_dict(json.loads(json.dumps(batch_row_to_dict(row)))) == row
    not_graded = BatchRow("someone", None, "KeyError: 'x'")
    assert batch_row_from_dict(batch_row_to_dict(not_graded)) == not_graded
    validator("shadergrade.batch/1").validate(batch_row_to_dict(not_graded))


def run(*args: str, cwd: Path = ROOT) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, "-m", "shadergrade", *args], capture_output=True, text=True, cwd=cwd,
                          timeout=300)


@pytest.mark.usefixtures("session")
def test_every_json_output_validates_against_its_schema(tmp_path):
    grade_v, batch_v = validator("shadergrade.grade/1"), validator("shadergrade.batch/1")
    for fixture in ("correct_gl120", "compile_error_vec4_to_vec3", "shininess_ignored"):
        proc = run("grade", str(SUBMISSIONS / fixture), "--json")
        grade_v.validate(json.loads(proc.stdout))
        out = tmp_path / fixture
        proc = run("grade", str(SUBMISSIONS / fixture), "--student", "--json", "--out", str(out))
        grade_v.validate(json.loads(proc.stdout))
        grade_v.validate(json.loads((out / "result.json").read_text()))
    repo = shutil.copytree(ROOT / "student_template", tmp_path / "repo")
    run("check", str(repo), "--format", "json", "--output", str(tmp_path / "check.json"))
    grade_v.validate(json.loads((tmp_path / "check.json").read_text()))
    root = tmp_path / "class"
    for fixture in ("correct_gl120", "per_vertex_lighting_in_phong", "missing_vposition"):
        shutil.copytree(SUBMISSIONS / fixture, root / fixture)
    assert run("batch", str(root), "--out", str(tmp_path / "b"), "--jobs", "1").returncode == 0
    lines = (tmp_path / "b" / "results.jsonl").read_text().splitlines()
    assert len(lines) == 3
    for line in lines:
        batch_v.validate(json.loads(line))


def test_every_phrase_the_harness_builds_has_words_and_no_words_are_dead():
    import re

    from shadergrade.report.words import _WORDS

    built = set()
    for path in (ROOT / "harness").rglob("*.py"):
        built |= set(re.findall(r'\bphrase\("([a-z-]+)"', path.read_text()))
    # kinds passed through a variable: problem_phrase's (the SourceProblem kinds) and fault_phrase's
    built |= {"compile", "link", "contract", "input", "timeout", "fault"}
    assert built - set(_WORDS) == set()
    assert set(_WORDS) - built == set()


def test_a_result_written_before_fits_were_phrases_reads_back_with_the_same_words(grade):
    """Results of an earlier version held a fitted diagnosis's whole sentence as `hint`, with no
    `advice` or `fit`: read back, the advice is that sentence and every word a reader shows stays."""
    result = grade("shininess_ignored", "phong")
    new = to_dict(result, tool_version="t")
    fitted = [d for c in new["cases"] for d in c["diagnosis"] if "fit" in d]
    assert fitted and all(d["hint"].startswith("your shader does not read the exponent") for d in fitted)
    old = json.loads(json.dumps(new))
    for entry in [d for c in old["cases"] for d in c["diagnosis"]] + old["diagnosis"]:
        del entry["advice"]
        entry.pop("fit", None)
    back = to_dict(from_dict(old), tool_version="t")
    assert [c["messages"] for c in back["cases"]] == [c["messages"] for c in new["cases"]]
    assert [d["hint"] for d in back["diagnosis"]] == [d["hint"] for d in new["diagnosis"]]
