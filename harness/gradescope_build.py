"""`shadergrade gradescope build`: the autograder zip Gradescope asks for.

The zip holds setup.sh (installs Mesa's EGL and a Python 3.11+, then shadergrade from the wheel
in the zip: nothing else of ours is downloaded), run_autograder (grades /autograder/submission
and writes /autograder/results/results.json), the wheel, and the assignment folder when it is
not a shipped one. `run_zip` runs such a zip here, in a tree laid out like /autograder.
"""

from __future__ import annotations

import shlex
import subprocess
import sys
import tempfile
import zipfile
from pathlib import Path
from typing import Any

from .assignment import load_assignment, resolve
from .errors import InputError
from .report.visibility import DEFAULT, Visibility
from .resources import data_dir, mesa_packages
from .wheel import shipped_wheel

SETUP = """#!/usr/bin/env bash
# Gradescope runs this once, as root, when the autograder image is built.
set -euo pipefail
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq {mesa} python3 python3-venv >/dev/null
PY=""
for candidate in python3.13 python3.12 python3.11 python3; do
    if command -v "$candidate" >/dev/null \
            && "$candidate" -c 'import sys; assert sys.version_info >= (3, 11)' 2>/dev/null; then
        PY=$(command -v "$candidate"); break
    fi
done
if [ -z "$PY" ]; then
    apt-get install -y -qq python3.11 python3.11-venv >/dev/null
    PY=$(command -v python3.11)
fi
"$PY" -m venv /autograder/venv
/autograder/venv/bin/pip install -q /autograder/source/shadergrade-*.whl
# the data classes' compiled methods into the image: every submission's grade starts with them
/autograder/venv/bin/python -c "from shadergrade import dataclass_code; dataclass_code.main()"
/autograder/venv/bin/shadergrade doctor
# WARM-UP: one grade of the bundled template, here in the image (its verdict does not matter). Each
# submission is graded in a fresh copy of the image, so it then finds the validated assignment and
# the reference renders in the cache instead of making them again (a cold grade, 0.2-0.4 s more).
TEMPLATE=$(/autograder/venv/bin/python -c \\
    'from shadergrade.resources import data_dir; print(data_dir("student_template"))')
/autograder/venv/bin/shadergrade grade "$TEMPLATE" --assignment {assignment} --software --json >/dev/null || true
"""

RUN = """#!/usr/bin/env bash
# Gradescope runs this for every submission. It always leaves a results.json behind.
ROOT="${{AUTOGRADER_ROOT:-/autograder}}"
SG="${{SHADERGRADE:-$ROOT/venv/bin/shadergrade}}"
# from a folder the submission is not in: nothing in it can change what runs or which assignment grades
cd "$ROOT" || exit 0
mkdir -p "$ROOT/results"
rm -f "$ROOT/results/results.json"
"$SG" grade "$ROOT/submission" --assignment {assignment} --software {shown} \\
    --format gradescope --output "$ROOT/results/results.json"
status=$?
if [ ! -s "$ROOT/results/results.json" ]; then
    message="The autograder could not grade this submission (exit code $status). Please tell your instructor."
    printf '{{"score": 0, "output": "%s", "tests": []}}\\n' "$message" > "$ROOT/results/results.json"
fi
exit 0
"""


def _flags(visibility: Visibility) -> str:
    """The grade options that carry the hidden tests' and the total's visibility into results.json."""
    flags = f"--gradescope-hidden {visibility.hidden_tests}"
    return flags + (f" --gradescope-total {visibility.total}" if visibility.total else "")


def build(*, assignment: str, output: Path, wheel: Path | None = None,
          visibility: Visibility = DEFAULT) -> Path:
    spec = load_assignment(assignment)  # fails early, with the file and line, if it is invalid
    path = resolve(assignment)
    shipped = path.parent.parent == data_dir("cases")
    with tempfile.TemporaryDirectory() as tmp:
        whl = shipped_wheel(wheel, Path(tmp))
        target = shlex.quote(spec.id) if shipped else '"$ROOT/source/assignment"'
        with zipfile.ZipFile(output, "w", zipfile.ZIP_DEFLATED) as z:
            setup = SETUP.replace("{mesa}", mesa_packages()).replace(
                "{assignment}", shlex.quote(spec.id) if shipped else "/autograder/source/assignment")
            run = RUN.format(assignment=target, shown=_flags(visibility))
            for name, text in (("setup.sh", setup), ("run_autograder", run)):
                info = zipfile.ZipInfo(name)
                info.external_attr = 0o755 << 16  # executable, as Gradescope expects
                z.writestr(info, text)
            z.write(whl, whl.name)
            if not shipped:
                for f in sorted(spec.folder.rglob("*")):
                    if f.is_file():
                        z.write(f, f"assignment/{f.relative_to(spec.folder)}")
    return output


def run_zip(zip_path: Path, submission: Path, output: Path) -> dict[str, Any]:
    """Run a built autograder zip as Gradescope would, here: its files in a tree laid out like
    /autograder (source/, submission/, results/), its own wheel installed apart (so the zip's
    shadergrade grades, not this one), its run_autograder run. Returns results.json, copied to
    `output`. Mesa's EGL must be here already (setup.sh installs it on Gradescope)."""
    import json
    import os
    import shutil

    if not zipfile.is_zipfile(zip_path):
        raise InputError(f"{zip_path}: not a zip file")
    if not submission.is_dir():
        raise InputError(f"{submission}: not a folder", hint="give the folder a student would upload")
    with tempfile.TemporaryDirectory(prefix="shadergrade-gradescope-") as tmp:
        root = Path(tmp) / "autograder"
        with zipfile.ZipFile(zip_path) as z:
            names = z.namelist()
            if not {"setup.sh", "run_autograder"} <= set(names):
                raise InputError(f"{zip_path}: no setup.sh and run_autograder: not an autograder zip")
            if any(n.startswith("/") or ".." in Path(n).parts for n in names):
                raise InputError(f"{zip_path}: a path outside the zip's folder")
            z.extractall(root / "source")
        wheels = sorted((root / "source").glob("shadergrade-*.whl"))
        if not wheels:
            raise InputError(f"{zip_path}: holds no shadergrade wheel")
        shutil.copytree(submission, root / "submission", symlinks=True)
        site = Path(tmp) / "site"
        subprocess.run([sys.executable, "-m", "pip", "install", "--no-deps", "-q", "--target", str(site),
                        str(wheels[0])], check=True)
        shim = Path(tmp) / "shadergrade"
        shim.write_text(f"#!/bin/sh\nPYTHONPATH={shlex.quote(str(site))} exec {shlex.quote(sys.executable)} "
                        f"-m shadergrade \"$@\"\n")
        shim.chmod(0o755)
        script = root / "source" / "run_autograder"
        script.chmod(0o755)
        subprocess.run([str(script)], env={**os.environ, "AUTOGRADER_ROOT": str(root), "SHADERGRADE": str(shim)},
                       check=False, timeout=3600)
        results = root / "results" / "results.json"
        output.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(results, output)
        loaded: dict[str, Any] = json.loads(results.read_text(encoding="utf-8"))
        return loaded
