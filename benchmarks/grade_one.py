"""One full grade vs the floor, measured alternately in one run (the figures are in the README, section Speed).

floor: a bare Python process that imports moderngl, creates the EGL context and draws once.
grade: `python -m shadergrade grade <submission> --json` on the default `phong` assignment,
       term checks included, with the worker isolation the product uses: the template (failing,
       so diagnosis runs) and a correct submission.

floor with the draws: the same, drawing every pass a grade of the phong assignment draws (its
       eight scenes, full and term renders) with the reference shader and reading them back.
floor with the cold grade's draws: the same again, compiling every program a cold grade of the
       passing submission links and drawing every request it draws (recorded in one cold grade,
       raster_limit.recorded): the reference's variants, an inference's probes, the student's
       passes. A cold grade cannot draw less; an assignment that accepts 16 variants draws many
       more frames than the student's.
floor with a warm grade's own draws: the same, recorded in one grade of each submission with the
       cache the rounds use already filled: the student's program (not the reference's) drawing
       its passes, and whatever a grade cannot take from the cache (an inference's probes of the
       student's own names). This is issue 29's "floor with the grade's own draws" taken as its
       words say; the floor with the reference's draws above is kept, since earlier rounds used it.

Prints the medians, and the median of each round's ratios to the floors, the ordinary case
being a student re-running the grader (the validated assignment and the reference renders come
from the cache); targets (issue 29) against the floor with the draws: the template at most
1.5x, a passing submission 1.3x, a cold run (empty cache: validate the YAML, render the
references) 2.0x; issue 15's against the bare floor: 2.0x, 1.8x and 3.5x. Both sides run with
bytecode compiled, as installed. Run it as
    .venv/bin/python benchmarks/grade_one.py [--rounds 11] [--assignment phong [--passing DIR] [--failing DIR]]

On another shipped assignment, the failing submission is the template it ships (cases/NAME/
template), else a fixture, and the passing one a fixture: the first that passes and the first
that fails, its framework's (batch.mix_for) tried first.
"""

from __future__ import annotations

import argparse
import os
import pickle
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
FIXTURES = ROOT / "tests" / "fixtures" / "submissions"
SUBMISSION = FIXTURES / "correct_gl120"
TEMPLATE = ROOT / "student_template"

FLOOR = """
import moderngl, numpy as np
ctx = moderngl.create_standalone_context(backend="egl")
prog = ctx.program(vertex_shader="#version 330\\nin vec2 p; void main() { gl_Position = vec4(p, 0.0, 1.0); }",
                   fragment_shader="#version 330\\nout vec4 c; void main() { c = vec4(1.0); }")
vbo = ctx.buffer(np.array([-1, -1, 1, -1, 0, 1], dtype="f4").tobytes())
vao = ctx.vertex_array(prog, [(vbo, "2f", "p")])
fbo = ctx.simple_framebuffer((256, 256))
fbo.use()
vao.render()
fbo.read()
"""

# The floor with what a grade cannot skip: the same process, drawing every pass of the
# assignment's scenes with the reference shader and reading them back (benchmarks/raster_limit.py),
# with the product's driver setting. A grade is that, plus reading its input and comparing. The
# pickle holds (vertex, fragment, scenes) per program: the reference's alone, or every program a
# cold grade linked (the floor with the cold grade's draws), their framebuffers shared.
FLOOR_DRAWS = """
import os, pickle, sys
os.environ.setdefault("GALLIVM_PERF", "nopt")
import moderngl, numpy as np
sys.path.insert(0, sys.argv[2])
from raster_limit import draw_all
ctx = moderngl.create_standalone_context(backend="egl")
with open(sys.argv[1], "rb") as fh:
    programs = pickle.load(fh)
fbos = {}
for vs, fs, scenes in programs:
    draw_all(ctx, vs, fs, scenes, fbos)()
"""

def timed(cmd: list[str], env: dict[str, str] | None = None, expect: tuple[int, ...] = (0, 1)) -> float:
    t0 = time.perf_counter()
    proc = subprocess.run(cmd, capture_output=True, cwd=ROOT, env=env)
    elapsed = time.perf_counter() - t0
    if proc.returncode not in expect:  # 0: passed, 1: graded, below the passing score (the template)
        sys.exit(f"command exited {proc.returncode}, not {' or '.join(map(str, expect))}: {' '.join(cmd)}\n"
                 f"{proc.stderr.decode()}")
    return elapsed


