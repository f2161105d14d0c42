"""Scene and assignment YAML: validated, and every error names file, key and line (no GL)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from conftest import ASSIGNMENTS, edited_phong
from shadergrade.assignment import load_assignment, load_scene
from shadergrade.errors import SceneError


def write(tmp_path: Path, text: str, name: str = "scene.yaml") -> Path:
    p = tmp_path / name
    p.write_text(text)
    return p


def test_a_typo_in_a_key_names_file_key_line_and_the_right_spelling(tmp_path):
    p = write(tmp_path, "title: t\nmesh: {shape: sphere}\nlight:\n  positon: [1, 2, 3, 1]\n")
    with pytest.raises(SceneError) as err:
        load_scene(p)
    msg = str(err.value)
    assert f"{p} line 4" in msg and "`light.positon`" in msg and "did you mean `position`" in msg


def test_a_wrong_type_names_the_key_and_line(tmp_path):
    p = write(tmp_path, "mesh: {shape: sphere}\nmaterial:\n  ka: 0.5\n  shininess: shiny\n")
    with pytest.raises(SceneError) as err:
        load_scene(p)
    assert f"{p} line 4" in str(err.value) and "`material.shininess`" in str(err.value)


def test_an_unknown_shape_lists_the_allowed_ones(tmp_path):
    with pytest.raises(SceneError) as err:
        load_scene(write(tmp_path, "mesh: {shape: teapot}\n"))
    assert "`mesh.shape`" in str(err.value) and "'sphere'" in str(err.value)


def test_broken_yaml_says_where(tmp_path):
    with pytest.raises(SceneError) as err:
        load_scene(write(tmp_path, "mesh: {shape: sphere\nlight: [\n"))
    assert "not valid YAML" in str(err.value) and "line" in str(err.value)


def test_scene_id_defaults_to_file_stem_and_ids_must_be_unique(tmp_path):
    folder = edited_phong(tmp_path / "a")
    assert load_assignment(folder).scenes[0].id == "01-sphere-front"
    (folder / "scenes" / "99-dup.yaml").write_text("id: 01-sphere-front\n")
    with pytest.raises(SceneError) as err:
        load_assignment(folder)
    assert "already used" in str(err.value) and "99-dup.yaml" in str(err.value)


def test_unknown_assignment_lists_the_shipped_ones():
    with pytest.raises(SceneError) as err:
        load_assignment("phongg")
    assert "gouraud-diffuse" in str(err.value.hint)


def test_identity_camera_gives_identity_matrices(tmp_path):
    s = load_scene(write(tmp_path, "camera: identity\n"))
    model, view, proj = s.matrices_rowmajor()
    assert np.allclose(view, np.eye(4)) and np.allclose(proj, np.eye(4)) and np.allclose(model, np.eye(4))


def test_explicit_matrices_are_column_major(tmp_path):
    s = load_scene(write(tmp_path, "matrices:\n  model: [1,0,0,0, 0,1,0,0, 0,0,1,0, 5,6,7,1]\n"))
    model, _, _ = s.matrices_rowmajor()
    assert model[:3, 3].tolist() == [5, 6, 7]


def test_look_at_camera_puts_the_target_on_the_negative_z_axis(tmp_path):
    s = load_scene(write(tmp_path, "camera: {eye: [3, 1, 2], target: [0, 0.5, 0]}\n"))
    _, view, _ = s.matrices_rowmajor()
    t = view @ np.array([0, 0.5, 0, 1.0])
    assert abs(t[0]) < 1e-9 and abs(t[1]) < 1e-9 and t[2] < 0


def test_shipped_assignments_each_have_at_least_six_scenes():
    from shadergrade.resources import shipped_assignments

    assert set(ASSIGNMENTS) == set(shipped_assignments())
    for name in ASSIGNMENTS:
        a = load_assignment(name)
        assert len(a.scenes) >= 6 and all(s.size == (256, 256) for s in a.scenes)


# -- what a framework sets: constants, textures, culling, rotation order (issue 9) -------------------

def framework_assignment(tmp_path: Path, assignment_extra: str = "", scene: str = "") -> Path:
    folder = tmp_path / "mine"
    (folder / "scenes").mkdir(parents=True)
    (folder / "assignment.yaml").write_text(
        "id: mine\ntitle: t\nmodel: phong\nfiles: {vertex: [v.glsl], fragment: [f.glsl]}\n" + assignment_extra)
    (folder / "scenes" / "01.yaml").write_text("mesh: {shape: sphere}\n" + scene)
    return folder


@pytest.mark.parametrize("scene, key, words", [
    ("uniforms:\n  flag: 1\n  lightColor: [1, 1, 1, 1]\n", "uniforms.lightColor", "lightColor (light colour"),
    ("uniforms:\n  uLightPos: [1, 1, 1, 1]\n", "uniforms.uLightPos", "lightPosition"),
    ("uniforms:\n  flag: [1, 2, 3, 4, 5]\n", "uniforms.flag", "a matrix of 9 or 16"),
    ("uniforms:\n  gl_Color: 1\n", "uniforms", "not a GLSL uniform name"),
    ("cull: sideways\n", "cull", "'back'"),
    ("front_face: clockwise\n", "front_face", "'cw'"),
    ("textures:\n  tex: [2, 0, 0]\n", "textures.tex", "between 0 and 1"),
    ("textures:\n  tex: ../../../etc/passwd\n", "textures.tex", "outside the assignment's folder"),
    ("textures:\n  tex: /etc/hostname\n", "textures.tex", "outside the assignment's folder"),
    ("textures:\n  tex: missing.png\n", "textures.tex", "no image file"),
    ("rotation_order: zyx\n", "rotation_order", "an assignment setting"),
])
def test_framework_keys_in_a_scene_are_validated_with_key_and_line(tmp_path, scene, key, words):
    folder = framework_assignment(tmp_path, scene=scene)
    with pytest.raises(SceneError) as err:
        load_assignment(folder)
    msg = str(err.value)
    assert f"`{key}" in msg and words in msg and "01.yaml line " in msg, msg


def test_a_file_that_is_no_image_is_named_as_such(tmp_path):
    folder = framework_assignment(tmp_path, scene="textures: {tex: not-an-image.png}\n")
    (folder / "scenes" / "not-an-image.png").write_text("<script>")
    with pytest.raises(SceneError) as err:
        load_assignment(folder)
    assert "not an image Pillow can read" in str(err.value) and "line 2" in str(err.value)


@pytest.mark.parametrize("extra, words", [
    ("rotation_order: yxz\n", "`rotation_order`"), ("uniforms: {shininess: 5}\n", "`uniforms.shininess`"),
    ("cull: all\n", "`cull`"),
])
def test_framework_keys_in_an_assignment_are_validated(tmp_path, extra, words):
    with pytest.raises(SceneError) as err:
        load_assignment(framework_assignment(tmp_path, extra))
    assert words in str(err.value) and "assignment.yaml line 5" in str(err.value)


def test_a_scene_adds_to_the_assignments_constants_and_textures_and_replaces_its_culling(tmp_path):
    folder = framework_assignment(
        tmp_path, "uniforms: {flag: 1, mode: 2}\ntextures: {tex: [1, 1, 1]}\ncull: back\nrotation_order: zyx\n",
        "uniforms: {mode: 3, tint: [0.5, 0.5, 0.5]}\ntextures: {bump: [0, 0, 1]}\ncull: none\n")
    a = load_assignment(folder)
    [s] = a.scenes
    assert s.uniforms == {"flag": 1, "mode": 3, "tint": (0.5, 0.5, 0.5)}
    assert s.textures == {"tex": (1.0, 1.0, 1.0), "bump": (0.0, 0.0, 1.0)}
    assert (s.cull, s.front_face, s.rotation_order) == ("none", "ccw", "zyx")
    assert a.constants == {"flag": 1, "mode": 1, "tint": 3} and a.textured == {"tex", "bump"}
    assert s.uniform_values()["tint"].tolist() == [0.5, 0.5, 0.5]


def _frustum(left, r, b, t, n, f):  # glFrustum, as the later framework's vertex shader builds it
    return np.array([[2 * n / (r - left), 0, (r + left) / (r - left), 0], [0, 2 * n / (t - b), (t + b) / (t - b), 0],
                     [0, 0, -(f + n) / (f - n), -2 * f * n / (f - n)], [0, 0, -1, 0]])


def _look_at(eye, at, up):  # n = normalize(eye - at), u = normalize(up x n), v = n x u
    n = (eye - at) / np.linalg.norm(eye - at)
    u = np.cross(up, n) / np.linalg.norm(np.cross(up, n))
    v = np.cross(n, u)
    m = np.eye(4)
    m[0, :3], m[1, :3], m[2, :3] = u, v, n
    m[:3, 3] = [-u @ eye, -v @ eye, -n @ eye]
    return m


@pytest.mark.parametrize("order", ["xyz", "zyx"])
def test_the_frameworks_parameters_rebuild_the_scenes_own_matrices(tmp_path, order):
    from shadergrade.transforms import rotations_deg

    folder = framework_assignment(
        tmp_path, f"rotation_order: {order}\n",
        "size: [320, 200]\ntransform: {translate: [0.5, -1, 2], rotate_deg: [30, -50, 70], scale: [2, 1, 0.5]}\n"
        "camera: {eye: [1, 2, 5], target: [0, 0.5, 0], up: [0.1, 1, 0], fov_deg: 50, near: 0.5, far: 40}\n")
    [s] = load_assignment(folder).scenes
    v = s.uniform_values()
    model, view, proj = s.matrices_rowmajor()
    assert v["theta"].tolist() == [30, -50, 70] and v["trans"].tolist() == [0.5, -1, 2]
    assert v["scale"].tolist() == [2, 1, 0.5] and v["cameraPosition"][:3] == pytest.approx([1, 2, 5])
    # the framework: translate * Rx * Ry * Rz * scale, from theta in degrees; other code: * Rz * Ry * Rx *
    rx, ry, rz = rotations_deg((30, -50, 70))
    t, sc = np.eye(4), np.diag([2, 1, 0.5, 1])
    t[:3, 3] = [0.5, -1, 2]
    expected = t @ (rx @ ry @ rz if order == "zyx" else rz @ ry @ rx) @ sc
    assert np.allclose(model, expected)
    pieces = [v[k] for k in ("translationMatrix", "rotationXMatrix", "rotationYMatrix", "rotationZMatrix",
                             "scaleMatrix")]
    if order == "zyx":  # the 2021 edition composes tMat * xMat * yMat * zMat * sMat
        assert np.allclose(pieces[0] @ pieces[1] @ pieces[2] @ pieces[3] @ pieces[4], model, atol=1e-6)
    assert np.allclose(_look_at(np.array([1., 2, 5]), v["cLookAt"], v["cUp"]), view, atol=1e-6)
    edges = [float(v[k]) for k in ("left", "right", "bottom", "top", "near", "far")]
    assert edges[0] == pytest.approx(-edges[1]) and edges[1] / edges[3] == pytest.approx(320 / 200)
    assert np.allclose(_frustum(*edges), proj, atol=1e-5)


def test_scenes_that_give_their_matrices_have_no_framework_parameters(tmp_path):
    ident = load_scene(write(tmp_path, "camera: identity\n"))
    assert "cLookAt" not in ident.uniform_values() and "left" not in ident.uniform_values()
    assert "theta" in ident.uniform_values()  # the model transform still comes from `transform:`
    given = load_scene(write(tmp_path, "matrices:\n  model: [1,0,0,0, 0,1,0,0, 0,0,1,0, 5,6,7,1]\n", "m.yaml"))
    assert "theta" not in given.uniform_values() and "translationMatrix" not in given.uniform_values()
    assert "cUp" in given.uniform_values()


def test_a_generic_framework_name_can_be_another_courses_constant(tmp_path):
    folder = framework_assignment(tmp_path, "uniforms: {scale: 2.5}\n")
    [s] = load_assignment(folder).scenes
    assert s.uniform_values()["scale"].tolist() == 2.5


# -- lights (issue 25) ------------------------------------------------------------------------------

LIGHTS_SCENE = """\
lights:
  - {position: [2, 2, 2, 1], color: [1, 0.8, 0.6]}
  - {kind: directional, direction: [0, -1, -0.5], color: [0.3, 0.3, 0.3], ambient: [0, 0, 0]}
  - {position: [0.5, 1, 0, 0]}                          # w = 0: Angel's directional light
  - {kind: spot, position: [0, 0, 3, 1], direction: [0, 0, -1], cutoff_deg: 12.5, outer_cutoff_deg: 17.5,
     attenuation: [1, 0.09, 0.032]}
