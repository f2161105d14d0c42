"""The catalogue of known student mistakes (reference_shaders/mistakes.yaml), as data.

A mistake is rendered by the reference shaders with MISTAKE_* defines, or by the other
reference model (lighting in the wrong stage). What uses it: diagnosis of a failing case
(diagnosis/rules.py), `shadergrade validate`, and the tests that prove every shipped assignment catches
every mistake it counts.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from functools import lru_cache
from pathlib import Path
from typing import Annotated, Literal

from annotated_types import Len

from ..glsl import ShaderSource
from ..reference import Model, Variant, reference_sources
from ..resources import data_dir
from ..scene import FORBID

# The inputs a mistake can ignore (`ignores:`) and fitting can fit (diagnosis/fitting.py): role -> (what a
# student calls it, the terms it feeds)
FITTED: dict[str, tuple[str, tuple[str, ...]]] = {
    "shininess": ("exponent", ("specular",)),
    "specularColor": ("specular colour", ("specular",)),
    "ks": ("ks", ("specular",)),
    "diffuseColor": ("diffuse colour", ("diffuse",)),
    "kd": ("kd", ("diffuse",)),
    "ambientColor": ("ambient colour", ("ambient",)),
    "ambientLight": ("ambient light", ("ambient",)),
    "ka": ("ka", ("ambient",)),
    "lightColor": ("light colour", ("diffuse", "specular")),
    "lightPosition": ("light position", ("diffuse", "specular")),
}


def ignored_input(role: str) -> tuple[str, str, str]:
    """The id, title and advice of ignoring a fitted input that no catalogue entry describes."""
    return (f"ignored-{role}", f"Input ignored: {FITTED[role][0]} (`{role}`)",
            f"Read `{role}` where the model uses it instead of a constant.")


@dataclass(frozen=True)
class MistakeRender:
    __pydantic_config__ = FORBID
    defines: tuple[str, ...] = ()
    model: Literal["phong", "gouraud"] | None = None  # None: the assignment's own model

    def __post_init__(self) -> None:
        bad = [d for d in self.defines if not d.startswith("MISTAKE_") or not d.replace("_", "").isalnum()]
        if bad:
            raise ValueError(f"`defines`: {bad} are not MISTAKE_* switches")
        if not self.defines and self.model is None:
            raise ValueError("give `defines`, `model` or both")


MINOR_COST = 0.05


@dataclass(frozen=True)
class Mistake:
    __pydantic_config__ = FORBID
    id: str
    title: str
    hint: str
    terms: Annotated[tuple[Literal["ambient", "diffuse", "specular"], ...], Len(1)]
    assignments: tuple[str, ...]
    render: MistakeRender
    # what a set-up must have for the mistake to show (blindspots.FEATURES); without it the
    # mistake's render equals the reference's
    needs: tuple[Literal["view-transform", "model-transform", "normal-transform", "ambient-term",
                         "smooth-normals", "one-light"], ...] = ()
    ignores: str | None = None  # the role the mistake leaves unused (a constant in its place)
    # a small error a careful TA takes points off for without failing the work: scenes catch it when
    # it costs at least MINOR_COST of the points, not only below the passing score
    minor: bool = False
    hints: dict[str, str] = field(default_factory=dict)  # assignment id -> the hint in its own names

    def sources(self, model: Model, variant: Variant) -> tuple[ShaderSource, ShaderSource]:
        defines = tuple((d, 1) for d in self.render.defines)
        stage = replace(model, stage=self.render.model) if self.render.model else model
        return reference_sources(stage, variant, extra_defines=defines)


@lru_cache(maxsize=None)
def catalogue(path: Path | None = None) -> tuple[Mistake, ...]:
    """The shipped catalogue (or another file of the same form), validated once per change of it
    (cache/validated.py): pydantic is imported only then."""
    from ..cache import validated

    path = path or data_dir("reference_shaders") / "mistakes.yaml"
    return validated.through("mistakes", validated.key([path]), tuple[Mistake, ...], lambda: _validated(path))


def _validated(path: Path) -> tuple[Mistake, ...]:
    from .. import yamlfile

    data, lines = yamlfile.read_yaml(path)
    mistakes = yamlfile.validate(tuple[Mistake, ...], data, lines, path)
    ids = [m.id for m in mistakes]
    from ..errors import SceneError

    if len(set(ids)) != len(ids):
        raise SceneError(f"{path}: mistake ids must be unique")
    strays = [f"{m.id}: {a}" for m in mistakes for a in m.hints if a not in m.assignments]
    if strays:
        raise SceneError(f"{path}: `hints:` for assignments that do not count the mistake: {', '.join(strays)}")
    odd = [m.id for m in mistakes if m.ignores is not None and m.ignores not in FITTED]
    if odd:
        raise SceneError(f"{path}: `ignores:` of {', '.join(odd)} must be one of {', '.join(FITTED)}")
    return mistakes


