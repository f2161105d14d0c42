"""The words of every phrase kind (report/words.py), one test a kind: the other tests assert the
phrases a case says (kind and parameters, conftest.says), so a wording changes here alone.

Each row: a phrase as the grading code builds it, and what its words must say (the numbers and
names it carries, and the advice that makes it actionable)."""

from __future__ import annotations

import pytest

from shadergrade.report.words import _WORDS, words
from shadergrade.results import phrase

where = {"file": "phong.frag", "line": 12, "message": "'vec3' : undeclared identifier", "more": 2}
nothing = phrase("nothing-drawn")
unset = phrase("unset-values", names=["lampColour"])

KINDS = [
    (phrase("matches", fraction=0.9987), ["matches the reference", "99.9 %"]),
    (phrase("mostly-nan", count=512), ["512 pixels", "NaN/Inf", "pow of a negative base"]),
    (phrase("wrong-place", count=901), ["wrong place", "901 pixels"]),
    (phrase("holes-reason", count=77), ["77 pixels missing inside the object", "discard"]),
    (phrase("holes", count=77), ["77 pixels", "missing from your render", "`discard`"]),
    (phrase("terms-wrong", terms=["specular"], missing=True, fraction=0.5), ["specular term missing", "50.0 %"]),
    (phrase("terms-wrong", terms=["diffuse", "specular"], missing=False, fraction=0.25),
     ["diffuse and specular terms wrong", "25.0 %"]),
    (phrase("partly-matches", fraction=0.933, tolerance=4.0), ["93.3 % of pixels match (within 4/255)"]),
    (phrase("nan-pixels", count=3), ["3 pixels are NaN or infinite", "max(dot(R, V), 0.0)"]),
    (phrase("coverage-without-matrices", count=40), ["40 pixels", "none of the matrix uniforms"]),
    (phrase("coverage", count=40, student_only=30, reference_only=10),
     ["40 pixels", "30 only in yours", "10 only in the reference", "gl_Position"]),
    (phrase("terms-unlike-reason", unlike="nonfinite", fraction=0.5), ["term renders unlike", "NaN/Inf only there"]),
    (phrase("terms-unlike", unlike="coverage", count=12), ["cover 12 pixels differently", "no more than your full"]),
    (phrase("term-alone", term="diffuse", fraction=0.42), ["the diffuse term alone matches 42.0 %"]),
    (phrase("worst-pixel", x=3, y=4, expected=[1, 2, 3], actual=[4, 5, 6]),
     ["pixel (3, 4)", "expected RGB (1, 2, 3), got (4, 5, 6)"]),
    (phrase("unlit", what=nothing, cause=unset), ["nothing is drawn: nothing sets `lampColour` (it stays 0)"]),
    (phrase("unlit-causes", what=nothing, causes=[unset, phrase("no-normal")]),
     ["nothing is drawn, while the reference shows the lit object", "`lampColour`", "`vNormal`", "docs/contract.md"]),
    (nothing, ["nothing is drawn"]),
    (phrase("all-black"), ["all black"]),
    (phrase("flat-colour", colour=(10, 20, 30)), ["one flat colour (RGB 10, 20, 30)"]),
    (phrase("no-term-shows"), ["no lighting term shows"]),
    (phrase("unset-values", names=["at", "up"]), ["nothing sets `at` and `up` (they stay 0)"]),
    (phrase("unset-flags", names=["isTex", "flag"]), ["the flags `isTex` and `flag`", "`uniforms:`"]),
    (phrase("attributes-without-data", names=["vColor"]), ["the attribute `vColor` gets no data"]),
    (phrase("white-samplers", names=["tex"]), ["the sampler `tex` gets only a plain white texture"]),
    (phrase("never-used", names=["a", "b"]), ["`a` and `b` are declared but never reach the output"]),
    (phrase("no-normal"), ["does not use the normal `vNormal`"]),
    (phrase("no-matrices"), ["none of the matrix uniforms"]),
    (phrase("outside-view"), ["outside the view"]),
    (phrase("output-ignores-lighting"), ["does not depend on the lighting", "gl_FragColor"]),
    (phrase("input", **where), ["phong.frag line 12: 'vec3' : undeclared identifier (+2 more)"]),
    (phrase("compile", **where), ["does not compile: phong.frag line 12:"]),
    (phrase("link", **{**where, "line": None}), ["does not link: phong.frag: "]),
    (phrase("contract", **where), ["contract error: phong.frag line 12"]),
    (phrase("no-parameters", names=["cLookAt"]), ["gives its matrices directly", "`cLookAt`", "`transform:`"]),
    (phrase("timeout", message="stopped after 2 s", case="01-sphere"),
     ["stopped after 2 s on case 01-sphere", "a loop that never ends"]),
    (phrase("scene-timeout", message="stopped after 2 s", case="01-sphere"),
     ["stopped after 2 s on case 01-sphere while rendering the reference", "not your shader"]),
    (phrase("fault", message="the GL driver crashed (signal 11)", case=None),
     ["the GL driver crashed (signal 11) while running your shader"]),
    (phrase("not-graded", because=phrase("fault", message="the render process is gone", case="02-x")),
     ["not graded: the render process is gone on case 02-x"]),
    (phrase("stopped-early"), ["not graded: the grading stopped early"]),
    (phrase("hidden", points=20.0, scenes=2), ["hidden: 20 points (2 scenes)"]),
    (phrase("fixed-value", role="shininess", what="exponent", value="10", actual="32"),
     ["your shader does not read the exponent (`shininess`): it behaves like a fixed 10; this scene uses 32."]),
    (phrase("light-from-elsewhere"), ["does change with the light on the other side", "from the wrong side"]),
    (phrase("missing-unset", terms=["specular"], names=["specStrength"], fraction=0.6),
     ["specular term missing from your render, and `specStrength`, which nothing sets, reads 0",
      "if the term is in your code", "60.0 %"]),
    (phrase("other-framework", names=["theta", "trans"]),
     ["not graded: your shader builds its matrices from `theta` and `trans`", "does not send"]),
    # what the pictures show (diagnosis/describe.py)
    (phrase("term-factor", term="diffuse", factor=0.65), ["the diffuse term is about 35 % too dark everywhere",
                                                          "0.65 times the reference's"]),
    (phrase("term-factor", term="render", factor=1.5), ["your render is about 50 % too bright everywhere"]),
    (phrase("channels-swapped", term="diffuse", channels=["red <- blue", "blue <- red"]),
     ["the diffuse term has its colour channels in another order (red <- blue, blue <- red)", ".bgr"]),
    (phrase("lit-wrong-side", term="diffuse", dark=0.6, lit=0.1),
     ["lit where the reference's is dark and dark where it is lit (60.0 % of the dark side lit, 10.0 % of the lit",
      "opposite side"]),
    (phrase("lit-dark-side", term="specular", dark=0.466),
     ["the specular term also lights 46.6 % of the side the light does not reach", "abs()"]),
    (phrase("highlight-size", ratio=50.5, exponent=0.63, shininess=32.0),
     ["50.5 times as large as the reference's", "exponent n ≈ 0.63 where the scene uses 32"]),
    (phrase("highlight-size", ratio=0.5, exponent=200.0, shininess=100.0),
     ["2.0 times smaller than the reference's", "n ≈ 200 where the scene uses 100"]),
    (phrase("highlight-size", ratio=0.004, exponent=8000.0, shininess=32.0),
     ["250.0 times smaller than the reference's", "n ≈ 8e+03"]),
    (phrase("highlight-moved", dx=-7, dy=5),
     ["the highlight sits 7 pixels left and 5 pixels down from the reference's"]),
    (phrase("term-fed-elsewhere", term="specular"), ["the specular term is in your full render, but it vanishes",
                                                     "reads an input of another term"]),
    (phrase("highlight-peak", factor=0.69), ["peak is 0.69 times the reference's (darker)"]),
    (phrase("highlight-colour", colour=[200, 0, 0], reference=[255, 230, 180]),
     ["colour is RGB (200, 0, 0) where the reference's is RGB (255, 230, 180)"]),
    (phrase("fixed-direction", direction="(0, 0, 1)", space="eye", actual="(1, 2, 3, 1)", sent="world"),
     ["does not read the light position", "fixed direction (0, 0, 1) in eye space",
      "this scene's light is at (1, 2, 3, 1) (world space, as sent)"]),
]


@pytest.mark.parametrize("p, says", KINDS, ids=[f"{p.kind}-{i}" for i, (p, _) in enumerate(KINDS)])
def test_each_phrase_kind_says_its_numbers_names_and_advice(p, says):
    text = words(p)
    for part in says:
        assert part in text, (p.kind, part, text)


def test_every_phrase_kind_has_its_words_test():
    assert {p.kind for p, _ in KINDS} == set(_WORDS)


def test_a_timeout_never_blames_a_loop_when_the_scene_is_too_heavy():
    assert "loop" not in words(phrase("scene-timeout", message="stopped after 2 s", case="01"))
