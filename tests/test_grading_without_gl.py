"""The grading logic on the fake GL backend (harness/fakegl.py): binding, plans, scoring,
diagnosis and restarts after faults, with no EGL at all (these tests carry no `gl` marker).

FakeGL rasterises in numpy and evaluates the reference's model with its defines, so the frames
are real renders; a student's program is a Python shader named in its vertex shader.
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from shadergrade.assignment import Assignment, load_assignment
from shadergrade.cache import validated
from shadergrade.frame import DrawState
from shadergrade.gl.fake import FakeGL, fake_shader_source, lighting_shader, rasterise
from shadergrade.gl.seam import GLBackend
from shadergrade.grading.infer import PROBE_SIZE
from shadergrade.grading.session import Session
from shadergrade.grading.worker import grade_inline
from shadergrade.reference import Model, reference_sources, variants
from shadergrade.report.json_report import to_dict
from shadergrade.report.words import reason_words
from shadergrade.results import Status
from shadergrade.scene import CameraSpec, LightSpec, MaterialSpec, MeshSpec, SceneSpec, TransformSpec
from shadergrade.submission import Submission

ROLES = {"modelMatrix": "mat4", "viewMatrix": "mat4", "projMatrix": "mat4", "normalMatrix": "mat3",
         "lightPosition": "vec4", "lightColor": "vec4", "ambientLight": "vec4", "ambientColor": "vec4",
         "diffuseColor": "vec4", "specularColor": "vec4", "shininess": "float", "ka": "float", "kd": "float",
         "ks": "float", "attenuation": "vec3"}
CORRECT = lighting_shader("phong", {"CLAMP_DIFFUSE": 1})


def small_phong(**assignment_changes: object) -> Assignment:
    """The shipped phong assignment on three small, coarse scenes (the fake rasteriser is slow)."""
    a = load_assignment("phong")
    scenes = (
        SceneSpec(id="sphere", size=(48, 48), mesh=MeshSpec(shape="sphere", segments=16, rings=8),
                  light=LightSpec(position=(2, 2, 3, 1), color=(1, 0.9, 0.7, 1))),
        SceneSpec(id="ellipsoid", size=(48, 48), mesh=MeshSpec(shape="sphere", segments=16, rings=8),
                  transform=TransformSpec(rotate_deg=(0, 0, 30), scale=(1.4, 0.6, 0.9)),
                  camera=CameraSpec(eye=(0.3, 0.4, 3.2)), light=LightSpec(position=(-1.5, 2, 2.5, 1))),
        SceneSpec(id="cube", size=(48, 48), mesh=MeshSpec(shape="cube", size=1.2),
                  transform=TransformSpec(rotate_deg=(15, 25, 0)),
                  material=MaterialSpec(specular=(0.6, 0.8, 1.0, 1), shininess=6)),
    )
    return dataclasses.replace(a, scenes=scenes, spec=dataclasses.replace(a.spec, **assignment_changes))


def reference_submission(a: Assignment) -> Submission:
    vs, fs = reference_sources(Model.of(a.spec), variants(a.spec)[0])
    return Submission("reference", vs, fs)


def student(name: str, uniforms: dict[str, str]) -> Submission:
    vs, fs = fake_shader_source(name, uniforms)
    return Submission(name, vs, fs)


@pytest.fixture()
def fake(monkeypatch) -> FakeGL:
    monkeypatch.setenv("SHADERGRADE_CACHE", "off")  # a fake frame must never reach the real cache
    return FakeGL(shaders={
        "correct": CORRECT,
        "no-specular": lighting_shader("phong", {"CLAMP_DIFFUSE": 1, "MISTAKE_NO_SPECULAR": 1}),
        "flag": dataclasses.replace(CORRECT, fragment=lambda values, v: (
            CORRECT.fragment(values, v) if float(values["mode"][0]) == 1 else CORRECT.fragment(values, v) * 0 + 0.5)),
    })


def test_fakegl_is_a_gl_backend():
    assert isinstance(FakeGL(), GLBackend)


def drawn(*triangles: tuple[tuple[float, float, float, float], ...], size=(8, 8), state: DrawState = DrawState()):  # noqa: B008 (frozen)
    """Which triangle (its index, carried as a varying) each pixel of a draw shows; -1 where none."""
    clip = np.array([v for t in triangles for v in t], np.float64)
    ids = np.repeat(np.arange(len(triangles), dtype=np.float64), 3)[:, None]
    covered, (ys, xs), at = rasterise(clip, {"id": ids}, size, state)
    shown = np.full(size[::-1], -1.0)
    shown[ys, xs] = at["id"][:, 0]
    assert np.array_equal(shown >= 0, covered)
    return shown


def test_the_fake_rasteriser_keeps_gl_s_depth_test_culling_and_drawing_order():
    """What GL leaves with a `<` depth test, culling and one draw in order, pixel by pixel."""
    whole = ((-1, -1, 0, 1), (3, -1, 0, 1), (-1, 3, 0, 1))  # counter-clockwise, covers the frame
    half = ((-1, -1, 0, 1), (1, -1, 0, 1), (-1, 1, 0, 1))  # the lower left half, counter-clockwise
    nearer = tuple((x, y, -0.5, w) for x, y, _, w in half)
    assert (drawn(whole) == 0).all()
    # the nearer fragment wins whichever is drawn first; on a tie, the one drawn first
    for first, second, lower_left in ((whole, nearer, 1), (nearer, whole, 0), (whole, half, 0), (half, whole, 0)):
        shown = drawn(first, second)
        assert shown[7, 0] == lower_left and shown[0, 7] == (0 if first is whole else 1), (first, second)
    clockwise = tuple(reversed(whole))
    assert (drawn(clockwise, state=DrawState(cull="back")) == -1).all()
    assert (drawn(clockwise, state=DrawState(cull="front")) == 0).all()
    assert (drawn(whole, state=DrawState(cull="back", front_face="cw")) == -1).all()
    behind = ((-1, -1, 0, 1), (1, -1, 0, 1), (1, -1, 0, -1))  # its last vertex projects to (-1, 1): half's
    assert (drawn(behind) == -1).all()  # a vertex behind the eye: dropped, not drawn where it projects
    assert (drawn(((-1, -1, 2, 1), (3, -1, 2, 1), (-1, 3, 2, 1))) == -1).all()  # beyond the far plane
    assert (drawn(((-1, -1, 0, 1), (1, 1, 0, 1), (3, 3, 0, 1))) == -1).all()  # no area


def test_the_reference_graded_against_itself_scores_full_marks(fake):
    a = small_phong()
    result, _ = grade_inline(a, reference_submission(a), session=Session(fake))
    assert result.score == 1.0 and all(c.status is Status.PASS for c in result.cases)
    assert all({t.term for t in c.terms} == {"ambient", "diffuse", "specular"} for c in result.cases)


def test_a_student_is_bound_by_alias_and_adapted_type_and_graded_by_role(fake):
    names = {**ROLES, "lightPos": "vec3", "specColor": "vec3", "specExp": "int"}
    for role in ("lightPosition", "specularColor", "shininess"):
        del names[role]
    a = small_phong()
    result, _ = grade_inline(a, student("correct", names), session=Session(fake))
    bound = {b["name"]: (b["role"], b["alias"], b["adapted"]) for b in result.bindings}
    assert bound["lightPos"] == ("lightPosition", True, True) and bound["specExp"] == ("shininess", True, True)
    assert result.score == 1.0, [(c.id, c.match_fraction, reason_words(c)) for c in result.cases]


def test_a_missing_highlight_loses_the_specular_terms_credit_and_is_diagnosed(fake):
    a = small_phong()
    result, _ = grade_inline(a, student("no-specular", ROLES), session=Session(fake))
    lit = [c for c in result.cases if any(t.term == "specular" and t.exercised for t in c.terms)]
    assert lit and not result.passed
    for case in lit:
        spec = next(t for t in case.terms if t.term == "specular")
        assert spec.status is Status.FAIL and not spec.present
        assert case.why is not None and case.why.kind == "terms-wrong", case.why
        assert case.why.get("terms") == ("specular",) and case.why.get("missing")
    assert "specular-dropped" in {d.mistake for c in result.cases for d in c.diagnosis}


def test_a_light_colour_nothing_sets_is_bound_by_the_render_or_named(fake):
    """`lampColour` is like lightColour: the probe renders bind it (grading/infer.py). As a mat2 it
    fits no role, stays 0, and is named as the cause; no mistake is made up."""
    names = {**ROLES, "lampColour": "vec4"}
    del names["lightColor"]
    result, _ = grade_inline(small_phong(), student("correct", names), session=Session(fake))
    assert result.score == 1.0 and any("inferred from your render" in w.message for w in result.warnings)
    names["lampColour"] = "mat2"
    result, _ = grade_inline(small_phong(), student("correct", names), session=Session(fake))
    assert not result.passed and not any(c.diagnosis for c in result.cases)
    causes = [c.why.get("cause") if c.why else None for c in result.cases]
    assert all(c is not None and c.kind == "unset-values" and "lampColour" in c.get("names") for c in causes), causes


def test_the_probe_search_draws_each_combination_once(fake, monkeypatch):
    """`lampSpecular` is most like the specular light and starts there; the search moves it to the
    light's colour, so it goes round again: a combination it scored before is not drawn again (the
    render server's time), and the answer is the one it was."""
    own = {"lampSpecular": "vec4", "ambientLevel": "float"}
    names = {**ROLES, **own}
    del names["lightColor"], names["ka"]
    drawn: list[tuple[int, tuple[tuple[str, str], ...]]] = []  # each probe render: its scene's values, the bindings
    submit = fake.submit_passes

    def counted(program, plan, mesh, passes, size, *args, **kwargs):
        if size == PROBE_SIZE and kwargs.get("whose", "student") == "student":
            scene = hash(tuple(sorted((k, np.asarray(v).tobytes()) for k, v in passes[0].items())))
            drawn.append((scene, tuple(sorted((b.name, b.role) for b in plan.uniforms if b.name in own))))
        return submit(program, plan, mesh, passes, size, *args, **kwargs)

    monkeypatch.setattr(fake, "submit_passes", counted)
    result, _ = grade_inline(small_phong(), student("correct", names), session=Session(fake))
    assert result.score == 1.0, [(c.id, c.match_fraction) for c in result.cases]
    bound = {b.name: b.role for b in result.bindings if b.inferred}
    assert bound == {"lampSpecular": "lightColor", "ambientLevel": "ka"}
    # the search draws the first probe scene only; then each combination is checked on every scene
    first = next(i for i, (scene, _) in enumerate(drawn) if scene != drawn[0][0]) - 1
    search = [c for _, c in drawn[:first]]
    assert len(search) >= 10 and len(set(search)) == len(search), search


