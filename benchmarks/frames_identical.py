"""Proof that a driver setting leaves every frame as it was, bit for bit.

Renders, with the shader cache of shadergrade off, every frame grading can need on every shipped
assignment: the reference in every accepted variant and every catalogue mistake on every scene,
full and term passes, and every fixture submission of tests/fixtures that links, on every scene
it can draw. It does so twice, in two fresh processes, with the variable set empty (the driver's
default) and with the setting, and compares a hash of each assignment's frames (8-bit planes,
coverage, non-finite pixels).

    .venv/bin/python benchmarks/frames_identical.py GALLIVM_PERF=nopt

Prints one line per assignment and, last, `identical: yes` or `identical: NO`.
"""

from __future__ import annotations

import hashlib
import os
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def hashes() -> None:
    from shadergrade.assignment import load_assignment
    from shadergrade.gl.context import GLContext
    from shadergrade.grading.run import no_value
    from shadergrade.grading.session import Session, bind, submit_student
    from shadergrade.reference import variants
    from shadergrade.resources import shipped_assignments
    from shadergrade.submission import load_submission

    gl = GLContext.get()
    fixtures = sorted(p for p in (ROOT / "tests" / "fixtures" / "submissions").iterdir()
                      if p.is_dir() and "loop" not in p.name)  # the endless loops only time out
    for name in shipped_assignments():
        a, h, count = load_assignment(name), hashlib.sha256(), 0
        r = Session(gl)
        for scene in a.scenes:
            terms = (None, *r.scene_plan(a, scene).terms)
            for v in variants(a.spec):
                for m in (None, *a.mistakes):
                    for f in r.reference_frames(a, scene, v, terms, m):
                        h.update(f.planes.tobytes() + f.covered.tobytes() + f.nonfinite.tobytes())
                        count += 1
        for folder in fixtures:
            sub = load_submission(folder, a.spec.files)
            if not sub.complete or sub.problems:
                continue
            bound = bind(gl, sub.vertex, sub.fragment, a)
            if isinstance(bound, list) or not bound.plan.ok:
                continue
            for scene in a.scenes:
                if not no_value(bound.plan, scene):
                    for f in submit_student(r, a, scene, bound).result():
                        h.update(f.planes.tobytes() + f.covered.tobytes() + f.nonfinite.tobytes())
                        count += 1
            gl.release(bound.program)
        print(f"{name} {count} {h.hexdigest()}", flush=True)


def main(setting: str) -> int:
    key, _, value = setting.partition("=")
    runs = []
    # the baseline sets it empty, the driver's default: an unset one would get shadergrade's own
    # default (render.GLContext sets GALLIVM_PERF=nopt), and prove nothing
    for setting_value in ("", value):
        env = {**os.environ, "SHADERGRADE_CACHE": "off", key: setting_value}
        out = subprocess.run([sys.executable, __file__, "--hashes"], capture_output=True, text=True, env=env,
                             cwd=ROOT, check=True).stdout
        runs.append(dict(line.split(" ", 1) for line in out.splitlines()))
    same = True
    for name in runs[0]:
        ok = runs[0][name] == runs[1].get(name)
        same &= ok
        print(f"{name:<28} {runs[0][name].split()[0]:>6} frames  {'same' if ok else 'DIFFERENT'}")
    print(f"identical: {'yes' if same else 'NO'} ({setting})")
    return 0 if same else 1


if __name__ == "__main__":
    if sys.argv[1:] == ["--hashes"]:
        hashes()
    else:
        sys.exit(main(sys.argv[1]))
