"""The reference shaders and their policy variants."""

from __future__ import annotations

import itertools
import re
from dataclasses import dataclass, replace
from functools import lru_cache

from .glsl import ShaderSource
from .resources import data_dir
from .scene import AssignmentSpec


@dataclass(frozen=True)
class Model:
    """What an assignment's reference computes, besides the open choices (a Variant)."""

    stage: str  # "phong" (per fragment) | "gouraud" (per vertex): also the reference's file names
    diffuse_only: bool = False
    specular: str = "phong"  # "phong": (R.V)^n | "blinn": (N.H)^n
    light_space: str = "world"  # the space of the light position the framework sends: "world" | "eye"
    lighting_space: str = "eye"  # where the reference lights: "eye" (eye at the origin) | "world" (eye sent)
    lights: int = 0  # how many lights (0: the lecture's one point light, its own code)
    attenuate_ambient: bool = False  # each light's ambient dimmed like its other terms

    @classmethod
    def of(cls, spec: AssignmentSpec) -> Model:
        return cls(spec.model, spec.diffuse_only, spec.specular_model, spec.light_space, spec.lighting_space,
                   spec.light_slots, spec.attenuate_ambient)

    def defines(self) -> dict[str, int]:
        out = {"DIFFUSE_ONLY": int(self.diffuse_only), "HALFWAY": int(self.specular == "blinn"),
               "LIGHT_IN_EYE": int(self.light_space == "eye"), "LIGHTING_WORLD": int(self.lighting_space == "world")}
        if self.lights:  # only then: the one-light sources stay as they were, and so their cache keys
            out["LIGHTS"] = self.lights
        if self.attenuate_ambient:
            out["ATTENUATE_AMBIENT"] = 1
        return out


@dataclass(frozen=True)
class Variant:
    """One accepted reading of the lecture's open choices."""

    clamp_diffuse: bool
    gate_specular: bool
    normal_matrix: str  # "inverse_transpose" | "model_view"
    stage: str | None = None  # lit per vertex ("gouraud") or per fragment ("phong"); None: the model's
    # the normal normalised in the vertex shader before it is interpolated (the course's skeleton
    # does; per fragment it is renormalised either way, so only uneven scale tells them apart)
    normalize_vertex: bool = False

    @property
    def name(self) -> str:
        parts = (
            "clamped N.L" if self.clamp_diffuse else "unclamped N.L",
            "gated specular" if self.gate_specular else "ungated specular",
            "inverse-transpose normals" if self.normal_matrix == "inverse_transpose" else "model-view normals",
        )
        stage = {"gouraud": ("lit per vertex",), "phong": ("lit per fragment",)}.get(self.stage or "", ())
        normalized = ("normals normalised per vertex",) if self.normalize_vertex else ()
        return "+".join((*parts, *normalized, *stage))

    def defines(self) -> dict[str, int]:
        out = {"CLAMP_DIFFUSE": int(self.clamp_diffuse), "GATE_SPECULAR": int(self.gate_specular),
               "NORMAL_MODEL_VIEW": int(self.normal_matrix == "model_view")}
        if self.normalize_vertex:  # only then: the other variants' sources, and cache keys, stay as they were
            out["NORMALIZE_VERTEX"] = 1
        return out


def variants(spec: AssignmentSpec) -> tuple[Variant, ...]:
    """Every accepted combination; the first is the default the student is compared with first."""
    v = spec.variants
    stages = [None if s == spec.model else s for s in (v.stage or (spec.model,))]
    combos = itertools.product(stages, v.normalize_vertex, v.clamp_diffuse, v.gate_specular, v.normal_matrix)
    return tuple(Variant(c, g, n, s, z) for s, z, c, g, n in combos)


@lru_cache(maxsize=None)
def _read(name: str) -> str:
    text = (data_dir("reference_shaders") / name).read_text(encoding="utf-8")

    def include(m: re.Match[str]) -> str:
        return _read(m.group(1))

    return re.sub(r'^#include "([\w.]+)"\s*$', include, text, flags=re.M)


def with_defines(text: str, defines: dict[str, int]) -> str:
    lines = text.split("\n")
    at = 1 if lines and lines[0].startswith("#version") else 0
    return "\n".join(lines[:at] + [f"#define {k} {v}" for k, v in sorted(defines.items())] + lines[at:])


@lru_cache(maxsize=None)
def reference_sources(model: Model, variant: Variant,
                      extra_defines: tuple[tuple[str, int], ...] = ()) -> tuple[ShaderSource, ShaderSource]:
    if variant.stage is not None and variant.stage != model.stage:  # a variant lit in the other stage
        model = replace(model, stage=variant.stage)
    defines = {**variant.defines(), **model.defines(), **dict(extra_defines)}
    vs = with_defines(_read(f"{model.stage}.vert"), defines)
    fs = with_defines(_read(f"{model.stage}.frag"), defines)
    return (ShaderSource("vertex", f"reference/{model.stage}.vert", vs),
            ShaderSource("fragment", f"reference/{model.stage}.frag", fs))
