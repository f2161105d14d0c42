"""The wheel carries the reference shaders and the assignments: installed alone, it grades."""

from __future__ import annotations

import json
import os
import subprocess
import sys
import zipfile
from pathlib import Path

import pytest

from conftest import ROOT

pytestmark = pytest.mark.usefixtures("session")


def install(wheel: Path, target: Path) -> None:
    """The wheel alone, into a folder of its own (as pip would into site-packages)."""
    subprocess.run([sys.executable, "-m", "pip", "install", "--no-deps", "-q", "--target", str(target), str(wheel)],
                   check=True, timeout=300)


def installed_elsewhere(wheel: Path, tmp_path: Path) -> tuple[Path, Path, dict[str, str]]:
    """(where the wheel is installed, a folder far from the source tree, the environment that
    imports shadergrade from that installation)."""
    target, elsewhere = tmp_path / "site", tmp_path / "elsewhere"
    install(wheel, target)
    elsewhere.mkdir()
    return target, elsewhere, {**os.environ, "PYTHONPATH": str(target), "NO_COLOR": "1"}


def test_wheel_contains_reference_shaders_and_cases(wheel):
    names = set(zipfile.ZipFile(wheel).namelist())
    for required in ("shadergrade/_data/reference_shaders/phong.frag",
                     "shadergrade/_data/reference_shaders/lighting.glsl",
                     "shadergrade/_data/cases/phong/assignment.yaml",
                     "shadergrade/_data/cases/gouraud-diffuse/meshes/tilted-cube.obj", "shadergrade/py.typed",
                     "shadergrade/batch/templates/report.html", "shadergrade/schemas/grade-1.schema.json",
                     "_shadergrade_names.py", "_shadergrade_names.pth"):
        assert required in names, required
    # the version as a module (hatch's version hook): a grade reports it without importlib.metadata
    assert "__version__ = VERSION = '" in zipfile.ZipFile(wheel).read("shadergrade/_version.py").decode()
    # nothing in a folder another distribution may own (PyPI's unrelated `harness`)
    assert {n.split("/")[0] for n in names} == {"shadergrade", "_shadergrade_names.py", "_shadergrade_names.pth",
                                               next(n.split("/")[0] for n in names if ".dist-info/" in n)}
    entry = zipfile.ZipFile(wheel).read(next(n for n in names if n.endswith("entry_points.txt"))).decode()
    assert "shadergrade = shadergrade.cli:run" in entry


def test_installed_wheel_grades_from_another_folder(wheel, tmp_path):
    target, elsewhere, env = installed_elsewhere(wheel, tmp_path)
    proc = subprocess.run([sys.executable, "-m", "shadergrade", "grade", str(ROOT / "student_template"),
                           "--assignment", "gouraud-diffuse", "--json"], cwd=elsewhere, env=env,
                          capture_output=True, text=True, timeout=300)
    assert proc.returncode in (0, 1), proc.stderr
    import json

    r = json.loads(proc.stdout)
    assert r["assignment"] == "gouraud-diffuse" and len(r["cases"]) == 7
    probe = subprocess.run([sys.executable, "-c", "import shadergrade.resources as r; print(r.data_dir('cases'))"],
                           cwd=elsewhere, env=env, capture_output=True, text=True, check=True)
    assert str(target) in probe.stdout  # the packaged copy, not this source tree


def test_the_wheel_answers_to_the_old_name_and_yields_it_to_another_harness(wheel, tmp_path):
    # -S: no site-packages of ours (the editable install's finder), only the wheel's own .pth,
    # read by site.addsitedir as pip's site-packages would be
    target = tmp_path / "site"
    install(wheel, target)
    probe = ("import site, sys, warnings; site.addsitedir(sys.argv[1]); warnings.simplefilter('error', UserWarning)\n"
             "import shadergrade, shadergrade.errors as e\n"
             "with warnings.catch_warnings(record=True) as w:\n"
             "    warnings.simplefilter('always')\n"
             "    import harness, harness.errors as old\n"
             "print(harness is shadergrade, old is e, old.__spec__.name,\n"
             "      shadergrade.__file__.startswith(sys.argv[1]), [x.category.__name__ for x in w])\n")
    run = subprocess.run([sys.executable, "-S", "-c", probe, str(target)], cwd=tmp_path, capture_output=True,
                         text=True, timeout=60)
    assert run.stdout.split() == ["True", "True", "shadergrade.errors", "True", "['DeprecationWarning']"], \
        run.stderr
    other = tmp_path / "other"
    (other / "harness").mkdir(parents=True)
    (other / "harness" / "__init__.py").write_text("WHO = 'the other harness'\n")
    (other / "harness" / "tools.py").write_text("X = 1\n")
    probe = ("import site, sys; site.addsitedir(sys.argv[1])\n"
             "import harness, harness.tools, shadergrade.errors\n"
             "print(harness.WHO, harness.tools.X, shadergrade.errors.__name__)\n")
    run = subprocess.run([sys.executable, "-S", "-c", probe, str(target)], cwd=tmp_path, capture_output=True,
                         text=True, timeout=60, env={**os.environ, "PYTHONPATH": str(other)})
    assert run.stdout.strip() == "the other harness 1 shadergrade.errors", run.stderr


