"""`shadergrade init` (issue 26, points 1, 2 and 6): an assignment folder from the instructor's
own solution, for the framework styles courses use, that grades as a hand-written one would."""

from __future__ import annotations

import os
import re
import subprocess
import sys
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from conftest import ASSIGNMENTS, SUBMISSIONS, write_reference
from shadergrade.assignment import Assignment, load_assignment
from shadergrade.authoring import constants, write
from shadergrade.authoring.init import InitResult, run_init
from shadergrade.dataio import to_data
from shadergrade.grading.worker import grade_inline
from shadergrade.reference import Model, Variant, reference_sources, variants
from shadergrade.submission import Submission, load_submission

# -- the values a solution hard-codes (no GL) --------------------------------------------------------


@pytest.mark.parametrize(("source", "field", "value"), [
    ("const float shininess = 20.0;", "material.shininess", 20.0),
    ("float n = 64.;", "material.shininess", 64.0),  # the lecture's letter
    ("#define SHININESS 8.0", "material.shininess", 8.0),
    ("spec = pow(max(dot(R, V), 0.0), 16.0);", "material.shininess", 16.0),
    ("vec3 ks = vec3(0.5);", "material.ks", 0.5),
    ("float specularStrength = 0.5;", "material.ks", 0.5),  # LearnOpenGL's Basic lighting
    ("const float kAmb = 0.1;", "material.ka", 0.1),
    ("const vec4 specularColor = vec4(0.8, 0.8, 0.8, 1.0);", "material.specular", (0.8, 0.8, 0.8, 1.0)),
    ("vec3 objectColor = vec3(1.0, 0.5, 0.31);", "material.diffuse", (1.0, 0.5, 0.31, 1.0)),
    ("uniform vec4 lightPos; const vec3 lightColour = vec3(1.0);", "light.color", (1.0, 1.0, 1.0, 1.0)),
])
def test_a_value_the_solution_hard_codes_is_the_first_candidate(source, field, value):
    found = constants.candidates(field, {"phong.frag": f"{source}\nvoid main() {{ }}\n"})
    assert found[0].value == value and found[0].how.endswith("in phong.frag"), found


def test_a_switch_or_a_commented_value_is_no_candidate_and_a_missing_one_defaults():
    source = "#define GATE_SPECULAR 0\n// const float shininess = 5.0;\nfloat ignored = 3.0;\n"
    assert [c.value for c in constants.candidates("material.specular", {"f": source})] == [(1.0, 1.0, 1.0, 1.0)]
    assert constants.candidates("material.shininess", {"f": source}) == []  # no guess at an exponent
    [k] = constants.candidates("material.ks", {"f": source})
    assert k.value == 1.0 and not k.named  # a shader without ks computes with 1


def test_yaml_values_are_written_on_one_line_and_scene_names_keep_their_order():
    assert write.flow([1.0, 0.5]) == "[1.0, 0.5]" and write.flow("a: b") == "'a: b'" and write.flow(None) == "null"
    assert write._scene_names([Path("a/01-x.yaml"), Path("b/09-y.yaml")]) == ["01-x.yaml", "09-y.yaml"]
    # two folders' scenes of one name, or an order the sorted glob would change: numbered
    assert write._scene_names([Path("a/x.yaml"), Path("b/x.yaml")]) == ["01-x.yaml", "02-x.yaml"]
    assert write._scene_names([Path("a/z.yaml"), Path("b/a.yaml")]) == ["01-z.yaml", "02-a.yaml"]


# -- the round trip (point 2) ------------------------------------------------------------------------

def relevant(a: Assignment, *, names: bool = True) -> dict[str, object]:
    """What grading reads of an assignment: everything but its id, title and folder (and the
    names' aliases and constants, where a solution's own names were found)."""
    spec = to_data(a.spec)
    for key in ("id", "title", "scenes", "mistakes", *(() if names else ("aliases", "uniforms"))):
        spec.pop(key)
    scenes = []
    for s in a.scenes:
        d = to_data(s)
        d.pop("base_dir")
        if not names:
            d.pop("uniforms")
        scenes.append(d)
    return {"spec": spec, "scenes": scenes, "counted": [m.id for m in a.mistakes],
            "blind": [(b.mistake.id, b.reason) for b in a.blind_spots]}


