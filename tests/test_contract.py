"""Binding by role: aliases, lossless adaptation, dropped uniforms, contract errors (no GL)."""

from __future__ import annotations

import numpy as np
import pytest

from shadergrade.contract import ActiveVar, AliasTable, adapt, plan_bindings, zero_terms
from shadergrade.roles import ATTRIBUTES, UNIFORMS
from shadergrade.scene import LightSpec, SceneSpec, TransformSpec

POS = ActiveVar("vPosition", "vec4", True)
NRM = ActiveVar("vNormal", "vec3", True)


def plan(*unis: tuple[str, str], attrs=(POS, NRM), declared=None):
    active = list(attrs) + [ActiveVar(n, t, False) for n, t in unis]
    return plan_bindings(active, declared or {}, vertex_file="v.vert")


@pytest.mark.parametrize("name, role", [
    ("lightPos", "lightPosition"), ("LightPosition", "lightPosition"), ("light_position", "lightPosition"),
    ("uLightPosition", "lightPosition"), ("specExp", "shininess"), ("sExponent", "shininess"),
    ("specularExponent", "shininess"), ("specColor", "specularColor"), ("projectionMatrix", "projMatrix"),
    ("lightcolor", "lightColor"), ("ambientLightColor", "ambientLight"), ("Od", "diffuseColor"),
    ("diffuseReflectionCoefficient", "kd"), ("kCoeff", "kCoeff"), ("m_diffuse", "diffuseColor"),
])
def test_student_names_bind_to_their_role(name, role):
    assert AliasTable.build(UNIFORMS).lookup(name).name == role


def test_int_exponent_vec3_colour_and_vec4_coefficient_are_adapted_losslessly():
    p = plan(("specExp", "int"), ("lightColor", "vec3"), ("ka", "vec4"), ("kCoeff", "vec3"))
    assert p.ok
    values = SceneSpec(id="s").uniform_values()
    by_role = {b.role: b for b in p.uniforms}
    assert adapt(by_role["shininess"], values).dtype == np.int32
    assert adapt(by_role["shininess"], values).tolist() == [32]
    assert adapt(by_role["lightColor"], values).shape == (3,)
    assert adapt(by_role["ka"], values).tolist() == pytest.approx([0.5] * 4)
    assert adapt(by_role["kCoeff"], values).tolist() == pytest.approx([0.5, 0.7, 1.0])


def test_matrices_are_uploaded_column_major():
    p = plan(("modelMatrix", "mat4"))
    values = SceneSpec(id="s", transform=TransformSpec(translate=(1, 2, 3))).uniform_values()
    flat = adapt(p.uniforms[0], values).reshape(-1)
    assert flat[12:15].tolist() == [1, 2, 3]  # the translation is the fourth column


def test_incompatible_type_is_a_contract_error_naming_uniform_and_types():
    p = plan(("shininess", "vec3"))
    assert not p.ok
    msg = p.problems[0].message
    assert "`shininess`" in msg and "`vec3`" in msg and "float or int" in msg


def test_missing_vposition_is_a_contract_error_listing_what_is_provided():
    p = plan(attrs=(ActiveVar("vertexPos3D", "vec4", True), NRM))
    assert not p.ok
    msg = p.problems[0].message
    assert "vPosition" in msg and "vec3 vNormal" in msg and "mat4 modelMatrix" in msg and "float shininess" in msg


def test_missing_vnormal_is_allowed_but_reported():
    p = plan(attrs=(POS,))
    assert p.ok
    assert any("vNormal" in w.message for w in p.warnings)


def test_declared_but_dropped_uniform_is_reported_as_a_likely_bug():
    p = plan(("lightColor", "vec4"), declared={"specularColor": ("vec4", "f.frag", 7),
                                                "lightColor": ("vec4", "f.frag", 3)})
    assert p.ok
    [w] = [w for w in p.warnings if "never used" in w.message]
    assert (w.file, w.line) == ("f.frag", 7) and "specularColor" in w.message


def test_unknown_uniform_gets_a_did_you_mean():
    p = plan(("lightPositon", "vec4"))
    assert any("did you mean `lightPosition`" in w.message for w in p.warnings)


