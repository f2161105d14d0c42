"""A diagnosis that never misleads (issue 27, points 1 and 2): a known mistake is the submission's
story only where it explains most of the scenes that differ; otherwise every channel says it is
not a mistake shadergrade knows, and what the pictures show, with numbers."""

from __future__ import annotations

from dataclasses import replace

import pytest
import yaml

from conftest import ROOT
from shadergrade.grading.worker import grade_inline
from shadergrade.reference import Model, reference_sources, variants
from shadergrade.report import github, gradescope, page, terminal
from shadergrade.report.json_report import as_dict
from shadergrade.report.words import DESCRIBED, story_words
from shadergrade.results import GradeResult
from shadergrade.submission import Submission

UNSEEN = yaml.safe_load((ROOT / "benchmarks" / "unseen_mistakes.yaml").read_text(encoding="utf-8"))
NOT_KNOWN = "This is not a mistake shadergrade knows"


def _graded(m: dict, assignments, session) -> GradeResult:
    a = assignments[m["assignment"]]
    vs, fs = reference_sources(Model.of(a.spec), variants(a.spec)[0])
    v, f = vs.text, fs.text
    for old, new in m["edits"]:
        assert old in v or old in f, old
        v, f = v.replace(old, new), f.replace(old, new)
    result, _ = grade_inline(a, Submission(folder=m["id"], vertex=replace(vs, text=v), fragment=replace(fs, text=f)),
                             session=session)
    return result


@pytest.mark.parametrize("m", UNSEEN, ids=[m["id"] for m in UNSEEN])
def test_a_mistake_no_one_wrote_down_is_not_given_a_wrong_name_and_is_described(m, assignments, session):
    result = _graded(m, assignments, session)
    assert not result.passed
    assert result.story == "unknown" and not any(f.explains for f in result.findings), result.findings
    said = {(p.kind, p.get("term", "specular")) for c in result.cases for p in c.details if p.kind in DESCRIBED}
    assert any(k in m["describe"] and t == m["term"] for k, t in said), said
    story = story_words(result)
    assert story[0].startswith(NOT_KNOWN) and "What the pictures show:" in story[0]
    said_words = ("too dark", "too bright", "highlight", "lit ", "lights", "channels", "vanishes")
    assert any(k in " ".join(story) for k in said_words)
    if m["id"] == "highlight-in-diffuse-colour":  # the highlight is there, in another colour: not "missing"
        assert not any(c.why is not None and c.why.kind == "terms-wrong" and c.why.get("missing")
                       for c in result.cases)


def test_every_channel_says_a_mistake_is_not_known(assignments, session, tmp_path):
    result = _graded(next(m for m in UNSEEN if m["id"] == "diffuse-scaled"), assignments, session)
    outputs = {
        "terminal": terminal.render(result),
        "actions summary": github.summary(result),
        "gradescope": gradescope.results(result)["output"],
        "page": page.render(result),
    }
    for where, text in outputs.items():
        assert NOT_KNOWN in text, where
        assert "35 % too dark everywhere" in text, where
    assert as_dict(result)["story"] == "unknown"


def test_a_name_from_a_few_scenes_is_what_those_scenes_look_like_not_the_story(assignments, session):
    """The exponent doubled looks like the view vector's w = 1 on two of eight scenes: said so,
    without the catalogue's advice, which would point at code that is right."""
    result = _graded(next(m for m in UNSEEN if m["id"] == "exponent-doubled"), assignments, session)
    minority = [f for f in result.findings if not f.explains]
    assert minority and all(2 * len(f.scenes) <= f.differing for f in minority)
    text = terminal.render(result)
    for f in minority:
        line = next(x for x in text.splitlines() if f.title in x)
        assert line.strip().startswith("on scene") and "not the whole story" in line and f.hint not in text
    assert "matches the known mistake" not in text


def test_a_known_mistake_on_most_scenes_is_still_named_with_its_advice(grade):
    result = grade(ROOT / "student_template")
    assert result.story == "known"
    [f] = [f for f in result.findings if f.explains]
    assert f.mistake == "specular-dropped" and f.differing == len(f.scenes)
    text = terminal.render(result)
    assert "matches the known mistake 'Specular term missing'" in text and f.hint in text
    assert NOT_KNOWN not in text