def _same_grades(session, shipped: Assignment, made: Assignment, subs: list[Submission]) -> None:
    """Same pass/fail, points within 0.5 a scene: what the issue asks of a round trip (graded
    without the catalogue, as validate does: the points are what is compared)."""
    shipped, made = replace(shipped, mistakes=()), replace(made, mistakes=())
    for sub in subs:
        a, _ = grade_inline(shipped, sub, session=session)
        b, _ = grade_inline(made, sub, session=session)
        assert a.passed == b.passed, (sub.folder, a.score, b.score)
        for x, y in zip(a.cases, b.cases, strict=True):
            assert x.id == y.id and abs(x.points - y.points) <= 0.5, (sub.folder, x.id, x.points, y.points)


def _mistakes(a: Assignment, n: int) -> list[Submission]:
    """The first known mistakes the set-up counts, as hand-ins."""
    v = variants(a.spec)[0]
    out = []
    for m in a.mistakes[:n]:
        vs, fs = m.sources(Model.of(a.spec), v)
        out.append(Submission(folder=f"mistake:{m.id}", vertex=vs, fragment=fs))
    return out


def _round_trip(session, solution: Path, name: str, out: Path) -> InitResult:
    """init on a correct solution of the shipped assignment `name`: the same assignment, or, where
    another set-up explains the solution as well, that one named in a QUESTION and --like giving it."""
    shipped = load_assignment(name)
    made = run_init(solution, out / "made", session=session)
    assert made.ok, [(c.id, c.points) for c in made.solution.cases]
    if made.base != name:
        ambiguous = [q for q in made.questions if "renders right on the set-up of" in q]
        assert ambiguous and name in ambiguous[0], (made.base, made.questions)
        made = run_init(solution, out / "like", like=name, session=session)
        assert made.ok
    names = not made.findings or all(f.key.startswith(("aliases.", "uniforms.")) for f in made.findings)
    assert relevant(made.assignment, names=False) == relevant(shipped, names=False), made.findings
    if not names:
        assert relevant(made.assignment) == relevant(shipped), made.findings
    return made


@pytest.mark.parametrize("name", ASSIGNMENTS)
def test_init_on_the_reference_solution_gives_back_the_shipped_assignment(name, session, tmp_path):
    shipped = load_assignment(name)
    solution = write_reference(tmp_path / "solution", shipped)
    made = _round_trip(session, solution, name, tmp_path)
    # what grading reads is the same (above), so every grade is: shown on a known mistake
    _same_grades(session, shipped, made.assignment, _mistakes(shipped, 1))


# the correct hand-ins in each framework's own style, and the shipped assignment they belong to
CORRECT = {
    "correct_gl120": "phong", "correct_gles100": "phong", "correct_gl150_out_vec4": "phong", "correct_gl330": "phong",
    "correct_gles300": "phong", "correct_double_sign_flip": "phong",
    "correct_gl110_aliases": "phong",  # the early editions' names: course2013-phong's set-up explains it too
    "lecture_gouraud_diffuse": "gouraud-diffuse",  # hard-coded (identity) matrices
    "course2013_phong_correct": "course2013-phong", "course2013_gouraud_diffuse_handout": "course2013-gouraud-diffuse",
    "course2015_phong_correct": "course2015-phong",  # matrices built from parameter uniforms
    "course2021_phong_matrices": "course2015-phong",  # the same framework's matrix uniforms
    "course2015_phong_students_own_names": "course2015-phong",  # Position, Color, reflectionCoefficient
    "course2015_phong_camera_named_eye_at_up": "course2015-phong",
    "course2015_gouraud_correct": "course2015-gouraud",
    "angel_phong_webgl1": "angel-phong", "angel_gouraud_desktop": "angel-gouraud",  # textbook names
    "angel_phong_es300": "angel-phong", "angel_gouraud_webgl1": "angel-gouraud",
    "angel_phong_reflect_correct": "angel-phong-reflect",
    "learnopengl_materials": "learnopengl-phong", "learnopengl_multiple_lights": "learnopengl-multiple-lights",
    "learnopengl_basic_lighting": "learnopengl-basic",  # objectColor, strengths in the shader
    "learnopengl_basic_view_space": "learnopengl-basic", "learnopengl_basic_gouraud": "learnopengl-basic",
    "learnopengl_point_light_attenuated": "learnopengl-phong",
}


@pytest.mark.parametrize("fixture", CORRECT)
def test_init_on_a_correct_hand_in_gives_back_its_assignment(fixture, session, tmp_path, grade):
    name = CORRECT[fixture]
    made = _round_trip(session, SUBMISSIONS / fixture, name, tmp_path)
    on_shipped = grade(fixture, name)  # graded once a test session
    assert on_shipped.passed == made.solution.passed
    assert [(c.id, c.points) for c in on_shipped.cases] == [(c.id, c.points) for c in made.solution.cases]
    if made.assignment.spec.aliases != shipped_aliases(name):  # names of its own: the framework's hand-ins
        family = sorted(p.name for p in SUBMISSIONS.iterdir() if p.name.startswith(FAMILY.get(name, (fixture,))))
        assert fixture in family and (name not in FAMILY or len(family) >= 5)
        for other in family:
            a, b = grade(other, name), grade_inline(made.assignment, load_submission(
                SUBMISSIONS / other, made.assignment.spec.files), session=session)[0]
            assert a.passed == b.passed and [(c.id, round(c.points, 1)) for c in a.cases] == \
                [(c.id, round(c.points, 1)) for c in b.cases], other


