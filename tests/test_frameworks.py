"""Real course code graded as handed in: the course's 2013 skeleton and its 2015-2021 framework,
their parameter uniforms and matrices, constants, textures and culling (real renders on llvmpipe).

The fixtures are written from the facts in shared/student-patterns.md ("The course's frameworks"):
the 2013 skeleton hard-codes its matrices in the vertex shader and students named their own
specular uniforms; the later framework sends theta/trans/scale, cPosition/cLookAt/cUp and the
view volume, and its 2021 edition the same pieces as matrices.
"""

from __future__ import annotations

import dataclasses
import json
import re
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from conftest import ASSIGNMENT_FIXTURES, ROOT, SUBMISSIONS
from shadergrade.assignment import load_assignment
from shadergrade.report.words import reason_words
from shadergrade.results import Status

pytestmark = pytest.mark.usefixtures("session")  # every test here renders (fails loudly in CI without GL)

TEXTURED = ASSIGNMENT_FIXTURES / "framework2015-textured"


def _cause(case) -> tuple[str, tuple[str, ...]] | None:
    """The first cause an unlit case's reason gives: (its kind, the names it gives)."""
    if case.why is None or case.why.kind != "unlit":
        return None
    cause = case.why.get("cause")
    return cause.kind, cause.get("names", ())


def _cases(result):
    return [(c.id, round(c.match_fraction, 3), reason_words(c)) for c in result.cases]


def _diagnosed(result) -> set[str]:
    return {d.mistake for c in result.cases for d in c.diagnosis}


def _copy(src: Path, dest: Path, **replace: str) -> Path:
    shutil.copytree(src, dest)
    for old, new in replace.items():
        path = dest / "assignment.yaml"
        text = path.read_text()
        assert old in text, old
        path.write_text(text.replace(old, new))
    return dest


def _course2015(tmp_path: Path, **replace: str) -> Path:
    """An edited copy of course2015-phong, beside the phong scenes it shares."""
    shutil.copytree(ROOT / "cases" / "phong", tmp_path / "cases" / "phong")
    return _copy(ROOT / "cases" / "course2015-phong", tmp_path / "cases" / "course2015-phong", **replace)


# -- the 2013 skeleton ----------------------------------------------------------------------------

def test_the_handed_out_gouraud_diffuse_shader_scores_full_marks_on_the_2013_skeleton(grade):
    result = grade("course2013_gouraud_diffuse_handout", "course2013-gouraud-diffuse")
    assert result.errors == () and result.score == 1.0, _cases(result)
    assert not any(b["role"].endswith("Matrix") for b in result.bindings)  # its matrices are in the shader
    # unclamped N.L and model-view normals: accepted here, as the skeleton hands them out
    assert all(c.status is Status.PASS for c in result.cases)


def test_the_lectures_identity_assignment_is_not_the_skeletons(grade):
    """The skeleton's matrices are not the identity: graded against the lecture's stage it fails."""
    result = grade("course2013_gouraud_diffuse_handout", "gouraud-diffuse")
    assert result.score < 0.2


def test_a_correct_2013_phong_hand_in_with_its_own_specular_names_scores_full_marks(grade):
    result = grade("course2013_phong_correct", "course2013-phong")
    assert result.errors == () and result.score == 1.0, _cases(result)
    bound = {b["role"]: b for b in result.bindings}
    assert bound["specularColor"]["name"] == "specColor"
    assert bound["shininess"]["name"] == "specExp" and bound["shininess"]["type"] == "int"


# fixture -> the known mistake it makes
MISTAKES_2013 = {
    "course2013_phong_reflect_sign_flipped": "reflect-sign-flipped",
    "course2013_phong_light_moved_by_model": "light-moved-by-model-matrix",
    "course2013_phong_specular_without_light_color": "specular-without-light-colour",
    "course2013_phong_lit_per_vertex": "per-vertex-lighting-in-phong",
}


@pytest.mark.parametrize("fixture", sorted(MISTAKES_2013))
def test_2013_hand_ins_with_a_common_mistake_fall_below_and_are_told_which(fixture, grade):
    result = grade(fixture, "course2013-phong")
    assert result.errors == ()
    assert not result.passed and result.score < 0.8, _cases(result)
    assert MISTAKES_2013[fixture] in _diagnosed(result), _cases(result)


def test_a_hard_coded_white_highlight_falls_below_on_the_2013_skeleton(grade):
    result = grade("course2013_phong_hardcoded_white_specular", "course2013-phong")
    assert not result.passed, _cases(result)
    tinted = [c for c in result.cases if c.id.startswith(("05", "06"))]  # the scenes with a tinted specular
    assert all(c.status is not Status.PASS for c in tinted)


