"""One submission's page (`--out DIR`): DIR/index.html beside the PNGs, for the student or the
instructor, readable straight from the file system (relative paths, nothing fetched).

Jinja2 with autoescaping: every name, message and reason (the student's text among them) is
text on the page, never markup.
"""

from __future__ import annotations

from pathlib import Path

from ..diagnose import summarise
from ..results import GradeResult
from . import notes, points


def render(result: GradeResult) -> str:
    from jinja2 import Environment, PackageLoader, select_autoescape

    from ..compare import HEAT_FULL

    package = __name__.rpartition(".")[0]  # shadergrade.report (harness.report by its old name)
    env = Environment(loader=PackageLoader(package, "templates"), autoescape=select_autoescape(["html"]))
    env.filters["points"] = points
    return env.get_template("submission.html").render(r=result, findings=summarise(result.cases),
                                                       notes=notes(result), heat_full=HEAT_FULL)


def write(result: GradeResult, out: Path) -> Path:
    path = out / "index.html"
    path.write_text(render(result), encoding="utf-8")
    return path
