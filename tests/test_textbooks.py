"""The textbook set-ups (docs/textbooks.md): Angel and Shreiner's products, eye-space light and
halfway vector; LearnOpenGL's world-space lighting, viewPos and Material/Light structs; WebGL's
GLSL ES 1.00 and 3.00. Fixtures written in each book's style grade as a TA would grade them."""

from __future__ import annotations

import numpy as np
import pytest

from conftest import ROOT, SUBMISSIONS
from shadergrade.contract import ActiveVar, AliasTable, Binding, adapt, plan_bindings, zero_terms
from shadergrade.diagnosis.catalogue import MINOR_COST, catalogue
from shadergrade.glsl import ES100, ShaderSource, declared_uniforms, driver_text, implied_es100
from shadergrade.roles import UNIFORMS

# fixture -> (assignment, the mistake it makes; None: correct)
FIXTURES = {
    "angel_gouraud_desktop": ("angel-gouraud", None),  # #version 150, vshader53 style
    "angel_gouraud_webgl1": ("angel-gouraud", None),  # WebGL 1 per vertex: vec4 normal, pos negated first
    "angel_phong_webgl1": ("angel-phong", None),  # no #version, precision mediump, gl_FragColor, vec4 normal
    "angel_phong_es300": ("angel-phong", None),  # #version 300 es, ModelView * vec4 normal with w = 0
    "angel_phong_reflect_instead_of_halfway": ("angel-phong", "phong-reflection-instead-of-halfway"),
    "angel_phong_light_times_modelview": ("angel-phong", "light-moved-by-modelview"),
    "angel_phong_eye_vector_flipped": ("angel-phong", "view-vector-flipped"),
    "angel_phong_light_normalised_per_vertex": ("angel-phong", "light-vector-normalised-per-vertex"),
    "angel_gouraud_half_vector_unnormalised": ("angel-gouraud", "half-vector-not-normalised"),
    "angel_phong_object_coordinates": ("angel-phong", "lighting-in-object-coordinates"),  # the 6th edition's example
    "angel_gouraud_position_negated": ("angel-gouraud", "eye-position-negated"),  # pos = -(ModelView * vPosition)
    "diffuse_with_specular_colour": ("phong", "diffuse-with-specular-colour"),  # kd * Os * N.L
    "learnopengl_materials": ("learnopengl-phong", None),  # the Materials chapter as printed
    "learnopengl_point_light_attenuated": ("learnopengl-phong", None),  # Light casters: light.constant, ...
    "learnopengl_normal_by_model_matrix": ("learnopengl-phong", "normal-by-model-matrix"),
    "learnopengl_fragpos_in_model_space": ("learnopengl-phong", "fragment-position-in-model-space"),
    "learnopengl_view_from_origin": ("learnopengl-phong", "view-vector-from-origin"),
    "learnopengl_specular_with_diffuse_light": ("learnopengl-phong", "specular-with-diffuse-light"),
    "learnopengl_multiple_lights": ("learnopengl-multiple-lights", None),  # the chapter: sun, 4 points, flashlight
    "angel_phong_reflect_correct": ("angel-phong-reflect", None),  # the book's set-up with the lecture's R.V
    "learnopengl_basic_lighting": ("learnopengl-basic", None),  # Basic lighting: objectColor, strengths in the shader
    "learnopengl_basic_view_space": ("learnopengl-basic", None),  # its exercise: lighting in view space
    "learnopengl_basic_gouraud": ("learnopengl-basic", None),  # its exercise: Gouraud shading, a variant
    "learnopengl_basic_normal_untransformed": ("learnopengl-basic", "normal-not-in-world-space"),  # Normal = aNormal
}


@pytest.mark.parametrize("fixture", FIXTURES)
def test_textbook_style_fixtures_grade_as_a_ta_would(fixture, grade, assignments):
    assignment, mistake = FIXTURES[fixture]
    result = grade(fixture, assignment)
    assert not result.errors and all(c.status.label != "error" for c in result.cases)
    if mistake is None:
        assert result.score == 1.0, [(c.id, c.match_fraction) for c in result.cases]
        assert all(c.diagnosis == () for c in result.cases)
        return
    minor = next(m for m in catalogue() if m.id == mistake).minor
    if minor:  # points off, not a failure
        assert 1 - 3 * MINOR_COST < result.score <= 1 - MINOR_COST and result.passed
    else:
        assert result.score < assignments[assignment].spec.passing_score
    findings = result.findings
    assert findings[0].mistake == mistake, [(f.mistake, f.scenes) for f in findings]
    assert findings[0].match_fraction > 0.99