def test_a_passing_submission_has_no_story(grade):
    result = grade("correct_gl120")
    assert result.story == "none" and story_words(result) == []


def test_an_older_result_without_the_counts_reads_back():
    """A results.jsonl line written before `differing` and `explains`: read back as a finding of
    unknown extent, worded as before (on N of the graded scenes, with its advice)."""
    from shadergrade.jsonshape import from_json
    from shadergrade.report.words import finding_words
    from shadergrade.results import Finding

    old = {"mistake": "specular-dropped", "title": "Specular term missing", "advice": "add it", "fit": None,
           "scenes": ["01", "02"], "graded": 8, "match_fraction": 0.99}
    f = from_json(Finding, old)
    assert (f.differing, f.explains) == (0, False)
    assert finding_words(f).startswith("your render matches the known mistake 'Specular term missing' on 2 of the 8")


@pytest.mark.parametrize("colour", ["vec4(0.0, 0.0, 0.0, 1.0)", "vec4(0.4, 0.05, 0.05, 1.0)"])
def test_a_black_or_one_colour_render_earns_no_lighting_points(colour, assignments, session):
    """On the dark torus (the light behind it) black matches most pixels: still no points, on any
    scene, and a constant colour neither."""
    m = {"id": "flat", "assignment": "phong",
         "edits": [["gl_FragColor = vec4(illuminate(lPos, vPos, vNorm, eye), 1.0);", f"gl_FragColor = {colour};"]]}
    result = _graded(m, assignments, session)
    torus = next(c for c in result.cases if c.id == "05-torus-light-behind")
    assert torus.points == 0.0 and torus.status.label == "fail"
    # told why: a render with no lighting, as it looks (all black, or the one colour it is)
    assert torus.why is not None and torus.why.kind == "unlit"
    assert torus.why.get("what").kind == ("all-black" if "0.0, 0.0, 0.0" in colour else "flat-colour")
    if "0.0, 0.0, 0.0" in colour:  # the share it matches would earn points by the credit curve
        assert torus.match_fraction > 0.85
    assert result.points == 0.0 and not result.passed


@pytest.mark.parametrize(("fixture", "assignment", "fits"), [
    ("per_vertex_lighting_in_phong", "phong", "`gouraud`"),
    ("angel_gouraud_desktop", "angel-phong", "`angel-gouraud`"),
])
def test_a_gouraud_hand_in_on_a_phong_assignment_is_told_which_assignment_fits(fixture, assignment, fits, grade):
    result = grade(fixture, assignment)
    [f] = [f for f in result.findings if f.explains]
    assert f.mistake == "per-vertex-lighting-in-phong" and fits in f.hint
    assert fits in terminal.render(result)


def test_a_term_switched_off_by_a_name_nothing_sets_is_blamed_on_that_name(assignments, session):
    """The highlight is in the code, times `specScale.x`, which nothing sets: not "specular term
    missing, add ks * Os * ...", but the name that reads 0."""
    m = {"id": "unset-scale", "assignment": "phong", "edits": [
        ["uniform float ks;", "uniform float ks;\nuniform vec2 specScale;"],
        ["vec3 specular = ks * specularColor.rgb * pow(RdotV, n);",
         "vec3 specular = specScale.x * ks * specularColor.rgb * pow(RdotV, n);"]]}
    result = _graded(m, assignments, session)
    shown = [c for c in result.cases if any(t.term == "specular" and t.exercised for t in c.terms)]
    assert shown and all(c.why is not None and c.why.kind == "missing-unset" for c in shown)
    assert all(c.why.get("names") == ("specScale",) for c in shown)
    assert not any(f.mistake == "specular-dropped" for f in result.findings)
    assert "which nothing sets, reads 0" in terminal.render(result)


