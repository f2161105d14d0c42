"""Meshes as the course framework would build them: vec4 positions and vec3 unit normals per vertex.

Smooth primitives carry their exact surface normals (the limit of averaging the adjacent faces,
without seam artefacts); flat meshes give each triangle its face normal; OBJ files keep their own
normals or get the average of the adjacent face normals, as the lecture describes. Every mesh
also carries texture coordinates, for a student's texture-coordinate attribute (OBJ: its `vt`,
else 0): textures are not graded, but a shader that samples one must still run.
"""

from __future__ import annotations

import hashlib
from pathlib import Path
from typing import Any

import numpy as np

from . import limits
from .errors import SceneError
from .frame import Mesh
from .scene import MeshSpec

MAX_OBJ_BYTES = limits.MAX_OBJ_BYTES


Indexed = tuple[np.ndarray, np.ndarray, np.ndarray | None, np.ndarray]  # vertices, faces, normals (or None), uvs


def _grid_faces(rows: int, cols: int, wrap: bool, wrap_rows: bool = False) -> np.ndarray:
    """Two triangles per quad of a (rows+1) x cols(+1) vertex grid (rows x cols where both wrap,
    a torus), quad by quad, row by row: (a, c, b) and (b, c, d) of the quad whose corners are a, b
    on its row and c, d on the next. Worked out as arrays: a Python loop over the quads cost a
    grade about 2 ms."""
    width = cols if wrap else cols + 1
    i, j = np.arange(rows, dtype=np.int64)[:, None], np.arange(cols, dtype=np.int64)[None, :]
    below = (i + 1) % rows if wrap_rows else i + 1
    a, b = i * width + j, i * width + (j + 1) % width
    c, d = below * width + j, below * width + (j + 1) % width
    return np.stack([a, c, b, b, c, d], axis=-1).reshape(-1, 3)


def uv_sphere(radius: float, segments: int, rings: int) -> Indexed:
    theta = np.linspace(0, np.pi, rings + 1)  # from +y (north pole) down
    phi = np.linspace(0, 2 * np.pi, segments, endpoint=False)
    t, p = np.meshgrid(theta, phi, indexing="ij")
    n = np.stack([np.sin(t) * np.sin(p), np.cos(t), np.sin(t) * np.cos(p)], axis=-1).reshape(-1, 3)
    uv = np.stack([p / (2 * np.pi), 1 - t / np.pi], axis=-1).reshape(-1, 2)
    return n * radius, _grid_faces(rings, segments, wrap=True), n, uv


def icosphere(radius: float, subdivisions: int) -> Indexed:
    g = (1 + 5 ** 0.5) / 2
    v = [(-1, g, 0), (1, g, 0), (-1, -g, 0), (1, -g, 0), (0, -1, g), (0, 1, g), (0, -1, -g), (0, 1, -g),
         (g, 0, -1), (g, 0, 1), (-g, 0, -1), (-g, 0, 1)]
    f = [(0, 11, 5), (0, 5, 1), (0, 1, 7), (0, 7, 10), (0, 10, 11), (1, 5, 9), (5, 11, 4), (11, 10, 2), (10, 7, 6),
         (7, 1, 8), (3, 9, 4), (3, 4, 2), (3, 2, 6), (3, 6, 8), (3, 8, 9), (4, 9, 5), (2, 4, 11), (6, 2, 10),
         (8, 6, 7), (9, 8, 1)]
    verts = [np.array(p, float) / np.linalg.norm(p) for p in v]
    faces = f
    for _ in range(subdivisions):
        cache: dict[tuple[int, int], int] = {}

        def mid(a: int, b: int, cache: dict[tuple[int, int], int] = cache) -> int:
            key = (min(a, b), max(a, b))
            if key not in cache:
                m = verts[a] + verts[b]
                verts.append(m / np.linalg.norm(m))
                cache[key] = len(verts) - 1
            return cache[key]

        new = []
        for a, b, c in faces:
            ab, bc, ca = mid(a, b), mid(b, c), mid(c, a)
            new += [(a, ab, ca), (b, bc, ab), (c, ca, bc), (ab, bc, ca)]
        faces = new
    n = np.array(verts)
    return n * radius, np.array(faces, dtype=np.int64), n, _spherical_uv(n)


def cube(size: float) -> Indexed:
    h = size / 2
    verts: list[np.ndarray] = []
    faces: list[tuple[int, int, int]] = []
    uvs: list[tuple[float, float]] = []
    for axis in range(3):
        for sign in (1, -1):
            n = np.zeros(3)
            n[axis] = sign
            u = np.zeros(3)
            u[(axis + 1) % 3] = 1
            w = np.cross(n, u)
            base = len(verts)
            for du, dw in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
                verts.append(h * (n + du * u + dw * w))
                uvs.append(((du + 1) / 2, (dw + 1) / 2))
            faces += [(base, base + 1, base + 2), (base, base + 2, base + 3)]
    return np.array(verts), np.array(faces, dtype=np.int64), None, np.array(uvs, float)


