"""The JSON Schemas of shadergrade's outputs, generated from the result model itself.

jsonshape.py makes JSON Schema (draft 2020-12) from the result model's classes (results.py), the
same description it writes and reads the JSON by, plus the reporters' words (json_report.py). The
files are shipped in harness/schemas/ for anyone who reads the outputs; a test checks that the
shipped files are what this generates and that every output validates against them. Regenerate
with `python -m shadergrade.report.schema`.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

SCHEMAS = Path(__file__).parent.parent / "schemas"
FILES = {"shadergrade.grade/1": "grade-1.schema.json", "shadergrade.batch/1": "batch-1.schema.json"}


def generate() -> dict[str, dict[str, Any]]:
    from .. import jsonshape
    from ..results import BatchRow, GradeResult
    from .json_report import WORDS_SCHEMA

    out = {}
    for name, cls in (("shadergrade.grade/1", GradeResult), ("shadergrade.batch/1", BatchRow)):
        schema = jsonshape.json_schema(cls, WORDS_SCHEMA, any_of={BatchRow: ("result", "error")})
        out[name] = {"$schema": "https://json-schema.org/draft/2020-12/schema", "$id": name, **schema,
                     "title": name}
    return out


def text(schema: dict[str, Any]) -> str:
    return json.dumps(schema, indent=2, sort_keys=True) + "\n"


def shipped(name: str) -> dict[str, Any]:
    data: dict[str, Any] = json.loads((SCHEMAS / FILES[name]).read_text(encoding="utf-8"))
    return data


if __name__ == "__main__":
    SCHEMAS.mkdir(exist_ok=True)
    for name, schema in generate().items():
        (SCHEMAS / FILES[name]).write_text(text(schema), encoding="utf-8")
        print(f"wrote {SCHEMAS / FILES[name]}")
