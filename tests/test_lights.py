"""Several lights of each kind (issue 25, point 3): hand-ins written in each textbook's style for
several point, directional and spot lights grade as a TA would, graded against the reference's
lights (tests/test_oracle.py checks those against the formulas)."""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest

from conftest import ROOT, copy_submission

# two lights in the lecture's and Angel's scenes, each of its own colour: a point light, and a second
# one that is a directional light from the upper left for Angel's code (w = 0, which it tells
# apart) and a point light for the lecture's; the lecture's get a global ambient as well
TWO_LIGHTS = [
    """\
mesh: {shape: sphere, segments: 48, rings: 24}
camera: {eye: [0, 0, 3]}
lights:
  - {position: [2, 1.5, 2.5, 1], color: [0.9, 0.6, 0.3, 1], ambient: [0.1, 0.05, 0.0, 1]}
  - {position: [-1, 1, 0.5, W], color: [0.2, 0.4, 0.8, 1], ambient: [0.0, 0.05, 0.1, 1]}
material: {shininess: 24}
""",
    """\
mesh: {shape: torus, radius: 0.8, minor_radius: 0.3}
transform: {rotate_deg: [50, 20, 0], scale: [1.2, 0.8, 1.0]}
camera: {eye: [0.5, 0.8, 3], target: [0, 0, 0]}
lights:
  - {position: [-2, -1, 2, 1], color: [0.5, 0.8, 0.4, 1], ambient: [0.05, 0.05, 0.05, 1]}
  - {position: [1, 2, 1, W], color: [0.8, 0.8, 0.8, 1], ambient: [0.0, 0.0, 0.0, 1]}
material: {diffuse: [0.3, 0.6, 0.9, 1], ambient: [0.3, 0.6, 0.9, 1], shininess: 40}
""",
    """\
mesh: {shape: sphere, segments: 32, rings: 16}
camera: {eye: [-0.5, 0.3, 3]}
lights:
  - {position: [0.5, -2, 2, 1], color: [0.7, 0.7, 0.7, 1], ambient: [0.0, 0.0, 0.0, 1]}
  - {position: [2, 2, -1, W], color: [0.9, 0.3, 0.3, 1], ambient: [0.0, 0.0, 0.0, 1]}
material: {shininess: 12, ka: 0.8}
""",
]


def two_lights(tmp_path: Path, shipped: str) -> Path:
    """A shipped assignment's set-up with the scenes above."""
    folder = tmp_path / f"{shipped}-two-lights"
    folder.mkdir()
    text = (ROOT / "cases" / shipped / "assignment.yaml").read_text()
    text = "\n".join(line for line in text.splitlines() if not line.startswith("scenes:"))
    text += "\nscenes: 'scenes/*.yaml'\n"
    (folder / "assignment.yaml").write_text(text)
    (folder / "scenes").mkdir()
    angel = shipped.startswith("angel")
    for i, scene in enumerate(TWO_LIGHTS, 1):
        scene = scene.replace(", W]", ", 0]" if angel else ", 1]")
        if not angel and i == 3:
            scene += "global_ambient: [0.25, 0.25, 0.3]\n"
        (folder / "scenes" / f"0{i}.yaml").write_text(scene)
    return folder


@pytest.mark.parametrize("fixture, shipped, first_light_only", [
    # arrays of products and positions, w = 0 a directional light
    ("angel_phong_two_lights", "angel-phong", ("i < 2", "i < 1")),
    # lightPosition1, lightColor2, ... and a globalAmbient
    ("lecture_phong_numbered_lights", "phong", ("c += one(l2,", "c += 0.0 * one(l2,")),
])
def test_a_two_light_hand_in_gets_full_marks_and_without_its_second_light_fails(fixture, shipped, first_light_only,
                                                                                grade, tmp_path):
    folder = two_lights(tmp_path, shipped)
    result = grade(fixture, folder)
    assert result.errors == () and result.score == 1.0, [(c.id, c.match_fraction, c.why) for c in result.cases]
    assert not result.warnings, result.warnings
    # the same hand-in lit by its first light only
    one = copy_submission(fixture, tmp_path / "one")
    old, new = first_light_only
    changed = 0
    for f in one.iterdir():
        text = f.read_text()
        changed += old in text
        f.write_text(text.replace(old, new))
    assert changed
    dim = grade(one, folder)
    assert dim.score < 0.5 and not dim.passed, [(c.id, c.match_fraction) for c in dim.cases]


