"""How often diagnosis names the right mistake: single-mistake submissions made from the
catalogue and from fixed inputs, graded, and their top diagnosis compared with the mistake they
make. For the test of docs/grading.md's figures and benchmarks/diagnosis.py.
"""

from __future__ import annotations

from collections import Counter
from dataclasses import dataclass, replace
from pathlib import Path

from ..assignment import Assignment
from ..glsl import ShaderSource
from ..grading.session import Session
from ..grading.worker import grade_inline
from ..reference import Model, reference_sources, variants
from ..results import GradeResult
from ..submission import Submission
from .mutate import flatten

# (label, expected mistake id, (what the flattened reference says, what the student writes instead), ...)
FIXED_INPUTS = (
    ("exponent hard-coded to 10", "shininess-ignored", (("float n = shininess;", "float n = 10.0;"),)),
    ("exponent hard-coded to 50", "shininess-ignored", (("float n = shininess;", "float n = 50.0;"),)),
    ("white light hard-coded", "ignored-lightColor", (("vec3 light = lightColor.rgb;", "vec3 light = vec3(1.0);"),)),
    ("white highlight hard-coded", "specular-colour-ignored", (("specularColor.rgb", "vec3(1.0)"),)),
    ("light from a fixed direction", "ignored-lightPosition",  # and no distance: the light is nowhere
     (("vec3 L = normalize(lightInEye - pointInEye);", "vec3 L = normalize(vec3(1.0, 1.0, 1.0));"),
      ("float d = length(lightInEye - pointInEye);", "float d = 0.0;"))),
)


# the buggy fixtures of tests/fixtures/submissions (graded on `phong`) and the mistake each makes
FIXTURE_MISTAKES = {
    "light_not_in_eye_space": "light-not-in-eye-space",
    "light_moved_by_model_matrix": "light-moved-by-model-matrix",
    "normal_not_transformed": "normal-not-transformed",
    "normal_not_renormalised": "normal-not-renormalised",
    "reflect_sign_flipped": "reflect-sign-flipped",
    "blinn_instead_of_phong": "blinn-half-vector",
    "pow_of_negative_base": "no-clamp-before-pow",
    "specular_without_light_color": "specular-without-light-colour",
    "ambient_times_ndotl": "ambient-times-ndotl",
    "shininess_ignored": "shininess-ignored",
    "diffuse_term_dropped": "diffuse-dropped",
    "per_vertex_lighting_in_phong": "per-vertex-lighting-in-phong",
}


@dataclass(frozen=True)
class Trial:
    label: str
    expected: str
    result: GradeResult

    @property
    def top(self) -> str:
        """The submission's story: the first finding that explains most of the scenes where its
        render differs (what every channel names as its mistake), or "-" (none named)."""
        return next((f.mistake for f in self.result.findings if f.explains), "-")

    @property
    def verdict(self) -> str:
        return "right" if self.top == self.expected else "none" if self.top == "-" else "wrong"


def submissions(assignment: Assignment) -> list[tuple[str, str, ShaderSource, ShaderSource]]:
    """(label, expected mistake, vertex, fragment): each counted catalogue mistake, and each fixed
    input the assignment's model reads."""
    spec = assignment.spec
    default = variants(spec)[0]
    out = [(f"catalogue: {m.id}", m.id, *m.sources(Model.of(spec), default))
           for m in assignment.mistakes]
    vs, fs = reference_sources(Model.of(spec), default)
    flat = {"vertex": flatten(vs.text), "fragment": flatten(fs.text)}
    known = {m.id for m in assignment.mistakes} | {"ignored-lightColor", "ignored-lightPosition"}
    for label, expected, edits in FIXED_INPUTS:
        texts = dict(flat)
        for old, new in edits:
            texts = {k: t.replace(old, new) for k, t in texts.items()}
        if texts != flat and expected in known:
            out.append((f"fixed input: {label}", expected, replace(vs, text=texts["vertex"]),
                        replace(fs, text=texts["fragment"])))
    return out


def trials(assignment: Assignment, session: Session) -> list[Trial]:
    out = []
    for label, expected, vs, fs in submissions(assignment):
        sub = Submission(folder=label, vertex=vs, fragment=fs)
        out.append(Trial(label, expected, grade_inline(assignment, sub, session=session)[0]))
    return out


def fixture_trials(assignment: Assignment, session: Session, folder: Path) -> list[Trial]:
    """The buggy fixtures in `folder`, graded."""
    from ..submission import load_submission

    return [Trial(f"fixture: {name}", expected,
                  grade_inline(assignment, load_submission(folder / name, assignment.spec.files), session=session)[0])
            for name, expected in FIXTURE_MISTAKES.items()]


def table(rows: list[Trial]) -> str:
    lines = [f"{'submission':<52} {'expected':<32} {'top diagnosis':<32} verdict"]
    lines += [f"{t.label:<52} {t.expected:<32} {t.top:<32} {t.verdict}" for t in rows]
    c = Counter(t.verdict for t in rows)
    lines.append(f"right {c['right']}, wrong {c['wrong']}, none {c['none']} of {len(rows)}")
    return "\n".join(lines)
