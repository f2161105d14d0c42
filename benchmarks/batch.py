"""Batch speed and memory, measured in one run (the figures are in the README, section Speed).

Generates N synthetic submissions (correct, buggy and broken, in the styles of the fixtures) and
prints:
- a batch with --jobs 1 against a loop of `shadergrade grade` per submission (target >= 3x),
- --jobs 2 against --jobs 1 (target >= 1.7x on a 2-core machine),
- the peak memory of a worker process (target < 300 MB).
All runs share one warm cache folder, so none of them is charged for the first reference renders.

It also prints the CPU time of each batch (all its processes), which explains the --jobs 2
figure: a worker already keeps more than one core busy (its render server draws the next scene
while it compares the last), so on N cores --jobs 2 can be at most N x (--jobs 1 wall time) /
(--jobs 2 CPU time) faster, and the CPU time per student shows whether two workers get in each
other's way (it would grow).

    .venv/bin/python benchmarks/batch.py [-n 50]
"""

from __future__ import annotations

import argparse
import os
import resource
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
FIXTURES = ROOT / "tests" / "fixtures" / "submissions"
MIX = ["correct_gl120", "correct_gl150_out_vec4", "reflect_sign_flipped", "blinn_instead_of_phong",
       "light_not_in_eye_space", "shininess_ignored", "normal_not_renormalised", "compile_error_vec4_to_vec3",
       "correct_gl110_aliases", "ambient_times_ndotl"]


def make_class(n: int, root: Path) -> Path:
    for i in range(n):
        fixture = MIX[i % len(MIX)]
        shutil.copytree(FIXTURES / fixture, root / f"student{i:03d}_{fixture}")
    return root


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
    args = ap.parse_args()
    work = Path(tempfile.mkdtemp(prefix="sg-batch-bench-"))
    submissions = make_class(args.n, work / "class")
    env = {**os.environ, "SHADERGRADE_CACHE": str(work / "cache")}
    sg = [sys.executable, "-m", "shadergrade"]
    timed(sg + ["batch", str(submissions), "--out", str(work / "warm"), "--jobs", "1", "--no-images"], env)  # the cache

    t_loop = 0.0
    for student in sorted(submissions.iterdir()):
        t_loop += timed(sg + ["grade", str(student), "--json"], env)[0]
    batch = sg + ["batch", str(submissions), "--no-images", "--out"]
    t_1, cpu_1 = timed(batch + [str(work / "j1"), "--jobs", "1"], env)
    t_2, cpu_2 = timed(batch + [str(work / "j2"), "--jobs", "2"], env)
    peak_mb = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 1024  # the largest child, KiB on Linux
    cores = os.cpu_count() or 1

    print(f"{args.n} submissions ({len(MIX)} kinds: correct, buggy, broken), warm cache, {cores} CPUs")
    print(f"loop of `shadergrade grade`: {t_loop:6.1f} s")
    print(f"batch --jobs 1:              {t_1:6.1f} s   -> {t_loop / t_1:.2f}x faster than the loop (target >= 3)")
    print(f"batch --jobs 2:              {t_2:6.1f} s   -> {t_1 / t_2:.2f}x faster than --jobs 1 (target >= 1.7)")
    print(f"  cores kept busy:           --jobs 1 {cpu_1 / t_1:.2f}, --jobs 2 {cpu_2 / t_2:.2f} of {cores}")
    per_1, per_2 = 1000 * cpu_1 / args.n, 1000 * cpu_2 / args.n
    print(f"  CPU time per student:      --jobs 1 {per_1:.0f} ms, --jobs 2 {per_2:.0f} ms")
    print(f"  most --jobs 2 could gain:  {cores * t_1 / cpu_2:.2f}x on {cores} cores (the --jobs 2 CPU time spread "
          "over every core)")
    print(f"peak memory of one process:  {peak_mb:6.0f} MB (target < 300)")
    shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    main()