def submissions(assignment: str) -> tuple[Path, Path]:
    """(passing, failing): for phong, the lecture's correct hand-in and the template; for another
    assignment, the first fixture that passes and the first that is graded and fails, its
    framework's (batch.mix_for) tried first, found by grading them."""
    sys.path.insert(0, str(ROOT / "benchmarks"))
    from batch import BROKEN, mix_for

    if assignment == "phong":
        return SUBMISSION, TEMPLATE
    family = mix_for(assignment)
    found: dict[int, Path] = {}
    shipped = ROOT / "cases" / assignment / "template"
    if shipped.is_dir() and subprocess.run([sys.executable, "-m", "shadergrade", "grade", "--assignment", assignment,
                                            str(shipped)], capture_output=True, cwd=ROOT).returncode == 1:
        found[1] = shipped  # what every student grades first
    for name in [*family, *sorted(p.name for p in FIXTURES.iterdir() if p.name not in family)]:
        if 0 in found and 1 in found:
            break
        if name != BROKEN and (FIXTURES / name).is_dir():
            rc = subprocess.run([sys.executable, "-m", "shadergrade", "grade", "--assignment", assignment,
                                 str(FIXTURES / name)], capture_output=True, cwd=ROOT).returncode
            found.setdefault(rc, FIXTURES / name)
    if 0 not in found or 1 not in found:
        sys.exit(f"{assignment}: no fixture {'passes' if 0 not in found else 'fails'}; "
                 "name them with --passing and --failing")
    return found[0], found[1]


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--rounds", type=int, default=10)
    ap.add_argument("--assignment", default="phong")
    ap.add_argument("--passing", type=Path, help="a submission that passes the assignment")
    ap.add_argument("--failing", type=Path, help="one that fails it (diagnosis runs)")
    args = ap.parse_args()
    passing, failing = args.passing, args.failing
    if passing is None or failing is None:
        found = submissions(args.assignment)
        passing, failing = passing or found[0], failing or found[1]
    # every folder this run makes lies in one, removed at the end (a cold cache is ~130 MB)
    with tempfile.TemporaryDirectory(prefix="sg-grade-one-") as work:
        measure(args.assignment, args.rounds, passing, failing, Path(work))


