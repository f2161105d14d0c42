"""Load an assignment folder: assignment.yaml plus its scenes, all validated."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, replace
from functools import cached_property
from pathlib import Path
from typing import Any

import numpy as np

from .blindspots import BlindSpot, split
from .diagnosis.catalogue import Mistake
from .errors import SceneError
from .limits import MAX_TEXTURE_BYTES, MAX_TEXTURE_SIDE
from .resources import DEFAULT_ASSIGNMENT, data_dir, shipped_assignments
from .scene import FIELD_ROLES, AssignmentSpec, FilesSpec, SceneSpec, ToleranceSpec

ONE_LIGHT_COLOUR = ("no scene gives the light a specular colour of its own (light.specular), so the highlight's "
                    "light is the light colour")


@dataclass(frozen=True)
class Assignment:
    spec: AssignmentSpec
    scenes: tuple[SceneSpec, ...]
    folder: Path
    mistakes: tuple[Mistake, ...] = ()  # the known mistakes it counts and its scenes can show
    blind_spots: tuple[BlindSpot, ...] = ()  # counted mistakes the set-up cannot show, and why
    digest: str = ""  # SHA-256 of the files it was read from (a result records which assignment graded it)

    @property
    def id(self) -> str:
        return self.spec.id

    def tolerance(self, scene: SceneSpec) -> ToleranceSpec:
        return scene.tolerance or self.spec.tolerance

    def term_checks(self, scene: SceneSpec) -> bool:
        return self.spec.term_checks if scene.term_checks is None else scene.term_checks

    @property
    def max_points(self) -> float:
        return sum(s.points for s in self.scenes)

    @cached_property
    def constants(self) -> dict[str, int]:
        """The framework constants any scene sets (`uniforms:`), with their number of components."""
        out: dict[str, int] = {}
        for scene in self.scenes:
            for name, value in (scene.uniforms or {}).items():
                out.setdefault(name, len(value) if isinstance(value, tuple) else 1)
        return out

    @cached_property
    def held(self) -> dict[str, str]:
        """What the framework fixes (scene field -> why): the assignment's `fixed:`, and the light's
        specular colour where no scene gives one (a framework with one light colour, the lecture's)."""
        out = dict(self.spec.fixed)
        if all(s.light.specular is None for s in self.scenes):
            out.setdefault("light.specular", ONE_LIGHT_COLOUR)
        return out

    @cached_property
    def held_roles(self) -> frozenset[str]:
        """The roles whose values the framework fixes: term checks leave them as they are."""
        return frozenset(r for f in self.held for r in FIELD_ROLES.get(f, ()))

    @cached_property
    def textured(self) -> frozenset[str]:
        """The samplers every scene gives a texture."""
        names = [set(scene.textures or {}) for scene in self.scenes]
        return frozenset(set.intersection(*names)) if names else frozenset()


def looks_like_path(text: str) -> bool:
    """`./phong`, `cases/x`, `/abs/a.yaml`: a folder or file. `phong`: a shipped assignment's name."""
    return "/" in text or "\\" in text or text.startswith(".") or text.endswith((".yaml", ".yml"))


def resolve(name_or_path: str | Path | None) -> Path:
    """A shipped assignment's name, or an assignment folder or assignment.yaml given as a path.

    A bare name always means the shipped assignment, whatever folder of that name lies around
    (a student's repository, a Gradescope working directory): a folder is used only when given as
    a path.
    """
    if name_or_path is None:
        name_or_path = DEFAULT_ASSIGNMENT
    text = str(name_or_path)
    try:
        if isinstance(name_or_path, Path) or looks_like_path(text):
            p = Path(name_or_path)
            if p.is_file():
                return p
            if (p / "assignment.yaml").is_file():
                return p / "assignment.yaml"
            raise SceneError(f"{p}: not an assignment folder (it has no assignment.yaml)",
                             hint="shipped assignments: " + ", ".join(shipped_assignments()))
        shipped = data_dir("cases") / text / "assignment.yaml"
        if shipped.is_file():
            return shipped
        local = Path(text) / "assignment.yaml"
        local_hint = f"; to use the folder {text}, give it as a path: ./{text}" if local.is_file() else ""
    except (OSError, ValueError):  # a name no file system accepts (NUL bytes, too long)
        local_hint = ""
    raise SceneError(f"no shipped assignment `{text}`",
                     hint="shipped assignments: " + ", ".join(shipped_assignments()) + local_hint)


def load_scene(path: Path, assignment: AssignmentSpec | None = None, folder: Path | None = None) -> SceneSpec:
    """A scene file, completed with its assignment's framework set-up (when one is given)."""
    from . import yamlfile  # YAML and pydantic only when validating (a cache miss

    data, lines = yamlfile.read_yaml(path)
    if isinstance(data, dict):
        data.setdefault("id", path.stem)
        data["base_dir"] = path.parent
        if "rotation_order" in data:
            raise SceneError(f"{path} line {lines.get(('rotation_order',), '?')}: `rotation_order`: an assignment "
                             "setting (assignment.yaml), the same for every scene")
        if "light" in data and "lights" in data:
            raise SceneError(f"{path} line {lines.get(('lights',), '?')}: give `light:` (one light) or `lights:` "
                             "(a list of them), not both")
    scene = yamlfile.validate(SceneSpec, data, lines, path)
    if scene.mesh.file is not None:
        _check_mesh_file(scene.mesh.file, path, folder or path.parent, lines)
    _check_constants(scene.uniforms, assignment, path, lines)
    textures = _texture_files(scene.textures, path.parent, folder or path.parent, path, lines)
    if assignment is None:
        return replace(scene, textures=textures)
    return replace(
        scene, uniforms={**assignment.uniforms, **(scene.uniforms or {})},
        textures={**assignment.textures, **(textures or {})},  # the assignment's: already checked, absolute
        cull=scene.cull or assignment.cull, front_face=scene.front_face or assignment.front_face,
        rotation_order=assignment.rotation_order, light_space=assignment.light_space,
        lighting_space=assignment.lighting_space)


def _where(path: Path | None, lines: dict[tuple[Any, ...], int], *key: Any) -> str:
    line = lines.get(key) or lines.get(key[:1])
    return f"{path} line {line}" if path and line else str(path or "assignment.yaml")


def _check_constants(uniforms: dict[str, Any] | None, assignment: AssignmentSpec | None, path: Path,
                     lines: dict[tuple[Any, ...], int]) -> None:
    """A constant must not be a role: the scene sets those, and the reference must see the same value.
    The framework parameters with generic names (`scale`, `near`) may be constants of another course."""
    from .contract import AliasTable
    from .roles import UNIFORMS

    table = AliasTable.build(UNIFORMS, assignment.aliases if assignment else None)
    for name in uniforms or {}:
        role = table.lookup(name)
        if role is not None and role.strict:
            raise SceneError(f"{_where(path, lines, 'uniforms', name)}: `uniforms.{name}`: `{name}` is "
                             f"{role.name} ({role.meaning}), which the harness sets from the scene; set it with "
                             "the scene's light, material, transform or camera keys")


def _within(file: Path, folder: Path) -> bool:
    """Inside `folder`, or inside a sibling assignment folder (shipped `gouraud` shares `phong`'s
    scenes): never anywhere else on the machine."""
    file, folder = file.resolve(), folder.resolve()
    if file.is_relative_to(folder):
        return True
    rel = file.relative_to(folder.parent) if file.is_relative_to(folder.parent) else None
    return rel is not None and len(rel.parts) > 1 and (folder.parent / rel.parts[0] / "assignment.yaml").is_file()


def _check_mesh_file(name: str, scene_path: Path, folder: Path, lines: dict[tuple[Any, ...], int]) -> None:
    """An OBJ file: a relative path that stays in the assignment's folder, a regular file, not
    too big, not too many triangles (counted from its face lines, without parsing the rest)."""
    from .mesh import MAX_OBJ_BYTES
    from .safefile import read_regular
    from .scene import MAX_TRIANGLES

    where = _where(scene_path, lines, "mesh", "file")
    file = scene_path.parent / name
    if Path(name).is_absolute() or not _within(file, folder):
        raise SceneError(f"{where}: `mesh.file`: `{name}` is outside the assignment's folder; give a path relative "
                         "to the scene file, inside it")
    try:
        data, _ = read_regular(file, MAX_OBJ_BYTES)
    except OSError as exc:
        raise SceneError(f"{where}: `mesh.file`: cannot read {file.name} ({exc.strerror or exc})") from None
    if len(data) > MAX_OBJ_BYTES:
        raise SceneError(f"{where}: `mesh.file`: {file.name} is larger than {MAX_OBJ_BYTES // 2**20} MB")
    triangles = sum(max(0, len(line.split()) - 3) for line in data.splitlines() if line.startswith(b"f "))
    if triangles > MAX_TRIANGLES:
        raise SceneError(f"{where}: `mesh.file`: {file.name} has {triangles:,} triangles; at most "
                         f"{MAX_TRIANGLES:,} (decimate it)")
    problem = _obj_problem(data)
    if problem:
        raise SceneError(f"{where}: `mesh.file`: {file.name} {problem}")


MAX_FACE_VERTICES = 64  # an OBJ polygon beyond this is no modelling tool's output; triangulate it first


def _obj_problem(data: bytes) -> str:
    """What in an OBJ's text would make every render of it meaningless, so that it is the
    assignment's error, found when it is loaded, and never a student's 0 "while running your
    shader": a coordinate or normal that is NaN or infinite (as a 32-bit float), a polygon too
    big to triangulate, no triangle with an area."""
    import math

    has_area = False
    verts: list[tuple[float, float, float]] = []
    faces: list[list[int]] = []
    for n, raw in enumerate(data.splitlines(), 1):
        parts = raw.split()
        if not parts:
            continue
        if parts[0] in (b"v", b"vn"):
            try:
                xyz = tuple(float(p) for p in parts[1:4])
            except ValueError:
                return f"line {n}: `{raw[:40].decode('utf-8', 'replace')}` is not numbers"
            if len(xyz) < 3 or not all(math.isfinite(x) and abs(x) < 3.4e38 for x in xyz):
                return f"line {n}: a {'normal' if parts[0] == b'vn' else 'vertex'} that is not finite: " \
                       f"{' '.join(p.decode('utf-8', 'replace') for p in parts[1:4])}"
            if parts[0] == b"v":
                verts.append(xyz[:3])  # type: ignore[arg-type]
        elif parts[0] == b"f":
            if len(parts) - 1 > MAX_FACE_VERTICES:
                return (f"line {n}: a polygon of {len(parts) - 1:,} vertices (at most {MAX_FACE_VERTICES}); "
                        "triangulate the mesh")
            try:
                faces.append([int(p.split(b"/")[0]) for p in parts[1:]])
            except ValueError:
                return f"line {n}: a face that does not name vertices"
    for face in faces:
        for a, b in zip(face[1:-1], face[2:], strict=True):  # the fan a triangulation makes
            try:
                p, q, r = (verts[i - 1] if i > 0 else verts[i] for i in (face[0], a, b))
            except IndexError:
                continue
            u, v = [q[k] - p[k] for k in range(3)], [r[k] - p[k] for k in range(3)]
            cross = (u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0])
            if sum(c * c for c in cross) > 1e-24:
                has_area = True
                break
        if has_area:
            break
    return "" if has_area else "has no triangle with an area: nothing would be drawn"




