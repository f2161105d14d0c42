"""`shadergrade classroom build` (issue 28, point 2): a template repository whose workflow grades
with the wheel inside it, pinned to its assignment, warm from the second push on; and a template
that was never built fails at once, saying what to set.

The workflow's steps are run here as the runner would run them: the install step's own script
(sudo, apt-get and dpkg-query stood in for; `python -m pip install` of what the step names
installs that, without dependencies, as pip would into the runner's Python), the check step with
the job's environment, and actions/cache@v4 as its README says it works: the listed `path`s are
saved after the job and restored, as they were, into the next job's runner.
"""

from __future__ import annotations

import base64
import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

from conftest import ROOT, actions_env, cli, edited_phong

pytestmark = [pytest.mark.usefixtures("session"), pytest.mark.subprocess]


def job(repo: Path) -> dict:
    return yaml.safe_load((repo / ".github/workflows/classroom.yml").read_text())["jobs"]["run-autograding-tests"]


def step(repo: Path, *, named: str = "", uses: str = "") -> dict:
    return next(s for s in job(repo)["steps"] if (named and s.get("name", "").startswith(named))
                or (uses and s.get("uses", "").startswith(uses)))


def runner(tmp: Path) -> dict[str, str]:
    """A fresh runner: its own HOME, RUNNER_TEMP and stand-ins for the system's tools."""
    tools, home, temp = tmp / "tools", tmp / "home", tmp / "runner-temp"
    for d in (tools, home, temp):
        d.mkdir(parents=True)
    site = tmp.parent / "runner-python"  # where the runner's Python keeps packages: the same on every runner
    shutil.rmtree(site, ignore_errors=True)
    stubs = {
        "sudo": 'exec "$@"', "apt-get": "exit 0", "dpkg-query": "echo 24.2.8-1ubuntu1~24.04.1",
        # the runner's python: pip installs the named wheel (its dependencies are this venv's), the rest runs
        "python": (f'if [ "$1 $2 $3" = "-m pip install" ]; then shift 3; [ "$1" = -q ] && shift\n'
                   f'  {sys.executable} -m pip install --no-deps -q --target {site} "$@" || exit $?\n'
                   f'  printf \'#!/bin/sh\\nPYTHONPATH={site} exec {sys.executable} -m shadergrade "$@"\\n\' '
                   f'> {tools}/shadergrade; chmod +x {tools}/shadergrade; exit 0\nfi\nexec {sys.executable} "$@"'),
    }
    for name, body in stubs.items():
        (tools / name).write_text(f"#!/bin/bash\n{body}\n")
        (tools / name).chmod(0o755)
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "SHADERGRADE_CACHE", "XDG_CACHE_HOME",
                                                              "XDG_CONFIG_HOME", "VIRTUAL_ENV")}
    path = os.pathsep.join(p for p in env["PATH"].split(os.pathsep) if ".venv" not in p)
    return {**env, "PATH": f"{tools}{os.pathsep}{path}", "HOME": str(home), "RUNNER_TEMP": str(temp),
            "NO_COLOR": "1"}


def run_step(s: dict, repo: Path, env: dict[str, str]) -> subprocess.CompletedProcess[str]:
    return subprocess.run(["bash", "-e", "-c", s["run"]], cwd=repo, capture_output=True, text=True, timeout=600,
                          env={**env, **{k: str(v) for k, v in (s.get("env") or {}).items()}})


def push(repo: Path, tmp: Path, restored: list[tuple[Path, Path]] = ()) -> tuple[dict[str, str], dict]:
    """One push: a fresh runner (with what the cache restores), the install step, the steps up to
    the check, the check. Returns the runner's environment and the Classroom result."""
    env = runner(tmp)
    for saved, where in restored:
        shutil.copytree(saved, Path(env["HOME"]) / where)
    env.update({k: str(v) for k, v in job(repo)["env"].items()})
    env.update(actions_env(tmp, repo))
    env["GITHUB_ENV"] = str(tmp / "github_env")
    Path(env["GITHUB_ENV"]).touch()
    install = run_step(step(repo, named="Install Mesa"), repo, env)
    assert install.returncode == 0, install.stdout + install.stderr
    assert "mesa=24.2.8-1ubuntu1~24.04.1" in (tmp / "output.txt").read_text()
    steps = job(repo)["steps"]
    for s in steps[steps.index(step(repo, uses="actions/cache@")) + 1:]:
        if s.get("id") == "shadergrade":
            break
        done = run_step(s, repo, env)  # the copy of a vendored assignment, where there is one
        assert done.returncode == 0, done.stderr
    env.update(dict(line.split("=", 1) for line in Path(env["GITHUB_ENV"]).read_text().splitlines() if line))
    check = run_step(step(repo, named="shadergrade"), repo, env)
    assert "Traceback" not in check.stderr, check.stderr
    outputs = dict(line.split("=", 1) for line in (tmp / "output.txt").read_text().splitlines())
    return env, outputs


