"""4x4 matrix maths in numpy (row-major here; transposed only when uploaded to GL)."""

from __future__ import annotations

import math

import numpy as np


def translate(t: tuple[float, float, float]) -> np.ndarray:
    m = np.eye(4)
    m[:3, 3] = t
    return m


def scale(s: tuple[float, float, float]) -> np.ndarray:
    return np.diag([*s, 1.0])


def rotations_deg(r: tuple[float, float, float]) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(Rx, Ry, Rz): right-handed rotations by the three angles, in degrees."""
    ax, ay, az = (math.radians(a) for a in r)
    cx, sx, cy, sy, cz, sz = math.cos(ax), math.sin(ax), math.cos(ay), math.sin(ay), math.cos(az), math.sin(az)
    rx = np.array([[1, 0, 0, 0], [0, cx, -sx, 0], [0, sx, cx, 0], [0, 0, 0, 1]])
    ry = np.array([[cy, 0, sy, 0], [0, 1, 0, 0], [-sy, 0, cy, 0], [0, 0, 0, 1]])
    rz = np.array([[cz, -sz, 0, 0], [sz, cz, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]])
    return rx, ry, rz


def rotate_deg(r: tuple[float, float, float], order: str = "xyz") -> np.ndarray:
    """The rotations applied in `order`, first letter first: "xyz" is R = Rz @ Ry @ Rx (about x
    first), "zyx" is R = Rx @ Ry @ Rz (about z first, as the course's later framework composes)."""
    rx, ry, rz = rotations_deg(r)
    out: np.ndarray = rz @ ry @ rx if order == "xyz" else rx @ ry @ rz
    return out


def rotate_xyz_deg(r: tuple[float, float, float]) -> np.ndarray:
    """Rotate about x, then y, then z (R = Rz @ Ry @ Rx)."""
    return rotate_deg(r, "xyz")


def look_at(eye: np.ndarray, target: np.ndarray, up: np.ndarray) -> np.ndarray:
    """World -> eye: the eye at the origin looking down -z (gluLookAt)."""
    f = target - eye
    f = f / np.linalg.norm(f)
    s = np.cross(f, up)
    s = s / np.linalg.norm(s)
    u = np.cross(s, f)
    m = np.eye(4)
    m[0, :3], m[1, :3], m[2, :3] = s, u, -f
    m[:3, 3] = -m[:3, :3] @ eye
    return m


def frustum_edges(fov_deg: float, aspect: float, near: float) -> tuple[float, float, float, float]:
    """(left, right, bottom, top) at the near plane of the symmetric frustum `perspective` makes."""
    top = near * math.tan(math.radians(fov_deg) / 2)
    return -top * aspect, top * aspect, -top, top


def perspective(fov_deg: float, aspect: float, near: float, far: float) -> np.ndarray:
    f = 1.0 / math.tan(math.radians(fov_deg) / 2)
    m = np.zeros((4, 4))
    m[0, 0], m[1, 1] = f / aspect, f
    m[2, 2], m[2, 3] = (far + near) / (near - far), 2 * far * near / (near - far)
    m[3, 2] = -1.0
    return m


def normal_matrix(model_view: np.ndarray) -> np.ndarray:
    return np.linalg.inv(model_view[:3, :3]).T


def from_column_major(values: tuple[float, ...] | list[float]) -> np.ndarray:
    return np.asarray(values, dtype=float).reshape(4, 4).T
