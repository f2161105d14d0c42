"""Batch speed and memory, measured in one run (the figures are in the README, section Speed).

Generates N synthetic submissions (correct, buggy and broken, in the styles of the fixtures; each
with a comment of its own, so that none is a byte-identical copy graded once) and prints:
- a batch with --jobs 1 against a loop of `shadergrade grade` per submission (target >= 3x),
- --jobs 2: the cores it keeps busy (target >= 1.85 of 2) and its CPU per student against
  --jobs 1 (target within 5 %),
- the peak memory of the largest process it ran (benchmarks/memory.py has the batch's own),
- last, the batch's CPU per student against the raster limit plus compiling, the same passes
  drawn and read back in a tight moderngl loop and the students' programs compiled
  (benchmarks/raster_limit.py; issue 29's target <= 1.4): the median of the rounds' ratios, as
  for --jobs 2 against --jobs 1. The raster limit is timed without any start-up (its context,
  its program and its uploads are made outside the clock), so the batch's CPU per student is
  taken the same way: what a student adds, the CPU of the class of N less that of a class of
  N/5 (the same kinds), divided by the students between them. The start-up (a worker's imports,
  the assignment, every reference and mistake frame once; the report) is printed apart, with
  the whole batch's CPU divided by N.
`--save-grades FILE` keeps the --jobs 1 grades.csv, to show that a change leaves every grade as it was.
All runs share one warm cache folder, so none of them is charged for the first reference renders.
Before each run, every student's files get a new last comment: Mesa keeps compiled programs in
its own disk cache (~/.cache/mesa_shader_cache), keyed by the source text, and a class graded
again would skip compiling (3 instead of about 40 ms a student), which a class graded for the
first time never does.

It also prints the CPU time of each batch (all its processes), which explains the --jobs 2
figure: a worker already keeps more than one core busy (its render server draws the next scene
while it compares the last), so on N cores --jobs 2 can be at most N x (--jobs 1 wall time) /
(--jobs 2 CPU time) faster, and the CPU time per student shows whether two workers get in each
other's way (it would grow).

    .venv/bin/python benchmarks/batch.py [-n 50] [--rounds 3] [--assignment phong] [--no-loop]

Issue 29 asks for the cores --jobs 2 keeps busy in a class of 500: `-n 500 --no-loop` (without the
loop of 500 single grades, which takes longer than the rest of it).

--assignment grades a class of that shipped assignment's framework (mix_for says which fixtures).
"""

from __future__ import annotations

import argparse
import atexit
import os
import resource
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from collections.abc import Callable
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
FIXTURES = ROOT / "tests" / "fixtures" / "submissions"
# the lecture's course (phong, gouraud, ...): its styles, correct and buggy, and one that does not compile
MIX = ["correct_gl120", "correct_gl150_out_vec4", "reflect_sign_flipped", "blinn_instead_of_phong",
       "light_not_in_eye_space", "shininess_ignored", "normal_not_renormalised", "compile_error_vec4_to_vec3",
       "correct_gl110_aliases", "ambient_times_ndotl"]
BROKEN = "compile_error_vec4_to_vec3"  # a compile error is one in every framework


def mix_for(assignment: str) -> list[str]:
    """The hand-ins written for an assignment's framework: the fixtures named after the longest
    start of its name that names at least three (angel-phong: angel_phong*; course2013-gouraud-
    diffuse: course2013*), with the broken one; the lecture's MIX for the lecture's assignments,
    whose fixtures carry no framework's name."""
    words = assignment.split("-")
    for k in range(len(words), 0, -1):
        stem = "_".join(words[:k])
        family = sorted(p.name for p in FIXTURES.iterdir() if p.name == stem or p.name.startswith(stem + "_"))
        if len(family) >= 3:
            return [*family, BROKEN]
    return MIX


SMALL = 5  # the small class is a fifth of the class: its CPU, less, is the start-up


def make_class(n: int, root: Path, mix: list[str]) -> Path:
    for i in range(n):
        fixture = mix[i % len(mix)]
        folder = root / f"student{i:03d}_{fixture}"
        shutil.copytree(FIXTURES / fixture, folder)
        for f in folder.iterdir():
            f.write_text(f.read_text() + f"// student {i}\n")
    return root


def restamp(root: Path, run: str) -> None:
    """A new last comment in every file of the class: programs the driver has never compiled."""
    for folder in root.iterdir():
        for f in folder.iterdir():
            text = f.read_text()
            if "\n// run " in text:
                text = text[:text.rindex("\n// run ") + 1]
            f.write_text(text + f"// run {run}\n")


