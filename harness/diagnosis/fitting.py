"""Diagnosis of an ignored input: which fixed value the student's shader behaves as if it used.

When a lighting input the reference reads is not read by the student's program (never declared,
or declared and removed by the compiler as unused), the reference is rendered with that input
fixed at plausible constants: the framework's usual values, a grid for the exponent, every other
scene's value (a constant copied from the scene a student tried first), and for the light a
fixed direction. A candidate that matches the student's render much better than the reference
names the input and the number, as a phrase (report/words.py: "your shader does not read the
exponent (`shininess`): it behaves like a fixed 10; this scene uses 32").
Pure: grading/run.py renders the candidates, `diagnose_fits` judges them.
"""

from __future__ import annotations

import hashlib
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from ..results import Diagnosis, Phrase, TermResult, phrase
from ..scene import SceneSpec
from . import rules
from .catalogue import FITTED, Mistake, ignored_input

EXPONENTS = (1, 2, 4, 5, 8, 10, 16, 20, 25, 30, 32, 40, 50, 64, 100, 128, 256)
# fixed light directions in eye space: the axes and the diagonals a student types
DIRECTIONS = tuple((x, y, z) for x in (-1, 0, 1) for y in (-1, 0, 1) for z in (0, 1) if (x, y, z) != (0, 0, 0))


@dataclass(frozen=True)
class Candidate:
    role: str
    label: str  # the value as the student would have typed it
    overrides: dict[str, np.ndarray]  # uniform values replaced in the scene's full pass
    as_direction: bool = False  # render with the light taken as a direction (the light position is d)

    @property
    def digest(self) -> str:
        """What tells its render from every other candidate's, exactly (for the reference store)."""
        h = hashlib.sha256(b"direction" if self.as_direction else b"point")
        for name, value in sorted(self.overrides.items()):
            h.update(name.encode() + b"\0" + np.asarray(value, "<f4").tobytes())
        return h.hexdigest()[:20]


def ignored(reference_roles: set[str], student_roles: set[str], terms: Sequence[TermResult] = ()) -> tuple[str, ...]:
    """The fittable inputs the reference reads and the student's program does not, less those
    that feed only terms the student's render lacks altogether (`terms`, the term checks): such an
    input is unread because its term is missing, which the catalogue's "term missing" tells, and
    no value of it fits (the candidate with the faintest term would win: "a fixed exponent 256")."""
    absent = {t.term for t in terms if t.exercised and not t.present}
    return tuple(r for r in FITTED if r in reference_roles and r not in student_roles
                 and not set(FITTED[r][1]) <= absent)


def _fmt(v: np.ndarray) -> str:
    flat = [float(x) for x in np.ravel(v)]
    if len(flat) == 1:
        return f"{flat[0]:g}"
    return "(" + ", ".join(f"{x:g}" for x in flat) + ")"


def candidates(role: str, scene: SceneSpec, scenes: Sequence[SceneSpec]) -> tuple[Candidate, ...]:
    values = scene.uniform_values()
    own = values[role]
    pool: list[np.ndarray] = []
    if role == "shininess":
        pool += [np.array(float(e), np.float32) for e in EXPONENTS]
    elif role in ("ks", "kd", "ka"):
        pool += [np.array(x, np.float32) for x in (1.0, 0.5)]
    elif role != "lightPosition":
        pool.append(np.array((1, 1, 1, 1), np.float32))
    pool += [s.uniform_values()[role] for s in scenes]
    out, seen = [], {_fmt(own)}
    for v in pool:
        label = _fmt(v)
        # a zero switches the term off: the catalogue's "term missing" tells that story better
        if label not in seen and np.any(np.ravel(v)[:3] != 0):
            seen.add(label)
            out.append(Candidate(role, label, {role: np.asarray(v, np.float32)}))
    if role == "lightPosition":  # a fixed direction in the lighting space, sent as the light position would be
        to_sent = np.eye(4) if _direct(scene) else np.linalg.inv(values["viewMatrix"].astype(np.float64))
        for d in DIRECTIONS:
            sent = to_sent @ np.array([*d, 0.0])
            out.append(Candidate(role, f"({d[0]}, {d[1]}, {d[2]})",
                                 {role: sent.astype(np.float32)}, as_direction=True))
    return tuple(out)


def _direct(scene: SceneSpec) -> bool:
    """Whether the light position arrives in the space the lighting is done in (no view matrix between)."""
    return scene.light_space == "eye" or scene.lighting_space == "world"


def _fit(c: Candidate, scene: SceneSpec) -> Phrase:
    """What the student's render behaves as if fixed at, against what the scene uses."""
    actual = _fmt(scene.uniform_values()[c.role])
    if c.as_direction:
        return phrase("fixed-direction", direction=c.label,
                      space="world" if scene.lighting_space == "world" else "eye", actual=actual,
                      sent=scene.light_space)
    return phrase("fixed-value", role=c.role, what=FITTED[c.role][0], value=c.label, actual=actual)


def diagnose_fits(m_ref: float, fits: Sequence[tuple[Candidate, float]], scene: SceneSpec,
                  catalogue: Sequence[Mistake], terms: tuple[TermResult, ...]) -> tuple[Diagnosis, ...]:
    """One diagnosis per ignored input, its best fitting value, when it passes diagnosis's bar.
    A catalogue mistake that ignores the same input lends its id and title."""
    best: dict[str, tuple[Candidate, float]] = {}
    for c, m in fits:
        if c.role not in best or m > best[c.role][1]:
            best[c.role] = (c, m)
    wrong = rules.wrong_terms(terms)
    out = []
    for role, (c, m) in best.items():
        confidence = rules.confidence(m_ref, m, FITTED[role][1], wrong)
        if confidence is None:
            continue
        known = next((k for k in catalogue if k.ignores == role), None)
        ident, title, advice = (known.id, known.title, known.hint) if known else ignored_input(role)
        out.append(Diagnosis(ident, title, advice, round(float(confidence), 3), round(float(m), 4), _fit(c, scene)))
    return tuple(out)


def merge(found: tuple[Diagnosis, ...], fitted: tuple[Diagnosis, ...]) -> tuple[Diagnosis, ...]:
    """Both kinds, best match first; a fit outranks a render of the same id and wins ties (the
    unread input is evidence the render alone lacks)."""
    ids = {d.mistake for d in fitted}
    merged = [*fitted, *(d for d in found if d.mistake not in ids)]
    merged.sort(key=lambda d: (-round(d.match_fraction, 3), d.mistake not in ids))
    return rules.keep(merged)
