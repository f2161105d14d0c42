"""Meshes: unit normals, outward winding, flat vs smooth, OBJ with and without normals, parsed
OBJ files from the disk cache (no GL)."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from conftest import ROOT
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


def _quads(rows, cols, wrap, wrap_rows=False):
    """The grid's faces by their definition, quad by quad: the order the frames' bytes and the
    meshes' cache keys were made with."""
    width = cols if wrap else cols + 1
    faces = []
    for i in range(rows):
        below = (i + 1) % rows if wrap_rows else i + 1
        for j in range(cols):
            a, b, c, d = i * width + j, i * width + (j + 1) % width, below * width + j, below * width + (j + 1) % width
            faces += [(a, c, b), (b, c, d)]
    return np.array(faces, dtype=np.int64)


@pytest.mark.parametrize("rows, cols", [(2, 3), (24, 48), (5, 17), (1, 4)])
def test_grid_faces_are_the_quads_in_their_order(rows, cols):
    from shadergrade.mesh import _grid_faces, plane, torus, uv_sphere

    for wrap, wrap_rows in [(True, False), (False, False), (True, True)]:
        got = _grid_faces(rows, cols, wrap, wrap_rows)
        assert got.dtype == np.int64 and np.array_equal(got, _quads(rows, cols, wrap, wrap_rows))
    assert np.array_equal(uv_sphere(1.0, cols, rows)[1], _quads(rows, cols, True))
    assert np.array_equal(torus(0.8, 0.3, rows, cols)[1], _quads(rows, cols, True, wrap_rows=True))
    assert np.array_equal(plane(2.0, 2)[1], _quads(4, 4, False))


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


# -- the parsed-OBJ cache (cache/meshes.py): trimesh's import costs a grade 0.25-0.33 s ------------

CUBE = (ROOT / "cases" / "gouraud-diffuse" / "meshes" / "tilted-cube.obj").read_text()


@pytest.fixture
def parses(tmp_path, monkeypatch):
    """The calls of trimesh's parse, with a disk cache of this test's own."""
    from shadergrade import mesh

    monkeypatch.setenv("SHADERGRADE_CACHE", str(tmp_path / "cache"))
    calls: list[Path] = []
    real = mesh._parsed_obj
    monkeypatch.setattr(mesh, "_parsed_obj", lambda path, data: calls.append(path) or real(path, data))
    return calls


def _same(a, b) -> bool:
    return a.key == b.key and all(np.array_equal(x, y) for x, y in
                                  ((a.positions, b.positions), (a.normals, b.normals), (a.uvs, b.uvs)))


@pytest.mark.parametrize("smooth", [False, True])
def test_an_obj_is_parsed_once_then_read_back_from_the_cache_as_it_was(tmp_path, parses, smooth):
    (tmp_path / "m.obj").write_text(CUBE)
    spec = MeshSpec(file="m.obj", smooth=smooth)
    first, again = build_mesh(spec, tmp_path), build_mesh(spec, tmp_path)
    assert len(parses) == 1 and _same(first, again)
    (tmp_path / "n.obj").write_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0.6 0.8\nvn 0 0.6 0.8\nvn 0 0.6 0.8\n"
                                    "vt 0 0\nvt 1 0\nvt 0 1\nf 1/1/1 2/2/2 3/3/3\n")  # its own normals and uvs
    first, again = build_mesh(MeshSpec(file="n.obj"), tmp_path), build_mesh(MeshSpec(file="n.obj"), tmp_path)
    assert len(parses) == 2 and _same(first, again) and np.allclose(again.normals, [0, 0.6, 0.8], atol=1e-5)
    assert again.uvs.any()


def test_an_edited_obj_is_parsed_again(tmp_path, parses):
    (tmp_path / "m.obj").write_text(CUBE)
    before = build_mesh(MeshSpec(file="m.obj"), tmp_path)
    (tmp_path / "m.obj").write_text(CUBE.replace("v -0.021041", "v -0.521041", 1))  # one vertex moved
    after = build_mesh(MeshSpec(file="m.obj"), tmp_path)
    assert len(parses) == 2 and before.key != after.key


