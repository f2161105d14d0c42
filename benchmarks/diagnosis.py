"""Diagnosis accuracy: the confusion table of docs/grading.md.

For every shipped assignment, each counted catalogue mistake and each fixed input (quality/accuracy.py)
is graded as a submission, and its top diagnosis compared with the mistake it makes; then the
buggy fixtures of tests/fixtures/submissions with the mistake they make, and the correct ones,
which must get no diagnosis.

    .venv/bin/python benchmarks/diagnosis.py
"""

from __future__ import annotations

import sys
from collections import Counter
from pathlib import Path

from shadergrade.assignment import load_assignment
from shadergrade.gl.context import GLContext
from shadergrade.grading.session import Session
from shadergrade.grading.worker import grade_inline
from shadergrade.quality import accuracy
from shadergrade.resources import data_dir
from shadergrade.submission import load_submission

FIXTURES = Path(__file__).resolve().parent.parent / "tests" / "fixtures" / "submissions"
CORRECT = ("correct_gl120", "correct_gl110_aliases", "correct_double_sign_flip")


def main() -> int:
    session = Session(GLContext.get())
    total: Counter[str] = Counter()
    names = sorted(p.name for p in data_dir("cases").iterdir() if (p / "assignment.yaml").is_file())
    for name in names:
        rows = accuracy.trials(load_assignment(name), session)
        total.update(t.verdict for t in rows)
        print(f"== {name}\n{accuracy.table(rows)}\n", flush=True)
    phong = load_assignment("phong")
    rows = accuracy.fixture_trials(phong, session, FIXTURES)
    fixtures = Counter(t.verdict for t in rows)
    print(f"== buggy fixtures on phong\n{accuracy.table(rows)}\n")
    diagnosed = 0
    for fixture in CORRECT:
        result, _ = grade_inline(phong, load_submission(FIXTURES / fixture, phong.spec.files), session=session)
        diagnosed += any(c.diagnosis for c in result.cases)
    n = sum(total.values())
    print(f"\ngenerated single-mistake submissions: right {total['right']}, wrong {total['wrong']}, none "
          f"{total['none']} of {n} ({100 * total['right'] / n:.1f} % right)")
    m = sum(fixtures.values())
    print(f"buggy fixtures: right {fixtures['right']}, wrong {fixtures['wrong']}, none {fixtures['none']} of {m}")
    print(f"correct fixtures diagnosed: {diagnosed} of {len(CORRECT)}")
    ok = total["right"] >= 0.95 * n and fixtures["right"] == m and diagnosed == 0
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