def _cap(verts: list[Any], faces: list[Any], normals: list[Any], uvs: list[Any], y: float, radius: float,
         phi: np.ndarray, up: bool) -> None:
    centre = len(verts)
    verts.append((0, y, 0))
    normals.append((0, 1 if up else -1, 0))
    uvs.append((0.5, 0.5))
    for p in phi:
        verts.append((radius * np.sin(p), y, radius * np.cos(p)))
        normals.append((0, 1 if up else -1, 0))
        uvs.append((0.5 + 0.5 * np.sin(p), 0.5 + 0.5 * np.cos(p)))
    k = len(phi)
    for j in range(k):
        a, b = centre + 1 + j, centre + 1 + (j + 1) % k
        faces.append((centre, a, b) if up else (centre, b, a))


def cylinder(radius: float, height: float, segments: int, cone: bool = False) -> Indexed:
    phi = np.linspace(0, 2 * np.pi, segments, endpoint=False)
    y0, y1 = -height / 2, height / 2
    verts: list[Any] = []
    normals: list[Any] = []
    faces: list[Any] = []
    uvs: list[Any] = []
    top_r = 0.0 if cone else radius
    slope = radius / height if cone else 0.0  # the side normal leans up on a cone
    for y, r in ((y1, top_r), (y0, radius)):
        for p in phi:
            verts.append((r * np.sin(p), y, r * np.cos(p)))
            uvs.append((p / (2 * np.pi), 1.0 if y == y1 else 0.0))
            n = np.array([np.sin(p), slope, np.cos(p)])
            normals.append(n / np.linalg.norm(n))
    for j in range(segments):
        a, b = j, (j + 1) % segments
        c, d = segments + j, segments + (j + 1) % segments
        faces += [(a, c, d)] if cone else [(a, c, b), (b, c, d)]
    if not cone:
        _cap(verts, faces, normals, uvs, y1, radius, phi, up=True)
    _cap(verts, faces, normals, uvs, y0, radius, phi, up=False)
    return np.array(verts, float), np.array(faces, dtype=np.int64), np.array(normals, float), np.array(uvs, float)


def torus(radius: float, minor: float, segments: int, rings: int) -> Indexed:
    u = np.linspace(0, 2 * np.pi, segments, endpoint=False)  # around the main axis
    v = np.linspace(0, 2 * np.pi, rings, endpoint=False)  # around the tube
    uu, vv = np.meshgrid(u, v, indexing="ij")
    n = np.stack([np.cos(vv) * np.sin(uu), np.sin(vv), np.cos(vv) * np.cos(uu)], -1).reshape(-1, 3)
    centre = np.stack([np.sin(uu), np.zeros_like(uu), np.cos(uu)], -1).reshape(-1, 3) * radius
    faces = _grid_faces(segments, rings, wrap=True, wrap_rows=True)  # rows: segments, columns: rings
    uv = np.stack([uu / (2 * np.pi), vv / (2 * np.pi)], -1).reshape(-1, 2)
    return centre + minor * n, faces, n, uv


def plane(size: float, subdivisions: int) -> Indexed:
    """The xy plane facing +z (towards the default camera), split into 2^k x 2^k quads."""
    k = 2 ** subdivisions
    s = np.linspace(-size / 2, size / 2, k + 1)
    x, y = np.meshgrid(s, s[::-1])
    verts = np.stack([x, y, np.zeros_like(x)], -1).reshape(-1, 3)
    uv = verts[:, :2] / size + 0.5
    return verts, _grid_faces(k, k, wrap=False), np.tile([0.0, 0.0, 1.0], (len(verts), 1)), uv


def _spherical_uv(n: np.ndarray) -> np.ndarray:
    """(u, v) of unit directions: longitude and latitude, for meshes with no mapping of their own."""
    return np.stack([0.5 + np.arctan2(n[:, 0], n[:, 2]) / (2 * np.pi),
                     0.5 + np.arcsin(np.clip(n[:, 1], -1, 1)) / np.pi], axis=-1)


def averaged_normals(verts: np.ndarray, faces: np.ndarray) -> np.ndarray:
    """Per-vertex average of the adjacent (area-weighted) face normals, over coincident positions."""
    _, inverse = np.unique(np.round(verts, 6), axis=0, return_inverse=True)
    inverse = inverse.reshape(-1)
    tri = verts[faces]
    fn = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    acc = np.zeros((inverse.max() + 1, 3))
    for k in range(3):
        np.add.at(acc, inverse[faces[:, k]], fn)
    n = acc[inverse]
    out: np.ndarray = n / np.maximum(np.linalg.norm(n, axis=1, keepdims=True), 1e-12)
    return out