@pytest.mark.parametrize("fixture, assignment, mistake", [
    ("angel_phong_es300", "angel-phong-reflect", "blinn-half-vector"),  # the book's own code, where R.V is taught
    ("angel_phong_reflect_correct", "angel-phong", "phong-reflection-instead-of-halfway"),
])
def test_the_highlight_angel_courses_teach_is_a_policy_and_the_other_one_the_mistake(fixture, assignment, mistake,
                                                                                    grade):
    result = grade(fixture, assignment)
    assert not result.passed and result.findings[0].mistake == mistake, [(f.mistake, f.scenes) for f in result.findings]


def test_the_basic_lighting_gouraud_exercise_is_graded_as_the_per_vertex_variant(grade):
    per_vertex = grade("learnopengl_basic_gouraud", "learnopengl-basic")
    assert {c.variant for c in per_vertex.cases} == {
        "clamped N.L+ungated specular+inverse-transpose normals+lit per vertex"}
    per_fragment = grade("learnopengl_basic_lighting", "learnopengl-basic")
    assert all(not c.variant.endswith("lit per vertex") for c in per_fragment.cases)
    # where Gouraud shading is accepted, lighting per vertex is no mistake to look for
    from shadergrade.assignment import load_assignment

    assert "per-vertex-lighting-in-phong" not in {m.id for m in load_assignment("learnopengl-basic").mistakes}
    assert "per-vertex-lighting-in-phong" in {m.id for m in load_assignment("learnopengl-phong").mistakes}


def test_fields_the_framework_sends_as_one_value_are_one_in_every_scene_and_probe(tmp_path):
    """LearnOpenGL's Basic lighting has one light colour and one object colour (`same:`): a scene
    that gives the light's ambient another colour is an error, and mutation analysis's probes
    change the three together."""
    import shutil

    from shadergrade.assignment import load_assignment
    from shadergrade.errors import SceneError
    from shadergrade.quality.probes import probes

    a = load_assignment("learnopengl-basic")
    for p in probes(a.id, a.scenes, tuple(a.held), a.spec.same):
        light, material = p.scene.light, p.scene.material
        assert light.color == light.ambient == (light.specular or light.color), p.scene.id
        assert material.diffuse == material.ambient == material.specular, p.scene.id
    folder = tmp_path / "basic"
    shutil.copytree(ROOT / "cases" / "learnopengl-basic", folder)
    scene = folder / "scenes" / "01-sphere-front.yaml"
    scene.write_text(scene.read_text().replace("ambient: [1.0, 1.0, 1.0, 1]", "ambient: [0.2, 0.2, 0.2, 1]"))
    with pytest.raises(SceneError) as err:
        load_assignment(folder)
    assert "01-sphere-front.yaml" in str(err.value) and "`light.ambient`" in str(err.value)


def test_a_webgl1_pair_is_read_as_glsl_es_100_and_told_so(grade):
    result = grade("angel_phong_webgl1", "angel-phong")
    assert "read as GLSL ES 1.00, as WebGL 1 reads them" in result.environment["notes"]
    assert result.score == 1.0


def test_es_100_is_implied_only_by_an_unversioned_pair_with_precision_qualifiers():
    def src(stage: str, text: str) -> ShaderSource:
        return ShaderSource(stage, f"{stage}.glsl", text)

    vs = src("vertex", "attribute vec4 vPosition;\nvoid main() { gl_Position = vPosition; }\n")
    fs = src("fragment", "precision mediump float;\nvoid main() { gl_FragColor = vec4(1.0); }\n")
    v, f, note = implied_es100(vs, fs)
    assert v.header == f.header == ES100 and note and "vertex.glsl and fragment.glsl" in note
    assert driver_text(f) == "#version 100\nprecision highp float;\nvoid main() { gl_FragColor = vec4(1.0); }\n"
    assert implied_es100(v, f)[2] is None  # once only
    # a versioned pair, or one without precision qualifiers, is left alone (GLSL 1.10 reads it)
    versioned = src("fragment", "#version 120\n" + fs.text.split("\n", 1)[1])
    assert implied_es100(vs, versioned)[2] is None
    plain = src("fragment", "void main() { gl_FragColor = vec4(1.0); }\n")
    assert implied_es100(vs, plain) == (vs, plain, None)
    # mediump becomes highp only in GLSL ES: a desktop shader's qualifiers are left to the driver
    es3 = src("fragment", "#version 300 es\nprecision lowp float; // lowp in a comment stays\nout mediump vec4 c;\n")
    assert driver_text(es3) == "#version 300 es\nprecision highp float; // lowp in a comment stays\nout highp vec4 c;\n"
    desktop = src("fragment", "#version 330 core\nprecision mediump float;\n")
    assert driver_text(desktop) == desktop.text


