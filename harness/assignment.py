"""Load an assignment folder: assignment.yaml plus its scenes, all validated (design §4)."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from harness import yamlfile
from harness.errors import SceneError
from harness.resources import data_dir, shipped_assignments
from harness.scene import AssignmentSpec, SceneSpec, ToleranceSpec

DEFAULT_ASSIGNMENT = "phong"


@dataclass(frozen=True)
class Assignment:
    spec: AssignmentSpec
    scenes: tuple[SceneSpec, ...]
    folder: Path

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
    data, lines = yamlfile.read_yaml(path)
    if isinstance(data, dict):
        data.setdefault("id", path.stem)
        data["base_dir"] = path.parent
    return yamlfile.validate(SceneSpec, data, lines, path)


def load_assignment(name_or_path: str | Path | None = None) -> Assignment:
    path = resolve(name_or_path)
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
    for scene, p in zip(scenes, scene_paths):
        if scene.id in seen:
            raise SceneError(f"{p}: `id`: `{scene.id}` is already used by {seen[scene.id]}; scene ids must be unique")
        seen[scene.id] = p
    return Assignment(spec, scenes, folder)
