"""Load an assignment folder: assignment.yaml plus its scenes, all validated (design §4)."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from harness.errors import SceneError
from harness.mistakes import Mistake
from harness.resources import data_dir, shipped_assignments
from harness.scene import AssignmentSpec, SceneSpec, ToleranceSpec

DEFAULT_ASSIGNMENT = "phong"


@dataclass(frozen=True)
class Assignment:
    spec: AssignmentSpec
    scenes: tuple[SceneSpec, ...]
    folder: Path
    mistakes: tuple[Mistake, ...] = ()  # the known mistakes it counts (resolved when validated)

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


def resolve(name_or_path: str | Path | None) -> Path:
    """A shipped assignment's name, an assignment folder, or an assignment.yaml."""
    if name_or_path is None:
        name_or_path = DEFAULT_ASSIGNMENT
    p = Path(name_or_path)
    if p.is_file():
        return p
    if (p / "assignment.yaml").is_file():
        return p / "assignment.yaml"
    shipped = data_dir("cases") / str(name_or_path) / "assignment.yaml"
    if shipped.is_file():
        return shipped
    raise SceneError(f"no assignment `{name_or_path}`: not a folder with assignment.yaml, nor a shipped one",
                     hint="shipped assignments: " + ", ".join(shipped_assignments()))


def load_scene(path: Path) -> SceneSpec:
    from harness import yamlfile  # YAML and pydantic only when validating (a cache miss)

    data, lines = yamlfile.read_yaml(path)
    if isinstance(data, dict):
        data.setdefault("id", path.stem)
        data["base_dir"] = path.parent
    return yamlfile.validate(SceneSpec, data, lines, path)


def load_assignment(name_or_path: str | Path | None = None) -> Assignment:
    """Load and validate an assignment, from the cache when none of its files changed."""
    path = resolve(name_or_path)
    key = _cache_key(path)
    cached = _cache_load(key) if key else None
    if cached is not None:
        return cached
    assignment = _validate_assignment(path)
    if key:
        _cache_store(key, assignment)
    return assignment


def _validate_assignment(path: Path) -> Assignment:
    from harness import yamlfile

    spec = yamlfile.load(AssignmentSpec, path)
    folder = path.parent
    patterns = [spec.scenes] if isinstance(spec.scenes, str) else spec.scenes
    scene_paths: list[Path] = []
    for pattern in patterns:
        found = sorted(folder.glob(pattern))
        if not found:
            raise SceneError(f"{path}: `scenes`: the pattern `{pattern}` matches no file in {folder}")
        scene_paths += [f for f in found if f not in scene_paths]
    scenes = tuple(load_scene(p) for p in scene_paths)
    seen: dict[str, Path] = {}
    for scene, p in zip(scenes, scene_paths, strict=True):
        if scene.id in seen:
            raise SceneError(f"{p}: `id`: `{scene.id}` is already used by {seen[scene.id]}; scene ids must be unique")
        seen[scene.id] = p
    return Assignment(spec, scenes, folder, _counted_mistakes(spec, path))


def _counted_mistakes(spec: AssignmentSpec, path: Path) -> tuple[Mistake, ...]:
    from harness.mistakes import catalogue

    known = {m.id: m for m in catalogue()}
    if spec.mistakes is not None:
        unknown = [i for i in spec.mistakes if i not in known]
        if unknown:
            raise SceneError(f"{path}: `mistakes`: unknown ids {unknown}",
                             hint="the catalogue's ids: " + ", ".join(known))
        return tuple(known[i] for i in spec.mistakes)
    mine = tuple(m for m in known.values() if spec.id in m.assignments)
    if mine:
        return mine
    stage = {("phong", False): "phong", ("gouraud", False): "gouraud", ("phong", True): "phong-diffuse",
             ("gouraud", True): "gouraud-diffuse"}[(spec.model, spec.diffuse_only)]
    return tuple(m for m in known.values() if stage in m.assignments)


# -- the cache of validated assignments ------------------------------------------------------------
# Validating needs pydantic, whose import costs more than a whole grade's rendering. The cache is
# keyed by the path, size and modification time of every file the assignment reads (YAML and
# meshes) and by the shadergrade source, so an edit anywhere means a fresh validation.


def _cache_key(path: Path) -> str | None:
    import hashlib
    import re

    try:
        files = [path, *sorted(path.parent.rglob("*.yaml")), *sorted(path.parent.rglob("*.obj"))]
        text = path.read_text(encoding="utf-8", errors="replace")
        for pattern in re.findall(r"\.\./[\w./*-]+", text):  # scenes shared from another assignment
            files += sorted((path.parent / pattern).parent.glob(Path(pattern).name))
        stamp = [f"{f.resolve()}:{f.stat().st_size}:{f.stat().st_mtime_ns}" for f in files]
        code = Path(__file__).parent
        stamp += [f"{m.name}:{m.stat().st_mtime_ns}" for m in sorted(code.glob("*.py"))]
        catalogue = data_dir("reference_shaders") / "mistakes.yaml"
        stamp.append(f"{catalogue}:{catalogue.stat().st_size}:{catalogue.stat().st_mtime_ns}")
    except OSError:
        return None
    return hashlib.sha256("\n".join(stamp).encode()).hexdigest()[:40]


def _cache_load(key: str) -> Assignment | None:
    import pickle

    from harness.refcache import cache_dir

    d = cache_dir("assignments")
    if d is None:
        return None
    try:
        with (d / f"{key}.pickle").open("rb") as fh:
            loaded = pickle.load(fh)
    except (OSError, pickle.UnpicklingError, EOFError, AttributeError, ImportError):
        return None
    return loaded if isinstance(loaded, Assignment) else None


def _cache_store(key: str, assignment: Assignment) -> None:
    import os
    import pickle
    import tempfile

    from harness.refcache import cache_dir

    target = cache_dir("assignments")
    if target is None:
        return
    try:
        target.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(dir=target, suffix=".tmp")
        with os.fdopen(fd, "wb") as fh:
            pickle.dump(assignment, fh)
        os.replace(tmp, target / f"{key}.pickle")
    except OSError:
        pass
