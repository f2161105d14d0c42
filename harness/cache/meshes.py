"""Parsed OBJ files kept as signed arrays (cache/store.py), so that a grade of a scene with an OBJ
mesh skips trimesh: importing it costs 0.25-0.33 s on these machines, reading the arrays back
well under a millisecond for a small mesh.

The key hashes the file's bytes, trimesh's version (its parser decides the arrays) and
shadergrade's code, so an edited mesh, another trimesh or another shadergrade parses afresh. A
file that is signed but does not hold consistent arrays is never trusted.
"""

from __future__ import annotations

import hashlib
import importlib.util
from functools import cache
from pathlib import Path

import numpy as np

from .. import limits
from . import validated
from .store import cache_dir, read, seal, unseal, write

_VERSION = "1"  # the file format
_HEAD = 4 * 4  # vertices, faces, flags, reserved (little-endian u32)
_NORMALS = 1  # flag: the file has its own vertex normals
MAX_BYTES = 16 * limits.MAX_OBJ_BYTES  # what an OBJ within its cap can parse to

Indexed = tuple[np.ndarray, np.ndarray, np.ndarray | None, np.ndarray]  # as mesh.Indexed


def key(data: bytes) -> str | None:
    """The key of an OBJ file's bytes as this shadergrade and this trimesh parse them (mesh.py's
    own code is part of validated.key's stamp); None when either cannot be told (no caching)."""
    version = trimesh_version()
    if version is None:
        return None
    return validated.key((), known=f"mesh {_VERSION}\n{version}\n{hashlib.sha256(data).hexdigest()}")


@cache
def trimesh_version() -> str | None:
    """The installed trimesh's version, as importlib.metadata tells it, without importing either
    (importlib.metadata costs a grade 8-26 ms): the `Version:` of the one `trimesh-*.dist-info`
    beside the package, as pip installs it; else importlib.metadata's answer. None: no trimesh."""
    spec = importlib.util.find_spec("trimesh")
    if spec is None or not spec.submodule_search_locations:
        return None
    found = list(Path(next(iter(spec.submodule_search_locations))).parent.glob("trimesh-*.dist-info"))
    if len(found) == 1:
        try:
            head = (found[0] / "METADATA").read_text(encoding="utf-8", errors="replace")[:4096]
        except OSError:
            head = ""
        version = next((line[len("Version:"):].strip() for line in head.splitlines() if line.startswith("Version:")),
                       None)
        if version:
            return version
    from importlib import metadata  # an editable or unusual install

    try:
        return metadata.version("trimesh")
    except metadata.PackageNotFoundError:
        return None


def load(k: str) -> Indexed | None:
    """The arrays stored under `k`: vertices (v, 3) float64, faces (f, 3) int64, normals (v, 3)
    or None, uvs (v, 2); None when absent, damaged, forged or inconsistent."""
    d = cache_dir("meshes")
    if d is None:
        return None
    got = read(d / f"{k}.mesh", MAX_BYTES)
    body = unseal(k, got[0]) if got is not None else None
    if body is None or len(body) < _HEAD:
        return None
    nv, nf, flags, _ = (int(x) for x in np.frombuffer(body, dtype="<u4", count=4))
    normals = bool(flags & _NORMALS)
    if flags & ~_NORMALS or len(body) != _HEAD + 8 * (nv * (3 + 3 * normals + 2) + 3 * nf):
        return None
    parts, offset = [], _HEAD
    for dtype, rows, cols in (("<f8", nv, 3), ("<i8", nf, 3), ("<f8", nv * normals, 3), ("<f8", nv, 2)):
        parts.append(np.frombuffer(body, dtype=dtype, count=rows * cols, offset=offset).reshape(rows, cols))
        offset += 8 * rows * cols
    verts, faces, vn, uvs = parts
    if nf == 0 or faces.min() < 0 or faces.max() >= nv:
        return None
    return verts, faces, vn if normals else None, uvs


def store(k: str, mesh: Indexed) -> None:
    d = cache_dir("meshes")
    if d is None:
        return
    verts, faces, vn, uvs = mesh
    head = np.array([len(verts), len(faces), _NORMALS if vn is not None else 0, 0], "<u4").tobytes()
    arrays = [np.asarray(verts, "<f8"), np.asarray(faces, "<i8"), *([np.asarray(vn, "<f8")] if vn is not None else []),
              np.asarray(uvs, "<f8")]
    write(d / f"{k}.mesh", seal(k, head + b"".join(np.ascontiguousarray(a).tobytes() for a in arrays)))
