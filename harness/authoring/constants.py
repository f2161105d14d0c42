"""Values a solution's shaders hard-code where a framework would send a uniform. Pure.

An instructor's solution may write `const float shininess = 20.0;`, `vec3 ks = vec3(0.5);`,
`#define SHININESS 20.0` or `pow(max(dot(R, V), 0.0), 20.0)` instead of reading a uniform. For a
scene field whose role the program does not read, these are the candidate values, from the
names most like the role's; `init` keeps one only where the solution's renders then match the
reference (fit.py), and otherwise asks the instructor.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

from ..contract import common_run
from ..glsl import strip_comments
from ..roles import UNIFORMS
from ..scene import FIELD_ROLES

_NUMBER = r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?f?"
_VECTOR = rf"(?:vec[234])\s*\(\s*{_NUMBER}(?:\s*,\s*{_NUMBER})*\s*\)"
_LITERAL = rf"(?:{_VECTOR}|{_NUMBER})"
# `const float n = 20.0;`, `vec3 ks = vec3(0.5);` (a local or global initialised with a literal)
_DECLARED = re.compile(rf"\b(?:const\s+)?(?:(?:lowp|mediump|highp)\s+)?(?:float|int|vec[234])\s+(\w+)\s*=\s*"
                       rf"({_LITERAL})\s*;")
_DEFINE = re.compile(rf"^\s*#\s*define\s+(\w+)\s+\(?\s*({_LITERAL})\s*\)?\s*$", re.M)
_POW = re.compile(rf"\bpow\s*\((?:[^()]|\([^()]*(?:\([^()]*\)[^()]*)*\))*,\s*({_NUMBER})\s*\)")
_BY_ROLE = {r.name: r for r in UNIFORMS}
# the scene fields a shader may hard-code, and their roles: the lighting values, and the light's place
FIELDS = {**FIELD_ROLES, "light.position": ("lightPosition",)}
_COLOUR_FIELDS = {"light.color", "light.specular", "light.ambient", "material.ambient", "material.diffuse",
                  "material.specular"}


@dataclass(frozen=True)
class Constant:
    """A value the solution writes for a scene field, and where it was read."""

    field: str  # a FIELDS key: material.shininess
    value: float | tuple[float, ...]  # a number, or an RGBA colour
    how: str  # said in the assignment's comments: "`const float shininess = 20.0;` in phong.frag"
    named: bool = True  # read from a name like the field's role; False: the exponent of a pow, or a default
    space: str = "world"  # for the light's position: the space the shader uses it in


def literal_value(text: str) -> tuple[float, ...]:
    """The numbers of a literal: `20.0` -> (20.0,); `vec3(0.5)` -> (0.5, 0.5, 0.5)."""
    text = text.strip()
    m = re.match(r"vec([234])\s*\((.*)\)", text)
    if m is None:
        return (float(text.rstrip("fF")),)
    parts = tuple(float(p.strip().rstrip("fF")) for p in m.group(2).split(","))
    n = int(m.group(1))
    return parts * n if len(parts) == 1 else parts


def _as_field_value(field: str, numbers: tuple[float, ...]) -> float | tuple[float, ...] | None:
    if field == "light.position":  # a point: w = 1 unless the shader gives one
        return (*numbers, 1.0) if len(numbers) == 3 else numbers if len(numbers) == 4 else None
    if field in _COLOUR_FIELDS:
        if len(numbers) == 1:
            numbers = numbers * 3
        if len(numbers) == 3:
            numbers = (*numbers, 1.0)
        return numbers if len(numbers) == 4 and all(0 <= x <= 10 for x in numbers) else None
    if len(set(numbers)) == 1:  # `vec3 ks = vec3(0.5)`: one coefficient for every channel
        numbers = numbers[:1]
    if len(numbers) != 1 or numbers[0] < 0 or (field == "material.shininess" and numbers[0] <= 0):
        return None
    return numbers[0]


def _likeness(name: str, role: str) -> float:
    """How much a name looks like a role's name or an alias: the longest shared run of letters, as
    a share of the name (`n`, `SHININESS`, `specExp`)."""
    key = name.replace("_", "").lower()
    names = [a.replace("_", "").lower() for a in (role, *_BY_ROLE[role].aliases)]
    if key in names:
        return 1.0
    if len(key) <= 2:  # `n`, `ks`: only exactly (above)
        return 0.0
    best = max(common_run(key, n) for n in names)
    return best / len(key) if best >= 3 else 0.0


_TERM_WORDS = {"material.ka": ("ambient", "amb"), "material.kd": ("diffuse", "diff"),
               "material.ks": ("specular", "spec")}
_K_WORDS = ("strength", "coef", "coeff", "coefficient", "factor", "k", "reflectivity")


def _strength(name: str, field: str) -> float:
    """`specularStrength`, `ambient_coeff`, `kSpec`: a term's coefficient by its words (LearnOpenGL
    writes its strengths into the shader)."""
    if field not in _TERM_WORDS:
        return 0.0
    words = [w.lower() for w in re.findall(r"[A-Z]?[a-z]+|[A-Z]+(?![a-z])|\d+", name)]
    return 1.0 if any(w in _TERM_WORDS[field] for w in words) and any(w in _K_WORDS for w in words) else 0.0


SHORT = {"material.shininess": ("n", "ns", "exp", "alpha")}  # one-letter names the lecture's formulas use


def candidates(field: str, sources: dict[str, str]) -> list[Constant]:
    """The values `sources` (file name -> text) write for one scene field, the likeliest first:
    named literals like the field's role, the exponent of `pow` for the shininess, then what a
    shader without the value computes with (a coefficient of 1, a white colour)."""
    [role] = FIELDS[field]
    found: list[tuple[float, Constant]] = []
    for file, text in sources.items():
        clean = strip_comments(text)
        for pattern, form in ((_DECLARED, "`{0} = {1}`"), (_DEFINE, "`#define {0} {1}`")):
            for m in pattern.finditer(clean):
                name, lit = m.group(1), m.group(2)
                like = max(_likeness(name, role), 1.0 if name.lower() in SHORT.get(field, ()) else 0.0,
                           _strength(name, field))
                if pattern is _DEFINE and re.fullmatch(r"[-+]?\d+", lit) and like < 1.0:
                    continue  # `#define GATE_SPECULAR 0`: a switch, unless named as the value exactly
                value = _as_field_value(field, literal_value(lit))
                if like >= 0.6 and value is not None:
                    found.append((like, Constant(field, value, f"{form.format(name, lit)} in {file}")))
        if field == "material.shininess":
            for m in _POW.finditer(clean):
                value = _as_field_value(field, literal_value(m.group(1)))
                if value is not None and value != 1.0:
                    found.append((0.4, Constant(field, value, f"the exponent of `pow(..., {m.group(1)})` in {file}",
                                                False)))
    found.sort(key=lambda x: -x[0])
    out: list[Constant] = []
    for _, c in found:
        if all(c.value != o.value for o in out):
            out.append(c)
    default = (1.0, 1.0, 1.0, 1.0) if field in _COLOUR_FIELDS else \
        None if field in ("material.shininess", "light.position") else 1.0
    if default is not None and all(o.value != default for o in out):
        what = "white" if field in _COLOUR_FIELDS else "1"
        out.append(Constant(field, default, f"the shaders read no value for it: {what}, as if left out", False))
    return out