def timeless(encoded: str) -> list[dict]:
    return [{k: v for k, v in t.items() if k != "duration"} for t in json.loads(base64.b64decode(encoded))["tests"]]


def cached_paths(repo: Path) -> list[Path]:
    paths = step(repo, uses="actions/cache@v4")["with"]["path"].split()
    assert all(p.startswith("~/") for p in paths), paths
    return [Path(p[2:]) for p in paths]


def files_of(home: Path, where: list[Path]) -> dict[str, int]:
    return {str(f.relative_to(home)): f.stat().st_mtime_ns for w in where for f in (home / w).rglob("*")
            if f.is_file()}


def test_a_built_template_grades_with_its_own_wheel_and_warm_from_the_second_push(wheel, tmp_path):
    repo = tmp_path / "template"
    proc = cli("classroom", "build", "--assignment", "phong", "--out", str(repo), "--wheel", str(wheel), cwd=tmp_path)
    assert proc.returncode == 0, proc.stderr
    assert (repo / ".github/shadergrade" / wheel.name).read_bytes() == wheel.read_bytes()
    assert {p.name for p in repo.iterdir()} == {".github", "README.md", "phong.vert", "phong.frag", "shadergrade.yaml"}
    assert job(repo)["env"]["SHADERGRADE_ASSIGNMENT"] == "phong" and job(repo)["env"]["SHADERGRADE_PACKAGE"] == ""
    key = step(repo, uses="actions/cache@v4")["with"]["key"]
    for part in ("hashFiles('.github/shadergrade/**')", "env.SHADERGRADE_ASSIGNMENT", "steps.install.outputs.mesa"):
        assert part in key, key  # shadergrade, the assignment, Mesa
    steps = job(repo)["steps"]
    assert steps.index(step(repo, uses="actions/cache@v4")) < steps.index(step(repo, named="shadergrade"))

    env, first = push(repo, tmp_path / "push1")
    result = json.loads(base64.b64decode(first["result"]))
    assert result["tests"] and result["max_score"] > 0  # the template's ambient and diffuse earn their part
    home = Path(env["HOME"])
    kept = files_of(home, cached_paths(repo))
    assert any("references" in f for f in kept), kept  # reference frames, and the key that signs them
    # the second push, on a new runner with what actions/cache restores: nothing is drawn again
    _, second = push(repo, tmp_path / "push2", [(home / p, p) for p in cached_paths(repo) if (home / p).exists()])
    assert timeless(second["result"]) == timeless(first["result"])
    assert files_of(Path(tmp_path / "push2/home"), cached_paths(repo)) == kept


def test_the_unbuilt_template_fails_at_once_saying_what_to_set(tmp_path):
    repo = tmp_path / "repo"
    shutil.copytree(ROOT / "student_template", repo)
    env = {**runner(tmp_path), **{k: str(v) for k, v in job(repo)["env"].items()}, **actions_env(tmp_path, repo)}
    done = run_step(step(repo, named="Install Mesa"), repo, env)
    assert done.returncode == 1
    assert "::error title=shadergrade is not set up::" in done.stdout
    assert "shadergrade classroom build --assignment NAME --out DIR" in done.stdout
    assert "SHADERGRADE_PACKAGE" in done.stdout
    assert not (tmp_path / "tools" / "shadergrade").exists()  # nothing from a package index


def test_an_assignment_folder_travels_under_github_and_is_pinned_outside_the_checkout(wheel, tmp_path):
    course = edited_phong(tmp_path / "course" / "lab3", "01-sphere-front.yaml", "points: 10", "points: 12")
    repo = tmp_path / "template"
    assert cli("classroom", "build", "--assignment", str(course), "--out", str(repo), "--wheel", str(wheel),
               cwd=tmp_path).returncode == 0
    assert "SHADERGRADE_ASSIGNMENT" not in job(repo)["env"]  # set by the copy step, outside the checkout
    assert (repo / ".github/shadergrade/assignment/assignment.yaml").is_file()
    env, outputs = push(repo, tmp_path / "push")
    assert env["SHADERGRADE_ASSIGNMENT"] == f"{env['RUNNER_TEMP']}/shadergrade-assignment"
    graded = json.loads(cli("grade", str(repo), "--assignment", str(course), "--json", cwd=tmp_path).stdout)
    result = json.loads(base64.b64decode(outputs["result"]))
    assert result["max_score"] + json.loads(base64.b64decode(outputs["missed"]))["max_score"] == \
        graded["max_points"] == 82  # the course's 12 points, not the shipped 10
    refused = cli("classroom", "build", "--assignment", "phong", "--out", str(repo), cwd=tmp_path)
    assert refused.returncode == 2 and "exists and is not empty" in refused.stderr