def test_a_compile_error_in_an_es_100_shader_is_reported_at_the_students_line(grade, tmp_path):
    folder = tmp_path / "webgl"
    folder.mkdir()
    (folder / "vshader.glsl").write_text((SUBMISSIONS / "angel_phong_webgl1" / "vshader.glsl").read_text())
    text = (SUBMISSIONS / "angel_phong_webgl1" / "fshader.glsl").read_text()
    lines = text.split("\n")
    bad = next(i for i, line in enumerate(lines) if "vec4 diffuse" in line)
    lines[bad] = "    vec3 diffuse = Kd * diffuseProduct;   // vec4 into vec3"
    (folder / "fshader.glsl").write_text("\n".join(lines))
    result = grade(folder, "angel-phong")
    assert result.score == 0.0
    assert {(p.file, p.line) for p in result.errors if p.kind == "compile"} >= {("fshader.glsl", bad + 1)}


def test_struct_members_bind_by_role():
    table = AliasTable.build(UNIFORMS)
    want = {
        "material.ambient": "ambientColor", "material.diffuse": "diffuseColor", "material.specular": "specularColor",
        "material.shininess": "shininess", "uMaterial.kd": "kd", "mat.diffuse": "diffuseColor",
        "light.position": "lightPosition", "light.ambient": "ambientLight", "light.diffuse": "lightColor",
        "light.specular": "lightSpecular", "light.color": "lightColor", "u_light.position": "lightPosition",
        "lamp.intensity": "lightColor", "u.shininess": "shininess",
    }
    assert {n: getattr(table.lookup(n), "name", None) for n in want} == want
    # a light's member never falls back to the material's role of the same word
    assert table.lookup("light.shininess") is None and table.lookup("light.foo") is None
    # bound at the struct's declaration, with the member's own type
    declared = {n: (t, "shader.fs", line) for n, (t, line) in declared_uniforms(
        "struct Material { vec3 ambient; vec3 diffuse; float shininess; };\nuniform Material material;\n").items()}
    assert declared["material.diffuse"] == ("vec3", "shader.fs", 2)
    active = [ActiveVar("aPos", "vec3", True), ActiveVar("aNormal", "vec3", True),
              ActiveVar("material.diffuse", "vec3", False), ActiveVar("material.shininess", "float", False),
              ActiveVar("material.colour", "vec3", False)]
    plan = plan_bindings(active, declared)
    assert {(b.name, b.role) for b in plan.uniforms} == {("material.diffuse", "diffuseColor"),
                                                          ("material.shininess", "shininess")}
    [unknown] = plan.unbound
    assert unknown.name == "material.colour" and unknown.line == 2


def _values(**over: tuple[float, ...] | float) -> dict[str, np.ndarray]:
    base = {"ambientLight": (0.2, 0.3, 0.4, 1.0), "ka": 0.5, "ambientColor": (1.0, 0.5, 0.25, 1.0),
            "lightColor": (0.9, 0.8, 0.7, 1.0), "kd": 0.6, "diffuseColor": (0.5, 1.0, 0.5, 1.0),
            "lightSpecular": (1.0, 1.0, 0.5, 1.0), "ks": 0.8, "specularColor": (0.5, 0.5, 1.0, 1.0)}
    base.update(over)
    return {k: np.array(v, np.float32) for k, v in base.items()}