# the hand-ins of a framework, graded on an assignment that gained names of its own
FAMILY = {"course2015-phong": ("course2015_phong", "course2021")}


def shipped_aliases(name: str) -> dict[str, list[str]]:
    return load_assignment(name).spec.aliases


# -- worked examples: what init finds where no shipped set-up fits (point 6) --------------------------

def _solution(folder: Path, model: Model, variant: Variant, edits: tuple[tuple[str, str], ...] = (),
              files: tuple[str, str] = ("phong.vert", "phong.frag")) -> Path:
    """The reference written as a course's own solution, with some lines changed."""
    vs, fs = reference_sources(model, variant)
    texts = [vs.text, fs.text]
    for old, new in edits:
        assert any(old in t for t in texts), old
        texts = [t.replace(old, new) for t in texts]
    folder.mkdir(parents=True)
    for name, text in zip(files, texts, strict=True):
        (folder / name).write_text(text)
    return folder


LECTURE = Variant(True, False, "inverse_transpose")


def test_constants_in_the_shader_become_the_scenes_values(session, tmp_path):
    """A course whose shaders hard-code the highlight: every scene takes the solution's values,
    held (term checks leave them, validate --mutants keeps them), and the folder says where they
    were read."""
    sol = _solution(tmp_path / "sol", Model("phong"), LECTURE, (
        ("uniform float shininess;", "const float shininess = 20.0;"), ("uniform float ks;", "const float ks = 0.6;"),
        ("uniform vec4 specularColor;", "const vec4 specularColor = vec4(0.8, 0.8, 0.8, 1.0);")))
    made = run_init(sol, tmp_path / "out", session=session)
    assert made.ok, [(c.id, c.points, c.why) for c in made.solution.cases]
    assert {f.key: f.value for f in made.findings} == {
        "material.shininess": 20.0, "material.ks": 0.6, "material.specular": (0.8, 0.8, 0.8, 1.0)}
    a = made.assignment
    assert all((s.material.shininess, s.material.ks) == (20.0, 0.6) for s in a.scenes)
    assert {"material.shininess", "material.ks", "material.specular"} <= set(a.spec.fixed)
    text = (made.folder / "assignment.yaml").read_text()
    assert "`shininess = 20.0` in phong.frag" in text
    scene = next((made.folder / "scenes").glob("01-*.yaml")).read_text()
    assert scene.startswith("# ") and "shininess: 20.0" in scene
    # a hand-in that forgets the highlight still fails on it
    wrong = _solution(tmp_path / "wrong", Model("phong"), LECTURE, (
        ("uniform float ks;", "const float ks = 0.0;"), ("uniform float shininess;", "const float shininess = 20.0;")))
    result, _ = grade_inline(a, load_submission(wrong, a.spec.files), session=session)
    assert not result.passed


@pytest.mark.parametrize("space", ["world", "eye"])
def test_a_light_the_shader_places_itself_is_placed_so_in_every_scene(space, session, tmp_path):
    """`const vec4 lightPosition = vec4(1, 2, 3, 1);` used in world space (moved by the view) or
    as it is, in eye space: no scene's light is there, so no set-up explains the solution until the
    scenes put the light where the shader does."""
    sol = _solution(tmp_path / "sol", Model("phong", light_space=space), LECTURE, (
        ("uniform vec4 lightPosition;", "const vec4 lightPosition = vec4(1.0, 2.0, 3.0, 1.0);"),))
    made = run_init(sol, tmp_path / "out", session=session)
    assert made.ok, [(c.id, c.points) for c in made.solution.cases]
    assert all(s.light.position == (1.0, 2.0, 3.0, 1.0) for s in made.assignment.scenes)
    assert "light.position" in made.assignment.spec.fixed
    # the space as the shader uses it, unless the set-up's view is the identity (world space is eye space)
    views = [s.matrices_rowmajor()[1] for s in made.assignment.scenes]
    assert made.assignment.spec.light_space == space or all(np.allclose(v, np.eye(4)) for v in views)


