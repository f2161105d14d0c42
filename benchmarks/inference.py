"""What binding names nothing sets by the render costs (issue 26, point 5), measured alternately in
one run.

inferred: `python -m shadergrade grade` of the 2015 framework's hand-in with the students' own
          names (`Position`, `Color`, `reflectionCoefficient`), which the grade binds by its probe
          renders (grading/infer.py).
named:    the same hand-in with the names the alias table knows (course2015_phong_correct): no
          probe renders at all.

Both on course2015-phong, with the cache warm (a student running the grader again), so the
difference is the probes. Prints the medians and, last, the median of each round's ratio
`inferred / named` (target: at most 1.30).
    .venv/bin/python benchmarks/inference.py [--rounds 11]
"""

from __future__ import annotations

import argparse
import statistics
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
FIXTURES = ROOT / "tests" / "fixtures" / "submissions"
RUNS = {"inferred": FIXTURES / "course2015_phong_students_own_names", "named": FIXTURES / "course2015_phong_correct"}


def once(folder: Path) -> float:
    start = time.perf_counter()
    done = subprocess.run([sys.executable, "-m", "shadergrade", "grade", str(folder), "--assignment",
                           "course2015-phong", "--json"], capture_output=True, text=True, cwd=ROOT)
    elapsed = time.perf_counter() - start
    if done.returncode != 0 or '"score": 1.0' not in done.stdout:
        raise SystemExit(f"{folder.name}: not graded full marks (exit {done.returncode}):\n{done.stderr[-2000:]}")
    return elapsed


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--rounds", type=int, default=11)
    args = parser.parse_args()
    for folder in RUNS.values():  # warm: the validated assignment and the reference renders cached
        once(folder)
    times: dict[str, list[float]] = {k: [] for k in RUNS}
    ratios = []
    for _ in range(args.rounds):
        for name, folder in RUNS.items():
            times[name].append(once(folder))
        ratios.append(times["inferred"][-1] / times["named"][-1])
    for name, ts in times.items():
        print(f"{name:9} median {statistics.median(ts):.3f} s over {len(ts)} runs")
    print(f"inferred / named = {statistics.median(ratios):.2f} (median of {len(ratios)} rounds; target <= 1.30)")


if __name__ == "__main__":
    main()
