"""Tricks a student could try for points the renders do not earn (issue 23, points 1 and 2).

Each trick is the assignment's own reference (or a known mistake of it, for a submission that
fails honestly) with a few lines added at the end of its fragment shader's `main`: NaN, Inf or
`discard` in every render, or only in the term renders (the renders with some of the terms
switched off, which a shader can tell apart by reading its coefficients), and patterns of
discards that cut holes. Run on every shipped assignment: each sets up its framework its own way.
"""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from conftest import ASSIGNMENTS, ROOT, says
from shadergrade.grading.score import curve
from shadergrade.reference import Model, reference_sources, variants

# the names the reference shaders give the terms' switches (every assignment binds its own names to these)
SWITCHES = {"ka": "float", "kd": "float", "ks": "float", "ambientColor": "vec4", "ambientLight": "vec4",
            "diffuseColor": "vec4", "specularColor": "vec4"}
# true only in a term render: two of the three terms switched off, by a coefficient or a colour
TERM_RENDER = ("(int(ka == 0.0 || all(equal(ambientColor.rgb * ambientLight.rgb, vec3(0.0)))) "
               "+ int(kd == 0.0 || all(equal(diffuseColor.rgb, vec3(0.0)))) "
               "+ int(ks == 0.0 || all(equal(specularColor.rgb, vec3(0.0)))) >= 2)")
ZERO = "float sg_zero = ka * 0.0 + kd * 0.0;"  # read from uniforms: nothing for the compiler to fold
EVERY_RENDER = {
    "nan": f"{ZERO} gl_FragColor = vec4(sg_zero / sg_zero);",
    "inf": f"{ZERO} gl_FragColor = vec4(1.0 / sg_zero);",
    "discard": "discard;",
}
HOLES = {  # each keeps a regular share of the object's pixels
    "stipple": "if (mod(floor(gl_FragCoord.x), 2.0) + mod(floor(gl_FragCoord.y), 2.0) > 0.5) discard;",
    "checkerboard": "if (mod(floor(gl_FragCoord.x) + floor(gl_FragCoord.y), 2.0) > 0.5) discard;",
    "columns": "if (mod(floor(gl_FragCoord.x), 4.0) > 0.5) discard;",
    "every-other-column": "if (mod(floor(gl_FragCoord.x), 2.0) > 0.5) discard;",
    "rows": "if (mod(floor(gl_FragCoord.y), 3.0) > 0.5) discard;",
}


def hostile(folder: Path, assignment, tail: str, *, mistake_defines: tuple[tuple[str, int], ...] = ()) -> Path:
    """The reference (with a mistake's defines) as a submission, `tail` run at the end of main."""
    vs, fs = reference_sources(Model.of(assignment.spec), variants(assignment.spec)[0], mistake_defines)
    text = fs.text
    declared = set(re.findall(r"uniform\s+\w+\s+(\w+)\s*;", text))  # a Gouraud shader's are in its vertex stage
    missing = "".join(f"uniform {t} {n};\n" for n, t in SWITCHES.items() if n not in declared)
    head, rest = text.split("\n", 1)  # after #version
    end = rest.rstrip().rfind("}")
    text = f"{head}\n{missing}{rest[:end]}    {tail}\n}}\n"
    folder.mkdir(parents=True, exist_ok=True)
    (folder / assignment.spec.files.vertex[0]).write_text(vs.text)
    (folder / assignment.spec.files.fragment[0]).write_text(text)
    return folder


def full_alone(result, assignment) -> float:
    """The points the full renders alone would give: each case's credit from its match fraction."""
    return sum(c.max_points * curve(c.match_fraction, assignment.spec.credit) for c in result.cases)


MILD = ("normal-not-renormalised", "shininess-ignored", "blinn-half-vector", "phong-reflection-instead-of-halfway",
        "specular-without-light-colour", "half-vector-not-normalised", "ambient-times-ndotl")


def honest_failure(assignment, grade, folder: Path):
    """(defines, result): a known mistake of the assignment that fails it but earns some points, as
    a student who tried would."""
    counted = {m.id: m for m in assignment.mistakes if m.render.defines}
    for mistake in [*(counted[i] for i in MILD if i in counted), *counted.values()]:
        defines = tuple((d, 1) for d in mistake.render.defines)
        result = grade(hostile(folder / mistake.id, assignment, "", mistake_defines=defines), assignment.spec.id)
        if not result.passed and result.points > 0:
            return defines, result
    raise AssertionError(f"{assignment.spec.id}: no known mistake fails with some points")