def test_two_names_for_one_role_is_a_contract_error():
    p = plan(("lightPos", "vec4"), ("lightPosition", "vec4"))
    assert not p.ok and "both" in p.problems[0].message


def test_term_zeroing_keeps_only_one_term():
    values = SceneSpec(id="s").uniform_values()
    spec_only = zero_terms(values, "specular")
    assert float(spec_only["kd"]) == 0 and float(spec_only["ka"]) == 0
    assert float(spec_only["ks"]) == 1.0 and spec_only["lightColor"].tolist() == [1, 1, 1, 1]
    ambient_only = zero_terms(values, "ambient")
    assert ambient_only["lightColor"].tolist() == [0, 0, 0, 0] and float(ambient_only["ka"]) == 0.5


# -- binding that never invents a role (issue 9) ----------------------------------------------------

UNIS = AliasTable.build(UNIFORMS)


@pytest.mark.parametrize("name", ["up", "uv", "uM", "uP", "uV", "aM", "inM", "umv", "m", "p", "v", "N"])
def test_short_names_are_never_stripped_or_folded_into_a_role(name):
    assert UNIS.lookup(name) is None


@pytest.mark.parametrize("name, role", [("M", "modelMatrix"), ("V", "viewMatrix"), ("P", "projMatrix"),
                                        ("n", "shininess"), ("uMVP", "mvpMatrix"), ("uLightPos", "lightPosition")])
def test_single_letter_aliases_match_exactly_and_long_prefixed_names_still_bind(name, role):
    assert UNIS.lookup(name).name == role


def test_a_vec3_named_up_is_not_the_projection_matrix_and_not_a_contract_error():
    p = plan(("up", "vec3"))
    assert p.ok and p.roles() == set()
    [u] = p.unbound
    assert (u.name, u.why, u.is_attribute) == ("up", "unknown", False)
    assert any("`up` is not one the harness sets, so it stays 0" in w.message for w in p.warnings)


def test_an_alias_of_another_type_is_not_that_role_but_the_canonical_name_still_is_an_error():
    p = plan(("camera", "vec3"))  # `camera` is an alias of viewMatrix, a mat4
    assert p.ok and "viewMatrix" not in p.roles()
    [w] = [w for w in p.warnings if "`camera`" in w.message]
    assert "declared `vec3`, so it is not viewMatrix" in w.message and "it stays 0" in w.message
    assert p.unbound[0].why == "type"
    assert not plan(("shininess", "vec3")).ok  # the lecture's own name, the wrong type: say so


def test_a_generic_framework_name_of_another_type_is_not_a_contract_error():
    p = plan(("scale", "float"), ("near", "vec2"))
    assert p.ok and p.roles() == set()
    assert {u.name for u in p.unbound} == {"scale", "near"}


@pytest.mark.parametrize("name, close", [("lightPositon", "lightPosition"), ("specColr", "specularColor"),
                                         ("diffuseColour2", "diffuseColor"), ("pos", None), ("lampColour", None),
                                         ("tex", None), ("flag", None),
                                         # another first letter, or a generic word that ends an alias: no typo
                                         ("light", None), ("Position", None)])
def test_did_you_mean_is_offered_only_for_close_names(name, close):
    assert UNIS.suggest(name) == close
    message = next(w.message for w in plan((name, "vec4")).warnings if f"`{name}`" in w.message)
    assert (f"did you mean `{close}`" in message) if close else ("did you mean" not in message)


def test_an_attribute_nothing_feeds_reads_0_0_0_1_as_gl_defines():
    p = plan(attrs=(POS, NRM, ActiveVar("vColor", "vec4", True)))
    [w] = [w for w in p.warnings if "vColor" in w.message]
    assert "reads (0, 0, 0, 1)" in w.message and "GL defines" in w.message
    assert p.unbound[0].is_attribute