def test_the_lighting_model_is_fitted_where_no_set_up_has_it(session, tmp_path):
    """Blinn's halfway vector with the lecture's names and world-space light: no shipped set-up
    has that; the lecture's with specular_model blinn fits it."""
    sol = _solution(tmp_path / "sol", Model("phong", specular="blinn"), LECTURE)
    made = run_init(sol, tmp_path / "out", session=session)
    assert made.ok and made.base == "phong"
    assert [(f.key, f.value) for f in made.findings] == [("specular_model", "blinn")]
    assert made.assignment.spec.specular_model == "blinn"
    text = (made.folder / "assignment.yaml").read_text()
    assert "specular_model: blinn" in text and "found (likely): Blinn's halfway vector" in text


def test_a_variant_the_set_up_does_not_accept_is_added(session, tmp_path):
    """Angel's set-up clamps N.L; a course whose solution does not gets that variant, first."""
    sol = _solution(tmp_path / "sol", Model("phong", specular="blinn", light_space="eye"),
                    Variant(False, True, "model_view"), files=("vshader.glsl", "fshader.glsl"))
    made = run_init(sol, tmp_path / "out", session=session)
    assert made.ok and made.base == "angel-phong"
    assert made.assignment.spec.variants.clamp_diffuse == (False, True)


def test_a_mode_flag_is_found_and_written_as_a_constant(session, tmp_path):
    """The 2015 textured framework's `flag` (0: unlit preview, 1: Phong), which no set-up sets."""
    made = run_init(SUBMISSIONS / "course2015_phong_textured", tmp_path / "out", session=session)
    assert made.ok and made.base == "course2015-phong"
    assert made.assignment.spec.uniforms == {"flag": 1}
    text = (made.folder / "assignment.yaml").read_text()
    assert "uniforms:\n  flag: 1" in text and "QUESTION: `flag` bound to 1" in text


def test_a_courses_own_names_become_aliases(session, tmp_path):
    made = run_init(SUBMISSIONS / "course2015_phong_students_own_names", tmp_path / "out", session=session)
    assert made.ok and made.base == "course2015-phong"
    assert made.assignment.spec.aliases == {"lightPosition": ["Position"], "lightColor": ["Color"],
                                            "ka": ["reflectionCoefficient"]}
    # read back from the folder: bound by name now, nothing left to infer
    again, _ = grade_inline(made.assignment, load_submission(SUBMISSIONS / "course2015_phong_students_own_names",
                                                             made.assignment.spec.files), session=session)
    assert again.score == 1.0 and not any(b.inferred for b in again.bindings)


def test_more_lights_than_the_scenes_have_get_scenes_with_them(session, tmp_path):
    """Angel's two-light example on a one-light set-up: scenes with two lights are added, and the
    second light is graded."""
    made = run_init(SUBMISSIONS / "angel_phong_two_lights", tmp_path / "out", session=session)
    assert made.ok and made.base == "angel-phong"
    added = [s for s in made.assignment.scenes if len(s.all_lights) == 2]
    assert len(added) == 2 and made.assignment.spec.light_slots == 2
    assert sorted(p.name for p in (made.folder / "scenes").glob("99-*")) == [
        "99-1-01-sphere-front-2-lights.yaml", "99-2-02-sphere-offaxis-camera-2-lights.yaml"]
    one = SUBMISSIONS / "angel_phong_two_lights"
    text = {p.name: p.read_text() for p in one.iterdir()}
    only_first = tmp_path / "first"
    only_first.mkdir()
    for n, t in text.items():
        (only_first / n).write_text(t.replace("i < 2", "i < 1"))
    result, _ = grade_inline(made.assignment, load_submission(only_first, made.assignment.spec.files), session=session)
    lost = {c.id for c in result.cases if c.points < c.max_points}
    assert {s.id for s in added} <= lost


def test_a_name_nothing_explains_is_a_question_and_stays_unset(session, tmp_path):
    """`wobble` reads 0 in the solution's world (it adds nothing): no role makes the render better,
    so init binds none and asks."""
    sol = _solution(tmp_path / "sol", Model("phong"), LECTURE, (
        ("varying vec3 lPos;", "uniform float wobble;\nvarying vec3 lPos;"),
        ("gl_FragColor = vec4(illuminate(lPos, vPos, vNorm, eye), 1.0);",
         "gl_FragColor = vec4(illuminate(lPos, vPos, vNorm, eye) + wobble, 1.0);")))
    made = run_init(sol, tmp_path / "out", session=session)
    assert made.ok and made.base == "phong" and made.assignment.spec.aliases == {}
    [q] = [q for q in made.questions if "`wobble`" in q]
    assert re.search(r"\(float, phong\.(vert|frag) line \d+\)", q) and "it stays 0" in q
    assert "# QUESTION: `wobble` (float, phong." in (made.folder / "assignment.yaml").read_text()


