"""What an assignment's set-up cannot show: mistakes whose render equals the reference's there.

A framework that fixes part of the set-up fixes what any scene can vary: with the view matrix
hard-coded to the identity, world space *is* eye space, and a light left in world space is
exactly right. Such a mistake is not a failure of the scenes, and no scene could catch it; it
is listed by `validate` with the reason, and diagnosis does not look for it.

Each catalogued mistake names the features of a set-up it needs to be visible (`needs:` in
mistakes.yaml); a feature is present when at least one scene has it. Pure functions of the
scenes: no GL.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from .diagnosis.catalogue import Mistake
from .scene import SceneSpec


def _view_moves(scene: SceneSpec) -> bool:
    return not np.allclose(scene.matrices_rowmajor()[1], np.eye(4), atol=1e-9)


def _model_moves(scene: SceneSpec) -> bool:
    return not np.allclose(scene.matrices_rowmajor()[0], np.eye(4), atol=1e-9)


def _normals_turn(scene: SceneSpec) -> bool:
    """The matrix to the lighting space (model-view, or model for world-space lighting) changes
    some normal's direction: not a positive multiple of I."""
    model, view, _ = scene.matrices_rowmajor()
    a = (model if scene.lighting_space == "world" else view @ model)[:3, :3]
    return not (a[0, 0] > 0 and np.allclose(a, np.eye(3) * a[0, 0], atol=1e-9 * max(1.0, abs(a[0, 0]))))


def _ambient(scene: SceneSpec) -> bool:
    material = scene.material
    lights = [light.ambient[:3] for light in scene.all_lights] + [(scene.global_ambient or (0.0, 0.0, 0.0))[:3]]
    product = np.multiply(lights, material.ambient[:3]) * material.ka
    return bool(np.max(product) > 0.5 / 255)


def _one_light(scene: SceneSpec) -> bool:
    return scene.light_slots == 0


def _smooth(scene: SceneSpec) -> bool:
    mesh = scene.mesh
    return mesh.smooth if mesh.smooth is not None else mesh.shape not in ("cube", "plane")


FEATURES: dict[str, tuple[Callable[[SceneSpec], bool], str]] = {
    "view-transform": (_view_moves, "every scene's view matrix is the identity, so world space is eye space: a light "
                                    "left in world space is already where it should be"),
    "model-transform": (_model_moves, "every scene's model matrix is the identity, so model space is world space"),
    "normal-transform": (_normals_turn, "no scene rotates the object or scales it unevenly, so the model-view matrix "
                                        "keeps every normal's direction: a normal left in model space is right"),
    "ambient-term": (_ambient, "no scene has an ambient term (ambient light x ka x ambient colour is 0), so a "
                               "mistake in it leaves no trace"),
    "one-light": (_one_light, "every scene has several lights or one of another kind, and shadergrade's version of "
                              "this mistake is the lecture's one point light's"),
    "smooth-normals": (_smooth, "every mesh has flat (per-face) normals, so an interpolated normal is the face's "
                                "own and stays unit length"),
}


@dataclass(frozen=True)
class BlindSpot:
    mistake: Mistake
    reason: str  # why no scene of this set-up can show it


def split(mistakes: tuple[Mistake, ...], scenes: tuple[SceneSpec, ...]
          ) -> tuple[tuple[Mistake, ...], tuple[BlindSpot, ...]]:
    """(the mistakes the set-up can show, the ones it cannot and why)."""
    present = {name for name, (has, _) in FEATURES.items() if any(has(s) for s in scenes)}
    visible, blind = [], []
    for m in mistakes:
        missing = [f for f in m.needs if f not in present]
        if missing:
            blind.append(BlindSpot(m, "; ".join(FEATURES[f][1] for f in missing)))
        else:
            visible.append(m)
    return tuple(visible), tuple(blind)