# the names real hand-ins use (shared/student-patterns.md, "More names real hand-ins use", and the
# framework editions' own)
@pytest.mark.parametrize("name, role", [
    ("spect", "shininess"), ("specularE", "shininess"), ("spec_exp", "shininess"), ("Is", "specularColor"),
    ("specMatCol", "specularColor"), ("specMatColor", "specularColor"), ("spec_color", "specularColor"),
    ("lightCol", "lightColor"), ("source_light_col", "lightColor"), ("ls_color", "lightColor"),
    ("ls_position", "lightPosition"), ("ambiColor", "ambientLight"), ("ambient_light_col", "ambientLight"),
    ("light_ambient", "ambientLight"), ("ls_ambient_color", "ambientLight"), ("sceneAmbLightColor", "ambientLight"),
    ("ambCol", "ambientLight"), ("arrayAmbient", "ambientColor"), ("ambMatCol", "ambientColor"),
    ("ambMatColor", "ambientColor"), ("ambient_color", "ambientColor"), ("arrayDiffuseColor", "diffuseColor"),
    ("diffuseMatCol", "diffuseColor"), ("diffMatColor", "diffuseColor"), ("diffuse_color", "diffuseColor"),
    ("ambRefCoef", "ka"), ("ambRefCoeff", "ka"), ("diffRefCoef", "kd"), ("specRefCoeff", "ks"),
    ("ambient_reflect_coef", "ka"), ("diffuse_reflect_coef", "kd"), ("spec_reflect_coef", "ks"),
    ("ambientref", "ka"), ("diffuseref", "kd"), ("specularCoef", "ks"), ("vMat", "viewMatrix"), ("pMat", "projMatrix"),
    ("tMat", "translationMatrix"), ("xMat", "rotationXMatrix"), ("yMat", "rotationYMatrix"),
    ("zMat", "rotationZMatrix"), ("sMat", "scaleMatrix"), ("theta", "theta"), ("trans", "trans"), ("scale", "scale"),
    ("cPosition", "cameraPosition"), ("cLookAt", "cLookAt"), ("cUp", "cUp"), ("left", "left"), ("far", "far"),
])
def test_real_hand_in_names_bind_to_their_role(name, role):
    assert UNIS.lookup(name).name == role


def test_texture_coordinates_bind_under_their_usual_names():
    table = AliasTable.build(ATTRIBUTES)
    for name in ("vTexCoord", "texCoord", "aTexCoord", "a_texcoord", "uv", "vUV", "inTexCoord"):
        assert table.lookup(name).name == "vTexCoord", name


def test_constants_bind_by_exact_name_and_a_misfit_type_stays_unset():
    p = plan_bindings([POS, NRM, ActiveVar("flag", "int", False), ActiveVar("tint", "vec3", False),
                       ActiveVar("Flag", "int", False)], {}, constants={"flag": 1, "tint": 4})
    assert [b.name for b in p.constants] == ["flag"]
    assert {u.name: u.why for u in p.unbound} == {"tint": "type", "Flag": "unknown"}
    assert any("sets it to 4 numbers, so it stays 0" in w.message for w in p.warnings)


def test_a_sampler_with_no_texture_gets_white_and_a_warning_that_textures_are_not_graded():
    active = [POS, NRM, ActiveVar("tex", "sampler2D", False), ActiveVar("bump", "sampler2D", False),
              ActiveVar("vol", "sampler3D", False)]
    p = plan_bindings(active, {}, textures=frozenset({"bump"}))
    assert [(s.name, s.unit, s.textured) for s in p.samplers] == [("tex", 0, False), ("bump", 1, True),
                                                                   ("vol", 2, False)]
    messages = " ".join(w.message for w in p.warnings)
    assert "`tex` gets a 1x1 white texture: textures are not graded" in messages
    assert "`bump`" not in messages and "`vol` (sampler3D) gets no texture" in messages


@pytest.mark.parametrize("glsl_type, value, expected", [
    ("bool", True, [1]), ("int", 2.0, [2]), ("float", 1, [1.0]), ("bvec2", (0.0, 3.0), [0, 1]),
    ("vec3", (0.1, 0.2, 0.3), [0.1, 0.2, 0.3]), ("mat2", (1, 2, 3, 4), [1, 2, 3, 4]), ("int", None, [0]),
])
def test_constants_are_sent_as_the_declared_type(glsl_type, value, expected):
    from shadergrade.contract import Binding, adapt_constant

    sent = adapt_constant(Binding("c", "c", glsl_type, False, False), None if value is None else np.array(value))
    assert sent.tolist() == pytest.approx(expected)
    assert sent.dtype == (np.float32 if glsl_type.startswith(("float", "vec", "mat")) else np.int32)