def test_culling_is_what_makes_the_2013_skeleton_show_the_near_side(session):
    """Its projection has no perspective divide and no z flip: the depth test alone keeps the far
    side of the sphere, which is what culling the front faces shows."""
    a = load_assignment("course2013-gouraud-diffuse")
    scene = a.scenes[0]
    variant = session.scene_plan(a, scene).variants[0]
    frames = {cull: session.reference_frames(a, dataclasses.replace(scene, cull=cull), variant, (None,))[0].planes
              for cull in ("back", "none", "front")}
    assert not np.array_equal(frames["back"], frames["none"])
    assert np.array_equal(frames["none"], frames["front"])


def test_validate_lists_what_the_2013_set_up_cannot_show_and_catches_the_rest():
    proc = subprocess.run([sys.executable, "-m", "shadergrade", "validate", "course2013-phong", "--json"],
                          capture_output=True, text=True, cwd=ROOT, timeout=300)
    assert proc.returncode == 0, proc.stderr
    report = json.loads(proc.stdout)
    blind = {b["id"]: b["reason"] for b in report["cannot_show"]}
    assert set(blind) == {"light-not-in-eye-space", "normal-not-transformed", "ambient-times-ndotl",
                          "ambient-dropped"}
    assert "view matrix is the identity" in blind["light-not-in-eye-space"]
    assert "has an ambient term" in blind["ambient-dropped"]
    counted = {m["id"] for m in report["mistakes"]}
    assert not counted & set(blind) and all(m["caught"] for m in report["mistakes"])
    table = subprocess.run([sys.executable, "-m", "shadergrade", "validate", "course2013-gouraud-diffuse"],
                           capture_output=True, text=True, cwd=ROOT, timeout=300)
    assert table.returncode == 0, table.stderr
    assert "this set-up cannot show" in table.stdout and "light-not-in-eye-space:" in table.stdout
    assert "light-moved-by-model-matrix" in table.stdout.split("this set-up cannot show")[0]


# -- the 2015-2021 framework ------------------------------------------------------------------------

@pytest.mark.parametrize("fixture", ["course2015_phong_correct", "course2021_phong_matrices"])
def test_later_framework_hand_ins_score_full_marks_unchanged(fixture, grade):
    result = grade(fixture, "course2015-phong")
    assert result.errors == () and result.score == 1.0, _cases(result)


def test_the_frameworks_gouraud_hand_ins_grade_on_its_own_gouraud_assignment(grade):
    """The 2015-2021 framework's full-model Gouraud hand-in (issue 25): right on course2015-gouraud;
    on the lecture's `gouraud` its rotations about several axes go the wrong way round, and on
    course2015-phong it is lighting per vertex in a Phong assignment."""
    result = grade("course2015_gouraud_correct", "course2015-gouraud")
    assert result.errors == () and result.score == 1.0, _cases(result)
    assert all(c.diagnosis == () for c in result.cases)
    lecture = grade("course2015_gouraud_correct", "gouraud")
    several_axes = [c for c in lecture.cases if c.id.startswith(("05", "06", "08"))]
    assert not lecture.passed and all(c.status is not Status.PASS for c in several_axes), _cases(lecture)
    phong = grade("course2015_gouraud_correct", "course2015-phong")
    assert not phong.passed and "per-vertex-lighting-in-phong" in _diagnosed(phong), _cases(phong)


def test_the_2021_editions_matrices_and_names_bind_as_roles(grade):
    result = grade("course2021_phong_matrices", "course2015-phong")
    bound = {b["name"]: b["role"] for b in result.bindings}
    assert {bound[n] for n in ("tMat", "xMat", "yMat", "zMat", "sMat", "vMat", "pMat")} == {
        "translationMatrix", "rotationXMatrix", "rotationYMatrix", "rotationZMatrix", "scaleMatrix", "viewMatrix",
        "projMatrix"}
    assert bound["ls_position"] == "lightPosition" and bound["spec_exp"] == "shininess"


def test_the_rotation_order_is_the_assignments_and_the_reference_follows_it(grade, tmp_path):
    framework = grade("course2015_phong_rotations_reversed", "course2015-phong")
    assert not framework.passed  # Rz * Ry * Rx where the framework composes Rx * Ry * Rz
    multi = [c for c in framework.cases if c.id.startswith(("05", "06", "08", "09", "10"))]  # several axes
    assert all(c.status is not Status.PASS for c in multi), _cases(framework)
    single = [c for c in framework.cases if c.id.startswith(("01", "02", "03", "04", "07"))]
    assert all(c.status is Status.PASS for c in single), _cases(framework)
    # the same scenes with the other order: now that student is right and the framework's is not
    other = _course2015(tmp_path, **{"rotation_order: zyx": "rotation_order: xyz"})
    assert grade(SUBMISSIONS / "course2015_phong_rotations_reversed", other).score == 1.0
    assert not grade(SUBMISSIONS / "course2015_phong_correct", other).passed