def _texture_files(textures: dict[str, Any] | None, base: Path, folder: Path, path: Path | None,
                   lines: dict[tuple[Any, ...], int]) -> dict[str, Any] | None:
    """Textures with their image files checked and made absolute (colours stay as they are)."""
    if not textures:
        return textures
    out: dict[str, Any] = {}
    for name, value in textures.items():
        if not isinstance(value, str):
            out[name] = value
            continue
        where = _where(path, lines, "textures", name)
        file = (base / value).resolve()
        if Path(value).is_absolute() or not _within(file, folder):
            raise SceneError(f"{where}: `textures.{name}`: `{value}` is outside the assignment's folder; give a "
                             "path relative to the file, inside it")
        if not file.is_file() or file.is_symlink():
            raise SceneError(f"{where}: `textures.{name}`: no image file {file}")
        if file.stat().st_size > MAX_TEXTURE_BYTES:
            raise SceneError(f"{where}: `textures.{name}`: {file.name} is larger than 16 MB")
        try:
            from PIL import Image

            with Image.open(file) as image:
                w, h = image.size
                image.verify()
        except Exception as exc:  # Pillow raises many types for files it cannot read
            raise SceneError(f"{where}: `textures.{name}`: {file.name} is not an image Pillow can read ({exc})") \
                from None
        if max(w, h) > MAX_TEXTURE_SIDE:
            raise SceneError(f"{where}: `textures.{name}`: {file.name} is {w}x{h}; at most "
                             f"{MAX_TEXTURE_SIDE} pixels a side")
        out[name] = str(file)
    return out