def test_the_alias_table_in_docs_is_the_contracts():
    from conftest import ROOT
    from shadergrade.roles import alias_table_markdown

    assert alias_table_markdown() in (ROOT / "docs" / "contract.md").read_text(encoding="utf-8")


def _struct_light(tmp_path, *, reads_member_position: bool):
    """correct_gl120 with the light colour read from a struct `light`, which also declares a
    position: read from the struct, or left unread beside the shader's own `lightPosition`."""
    from conftest import copy_submission

    folder = copy_submission("correct_gl120", tmp_path / "s")
    frag = folder / "phong.frag"
    text = frag.read_text()
    assert "uniform vec4 lightColor;" in text
    text = text.replace("uniform vec4 lightColor;",
                        "struct Light { vec4 position; vec4 color; };\nuniform Light light;")
    text = text.replace("lightColor *", "light.color *")
    if reads_member_position:  # and the shader's own lightPosition besides: two names read for one role
        text = text.replace("void main()", "vec4 unusedLight() { return light.position; }\nvoid main()")
        text = text.replace("gl_FragColor = ", "gl_FragColor = 0.0 * unusedLight() + ")
    frag.write_text(text)
    return folder


def test_a_structs_unread_member_is_no_second_name_for_a_role(grade, tmp_path):
    """Mesa keeps every member of a used struct active: `light.position` is active although only
    `light.color` is read, and the shader's own `lightPosition` is the light's position."""
    result = grade(_struct_light(tmp_path, reads_member_position=False))
    assert result.errors == () and result.score == 1.0, [e.message for e in result.errors]
    bound = {b.role: b.name for b in result.bindings}
    assert bound["lightPosition"] == "lightPosition" and bound["lightColor"] == "light.color"


def test_two_names_read_for_one_role_are_still_an_error(grade, tmp_path):
    result = grade(_struct_light(tmp_path, reads_member_position=True))
    assert [e.kind for e in result.errors] == ["contract"] and result.score == 0.0
    assert "both `lightPosition` and `light.position` mean lightPosition" in result.errors[0].message


def test_an_array_of_lights_is_lit_by_its_first_light_and_told_right(grade, tmp_path):
    """`uniform Light lights[3]` read in a loop: the scenes' one light is the first, the others
    stay 0 (off), and no message calls a member that is read unused."""
    from conftest import copy_submission
    from shadergrade.glsl import declared_uniforms

    folder = copy_submission("correct_gl120", tmp_path / "s")
    frag = folder / "phong.frag"
    text = frag.read_text()
    text = text.replace("uniform vec4 lightColor;", "struct Light { vec4 color; float on; };\nuniform Light lights[3];")
    text = text.replace("lightColor *", "lit *")
    text = text.replace("void main()\n{", "void main()\n{\n    vec4 lit = vec4(0.0);\n"
                        "    for (int i = 0; i < 3; i++) lit += lights[i].color;")
    assert "lights[i].color" in text and "lit *" in text
    frag.write_text(text)
    assert {n for n in declared_uniforms(text) if n.startswith("lights")} == {
        "lights", *(f"lights[{k}].{m}" for k in range(3) for m in ("color", "on"))}
    result = grade(folder)
    assert result.errors == () and result.score == 1.0, [e.message for e in result.errors]
    assert {b.role: b.name for b in result.bindings}["lightColor"] == "lights[0].color"
    assert not [w for w in result.warnings if "lights[1]" in w.message or "lights[2]" in w.message], result.warnings


# -- several lights (issue 25): each light's values by slot, `lightColor@2` the third light's -----