def load_obj(path: Path) -> Indexed:
    """An OBJ file's vertices, faces, normals (None when it has none) and uvs: parsed by trimesh
    once per file content, then read from the disk cache (cache/meshes.py)."""
    if not path.is_file():
        raise SceneError(f"mesh file {path} does not exist")
    if path.stat().st_size > MAX_OBJ_BYTES:
        raise SceneError(f"mesh file {path} is larger than {MAX_OBJ_BYTES // 2**20} MB")
    from .cache import meshes

    try:
        data = path.read_bytes()
    except OSError as exc:
        raise SceneError(f"mesh file {path} cannot be read: {exc.strerror}") from None
    k = meshes.key(data)
    cached = meshes.load(k) if k is not None else None
    if cached is not None:
        return cached
    indexed = _parsed_obj(path, data)
    if k is not None:
        meshes.store(k, indexed)
    return indexed


def _parsed_obj(path: Path, data: bytes) -> Indexed:
    import io

    from trimesh.exchange.obj import load_obj as trimesh_load_obj  # only a mesh new to the cache pays for it

    try:
        parsed = trimesh_load_obj(io.BytesIO(data), maintain_order=True)
    except Exception as exc:  # trimesh raises many types for malformed files
        raise SceneError(f"mesh file {path} cannot be read as OBJ: {exc}") from None
    parts = list(parsed.get("geometry", {}).values()) if "geometry" in parsed else [parsed]
    parts = [p for p in parts if len(p.get("faces", ())) > 0]
    if not parts:
        raise SceneError(f"mesh file {path} has no triangles")
    verts_list: list[np.ndarray] = []
    faces_list: list[np.ndarray] = []
    normals_list: list[np.ndarray | None] = []
    uv_list: list[np.ndarray] = []
    offset = 0
    for part in parts:
        v = np.asarray(part["vertices"], float)
        verts_list.append(v)
        faces_list.append(np.asarray(part["faces"], np.int64) + offset)
        vn = part.get("vertex_normals")
        normals_list.append(None if vn is None or np.shape(vn) != v.shape else np.asarray(vn, float))
        uv = getattr(part.get("visual"), "uv", None)
        has_uv = uv is not None and np.shape(uv) == (len(v), 2)
        uv_list.append(np.asarray(uv, float) if has_uv else np.zeros((len(v), 2)))
        offset += len(v)
    verts, faces = np.concatenate(verts_list), np.concatenate(faces_list)
    has_normals = all(n is not None for n in normals_list)
    normals = np.concatenate([n for n in normals_list if n is not None]) if has_normals else None
    return verts, faces, normals, np.concatenate(uv_list)


def build_mesh(spec: MeshSpec, base_dir: Path = Path(".")) -> Mesh:
    smooth_default = spec.shape not in ("cube", "plane")
    if spec.file is not None:
        verts, faces, normals, uvs = load_obj((base_dir / spec.file).resolve())
    elif spec.shape == "sphere":
        verts, faces, normals, uvs = uv_sphere(spec.radius, spec.segments, spec.rings)
    elif spec.shape == "icosphere":
        verts, faces, normals, uvs = icosphere(spec.radius, spec.subdivisions)
    elif spec.shape == "cube":
        verts, faces, normals, uvs = cube(spec.size)
    elif spec.shape == "cylinder":
        verts, faces, normals, uvs = cylinder(spec.radius, spec.height, spec.segments)
    elif spec.shape == "cone":
        verts, faces, normals, uvs = cylinder(spec.radius, spec.height, spec.segments, cone=True)
    elif spec.shape == "torus":
        verts, faces, normals, uvs = torus(spec.radius, spec.minor_radius, spec.segments, spec.rings)
    else:
        verts, faces, normals, uvs = plane(spec.size, spec.subdivisions)
    smooth = smooth_default if spec.smooth is None else spec.smooth
    tri = verts[faces]  # (t, 3, 3)
    area = np.linalg.norm(np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0]), axis=1)
    keep = area > 1e-12  # degenerate triangles at the poles add nothing
    faces, tri = faces[keep], tri[keep]
    if smooth:
        if normals is None or (spec.file is None and spec.shape in ("cube", "plane") and spec.smooth):
            normals = averaged_normals(verts, faces)
        vn = normals[faces]
    else:
        fn = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
        fn /= np.linalg.norm(fn, axis=1, keepdims=True)
        vn = np.repeat(fn[:, None, :], 3, axis=1)
    pos = np.concatenate([tri.reshape(-1, 3), np.ones((tri.shape[0] * 3, 1))], axis=1)
    vn = vn.reshape(-1, 3)
    vn = vn / np.maximum(np.linalg.norm(vn, axis=1, keepdims=True), 1e-12)
    pos, vn, uv = pos.astype("f4"), vn.astype("f4"), uvs[faces].reshape(-1, 2).astype("f4")
    key = hashlib.sha1(pos.tobytes() + vn.tobytes() + uv.tobytes()).hexdigest()
    return Mesh(pos, vn, key, uv)
