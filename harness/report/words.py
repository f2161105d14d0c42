"""The words a student reads: each `Phrase` kind's sentence, a case's one-line reason and its
messages. The grading code states what it found as phrases (grading/phrases.py); only the reporters
turn them into words, and nothing reads words back.
"""

from __future__ import annotations

from collections.abc import Callable

from ..results import CaseResult, Diagnosis, Finding, GradeResult, Phrase, Status
from . import points as _points


def pct(x: float) -> str:
    return f"{100 * x:.1f} %"


def _names(names: tuple[str, ...] | list[str]) -> str:
    quoted = [f"`{n}`" for n in names]
    return quoted[0] if len(quoted) == 1 else ", ".join(quoted[:-1]) + " and " + quoted[-1]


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


def _term(p: Phrase) -> str:
    return "your render" if p.get("term") == "render" else f"the {p.get('term')} term"


def _factor_words(p: Phrase) -> str:
    k = p.get("factor")
    how = f"about {round(abs(1 - k) * 100)} % too {'dark' if k < 1 else 'bright'} everywhere"
    return f"{_term(p)} is {how} ({k:.2f} times the reference's): a factor or a coefficient is off."


def _size_words(p: Phrase) -> str:
    ratio = p.get("ratio")
    size = f"{ratio:.1f} times as large as" if ratio > 1 else f"{1 / ratio:.1f} times smaller than"
    return (f"the highlight is {size} the reference's: it behaves like an exponent n ≈ {p.get('exponent'):.3g} where "
            f"the scene uses {p.get('shininess'):g}.")


def _moved_words(p: Phrase) -> str:
    dx, dy = p.get("dx"), p.get("dy")
    parts = [f"{abs(dx)} pixels {'right' if dx > 0 else 'left'}" if abs(dx) >= 2 else "",
             f"{abs(dy)} pixels {'down' if dy > 0 else 'up'}" if abs(dy) >= 2 else ""]
    return (f"the highlight sits {' and '.join(x for x in parts if x)} from the reference's: a reflection or view "
            "vector that points elsewhere.")