def test_a_light_left_in_world_space_is_caught_where_the_camera_moves(grade):
    result = grade("course2015_phong_light_not_moved_by_view", "course2015-phong")
    assert not result.passed and "light-not-in-eye-space" in _diagnosed(result), _cases(result)


def test_camera_uniforms_under_other_names_are_not_invented_roles(grade, tmp_path):
    """The 2015 edition's `eye`, `at`, `up`: `eye` is an alias; `at` and `up` are no names of the
    table (`up` used to be "projMatrix, wrong type"), and are bound by the render as the camera's
    target and up vector (grading/infer.py: a two-letter name is like a role's name it ends)."""
    result = grade("course2015_phong_camera_named_eye_at_up", "course2015-phong")
    assert not any(e.kind == "contract" for e in result.errors)
    bound = {b["name"]: b for b in result.bindings}
    assert bound["eye"]["role"] == "cameraPosition" and not bound["eye"]["inferred"]
    assert (bound["at"]["role"], bound["up"]["role"]) == ("cLookAt", "cUp")
    assert bound["at"]["inferred"] and bound["up"]["inferred"]
    assert result.score == 1.0 and _diagnosed(result) == set(), _cases(result)
    # an assignment can say what these names mean
    mine = _course2015(tmp_path, **{"rotation_order: zyx": "rotation_order: zyx\naliases: {cLookAt: [at], cUp: [up]}"})
    assert grade(SUBMISSIONS / "course2015_phong_camera_named_eye_at_up", mine).score == 1.0


def test_a_framework_shader_on_scenes_that_give_their_matrices_is_told_why_it_cannot_be_graded(grade):
    """Written for the 2015 framework (matrices built from `theta`, `cLookAt`, ...), graded on the
    2013 one, which sends whole matrices: told once, in plain words, which assignment it fits; each
    scene says only that it was not graded, not the scene file's keys."""
    result = grade("course2015_phong_correct", "course2013-phong")  # matrices: and no transform/camera keys
    assert all(c.status is Status.ERROR and c.error_kind == "contract" for c in result.cases)
    [told] = [e for e in result.errors if "builds its matrices from" in e.message]
    assert told.kind == "contract" and told.file == "vshader.glsl" and "`cLookAt`" in told.message
    assert "written for another framework, such as that of `course2015-phong`" in told.message
    assert "matrices:" not in told.message and "transform:" not in told.message
    for case in result.cases:
        assert case.why is not None and case.why.kind == "other-framework" and "cLookAt" in case.why.get("names")
        assert "`transform:`" not in reason_words(case)


# -- constants, textures and mode flags -------------------------------------------------------------

def test_a_textured_shader_with_mode_flags_scores_full_marks_when_the_assignment_sets_them(grade):
    result = grade("course2015_phong_textured", TEXTURED)
    assert result.errors == () and result.score == 1.0, _cases(result)
    assert not any("texture" in w.message for w in result.warnings)  # every scene gives `tex` one
    assert {b["role"] for b in result.bindings} >= {"vTexCoord"}


def test_a_mode_flag_nothing_sets_is_found_by_the_render_and_told(grade):
    """`uniform int flag;` (0: unlit preview, 1: Phong), set by no assignment: the value that lights
    the render is found (grading/infer.py); `isTex` stays 0, which draws no texture, as it should."""
    result = grade("course2015_phong_textured", "course2015-phong")
    assert result.score == 1.0, _cases(result)
    [told] = [w for w in result.warnings if "inferred from your render" in w.message]
    assert "`flag`" in told.message and "bound to 1" in told.message and told.line == 17
    assert any("`isTex` is not one the harness sets" in w.message for w in result.warnings)
    assert any("`tex` gets a 1x1 white texture: textures are not graded" in w.message for w in result.warnings)