def test_a_mode_flag_is_set_by_the_assignments_constants(fake):
    names = {**ROLES, "mode": "int"}
    unset, _ = grade_inline(small_phong(), student("flag", names), session=Session(fake))
    # found by the probe renders (the value that lights it), and said so
    assert unset.score == 1.0 and any("`mode`" in w.message and "bound to" in w.message for w in unset.warnings)
    a = small_phong()
    a = dataclasses.replace(a, scenes=tuple(dataclasses.replace(s, uniforms={"mode": 1}) for s in a.scenes))
    assert a.constants == {"mode": 1}
    set_, _ = grade_inline(a, student("flag", names), session=Session(fake))
    assert set_.score == 1.0


@pytest.mark.parametrize("kind", ["crash", "timeout"])
def test_a_fault_on_the_inference_probes_grades_the_program_linked_again_as_it_is(fake, kind):
    """A shader that hangs or crashes on a probe render (grading/infer.py) is linked again on the
    replaced context and graded without the inference: every case graded, the name still unset."""
    names = {**ROLES, "lampColour": "vec4"}
    del names["lightColor"]
    fake.fail_on = (1, kind)  # the first student render: the first probe
    result, _ = grade_inline(small_phong(), student("correct", names), session=Session(fake))
    assert all(c.status is not Status.ERROR for c in result.cases), [c.why for c in result.cases]
    assert not any("inferred from your render" in w.message for w in result.warnings)
    assert any("`lampColour` is not one the harness sets" in w.message for w in result.warnings)
    assert fake.generation == 2  # the context was replaced once, and the grade went on on the new one