def test_gradescope_build_from_a_plain_install_packs_it_and_the_zip_grades_as_shadergrade_does(wheel, tmp_path):
    # installed without a source tree: the wheel in the zip is the installed distribution, packed again
    target, elsewhere, env = installed_elsewhere(wheel, tmp_path)

    def sg(*args: str) -> subprocess.CompletedProcess[str]:
        return subprocess.run([sys.executable, "-m", "shadergrade", *args], cwd=elsewhere, env=env,
                              capture_output=True, text=True, timeout=600)

    where = subprocess.run([sys.executable, "-c", "import shadergrade; print(shadergrade.__file__)"], cwd=elsewhere,
                           env=env, capture_output=True, text=True, check=True).stdout
    assert where.startswith(str(target)) and not (target / "pyproject.toml").exists()  # no source tree to build
    zip_path = tmp_path / "autograder.zip"
    built = sg("gradescope", "build", "--assignment", "gouraud-diffuse", "--output", str(zip_path))
    assert built.returncode == 0, built.stderr
    with zipfile.ZipFile(zip_path) as z:
        [packed] = [n for n in z.namelist() if n.endswith(".whl")]
        z.extract(packed, tmp_path / "zip")
    original, again = zipfile.ZipFile(wheel), zipfile.ZipFile(tmp_path / "zip" / packed)
    files = {n for n in original.namelist() if not n.endswith("/RECORD")}
    assert {n for n in again.namelist() if not n.endswith("/RECORD")} == files  # the same files
    assert all(original.read(n) == again.read(n) for n in files)  # with the same bytes
    record = again.read(next(n for n in again.namelist() if n.endswith("/RECORD"))).decode().splitlines()
    assert len(record) == len(files) + 1 and all(",sha256=" in line for line in record[:-1])

    submission = ROOT / "tests" / "fixtures" / "submissions" / "lecture_gouraud_diffuse"
    ran = sg("gradescope", "run", str(zip_path), str(submission), "--output", str(tmp_path / "results.json"))
    assert ran.returncode == 0, ran.stderr
    direct = tmp_path / "direct.json"
    sg("grade", str(submission), "--assignment", "gouraud-diffuse", "--software", "--format", "gradescope",
       "--output", str(direct))
    via_zip, here = json.loads((tmp_path / "results.json").read_text()), json.loads(direct.read_text())
    assert via_zip["score"] == here["score"] == 70
    assert [(t["name"], t["score"], t["status"]) for t in via_zip["tests"]] == \
        [(t["name"], t["score"], t["status"]) for t in here["tests"]]
    assert "score 70/70: 7 of 7 scenes passed" in ran.stdout


def test_classroom_build_from_a_plain_install_ships_the_installed_wheel_and_the_template(wheel, tmp_path):
    target, elsewhere, env = installed_elsewhere(wheel, tmp_path)
    built = subprocess.run([sys.executable, "-m", "shadergrade", "classroom", "build", "--assignment",
                            "gouraud-diffuse", "--out", str(tmp_path / "repo")], cwd=elsewhere, env=env,
                           capture_output=True, text=True, timeout=600)
    assert built.returncode == 0, built.stderr
    repo = tmp_path / "repo"
    [packed] = (repo / ".github" / "shadergrade").glob("shadergrade-*.whl")
    assert {n for n in zipfile.ZipFile(packed).namelist() if not n.endswith("/RECORD")} == \
        {n for n in zipfile.ZipFile(wheel).namelist() if not n.endswith("/RECORD")}
    # no template of its own: the lecture's shaders, under the assignment's names, which the README says
    assert (repo / "gouraud.vert").is_file() and (repo / "gouraud.frag").is_file()
    assert "`gouraud.vert` and `gouraud.frag`" in (repo / "README.md").read_text()
    assert "SHADERGRADE_ASSIGNMENT: gouraud-diffuse" in (repo / ".github/workflows/classroom.yml").read_text()
    assert (repo / "shadergrade.yaml").read_text().endswith("assignment: gouraud-diffuse\n")