def load_assignment(name_or_path: str | Path | None = None, *,
                    files_known: Callable[[FilesSpec], None] | None = None) -> Assignment:
    """Load and validate an assignment, from the cache when none of its files changed.

    `files_known`: told the shader file names as soon as they are validated, before the scenes
    are (`grade` then sends the student's program to its render server, which compiles it while
    a first run validates the rest: about half of a cold grade's YAML time)."""
    from .cache import validated

    path = resolve(name_or_path)
    files = _files(path)
    content = validated.digest(files, path.parent) if files is not None else None
    catalogue = validated.digest([data_dir("reference_shaders") / "mistakes.yaml"])
    # keyed on what the files hold (and where the folder is: its scenes' paths are in the data)
    k = validated.key((), known=f"{path.resolve()}\n{content}\n{catalogue}") if content and catalogue else None
    assignment = validated.through("assignments", k, Assignment, lambda: _validate_assignment(path, files_known))
    return replace(assignment, digest=content or "")


def _validate_assignment(path: Path, files_known: Callable[[FilesSpec], None] | None = None) -> Assignment:
    from . import yamlfile

    data, lines = yamlfile.read_yaml(path)
    if isinstance(data, dict) and "light_slots" in data:
        raise SceneError(f"{path} line {lines.get(('light_slots',), '?')}: `light_slots` is worked out from the "
                         "scenes' lights; leave it out")
    spec = yamlfile.validate(AssignmentSpec, data, lines, path)
    if files_known is not None:
        files_known(spec.files)
    _check_constants(spec.uniforms, spec, path, lines)
    spec = replace(spec, textures=_texture_files(spec.textures, path.parent, path.parent, path, lines) or {})
    folder = path.parent
    patterns = [spec.scenes] if isinstance(spec.scenes, str) else spec.scenes
    scene_paths: list[Path] = []
    for pattern in patterns:
        where = _where(path, lines, "scenes")
        if Path(pattern).is_absolute() or pattern.startswith(("/", "\\", "~")):
            raise SceneError(f"{where}: `scenes`: `{pattern}` is not relative; give a pattern relative to "
                             f"{path.name} (e.g. scenes/*.yaml)")
        try:
            found = sorted(f for f in folder.glob(pattern) if f.suffix in (".yaml", ".yml"))
        except (ValueError, NotImplementedError, OSError) as exc:
            raise SceneError(f"{where}: `scenes`: `{pattern}` is not a pattern one can use ({exc})") from None
        outside = [f for f in found if not _within(f, folder)]
        if outside:
            raise SceneError(f"{where}: `scenes`: `{pattern}` reaches {outside[0]}, outside the assignment's folder "
                             "(scenes come from it or from a sibling assignment's folder)")
        if not found:
            raise SceneError(f"{where}: `scenes`: the pattern `{pattern}` matches no .yaml file in {folder}")
        scene_paths += [f for f in found if f not in scene_paths]
    scenes = tuple(load_scene(p, spec, folder) for p in scene_paths)
    spec = replace(spec, light_slots=max((s.light_slots for s in scenes), default=0))
    for group in spec.same:  # what the framework sends as one value is one value in every scene
        for scene, p in zip(scenes, scene_paths, strict=True):
            given = {_field_value(scene, f) for f in group}
            if len(given) > 1:
                raise SceneError(f"{p}: {', '.join(f'`{f}`' for f in group)} differ; the framework sends them as "
                                 "one value (assignment.yaml `same:`), so give them the same")
    for sampler, roles in spec.map_roles.items():  # one map, one colour: the roles it stands for agree
        for scene, p in zip(scenes, scene_paths, strict=True):
            values = scene.uniform_values()
            if any(not np.allclose(values[r][:3], values[roles[0]][:3]) for r in roles[1:]):
                raise SceneError(f"{p}: `material`: the map `{sampler}` stands for {' and '.join(roles)} "
                                 f"(assignment.yaml `maps:`), so they must be the same colour in every scene")
    seen: dict[str, Path] = {}
    for scene, p in zip(scenes, scene_paths, strict=True):
        if scene.id in seen:
            raise SceneError(f"{p}: `id`: `{scene.id}` is already used by {seen[scene.id]}; scene ids must be unique")
        seen[scene.id] = p
    return Assignment(spec, scenes, folder, *split(_counted_mistakes(spec, path), scenes))


