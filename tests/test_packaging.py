"""The wheel carries the reference shaders and the assignments: installed alone, it grades."""

from __future__ import annotations

import os
import subprocess
import sys
import zipfile
from pathlib import Path

import pytest

from conftest import ROOT

pytestmark = pytest.mark.usefixtures("renderer")


@pytest.fixture(scope="module")
def wheel(tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("wheel")
    subprocess.run([sys.executable, "-m", "pip", "wheel", "--no-deps", "-q", "-w", str(out), str(ROOT)],
                   check=True, timeout=300)
    [whl] = out.glob("shadergrade-*.whl")
    return whl


def test_wheel_contains_reference_shaders_and_cases(wheel):
    names = set(zipfile.ZipFile(wheel).namelist())
    for required in ("harness/_data/reference_shaders/phong.frag", "harness/_data/reference_shaders/lighting.glsl",
                     "harness/_data/cases/phong/assignment.yaml",
                     "harness/_data/cases/gouraud-diffuse/meshes/tilted-cube.obj", "harness/py.typed"):
        assert required in names, required


def test_installed_wheel_grades_from_another_folder(wheel, tmp_path):
    target = tmp_path / "site"
    subprocess.run([sys.executable, "-m", "pip", "install", "--no-deps", "-q", "--target", str(target), str(wheel)],
                   check=True, timeout=300)
    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    env = {**os.environ, "PYTHONPATH": str(target), "NO_COLOR": "1"}
    proc = subprocess.run([sys.executable, "-m", "harness", "grade", str(ROOT / "student_template"),
                           "--assignment", "gouraud-diffuse", "--json"], cwd=elsewhere, env=env,
                          capture_output=True, text=True, timeout=300)
    assert proc.returncode in (0, 1), proc.stderr
    import json

    r = json.loads(proc.stdout)
    assert r["assignment"] == "gouraud-diffuse" and len(r["cases"]) == 7
    probe = subprocess.run([sys.executable, "-c", "import harness.resources as r; print(r.data_dir('cases'))"],
                           cwd=elsewhere, env=env, capture_output=True, text=True, check=True)
    assert str(target) in probe.stdout  # the packaged copy, not this source tree
