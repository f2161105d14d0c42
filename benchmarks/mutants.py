"""Mutation analysis of every shipped assignment: how many of its reference's mutants the scenes
kill (`shadergrade validate --mutants` for each), one line each, then the survivors.

    .venv/bin/python benchmarks/mutants.py [ASSIGNMENT ...]

The figures docs/grading.md states come from this script.
"""

from __future__ import annotations

import sys
import time

from shadergrade.assignment import load_assignment
from shadergrade.gl.context import GLContext
from shadergrade.grading.session import Session
from shadergrade.quality.validate import KILL_TARGET, analyse_mutants
from shadergrade.resources import data_dir


def main(names: list[str]) -> int:
    names = names or sorted(p.name for p in data_dir("cases").iterdir() if (p / "assignment.yaml").is_file())
    session = Session(GLContext.get())
    print(f"{'assignment':<28} {'mutants':>7} {'no GLSL':>7} {'equiv.':>6} {'blind':>5} {'killed':>6} "
          f"{'survived':>8} {'kill rate':>9} {'s':>5}")
    ok, survivors = True, []
    for name in names:
        t0 = time.perf_counter()
        m = analyse_mutants(load_assignment(name), session)
        ok &= m.ok
        survivors += [(name, r) for r in m.of("survived")]
        print(f"{name:<28} {len(m.rows):>7} {m.count('stillborn'):>7} {m.count('equivalent'):>6} "
              f"{m.count('blind'):>5} {m.count('killed'):>6} {m.count('survived'):>8} "
              f"{100 * m.kill_rate:>8.1f}% {time.perf_counter() - t0:>5.0f}", flush=True)
    for name, r in survivors:
        print(f"survivor {name}: {r.mutant.description} [{100 * (r.score or 0):.1f} %]; add: {r.fix}")
    print(f"every assignment kills at least {100 * KILL_TARGET:.0f} %: {'yes' if ok else 'NO'}")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