def _field_value(scene: SceneSpec, name: str) -> Any:
    """A scene field's value (`light.color`), a colour as RGBA."""
    part, attr = name.split(".")
    v = getattr(getattr(scene, part), attr)
    if attr == "specular" and v is None:  # the light's specular colour is its colour unless given
        v = scene.light.color
    return tuple(v) + (1.0,) * (4 - len(v)) if isinstance(v, tuple) and len(v) == 3 else v


def _counted_mistakes(spec: AssignmentSpec, path: Path) -> tuple[Mistake, ...]:
    """The known mistakes the assignment counts, less one that an accepted variant draws (lighting
    per vertex where the assignment accepts Gouraud shading as well)."""
    stages = set(spec.variants.stage or ())
    return tuple(m for m in _listed_mistakes(spec, path)
                 if not (m.render.model in stages and not m.render.defines))


def _listed_mistakes(spec: AssignmentSpec, path: Path) -> tuple[Mistake, ...]:
    from .diagnosis.catalogue import catalogue

    known = {m.id: m for m in catalogue()}
    if spec.mistakes is not None:
        unknown = [i for i in spec.mistakes if i not in known]
        if unknown:
            raise SceneError(f"{path}: `mistakes`: unknown ids {unknown}",
                             hint="the catalogue's ids: " + ", ".join(known))
        return tuple(_worded(known[i], spec.id) for i in spec.mistakes)
    mine = tuple(_worded(m, spec.id) for m in known.values() if spec.id in m.assignments)
    if mine:
        return mine
    # the shipped assignment of the same reference model: its mistakes make sense for this one
    if spec.diffuse_only:
        stage = f"{spec.model}-diffuse"
    elif spec.specular_model == "blinn":
        stage = f"angel-{spec.model}"
    elif spec.lighting_space == "world" and spec.model == "phong":
        stage = "learnopengl-phong"
    else:
        stage = spec.model
    return tuple(_worded(m, stage) for m in known.values() if stage in m.assignments)


def _worded(mistake: Mistake, assignment_id: str) -> Mistake:
    """The mistake with its hint in the assignment's own names, where the catalogue has them."""
    hint = mistake.hints.get(assignment_id)
    return replace(mistake, hint=hint) if hint else mistake


# -- the cache of validated assignments (cache/validated.py) ---------------------------------------------
# Keyed by every file the assignment reads (YAML and meshes) and the mistake catalogue.


_READ_FILES = {".yaml", ".yml", ".obj", ".png", ".jpg", ".jpeg", ".bmp", ".gif", ".tga", ".tif", ".tiff", ".webp"}


def _files(path: Path) -> list[Path] | None:
    """The files an assignment may read: its folder's YAML, meshes and images, and the scenes it
    shares from another assignment's folder; None when the folder cannot be listed."""
    import re

    try:
        files = [path, *sorted(f for f in path.parent.rglob("*") if f.suffix.lower() in _READ_FILES and f != path)]
        text = path.read_text(encoding="utf-8", errors="replace")
        for pattern in re.findall(r"\.\./[\w./*-]+", text):  # scenes shared from another assignment
            files += sorted((path.parent / pattern).parent.glob(Path(pattern).name))
    except OSError:
        return None
    return files
