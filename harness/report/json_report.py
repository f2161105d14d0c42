"""The versioned JSON result (schema shadergrade.grade/1)."""

from __future__ import annotations

import json
from functools import lru_cache
from typing import Any

from harness.diagnose import summarise
from harness.results import GradeResult, to_jsonable


@lru_cache(maxsize=1)
def tool_version() -> str:
    from harness import __version__  # importlib.metadata: slow to import, so read once and late

    return str(__version__)


def as_dict(result: GradeResult) -> dict[str, Any]:
    cases = []
    for c in result.cases:
        d = to_jsonable(c)
        d["terms"] = {t.term: to_jsonable(t) for t in c.terms}
        d["artifacts"] = to_jsonable(c.artifacts) if c.artifacts else {}
        cases.append(d)
    return {
        "schema": result.schema,
        "tool": {"name": "shadergrade", "version": tool_version()},
        "assignment": result.assignment,
        "submission": result.submission,
        "score": round(result.score, 6),
        "points": result.points,
        "max_points": result.max_points,
        "passed": result.passed,
        "passing_score": result.passing_score,
        "status": result.status.label,
        "environment": {**result.environment, "shadergrade_version": tool_version()},
        "elapsed_s": round(result.elapsed_s, 3),
        "errors": [to_jsonable(e) for e in result.errors],
        "warnings": [to_jsonable(w) for w in result.warnings],
        "bindings": list(result.bindings),
        "diagnosis": [{"mistake": f.mistake, "title": f.title, "hint": f.hint, "scenes": list(f.scenes),
                       "graded": f.graded, "match_fraction": round(f.match_fraction, 4)}
                      for f in summarise(result.cases)],
        "cases": cases,
    }


def dumps(result: GradeResult) -> str:
    return json.dumps(as_dict(result), indent=2, allow_nan=False)
