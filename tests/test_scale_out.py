"""The scale-out recipes of docs/batch.md, run as shipped (issue 28, point 5): the GitHub Actions
workflow's shard steps for every cell of its matrix, its artifacts carried as upload-artifact and
download-artifact carry them, then its merge job; and the Slurm array script for every task, then
the merge script. Each merged report must equal a single `batch` of the same class, byte for byte,
timings aside.

How the actions move files, per their READMEs: actions/upload-artifact@v4 uploads `path` as the
artifact `name` (hidden files, like the batch's `.work/`, left out since v4.4); with `pattern`
and no `merge-multiple`, actions/download-artifact@v4 puts each matching artifact in
`path/<artifact name>/`. Expressions `${{ matrix.NAME }}` are the matrix cell's values; the run
steps that install Mesa and shadergrade are stood in for by the shadergrade under test.
"""

from __future__ import annotations

import fnmatch
import json
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

from conftest import ROOT, SUBMISSIONS

pytestmark = [pytest.mark.usefixtures("session"), pytest.mark.subprocess]

RECIPES = ROOT / "docs" / "scale-out"


def a_class(root: Path) -> Path:
    """Seven students, one of them in an LMS download, so that some shards are small."""
    for fixture in ("correct_gl120", "reflect_sign_flipped", "compile_error_vec4_to_vec3", "shininess_ignored",
                    "blinn_instead_of_phong", "ambient_times_ndotl"):
        shutil.copytree(SUBMISSIONS / fixture, root / fixture)
    for f in (SUBMISSIONS / "light_moved_by_model_matrix").iterdir():
        shutil.copy(f, root / f"doejane_12345_67890_{f.name}")
    return root


def shim(folder: Path) -> dict[str, str]:
    """An environment whose `shadergrade` is this one, as the recipes' install steps would give."""
    folder.mkdir()
    exe = folder / "shadergrade"
    exe.write_text(f"#!/bin/sh\nexec {sys.executable} -m shadergrade \"$@\"\n")
    exe.chmod(0o755)
    return {**os.environ, "PATH": f"{folder}{os.pathsep}{os.environ['PATH']}", "NO_COLOR": "1"}


def bash(script: str, cwd: Path, env: dict[str, str]) -> None:
    proc = subprocess.run(["bash", "-eo", "pipefail", "-c", script], cwd=cwd, env=env, capture_output=True, text=True,
                          timeout=600)
    assert "Traceback" not in proc.stderr, proc.stderr
    assert proc.returncode in (0, 2), (script, proc.stdout, proc.stderr)  # 2: below passing is no failure here


def expand(text: str, matrix: dict[str, object]) -> str:
    out = re.sub(r"\$\{\{\s*matrix\.(\w+)\s*\}\}", lambda m: str(matrix[m.group(1)]), text)
    assert "${{" not in out, f"an expression the recipe test does not know: {out}"
    return out


def run_job(job: dict, matrix: dict[str, object], workspace: Path, artifacts: Path, env: dict[str, str]) -> None:
    for step in job["steps"]:
        uses, run = step.get("uses", ""), step.get("run")
        given = {k: expand(str(v), matrix) for k, v in (step.get("with") or {}).items()}
        if uses.startswith(("actions/checkout@", "actions/setup-python@")):
            continue
        if uses.startswith("actions/upload-artifact@v4"):
            src = workspace / given["path"]
            assert src.is_dir(), src
            shutil.copytree(src, artifacts / given["name"], ignore=shutil.ignore_patterns(".*"))
        elif uses.startswith("actions/download-artifact@v4"):
            assert "merge-multiple" not in given
            for art in sorted(artifacts.iterdir()):
                if fnmatch.fnmatch(art.name, given["pattern"]):
                    shutil.copytree(art, workspace / given["path"] / art.name)
        elif run is not None and "pip install" in run:
            # the pinned wheel, never a package index's "shadergrade"
            assert "vendor/shadergrade-*.whl" in run, run
        else:
            assert run is not None and not uses, step
            bash(expand(run, matrix), workspace, env)


