"""Batch speed and memory, measured in one run (design §10).

Generates N synthetic submissions (correct, buggy and broken, in the styles of the fixtures) and
prints:
- a batch with --jobs 1 against a loop of `shadergrade grade` per submission (target >= 3x),
- --jobs 2 against --jobs 1 (target >= 1.7x on a 2-core machine),
- the peak memory of a worker process (target < 300 MB).
All runs share one warm cache folder, so none of them is charged for the first reference renders.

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


def timed(cmd: list[str], env: dict[str, str]) -> float:
    t0 = time.perf_counter()
    subprocess.run(cmd, env=env, cwd=ROOT, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, check=False)
    return time.perf_counter() - t0


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("-n", type=int, default=50)
    args = ap.parse_args()
    work = Path(tempfile.mkdtemp(prefix="sg-batch-bench-"))
    submissions = make_class(args.n, work / "class")
    env = {**os.environ, "SHADERGRADE_CACHE": str(work / "cache")}
    sg = [sys.executable, "-m", "harness"]
    timed(sg + ["batch", str(submissions), "--out", str(work / "warm"), "--jobs", "1", "--no-images"], env)

    t_loop = 0.0
    for student in sorted(submissions.iterdir()):
        t_loop += timed(sg + ["grade", str(student), "--json"], env)
    t_1 = timed(sg + ["batch", str(submissions), "--out", str(work / "j1"), "--jobs", "1", "--no-images"], env)
    t_2 = timed(sg + ["batch", str(submissions), "--out", str(work / "j2"), "--jobs", "2", "--no-images"], env)
    peak_mb = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 1024  # the largest child, KiB on Linux

    print(f"{args.n} submissions ({len(MIX)} kinds: correct, buggy, broken), warm cache, {os.cpu_count()} CPUs")
    print(f"loop of `shadergrade grade`: {t_loop:6.1f} s")
    print(f"batch --jobs 1:              {t_1:6.1f} s   -> {t_loop / t_1:.2f}x faster than the loop (target >= 3)")
    print(f"batch --jobs 2:              {t_2:6.1f} s   -> {t_1 / t_2:.2f}x faster than --jobs 1 (target >= 1.7)")
    print(f"peak memory of one process:  {peak_mb:6.0f} MB (target < 300)")
    shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    main()
