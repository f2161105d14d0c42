"""Binding by role: aliases, lossless adaptation, dropped uniforms, contract errors (no GL)."""

from __future__ import annotations

import numpy as np
import pytest

from harness.contract import UNIFORMS, ActiveVar, AliasTable, adapt, plan_bindings, zero_terms
from harness.scene import SceneSpec, TransformSpec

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