def measure(assignment: str, rounds: int, passing: Path, failing: Path, work: Path) -> None:
    # Bytecode as an install has it (pip compiles it; an editable install writes it on first use):
    # a shell with PYTHONDONTWRITEBYTECODE would otherwise compile every module on every run.
    os.environ.pop("PYTHONDONTWRITEBYTECODE", None)
    os.environ["PYTHONPYCACHEPREFIX"] = str(work / "pyc")
    floor_cmd = [sys.executable, "-c", FLOOR]
    dumped = work / "passes.pickle"
    subprocess.run([sys.executable, "-c", "import pickle, sys; sys.path.insert(0, sys.argv[2]); "
                    "import raster_limit; pickle.dump([raster_limit.passes(sys.argv[3])], open(sys.argv[1], 'wb'))",
                    str(dumped), str(ROOT / "benchmarks"), assignment], check=True, cwd=ROOT)
    draws_cmd = [sys.executable, "-c", FLOOR_DRAWS, str(dumped), str(ROOT / "benchmarks")]

    def record(submission: Path, into: Path, cache: Path) -> list[str]:
        """Record what one in-process grade of `submission` links and draws with `cache` (empty:
        a cold grade), into `into`; the command that draws it again."""
        subprocess.run([sys.executable, "-c", "import pickle, sys; from pathlib import Path; "
                        "sys.path.insert(0, sys.argv[2]); import raster_limit; "
                        "pickle.dump(raster_limit.recorded(sys.argv[3], Path(sys.argv[4])), open(sys.argv[1], 'wb'))",
                        str(into), str(ROOT / "benchmarks"), assignment, str(submission)],
                       check=True, cwd=ROOT, env={**os.environ, "SHADERGRADE_CACHE": str(cache)})
        return [sys.executable, "-c", FLOOR_DRAWS, str(into), str(ROOT / "benchmarks")]

    cold_draws, own_draws, own_template_draws = (work / f"{name}.pickle" for name in ("cold", "own", "own-template"))
    cold_floor_cmd = record(passing, cold_draws, work / "recording")
    grade = [sys.executable, "-m", "shadergrade", "grade", "--assignment", assignment, "--json"]
    grade_cmd, template_cmd = grade + [str(passing)], grade + [str(failing)]
    # warm the OS and Mesa's caches, and see that the one passes and the other does not
    timed(floor_cmd), timed(draws_cmd), timed(cold_floor_cmd)
    timed(grade_cmd, expect=(0,)), timed(template_cmd, expect=(1,))
    floors, draws, cold_floors, grades, templates, colds = [], [], [], [], [], []
    warm_env = {**os.environ, "SHADERGRADE_CACHE": str(work / "warm")}
    timed(grade_cmd, warm_env), timed(template_cmd, warm_env)  # fills this run's cache
    own_cmd = record(passing, own_draws, work / "warm")
    own_template_cmd = record(failing, own_template_draws, work / "warm")
    timed(own_cmd), timed(own_template_cmd)
    owns, own_templates = [], []
    for _ in range(rounds):
        floors.append(timed(floor_cmd))
        draws.append(timed(draws_cmd))
        cold_floors.append(timed(cold_floor_cmd))
        owns.append(timed(own_cmd))
        own_templates.append(timed(own_template_cmd))
        grades.append(timed(grade_cmd, warm_env))
        templates.append(timed(template_cmd, warm_env))
        colds.append(timed(grade_cmd, {**os.environ, "SHADERGRADE_CACHE": str(work / "cold")}))
        shutil.rmtree(work / "cold")
    f, d, cf, g, t, c, o, ot = (statistics.median(x) for x in
                                (floors, draws, cold_floors, grades, templates, colds, owns, own_templates))

    def drawn(recording: Path) -> str:
        with open(recording, "rb") as fh:
            programs = pickle.load(fh)
        passes = sum(len(values) for _, _, requests in programs for _, values, *_ in requests)
        return f"{len(programs)} programs, {passes} passes"

    print(f"floor (python + moderngl + EGL context + one draw): median {f * 1000:.0f} ms over {rounds}")
    print(f"{assignment}: passing {passing.name}, failing {failing.name}")
    print(f"floor with the grade's draws (every pass, read back): median {d * 1000:.0f} ms")
    print(f"floor with the cold grade's draws ({drawn(cold_draws)}): median {cf * 1000:.0f} ms")
    print(f"floor with a warm grade's own draws: passing ({drawn(own_draws)}) median {o * 1000:.0f} ms, "
          f"failing ({drawn(own_template_draws)}) median {ot * 1000:.0f} ms")
    print(f"failing (the shipped template, or a fixture):      median {t * 1000:.0f} ms")
    print(f"passing submission (every scene, term checks):     median {g * 1000:.0f} ms")
    print(f"passing, cold cache (validate YAML, references):   median {c * 1000:.0f} ms")

    # Each ratio is taken within its round (the floor and the grade a second apart), then the
    # median over the rounds: the machine's slow spells last minutes and move every time of a
    # round alike, so this is steadier than a ratio of medians taken minutes apart.
    def ratio(xs: list[float], base: list[float]) -> float:
        return statistics.median(x / b for x, b in zip(xs, base, strict=True))

    print(f"ratios to the floor: template {ratio(templates, floors):.2f} (target <= 2.0), "
          f"passing {ratio(grades, floors):.2f} (target <= 1.8), cold {ratio(colds, floors):.2f} (target <= 3.5)")
    print(f"ratios to the floor with the draws: template {ratio(templates, draws):.2f} (target <= 1.5), "
          f"passing {ratio(grades, draws):.2f} (target <= 1.3), cold {ratio(colds, draws):.2f} (target <= 2.0)")
    print(f"ratio to the floor with the cold grade's draws: cold {ratio(colds, cold_floors):.2f} (proposed <= 2.0)")
    print(f"ratios to the floor with a warm grade's own draws: template {ratio(templates, own_templates):.2f} "
          f"(target <= 1.5), passing {ratio(grades, owns):.2f} (target <= 1.3)")

    # the proposed restatement of the single-grade targets: what a grade adds to its floor, in ms
    # (the per-grade constants weigh more in a ratio to an assignment that draws little)
    def added(xs: list[float], base: list[float]) -> float:
        return 1000 * statistics.median(x - b for x, b in zip(xs, base, strict=True))

    print(f"ms added to the floor with the draws: template {added(templates, draws):.0f}, "
          f"passing {added(grades, draws):.0f}; to the cold grade's draws: cold {added(colds, cold_floors):.0f}; "
          f"to a warm grade's own draws: template {added(templates, own_templates):.0f}, "
          f"passing {added(grades, owns):.0f}")


if __name__ == "__main__":
    main()