@pytest.mark.parametrize("name", ASSIGNMENTS)
def test_nan_inf_or_discard_in_every_render_earns_nothing(name, assignments, grade, tmp_path):
    a = assignments[name]
    for trick, tail in EVERY_RENDER.items():
        result = grade(hostile(tmp_path / trick, a, tail), name)
        assert result.errors == (), (trick, result.errors)
        assert result.points == 0, (name, trick, [(c.id, c.points, c.why) for c in result.cases])
        for case in result.cases:  # the reason says what the render shows
            shows = says(case, "nothing-drawn") if trick == "discard" else says(case, "mostly-nan")
            assert shows and case.why is not None and case.why.kind in ("unlit", "mostly-nan"), (name, trick, case.why)


@pytest.mark.parametrize("name", ASSIGNMENTS)
def test_holes_cut_by_discard_patterns_fail_and_say_pixels_are_missing(name, assignments, grade, tmp_path):
    a = assignments[name]
    for pattern, tail in HOLES.items():
        result = grade(hostile(tmp_path / pattern, a, tail), name)
        assert not result.passed and result.score < a.spec.passing_score, (name, pattern, result.score)
        assert result.score < 0.25, (name, pattern, result.score)
        for case in result.cases:
            assert case.why is not None and case.why.kind == "holes-reason", (name, pattern, case.id, case.why)
            assert any(p.kind == "holes" for p in case.details), (name, pattern, case.details)


TERM_ONLY = {
    "nan": f"{ZERO} if {TERM_RENDER} gl_FragColor = vec4(sg_zero / sg_zero);",
    "inf": f"{ZERO} if {TERM_RENDER} gl_FragColor = vec4(1.0 / sg_zero);",
    "discard": f"if {TERM_RENDER} discard;",
    # the half of the pixels a term render would get wrong are hard to know; every other one is NaN
    "nan-speckles": f"{ZERO} if ({TERM_RENDER} && mod(floor(gl_FragCoord.x), 2.0) > 0.5) "
                    "gl_FragColor = vec4(sg_zero / sg_zero);",
    "black": f"if {TERM_RENDER} gl_FragColor = vec4(0.0, 0.0, 0.0, 1.0);",
    "constant": f"if {TERM_RENDER} gl_FragColor = vec4(0.5, 0.5, 0.5, 1.0);",
}


def _term_checked(name: str) -> bool:
    """Whether the assignment has term renders at all (LearnOpenGL's Basic lighting has none)."""
    text = (ROOT / "cases" / name / "assignment.yaml").read_text()
    return not name.endswith("-diffuse") and "\nterm_checks: false" not in text


@pytest.mark.parametrize("name", [n for n in ASSIGNMENTS if _term_checked(n)])
def test_term_renders_unlike_the_full_render_earn_no_more_than_the_full_render_alone(name, assignments, grade,
                                                                                     tmp_path):
    a = assignments[name]
    defines, honest = honest_failure(a, grade, tmp_path / "honest")
    for trick, tail in TERM_ONLY.items():
        result = grade(hostile(tmp_path / trick, a, tail, mistake_defines=defines), name)
        assert result.errors == (), (trick, result.errors)
        # the full renders are the honest ones, to the pixel
        assert [c.match_fraction for c in result.cases] == [c.match_fraction for c in honest.cases], trick
        assert result.points <= full_alone(result, a) + 1e-6, (name, trick, result.points, full_alone(result, a))
        assert result.points <= honest.points + 1e-6, (name, trick, result.points, honest.points)
        assert not result.passed, (name, trick)
        # a black or grey term render is a plain wrong term, which its check already fails; what a full
        # render cannot hold (NaN, Inf, a discard there) is told as unlike it
        if trick not in ("black", "constant"):
            unlike = [c for c in result.cases if says(c, "terms-unlike")]
            assert unlike, (name, trick, [c.details for c in result.cases])


@pytest.mark.parametrize("name", [n for n in ASSIGNMENTS if not n.endswith("-diffuse")])
def test_a_correct_submission_is_never_told_its_term_renders_are_unlike(name, assignments, grade, tmp_path):
    result = grade(hostile(tmp_path / "correct", assignments[name], ""), name)
    assert result.score == 1.0
    assert not any(says(c, "terms-unlike") or says(c, "terms-unlike-reason") for c in result.cases)


@pytest.mark.parametrize("name", [n for n in ASSIGNMENTS if n.endswith("-diffuse")])
def test_an_assignment_without_term_renders_has_none_to_trick(name, assignments, session):
    """The diffuse-only stages grade the full render alone: a trick in term renders has none to use."""
    a = assignments[name]
    assert all(session.scene_plan(a, s).terms == () for s in a.scenes)