@pytest.mark.parametrize("kind, words", [("crash", "while running your shader"), ("timeout", "loop")])
def test_a_fault_keeps_the_cases_before_it_and_the_next_grade_starts_afresh(fake, kind, words):
    a = small_phong()
    session = Session(fake)
    fake.fail_on = (2, kind)  # the second scene's render fails
    result, _ = grade_inline(a, student("correct", ROLES), session=session)
    first, second, third = result.cases
    assert first.status is Status.PASS
    assert second.status is Status.ERROR and second.error_kind == kind and words in reason_words(second)
    assert third.status is Status.ERROR and third.why is not None and third.why.kind == "not-graded"
    again, _ = grade_inline(a, student("correct", ROLES), session=session)  # on the replaced context
    assert again.score == 1.0
    before = fake.compiles.count("reference/phong.vert")
    session.reference(a, session.scene_plan(a, a.scenes[0]).variants[0])
    assert fake.compiles.count("reference/phong.vert") == before + 1  # built again: the old one died with it


def test_a_rigid_scene_renders_one_normal_matrix_variant_and_term_checks_four_passes(fake):
    a = small_phong()
    session = Session(fake)
    sphere, ellipsoid, _ = a.scenes
    assert len(session.scene_plan(a, sphere).variants) == 4  # clamp x gate; normals cannot differ here
    assert len(session.scene_plan(a, ellipsoid).variants) == 16  # x normal matrix x normalised per vertex
    assert len(session.scene_plan(a, sphere).passes) == 4  # the full render and one a term
    off = small_phong(term_checks=False)
    assert len(Session(fake).scene_plan(off, off.scenes[0]).passes) == 1


