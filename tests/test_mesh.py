"""Meshes: unit normals, outward winding, flat vs smooth, OBJ with and without normals (no GL)."""

from __future__ import annotations

import numpy as np
import pytest

from shadergrade.errors import SceneError
from shadergrade.mesh import build_mesh
from shadergrade.scene import MeshSpec


@pytest.mark.parametrize("shape", ["sphere", "icosphere", "cube", "cylinder", "cone", "torus", "plane"])
def test_every_shape_has_unit_normals_and_outward_counter_clockwise_faces(shape):
    m = build_mesh(MeshSpec(shape=shape))
    assert m.positions.shape[1] == 4 and np.all(m.positions[:, 3] == 1)
    assert np.allclose(np.linalg.norm(m.normals, axis=1), 1, atol=1e-5)
    tri = m.positions[:, :3].reshape(-1, 3, 3)
    face = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    assert np.all(np.sum(face * m.normals.reshape(-1, 3, 3).mean(1), axis=1) > 0)


def test_resolution_is_chosen_by_the_scene():
    assert build_mesh(MeshSpec(shape="sphere", segments=8, rings=4)).triangles < \
        build_mesh(MeshSpec(shape="sphere", segments=32, rings=16)).triangles
    assert build_mesh(MeshSpec(shape="icosphere", subdivisions=0)).triangles == 20
    assert build_mesh(MeshSpec(shape="plane", subdivisions=2)).triangles == 32


def test_smooth_sphere_normals_are_radial_and_flat_ones_are_face_normals():
    smooth = build_mesh(MeshSpec(shape="sphere"))
    assert np.allclose(smooth.normals, smooth.positions[:, :3], atol=1e-5)
    flat = build_mesh(MeshSpec(shape="sphere", smooth=False)).normals.reshape(-1, 3, 3)
    assert np.allclose(flat[:, 0], flat[:, 1]) and np.allclose(flat[:, 0], flat[:, 2])


def test_cube_is_flat_with_axis_normals():
    n = build_mesh(MeshSpec(shape="cube")).normals
    assert sorted(map(tuple, np.unique(np.round(n), axis=0))) == sorted(
        [(1, 0, 0), (-1, 0, 0), (0, 1, 0), (0, -1, 0), (0, 0, 1), (0, 0, -1)])


def test_obj_without_normals_gets_averaged_face_normals(tmp_path):
    # a tetrahedron: each vertex normal is the average of its three face normals
    obj = tmp_path / "t.obj"
    obj.write_text("v 1 1 1\nv -1 -1 1\nv -1 1 -1\nv 1 -1 -1\nf 1 2 4\nf 1 4 3\nf 1 3 2\nf 2 3 4\n")
    m = build_mesh(MeshSpec(file="t.obj"), tmp_path)
    assert m.triangles == 4
    top = m.normals[np.all(np.isclose(m.positions[:, :3], [1, 1, 1]), axis=1)]
    assert np.allclose(top, np.array([1, 1, 1]) / np.sqrt(3), atol=1e-5)


def test_obj_normals_in_the_file_are_kept(tmp_path):
    obj = tmp_path / "q.obj"
    obj.write_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0.6 0.8\nvn 0 0.6 0.8\nvn 0 0.6 0.8\nf 1//1 2//2 3//3\n")
    m = build_mesh(MeshSpec(file="q.obj"), tmp_path)
    assert np.allclose(m.normals, [0, 0.6, 0.8], atol=1e-5)


def test_missing_or_broken_obj_is_a_scene_error(tmp_path):
    with pytest.raises(SceneError, match="does not exist"):
        build_mesh(MeshSpec(file="nope.obj"), tmp_path)
    (tmp_path / "bad.obj").write_text("this is not an obj file\n")
    with pytest.raises(SceneError):
        build_mesh(MeshSpec(file="bad.obj"), tmp_path)
