"""The references and correct student solutions get full marks; real renders on llvmpipe."""

from __future__ import annotations

import pytest

from conftest import ASSIGNMENTS, ROOT, write_reference
from shadergrade.reference import variants
from shadergrade.report.words import reason_words
from shadergrade.results import Status


@pytest.mark.parametrize("name", ASSIGNMENTS)
def test_every_accepted_reference_variant_scores_full_marks(name, assignments, grade, tmp_path):
    a = assignments[name]
    # (the normal normalised per vertex: each accepted reading once, below, not with every other one)
    for i, variant in enumerate(v for v in variants(a.spec) if not v.normalize_vertex):
        result = grade(write_reference(tmp_path / f"v{i}", a, variant), name)
        assert result.errors == ()
        assert result.score == 1.0, (variant.name, [(c.id, c.match_fraction, reason_words(c)) for c in result.cases])
        assert all(c.status is Status.PASS for c in result.cases)
        assert len(result.cases) >= 6


@pytest.mark.parametrize("name", ASSIGNMENTS)
def test_a_normal_normalised_per_vertex_before_interpolation_is_accepted_everywhere(name, assignments, grade,
                                                                                    tmp_path):
    """The course's skeleton normalises the normal in the vertex shader; interpolated, then
    renormalised, it points a little elsewhere than the interpolated raw normal under uneven scale
    (the 2015 set-up's three rotations of an ellipsoid: 98.6 % without this variant)."""
    from dataclasses import replace

    a = assignments[name]
    assert True in a.spec.variants.normalize_vertex
    variant = replace(variants(a.spec)[0], normalize_vertex=True)
    result = grade(write_reference(tmp_path / "normalised", a, variant), name)
    assert result.score == 1.0, [(c.id, c.match_fraction, reason_words(c)) for c in result.cases]
    if name == "course2015-phong":
        [case] = [c for c in result.cases if c.id == "09-ellipsoid-three-rotations"]
        assert "normals normalised per vertex" in case.variant


@pytest.mark.parametrize("fixture", [
    "correct_gl120", "correct_gl110_aliases", "correct_gl150_out_vec4", "correct_gl330", "correct_gles300",
    "correct_gles100", "correct_double_sign_flip",
])
def test_correct_student_solution_scores_full_marks_on_phong(fixture, grade):
    result = grade(fixture)
    assert result.errors == ()
    assert result.score == 1.0, [(c.id, c.match_fraction, reason_words(c)) for c in result.cases]
    assert result.passed
    for case in result.cases:
        assert case.why is not None and case.why.kind == "matches"
        assert {t.term for t in case.terms} == {"ambient", "diffuse", "specular"}
        assert all(t.status is Status.PASS for t in case.terms)


def test_aliases_and_adapted_types_are_reported_as_bound(grade):
    result = grade("correct_gl110_aliases")
    bound = {b["role"]: b for b in result.bindings}
    assert bound["lightPosition"]["name"] == "lightPos" and bound["lightPosition"]["alias"]
    assert bound["specularColor"]["name"] == "specColor"
    assert bound["shininess"]["name"] == "specExp" and bound["shininess"]["type"] == "int"
    assert bound["shininess"]["adapted"]
    assert bound["projMatrix"]["name"] == "projectionMatrix"


def test_packed_kcoeff_and_vec3_colours_are_adapted(grade):
    result = grade("correct_gl150_out_vec4")
    bound = {b["role"]: b for b in result.bindings}
    assert bound["kCoeff"]["type"] == "vec3"
    assert bound["lightColor"]["type"] == "vec3" and bound["lightColor"]["adapted"]
    assert result.score == 1.0


def test_lectures_gouraud_diffuse_shader_passes_gouraud_diffuse(grade):
    result = grade("lecture_gouraud_diffuse", "gouraud-diffuse")
    assert result.errors == ()
    assert result.score == 1.0, [(c.id, c.match_fraction) for c in result.cases]
    # it declares no matrix uniforms: the identity matrices are constants in the shader
    assert not any(b["role"].endswith("Matrix") for b in result.bindings)


def test_template_gets_partial_credit_and_is_told_specular_is_missing(grade):
    result = grade(ROOT / "student_template")
    assert 0.3 < result.score < 0.8
    assert not result.passed
    with_highlight = [c for c in result.cases if any(t.term == "specular" and t.exercised for t in c.terms)]
    assert with_highlight
    for case in with_highlight:
        assert case.status is Status.PARTIAL
        assert case.why is not None and case.why.kind == "terms-wrong", case.why
        assert case.why.get("terms") == ("specular",) and case.why.get("missing")
        spec = next(t for t in case.terms if t.term == "specular")
        assert spec.status is Status.FAIL and not spec.present
        assert all(t.status is Status.PASS for t in case.terms if t.term != "specular")
    unused = {w.message.split("`")[1] for w in result.warnings if "never used" in w.message}
    assert unused == {"specularColor", "shininess", "ks"}


