"""Gradescope's autograder results.json: a test per scene (and per term), hidden scenes hidden.

Gradescope shows students the top-level `output` and the tests whose visibility allows it;
instructors see everything. A hidden scene's test is `hidden` (its details are for the
instructor), and the visible output says only "hidden: N points" of the hidden scenes together.

A scene's test carries its pictures when they were rendered: `output_format: html` with the
student's render, the reference and the difference as PNG data URIs, which Gradescope's HTML
output shows (the autograder specification lists `html` among the output formats; files in
/autograder/results are not served, so pictures must be inline). Every word in it is escaped.
"""

from __future__ import annotations

import html
import json
from pathlib import Path
from typing import Any

import numpy as np

from ..results import CaseResult, GradeResult, Status
from . import hundredths, markdown_text, points
from .redact import for_students
from .words import detail_words, reason_words, story_words

THUMB = 160  # px: three of them side by side fit Gradescope's test panel


def _data_uri(image: np.ndarray) -> str:
    import base64
    import io

    from PIL import Image

    picture = Image.fromarray(image, "RGB")
    if max(picture.size) > THUMB:
        picture = picture.resize((THUMB, round(THUMB * picture.size[1] / picture.size[0])), Image.Resampling.NEAREST)
    buffer = io.BytesIO()
    picture.save(buffer, format="PNG", optimize=True)
    return "data:image/png;base64," + base64.b64encode(buffer.getvalue()).decode("ascii")


def _case_html(case: CaseResult, pictures: dict[str, np.ndarray]) -> str:
    e = html.escape  # reasons and messages quote the student's names and the compiler's words
    parts = [f"<p><strong>{e(reason_words(case))}</strong></p>"]
    if case.status is not Status.ERROR:
        parts.append(f"<p>{100 * case.match_fraction:.1f} % of pixels match; mean error "
                     f"{case.mean_abs_error:.1f}/255, max {case.max_abs_error}/255.</p>")
    if detail_words(case):
        parts.append("<ul>" + "".join(f"<li>{e(m)}</li>" for m in detail_words(case)) + "</ul>")
    figures = "".join(
        f'<figure style="display:inline-block;margin:0 6px 6px 0"><img src="{_data_uri(pictures[kind])}" '
        f'alt="{label}" width="{THUMB}"><figcaption>{label}</figcaption></figure>'
        for kind, label in (("student", "your render"), ("reference", "reference"), ("diff", "difference")))
    parts.append(f"<div>{figures}</div><p><small>In the difference: grey matches, red to yellow is wrong "
                 "(more than the tolerance, up to 64/255 and beyond), blue is drawn by one render only, magenta "
                 "is NaN or Inf.</small></p>")
    return "\n".join(parts)


def _case_output(case: CaseResult) -> str:
    md = markdown_text  # reasons and messages quote the student's names and the compiler's words
    lines = [f"**{md(reason_words(case))}**", ""]
    if case.status is not Status.ERROR:
        lines.append(f"{100 * case.match_fraction:.1f} % of pixels match; mean error {case.mean_abs_error:.1f}/255, "
                     f"max {case.max_abs_error}/255.")
    lines += [f"- {md(m)}" for m in detail_words(case)]
    return "\n".join(lines)


def results(result: GradeResult, *, execution_time: float | None = None,
            images: dict[str, dict[str, np.ndarray]] | None = None) -> dict[str, Any]:
    tests: list[dict[str, Any]] = []
    for case in result.cases:
        pictures = (images or {}).get(case.id)
        tests.append({
            "name": case.id + (f": {case.title}" if case.title and not case.hidden else ""),
            "score": case.points,
            "max_score": case.max_points,
            "status": "passed" if case.status is Status.PASS else "failed",
            "output": _case_html(case, pictures) if pictures else _case_output(case),
            "output_format": "html" if pictures else "md",
            "visibility": "hidden" if case.hidden else "visible",
        })
        for t in case.terms:
            if t.exercised:
                tests.append({
                    "name": f"{case.id}: {t.term} term",
                    "score": 0.0, "max_score": 0.0,  # informational: the points are in the scene's test
                    "status": "passed" if t.status is Status.PASS else "failed",
                    "output": f"the {t.term} term alone matches {100 * t.match_fraction:.1f} % of the pixels it lights",
                    "output_format": "md",
                    "visibility": "hidden" if case.hidden else "visible",
                })
    student = for_students(result)
    overview = [f"**{points(result.points)}/{points(result.max_points)} points ({100 * result.score:.1f} %)**", ""]
    md = markdown_text
    overview += [f"- {md(reason_words(c))}" if c.status is Status.HIDDEN else
                 f"- {md(c.id)}: {c.status.label}, {points(c.points)}/{points(c.max_points)}" for c in student.cases]
    for e in result.errors:
        overview.append(f"- error in {md(e.file)}{f' line {e.line}' if e.line else ''}: {md(e.message)}")
    overview += [f"- {md(s)}" for s in story_words(student)]
    overview += [f"- note: {md(n)}" for n in result.notes]
    return {
        "score": hundredths(result.points),
        "execution_time": round(execution_time if execution_time is not None else student.elapsed_s, 2),
        "output": "\n".join(overview),
        "output_format": "md",
        "visibility": "visible",
        "stdout_visibility": "hidden",
        "tests": tests,
    }


def write(result: GradeResult, path: Path, images: dict[str, dict[str, np.ndarray]] | None = None) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps(results(result, images=images), indent=2) + "\n", encoding="utf-8")
