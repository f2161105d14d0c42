"""`shadergrade init`: an assignment folder from the instructor's own solution (issue 26).

The solution (the instructor's shaders, or one hand-in known to be right) is graded against the
set-ups shadergrade ships; fit.py finds the one that explains its renders, the names nothing
sets, the lighting model and the values the shaders hard-code; write.py writes the folder with
every decision commented. The folder is then read back as any assignment is, the solution graded
on it (it must get full marks: otherwise the folder is written and init says so, exit 1), and
`validate` run on it (with --mutants, the mutation analysis too).
"""

from __future__ import annotations

import re
from collections.abc import Callable
from dataclasses import dataclass, field, replace
from pathlib import Path

from ..assignment import Assignment, load_assignment
from ..errors import SubmissionError
from ..gl.seam import RenderFault
from ..grading.session import Session
from ..reference import variants
from ..resources import DEFAULT_ASSIGNMENT, shipped_assignments
from ..results import GradeResult
from ..scene import FilesSpec
from ..submission import Submission, load_submission
from . import fit, write

Progress = Callable[[str], None]


@dataclass(frozen=True)
class InitResult:
    folder: Path
    base: str
    findings: tuple[fit.Finding, ...]
    questions: tuple[str, ...]
    ranking: tuple[tuple[str, float], ...]
    solution: GradeResult  # the solution graded on the written folder
    assignment: Assignment = field(repr=False)

    @property
    def ok(self) -> bool:
        return self.solution.score >= 1.0 - 1e-9 and not self.solution.errors


def solution_files() -> FilesSpec:
    """Every file name a shipped set-up looks for (the rest is found by extension and content)."""
    vertex: list[str] = []
    fragment: list[str] = []
    for name in _bases():
        files = fit.shipped(name).spec.files
        vertex += [f for f in files.vertex if f not in vertex]
        fragment += [f for f in files.fragment if f not in fragment]
    return FilesSpec(tuple(vertex), tuple(fragment))


def _bases() -> list[str]:
    """The shipped set-ups in the order ties are broken: the lecture's first."""
    names = shipped_assignments()
    return [DEFAULT_ASSIGNMENT, *(n for n in names if n != DEFAULT_ASSIGNMENT)]


def read_solution(folder: Path) -> Submission:
    sub = load_submission(folder, solution_files())
    if not sub.complete or sub.problems:
        said = "; ".join(p.message for p in sub.problems) or "no vertex and fragment shader found"
        raise SubmissionError(f"{folder}: {said}",
                              hint="give the folder with the solution's vertex and fragment shader")
    return sub


def _identifier(text: str) -> str:
    return re.sub(r"[^a-z0-9]+", "-", text.lower()).strip("-") or "assignment"


def run_init(solution: Path, out: Path, *, like: str | None = None, session: Session,
             assignment_id: str | None = None, progress: Progress = fit._quiet) -> InitResult:
    """Fit, write and read back an assignment for `solution`; the caller validates it."""
    from ..grading.worker import grade_inline

    sub = read_solution(solution)
    m = fit.Measure(session, sub)
    names = [like] if like else _bases()
    try:
        fitted = fit.fit(m, names, progress)
    except RenderFault as fault:  # a solution that hangs or takes the driver down is no solution
        raise SubmissionError(f"{solution}: the solution's render failed ({fault.kind}: {fault.message})",
                              hint="init needs shaders that render every scene; grade them with `shadergrade "
                                   "grade` to see where") from None
    base = fit.shipped(fitted.base)
    progress("grading the solution on the set-up found")
    first, _ = grade_inline(replace(fitted.assignment, mistakes=()), sub, session=session)
    drawn = sorted({c.variant for c in first.cases if c.variant})
    accepted = variants(fitted.assignment.spec)
    if len(accepted) > 1 and drawn:
        fitted.questions.append(
            f"`variants:` accepts {len(accepted)} readings of the open choices, as the set-up `{fitted.base}` does; "
            f"the solution's renders match {' and '.join(drawn)}. If your course does not leave these choices "
            "open, keep only the solution's values there")
    ident = assignment_id or _identifier(out.resolve().name)
    header = _header(fitted, solution, like)
    title = f"{base.spec.title} (set up by shadergrade init from {solution.name or 'the solution'})"
    path = write.write_folder(fitted, base, out, id=ident, title=title, header=header)
    progress("reading the folder back and grading the solution on it")
    written = load_assignment(path)
    graded, _ = grade_inline(written, load_submission(solution, written.spec.files), session=session)
    return InitResult(path.parent, fitted.base, tuple(fitted.findings), tuple(fitted.questions),
                      tuple(fitted.ranking), graded, written)


def _header(fitted: fit.Fitted, solution: Path, like: str | None) -> list[str]:
    from ..version import tool_version

    how = (f"the set-up of the shipped assignment `{fitted.base}` (given with --like)" if like else
           f"the set-up of the shipped assignment `{fitted.base}`, whose renders of the solution matched best")
    ranked = ", ".join(f"{n} {100 * p:.0f} %" for n, p in fitted.ranking[:5])
    lines = [f"Written by `shadergrade init` ({tool_version()}) from the solution in {solution.name or solution},",
             f"starting from {how}.",
             f"Set-ups tried, by how much of the solution's small probe renders they match: {ranked}.",
             f"The solution's renders match this assignment's reference at "
             f"{100 * min(fitted.fractions, default=0):.1f} % of pixels or more on every scene.",
             "Each value init decided says how it was found, and how sure it is. Check the QUESTION lines,",
             "then run `shadergrade validate --mutants` on this folder after any edit."]
    lines += [f"QUESTION: {q}" for q in fitted.questions]
    return lines