@pytest.mark.parametrize("fixture", ["correct_gl120", "pow_of_negative_base"])  # the second draws NaNs
def test_a_drawn_frame_converted_in_its_box_is_the_frame_converted_whole(fixture, session, assignments):
    """render_passes converts only the covered box to 8-bit (Frame.drawn); on real renders, with
    and without NaN, that is what converting the whole float frame gives."""
    import numpy as np

    from conftest import SUBMISSIONS
    from shadergrade.frame import Frame
    from shadergrade.grading.session import bind, submit_student
    from shadergrade.submission import load_submission

    a = assignments["phong"]
    sub = load_submission(SUBMISSIONS / fixture, a.spec.files)
    bound = bind(session.gl, sub.vertex, sub.fragment, a)
    nan = 0
    for scene in a.scenes:
        for f in submit_student(session, a, scene, bound).result():
            whole = Frame.from_rgb(f.rgb, f.covered)
            for x, y in ((f.planes, whole.planes), (f.nonfinite, whole.nonfinite), (f.valid, whole.valid)):
                assert x.dtype == y.dtype and (x == y).all()
            assert f.box == whole.box
            nan += int(np.count_nonzero(f.nonfinite))
    session.gl.release(bound.program)
    assert (nan > 0) == (fixture == "pow_of_negative_base")


def _bytes(frames):
    return [(f.planes.tobytes(), f.covered.tobytes(), f.nonfinite.tobytes()) for f in frames]


def test_a_reference_frame_is_the_same_whichever_passes_are_drawn_beside_it(session, assignments, monkeypatch):
    """llvmpipe's interpolation differs by an 8-bit step here and there from one place of the
    side-by-side framebuffer to the next, so each reference pass is drawn where the student's same
    pass is, whatever else the store lacked: all of a scene's frames at once, each alone, in
    reverse, the terms after the full render came from elsewhere (the disk, another worker) give
    the same bytes. Before, a frame missing alone was drawn first: 13,924 pixels of this ambient
    term one step off, and two workers sharing a new cache saved different frames."""
    from shadergrade.grading.session import Session

    monkeypatch.setenv("SHADERGRADE_CACHE", "off")
    a = assignments["angel-gouraud"]
    scene, variant = a.scenes[0], variants(a.spec)[0]
    mistake = next(m for m in a.mistakes if m.id == "shininess-ignored")
    terms = (None, *session.scene_plan(a, scene).terms)
    assert terms == (None, "ambient", "diffuse", "specular")
    for m in (None, mistake):
        together = _bytes(Session(session.gl).reference_frames(a, scene, variant, terms, m))
        alone = [_bytes(Session(session.gl).reference_frames(a, scene, variant, (t,), m))[0] for t in terms]
        backwards = _bytes(Session(session.gl).reference_frames(a, scene, variant, terms[::-1], m))[::-1]
        later = Session(session.gl)
        later.reference_frames(a, scene, variant, (None,), m)  # the full render first, the terms missing
        assert together == alone == backwards == _bytes(later.reference_frames(a, scene, variant, terms, m))

    # why: the ambient pass drawn first is not the ambient pass drawn second
    r = Session(session.gl)
    sp, ref = r.scene_plan(a, scene), r.reference(a, variant, mistake)
    first = r.gl.submit_passes(ref.program, ref.plan, r.mesh(scene), [sp.passes[1]], scene.size, scene.background,
                               sp.state).result()[0]
    second = r.gl.submit_passes(ref.program, ref.plan, r.mesh(scene), list(sp.passes[:2]), scene.size,
                                scene.background, sp.state).result()[1]
    assert (first.covered == second.covered).all()
    assert not (first.planes == second.planes).all(), \
        "this driver draws a pass alike at every place of the framebuffer: the checks above prove nothing here"


def test_a_fitting_candidates_render_is_the_same_whichever_candidates_are_drawn_with_it(session, assignments,
                                                                                         monkeypatch):
    """Each candidate of fitting.py is drawn where the student's full render is, one request each:
    the same bytes alone or among others (a candidate the disk already holds from another
    student's grade was drawn among other candidates)."""
    from shadergrade.diagnosis import fitting
    from shadergrade.grading.session import Session

    monkeypatch.setenv("SHADERGRADE_CACHE", "off")
    a = assignments["phong"]
    scene, variant = a.scenes[0], variants(a.spec)[0]
    cands = list(fitting.candidates("shininess", scene, a.scenes))[:5]
    assert len(cands) == 5
    together = _bytes(Session(session.gl).reference_overridden(a, scene, variant, cands))
    alone = [_bytes(Session(session.gl).reference_overridden(a, scene, variant, [c]))[0] for c in cands]
    assert together == alone and len(set(together)) == 5  # five renders, each its own
    full = _bytes(Session(session.gl).reference_frames(a, scene, variant, (None,)))[0]
    assert full not in together
