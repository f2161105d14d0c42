"""Time limits give the same verdict on every run (issue 23, point 5).

A render that runs out of its CPU limit is drawn again, once, on a fresh render server, with
limits.RETRY_FACTOR times the limit; a compile (llvmpipe's machine code included, which the
driver makes at the first draw unless its shader cache holds it) has a limit of its own and is not
part of the submission's time. So a shader near the limit, graded five times while the machine is
busy, gets one verdict, and what Mesa's shader cache holds changes none.
"""

from __future__ import annotations

import json
import multiprocessing as mp
import shutil
import time

import pytest

from conftest import ROOT, SUBMISSIONS, cli

pytestmark = pytest.mark.usefixtures("session")


def one_scene_course(folder, case_timeout_s: float, size: int | None = None):
    """phong with only its first scene (drawn `size` pixels square, if given), and a CPU limit of
    `case_timeout_s` a scene."""
    shutil.copytree(ROOT / "cases" / "phong", folder)
    scenes = sorted((folder / "scenes").glob("*.yaml"))
    for scene in scenes[1:]:
        scene.unlink()
    if size is not None:
        scenes[0].write_text(scenes[0].read_text() + f"size: [{size}, {size}]\n")
    spec = folder / "assignment.yaml"
    spec.write_text(spec.read_text() + f"case_timeout_s: {case_timeout_s:.4f}\n")
    return folder


def shader(folder, body: str):
    """The correct shader with `body` before its output (`spec` in scope)."""
    folder.mkdir(parents=True, exist_ok=True)
    shutil.copy(SUBMISSIONS / "correct_gl120" / "phong.vert", folder / "phong.vert")
    text = (SUBMISSIONS / "correct_gl120" / "phong.frag").read_text()
    (folder / "phong.frag").write_text(text.replace("    vec4 ambient  =", f"{body}\n    vec4 ambient  =", 1))
    return folder


LOOP = ("    float acc = spec;\n    for (int i = 0; i < {n}; i++) acc = fract(acc * 1.0001 + 0.1);\n"
        "    spec += acc * 1e-9;")
# a long shader behind a branch no scene takes: slow to compile, quick to draw
LONG = "    if (shininess < -1.0) {{\n" + "\n".join(f"        spec += sin(spec * {i}.1 + vPos.x) * 0.001;"
                                            for i in range(400)) + "\n    }}"


def cpu_of_one_scene(session, folder) -> float:
    """What the first scene's request costs this machine's render process (CPU s), measured here."""
    from shadergrade.assignment import load_assignment
    from shadergrade.grading.session import bind, submit_student
    from shadergrade.submission import load_submission

    a = load_assignment("phong")
    sub = load_submission(folder, a.spec.files)
    bound = bind(session.gl, sub.vertex, sub.fragment, a)
    submit_student(session, a, a.scenes[0], bound).result()  # the first draw may still compile a little
    times = []
    for _ in range(3):
        t = time.process_time()
        submit_student(session, a, a.scenes[0], bound).result()
        times.append(time.process_time() - t)
    session.gl.release(bound.program)
    return sorted(times)[1]


def _burn(stop) -> None:  # the machine is busy: a batch beside it, a student's build
    x = 0
    while not stop.is_set():
        x = (x * 31 + 7) % 1000003


def verdicts(folder, course, runs: int, env: dict[str, str] | None = None) -> list[tuple]:
    out = []
    for _ in range(runs):
        r = json.loads(cli("grade", str(folder), "--assignment", str(course), "--json", cwd=folder, env=env).stdout)
        out.append(tuple((c["status"], c["points"], c["error_kind"]) for c in r["cases"]))
    return out


def test_a_shader_near_the_limit_gets_one_verdict_on_a_busy_machine(session, tmp_path):
    folder = shader(tmp_path / "near", LOOP.format(n=1500))
    cost = cpu_of_one_scene(session, folder)
    stop = mp.Event()
    burners = [mp.Process(target=_burn, args=(stop,), daemon=True) for _ in range(2)]
    for b in burners:
        b.start()
    try:
        # the limit at what it needs: the first try runs out about every other time, the second never
        near = verdicts(folder, one_scene_course(tmp_path / "near-course", cost), 5)
        # far beyond the limit: out of time on the second try as on the first, every time
        far = verdicts(folder, one_scene_course(tmp_path / "far-course", cost / 5), 2)
    finally:
        stop.set()
        for b in burners:
            b.join(5)
    assert len(set(near)) == 1 and near[0] == (("pass", 10, None),), (cost, near)
    assert len(set(far)) == 1 and far[0][0][2] == "timeout", (cost, far)


def test_what_mesas_shader_cache_holds_changes_no_verdict(session, tmp_path):
    folder = shader(tmp_path / "long", LONG)
    # A limit well under a cold compile of this shader (0.8 to 0.9 s of CPU here), on a scene
    # small enough that its render is well under the limit (at 256 x 256 it costs about 0.6 s of
    # CPU, so the verdict depended on how busy the machine was): only a compile counted against
    # the render's limit could then run out of time.
    course = one_scene_course(tmp_path / "course", 0.3, size=64)
    seen = []
    for pair in range(2):
        cache = {"MESA_SHADER_CACHE_DIR": str(tmp_path / f"mesa-{pair}"), "MESA_SHADER_CACHE_DISABLE": "false"}
        cold, warm = (verdicts(folder, course, 1, env=cache)[0] for _ in range(2))
        seen += [cold, warm]
        assert any((tmp_path / f"mesa-{pair}").rglob("*")), "the warm run had nothing cached: the test proves nothing"
    assert len(set(seen)) == 1 and seen[0] == (("pass", 10, None),), seen