def test_an_array_of_products_per_light_binds_each_element_to_its_light(grade, tmp_path):
    result = grade("angel_phong_two_lights", two_lights(tmp_path, "angel-phong"))
    bound = {b.name: b.role for b in result.bindings}
    # an array's binding is named by its first element's role (each element is its light's)
    assert bound["LightPosition"] == "lightPosition" and bound["DiffuseProduct"] == "diffuseProduct"
    assert bound["AmbientProduct"] == "ambientProduct" and bound["SpecularProduct"] == "specularProduct"


def test_the_numbered_lights_bind_to_the_scenes_first_and_second_light(grade, tmp_path):
    result = grade("lecture_phong_numbered_lights", two_lights(tmp_path, "phong"))
    bound = {b.role: b.name for b in result.bindings}
    assert bound["lightPosition"] == "lightPosition1" and bound["lightPosition@1"] == "lightPosition2"
    assert bound["lightColor@1"] == "lightColor2" and bound["ambientLight@1"] == "ambientLight2"
    assert bound["globalAmbient"] == "globalAmbient"


@pytest.mark.parametrize("fixture, worst, below", [
    # the flashlight with the previous chapter's hard edge: the scene the flashlight lights from
    # the side, where its soft edge is widest, loses the most
    ("learnopengl_multiple_lights_hard_spot", "02-sphere-flashlight-off-centre", 0.5),
    # pointLights[0] read four times: every scene with four point lights
    ("learnopengl_multiple_lights_first_point_only", "01-sphere-every-light", 0.1),
    # the sun's direction taken as the way towards it: the scene the sun lights most
    ("learnopengl_multiple_lights_sun_not_negated", "03-torus-sun-from-the-side", 0.2),
])
def test_a_mistake_with_one_of_several_lights_fails_where_that_light_shows(fixture, worst, below, grade):
    result = grade(fixture, "learnopengl-multiple-lights")
    assert result.errors == () and not result.passed and result.score < 0.5
    by_id = {c.id: c for c in result.cases}
    assert by_id[worst].points / by_id[worst].max_points < below, by_id[worst]
    assert by_id[worst].status.label in ("fail", "partial")


def test_the_chapters_lighting_maps_are_the_scenes_material_colours_in_every_render(grade):
    """The diffuse and specular maps get a 1x1 texture of the material's colours, the term checks'
    renders theirs (the ambient term's diffuse map is the ambient colour): the chapter's own
    code earns every term's credit."""
    result = grade("learnopengl_multiple_lights", "learnopengl-multiple-lights")
    assert result.score == 1.0, [(c.id, c.why) for c in result.cases]
    assert all(t.present and t.credit == 1.0 for c in result.cases for t in c.terms if t.exercised), \
        [(c.id, [(t.term, t.match_fraction) for t in c.terms]) for c in result.cases]
    assert not [w for w in result.warnings if "sampler" in w.message], result.warnings


def test_a_map_for_two_colours_needs_them_equal_in_every_scene(tmp_path):
    from shadergrade.assignment import load_assignment
    from shadergrade.errors import SceneError

    folder = tmp_path / "a"
    shutil.copytree(ROOT / "cases" / "learnopengl-multiple-lights", folder)
    scene = folder / "scenes" / "05-cube-flat-faces.yaml"
    text = scene.read_text()
    scene.write_text(text.replace("material: {ambient: [0.75, 0.6, 0.4, 1]", "material: {ambient: [0.1, 0.6, 0.4, 1]"))
    with pytest.raises(SceneError) as err:
        load_assignment(folder)
    assert "05-cube-flat-faces.yaml" in str(err.value) and "material.diffuse" in str(err.value)