@pytest.mark.parametrize("names, keys", [
    # numbered from 1 (LightPosition1, LightPosition2), or from 0 where a 0 appears
    (["LightPosition1", "LightPosition2", "lightColor1"], ["lightPosition", "lightPosition@1", "lightColor"]),
    (["light0Position", "light1Position", "light1_color"], ["lightPosition", "lightPosition@1", "lightColor@1"]),
    (["uLightPos_2", "uLightPos_3"], ["lightPosition@1", "lightPosition@2"]),
    # an array of structs, by index; numbered structs
    (["lights[0].position", "lights[2].diffuse", "lights[1].constant"],
     ["lightPosition", "lightColor@2", "attenuationConstant@1"]),
    (["light1.position", "light2.position", "light2.specular"],
     ["lightPosition", "lightPosition@1", "lightSpecular@1"]),
    # LearnOpenGL's Multiple lights: the j-th light of a kind
    (["dirLight.direction", "pointLights[3].position", "pointLights[0].quadratic", "spotLight.cutOff",
      "spotLight.outerCutOff", "spotLight.direction"],
     ["lightDirection@directional0", "lightPosition@point3", "attenuationQuadratic@point0", "spotCutoff@spot0",
      "spotOuterCutoff@spot0", "lightDirection@spot0"]),
    # a kind in a plain name
    (["spotLightPosition", "spotCutoff", "spotExponent", "pointLightColor", "lightDirection"],
     ["lightPosition@spot0", "spotCutoff@spot0", "spotExponent@spot0", "lightColor@point0", "lightDirection"]),
])
def test_each_light_is_bound_by_number_index_or_kind(names, keys):
    p = plan(*((n, "float" if n.lower().endswith(("constant", "quadratic", "cutoff", "exponent")) else "vec3")
               for n in names))
    assert p.ok, p.problems
    assert [b.role for b in p.uniforms] == keys
    assert not p.unbound, p.unbound


def test_an_array_of_vectors_is_one_value_per_light_sent_together():
    scene = SceneSpec(id="s", lights=(LightSpec(position=(1, 2, 3, 1)), LightSpec(position=(4, 5, 6, 1)),
                                      LightSpec(kind="directional", direction=(0, -1, 0), color=(0.5, 0.5, 0.5, 1))))
    active = [POS, NRM, ActiveVar("lightPositions", "vec3", False, 4), ActiveVar("pointLightColors", "vec3", False, 2)]
    p = plan_bindings(active, {}, vertex_file="v.vert")
    assert p.ok and not p.unbound
    by_name = {b.name: b for b in p.uniforms}
    assert by_name["lightPositions"].elements == ("lightPosition", "lightPosition@1", "lightPosition@2",
                                                  "lightPosition@3")
    assert by_name["pointLightColors"].elements == ("lightColor@point0", "lightColor@point1")
    sent = adapt(by_name["lightPositions"], scene.uniform_values()).reshape(4, 3)
    # a directional light's position is the direction towards it, w = 0; a slot with no light is a
    # black light at the default place (never at the origin, where a surface point could be)
    np.testing.assert_allclose(sent, [[1, 2, 3], [4, 5, 6], [0, 1, 0], [2, 2, 2]], atol=1e-6)
    colours = adapt(by_name["pointLightColors"], scene.uniform_values()).reshape(2, 3)
    np.testing.assert_allclose(colours, [[1, 1, 1], [1, 1, 1]])


def test_a_light_the_scene_does_not_have_is_off_and_never_a_nan():
    """A framework's unused array element is black: colours 0, attenuation (1, 0, 0), and a cone
    whose soft edge is no division by zero (LearnOpenGL's intensity divides by cutOff - outerCutOff)."""
    values = SceneSpec(id="s").uniform_values()
    p = plan(("pointLights[3].diffuse", "vec3"), ("pointLights[3].constant", "float"),
             ("pointLights[3].linear", "float"), ("pointLights[3].quadratic", "float"),
             ("spotLight.cutOff", "float"), ("spotLight.outerCutOff", "float"))
    sent = {b.name.split(".")[1]: adapt(b, values).tolist() for b in p.uniforms}
    assert {k: sent[k] for k in ("diffuse", "constant", "linear", "quadratic")} == {
        "diffuse": [0, 0, 0], "constant": [1], "linear": [0], "quadratic": [0]}
    assert sent["cutOff"][0] - sent["outerCutOff"][0] > 0.01


