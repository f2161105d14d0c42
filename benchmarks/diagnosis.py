"""Diagnosis accuracy: the confusion table of docs/grading.md.

For every shipped assignment, each counted catalogue mistake and each fixed input (quality/accuracy.py)
is graded as a submission, and its top diagnosis compared with the mistake it makes; then the
buggy fixtures of tests/fixtures/submissions with the mistake they make, and the correct ones,
which must get no diagnosis.

With --unseen, the mistakes the catalogue was not written for (benchmarks/unseen_mistakes.yaml, or
a file of the same form: keep your own held-out set): each graded, and counted as named right,
named wrong or an honest "not a mistake shadergrade knows"; and whether the pictures' description
(diagnosis/describe.py) names the term that differs with one of the kinds a TA would find the bug
by. The last line: `wrong names W of N, described D of U unknown`.

    .venv/bin/python benchmarks/diagnosis.py [--unseen [FILE]]
"""

from __future__ import annotations

import argparse
import sys
from collections import Counter
from dataclasses import replace
from pathlib import Path

import yaml

from shadergrade.assignment import load_assignment
from shadergrade.gl.context import GLContext
from shadergrade.grading.session import Session
from shadergrade.grading.worker import grade_inline
from shadergrade.quality import accuracy
from shadergrade.reference import Model, reference_sources, variants
from shadergrade.report.words import DESCRIBED
from shadergrade.resources import data_dir
from shadergrade.submission import Submission, load_submission

FIXTURES = Path(__file__).resolve().parent.parent / "tests" / "fixtures" / "submissions"
CORRECT = ("correct_gl120", "correct_gl110_aliases", "correct_double_sign_flip")
UNSEEN = Path(__file__).resolve().parent / "unseen_mistakes.yaml"


def unseen(path: Path, session: Session) -> int:
    """Grade each unseen mistake; print its verdict and what the pictures said."""
    counts: Counter[str] = Counter()
    described = unknown = 0
    print(f"{'mistake':<30} {'score':>6}  {'named':<28} {'verdict':<8} described")
    for m in yaml.safe_load(path.read_text(encoding="utf-8")):
        a = load_assignment(m["assignment"])
        vs, fs = reference_sources(Model.of(a.spec), variants(a.spec)[0])
        v, f = vs.text, fs.text
        for old, new in m["edits"]:
            if old not in v and old not in f:
                raise SystemExit(f"{m['id']}: `{old}` is not in the reference's sources")
            v, f = v.replace(old, new), f.replace(old, new)
        r, _ = grade_inline(a, Submission(folder=m["id"], vertex=replace(vs, text=v), fragment=replace(fs, text=f)),
                            session=session)
        named = next((x.mistake for x in r.findings if x.explains), None)
        verdict = "unknown" if named is None and m["name"] is None else "right" if named == m["name"] else \
            "missed" if named is None else "wrong"
        counts[verdict] += 1
        said = {(p.kind, p.get("term", "specular")) for c in r.cases if not c.hidden for p in c.details
                if p.kind in DESCRIBED}
        ok = any(k in m["describe"] and t == m["term"] for k, t in said)
        if named is None:
            unknown += 1
            described += ok
        kinds = ", ".join(sorted({k for k, t in said if t == m["term"]})) or "-"
        print(f"{m['id']:<30} {100 * r.score:5.1f}%  {named or '-':<28} {verdict:<8} {'yes' if ok else 'NO'} ({kinds})",
              flush=True)
    n = sum(counts.values())
    print(f"\nunseen mistakes: right {counts['right']}, wrong {counts['wrong']}, missed {counts['missed']}, honest "
          f"unknown {counts['unknown']} of {n}")
    print(f"wrong names {counts['wrong']} of {n}, described {described} of {unknown} unknown")
    return 0


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--unseen", nargs="?", type=Path, const=UNSEEN, default=None)
    args = p.parse_args()
    if args.unseen is not None:
        return unseen(args.unseen, Session(GLContext.get()))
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
