"""Probe scenes: variations of an assignment's scenes that mutation analysis renders to tell a
mutant that differs from the reference (a survivor) from one that cannot (equivalent). Pure.

What the assignment declares `fixed:` is *held*: its framework or policy fixes it (the 2013
skeleton sends no ambient light; the lecture's code has no attenuation). Free probes vary
everything else, whether or not the scenes do (a white highlight in every scene is a gap, not a
rule), and keep what is held; one held probe per held group varies that group alone, so that a
mutant which only a held parameter reveals is named a blind spot of the set-up rather than an
equivalent. `constant` lists what the scenes never vary, which `validate` shows.
"""

from __future__ import annotations

import zlib
from dataclasses import dataclass, replace
from typing import Any

import numpy as np

from .. import transforms
from ..scene import PROBE_FIELDS, CameraSpec, MatricesSpec, SceneSpec, TransformSpec

FIELDS = PROBE_FIELDS  # field -> its group
FREE_PER_SCENE = 2


@dataclass(frozen=True)
class Probe:
    scene: SceneSpec
    base: SceneSpec  # the assignment's scene it varies
    changes: tuple[tuple[str, Any], ...]  # (field of FIELDS, its new value)
    held_group: str | None  # for a held probe: the group it varies

    def one(self, name: str) -> SceneSpec:
        """The base scene with only this probe's change of one field."""
        return replace(_with(self.base, {name: dict(self.changes)[name]}), id=f"{self.base.id}.{name}")


def value(scene: SceneSpec, name: str) -> Any:
    """A field's value in a scene, comparable across scenes (model and view as matrices)."""
    if name == "model":
        return tuple(np.round(scene.matrices_rowmajor()[0], 6).ravel())
    if name == "view":
        return tuple(np.round(scene.matrices_rowmajor()[1], 6).ravel())
    part, attr = name.split(".")
    return getattr(getattr(scene, part), attr)


def constant(scenes: tuple[SceneSpec, ...]) -> tuple[str, ...]:
    """The fields every scene gives the same value."""
    return tuple(f for f in FIELDS if len({value(s, f) for s in scenes}) == 1)


def _colour(rng: np.random.Generator, lo: float, hi: float) -> tuple[float, ...]:
    return (*(round(float(c), 3) for c in rng.uniform(lo, hi, 3)), 1.0)


def _draw(rng: np.random.Generator, scene: SceneSpec, name: str) -> Any:
    """A random value for one field, of the kind a scene author would choose."""
    if name == "light.position":
        p = np.add(scene.light.position[:3], rng.normal(0.0, 1.5, 3))
        return (*(round(float(c), 3) for c in p), 1.0)
    if name in ("light.color", "light.specular"):
        return _colour(rng, 0.35, 1.0)
    if name == "light.ambient":
        return _colour(rng, 0.1, 0.45)
    if name in ("material.ambient", "material.diffuse", "material.specular"):
        return _colour(rng, 0.15, 1.0)
    if name in ("material.ka", "material.kd", "material.ks"):
        return round(float(rng.uniform(0.3, 1.0)), 3)
    if name == "material.shininess":
        return round(float(np.exp(rng.uniform(np.log(3.0), np.log(120.0)))), 1)
    if name == "light.attenuation":
        return (1.0, round(float(rng.uniform(0.05, 0.4)), 3), round(float(rng.uniform(0.0, 0.15)), 3))
    if name == "model":
        return TransformSpec(tuple(round(float(c), 3) for c in rng.uniform(-0.25, 0.25, 3)),  # type: ignore[arg-type]
                             tuple(round(float(c), 1) for c in rng.uniform(-60, 60, 3)),  # type: ignore[arg-type]
                             tuple(round(float(c), 3) for c in rng.uniform(0.6, 1.4, 3)))  # type: ignore[arg-type]
    if name == "view":
        return tuple(round(float(c), 1) for c in rng.uniform(-35, 35, 2))  # yaw, pitch about the object
    raise KeyError(name)


