"""The class report's likeness flags for a large class, measured in one run.

Every report (`batch`, `report`, `merge`) flags the pairs of students whose shaders are alike.
Comparing every pair grows with the square of the class; batch/similarity.py's prefix filter
finds the same pairs (tests/test_similarity.py) from far fewer comparisons. Prints, for a class
of N near copies of the fixtures (each with a few edits of its own), both times and their ratio.

    .venv/bin/python benchmarks/similarity.py [-n 500]
"""

from __future__ import annotations

import argparse
import itertools
import random
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def near_copies(n: int, seed: int = 1) -> dict[str, str]:
    from shadergrade.assignment import load_assignment
    from shadergrade.batch.similarity import fingerprint
    from shadergrade.submission import load_submission

    files = load_assignment("phong").spec.files
    prints = []
    for folder in sorted((ROOT / "tests" / "fixtures" / "submissions").iterdir()):
        try:
            sub = load_submission(folder, files)
        except Exception:  # a fixture of a broken hand-in
            continue
        prints.append(fingerprint(sub.vertex, sub.fragment))
    rng = random.Random(seed)
    out = {}
    for i in range(n):
        t = rng.choice(prints).split()
        for _ in range(rng.randint(0, 12)):
            k = rng.randrange(len(t))
            edit = [[], [t[k], rng.choice(["0.5", "+", "$9", "max", ";"])], [rng.choice(["$3", "dot"])]]
            t[k:k + 1] = rng.choice(edit)  # a token dropped, one added after it, or one changed
        out[f"student{i:04d}"] = " ".join(t)
    return out


def main() -> None:
    from shadergrade.batch import similarity as sim

    ap = argparse.ArgumentParser()
    ap.add_argument("-n", type=int, default=500)
    n = ap.parse_args().n
    prints = near_copies(n)
    runs = {s: sim._runs(fp) for s, fp in prints.items()}
    t0 = time.process_time()
    found = sim._alike(runs, sim.SAME)
    t_prefix = time.process_time() - t0
    t0 = time.process_time()
    every = [(a, b) for (a, ra), (b, rb) in itertools.combinations(sorted(runs.items()), 2)
             if len(ra & rb) / len(ra | rb) >= sim.SAME]
    t_every = time.process_time() - t0
    assert sorted(every) == sorted((a, b) for a, b, _ in found)
    print(f"{n} students, {len(found)} alike pairs: prefix filter {1000 * t_prefix:.0f} ms, "
          f"every pair {1000 * t_every:.0f} ms -> {t_every / t_prefix:.1f}x faster")


if __name__ == "__main__":
    main()