def test_mode_flags_no_render_explains_are_named_instead_of_a_made_up_mistake(grade, tmp_path):
    """A mode the probes' small values (0 to 3) do not reach (`flag == 5`) stays 0, and is named."""
    folder = shutil.copytree(SUBMISSIONS / "course2015_phong_textured", tmp_path / "s")
    frag = folder / "fshader.glsl"
    text = frag.read_text()
    assert "if (flag == 0) {" in text
    frag.write_text(text.replace("if (flag == 0) {", "if (flag != 5) {"))
    result = grade(folder, "course2015-phong")
    assert result.score < 0.2 and _diagnosed(result) == set()
    for case in result.cases:
        assert case.why is not None and case.why.get("what").kind == "flat-colour", case.why
        assert _cause(case) == ("unset-flags", ("isTex", "flag")), case.why


def test_a_sampler_nothing_binds_gets_white_so_the_lighting_still_grades(grade, tmp_path):
    folder = _copy(TEXTURED, tmp_path / "untextured", **{"textures: {tex: [1, 1, 1]}\n": ""})
    result = grade(SUBMISSIONS / "course2015_phong_textured", folder)
    assert result.score == 1.0, _cases(result)
    [w] = [w for w in result.warnings if "`tex`" in w.message]
    assert (w.file, w.line) == ("fshader.glsl", 15) and "textures are not graded" in w.message