def linking(n: int, mix: list[str]) -> int:
    """How many students of a class of n draw anything (BROKEN does not compile)."""
    return sum(1 for i in range(n) if mix[i % len(mix)] != BROKEN)


def own_limit(assignment: str, mix: list[str], n: int, env: dict[str, str]) -> float:
    """The raster limit of a class of n drawn with each student's own program (raster_limit.py
    --own, once per kind), in ms a student: the kinds as often as the class has them."""
    out = subprocess.run([sys.executable, str(ROOT / "benchmarks" / "raster_limit.py"), assignment, "--own",
                          *(str(FIXTURES / kind) for kind in mix)], capture_output=True, text=True, cwd=ROOT,
                         env=env, check=True)
    ms = {Path(folder).name: 0.0 if x == "-" else float(x)
          for x, folder in (line.split(" ", 1) for line in out.stdout.splitlines())}
    return sum(ms[mix[i % len(mix)]] for i in range(n)) / n


def timed(cmd: list[str], env: dict[str, str]) -> tuple[float, float]:
    """(wall, CPU) seconds; the CPU time is that of the command and every process it waited for."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.perf_counter()
    subprocess.run(cmd, env=env, cwd=ROOT, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, check=False)
    wall = time.perf_counter() - t0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    return wall, (after.ru_utime + after.ru_stime) - (before.ru_utime + before.ru_stime)


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("-n", type=int, default=50)
    ap.add_argument("--rounds", type=int, default=3, help="--jobs 1 and --jobs 2 taken in turn; medians")
    ap.add_argument("--save-grades", type=Path)
    ap.add_argument("--no-loop", action="store_true",
                    help="leave out the loop of `shadergrade grade` (a class of 500: the cores --jobs 2 keeps busy)")
    ap.add_argument("--assignment", default="phong",
                    help="a shipped assignment; its framework's fixtures make the class")
    args = ap.parse_args()
    mix = mix_for(args.assignment)
    n_small = max(len(mix), args.n // SMALL)
    if args.n <= n_small:
        ap.error(f"-n {args.n}: give more students than the small class's {n_small} (what a student adds is "
                 "the difference over the students between them)")
    work = Path(tempfile.mkdtemp(prefix="sg-batch-bench-"))
    atexit.register(shutil.rmtree, work, ignore_errors=True)  # its classes and caches: several hundred MB
    submissions = make_class(args.n, work / "class", mix)
    small = make_class(n_small, work / "small", mix)  # the first students of the class: the same kinds
    # bytecode as an install has it (grade_one.py says why); a cache folder of this run's own
    env = {k: v for k, v in os.environ.items() if k != "PYTHONDONTWRITEBYTECODE"}
    env.update(SHADERGRADE_CACHE=str(work / "cache"), PYTHONPYCACHEPREFIX=str(work / "pyc"))
    sg = [sys.executable, "-m", "shadergrade"]
    on = ["--assignment", args.assignment]
    timed(sg + ["batch", str(submissions), *on, "--out", str(work / "warm"), "--jobs", "1", "--no-images"],
          env)  # the cache

    t_loop = 0.0
    if not args.no_loop:
        restamp(submissions, f"loop {time.time_ns()}")
        for student in sorted(submissions.iterdir()):
            t_loop += timed(sg + ["grade", str(student), *on, "--json"], env)[0]
    batch = sg + ["batch", str(submissions), *on, "--no-images", "--out"]
    runs: dict[int, list[tuple[float, float]]] = {1: [], 2: []}
    smalls: list[float] = []  # the small class's CPU, --jobs 1
    limits: list[tuple[float, float]] = []
    owns: list[float] = []  # the raster limit of the students' own programs, ms a student
    for r in range(args.rounds):  # in turn, so that the machine's noise falls on all alike
        for jobs in (1, 2):
            restamp(submissions, f"{r} {jobs} {time.time_ns()}")
            runs[jobs].append(timed(batch + [str(work / f"j{jobs}-{r}"), "--jobs", str(jobs)], env))
        restamp(small, f"{r} small {time.time_ns()}")
        smalls.append(timed(sg + ["batch", str(small), *on, "--no-images", "--out", str(work / f"s-{r}"),
                                  "--jobs", "1"], env)[1])
        limit = subprocess.run([sys.executable, str(ROOT / "benchmarks" / "raster_limit.py"), args.assignment,
                                str(linking(args.n, mix)), "1"], capture_output=True, text=True, cwd=ROOT, env=env,
                               check=True)
        limits.append(tuple(float(x) / args.n for x in limit.stdout.split()[-2:]))  # type: ignore[arg-type]
        owns.append(own_limit(args.assignment, mix, args.n, env))
    t_1, cpu_1 = (statistics.median(x) for x in zip(*runs[1], strict=True))
    t_2, cpu_2 = (statistics.median(x) for x in zip(*runs[2], strict=True))
    draws_ms, compile_ms = (statistics.median(x) for x in zip(*limits, strict=True))
    peak_mb = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 1024  # the largest child, KiB on Linux
    cores = os.cpu_count() or 1

    if args.save_grades:
        shutil.copy(work / "j1-0" / "grades.csv", args.save_grades)

    print(f"{args.assignment}: {args.n} submissions ({len(mix)} kinds: correct, buggy, broken), warm cache, "
          f"programs new to the driver, {cores} CPUs, medians of {args.rounds} batches each")
    if args.no_loop:
        print(f"batch --jobs 1:              {t_1:6.1f} s   (the loop of `shadergrade grade` left out: --no-loop)")
    else:
        print(f"loop of `shadergrade grade`: {t_loop:6.1f} s")
        print(f"batch --jobs 1:              {t_1:6.1f} s   -> {t_loop / t_1:.2f}x faster than the loop (target >= 3)")
    print(f"batch --jobs 2:              {t_2:6.1f} s   -> {t_1 / t_2:.2f}x faster than --jobs 1")
    print(f"  cores kept busy:           --jobs 1 {cpu_1 / t_1:.2f}, --jobs 2 {cpu_2 / t_2:.2f} of {cores} "
          "(target >= 1.85 of 2)")
    per_1, per_2 = 1000 * cpu_1 / args.n, 1000 * cpu_2 / args.n

    # Ratios are taken within each round (its batches and its raster limit minutes apart at most),
    # then the median over the rounds: the machine's slow spells move a round's figures alike.
    def ratio(part: Callable[[int], float]) -> float:
        return statistics.median(part(r) for r in range(args.rounds))

    jobs_2 = ratio(lambda r: runs[2][r][1] / runs[1][r][1])
    print(f"  CPU time per student:      --jobs 1 {per_1:.0f} ms, --jobs 2 {per_2:.0f} ms "
          f"({100 * (jobs_2 - 1):+.0f} %; target within 5 %)")
    print(f"peak memory of one process:  {peak_mb:6.0f} MB (the largest this script waited for, a `grade` of the "
          "loop, if run, included; benchmarks/memory.py tells a batch's workers and render servers apart)")
    print(f"raster limit per student:    {draws_ms:6.0f} ms (the same passes in a tight moderngl loop), and "
          f"{compile_ms:.0f} ms to compile a program never seen (each student's is one)")
    # what a student adds: the class less the small class (the same mix of kinds, so the same
    # share that links), over the students between them
    added = [1000 * (runs[1][r][1] - smalls[r]) / (args.n - n_small) for r in range(args.rounds)]
    start_up = statistics.median(runs[1][r][1] - added[r] * args.n / 1000 for r in range(args.rounds))
    own = statistics.median(owns)
    print(f"  with the students' own programs: {own:.0f} ms a student (the reference's draws cost more or less "
          "than a framework's own code)")
    print(f"start-up of a batch:         {start_up:6.2f} s of CPU, {1000 * start_up / args.n:.0f} ms a student of "
          f"{args.n} (a class of {n_small}: {statistics.median(smalls):.2f} s in all)")
    whole = ratio(lambda r: 1000 * runs[1][r][1] / args.n / (limits[r][0] + limits[r][1]))
    print(f"cpu per student with the start-up / (raster limit + compiling) = {whole:.2f}")
    per_limit = ratio(lambda r: added[r] / limits[r][0])
    print(f"cpu per student / raster limit = {per_limit:.2f} (issue 15's target <= 1.25)")
    print(f"cpu per student / (the students' own raster limit + compiling) = "
          f"{ratio(lambda r: added[r] / (owns[r] + limits[r][1])):.2f}")
    print(f"cpu per student ({statistics.median(added):.0f} ms, what a student adds) / (raster limit + compiling) = "
          f"{ratio(lambda r: added[r] / (limits[r][0] + limits[r][1])):.2f}")


if __name__ == "__main__":
    main()