def _with(scene: SceneSpec, changes: dict[str, Any]) -> SceneSpec:
    light = {k.split(".")[1]: v for k, v in changes.items() if k.startswith("light.")}
    material = {k.split(".")[1]: v for k, v in changes.items() if k.startswith("material.")}
    out = replace(scene, light=replace(scene.light, **light) if light else scene.light,
                  material=replace(scene.material, **material) if material else scene.material)
    if "model" in changes:
        t: TransformSpec = changes["model"]
        if scene.matrices is not None and scene.matrices.model is not None:
            cm = tuple(float(c) for c in t.matrix(scene.rotation_order).T.ravel())
            out = replace(out, matrices=replace(scene.matrices, model=cm))
        else:
            out = replace(out, transform=t)
    if "view" in changes:
        out = _orbit(out, *changes["view"])
    return out


def _orbit(scene: SceneSpec, yaw: float, pitch: float) -> SceneSpec:
    """The camera turned about the object by yaw and pitch degrees, keeping its distance."""
    if isinstance(scene.camera, CameraSpec) and (scene.matrices is None or scene.matrices.view is None):
        c = scene.camera
        offset = np.subtract(c.eye, c.target)
        r = transforms.rotate_deg((pitch, yaw, 0.0))[:3, :3]
        eye = np.add(c.target, r @ offset)
        return replace(scene, camera=replace(c, eye=tuple(round(float(x), 4) for x in eye)))  # type: ignore[arg-type]
    model, view, _ = scene.matrices_rowmajor()
    centre = (view @ model @ np.array([0.0, 0.0, 0.0, 1.0]))[:3]  # where the object sits in eye space
    turn = transforms.translate(centre) @ transforms.rotate_deg((pitch, yaw, 0.0)) @ transforms.translate(-centre)
    new_view = turn @ view
    matrices = scene.matrices or MatricesSpec()
    return replace(scene, matrices=replace(matrices, view=tuple(float(c) for c in new_view.T.ravel())))


def probes(assignment_id: str, scenes: tuple[SceneSpec, ...], held: tuple[str, ...],
           same: tuple[tuple[str, ...], ...] = ()) -> tuple[Probe, ...]:
    """FREE_PER_SCENE free probes per scene, then one held probe per group of `held` fields
    (seeded by the assignment's id, so the same every run). Fields the framework sends as one
    value (`same`) change together: the first of a group that changes gives the others its value."""
    rng = np.random.default_rng(zlib.crc32(assignment_id.encode()))
    fixed = set(held)
    free = [f for f in FIELDS if f not in fixed]

    def tied(changes: dict[str, Any]) -> dict[str, Any]:
        for group in same:
            first = next((f for f in group if f in changes), None)
            if first is not None:
                changes.update({f: changes[first] for f in group})
        return changes

    out = []
    for scene in scenes:
        for k in range(FREE_PER_SCENE):
            changes = tied({f: _draw(rng, scene, f) for f in free})
            out.append(Probe(replace(_with(scene, changes), id=f"probe{k}-{scene.id}", hidden=False),
                             scene, tuple(changes.items()), None))
    groups: dict[str, list[str]] = {}
    for f in FIELDS:
        if f in fixed:
            groups.setdefault(FIELDS[f], []).append(f)
    base = scenes[0]
    for group, names in groups.items():
        changes = tied({f: _draw(rng, base, f) for f in names})
        out.append(Probe(replace(_with(base, changes), id=f"held-{group.replace(' ', '-')}", hidden=False),
                         base, tuple(changes.items()), group))
    return tuple(out)


def describe(scene: SceneSpec, name: str) -> str:
    """A field's value as an instructor writes it in a scene file."""
    v = value(scene, name)
    if name == "model":
        t = scene.transform
        return f"transform: {{rotate_deg: {list(t.rotate_deg)}, scale: {list(t.scale)}}}" \
            if scene.matrices is None or scene.matrices.model is None else "a model matrix that rotates and scales"
    if name == "view":
        return f"camera eye {list(scene.camera.eye)}" if isinstance(scene.camera, CameraSpec) \
            and (scene.matrices is None or scene.matrices.view is None) else "a view matrix that turns the camera"
    if isinstance(v, tuple):
        v = list(v)
    return f"{name} = {v}"