def test_products_are_light_times_coefficient_times_material_with_alpha_one():
    values = _values()

    def product(role: str, t: str = "vec4") -> list[float]:
        return adapt(Binding(role, role.capitalize(), t, True, t != "vec4"), values).tolist()

    assert product("ambientProduct") == pytest.approx([0.1, 0.075, 0.05, 1.0])
    assert product("diffuseProduct") == pytest.approx([0.27, 0.48, 0.21, 1.0])
    assert product("specularProduct") == pytest.approx([0.4, 0.4, 0.4, 1.0])
    assert product("specularProduct", "vec3") == pytest.approx([0.4, 0.4, 0.4])
    # a term check switches a product off through its parts, as it does the reference's inputs
    diffuse_only = zero_terms(values, "diffuse")
    assert adapt(Binding("ambientProduct", "AmbientProduct", "vec4", True, False), diffuse_only)[:3].tolist() == [0] * 3
    assert adapt(Binding("diffuseProduct", "DiffuseProduct", "vec4", True, False), diffuse_only).tolist() == \
        pytest.approx([0.27, 0.48, 0.21, 1.0])
    # what the framework fixes stays: where kd = ks = 1 always, a program may read one for the other
    held = zero_terms(values, "diffuse", frozenset({"ks"}))
    assert float(held["ks"]) == pytest.approx(0.8) and float(held["specularColor"][0]) == 0.0


def test_the_spaces_of_an_assignment_decide_what_the_light_and_normal_matrix_carry(assignments):
    angel = assignments["angel-phong"].scenes[1]  # the off-axis camera: view far from identity
    world = assignments["phong"].scenes[1]
    v = angel.uniform_values()
    model, view, _ = angel.matrices_rowmajor()
    assert angel.light_space == "eye" and world.light_space == "world"
    assert np.allclose(v["lightPosition"], view @ np.array(angel.light.position))
    assert np.allclose(world.uniform_values()["lightPosition"], world.light.position)
    lo = assignments["learnopengl-phong"].scenes[2]  # the ellipsoid: normals need the inverse transpose
    m = lo.matrices_rowmajor()[0]
    assert np.allclose(lo.uniform_values()["normalMatrix"], np.linalg.inv(m[:3, :3]).T, atol=1e-6)
    assert np.allclose(lo.uniform_values()["cameraPosition"][:3], lo.camera.eye)
    assert not lo.normal_matrix_is_rigid()


def test_the_light_sent_in_eye_space_cannot_go_with_world_space_lighting(tmp_path):
    from shadergrade.assignment import load_assignment
    from shadergrade.errors import SceneError

    (tmp_path / "scenes").mkdir()
    (tmp_path / "scenes" / "a.yaml").write_text("points: 10\n")
    (tmp_path / "assignment.yaml").write_text(
        "id: x\ntitle: x\nmodel: phong\nfiles: {vertex: [a.vert], fragment: [a.frag]}\n"
        "light_space: eye\nlighting_space: world\n")
    with pytest.raises(SceneError, match="light_space: eye"):
        load_assignment(tmp_path)


@pytest.mark.parametrize(("name", "words"), [("angel-phong", "SpecularProduct"), ("angel-gouraud", "SpecularProduct"),
                                             ("angel-phong-reflect", "SpecularProduct"),
                                             ("learnopengl-basic", "specularStrength"),
                                             ("learnopengl-phong", "material.specular")])
def test_each_textbook_template_is_told_its_specular_term_is_missing_in_its_books_names(name, words, grade):
    folder = ROOT / "cases" / name / "template"
    assert (folder / "shadergrade.yaml").read_text().strip().endswith(f"assignment: {name}")
    result = grade(folder, name)
    assert 0.3 < result.score < 0.8 and not result.errors
    finding = result.findings[0]
    assert finding.mistake == "specular-dropped" and words in finding.hint and "ks * Os" not in finding.hint


def test_a_hint_in_an_assignments_own_words_must_be_for_an_assignment_that_counts_it(tmp_path):
    from shadergrade.errors import SceneError

    path = tmp_path / "mistakes.yaml"
    path.write_text("- id: x\n  title: X\n  hint: h\n  hints: {gouraud: g}\n  terms: [diffuse]\n"
                    "  assignments: [phong]\n  render: {defines: [MISTAKE_NO_DIFFUSE]}\n")
    with pytest.raises(SceneError, match="x: gouraud"):
        catalogue(path)


def test_a_batch_compares_a_textbook_class_with_its_own_template(tmp_path, assignments):
    from shadergrade.batch import similarity
    from shadergrade.submission import load_submission

    a = assignments["learnopengl-phong"]
    _, _, template = similarity.class_prints([("alice", SUBMISSIONS / "learnopengl_materials")], a)
    own = load_submission(ROOT / "cases" / "learnopengl-phong" / "template", a.spec.files)
    lecture = load_submission(ROOT / "student_template", assignments["phong"].spec.files)
    assert template == similarity.fingerprint(own.vertex, own.fragment) != similarity.fingerprint(
        lecture.vertex, lecture.fragment)
