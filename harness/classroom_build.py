"""`shadergrade classroom build`: an assignment's template repository for GitHub Classroom, with
this shadergrade's wheel inside it, so every student is graded by the same version and no
package index is asked.

From student_template/ it writes:
- the starting shaders: the assignment's own `template/` where it has one, else the lecture's,
  under the assignment's first file names;
- `shadergrade.yaml` naming the assignment (a shipped one: what `check` on a laptop grades with);
- `.github/workflows/classroom.yml` pinned to the assignment, which installs the wheel from
  `.github/shadergrade/` and keeps the reference frames between pushes (actions/cache, keyed by
  that wheel, the assignment and Mesa);
- `.github/shadergrade/shadergrade-VERSION-py3-none-any.whl`, and for an assignment folder its
  files in `.github/shadergrade/assignment/`, which the workflow copies out of the repository
  (check refuses an assignment inside it) and pins. All of it lies under `.github/`, the path the
  instructor protects in Classroom (docs/ci.md).
"""

from __future__ import annotations

import shutil
import tempfile
from dataclasses import dataclass
from pathlib import Path

from .assignment import load_assignment, resolve
from .errors import InputError
from .resources import data_dir
from .wheel import shipped_wheel

WORKFLOW = Path(".github/workflows/classroom.yml")
VENDOR = Path(".github/shadergrade")
_PIN = "      SHADERGRADE_ASSIGNMENT: phong\n"
_COPY_STEP = """      - name: The course's assignment, outside the repository (check refuses one inside it)
        run: |
          cp -r .github/shadergrade/assignment "$RUNNER_TEMP/shadergrade-assignment"
          echo "SHADERGRADE_ASSIGNMENT=$RUNNER_TEMP/shadergrade-assignment" >> "$GITHUB_ENV"
"""
_CHECK_STEP = "      - name: shadergrade\n        id: shadergrade\n"


@dataclass(frozen=True)
class Built:
    folder: Path
    wheel: Path
    assignment: str  # the pin: a shipped name, or the folder's copy outside the repository
    starting: str  # where the starting shaders came from


def _workflow(text: str, shipped: str | None) -> str:
    """The template's workflow pinned to the assignment: its name, or (a folder) a step that copies
    the folder the build vendored out of the repository and pins that."""
    if _PIN not in text or _CHECK_STEP not in text:
        raise InputError("student_template's workflow is not the one classroom build knows how to pin",
                         hint="reinstall shadergrade")
    if shipped is not None:
        return text.replace(_PIN, f"      SHADERGRADE_ASSIGNMENT: {shipped}\n")
    # set by the copy step through $GITHUB_ENV: a value in the workflow's env would take precedence
    lines = text.replace(_PIN, "").splitlines(keepends=True)
    pin_comment = [i for i, line in enumerate(lines) if "The assignment this repository is graded against" in line]
    for i in reversed(pin_comment):  # its two comment lines go with it
        del lines[i:i + 2]
    return "".join(lines).replace(_CHECK_STEP, _COPY_STEP + _CHECK_STEP)


def build(*, assignment: str, out: Path, wheel: Path | None = None) -> Built:
    spec = load_assignment(assignment)  # fails early, with the file and line, if it is invalid
    folder = resolve(assignment).parent
    shipped = spec.id if folder.parent == data_dir("cases") else None
    if out.exists() and (not out.is_dir() or any(out.iterdir())):
        raise InputError(f"{out}: exists and is not empty", hint="give a new folder for the template repository")
    template = data_dir("student_template")
    with tempfile.TemporaryDirectory() as tmp:
        whl = shipped_wheel(wheel, Path(tmp))
        out.mkdir(parents=True, exist_ok=True)
        for name in ("README.md", ".github"):
            src = template / name
            if src.is_dir():
                shutil.copytree(src, out / name)
            else:
                shutil.copyfile(src, out / name)
        own = folder / "template"
        vertex, fragment = spec.spec.files.vertex[0], spec.spec.files.fragment[0]
        if own.is_dir():
            for f in sorted(own.iterdir()):
                if f.is_file() and f.name != "shadergrade.yaml":
                    shutil.copyfile(f, out / f.name)
            names = sorted(p.name for p in own.iterdir() if p.is_file() and p.name != "shadergrade.yaml")
            starting = f"the assignment's own template/ ({', '.join(names)})"
        else:
            shutil.copyfile(template / "phong.vert", out / vertex)
            shutil.copyfile(template / "phong.frag", out / fragment)
            starting = f"the lecture's Phong template as {vertex} and {fragment} (the assignment has no template/)"
        if (vertex, fragment) != ("phong.vert", "phong.frag"):  # the README speaks of the lecture's files
            readme = out / "README.md"
            readme.write_text(f"> In this assignment your shaders are `{vertex}` and `{fragment}`.\n\n"
                              + readme.read_text(encoding="utf-8"), encoding="utf-8")
        config = out / "shadergrade.yaml"
        if shipped is not None:
            config.write_text("# Which assignment `shadergrade check` grades this repository against.\n"
                              f"assignment: {shipped}\n", encoding="utf-8")
        else:  # only a shipped name may stand here: a folder the student could change is no pin
            config.write_text("# This course's scenes are in .github/shadergrade/assignment/; the workflow pins "
                              "them.\n# Try your shaders with:\n"
                              "#   shadergrade grade . --assignment .github/shadergrade/assignment\n", encoding="utf-8")
        workflow = out / WORKFLOW
        workflow.write_text(_workflow(workflow.read_text(encoding="utf-8"), shipped), encoding="utf-8")
        (out / VENDOR).mkdir(parents=True, exist_ok=True)
        target = out / VENDOR / whl.name
        shutil.copyfile(whl, target)
        if shipped is None:
            shutil.copytree(folder, out / VENDOR / "assignment", ignore=shutil.ignore_patterns(".*", "__pycache__"))
    return Built(out, target, shipped or "$RUNNER_TEMP/shadergrade-assignment", starting)