global_ambient: [0.1, 0.1, 0.1]
"""


def test_a_scene_places_several_lights_of_each_kind(tmp_path):
    scene = load_scene(write(tmp_path, LIGHTS_SCENE))
    assert [light.resolved_kind for light in scene.all_lights] == ["point", "directional", "directional", "spot"]
    assert scene.light == scene.lights[0] and scene.light_slots == 4
    values = scene.uniform_values()
    assert values["lightPosition@2"].tolist() == pytest.approx([0.5 / np.sqrt(1.25), 1 / np.sqrt(1.25), 0, 0])
    assert values["lightDirection@directional0"].tolist()[:3] == pytest.approx([0, -1 / np.sqrt(1.25),
                                                                                -0.5 / np.sqrt(1.25)])
    assert float(values["spotCutoff@spot0"]) == pytest.approx(np.cos(np.radians(12.5)))
    assert float(values["spotOuterCutoff@3"]) == pytest.approx(np.cos(np.radians(17.5)))
    assert float(values["spotCutoffDegrees"]) == 180  # the first light is no spot: OpenGL's 180
    assert values["globalAmbient"].tolist() == pytest.approx([0.1, 0.1, 0.1, 1])


def test_one_point_light_is_the_lectures_and_a_global_ambient_is_not(tmp_path):
    assert load_scene(write(tmp_path, "light: {position: [1, 2, 3, 1]}\n")).light_slots == 0
    assert load_scene(write(tmp_path, "lights: [{position: [1, 2, 3, 1]}]\n")).light_slots == 0
    assert load_scene(write(tmp_path, "global_ambient: [0.1, 0.1, 0.1]\n")).light_slots == 1


@pytest.mark.parametrize("text, words", [
    ("light: {position: [1, 1, 1, 1]}\nlights: [{position: [1, 1, 1, 1]}]\n", "not both"),
    ("lights: [{kind: spot, position: [0, 0, 3, 1], cutoff_deg: 10}]\n", "needs a `direction`"),
    ("lights: [{kind: spot, position: [0, 0, 3, 1], direction: [0, 0, -1], cutoff_deg: 20, outer_cutoff_deg: 15}]\n",
     "wider than `cutoff_deg`"),
    ("lights: [{kind: spot, position: [0, 0, 3, 1], direction: [0, 0, -1], cutoff_deg: 95}]\n", "cutoff_deg"),
    ("lights: [{kind: directional}]\n", "needs a `direction`"),
    ("lights: [{kind: point, position: [1, 1, 1, 0]}]\n", "w = 1"),
    ("lights: [{position: [1, 1, 1, 1], cutoff_deg: 10}]\n", "spot light's"),
    ("lights: [{kind: spot, position: [0, 0, 3, 1], direction: [0, 0, 0], cutoff_deg: 10}]\n", "must not be zero"),
    ("lights: [" + ", ".join(["{position: [1, 1, 1, 1]}"] * 9) + "]\n", "lights"),
])
def test_a_light_that_cannot_be_is_named_with_its_key(tmp_path, text, words):
    with pytest.raises(SceneError) as err:
        load_scene(write(tmp_path, text))
    assert words in str(err.value), str(err.value)
    assert "line" in str(err.value)


@pytest.mark.parametrize("group", ["[model, view]", "[light.position, material.ka]", "[light.color, material.ka]",
                                   "[light.attenuation, material.kd]"])
def test_same_groups_only_fields_one_value_can_stand_for(tmp_path, group):
    """`same:` ties fields of one kind (colours, or coefficients); anything else is a validation
    error naming the key, not a crash when the scenes are checked or probed."""
    folder = edited_phong(tmp_path / "a")
    yaml = folder / "assignment.yaml"
    yaml.write_text(yaml.read_text() + f"same: [{group}]\n")
    with pytest.raises(SceneError) as err:
        load_assignment(folder)
    assert "`same`" in str(err.value) and "one kind a group" in str(err.value), str(err.value)


def test_an_assignment_gets_its_light_count_from_its_scenes(tmp_path):
    folder = edited_phong(tmp_path / "a")
    assert load_assignment(folder).spec.light_slots == 0
    (folder / "scenes" / "99-lights.yaml").write_text(LIGHTS_SCENE)
    assert load_assignment(folder).spec.light_slots == 4
    yaml = folder / "assignment.yaml"
    yaml.write_text(yaml.read_text() + "light_slots: 2\n")
    with pytest.raises(SceneError) as err:
        load_assignment(folder)
    assert "worked out from the scenes" in str(err.value)