def test_two_names_for_one_light_are_an_error_that_says_which_light():
    p = plan(("lightColor2", "vec3"), ("lights[1].color", "vec3"))
    assert not p.ok
    assert "both `lightColor2` and `lights[1].color` mean lightColor" in p.problems[0].message
    assert "of light 2" in p.problems[0].message


def test_term_checks_switch_off_every_lights_term():
    scene = SceneSpec(id="s", lights=(LightSpec(), LightSpec(color=(0.3, 0.3, 0.3, 1))), global_ambient=(0.2, 0.2, 0.2))
    only_diffuse = zero_terms(scene.uniform_values(), "diffuse")
    assert only_diffuse["lightColor@1"].tolist() == pytest.approx([0.3, 0.3, 0.3, 1])  # it feeds the diffuse term
    assert not only_diffuse["ambientLight@1"].any() and not only_diffuse["ambientLight@point1"].any()
    assert not only_diffuse["lightSpecular@1"].any() and not only_diffuse["globalAmbient"].any()
    only_ambient = zero_terms(scene.uniform_values(), "ambient")
    assert only_ambient["globalAmbient"].tolist() == pytest.approx([0.2, 0.2, 0.2, 1])
    assert not only_ambient["lightColor@1"].any()


def test_a_products_light_is_the_light_its_name_says():
    """Angel's multi-light code sends a product per light (`AmbientProduct[i]`, `DiffuseProduct2`)."""
    scene = SceneSpec(id="s", lights=(LightSpec(), LightSpec(color=(0.5, 0.25, 1.0, 1))))
    p = plan(("DiffuseProduct2", "vec4"))
    [b] = p.uniforms
    assert b.role == "diffuseProduct@1"
    m = scene.material
    assert adapt(b, scene.uniform_values()).tolist() == pytest.approx(
        [0.5 * m.kd * m.diffuse[0], 0.25 * m.kd * m.diffuse[1], 1.0 * m.kd * m.diffuse[2], 1.0])


def test_an_array_of_a_role_or_a_constant_sends_every_element_its_value():
    """`uniform vec4 diffuseColor[2];` read by index: GL takes an array's values all at once, so
    each element gets the role's (a shorter write was "invalid uniform size", blamed on the shader)."""
    from shadergrade.contract import adapt_constant

    values = SceneSpec(id="s").uniform_values()
    active = [POS, NRM, ActiveVar("diffuseColor", "vec4", False, 2), ActiveVar("flags", "int", False, 3)]
    p = plan_bindings(active, {}, vertex_file="v.vert", constants={"flags": 1})
    [colour] = p.uniforms
    np.testing.assert_allclose(adapt(colour, values).reshape(2, 4), [values["diffuseColor"]] * 2)
    [flags] = p.constants
    assert adapt_constant(flags, np.array(1.0)).tolist() == [1, 1, 1]


def test_a_shader_reading_an_array_of_a_role_is_graded_not_failed_on_the_upload(grade, tmp_path):
    from conftest import copy_submission

    folder = copy_submission("correct_gl120", tmp_path / "s")
    frag = folder / "phong.frag"
    text = frag.read_text()
    assert "uniform vec4 diffuseColor;" in text and "kd * diffuseColor * diff" in text
    frag.write_text(text.replace("uniform vec4 diffuseColor;", "uniform vec4 diffuseColor[2];")
                    .replace("kd * diffuseColor * diff", "kd * (diffuseColor[0] * 0.5 + diffuseColor[1] * 0.5) * diff"))
    result = grade(folder)
    assert result.errors == () and result.score == 1.0, [(c.id, c.why) for c in result.cases]


def test_did_you_mean_offers_only_a_role_of_the_declared_type():
    """`right` is a float (the frustum's), `lightPositon` a vec4: a float named so is no typo of it."""
    assert UNIS.suggest("lightPositon", "vec4") == "lightPosition"
    assert UNIS.suggest("lightPositon", "float") is None
    assert UNIS.suggest("shinines", "float") == "shininess" and UNIS.suggest("shinines", "vec4") is None
