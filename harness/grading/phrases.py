"""What a case found, as `Phrase`s: data, a kind and its parameters.

The grading code states what it found with the builders here; report/words.py turns a phrase
into the sentence a student reads. Nothing reads words back: diagnosis, redaction and the
reporters work on the phrases.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from ..contract import BindingPlan
from ..frame import Look
from ..results import Phrase, Status, TermResult, phrase
from .compare import Comparison

if TYPE_CHECKING:
    from ..glsl import SourceProblem

# the roles a vertex shader can place the object with: matrices, or a framework's parameters
MATRIX_ROLES = {"modelMatrix", "viewMatrix", "projMatrix", "modelViewMatrix", "mvpMatrix", "theta", "trans", "scale",
                "cLookAt", "cUp", "left", "right", "top", "bottom", "near", "far", "translationMatrix",
                "rotationXMatrix", "rotationYMatrix", "rotationZMatrix", "scaleMatrix"}


# -- what a graded case found ------------------------------------------------------------------------

def case_phrases(full: Comparison, terms: tuple[TermResult, ...], status: Status, *,
                 bound_roles: set[str], tolerance: float) -> tuple[Phrase, tuple[Phrase, ...]]:
    """(the reason, the further messages) of a graded case."""
    details: list[Phrase] = []
    if full.nonfinite:
        details.append(phrase("nan-pixels", count=full.nonfinite))
    # a hole leaves no pixel only the student covers; a shifted outline leaves as many as it misses
    holes = (full.holes > max(20, 0.02 * full.pixels) and 2 * full.holes >= full.coverage_errors
             and 4 * full.student_only <= full.holes)
    if holes:
        details.append(phrase("holes", count=full.holes))
    elif full.coverage_errors > max(20, 0.02 * full.pixels):
        if not bound_roles & MATRIX_ROLES:
            details.append(phrase("coverage-without-matrices", count=full.coverage_errors))
        else:
            details.append(phrase("coverage", count=full.coverage_errors, student_only=full.student_only,
                                  reference_only=full.reference_only))
    wrong = [t for t in terms if t.exercised and t.status is not Status.PASS]
    for t in wrong:
        details.append(phrase("term-alone", term=t.term, fraction=t.match_fraction))
    if status is not Status.PASS and full.worst is not None and full.max_abs_error > tolerance:  # not of a match
        w = full.worst
        details.append(phrase("worst-pixel", x=w.x, y=w.y, expected=w.expected, actual=w.actual))

    fraction = full.match_fraction
    if status is Status.PASS:
        return phrase("matches", fraction=fraction), tuple(details)
    if mostly_nonfinite(full):
        return phrase("mostly-nan", count=full.nonfinite), tuple(details)
    if holes and full.holes > max(20, 0.05 * full.pixels):
        return phrase("holes-reason", count=full.holes), tuple(details)
    if full.coverage_errors > max(20, 0.05 * full.pixels):
        return phrase("wrong-place", count=full.coverage_errors), tuple(details)
    if wrong:
        missing = all(not t.present for t in wrong)
        return phrase("terms-wrong", terms=[t.term for t in wrong], missing=missing, fraction=fraction), tuple(details)
    return phrase("partly-matches", fraction=fraction, tolerance=tolerance), tuple(details)


def mostly_nonfinite(full: Comparison) -> bool:
    """Whether NaN/Inf is the story of a case: more than 1 % of its pixels."""
    return full.nonfinite > 0.01 * max(full.pixels, 1)


def unlike_phrase(kind: str, pixels: int) -> Phrase:
    """The student's term renders are not what the full render is made of (judge.Unlike)."""
    return phrase("terms-unlike", unlike=kind, count=pixels)


def unlike_reason(kind: str, fraction: float) -> Phrase:
    return phrase("terms-unlike-reason", unlike=kind, fraction=fraction)


def unlit_phrases(look: Look | None, plan: BindingPlan, *, places_with_matrices: bool
                  ) -> tuple[Phrase, tuple[Phrase, ...]]:
    """(reason, messages) of a render that shows no lighting: its likely causes, not a known mistake."""
    causes: list[Phrase] = []
    unset = [u for u in plan.unbound if not u.is_attribute and u.why in ("unknown", "type")]
    modes = [u.name for u in unset if u.glsl_type in ("int", "bool", "uint")]
    values = [u.name for u in unset if u.name not in modes]
    if values:
        causes.append(phrase("unset-values", names=values))
    if modes:
        causes.append(phrase("unset-flags", names=modes))
    attrs = [u.name for u in plan.unbound if u.is_attribute]
    if attrs:
        causes.append(phrase("attributes-without-data", names=attrs))
    samplers = [s.name for s in plan.samplers if not s.textured]
    if samplers:
        causes.append(phrase("white-samplers", names=samplers))
    if plan.dropped:
        causes.append(phrase("never-used", names=list(plan.dropped)))
    if "vNormal" not in {b.role for b in plan.attributes}:
        causes.append(phrase("no-normal"))
    empty = look is not None and look.kind == "empty"
    if empty:
        if not plan.roles() & MATRIX_ROLES and places_with_matrices:
            causes.insert(0, phrase("no-matrices"))
        else:  # after the unset values, which often are what puts it there
            causes.insert(1 if values else 0, phrase("outside-view"))
    if not causes:
        causes.append(phrase("output-ignores-lighting"))
    if look is None:
        what = phrase("no-term-shows")
    elif empty:
        what = phrase("nothing-drawn")
    elif max(look.colour) == 0:
        what = phrase("all-black")
    else:
        what = phrase("flat-colour", colour=look.colour)
    return phrase("unlit", what=what, cause=causes[0]), (phrase("unlit-causes", what=what, causes=causes),)


def problem_phrase(kind: str, problems: tuple[SourceProblem, ...] | list[SourceProblem]) -> Phrase:
    """A case that could not be graded because of the submission: input, compile, link, contract."""
    p = problems[0]
    return phrase(kind, file=p.file, line=p.line, message=p.message, more=len(problems) - 1)


def fault_phrase(message: str, case: str | None, *, timeout: bool, scene: bool) -> Phrase:
    """A render that ran out of time or took the driver down, on `case`."""
    if timeout and scene:
        return phrase("scene-timeout", message=message, case=case)
    return phrase("timeout" if timeout else "fault", message=message, case=case)
