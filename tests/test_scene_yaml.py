"""Scene and assignment YAML: validated, and every error names file, key and line (no GL)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from conftest import edited_phong
from harness.assignment import load_assignment, load_scene
from harness.errors import SceneError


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
    for name in ("phong", "gouraud", "phong-diffuse", "gouraud-diffuse"):
        a = load_assignment(name)
        assert len(a.scenes) >= 6 and all(s.size == (256, 256) for s in a.scenes)
