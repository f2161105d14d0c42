"""Words for students: what a case found, as `Phrase`s (data), and the words they render to.

The grading code states what it found with the builders here (a kind and its parameters);
`words` turns a phrase into the sentence a student reads, and `reason_words`/`detail_words`
give a case's one-line reason and its messages. Nothing reads words back: diagnosis, redaction
and the reporters work on the phrases.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import TYPE_CHECKING

from ..contract import BindingPlan
from ..results import Phrase, Status, TermResult, phrase
from .compare import Comparison, Look

if TYPE_CHECKING:
    from ..glsl import SourceProblem
    from ..results import CaseResult

# the roles a vertex shader can place the object with: matrices, or a framework's parameters
MATRIX_ROLES = {"modelMatrix", "viewMatrix", "projMatrix", "modelViewMatrix", "mvpMatrix", "theta", "trans", "scale",
                "cLookAt", "cUp", "left", "right", "top", "bottom", "near", "far", "translationMatrix",
                "rotationXMatrix", "rotationYMatrix", "rotationZMatrix", "scaleMatrix"}


def _points(x: float) -> str:
    from ..report import points

    return points(x)


def pct(x: float) -> str:
    return f"{100 * x:.1f} %"


def _names(names: tuple[str, ...] | list[str]) -> str:
    quoted = [f"`{n}`" for n in names]
    return quoted[0] if len(quoted) == 1 else ", ".join(quoted[:-1]) + " and " + quoted[-1]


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
    if full.worst is not None and full.max_abs_error > tolerance:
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


# -- words -------------------------------------------------------------------------------------------------

def _terms_wrong(p: Phrase) -> str:
    terms: tuple[str, ...] = p.get("terms")
    names = " and ".join(terms)
    return (f"{names} term{'s' if len(terms) > 1 else ''} {'missing' if p.get('missing') else 'wrong'}; "
            f"{pct(p.get('fraction'))} of pixels match")


def _where(p: Phrase) -> str:
    where = f"{p.get('file')} line {p.get('line')}" if p.get("line") else p.get("file")
    more = f" (+{p.get('more')} more)" if p.get("more") else ""
    return f"{where}: {p.get('message')}{more}"


def _on(p: Phrase) -> str:
    return f" on case {p.get('case')}" if p.get("case") else ""


def _plural(names: tuple[str, ...], one: str, many: str) -> str:
    return one if len(names) == 1 else many


def _unlit_causes(p: Phrase) -> str:
    return (f"{words(p.get('what'))}, while the reference shows the lit object. Likely causes: "
            + "; ".join(words(c) for c in p.get("causes")) + ". The names the harness sets are in docs/contract.md.")


_UNLIKE = {
    "nonfinite": "hold NaN or Inf at {n} pixels where your full render does not",
    "coverage": "cover {n} pixels differently from your full render (a discard that depends on the lighting values?)",
    "brighter": "add up to less than your full render at {n} pixels (the shader does something else when a "
                "term is switched off)",
}

_UNLIKE_SHORT = {"nonfinite": "NaN/Inf only there", "coverage": "pixels drawn or discarded only there",
                 "brighter": "they add up to less"}

_WORDS: dict[str, Callable[[Phrase], str]] = {
    "matches": lambda p: f"matches the reference ({pct(p.get('fraction'))} of pixels)",
    "mostly-nan": lambda p: f"{p.get('count')} pixels are NaN/Inf (pow of a negative base?)",
    "wrong-place": lambda p: f"object in the wrong place: {p.get('count')} pixels differ in coverage",
    "holes-reason": lambda p: f"{p.get('count')} pixels missing inside the object (holes: a discard?)",
    "holes": lambda p: (f"{p.get('count')} pixels inside the object are missing from your render, where the reference "
                        "draws them: something cuts holes in it (a `discard`, often under a condition that is true "
                        "more often than meant)."),
    "terms-wrong": _terms_wrong,
    "partly-matches": lambda p: f"{pct(p.get('fraction'))} of pixels match (within {p.get('tolerance'):g}/255)",
    "nan-pixels": lambda p: (f"{p.get('count')} pixels are NaN or infinite. The usual cause is pow() of a negative "
                             "number (clamp R.V with max(dot(R, V), 0.0) before pow) or normalize() of a zero "
                             "vector."),
    "coverage-without-matrices": lambda p: (
        f"the object covers different pixels than the reference ({p.get('count')} pixels). Your vertex shader uses "
        "none of the matrix uniforms (modelMatrix, viewMatrix, projMatrix); this scene places its camera and "
        "object with them."),
    "coverage": lambda p: (
        f"the object covers different pixels than the reference ({p.get('count')} pixels): {p.get('student_only')} "
        f"only in yours, {p.get('reference_only')} only in the reference. Check gl_Position = projMatrix * "
        "viewMatrix * modelMatrix * vPosition."),
    "terms-unlike-reason": lambda p: (f"term renders unlike the full render ({_UNLIKE_SHORT[p.get('unlike')]}); "
                                      f"{pct(p.get('fraction'))} of pixels match"),
    "terms-unlike": lambda p: (
        "your term renders (the scene drawn with some of the terms switched off, e.g. ks = 0) "
        + _UNLIKE[p.get("unlike")].format(n=p.get("count"))
        + ": the term checks cannot be trusted, so this case earns no more than your full render alone"),
    "term-alone": lambda p: (f"the {p.get('term')} term alone matches {pct(p.get('fraction'))} of the pixels it "
                             "lights (rendered with the other terms switched off)."),
    "worst-pixel": lambda p: (f"largest difference at pixel ({p.get('x')}, {p.get('y')}) from the top left: expected "
                              f"RGB {tuple(p.get('expected'))}, got {tuple(p.get('actual'))} (8-bit)."),
    "unlit": lambda p: f"{words(p.get('what'))}: {words(p.get('cause'))}",
    "unlit-causes": _unlit_causes,
    "nothing-drawn": lambda p: "nothing is drawn",
    "all-black": lambda p: "your render is all black",
    "flat-colour": lambda p: "your render is one flat colour (RGB {}, {}, {})".format(*p.get("colour")),
    "no-term-shows": lambda p: "no lighting term shows in your render",
    "unset-values": lambda p: (f"nothing sets {_names(p.get('names'))} "
                               f"({_plural(p.get('names'), 'it stays', 'they stay')} 0)"),
    "unset-flags": lambda p: (f"nothing sets the flag{_plural(p.get('names'), '', 's')} {_names(p.get('names'))} "
                              "(0): if one picks a shading mode, 0 must be the lit one, or the assignment sets it "
                              "(`uniforms:`)"),
    "attributes-without-data": lambda p: (
        f"the attribute{_plural(p.get('names'), '', 's')} {_names(p.get('names'))} "
        f"get{_plural(p.get('names'), 's', '')} no data (every vertex reads (0, 0, 0, 1))"),
    "white-samplers": lambda p: (f"the sampler{_plural(p.get('names'), '', 's')} {_names(p.get('names'))} "
                                 f"{_plural(p.get('names'), 'gets', 'get')} only a plain white texture"),
    "never-used": lambda p: (f"{_names(p.get('names'))} {_plural(p.get('names'), 'is', 'are')} declared but never "
                             "reach the output"),
    "no-normal": lambda p: "the shader does not use the normal `vNormal`",
    "no-matrices": lambda p: ("your vertex shader uses none of the matrix uniforms, and this scene places its camera "
                              "and object with them"),
    "outside-view": lambda p: "gl_Position puts the whole object outside the view (or behind the camera)",
    "output-ignores-lighting": lambda p: ("the output does not depend on the lighting: check that the computed colour "
                                          "reaches gl_FragColor (or the fragment shader's out vec4)"),
    "input": _where,
    "compile": lambda p: f"does not compile: {_where(p)}",
    "link": lambda p: f"does not link: {_where(p)}",
    "contract": lambda p: f"contract error: {_where(p)}",
    "no-parameters": lambda p: (
        "contract error: this scene gives its matrices directly (`matrices:` or `camera: identity`), so nothing can "
        f"set {_names(p.get('names'))}, which your shader builds them from; such a shader is graded on scenes with "
        "`transform:` and `camera:`"),
    "timeout": lambda p: (f"{p.get('message')}{_on(p)}: does your shader have a loop that never ends, or an enormous "
                          "one? (a scene may take a couple of seconds of computing; a Phong shader needs a few "
                          "milliseconds)"),
    "scene-timeout": lambda p: (f"{p.get('message')}{_on(p)} while rendering the reference: the scene is too heavy to "
                                "render in time, not your shader; tell your instructor (`shadergrade validate` "
                                "measures the scenes)"),
    "fault": lambda p: f"{p.get('message')}{_on(p)} while running your shader",
    "not-graded": lambda p: f"not graded: {words(p.get('because'))}",
    "stopped-early": lambda p: "not graded: the grading stopped early",
    "hidden": lambda p: f"hidden: {_points(p.get('points'))} points"
                        + (f" ({p.get('scenes')} scenes)" if p.get("scenes", 1) > 1 else ""),
}


def words(p: Phrase) -> str:
    """The sentence a student reads for a phrase."""
    return _WORDS[p.kind](p)


def _title(title: str) -> str:
    return f"{title[0].lower()}{title[1:]}"


def reason_words(case: CaseResult) -> str:
    """A case's one line: its reason, and the known mistake it looks like when one is diagnosed."""
    reason = words(case.why) if case.why else ""
    if case.diagnosis:
        title = _title(case.diagnosis[0].title)
        if title not in reason:
            reason = f"{reason}; looks like: {title}"
    return reason


def detail_words(case: CaseResult, *, diagnosis: bool = True) -> tuple[str, ...]:
    """A case's messages: the diagnosed mistake first (unless `diagnosis` is off: the terminal sums
    those up once), then the details."""
    out = [words(p) for p in case.details]
    if case.diagnosis and diagnosis:
        d = case.diagnosis[0]
        out.insert(0, f"your render matches the known mistake '{d.title}' on {pct(d.match_fraction)} of the pixels "
                      f"(it explains {pct(d.confidence)} of the difference from the reference): {d.hint}")
    return tuple(out)


