"""The package is `shadergrade`; `harness`, its old name, is an alias (the very same modules) for
one release, in this editable install as in the wheel (tests/test_packaging.py), and a source
tree that was never installed still runs as `harness`."""

from __future__ import annotations

import subprocess
import sys

import pytest

from conftest import ROOT

pytestmark = pytest.mark.subprocess  # every test here starts a process

ONE_COPY = """
import sys, warnings, importlib.resources
with warnings.catch_warnings(record=True) as caught:
    warnings.simplefilter("always")
    import harness, harness.results, harness.batch.report
import shadergrade, shadergrade.results
old = [k for k in sys.modules if k.split(".")[0] == "harness"]
same = all(sys.modules[k] is sys.modules["shadergrade" + k[len("harness"):]] for k in old)
print(harness is shadergrade, harness.results.Status is shadergrade.results.Status, same, len(old),
      shadergrade.results.__spec__.name, importlib.resources.files("shadergrade").name,
      [w.category.__name__ for w in caught])
"""

def python(*args: str, cwd=ROOT) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, *args], cwd=cwd, capture_output=True, text=True, timeout=120)


@pytest.mark.parametrize("where", ["source tree", "elsewhere"])
def test_the_old_name_is_the_same_modules_not_a_copy(where, tmp_path):
    # from the source tree the folder `harness/` is on sys.path by its own name: still the alias
    run = python("-c", ONE_COPY, cwd=ROOT if where == "source tree" else tmp_path)
    out = run.stdout.split()
    assert out[:3] == ["True", "True", "True"], run.stderr
    assert int(out[3]) >= 3 and out[4:] == ["shadergrade.results", "harness", "['DeprecationWarning']"]


def test_python_m_answers_to_both_names_and_the_old_one_says_so(tmp_path):
    new = python("-m", "shadergrade", "--version", cwd=tmp_path)
    old = python("-m", "harness", "--version", cwd=tmp_path)
    assert new.returncode == old.returncode == 0
    assert new.stdout == old.stdout and new.stdout.startswith("shadergrade ")
    assert new.stderr == ""
    assert "`python -m harness` is the old name" in old.stderr and "python -m shadergrade" in old.stderr


def test_a_source_tree_never_installed_runs_as_harness():
    # without the install's finder the folder is only `harness`, as before the rename
    bare = ("import sys\n"
            "sys.meta_path[:] = [f for f in sys.meta_path if type(f).__name__ != '_Names']\n"
            "import harness.grading.worker, harness.results, harness.report.terminal\n"
            "print(harness.results.__name__, 'shadergrade' in sys.modules)\n")
    run = python("-c", bare)
    assert run.stdout.split() == ["harness.results", "False"], run.stderr


def test_bare_folders_named_like_the_package_do_not_hide_it(tmp_path):
    # an output folder called shadergrade/ or harness/ where the command runs is a namespace
    # package to Python, which a real package beats
    (tmp_path / "shadergrade").mkdir()
    (tmp_path / "harness" / "_data").mkdir(parents=True)
    run = python("-c", ONE_COPY, cwd=tmp_path)
    assert run.stdout.split()[:3] == ["True", "True", "True"], run.stderr
    assert python("-m", "shadergrade", "--version", cwd=tmp_path).stdout.startswith("shadergrade ")