_WORDS: dict[str, Callable[[Phrase], str]] = {
    "term-factor": _factor_words,
    "channels-swapped": lambda p: (f"{_term(p)} has its colour channels in another order ("
                                   f"{', '.join(p.get('channels'))}): a swizzle such as .bgr, or a colour written in "
                                   "the wrong order?"),
    "lit-wrong-side": lambda p: (f"{_term(p)} is lit where the reference's is dark and dark where it is lit ("
                                 f"{pct(p.get('dark'))} of the dark side lit, {pct(p.get('lit'))} of the lit side): "
                                 "the light seems to come from the opposite side (the light vector reversed?)."),
    "lit-dark-side": lambda p: (f"{_term(p)} also lights {pct(p.get('dark'))} of the side the light does not reach, "
                                "which the reference leaves dark: a negative dot product is taken as positive "
                                "(abs(), or a sign) or not clamped."),
    "term-fed-elsewhere": lambda p: (
        f"the {p.get('term')} term is in your full render, but it vanishes when only the other terms' inputs are "
        f"switched off: it reads an input of another term (the diffuse colour or kd in the highlight?)."),
    "highlight-size": _size_words,
    "highlight-moved": _moved_words,
    "highlight-peak": lambda p: (f"the highlight's peak is {p.get('factor'):.2f} times the reference's "
                                 f"({'brighter' if p.get('factor') > 1 else 'darker'})."),
    "highlight-colour": lambda p: (f"the highlight's colour is RGB {tuple(p.get('colour'))} where the reference's is "
                                   f"RGB {tuple(p.get('reference'))} (8-bit, averaged over it): the specular colour "
                                   "or the light's is not the one the scene sets."),
    "fixed-value": lambda p: (f"your shader does not read the {p.get('what')} (`{p.get('role')}`): it behaves like a "
                              f"fixed {p.get('value')}; this scene uses {p.get('actual')}."),
    "fixed-direction": lambda p: (f"your shader does not read the light position: it lights as if from the fixed "
                                  f"direction {p.get('direction')} in {p.get('space')} space; this scene's light is "
                                  f"at {p.get('actual')} ({p.get('sent')} space, as sent)."),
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
    "light-from-elsewhere": lambda p: ("it does change with the light on the other side of the object, so it reads "
                                       "the lighting: the light seems to come from the wrong side (check the light "
                                       "position's space and the sign of the light vector)"),
    "output-ignores-lighting": lambda p: ("the output does not depend on the lighting: check that the computed colour "
                                          "reaches gl_FragColor (or the fragment shader's out vec4)"),
    "input": _where,
    "compile": lambda p: f"does not compile: {_where(p)}",
    "link": lambda p: f"does not link: {_where(p)}",
    "contract": lambda p: f"contract error: {_where(p)}",
    "missing-unset": lambda p: (f"{' and '.join(p.get('terms'))} term{'s' if len(p.get('terms')) > 1 else ''} "
                                f"missing from your render, and {_names(p.get('names'))}, which nothing sets, reads 0:"
                                " if the term is in your code, that is what switches it off (see the warnings); "
                                f"{pct(p.get('fraction'))} of pixels match"),
    "other-framework": lambda p: (f"not graded: your shader builds its matrices from {_names(p.get('names'))}, "
                                  "which this assignment's framework does not send (see the errors)"),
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


def hint_words(d: Diagnosis | Finding) -> str:
    """A diagnosis's advice, after the value fitted when an input is ignored."""
    return f"{words(d.fit)} {d.hint}" if d.fit is not None else d.hint


def _scenes(ids: tuple[str, ...]) -> str:
    return ("scene " if len(ids) == 1 else "scenes ") + (ids[0] if len(ids) == 1 else
                                                         ", ".join(ids[:-1]) + " and " + ids[-1])


def finding_words(f: Finding) -> str:
    """A known mistake in a submission's summary: its story where it explains most of the scenes
    that differ (with its advice), else only what those scenes look like."""
    title = f.title
    if f.explains or not f.differing:  # (a result written before `differing` was)
        return (f"your render matches the known mistake '{title}' on {len(f.scenes)} of the "
                f"{f.differing or f.graded} scenes where it differs ({100 * f.match_fraction:.0f} % of pixels): "
                f"{hint_words(f)}")
    return (f"on {_scenes(f.scenes)} it looks like '{title}', but not on the other "
            f"{f.differing - len(f.scenes)} scenes where your render differs: that is not the whole story")


def unknown_words(differing: int, graded: int, described: bool) -> str:
    return (f"This is not a mistake shadergrade knows: your render differs from the reference on {differing} of "
            f"{graded} scenes, and no known mistake explains most of them. "
            + ("What the pictures show:" if described else "The scenes' details say which terms differ."))


def story_words(result: GradeResult) -> list[str]:
    """The submission's story, a sentence each, for every channel's summary: the known mistakes
    that explain most of the scenes where the render differs, what only some scenes look like,
    and, where none explains most, that it is not a mistake shadergrade knows."""
    out = [finding_words(f) for f in result.findings]
    if result.story == "unknown":
        differing = [c for c in result.cases if c.status in (Status.PARTIAL, Status.FAIL) and not c.hidden]
        graded = sum(1 for c in result.cases if c.status is not Status.ERROR and not c.hidden)
        described = described_words(differing)
        out[:0] = [unknown_words(len(differing), graded, bool(described)), *described]
    return out


# what diagnosis/describe.py says of a picture
DESCRIBED = ("term-fed-elsewhere", "lit-wrong-side", "lit-dark-side", "channels-swapped", "term-factor",
             "highlight-size", "highlight-moved", "highlight-peak", "highlight-colour")
MAX_DESCRIBED = 3


def described_words(cases: list[CaseResult]) -> list[str]:
    """What the pictures show across the scenes that differ: each kind of description (of a term)
    with the number of scenes it holds on, the most common first (the first scene's numbers)."""
    seen: dict[tuple[str, str], list[Phrase]] = {}
    for case in cases:
        for p in dict.fromkeys(p for p in case.details if p.kind in DESCRIBED):
            seen.setdefault((p.kind, str(p.get("term", "specular"))), []).append(p)
    ranked = sorted(seen.values(), key=lambda ps: (-len(ps), DESCRIBED.index(ps[0].kind)))
    return [f"on {len(ps)} of the {len(cases)} scenes that differ, {words(ps[0]).rstrip('.')}."
            for ps in ranked[:MAX_DESCRIBED]]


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
                      f"(it explains {pct(d.confidence)} of the difference from the reference): {hint_words(d)}")
    return tuple(out)


