"""How long `shadergrade init` takes (issue 26, point 5: under 2 minutes for a one-light Phong
solution, with progress shown), as an instructor runs it.

Each round runs `python -m shadergrade init` on two solutions, into fresh folders:
lecture:   the lecture's correct Phong hand-in (correct_gl120): a shipped set-up explains it;
own-names: the 2015 framework's hand-in with the students' own names, which init binds by its
           renders before it validates.
Both with validate (the known mistakes on the new scenes), the first round also with --mutants.
The first round starts with the reference cache empty (as on a new machine), the others warm.
Prints each run's seconds and, last, `slowest / 120 s = R` (target: R below 1).
    .venv/bin/python benchmarks/init.py [--rounds 3]
"""

from __future__ import annotations

import argparse
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
FIXTURES = ROOT / "tests" / "fixtures" / "submissions"
SOLUTIONS = {"lecture": FIXTURES / "correct_gl120", "own-names": FIXTURES / "course2015_phong_students_own_names"}
TARGET_S = 120.0


def once(solution: Path, out: Path, env: dict[str, str], *extra: str) -> float:
    start = time.perf_counter()
    done = subprocess.run([sys.executable, "-m", "shadergrade", "init", "--solution", str(solution), "--out",
                           str(out), *extra], capture_output=True, text=True, cwd=ROOT, env=env)
    elapsed = time.perf_counter() - start
    if done.returncode != 0 or "(100.0 %)" not in done.stdout:
        raise SystemExit(f"{solution.name}: init did not finish with the solution at full marks "
                         f"(exit {done.returncode}):\n{done.stdout[-2000:]}\n{done.stderr[-2000:]}")
    return elapsed


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--rounds", type=int, default=3)
    rounds = p.parse_args().rounds
    times: dict[str, list[float]] = {k: [] for k in SOLUTIONS}
    with tempfile.TemporaryDirectory() as tmp:
        env = {**os.environ, "SHADERGRADE_CACHE": str(Path(tmp) / "cache")}  # cold at first
        for r in range(rounds):
            for name, solution in SOLUTIONS.items():
                extra = ("--mutants",) if r == 0 else ()
                t = once(solution, Path(tmp) / f"{name}-{r}", env, *extra)
                times[name].append(t)
                print(f"round {r + 1} {name:10s} {t:6.1f} s{'  (cold cache, --mutants)' if extra else ''}",
                      flush=True)
    for name, ts in times.items():
        print(f"{name:10s} median {statistics.median(ts):6.1f} s, slowest {max(ts):6.1f} s")
    slowest = max(max(ts) for ts in times.values())
    print(f"slowest / {TARGET_S:.0f} s = {slowest / TARGET_S:.2f}")


if __name__ == "__main__":
    main()