def test_a_forged_or_inconsistent_cache_file_is_never_read(tmp_path, parses):
    from shadergrade.cache import meshes
    from shadergrade.cache.store import seal

    (tmp_path / "m.obj").write_text(CUBE)
    spec = MeshSpec(file="m.obj")
    good = build_mesh(spec, tmp_path)
    [stored] = (tmp_path / "cache" / "meshes").iterdir()
    data = bytearray(stored.read_bytes())
    data[100] ^= 1  # unsigned: somebody else's file
    stored.write_bytes(bytes(data))
    assert _same(build_mesh(spec, tmp_path), good) and len(parses) == 2
    k = stored.stem
    verts, faces, normals, uvs = meshes.load(k)  # stored again by the parse
    body = np.array([len(verts), len(faces), 0, 0], "<u4").tobytes() + verts.tobytes() + \
        (faces + len(verts)).tobytes() + uvs.tobytes()  # signed, but faces past the vertices
    stored.write_bytes(seal(k, body))
    assert meshes.load(k) is None
    assert _same(build_mesh(spec, tmp_path), good) and len(parses) == 3


def test_with_the_cache_off_every_obj_is_parsed(tmp_path, parses, monkeypatch):
    monkeypatch.setenv("SHADERGRADE_CACHE", "off")
    (tmp_path / "m.obj").write_text(CUBE)
    assert _same(build_mesh(MeshSpec(file="m.obj"), tmp_path), build_mesh(MeshSpec(file="m.obj"), tmp_path))
    assert len(parses) == 2


def test_the_cache_key_names_trimeshs_version_as_its_metadata_does(tmp_path, monkeypatch):
    """Read from the dist-info beside the package, without importing importlib.metadata (8-26 ms
    a grade with an OBJ mesh); where there is none, or more than one, importlib.metadata answers."""
    import importlib.util
    from importlib import metadata
    from importlib.machinery import ModuleSpec

    from shadergrade.cache import meshes

    installed = metadata.version("trimesh")
    meshes.trimesh_version.cache_clear()
    assert meshes.trimesh_version() == installed
    package = tmp_path / "site" / "trimesh"
    package.mkdir(parents=True)
    spec = ModuleSpec("trimesh", None, is_package=True)
    spec.submodule_search_locations = [str(package)]
    monkeypatch.setattr(importlib.util, "find_spec", lambda name: spec if name == "trimesh" else None)
    try:
        meshes.trimesh_version.cache_clear()
        assert meshes.trimesh_version() == installed  # no dist-info beside it: an editable install
        info = tmp_path / "site" / "trimesh-9.9.9.dist-info"
        info.mkdir()
        (info / "METADATA").write_text("Metadata-Version: 2.1\nName: trimesh\nVersion: 9.9.9\n\nVersion: 1\n")
        meshes.trimesh_version.cache_clear()
        assert meshes.trimesh_version() == "9.9.9"
        (tmp_path / "site" / "trimesh-1.0.dist-info").mkdir()  # two: which one is imported is not told
        meshes.trimesh_version.cache_clear()
        assert meshes.trimesh_version() == installed
    finally:
        meshes.trimesh_version.cache_clear()


@pytest.mark.subprocess
def test_an_obj_meshs_cache_key_imports_no_package_metadata():
    """A fresh process, as a grade is: making an OBJ's key leaves importlib.metadata unimported."""
    code = ("import sys; from shadergrade.cache import meshes; assert meshes.key(b'v 0 0 0') is not None; "
            "print('importlib.metadata' in sys.modules)")
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=ROOT, timeout=120)
    assert proc.returncode == 0 and proc.stdout.strip() == "False", proc.stdout + proc.stderr