def test_an_image_texture_reaches_the_sampler_through_the_meshs_uvs(tmp_path):
    from PIL import Image

    from shadergrade.grading.worker import grade_isolated
    from shadergrade.submission import load_submission

    folder = _copy(TEXTURED, tmp_path / "image")
    pixels = np.zeros((1, 4, 3), np.uint8)
    pixels[0, :2], pixels[0, 2:] = (255, 0, 0), (0, 0, 255)  # u < 0.5 red, u > 0.5 blue (unblended inside)
    Image.fromarray(pixels).save(folder / "scenes" / "red-blue.png")
    (folder / "scenes" / "04-plane.yaml").write_text(
        "mesh: {shape: plane, size: 2}\ncamera: {eye: [0, 0, 3], target: [0, 0, 0]}\n"
        "light: {position: [0, 0, 3, 1]}\nmaterial: {ambient: [1, 1, 1, 1], diffuse: [1, 1, 1, 1], ks: 0}\n"
        "textures: {tex: red-blue.png}\n")
    a = load_assignment(folder)
    sub = load_submission(SUBMISSIONS / "course2015_phong_textured", a.spec.files)
    result, images = grade_isolated(a, sub, images=True)  # through the render server, as `grade` runs it
    student = images["04-plane"]["student"].astype(int)
    h, w, _ = student.shape
    left, right = student[h // 2, w // 2 - 40], student[h // 2, w // 2 + 40]
    assert left[0] > 100 and left[2] < 20 and right[2] > 100 and right[0] < 20, (left, right)
    assert next(c for c in result.cases if c.id == "04-plane").status is not Status.PASS  # the reference is white
    assert all(c.status is Status.PASS for c in result.cases if c.id != "04-plane")


# -- black renders are explained, not diagnosed ------------------------------------------------------

@pytest.mark.parametrize("assignment", ["course2013-phong", "phong"])
def test_an_unknown_light_colour_name_is_bound_by_the_render_and_told(assignment, grade, tmp_path):
    if assignment == "phong":  # the lecture's names, the light colour under a name of its own
        folder = shutil.copytree(SUBMISSIONS / "correct_gl120", tmp_path / "s")
        frag = folder / "phong.frag"
        frag.write_text(frag.read_text().replace("lightColor", "lampColour"))
    else:
        folder = SUBMISSIONS / "course2013_phong_unknown_light_colour_name"
    result = grade(folder, assignment)
    assert result.score == 1.0 and _diagnosed(result) == set(), _cases(result)
    [told] = [w.message for w in result.warnings if "inferred from your render" in w.message]
    assert "`lampColour`" in told and "lightColor" in told


@pytest.mark.parametrize("assignment", ["course2013-phong", "phong"])
def test_a_light_colour_name_no_role_fits_is_named_and_no_mistake_is_made_up(assignment, grade, tmp_path):
    """Declared as a mat2, the light colour fits no role: it stays 0, and each case names it."""
    if assignment == "phong":
        folder = shutil.copytree(SUBMISSIONS / "correct_gl120", tmp_path / "s")
        frag = folder / "phong.frag"
        frag.write_text(frag.read_text().replace("lightColor", "lampColour"))
    else:
        folder = shutil.copytree(SUBMISSIONS / "course2013_phong_unknown_light_colour_name", tmp_path / "s")
        frag = folder / "fshader.glsl"
    text = frag.read_text()
    assert "uniform vec4 lampColour;" in text
    text = text.replace("uniform vec4 lampColour;", "uniform mat2 lampColourMatrix;")
    frag.write_text(re.sub(r"\blampColour\b", "vec4(lampColourMatrix[0], lampColourMatrix[1])", text))
    result = grade(folder, assignment)
    assert not result.passed and _diagnosed(result) == set(), _cases(result)
    for case in result.cases:
        assert _cause(case) == ("unset-values", ("lampColourMatrix",)), case.why
        assert case.why is not None and case.why.get("what").kind in ("all-black", "flat-colour")
        assert not case.diagnosis


# -- varyings across the two files -------------------------------------------------------------------

def _broken(tmp_path: Path, name: str, vert=None, frag=None) -> Path:
    folder = shutil.copytree(SUBMISSIONS / name, tmp_path / "s")
    for file, edit in (("phong.vert", vert), ("phong.frag", frag)):
        if edit:
            path = folder / file
            old, new = edit
            assert old in path.read_text()
            path.write_text(path.read_text().replace(old, new))
    return folder


def _line(folder: Path, file: str, text: str) -> int:
    return next(i for i, line in enumerate((folder / file).read_text().splitlines(), 1) if text in line)


# A varying's link error is told once, in the file to change (issue 27: it was told in both files,
# twice): the vertex shader's declaration, where it has one; its message names the other file's line.

def test_a_varying_of_different_types_is_reported_once_naming_both_declarations(grade, tmp_path):
    folder = _broken(tmp_path, "correct_gl120", vert=("varying vec3 vNorm;", "varying vec4 vNorm;"))
    vert = folder / "phong.vert"
    vert.write_text(vert.read_text().replace("vNorm = normalize(normalMatrix * vNormal);",
                                             "vNorm = vec4(normalize(normalMatrix * vNormal), 0.0);"))
    result = grade(folder)
    [error] = result.errors
    assert (error.file, error.line) == ("phong.vert", _line(folder, "phong.vert", "varying vec4 vNorm"))
    assert "`vNorm` has different types" in error.message and error.kind == "link"
    assert f"phong.frag line {_line(folder, 'phong.frag', 'varying vec3 vNorm')}" in error.message
    assert result.cases[0].why is not None and result.cases[0].why.kind == "link"
    assert {c.error_kind for c in result.cases} == {"link"}


def test_a_varying_the_vertex_shader_never_writes_is_reported_once_where_it_is_declared(grade, tmp_path):
    folder = _broken(tmp_path, "correct_gl120", vert=("    vPos = ", "    // vPos = "))
    result = grade(folder)
    declared = _line(folder, "phong.vert", "varying vec3 vPos")
    assert [(e.file, e.line) for e in result.errors] == [("phong.vert", declared)]
    assert "never assigns it" in result.errors[0].message


def test_a_missing_output_the_linker_lets_through_is_still_told_once(grade, tmp_path):
    # GLSL 1.50: Mesa links a fragment input no vertex output feeds (it reads undefined values)
    folder = _broken(tmp_path, "correct_gl150_out_vec4", vert=("out vec3 lPos;", "out vec3 lightPos;"),
                     frag=None)
    vert = folder / "phong.vert"
    vert.write_text(vert.read_text().replace("lPos =", "lightPos ="))
    result = grade(folder)
    [warned] = [w for w in result.warnings if w.kind == "link"]
    assert (warned.file, warned.line) == ("phong.vert", None)
    assert "does not declare it: add `out vec3 lPos;` to phong.vert" in warned.message
    assert not result.passed


def test_a_flat_render_with_nothing_unset_is_still_diagnosed(session):
    """A light used as a direction lights a plane evenly: flat, and the known mistake explains it."""
    from shadergrade.diagnosis.catalogue import catalogue
    from shadergrade.grading.worker import grade_inline
    from shadergrade.reference import Model, variants
    from shadergrade.submission import Submission

    a = load_assignment("gouraud-diffuse")
    m = next(m for m in catalogue() if m.id == "light-position-as-direction")
    vs, fs = m.sources(Model.of(a.spec), variants(a.spec)[0])
    result, _ = grade_inline(a, Submission("mistake", vs, fs), session=session)
    plane = next(c for c in result.cases if c.id.startswith("06-plane"))
    assert [d.mistake for d in plane.diagnosis] == ["light-position-as-direction"], reason_words(plane)


@pytest.mark.parametrize("fixture", ["course2015_phong_rotations_reversed", "course2015_phong_light_not_moved_by_view"])
def test_mistakes_fall_below_on_a_custom_assignment_using_the_new_keys(fixture, grade):
    result = grade(fixture, TEXTURED)
    assert not result.passed and result.score < 0.5, _cases(result)
