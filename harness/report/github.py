"""GitHub Actions: annotations on the student's lines, a Markdown job summary, a Classroom result.

Student-controlled text (file names, compiler messages) is escaped for each channel: the
workflow-command encoding for annotations, HTML entities and table pipes for the summary.
"""

import base64
import json
import os
from collections.abc import Callable
from pathlib import Path

from ..results import GradeResult, Status
from ..safefile import shown
from . import markdown_text, points
from .words import reason_words, story_words


def _data(text: str) -> str:
    # `##[` would be the runner's legacy command form (see `runner.inert`): harmless after `::`, but never given
    return text.replace("%", "%25").replace("\r", "%0D").replace("\n", "%0A").replace("##[", "## [")


def _prop(text: str) -> str:
    return _data(text).replace(":", "%3A").replace(",", "%2C")


def annotations(result: GradeResult, *, folder: Path, workspace: Path) -> list[str]:
    """`::error` for compile and contract problems, `::warning` for likely bugs."""
    def where(file: str) -> str:  # the folder's own name is the student's too: shown safely
        path = (folder / file).resolve()
        try:
            return shown(str(path.relative_to(workspace.resolve())))
        except ValueError:
            return shown(str(path))

    lines = []
    for level, problems in (("error", result.errors), ("warning", result.warnings)):
        for p in problems:
            props = f"file={_prop(where(p.file))}"
            if p.line:
                props += f",line={p.line}"
            props += f",title={_prop('shadergrade: ' + p.kind)}"
            lines.append(f"::{level} {props}::{_data(p.message)}")
    if not result.passed:
        lines.append(f"::error title=shadergrade::{_data(_total(result) + ' is below the passing score')}")
    return lines


def _total(result: GradeResult) -> str:
    return f"score {points(result.points)}/{points(result.max_points)} ({100 * result.score:.1f} %)"


def _md(text: str) -> str:
    return markdown_text(text)


def _code(text: str) -> str:
    """Student text shown as code. Not a Markdown code span: a backtick in the text would end it,
    and a code span shows backslash escapes as they are; `<code>` holds escaped text instead."""
    return f"<code>{markdown_text(text)}</code>"


def summary(result: GradeResult) -> str:
    icon = {Status.HIDDEN: "", Status.PASS: "✅", Status.PARTIAL: "🟡", Status.FAIL: "❌", Status.ERROR: "💥"}
    verdict = "passed" if result.passed else "not passed"
    out = [f"## shadergrade: {_code(result.assignment)}: {_total(result)}, {verdict}", "",
           "| scene | status | match | points | reason |", "| --- | --- | --- | --- | --- |"]
    for c in result.cases:
        if c.status is Status.HIDDEN:
            out.append(f"| {_md(c.id)} | — | — | — | {_md(reason_words(c))} |")
            continue
        match = "—" if c.status is Status.ERROR or c.hidden else f"{100 * c.match_fraction:.1f} %"
        score = f"{points(c.points)}/{points(c.max_points)}"
        out.append(f"| {_md(c.id)} | {icon[c.status]} {c.status.label} | {match} | {score} | {_md(reason_words(c))} |")
    story = story_words(result)
    if story:
        out += ["", "### What it looks like", ""]
        out += [f"- {_md(s)}" for s in story]
    if result.errors:
        out += ["", "### Errors", ""]
        out += [f"- {_code(e.file)}{f' line {e.line}' if e.line else ''}: {_md(e.message)}" for e in result.errors]
    if result.warnings:
        out += ["", "### Likely bugs", ""]
        out += [f"- {_code(w.file)}{f' line {w.line}' if w.line else ''}: {_md(w.message)}" for w in result.warnings]
    if result.notes:
        out += ["", "### Notes", ""] + [f"- {_md(n)}" for n in result.notes]
    passing = f"passing score {100 * result.passing_score:.0f} %"
    total = f"{points(result.points)}/{points(result.max_points)} points ({100 * result.score:.1f} %)"
    out += ["", f"**Total: {total}, {passing}.**", ""]
    return "\n".join(out)


def write_actions_outputs(result: GradeResult, *, folder: Path) -> tuple[list[str], list[str]]:
    """On GitHub Actions: append the Classroom results, then the summary; return the annotations
    to print and what could not be written (a full disk): each is written whatever became of the
    other, the grade first."""
    from . import classroom

    failed = []
    writes: tuple[tuple[str, Callable[[], object]], ...] = (
        ("GITHUB_OUTPUT", lambda: _outputs(classroom.results(result))),
        ("GITHUB_STEP_SUMMARY", lambda: _append("GITHUB_STEP_SUMMARY", summary(result))))
    for variable, write in writes:
        try:
            write()
        except OSError as exc:
            failed.append(f"${variable} ({exc.strerror or exc})")
    workspace = Path(os.environ.get("GITHUB_WORKSPACE") or os.getcwd())
    return annotations(result, folder=folder, workspace=workspace), failed


def write_failure_outputs(message: str, *, max_points: float = 0.0) -> list[str]:
    """On GitHub Actions, when `check` cannot grade: a summary and Classroom results that say what
    to do (0 points), and the annotation to print."""
    from . import classroom

    try:
        _outputs(classroom.failure(message, max_points=max_points))
    finally:  # the summary, whatever became of the results
        _append("GITHUB_STEP_SUMMARY", f"## shadergrade could not grade this repository\n\n{_md(message)}\n")
    return [f"::error title=shadergrade could not grade::{_data(message)}"]


def error_line(title: str, message: str) -> str:
    """An `::error` annotation of ours, its message in the workflow-command encoding."""
    return f"::error title={_prop(title)}::{_data(message)}"


def _append(variable: str, text: str) -> None:
    path = os.environ.get(variable)
    if path:
        with open(path, "a", encoding="utf-8") as fh:
            fh.write(text)


def _outputs(runners: dict[str, dict[str, object]]) -> None:
    """One step output per Classroom runner: `result` (the workflow's SHADERGRADE_RESULTS) and `missed`."""
    names = {"shadergrade": "result", "missed": "missed"}
    _append("GITHUB_OUTPUT", "".join(f"{names[r]}={base64.b64encode(json.dumps(v).encode()).decode()}\n"
                                     for r, v in runners.items()))
