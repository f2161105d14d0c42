"""One submission's page (`--out DIR`): DIR/index.html beside the PNGs, for the student or the
instructor, readable straight from the file system (relative paths, nothing fetched).

Jinja2 with autoescaping: every name, message and reason (the student's text among them) is
text on the page, never markup.
"""

from __future__ import annotations

import dataclasses
import os
from collections.abc import Iterable
from pathlib import Path

from ..results import BatchRow, GradeResult
from . import points
from .words import detail_words, reason_words, story_words


def render(result: GradeResult, *, reload_stamp: int | None = None) -> str:
    """The page; `reload_stamp` (watch): the grade it shows, and a script that reloads it when
    stamp.js beside it names a newer one."""
    from jinja2 import Environment, PackageLoader, select_autoescape

    from ..grading.compare import HEAT_HIGH, HEAT_LOW
    from .artifacts import legend

    package = __name__.rpartition(".")[0]  # shadergrade.report (harness.report by its old name)
    env = Environment(loader=PackageLoader(package, "templates"), autoescape=select_autoescape(["html"]))
    env.filters["points"] = points
    env.filters["reason"] = reason_words
    env.filters["messages"] = detail_words
    return env.get_template("submission.html").render(r=result, story=story_words(result),
                                                       notes=result.notes, key=legend(),
                                                       ramp=(HEAT_LOW, HEAT_HIGH), reload_stamp=reload_stamp)


def write(result: GradeResult, out: Path, *, reload_stamp: int | None = None) -> Path:
    path = out / "index.html"
    text = render(result, reload_stamp=reload_stamp)
    tmp = out / ".index.html.tmp"  # whole or not at all: a browser reloading it never reads half a page
    tmp.write_text(text, encoding="utf-8")
    os.replace(tmp, path)
    return path


def _inline(result: GradeResult, folder: Path) -> GradeResult:
    """The result with its pictures as PNG data URIs: a page that needs no other file."""
    import base64

    cases = []
    for case in result.cases:
        if case.artifacts is None:
            cases.append(case)
            continue

        def uri(rel: str) -> str:
            path = folder / rel
            return ("data:image/png;base64," + base64.b64encode(path.read_bytes()).decode("ascii")
                    if path.is_file() and not path.is_symlink() else "")

        cases.append(dataclasses.replace(case, artifacts=case.artifacts.mapped(uri)))
    return dataclasses.replace(result, cases=tuple(cases))


def write_feedback(rows: Iterable[BatchRow], report: Path, dest: Path) -> int:
    """One page per graded student, `dest/STUDENT.html`, to hand back: the student's view (hidden
    scenes as "hidden: N points"), the pictures inside the page. Returns how many were written."""
    from .redact import for_students

    dest.mkdir(parents=True, exist_ok=True)
    written = 0
    for row in rows:
        if row.result is None:
            continue
        # the student's id, not the folder it was graded in (the instructor's work path)
        shown = dataclasses.replace(for_students(row.result), submission=row.student)
        (dest / f"{row.student}.html").write_text(render(_inline(shown, report)), encoding="utf-8")
        written += 1
    return written
