"""The house rules the tools can check: ruff's lints and mypy's types, on every run of the suite."""

from __future__ import annotations

import subprocess
import sys

import pytest

from conftest import ROOT

pytestmark = pytest.mark.subprocess  # every test here starts a process

def test_ruff_finds_nothing():
    proc = subprocess.run([sys.executable, "-m", "ruff", "check", "harness", "tests", "benchmarks", "hatch_build.py"],
                          cwd=ROOT, capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stdout + proc.stderr


def test_mypy_finds_nothing():
    proc = subprocess.run([sys.executable, "-m", "mypy"], cwd=ROOT, capture_output=True, text=True, timeout=600)
    assert proc.returncode == 0, proc.stdout + proc.stderr


def test_the_mesa_packages_are_one_list():
    """harness/mesa-packages.txt is read by setup.sh, doctor, the GL hint and the Gradescope setup;
    the student workflow, which students copy, repeats it and must not drift."""
    import yaml

    from shadergrade.gradescope_build import SETUP
    from shadergrade.resources import mesa_packages

    packages = mesa_packages()
    assert packages.split() == ["libegl1", "libegl-mesa0", "libgl1-mesa-dri", "libgbm1"]
    workflow = yaml.safe_load((ROOT / "student_template/.github/workflows/classroom.yml").read_text())
    runs = " ".join(step.get("run", "") for job in workflow["jobs"].values() for step in job["steps"])
    assert f"apt-get install -y -qq {packages}" in runs
    assert f"apt-get install -y -qq {packages}" in (ROOT / "docs/scale-out/grade-class.yml").read_text()
    assert "harness/mesa-packages.txt" in (ROOT / ".ci/setup.sh").read_text() and "{mesa}" in SETUP


def test_the_code_cites_only_documents_that_exist():
    import re

    for path in [*(ROOT / "harness").rglob("*.py"), *(ROOT / "benchmarks").rglob("*.py"), *ROOT.glob("*.py")]:
        text = path.read_text(encoding="utf-8")
        assert "design §" not in text, path
        for doc in re.findall(r"docs/[\w-]+\.md", text):
            assert (ROOT / doc).is_file(), (path, doc)
    assert (ROOT / "LICENSE").read_text().startswith("MIT License")