def test_the_fake_renders_what_llvmpipe_renders(session, fake):
    """The fake is only worth testing with if its frames are GL's: the reference on both backends."""
    from shadergrade.grading.compare import compare

    a = small_phong()
    fake_renderer = Session(fake)
    for scene in a.scenes:
        variant = session.scene_plan(a, scene).variants[0]
        real = session.reference_frames(a, scene, variant, (None,))[0]
        faked = fake_renderer.reference_frames(a, scene, variant, (None,))[0]
        c = compare(faked, real, tolerance=4)
        assert c.match_fraction > 0.97 and c.coverage_errors < 0.03 * c.pixels, (scene.id, c)


def test_a_reference_program_whose_renders_come_from_disk_is_not_compiled(tmp_path, monkeypatch):
    """Fitting asks how the reference's names bind (an input the student leaves out); the disk cache
    keeps what the driver made of the reference's sources beside its frames, so a second grade (a
    fresh process: a new backend and session) compiles no reference at all, and grades the same.
    A file that fails its signature is not read: the program is compiled again."""
    monkeypatch.setenv("SHADERGRADE_CACHE", str(tmp_path))  # this test's own: fake frames reach no other
    # this shadergrade's code, part of the key, held fixed: in a source tree it is the modules' times,
    # and a wheel another test builds meanwhile writes harness/_version.py anew
    monkeypatch.setattr(validated, "_code", lambda code: ["this shadergrade"])
    names = dict(ROLES)
    del names["shininess"]  # left out: the fitting candidates need the reference's roles
    a = small_phong()

    def grade_fresh() -> tuple[FakeGL, dict[str, object]]:
        gl = FakeGL(shaders={"correct": CORRECT})
        result, _ = grade_inline(a, student("correct", names), session=Session(gl))
        data = to_dict(result)
        data.pop("elapsed_s")
        return gl, {**data, "cases": [{**c, "elapsed_s": 0} for c in data["cases"]]}

    first, graded = grade_fresh()
    assert first.compiles.count("reference/phong.vert") >= 1 and (tmp_path / "programs").is_dir()
    again, regraded = grade_fresh()
    assert again.compiles.count("reference/phong.vert") == 0 and regraded == graded
    for f in (tmp_path / "programs").iterdir():
        f.write_bytes(f.read_bytes()[:-1] + bytes([f.read_bytes()[-1] ^ 1]))  # its signature no longer holds
    damaged, _ = grade_fresh()
    assert damaged.compiles.count("reference/phong.vert") == 1
