"""Gradescope's autograder results.json: a test per scene (and per term), hidden scenes hidden.

Gradescope shows students the top-level `output` and the tests whose visibility allows it;
instructors see everything. The visible output says only "hidden: N points" of the hidden scenes
together, and never the total while hidden points exist: the total less the visible points would
be the hidden scenes' points.

When students see the hidden scenes and the total is `Visibility`, read against the spec
(gradescope-autograders.readthedocs.io/en/latest/specs/, "Controlling Test Case Visibility"): a test is
`hidden` (never shown), `after_due_date`, `after_published` or `visible`; "if test cases are
hidden [not yet shown], students will not be able to see their total score", except tests whose
visibility is `hidden`, which the spec means for tests without points. So hidden scenes' tests
are `after_due_date` by default, which also withholds the total until then. Where they stay
`hidden` for good, a test of no points, shown `after_published` by default, carries the total
and withholds it until the grades are published.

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
from .visibility import DEFAULT, WHEN, Visibility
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
    from .artifacts import legend

    def figures(prefix: str, labels: tuple[str, str, str]) -> str:
        return "".join(
            f'<figure style="display:inline-block;margin:0 6px 6px 0"><img src="{_data_uri(pictures[prefix + kind])}" '
            f'alt="{e(label)}" width="{THUMB}"><figcaption>{e(label)}</figcaption></figure>'
            for kind, label in zip(("student", "reference", "diff"), labels, strict=True))

    parts.append(f"<div>{figures('', ('your render', 'reference', 'difference'))}</div>")
    for t in case.terms:  # the term checks that cost points: that term alone
        if f"{t.term}.student" in pictures:
            parts.append(f"<p>The {e(t.term)} term alone, which cost points:</p><div>"
                         f"{figures(t.term + '.', (f'your {t.term} term', f'reference {t.term} term', 'difference'))}"
                         "</div>")
    key = "; ".join(f"{k.name}: {k.words}" for k in legend())
    parts.append(f"<p><small>In the difference: {e(key)}.</small></p>")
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
            images: dict[str, dict[str, np.ndarray]] | None = None,
            visibility: Visibility = DEFAULT) -> dict[str, Any]:
    tests: list[dict[str, Any]] = []
    hidden_points = sum(c.max_points for c in result.cases if c.hidden)
    hidden_vis = visibility.hidden_tests
    for case in result.cases:
        pictures = (images or {}).get(case.id)
        tests.append({
            "name": case.id + (f": {case.title}" if case.title and not case.hidden else ""),
            "score": case.points,
            "max_score": case.max_points,
            "status": "passed" if case.status is Status.PASS else "failed",
            "output": _case_html(case, pictures) if pictures else _case_output(case),
            "output_format": "html" if pictures else "md",
            "visibility": hidden_vis if case.hidden else "visible",
        })
        for t in case.terms:
            if t.exercised:
                tests.append({
                    "name": f"{case.id}: {t.term} term",
                    "score": 0.0, "max_score": 0.0,  # informational: the points are in the scene's test
                    "status": "passed" if t.status is Status.PASS else "failed",
                    "output": f"the {t.term} term alone matches {100 * t.match_fraction:.1f} % of the pixels it lights",
                    "output_format": "md",
                    "visibility": hidden_vis if case.hidden else "visible",
                })
    student = for_students(result)
    total = visibility.when_total() if hidden_points else "visible"
    whole = f"{points(result.points)}/{points(result.max_points)} points ({100 * result.score:.1f} %)"
    if total == "visible":
        overview = [f"**{whole}**", ""]
    else:  # the visible scenes' points only: the total would tell the hidden ones
        shown = [c for c in result.cases if not c.hidden]
        overview = [f"**Visible scenes: {points(sum(c.points for c in shown))}/"
                    f"{points(sum(c.max_points for c in shown))} points.** Your total, with the hidden scenes' "
                    f"{points(hidden_points)} points, is shown {WHEN[total]}.", ""]
        if total not in {t["visibility"] for t in tests}:  # nothing else withholds it until then
            tests.append({"name": "total, with the hidden scenes", "score": 0.0, "max_score": 0.0,
                          "status": "passed" if result.passed else "failed", "output": whole,
                          "output_format": "md", "visibility": total})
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


def write(result: GradeResult, path: Path, images: dict[str, dict[str, np.ndarray]] | None = None,
          visibility: Visibility = DEFAULT) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps(results(result, images=images, visibility=visibility), indent=2) + "\n",
                    encoding="utf-8")