def test_init_never_writes_over_an_assignment_and_says_what_does_not_compile(session, tmp_path):
    from shadergrade.errors import OutputError, SubmissionError

    sol = write_reference(tmp_path / "sol", load_assignment("phong"))
    run_init(sol, tmp_path / "out", session=session)
    with pytest.raises(OutputError, match="already holds an assignment.yaml"):
        run_init(sol, tmp_path / "out", session=session)
    with pytest.raises(SubmissionError, match=r"phong.vert line 48: .*cannot be assigned"):
        run_init(SUBMISSIONS / "lecture_phong_as_printed", tmp_path / "other", session=session)


def _run(*args: str) -> subprocess.CompletedProcess[str]:
    proc = subprocess.run([sys.executable, "-m", "shadergrade", *args], capture_output=True, text=True,
                          env={**os.environ, "NO_COLOR": "1"}, timeout=300)
    assert "Traceback" not in proc.stdout + proc.stderr, proc.stderr
    return proc


@pytest.mark.subprocess
def test_the_command_writes_validates_and_shows_its_progress(session, tmp_path):
    """`shadergrade init` as an instructor runs it: progress on stderr, the folder, the solution's
    grade and validate's matrix on stdout, exit 0; the folder then grades hand-ins; a second run
    into the same folder is refused (exit 2), never written over."""
    run = _run
    out = tmp_path / "course"
    proc = run("init", "--solution", str(SUBMISSIONS / "course2015_phong_students_own_names"), "--out", str(out))
    assert proc.returncode == 0, proc.stdout + proc.stderr
    assert "set-up 1/14: phong" in proc.stderr and "validate: the known mistakes" in proc.stderr
    assert f"wrote {out / 'assignment.yaml'} (10 scenes)" in proc.stdout
    assert "the solution on it: 100/100 (100.0 %)" in proc.stdout and "all known mistakes are caught" in proc.stdout
    assert "QUESTION: `Position` bound as lightPosition" in proc.stdout
    graded = run("grade", str(SUBMISSIONS / "course2015_phong_rotations_reversed"), "-a", str(out))
    assert graded.returncode == 1 and "NOT PASSED" in graded.stdout
    again = run("init", "--solution", str(SUBMISSIONS / "course2015_phong_correct"), "--out", str(out))
    assert again.returncode == 2 and "already holds an assignment.yaml" in again.stderr


def hanging_solution(folder: Path) -> Path:
    """The endless_loop fixture, its loop made to outlast any time limit on llvmpipe too. llvmpipe
    ends every loop of a shader after 65535 iterations in all (LP_MAX_TGSI_LOOP_ITERATIONS, Mesa's
    gallivm/lp_bld_limits.h), so the fixture's loop, one multiply a turn, ends after 2 to 4 s of
    CPU a scene: about the limit, so whether it was cut off depended on the machine's speed (init
    went on with its frames on a busy CI runner). A body of 128 sines written out (no inner loop:
    its turns would count against the same 65535) makes those turns cost minutes."""
    import shutil

    shutil.copytree(SUBMISSIONS / "endless_loop", folder)
    frag = folder / "phong.frag"
    loop = "        k = k * 1.0000001 + 1.0;\n"
    text = frag.read_text()
    assert loop in text
    frag.write_text(text.replace(loop, "        k = k * 1.0000001 + 1.0 + abs(sin(k)) * 1e-30;\n" * 128))
    return folder


@pytest.mark.subprocess
def test_a_solution_that_hangs_is_told_and_nothing_is_written(session, tmp_path):
    """A "solution" that never finishes a frame runs in a render server of its own: init stops at
    its first full render, says so, and writes nothing."""
    solution = hanging_solution(tmp_path / "solution")
    hangs = _run("init", "--solution", str(solution), "--out", str(tmp_path / "hung"))
    assert hangs.returncode == 2 and "the solution's render failed (timeout" in hangs.stderr, hangs.stderr
    assert not (tmp_path / "hung" / "assignment.yaml").exists()


def test_grade_help_lists_every_shipped_assignment():
    import re

    from shadergrade.cli import _parser
    from shadergrade.resources import shipped_assignments

    text = " ".join(_parser()._subparsers._group_actions[0].choices["grade"].format_help().split())  # type: ignore
    text = re.sub(r"-\s+", "-", text)  # argparse wraps lines at hyphens too
    assert all(name in text for name in shipped_assignments())