def timeless(path: Path) -> list[str]:
    def strip(x: object) -> object:
        if isinstance(x, dict):
            return {k: strip(v) for k, v in x.items() if k != "elapsed_s"}
        return [strip(v) for v in x] if isinstance(x, list) else x
    return sorted(json.dumps(strip(json.loads(line)), sort_keys=True) for line in path.read_text().splitlines())


def same_report(merged: Path, whole: Path) -> None:
    for name in ("grades.csv", "index.html", "similarity.json"):
        assert (merged / name).read_bytes() == (whole / name).read_bytes(), name
    assert timeless(merged / "results.jsonl") == timeless(whole / "results.jsonl")
    pictures = sorted(p.relative_to(whole) for p in (whole / "students").rglob("*.png"))
    assert pictures and pictures == sorted(p.relative_to(merged) for p in (merged / "students").rglob("*.png"))
    assert all((merged / p).read_bytes() == (whole / p).read_bytes() for p in pictures)


@pytest.fixture(scope="module")
def graded_whole(tmp_path_factory):
    """The class graded by one `batch`, as the recipes' own grading command would without --shard."""
    base = tmp_path_factory.mktemp("whole")
    a_class(base / "submissions")
    env = shim(base / "bin")
    bash("shadergrade batch submissions --assignment phong --software --out whole", base, env)
    return base / "whole"


def test_the_actions_matrix_and_merge_job_give_the_single_batchs_report(graded_whole, tmp_path):
    workflow = yaml.safe_load((RECIPES / "grade-class.yml").read_text())
    workspace, artifacts = tmp_path / "workspace", tmp_path / "artifacts"
    a_class(workspace / "submissions")
    artifacts.mkdir()
    env = {**shim(tmp_path / "bin"), **{k: str(v) for k, v in workflow["env"].items()}}
    assert workflow["env"]["SUBMISSIONS"] == "submissions" and workflow["env"]["ASSIGNMENT"] == "phong"
    grade = workflow["jobs"]["grade"]
    shards = grade["strategy"]["matrix"]["shard"]
    assert shards == list(range(1, int(workflow["env"]["SHARDS"]) + 1))  # SHARDS says the matrix's length
    for shard in shards:  # each cell in a fresh checkout, as a runner has it
        cell = tmp_path / f"runner-{shard}"
        shutil.copytree(workspace, cell)
        run_job(grade, {"shard": shard}, cell, artifacts, env)
    assert sorted(p.name for p in artifacts.iterdir()) == [f"shard-{k}" for k in shards]
    merger = tmp_path / "runner-merge"
    merger.mkdir()
    merge = workflow["jobs"]["merge"]
    assert merge["needs"] == "grade"
    run_job(merge, {}, merger, artifacts, env)
    same_report(artifacts / "report", graded_whole)


def test_the_slurm_array_and_merge_scripts_give_the_single_batchs_report(graded_whole, tmp_path):
    script = (RECIPES / "grade-class.slurm").read_text()
    first, last = map(int, re.search(r"^#SBATCH --array=(\d+)-(\d+)$", script, re.M).groups())
    cpus = re.search(r"^#SBATCH --cpus-per-task=(\d+)$", script, re.M).group(1)
    assert re.search(rf"^SHARDS={last}\b", script, re.M)  # the array's size
    a_class(tmp_path / "submissions")
    env = shim(tmp_path / "bin")
    for task in range(first, last + 1):
        bash(script, tmp_path, {**env, "SLURM_ARRAY_TASK_ID": str(task), "SLURM_CPUS_PER_TASK": cpus})
    bash((RECIPES / "merge-class.slurm").read_text(), tmp_path, env)
    same_report(tmp_path / "graded" / "report", graded_whole)