def test_a_flat_render_that_changes_with_the_light_is_not_said_to_ignore_it(grade, tmp_path):
    """Black on a scene whose light is on the right, lit when the light is on the left: the output
    does depend on the lighting, from the wrong side; a truly constant output is told so."""
    from conftest import copy_submission

    def edited(name: str, new: str) -> GradeResult:
        folder = copy_submission("correct_gl120", tmp_path / name)
        frag = folder / "phong.frag"
        old = "gl_FragColor = vec4((ambient + diffuse + specular).rgb, 1.0);"
        assert old in frag.read_text()
        frag.write_text(frag.read_text().replace(old, new))
        return grade(folder)

    sided = edited("sided", "gl_FragColor = vec4(lPos.x > 0.0 ? vec3(0.0) : (ambient + diffuse + specular).rgb, 1.0);")
    first = sided.cases[0]
    assert first.why is not None and first.why.kind == "unlit"
    assert first.why.get("cause").kind == "light-from-elsewhere"
    assert "from the wrong side" in terminal.render(sided)
    constant = edited("constant", "gl_FragColor = vec4(0.0 * (ambient + diffuse + specular).rgb, 1.0);")
    assert constant.cases[0].why.get("cause").kind == "never-used"  # the compiler removed the lighting's inputs


def test_a_wrong_diffuse_colour_flags_the_diffuse_term_only(assignments, session):
    m = {"id": "blue-diffuse", "assignment": "phong", "edits": [[
        "vec3 diffuse = kd * diffuseColor.rgb * NdotL;", "vec3 diffuse = kd * vec3(0.2, 0.6, 0.9) * NdotL;"]]}
    result = _graded(m, assignments, session)
    for case in result.cases:
        wrong = {t.term for t in case.terms if t.exercised and t.status.label != "pass"}
        assert wrong == {"diffuse"}, (case.id, wrong)


def test_a_passing_submission_is_pass_not_partial_unless_a_scene_could_not_be_graded():
    from shadergrade.results import CaseResult, Status

    def result(*cases: CaseResult) -> GradeResult:
        return GradeResult(assignment="phong", submission="s", cases=cases, errors=(), warnings=(), bindings=(),
                           passing_score=0.8)

    right = CaseResult("a", "", Status.PASS, 10.0, 10.0)
    nearly = CaseResult("b", "", Status.PARTIAL, 9.0, 10.0)
    assert result(right, nearly).status is Status.PASS and result(right, nearly).passed
    assert result(nearly, CaseResult("c", "", Status.PARTIAL, 3.0, 10.0)).status is Status.PARTIAL  # 60 %: not passed
    assert result(right, right, right, right, CaseResult("e", "", Status.ERROR, 0.0, 1.0)).status is Status.ERROR


def test_the_largest_difference_is_told_of_a_scene_that_differs_only():
    """One pixel of 4096 off by 30/255 matches 99.98 %: a pass, not sent to look at that pixel; a
    scene that does not pass is."""
    import numpy as np

    from shadergrade.frame import Frame
    from shadergrade.grading import compare, phrases
    from shadergrade.results import Status

    covered = np.ones((64, 64), bool)
    ref = np.full((64, 64, 3), 0.5, np.float32)
    student = ref.copy()
    student[10, 20] += 30 / 255
    full = compare.compare(Frame.from_rgb(student, covered), Frame.from_rgb(ref, covered), tolerance=4)
    assert full.match_fraction > 0.999 and full.max_abs_error > 4 and full.worst is not None
    for status, told in ((Status.PASS, False), (Status.PARTIAL, True)):
        _, details = phrases.case_phrases(full, (), status, bound_roles=set(), tolerance=4)
        assert any(p.kind == "worst-pixel" for p in details) == told


def test_the_scenes_a_mistake_is_counted_on_leave_hidden_ones_out():
    """Six visible scenes and a hidden one, all with the same mistake: "on 6 of the 6 scenes"; the
    student's view (hidden scenes as one line) says the same."""
    from shadergrade.report.redact import for_students
    from shadergrade.results import CaseResult, Diagnosis, Status

    d = (Diagnosis("specular-dropped", "Specular term missing", "add it", 0.9, 0.99),)
    cases = tuple(CaseResult(f"0{i}", "", Status.PARTIAL, 6.0, 10.0, hidden=i == 7, diagnosis=d)
                  for i in range(1, 8))
    result = GradeResult(assignment="phong", submission="s", cases=cases, errors=(), warnings=(), bindings=(),
                         passing_score=0.8)
    [f] = result.findings
    assert (len(f.scenes), f.differing, f.graded) == (6, 6, 6) and f.explains
    for shown in (result, for_students(result)):
        assert "on 6 of the 6 scenes where it differs" in story_words(shown)[0]
