"""Scene and assignment specs: validated YAML (design §4). No GL here.

These pydantic models are the YAML boundary and, frozen, the specs the rest of the pipeline
reads; derived numbers (matrices, uniform values) come from pure functions below.
"""

from __future__ import annotations

from pathlib import Path
from typing import Annotated, Literal

import numpy as np
from pydantic import BaseModel, ConfigDict, Field, field_validator, model_validator

from harness import transforms

Num = Annotated[float, Field(allow_inf_nan=False)]
Vec3 = tuple[Num, Num, Num]
Color = Annotated[list[Num], Field(min_length=3, max_length=4)]


def _rgba(v: list[float], w: float = 1.0) -> tuple[float, float, float, float]:
    return (v[0], v[1], v[2], v[3] if len(v) == 4 else w)


class Spec(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


SHAPES = ("sphere", "icosphere", "cube", "cylinder", "cone", "torus", "plane")


class MeshSpec(Spec):
    shape: Literal["sphere", "icosphere", "cube", "cylinder", "cone", "torus", "plane"] | None = None
    file: str | None = None
    smooth: bool | None = None  # default: smooth for curved shapes and files, flat for cube and plane
    segments: Annotated[int, Field(ge=3, le=512)] = 48  # around the axis
    rings: Annotated[int, Field(ge=2, le=512)] = 24  # pole to pole / along the tube
    subdivisions: Annotated[int, Field(ge=0, le=6)] = 3  # icosphere, plane
    radius: Annotated[float, Field(gt=0)] = 1.0
    height: Annotated[float, Field(gt=0)] = 2.0
    minor_radius: Annotated[float, Field(gt=0)] = 0.35  # torus tube
    size: Annotated[float, Field(gt=0)] = 2.0  # cube edge, plane side

    @model_validator(mode="after")
    def _one_source(self) -> MeshSpec:
        if (self.shape is None) == (self.file is None):
            raise ValueError(f"give exactly one of `shape` ({' | '.join(SHAPES)}) or `file` (an OBJ path)")
        return self


class TransformSpec(Spec):
    translate: Vec3 = (0.0, 0.0, 0.0)
    rotate_deg: Vec3 = (0.0, 0.0, 0.0)
    scale: Vec3 = (1.0, 1.0, 1.0)

    @field_validator("scale")
    @classmethod
    def _nonzero(cls, v: Vec3) -> Vec3:
        if any(abs(c) < 1e-6 for c in v):
            raise ValueError("scale components must be non-zero")
        return v

    def matrix(self) -> np.ndarray:
        return (transforms.translate(self.translate) @ transforms.rotate_xyz_deg(self.rotate_deg)
                @ transforms.scale(self.scale))


class CameraSpec(Spec):
    eye: Vec3 = (0.0, 0.0, 3.0)
    target: Vec3 = (0.0, 0.0, 0.0)
    up: Vec3 = (0.0, 1.0, 0.0)
    fov_deg: Annotated[float, Field(gt=1, lt=179)] = 45.0
    near: Annotated[float, Field(gt=0)] = 0.1
    far: Annotated[float, Field(gt=0)] = 100.0

    @model_validator(mode="after")
    def _sane(self) -> CameraSpec:
        f = np.subtract(self.target, self.eye)
        if np.linalg.norm(f) < 1e-9:
            raise ValueError("`eye` and `target` must differ")
        if np.linalg.norm(np.cross(f, self.up)) < 1e-9:
            raise ValueError("`up` must not be parallel to the viewing direction")
        if self.far <= self.near:
            raise ValueError("`far` must be greater than `near`")
        return self


class MatricesSpec(Spec):
    model: Annotated[list[Num], Field(min_length=16, max_length=16)] | None = None
    view: Annotated[list[Num], Field(min_length=16, max_length=16)] | None = None
    proj: Annotated[list[Num], Field(min_length=16, max_length=16)] | None = None


class LightSpec(Spec):
    position: Color = [2.0, 2.0, 2.0, 1.0]
    color: Color = [1.0, 1.0, 1.0, 1.0]
    ambient: Color = [0.2, 0.2, 0.2, 1.0]
    attenuation: Vec3 = (1.0, 0.0, 0.0)

    @field_validator("attenuation")
    @classmethod
    def _positive(cls, v: Vec3) -> Vec3:
        if min(v) < 0 or v[0] <= 0 and v[1] <= 0 and v[2] <= 0:
            raise ValueError("attenuation (constant, linear, quadratic) must be >= 0 and not all zero")
        return v


class MaterialSpec(Spec):
    ambient: Color = [1.0, 0.0, 0.0, 1.0]
    diffuse: Color = [0.89, 0.0, 0.0, 1.0]
    specular: Color = [1.0, 1.0, 1.0, 1.0]
    shininess: Annotated[float, Field(gt=0, le=10000)] = 32.0
    ka: Annotated[float, Field(ge=0)] = 0.5
    kd: Annotated[float, Field(ge=0)] = 0.7
    ks: Annotated[float, Field(ge=0)] = 1.0


class ToleranceSpec(Spec):
    abs: Annotated[float, Field(ge=0, le=255)] = 4.0
    unit: Literal["u8"] = "u8"


class SceneSpec(Spec):
    id: str
    title: str = ""
    size: tuple[Annotated[int, Field(ge=8, le=2048)], Annotated[int, Field(ge=8, le=2048)]] = (256, 256)
    mesh: MeshSpec = MeshSpec(shape="sphere")
    transform: TransformSpec = TransformSpec()
    camera: CameraSpec | Literal["identity"] = CameraSpec()
    matrices: MatricesSpec | None = None
    light: LightSpec = LightSpec()
    material: MaterialSpec = MaterialSpec()
    background: Vec3 = (0.0, 0.0, 0.0)
    points: Annotated[float, Field(gt=0)] = 10.0
    hidden: bool = False
    tolerance: ToleranceSpec | None = None
    term_checks: bool | None = None  # None: as the assignment says
    notes: str = ""  # for instructors: which mistake this scene is meant to catch
    base_dir: Path = Path(".")  # where the file lives, for relative mesh paths (set by the loader)

    @field_validator("id")
    @classmethod
    def _id(cls, v: str) -> str:
        if not v or not all(c.isalnum() or c in "-_." for c in v):
            raise ValueError("use letters, digits, '-', '_' and '.' only")
        return v

    def matrices_rowmajor(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(model, view, proj)."""
        model = self.transform.matrix()
        if self.camera == "identity":
            view, proj = np.eye(4), np.eye(4)
        else:
            c = self.camera
            view = transforms.look_at(np.array(c.eye), np.array(c.target), np.array(c.up))
            proj = transforms.perspective(c.fov_deg, self.size[0] / self.size[1], c.near, c.far)
        if self.matrices:
            m = self.matrices
            model = transforms.from_column_major(m.model) if m.model else model
            view = transforms.from_column_major(m.view) if m.view else view
            proj = transforms.from_column_major(m.proj) if m.proj else proj
        return model, view, proj

    def uniform_values(self) -> dict[str, np.ndarray]:
        """Canonical value for every role of the contract."""
        model, view, proj = self.matrices_rowmajor()
        mv = view @ model
        eye_world = np.linalg.inv(view) @ np.array([0.0, 0.0, 0.0, 1.0])
        L, M = self.light, self.material
        f = np.float32
        return {
            "modelMatrix": model.astype(f), "viewMatrix": view.astype(f), "projMatrix": proj.astype(f),
            "modelViewMatrix": mv.astype(f), "mvpMatrix": (proj @ mv).astype(f),
            "normalMatrix": transforms.normal_matrix(mv).astype(f),
            "lightPosition": np.array(_rgba(L.position), f), "lightColor": np.array(_rgba(L.color), f),
            "ambientLight": np.array(_rgba(L.ambient), f), "attenuation": np.array(L.attenuation, f),
            "ambientColor": np.array(_rgba(M.ambient), f), "diffuseColor": np.array(_rgba(M.diffuse), f),
            "specularColor": np.array(_rgba(M.specular), f), "shininess": np.array(M.shininess, f),
            "ka": np.array(M.ka, f), "kd": np.array(M.kd, f), "ks": np.array(M.ks, f),
            "cameraPosition": (eye_world / eye_world[3]).astype(f),
        }

    def normal_matrix_is_rigid(self) -> bool:
        """True when model-view normals equal inverse-transpose normals after normalising."""
        model, view, _ = self.matrices_rowmajor()
        a = (view @ model)[:3, :3]
        g = a.T @ a
        return bool(np.allclose(g, np.eye(3) * g[0, 0], atol=1e-6 * max(1.0, g[0, 0])))


# -- assignments -----------------------------------------------------------------------------------

class FilesSpec(Spec):
    vertex: Annotated[list[str], Field(min_length=1)]
    fragment: Annotated[list[str], Field(min_length=1)]


class VariantsSpec(Spec):
    """Which of the lecture's open choices count as correct (design §5). First value = default."""

    clamp_diffuse: Annotated[list[bool], Field(min_length=1)] = [True, False]
    gate_specular: Annotated[list[bool], Field(min_length=1)] = [False, True]
    normal_matrix: Annotated[list[Literal["inverse_transpose", "model_view"]], Field(min_length=1)] = [
        "inverse_transpose", "model_view"]


class CreditSpec(Spec):
    """Case credit from the match fraction: 0 at or below `zero`, 1 at or above `full`, linear between."""

    full: Annotated[float, Field(gt=0, le=1)] = 0.99
    zero: Annotated[float, Field(ge=0, lt=1)] = 0.80
    term_weight: Annotated[float, Field(ge=0, le=1)] = 0.5  # share of a case's points from term checks

    @model_validator(mode="after")
    def _order(self) -> CreditSpec:
        if self.zero >= self.full:
            raise ValueError("`zero` must be below `full`")
        return self


class AssignmentSpec(Spec):
    id: str
    title: str
    model: Literal["phong", "gouraud"]
    diffuse_only: bool = False
    files: FilesSpec
    variants: VariantsSpec = VariantsSpec()
    scenes: str | list[str] = "scenes/*.yaml"
    tolerance: ToleranceSpec = ToleranceSpec()
    credit: CreditSpec = CreditSpec()
    passing_score: Annotated[float, Field(ge=0, le=1)] = 0.6
    term_checks: bool = True
    aliases: dict[str, list[str]] = {}
    case_timeout_s: Annotated[float, Field(gt=0, le=600)] = 20.0
    silhouette_allowance: bool = True

    @property
    def terms(self) -> tuple[str, ...]:
        return ("diffuse",) if self.diffuse_only else ("ambient", "diffuse", "specular")
