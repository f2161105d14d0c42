"""Scene and assignment specs: frozen dataclasses, no GL, no pydantic.

The constraints live in the annotations (annotated_types, which pydantic reads). pydantic itself
is imported only at the YAML boundary (yamlfile.py), which validates these very classes; a
validated assignment is cached (assignment.py), so an ordinary grade never pays for pydantic.
Checks that span several fields are in `__post_init__`; their ValueError becomes a
validation error naming the key.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass, field, fields, replace
from functools import cached_property
from pathlib import Path
from typing import Annotated, Any, Literal

import numpy as np
from annotated_types import Ge, Gt, Le, Len, Lt

from . import limits, transforms
from .frame import TOLERANCE
from .roles import DERIVED, LIGHT_ROLES, base_role, slot_key

Vec3 = tuple[float, float, float]
Color = Annotated[tuple[float, ...], Len(3, 4)]
Matrix = Annotated[tuple[float, ...], Len(16, 16)]
Names = Annotated[tuple[str, ...], Len(1)]
FORBID = {"extra": "forbid"}  # pydantic: an unknown key is an error (a typo), not ignored
# What a framework sets besides the roles: constants (`uniforms:`), textures, GL state
UniformValue = bool | int | float | Annotated[tuple[float, ...], Len(2, 16)]
TextureValue = Color | str  # a colour (RGB or RGBA, 0..1) or an image file
Cull = Literal["none", "back", "front"]
FrontFace = Literal["ccw", "cw"]
RotationOrder = Literal["xyz", "zyx"]  # which axis the model transform rotates about first
Space = Literal["world", "eye"]
MapRole = Literal["ambientColor", "diffuseColor", "specularColor"]  # what a lighting map may stand for
_IDENTIFIER = re.compile(r"[A-Za-z_][A-Za-z0-9_]*")
# a sampler as the driver names it: `tex`, and a struct's (`material.diffuse`, LearnOpenGL's lighting maps)
_SAMPLER = re.compile(r"[A-Za-z_]\w*(?:\[\d+\])?(?:\.[A-Za-z_]\w*)?")


def _rgba(v: tuple[float, ...], w: float = 1.0) -> tuple[float, float, float, float]:
    return (v[0], v[1], v[2], v[3] if len(v) == 4 else w)


def _finite(obj: Any) -> None:
    """No NaN or Inf anywhere in a spec (YAML spells them .nan and .inf)."""
    for f in fields(obj):
        value = getattr(obj, f.name)
        values = value if isinstance(value, tuple) else (value,)
        if any(isinstance(v, float) and not math.isfinite(v) for v in values):
            raise ValueError(f"`{f.name}` must be a finite number")


def check_uniforms(uniforms: dict[str, Any] | None) -> None:
    for name, value in (uniforms or {}).items():
        if not _IDENTIFIER.fullmatch(name) or name.startswith("gl_"):
            raise ValueError(f"`uniforms`: `{name}` is not a GLSL uniform name")
        values = value if isinstance(value, tuple) else (value,)
        if len(values) not in (1, 2, 3, 4, 9, 16):
            raise ValueError(f"`uniforms.{name}`: give one number, a vector of 2-4 or a matrix of 9 or 16 "
                             "(column-major)")
        if any(isinstance(v, float) and not math.isfinite(v) for v in values):
            raise ValueError(f"`uniforms.{name}` must be finite")


def check_textures(textures: dict[str, Any] | None) -> None:
    for name, value in (textures or {}).items():
        if not _SAMPLER.fullmatch(name):
            raise ValueError(f"`textures`: `{name}` is not a GLSL sampler name (`tex`, or a struct's: "
                             "`material.diffuse`)")
        if isinstance(value, str):
            if not value.strip():
                raise ValueError(f"`textures.{name}`: give a colour [r, g, b] or an image file")
        elif not all(math.isfinite(c) and 0 <= c <= 1 for c in value):
            raise ValueError(f"`textures.{name}`: colour components must be between 0 and 1")


# What a scene can vary, for mutation analysis's probes (quality/probes.py) and an assignment's `fixed:`:
# field -> the group a probe of what is fixed varies together (ka without an ambient light shows nothing)
PROBE_FIELDS = {
    "light.position": "light position", "light.color": "light colour", "light.specular": "specular light",
    "light.ambient": "ambient",
    "material.ambient": "ambient", "material.ka": "ambient", "material.diffuse": "diffuse",
    "material.kd": "diffuse", "material.specular": "specular", "material.ks": "specular",
    "material.shininess": "shininess", "light.attenuation": "attenuation", "model": "model transform",
    "view": "camera",
}
# field -> the roles whose values it gives (what a term check must not zero where the field is
# held: a framework that fixes kd = ks = 1 lets a program read either for the other)
FIELD_ROLES = {
    "light.color": ("lightColor",), "light.specular": ("lightSpecular",), "light.ambient": ("ambientLight",),
    "material.ambient": ("ambientColor",), "material.ka": ("ka",), "material.diffuse": ("diffuseColor",),
    "material.kd": ("kd",), "material.specular": ("specularColor",), "material.ks": ("ks",),
    "material.shininess": ("shininess",),
}
# what `same:` may group: fields of one kind, which one value can stand for
_COLOURS = {"light.color", "light.specular", "light.ambient", "material.ambient", "material.diffuse",
            "material.specular"}
_NUMBERS = {"material.ka", "material.kd", "material.ks", "material.shininess"}
SHAPES = ("sphere", "icosphere", "cube", "cylinder", "cone", "torus", "plane")
MAX_TRIANGLES = limits.MAX_TRIANGLES
MAX_POINTS = limits.MAX_SCENE_POINTS
MAX_LIGHTS = limits.MAX_LIGHTS


@dataclass(frozen=True)
class MeshSpec:
    __pydantic_config__ = FORBID
    shape: Literal["sphere", "icosphere", "cube", "cylinder", "cone", "torus", "plane"] | None = None
    file: str | None = None
    smooth: bool | None = None  # default: smooth for curved shapes and files, flat for cube and plane
    segments: Annotated[int, Ge(3), Le(512)] = 48  # around the axis
    rings: Annotated[int, Ge(2), Le(512)] = 24  # pole to pole / around the tube
    subdivisions: Annotated[int, Ge(0), Le(6)] = 3  # icosphere, plane
    radius: Annotated[float, Gt(0)] = 1.0
    height: Annotated[float, Gt(0)] = 2.0
    minor_radius: Annotated[float, Gt(0)] = 0.35  # torus tube
    size: Annotated[float, Gt(0)] = 2.0  # cube edge, plane side

    def __post_init__(self) -> None:
        if (self.shape is None) == (self.file is None):
            raise ValueError(f"give exactly one of `shape` ({' | '.join(SHAPES)}) or `file` (an OBJ path)")
        _finite(self)
        n = self.triangles()
        if n > MAX_TRIANGLES:
            raise ValueError(f"{n:,} triangles; at most {MAX_TRIANGLES:,}, which is plenty to show any lighting "
                             "(use fewer segments, rings or subdivisions)")

    def triangles(self) -> int:
        """How many triangles the shape has (0 for a file: counted when the file is checked)."""
        seg, rings, sub = self.segments, self.rings, self.subdivisions
        counts: dict[str, int] = {"sphere": 2 * seg * rings, "icosphere": 20 * 4 ** sub, "cube": 12,
                                  "cylinder": 4 * seg, "cone": 2 * seg, "torus": 2 * seg * rings, "plane": 2 * 4 ** sub}
        return counts.get(self.shape or "", 0)


@dataclass(frozen=True)
class TransformSpec:
    __pydantic_config__ = FORBID
    translate: Vec3 = (0.0, 0.0, 0.0)
    rotate_deg: Vec3 = (0.0, 0.0, 0.0)
    scale: Vec3 = (1.0, 1.0, 1.0)

    def __post_init__(self) -> None:
        _finite(self)
        if any(abs(c) < 1e-6 for c in self.scale):
            raise ValueError("`scale` components must be non-zero")

    def matrix(self, rotation_order: str = "xyz") -> np.ndarray:
        m: np.ndarray = (transforms.translate(self.translate) @ transforms.rotate_deg(self.rotate_deg, rotation_order)
                         @ transforms.scale(self.scale))
        return m


@dataclass(frozen=True)
class CameraSpec:
    __pydantic_config__ = FORBID
    eye: Vec3 = (0.0, 0.0, 3.0)
    target: Vec3 = (0.0, 0.0, 0.0)
    up: Vec3 = (0.0, 1.0, 0.0)
    fov_deg: Annotated[float, Gt(1), Lt(179)] = 45.0
    near: Annotated[float, Gt(0)] = 0.1
    far: Annotated[float, Gt(0)] = 100.0

    def __post_init__(self) -> None:
        _finite(self)
        f = np.subtract(self.target, self.eye)
        if np.linalg.norm(f) < 1e-9:
            raise ValueError("`eye` and `target` must differ")
        if np.linalg.norm(np.cross(f, self.up)) < 1e-9:
            raise ValueError("`up` must not be parallel to the viewing direction")
        if self.far <= self.near:
            raise ValueError("`far` must be greater than `near`")


@dataclass(frozen=True)
class MatricesSpec:
    __pydantic_config__ = FORBID
    model: Matrix | None = None  # 16 floats, column-major (as GL stores them)
    view: Matrix | None = None
    proj: Matrix | None = None

    def __post_init__(self) -> None:
        _finite(self)


LightKind = Literal["point", "directional", "spot"]


@dataclass(frozen=True)
class LightSpec:
    """One light. A point light shines from `position`; a directional one along `direction` (or, as
    Angel's code has it, from a `position` with w = 0, the direction towards it); a spot light is a
    point light with an axis (`direction`) and a cut-off: hard (`cutoff_deg`, OpenGL's and Angel's,
    with `spot_exponent` for the fall-off towards it) or soft between `cutoff_deg` and
    `outer_cutoff_deg` (LearnOpenGL's)."""

    __pydantic_config__ = FORBID
    kind: LightKind | None = None  # None: directional where position's w is 0, otherwise point
    position: Color = (2.0, 2.0, 2.0, 1.0)
    direction: Vec3 | None = None  # world space: where a directional light's rays go, a spot light's axis
    color: Color = (1.0, 1.0, 1.0, 1.0)
    ambient: Color = (0.2, 0.2, 0.2, 1.0)
    specular: Color | None = None  # I_s apart from I_d (LearnOpenGL's light.specular); None: `color`
    attenuation: Vec3 = (1.0, 0.0, 0.0)
    cutoff_deg: Annotated[float, Gt(0), Le(90)] | None = None  # spot: the half-angle of the cone
    outer_cutoff_deg: Annotated[float, Gt(0), Le(90)] | None = None  # spot: where a soft edge reaches 0
    spot_exponent: Annotated[float, Ge(0), Le(1000)] = 0.0  # spot: (cos angle)^e inside the cone

    def __post_init__(self) -> None:
        _finite(self)
        if min(self.attenuation) < 0 or max(self.attenuation) <= 0:
            raise ValueError("`attenuation` (constant, linear, quadratic) must be >= 0 and not all zero")
        kind = self.resolved_kind
        if self.direction is not None and float(np.linalg.norm(self.direction)) < 1e-9:
            raise ValueError("`direction` must not be zero")
        if kind == "directional" and self.direction is None and (
                len(self.position) < 4 or self.position[3] != 0 or float(np.linalg.norm(self.position[:3])) < 1e-9):
            raise ValueError("a directional light needs a `direction` (where its rays go), or a position with w = 0 "
                             "(the direction towards it)")
        if kind == "point" and len(self.position) == 4 and self.position[3] == 0:
            raise ValueError("a point light's position has w = 1 (w = 0 is a directional light: `kind: directional`)")
        if kind == "spot":
            if self.direction is None or self.cutoff_deg is None:
                raise ValueError("a spot light needs a `direction` (its axis) and a `cutoff_deg`")
            if self.outer_cutoff_deg is not None and self.outer_cutoff_deg <= self.cutoff_deg:
                raise ValueError("`outer_cutoff_deg` must be wider than `cutoff_deg` (the soft edge lies outside it)")
        elif self.cutoff_deg is not None or self.outer_cutoff_deg is not None or self.spot_exponent:
            raise ValueError("`cutoff_deg`, `outer_cutoff_deg` and `spot_exponent` are a spot light's "
                             "(`kind: spot`)")

    @property
    def resolved_kind(self) -> LightKind:
        if self.kind is not None:
            return self.kind
        return "directional" if len(self.position) == 4 and self.position[3] == 0 else "point"

    @property
    def towards(self) -> tuple[float, float, float]:
        """A directional light's direction towards it (world space), normalised."""
        d = -np.asarray(self.direction, float) if self.direction is not None else np.asarray(self.position[:3], float)
        u = d / np.linalg.norm(d)
        return (float(u[0]), float(u[1]), float(u[2]))

    @property
    def classic(self) -> bool:
        """The lecture's light: a point light (what the single-light reference computes)."""
        return self.resolved_kind == "point"


def light_values(light: LightSpec, view: np.ndarray, space: str) -> dict[str, np.ndarray]:
    """One light's value of each light role (roles.LIGHT_ROLES but the products), in the space the
    framework sends it: position and direction as 4 numbers (w = 1 and 0), the cone as cosines and
    degrees, OpenGL's 180 degrees (cosine -1) for a light that is no spot."""
    f = np.float32
    kind = light.resolved_kind
    if kind == "directional":
        position = np.array((*light.towards, 0.0))
        axis = -position
    else:
        position = np.array(_rgba(light.position), np.float64)
        axis = np.array((*(light.direction or (0.0, 0.0, -1.0)), 0.0))
        axis[:3] /= np.linalg.norm(axis[:3])
    if space == "eye":
        position, axis = view @ position, view @ axis
    spot = kind == "spot" and light.cutoff_deg is not None
    cutoff = float(light.cutoff_deg) if spot and light.cutoff_deg is not None else 180.0
    outer = float(light.outer_cutoff_deg or cutoff) if spot else 180.0
    c = light.attenuation
    return {
        "lightPosition": position.astype(f), "lightDirection": axis.astype(f),
        "lightColor": np.array(_rgba(light.color), f),
        "lightSpecular": np.array(_rgba(light.specular or light.color), f),
        "ambientLight": np.array(_rgba(light.ambient), f), "attenuation": np.array(c, f),
        "attenuationConstant": np.array(c[0], f), "attenuationLinear": np.array(c[1], f),
        "attenuationQuadratic": np.array(c[2], f),
        "spotCutoff": np.array(math.cos(math.radians(cutoff)), f),
        "spotOuterCutoff": np.array(math.cos(math.radians(outer)), f),
        "spotCutoffDegrees": np.array(cutoff, f), "spotExponent": np.array(light.spot_exponent, f),
    }


# what a light slot the scene has no light for reads (a framework's unused array element): black,
# with a cone whose edge is no division by zero for a spot light's code (cutOff - outerCutOff)
OFF_LIGHT = LightSpec(kind="spot", direction=(0.0, 0.0, -1.0), cutoff_deg=12.5, outer_cutoff_deg=17.5,
                      color=(0.0, 0.0, 0.0, 1.0), ambient=(0.0, 0.0, 0.0, 1.0), specular=(0.0, 0.0, 0.0, 1.0))
OFF_VALUES = light_values(OFF_LIGHT, np.eye(4), "world")
for _v in OFF_VALUES.values():
    _v.flags.writeable = False


def has_value(values: dict[str, np.ndarray], key: str) -> bool:
    """Whether a scene gives a role a value: its own, a light's that is off, or one made of those
    (Angel's products)."""
    role = base_role(key)
    if role in DERIVED:
        return all(has_value(values, r) for r in DERIVED[role] if r not in LIGHT_ROLES)
    return key in values or ("@" in key and role in OFF_VALUES)


def value_of(values: dict[str, np.ndarray], key: str) -> np.ndarray:
    """A role's value for one light slot or none; a slot without a light is a light that is off."""
    v = values.get(key)
    if v is None and "@" in key and base_role(key) in OFF_VALUES:
        return OFF_VALUES[base_role(key)]
    if v is None:
        raise KeyError(key)
    return v


@dataclass(frozen=True)
class MaterialSpec:
    __pydantic_config__ = FORBID
    ambient: Color = (1.0, 0.0, 0.0, 1.0)
    diffuse: Color = (0.89, 0.0, 0.0, 1.0)
    specular: Color = (1.0, 1.0, 1.0, 1.0)
    shininess: Annotated[float, Gt(0), Le(10000)] = 32.0
    ka: Annotated[float, Ge(0)] = 0.5
    kd: Annotated[float, Ge(0)] = 0.7
    ks: Annotated[float, Ge(0)] = 1.0

    def __post_init__(self) -> None:
        _finite(self)


@dataclass(frozen=True)
class ToleranceSpec:
    __pydantic_config__ = FORBID
    abs: Annotated[float, Ge(0), Le(255)] = TOLERANCE
    unit: Literal["u8"] = "u8"


Size = Annotated[int, Ge(8), Le(2048)]


@dataclass(frozen=True)
class SceneSpec:
    __pydantic_config__ = FORBID
    id: str
    title: str = ""
    size: tuple[Size, Size] = (256, 256)
    mesh: MeshSpec = field(default_factory=lambda: MeshSpec(shape="sphere"))
    transform: TransformSpec = field(default_factory=TransformSpec)
    camera: CameraSpec | Literal["identity"] = field(default_factory=CameraSpec)
    matrices: MatricesSpec | None = None
    light: LightSpec = field(default_factory=LightSpec)  # the first light (of `lights`, where given)
    lights: Annotated[tuple[LightSpec, ...], Len(0, MAX_LIGHTS)] = ()  # all of them; (): `light` alone
    global_ambient: Color | None = None  # I_ga, lit by no light (OpenGL's light model ambient): ka Oa I_ga
    material: MaterialSpec = field(default_factory=MaterialSpec)
    background: Vec3 = (0.0, 0.0, 0.0)
    points: Annotated[float, Gt(0), Le(MAX_POINTS)] = 10.0
    hidden: bool = False
    tolerance: ToleranceSpec | None = None
    term_checks: bool | None = None  # None: as the assignment says
    notes: str = ""  # for instructors: which mistake this scene is meant to catch
    # What the framework sets besides the roles; None: as the assignment says (filled in by the loader)
    uniforms: dict[str, UniformValue] | None = None  # constants by exact name: modes, flags
    textures: dict[str, TextureValue] | None = None  # sampler -> colour or image file
    cull: Cull | None = None
    front_face: FrontFace | None = None
    rotation_order: RotationOrder = "xyz"  # the assignment's (set by the loader)
    light_space: Space = "world"  # the space of the light position sent: the assignment's (set by the loader)
    lighting_space: Space = "eye"  # where the normal matrix takes normals: the assignment's (set by the loader)
    base_dir: Path = Path(".")  # where the file lives, for relative mesh paths (set by the loader)

    def __post_init__(self) -> None:
        if not self.id or not all(c.isalnum() or c in "-_." for c in self.id):
            raise ValueError("`id`: use letters, digits, '-', '_' and '.' only")
        _finite(self)
        check_uniforms(self.uniforms)
        check_textures(self.textures)
        if self.lights:  # `light` is the first of them: made so, or changed (replace(scene, light=...))
            if self.light == LightSpec() and self.lights[0] != self.light:
                object.__setattr__(self, "light", self.lights[0])
            elif self.light != self.lights[0]:
                object.__setattr__(self, "lights", (self.light, *self.lights[1:]))

    @property
    def all_lights(self) -> tuple[LightSpec, ...]:
        return self.lights or (self.light,)

    @property
    def light_slots(self) -> int:
        """How many lights the reference must light with: 0 for the lecture's one point light and no
        global ambient (its own single-light code), otherwise how many the scene has."""
        lights = self.all_lights
        if len(lights) == 1 and lights[0].classic and self.global_ambient is None:
            return 0
        return len(lights)

    def __hash__(self) -> int:  # the dict fields are not hashable; what renders is
        return hash((self.render_key, str(self.base_dir)))

    @cached_property
    def render_key(self) -> str:
        """Everything that changes the rendered pixels, and nothing else (for caches)."""
        return repr(replace(self, title="", notes="", points=1.0, hidden=False, tolerance=None, term_checks=None,
                            base_dir=Path(".")))

    def matrices_rowmajor(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(model, view, proj)."""
        model = self.transform.matrix(self.rotation_order)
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
        """Canonical value for every role of the contract (read-only arrays, worked out once)."""
        return dict(self._uniform_values)

    @cached_property
    def _uniform_values(self) -> dict[str, np.ndarray]:
        model, view, proj = self.matrices_rowmajor()
        mv = view @ model
        eye_world = np.linalg.inv(view) @ np.array([0.0, 0.0, 0.0, 1.0])
        M = self.material
        f = np.float32
        values = {
            "modelMatrix": model.astype(f), "viewMatrix": view.astype(f), "projMatrix": proj.astype(f),
            "modelViewMatrix": mv.astype(f), "mvpMatrix": (proj @ mv).astype(f),
            "normalMatrix": transforms.normal_matrix(model if self.lighting_space == "world" else mv).astype(f),
            "ambientColor": np.array(_rgba(M.ambient), f), "diffuseColor": np.array(_rgba(M.diffuse), f),
            "specularColor": np.array(_rgba(M.specular), f), "shininess": np.array(M.shininess, f),
            "ka": np.array(M.ka, f), "kd": np.array(M.kd, f), "ks": np.array(M.ks, f),
            "cameraPosition": (eye_world / eye_world[3]).astype(f),
            "globalAmbient": np.array(_rgba(self.global_ambient or (0.0, 0.0, 0.0), 1.0), f),
        }
        counts: dict[str, int] = {}
        for k, light in enumerate(self.all_lights):
            kind = light.resolved_kind
            j = counts[kind] = counts.get(kind, -1) + 1
            for role, array in light_values(light, view, self.light_space).items():
                values[slot_key(role, str(k))] = array
                values[slot_key(role, f"{kind}{j}")] = array
        values.update({k: v.astype(f) for k, v in self._framework_parameters().items()})
        for name, value in (self.uniforms or {}).items():
            values[name] = np.array(value, np.float64)  # converted to the declared type when sent
        for v in values.values():
            v.flags.writeable = False  # shared by every student's render of the scene
        return values

    def _framework_parameters(self) -> dict[str, np.ndarray]:
        """The later course framework's roles: the pieces its vertex shader builds the matrices from.

        Only what the scene defines: nothing of the model transform when `matrices.model` replaces
        it, nothing of the camera for `camera: identity` or explicit view and projection matrices.
        """
        out: dict[str, np.ndarray] = {}
        m = self.matrices or MatricesSpec()
        if m.model is None:
            t = self.transform
            rx, ry, rz = transforms.rotations_deg(t.rotate_deg)
            out.update(theta=np.array(t.rotate_deg), trans=np.array(t.translate), scale=np.array(t.scale),
                       translationMatrix=transforms.translate(t.translate), rotationXMatrix=rx, rotationYMatrix=ry,
                       rotationZMatrix=rz, scaleMatrix=transforms.scale(t.scale))
        if isinstance(self.camera, CameraSpec):
            c = self.camera
            if m.view is None:
                out.update(cLookAt=np.array(c.target), cUp=np.array(c.up))
            if m.proj is None:
                left, right, bottom, top = transforms.frustum_edges(c.fov_deg, self.size[0] / self.size[1], c.near)
                out.update({k: np.array(v) for k, v in (("left", left), ("right", right), ("bottom", bottom),
                                                         ("top", top), ("near", c.near), ("far", c.far))})
        return out

    def matrices_are_identity(self) -> bool:
        return self._identity

    @cached_property
    def _identity(self) -> bool:  # worked out once: a batch asks for every student's failing case
        return all(np.allclose(m, np.eye(4)) for m in self.matrices_rowmajor())

    def normal_matrix_is_rigid(self) -> bool:
        """True when model-view normals equal inverse-transpose normals after normalising."""
        return self._rigid

    @cached_property
    def _rigid(self) -> bool:
        model, view, _ = self.matrices_rowmajor()
        a = (model if self.lighting_space == "world" else view @ model)[:3, :3]
        g = a.T @ a
        return bool(np.allclose(g, np.eye(3) * g[0, 0], atol=1e-6 * max(1.0, g[0, 0])))


# -- assignments -----------------------------------------------------------------------------------

@dataclass(frozen=True)
class FilesSpec:
    __pydantic_config__ = FORBID
    vertex: Names
    fragment: Names


@dataclass(frozen=True)
class VariantsSpec:
    """Which of the lecture's open choices count as correct. First value = default."""

    __pydantic_config__ = FORBID
    clamp_diffuse: Annotated[tuple[bool, ...], Len(1)] = (True, False)
    gate_specular: Annotated[tuple[bool, ...], Len(1)] = (False, True)
    normal_matrix: Annotated[tuple[Literal["inverse_transpose", "model_view"], ...], Len(1)] = (
        "inverse_transpose", "model_view")
    # where it is lit: per fragment (phong) and/or per vertex (gouraud); None: the assignment's model
    # (LearnOpenGL's Basic lighting has students light per vertex as an exercise)
    stage: Annotated[tuple[Literal["phong", "gouraud"], ...], Len(1)] | None = None
    # the normal normalised per vertex before interpolation (the course's skeleton does), or not
    normalize_vertex: Annotated[tuple[bool, ...], Len(1)] = (False, True)


@dataclass(frozen=True)
class CreditSpec:
    """Case credit from the match fraction: 0 at or below `zero`, 1 at or above `full`, linear between."""

    __pydantic_config__ = FORBID
    full: Annotated[float, Gt(0), Le(1)] = 0.99
    zero: Annotated[float, Ge(0), Lt(1)] = 0.80
    term_weight: Annotated[float, Ge(0), Le(1)] = 0.5  # share of a case's points from term checks

    def __post_init__(self) -> None:
        if self.zero >= self.full:
            raise ValueError("`zero` must be below `full`")


@dataclass(frozen=True)
class AssignmentSpec:
    __pydantic_config__ = FORBID
    id: str
    title: str
    model: Literal["phong", "gouraud"]  # lit per fragment or per vertex
    files: FilesSpec
    diffuse_only: bool = False
    specular_model: Literal["phong", "blinn"] = "phong"  # Phong's (R.V)^n or Blinn's (N.H)^n
    light_space: Space = "world"  # the space of the light position the framework sends (Angel's: eye)
    # where the framework lights: "eye" (the eye at the origin) or "world" (LearnOpenGL: the eye
    # position sent as viewPos, normals by the model matrix's inverse transpose)
    lighting_space: Space = "eye"
    normal_w: Literal[0, 1] = 1  # a vec4 normal attribute's w: GL's 1 for 3 numbers, or 0 (Angel's WebGL code)
    attenuate_ambient: bool = False  # each light's ambient dimmed by its attenuation and cone (LearnOpenGL's)
    # how many lights the reference lights with, the most any scene has (0: the lecture's one point
    # light and no global ambient, its own code); the loader works it out from the scenes
    light_slots: Annotated[int, Ge(0), Le(MAX_LIGHTS)] = 0
    variants: VariantsSpec = field(default_factory=VariantsSpec)
    scenes: str | tuple[str, ...] = "scenes/*.yaml"
    tolerance: ToleranceSpec = field(default_factory=ToleranceSpec)
    credit: CreditSpec = field(default_factory=CreditSpec)
    passing_score: Annotated[float, Ge(0), Le(1)] = 0.6
    term_checks: bool = True
    aliases: dict[str, list[str]] = field(default_factory=dict)
    case_timeout_s: Annotated[float, Gt(0), Le(600)] = limits.REQUEST_CPU_S  # CPU s a scene at 256x256 may take
    silhouette_allowance: bool = True
    # the known mistakes (ids from reference_shaders/mistakes.yaml) this assignment counts; None:
    # those the catalogue lists for it, or for the shipped assignment of the same model and stage
    mistakes: tuple[str, ...] | None = None
    # the framework's set-up, for every scene (a scene's own `uniforms:`/`textures:` add to these,
    # its `cull:`/`front_face:` replace them)
    uniforms: dict[str, UniformValue] = field(default_factory=dict)
    textures: dict[str, TextureValue] = field(default_factory=dict)
    # samplers that stand for a material colour (LearnOpenGL's lighting maps, `material.diffuse`):
    # every render gives them a 1x1 texture of that colour, the term checks' renders their own; a
    # map for several (the diffuse map, also the ambient colour) is the first the render has on
    maps: dict[str, MapRole | tuple[MapRole, ...]] = field(default_factory=dict)
    cull: Cull = "none"
    front_face: FrontFace = "ccw"
    rotation_order: RotationOrder = "xyz"
    # what the framework or the assignment's policy fixes (PROBE_FIELDS -> why), for `validate
    # --mutants`: probes keep these as the scenes give them, and mutants only they would show are
    # reported as blind spots with this reason
    fixed: dict[str, str] = field(default_factory=dict)
    # groups of those fields the framework sends as one value (LearnOpenGL's Basic lighting: one
    # light colour, one object colour): every scene gives them one value, and probes vary them together
    same: tuple[Annotated[tuple[str, ...], Len(2)], ...] = ()

    def __post_init__(self) -> None:
        for group in self.same:
            unknown = [f for f in group if f not in PROBE_FIELDS]
            if unknown:
                raise ValueError(f"`same`: {', '.join(unknown)} not among {', '.join(PROBE_FIELDS)}")
            if not (set(group) <= _COLOURS or set(group) <= _NUMBERS):
                raise ValueError(f"`same`: {', '.join(group)}: give colours ({', '.join(sorted(_COLOURS))}) or "
                                 f"coefficients ({', '.join(sorted(_NUMBERS))}), of one kind a group")
        check_uniforms(self.uniforms)
        check_textures(self.textures)
        for name in self.maps:
            if not _SAMPLER.fullmatch(name):
                raise ValueError(f"`maps`: `{name}` is not a GLSL sampler name (`material.diffuse`, `diffuseMap`)")
            if name in self.textures:
                raise ValueError(f"`maps.{name}`: the sampler has a texture of its own (`textures.{name}`); "
                                 "give one of them")
        if self.lighting_space == "world" and self.light_space == "eye":
            raise ValueError("`light_space: eye` with `lighting_space: world`: a framework that lights in world "
                             "space sends the light in world space")
        unknown = sorted(set(self.fixed) - set(PROBE_FIELDS))
        if unknown:
            raise ValueError(f"`fixed`: {', '.join(unknown)} not among {', '.join(PROBE_FIELDS)}")

    @property
    def map_roles(self) -> dict[str, tuple[str, ...]]:
        """Each lighting map's material colours (maps:), as a tuple."""
        return {k: (v,) if isinstance(v, str) else tuple(v) for k, v in self.maps.items()}

    @property
    def terms(self) -> tuple[str, ...]:
        return ("diffuse",) if self.diffuse_only else ("ambient", "diffuse", "specular")
