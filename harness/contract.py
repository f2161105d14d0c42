"""The contract between the harness and a student's shaders (docs/contract.md).

The harness knows each value by its *role* (canonical name from the lecture, roles.py). A
student's program is bound by role through an alias table, with lossless type adaptation.
Everything here is pure: the renderer describes the linked program as plain `ActiveVar`s and
gets a `BindingPlan` back.
"""

from __future__ import annotations

import functools
import re
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from .glsl import SourceProblem
from .roles import (
    ATTRIBUTES,
    COMPONENTS,
    DERIVED,
    LIGHT_ROLES,
    SAMPLER_TYPES,
    STRUCT_GROUPS,
    UNIFORMS,
    Role,
    base_role,
    slot_key,
)


def _norm(name: str) -> str:
    return name.replace("_", "").lower()


def _distance(a: str, b: str) -> int:
    """Edit distance (insertions, deletions, substitutions), for "did you mean"."""
    row = list(range(len(b) + 1))
    for i, ca in enumerate(a, 1):
        prev, row[0] = row[0], i
        for j, cb in enumerate(b, 1):
            prev, row[j] = row[j], min(row[j] + 1, row[j - 1] + 1, prev + (ca != cb))
    return row[-1]


@functools.lru_cache(maxsize=8192)
def common_run(a: str, b: str) -> int:
    """The length of the longest run of letters two names share (how much a name looks like a
    role's: inference and init rank candidates by it). Kept: init asks for the same few hundred
    pairs tens of thousands of times (every constant's candidates against every role's aliases)."""
    best, row = 0, [0] * (len(b) + 1)
    for ca in a:
        prev = 0
        for j, cb in enumerate(b, 1):
            cur = row[j]
            row[j] = prev + 1 if ca == cb else 0
            best = max(best, row[j])
            prev = cur
    return best


MIN_STRIPPED = 3  # `u`/`a`/`in` prefixes come off only when this many letters remain (`up` is not `P`)


@dataclass(frozen=True)
class AliasTable:
    """Name -> role. Matching ignores case and underscores, and a `u`, `a` or `in` prefix.

    Single-letter aliases (`M`, `V`, `P`, `n`) match only exactly: a stray `m` or `p` is not a
    matrix, and no prefix is taken off a name that would leave one or two letters.
    """

    by_name: dict[str, Role]
    exact: dict[str, Role]

    @classmethod
    def build(cls, roles: tuple[Role, ...], extra: dict[str, list[str]] | None = None) -> AliasTable:
        table: dict[str, Role] = {}
        exact: dict[str, Role] = {}
        for role in roles:
            for alias in (role.name, *role.aliases, *(extra or {}).get(role.name, [])):
                if len(alias) == 1:
                    exact.setdefault(alias, role)
                else:
                    table.setdefault(_norm(alias), role)
        return cls(table, exact)

    def lookup(self, name: str) -> Role | None:
        if "." in name:
            return self._member(*name.rsplit(".", 1))
        if name in self.exact:
            return self.exact[name]
        key = _norm(name)
        if key in self.by_name:
            return self.by_name[key]
        for prefix in ("u", "a", "in"):  # uLightPosition, aNormal, inNormal
            rest = key[len(prefix):]
            if key.startswith(prefix) and len(rest) >= MIN_STRIPPED and rest in self.by_name:
                return self.by_name[rest]
        return None

    def _member(self, struct: str, member: str) -> Role | None:
        """A struct member as the driver names it: `light.position` is lightPosition, `material.diffuse`
        diffuseColor; a member of a struct of neither kind (`u.shininess`) by its own name."""
        base = _norm(struct.split(".")[-1].split("[")[0])
        group = next((g for word, g in STRUCT_GROUPS if word in base), None)
        if group is not None:
            joined = self.by_name.get(_norm(group + member))
            if joined is not None or group == "light":  # a light's `diffuse` is its colour, never the material's
                return joined
        return self.lookup(member) if member else None

    def locate(self, name: str, first_number: int = 1) -> tuple[Role, str] | None:
        """A role and the light it belongs to (its slot: "" the first light, "2" the third, "point1"
        the second point light): `lights[2].position`, `pointLights[1].diffuse`, `spotLight.cutOff`,
        `lightPosition2` and `light2Color` (numbered from `first_number`), `spotLightColor`. A name of no
        light is its role's, slot ""; a later element of a struct array of no light's role is None."""
        if "." in name:
            struct, member = name.rsplit(".", 1)
            role = self._member(struct, member)
            if role is None:
                return None
            index = re.search(r"\[(\d+)\]", struct)
            head = struct.split("[")[0].split(".")[-1]
            k = int(index.group(1)) if index else None
            if k is None:
                numbered = re.fullmatch(r"(.*?)_?(\d+)", head)
                if numbered and _norm(numbered.group(1)) and role.name in LIGHT_ROLES:
                    k, head = int(numbered.group(2)) - first_number, numbered.group(1)
            if role.name not in LIGHT_ROLES:
                return (role, "") if not k else None
            return role, _slot(_kind_of(head), k or 0)
        role = self.lookup(name)
        if role is not None:
            kind = _kind_of(name) if role.name in LIGHT_ROLES else None
            return role, _slot(kind, 0)
        for rest, k in _numbered(name):
            role = self.lookup(rest)
            if role is not None and role.name in LIGHT_ROLES and k >= first_number:
                return role, _slot(_kind_of(rest), k - first_number)
        kind = _kind_of(name)
        if kind is not None:
            word = next(w for w, _ in _KIND_WORDS if _norm(name).startswith(w))
            role = self.lookup(name[len(word):]) if len(name) > len(word) else None
            if role is not None and role.name in LIGHT_ROLES:
                return role, _slot(kind, 0)
        return None

    def first_number(self, names: list[str]) -> int:
        """Whether a program numbers its lights from 0 or from 1 (`light0Position`, `lightPosition1`): from 0
        where a light's name has the number 0 outside brackets."""
        for name in names:
            head, _, member = name.partition(".")
            for rest, k in _numbered(head.split("[")[0]):
                role = self._member(rest, member.rsplit(".", 1)[-1]) if member else self.lookup(rest)
                if k == 0 and role is not None and role.name in LIGHT_ROLES:
                    return 0
        return 1

    def locate_array(self, name: str) -> tuple[Role, str | None] | None:
        """An array of one role's values, one per light (`lightPositions[4]`, `pointLightColors[4]`):
        the role and the kind of light its elements are (None: the lights in order)."""
        singular = re.sub(r"(?i)lights", lambda m: m.group(0)[:-1], name, count=1)
        for candidate in dict.fromkeys((name, name[:-1] if name.endswith("s") else name, singular,
                                        singular[:-1] if singular.endswith("s") else singular)):
            found = self.locate(candidate)
            if found is not None and found[0].name in LIGHT_ROLES:
                return found[0], _kind_of(candidate)
        return None

    def suggest(self, name: str, glsl_type: str | None = None) -> str | None:
        """A role of the declared type whose name or alias is a typo away from `name` (none for
        short names). Not a typo: another first letter (`light` is no `right`), or the name the
        alias's last word (`Position` is not `cPosition`, the camera's)."""
        key = _norm(name)
        if len(key) < 4:
            return None
        allowed = max(1, len(key) // 5)
        best = min(((d, role.name) for alias, role in self.by_name.items() if len(alias) >= 4
                    and (glsl_type is None or glsl_type == role.glsl_type or glsl_type in role.accepts)
                    and alias[0] == key[0] and not (alias != key and alias.endswith(key))
                    for d in (_distance(key, alias),) if d <= allowed), default=None)
        return best[1] if best else None


# words that make a light's name say its kind (LearnOpenGL's `dirLight`, `pointLights`, `spotLight`)
_KIND_WORDS = (("directional", "directional"), ("dir", "directional"), ("sun", "directional"),
               ("point", "point"), ("spot", "spot"), ("flash", "spot"), ("torch", "spot"))


def _kind_of(name: str) -> str | None:
    key = _norm(name)
    return next((kind for word, kind in _KIND_WORDS if key.startswith(word) and len(key) > len(word)), None)


def _slot(kind: str | None, k: int) -> str:
    return f"{kind}{k}" if kind else ("" if k == 0 else str(k))


def _numbered(name: str) -> list[tuple[str, int]]:
    """`lightPosition2` -> ("lightPosition", 2); `light_1_color` -> ("light_color", 1): each run of digits
    taken out, the last first."""
    out = []
    for m in reversed(list(re.finditer(r"_?(\d+)_?", name))):
        joiner = "_" if m.group(0).startswith("_") and m.group(0).endswith("_") and m.end() < len(name) else ""
        rest = name[:m.start()] + joiner + name[m.end():]
        if rest and len(m.group(1)) <= 2:
            out.append((rest, int(m.group(1))))
    return out


def value_of(values: dict[str, np.ndarray], key: str) -> np.ndarray:
    """A role's value in one render (scene.value_of). The scene module is imported only for a light
    slot the scene has no light for: the render server binds uniforms, and importing the scene
    model (with pydantic's annotations) would delay its start by about 25 ms."""
    v = values.get(key)
    if v is not None:
        return v
    from .scene import value_of as lights_off

    return lights_off(values, key)


@dataclass(frozen=True)
class ActiveVar:
    """One active uniform or attribute of a linked program, as the driver reports it."""

    name: str
    glsl_type: str
    is_attribute: bool
    length: int = 1  # an array's active elements (`uniform vec4 lightPositions[4]` is one name)


@dataclass(frozen=True)
class Binding:
    role: str  # the role (roles.slot_key: `lightColor@2` for the third light's); a constant's name
    name: str  # the student's name for it
    glsl_type: str  # as declared (of each element, for an array)
    alias: bool  # bound through an alias rather than the canonical name
    adapted: bool  # declared type differs from the canonical one
    elements: tuple[str, ...] = ()  # an array's: each element's role, one light each
    value: float | None = None  # a constant inferred from the render (grading/infer.py), not the assignment's
    inferred: bool = False  # bound by the render (grading/infer.py), not by its name


@dataclass(frozen=True)
class SamplerBinding:
    name: str
    glsl_type: str
    unit: int  # texture unit
    textured: bool  # every scene gives it a texture (or it is a map); otherwise it gets a 1x1 white one
    roles: tuple[str, ...] = ()  # a lighting map's: the material colours it stands for (map_colour)


@dataclass(frozen=True)
class Unbound:
    """An active variable nothing sets: it reads 0 (a uniform) or (0, 0, 0, 1) (an attribute)."""

    name: str
    glsl_type: str
    is_attribute: bool
    file: str
    line: int | None
    why: str  # "unknown" | "type" (a role's name, another type) | "texture" (a sampler with no texture)
    # | "array" (a later element of an array of lights: the scenes light with the first)


@dataclass(frozen=True)
class BindingPlan:
    attributes: tuple[Binding, ...]
    uniforms: tuple[Binding, ...]
    problems: tuple[SourceProblem, ...] = ()  # contract errors: the program cannot be graded
    warnings: tuple[SourceProblem, ...] = ()  # likely bugs, reported but not fatal
    constants: tuple[Binding, ...] = ()  # the assignment's `uniforms:` (flags, modes), set by exact name
    samplers: tuple[SamplerBinding, ...] = ()
    unbound: tuple[Unbound, ...] = ()
    dropped: tuple[str, ...] = ()  # roles' uniforms declared but removed by the compiler (never used)

    @property
    def ok(self) -> bool:
        return not self.problems

    def roles(self) -> set[str]:
        """The roles the program reads, a derived one's parts included (a product reads the light),
        and the material colours its lighting maps stand for."""
        bound = {base_role(k) for b in self.uniforms for k in (b.elements or (b.role,))}
        bound |= {r for s in self.samplers for r in s.roles}
        return bound.union(*(DERIVED.get(r, ()) for r in bound))


def provided_summary() -> str:
    attrs = ", ".join(f"{r.glsl_type} {r.name}" for r in ATTRIBUTES)
    unis = ", ".join(f"{r.glsl_type} {r.name}" for r in UNIFORMS)
    return f"attributes: {attrs}; uniforms: {unis}"


def fits_constant(glsl_type: str, components: int) -> bool:
    """Whether a constant of `components` numbers can be sent to a uniform of `glsl_type`."""
    return COMPONENTS.get(glsl_type) == components


Where = dict[str, tuple[str, str, int]]  # name -> (type, file, line) as the sources declare it


def plan_bindings(
    active: list[ActiveVar],
    declared: Where,
    *,
    extra_aliases: dict[str, list[str]] | None = None,
    constants: dict[str, int] | None = None,
    textures: frozenset[str] = frozenset(),
    maps: dict[str, tuple[str, ...]] | None = None,
    attributes: Where | None = None,
    vertex_file: str = "vertex shader",
    read: Callable[[str], bool] | None = None,
) -> BindingPlan:
    """Bind a linked program's active variables to roles.

    `declared` maps every uniform name the sources declare to (type, file, line): a declared,
    role-bound uniform that is not active was optimised away, which nearly always means the
    student computed something and never used it. `constants` are the assignment's `uniforms:`
    (name -> number of components), set by their exact name before any role; `textures` the
    samplers every scene gives a texture; `maps` the samplers that stand for a material colour
    (sampler -> role); `attributes` where the attributes are declared. `read`
    tells whether the code reads an active name (glsl.Reads; None: all are read): of two names for one
    role, one the code never reads is no second name (a struct's unread member, which Mesa keeps
    active with the members read), and only two that are both read are an error.
    """
    attr_table = AliasTable.build(ATTRIBUTES, extra_aliases)
    uni_table = AliasTable.build(UNIFORMS, extra_aliases)
    constants = constants or {}
    problems: list[SourceProblem] = []
    warnings: list[SourceProblem] = []
    unbound: list[Unbound] = []

    def where(var: ActiveVar) -> tuple[str, int | None]:
        # a struct member is declared where its struct variable is (`uniform Material material;`)
        d = (attributes or {}).get(var.name) if var.is_attribute else \
            declared.get(var.name) or declared.get(var.name.split(".")[0].split("[")[0])
        return (d[1], d[2]) if d else (vertex_file, None)

    def leave_unset(var: ActiveVar, why: str, message: str) -> None:
        file, line = where(var)
        unbound.append(Unbound(var.name, var.glsl_type, var.is_attribute, file, line, why))
        warnings.append(SourceProblem(file, line, message, "contract"))

    def unset_words(var: ActiveVar) -> str:
        return ("every vertex reads (0, 0, 0, 1) there, as GL defines for an attribute with no data"
                if var.is_attribute else "it stays 0")

    numbers_from = uni_table.first_number([v.name for v in active if not v.is_attribute])

    def bind(var: ActiveVar, table: AliasTable, kind: str, seen: dict[str, Binding]) -> None:
        file, line = where(var)
        elements: tuple[str, ...] = ()
        if var.is_attribute:
            role, slot = table.lookup(var.name), ""
        elif var.length > 1:  # vec4 lightPositions[4]: one element per light
            found = table.locate_array(var.name)
            role = found[0] if found else table.lookup(var.name)
            if found:
                elements = tuple(slot_key(found[0].name, _slot(found[1], i)) for i in range(var.length))
            elif role is not None:  # an array of another role (vec4 diffuseColor[2]): each element its value
                elements = (role.name,) * var.length
            slot = ""
        else:
            located = table.locate(var.name, numbers_from)
            if located is None and "." not in var.name:  # an array of lights with one element in use
                array = table.locate_array(var.name)
                located = (array[0], _slot(array[1], 0)) if array else None
            if located is None and re.search(r"\[([1-9]\d*)\]", var.name):
                # a later element of an array of something else than lights (lights[1].shininess): off
                unbound.append(Unbound(var.name, var.glsl_type, var.is_attribute, file, line, "array"))
                return
            role, slot = located if located else (None, "")
        if role is None:
            hint = table.suggest(var.name, var.glsl_type)
            verb = "feeds" if var.is_attribute else "sets"
            leave_unset(var, "unknown", f"{kind} `{var.name}` is not one the harness {verb}, so {unset_words(var)}"
                        + (f"; did you mean `{hint}`?" if hint else " (see docs/contract.md for the names)"))
            return
        if var.glsl_type != role.glsl_type and var.glsl_type not in role.accepts:
            accepted = " or ".join((role.glsl_type, *role.accepts))
            if role.strict and _norm(var.name) == _norm(role.name):
                problems.append(SourceProblem(
                    file, line,
                    f"{kind} `{var.name}` ({role.meaning}) is declared `{var.glsl_type}`, but the harness provides "
                    f"it as {accepted}; change the declaration.", "contract"))
            else:  # a name that only resembles a role: not that role
                leave_unset(var, "type", f"{kind} `{var.name}` is declared `{var.glsl_type}`, so it is not "
                            f"{role.name} ({role.meaning}, a {accepted}), and nothing else the harness provides "
                            f"has that name: {unset_words(var)}")
            return
        key = elements[0] if elements else slot_key(role.name, slot)
        binding = Binding(key, var.name, var.glsl_type, var.name != role.name, var.glsl_type != role.glsl_type,
                          elements)
        clash = next((seen[claimed[k]] for k in (elements or (key,)) if k in claimed), None)
        if clash is not None:
            other = clash.name
            if read is not None and not (read(var.name) and read(other)):
                if read(var.name):  # the one the code reads is the student's name for the role
                    del seen[clash.role]
                    for k in clash.elements or (clash.role,):
                        del claimed[k]
                    claim(seen, binding)
                return
            meaning = role.meaning + ("" if key == role.name else f", of light {_light_words(key)}")
            problems.append(SourceProblem(
                file, line,
                f"both `{other}` and `{var.name}` mean {role.name} ({meaning}); keep one of them.", "contract"))
            return
        claim(seen, binding)

    claimed: dict[str, str] = {}  # each light's role -> the binding that sets it (an array sets several)

    def claim(seen: dict[str, Binding], binding: Binding) -> None:
        seen[binding.role] = binding
        for k in binding.elements or (binding.role,):
            claimed[k] = binding.role

    attrs: dict[str, Binding] = {}
    unis: dict[str, Binding] = {}
    consts: list[Binding] = []
    samplers: list[SamplerBinding] = []
    for var in active:
        if var.is_attribute:
            bind(var, attr_table, "attribute", attrs)
        elif var.name in constants:
            if fits_constant(var.glsl_type, constants[var.name]):  # an array's elements each the constant
                consts.append(Binding(var.name, var.name, var.glsl_type, False, False,
                                      (var.name,) * var.length if var.length > 1 else ()))
            else:
                n = constants[var.name]
                leave_unset(var, "type", f"uniform `{var.name}` is declared `{var.glsl_type}`, but the assignment "
                            f"sets it to {'one number' if n == 1 else f'{n} numbers'}, so it stays 0")
        elif var.glsl_type.startswith(("sampler", "isampler", "usampler")):
            stands = (maps or {}).get(var.name, ()) if var.glsl_type == "sampler2D" else ()
            textured = var.name in textures or bool(stands)
            samplers.append(SamplerBinding(var.name, var.glsl_type, len(samplers), textured, stands))
            if var.glsl_type not in SAMPLER_TYPES:
                leave_unset(var, "texture", f"sampler `{var.name}` ({var.glsl_type}) gets no texture, so it reads 0: "
                            "the harness binds only sampler2D and samplerCube")
            elif not textured:
                leave_unset(var, "texture", f"sampler `{var.name}` gets a 1x1 white texture: textures are not "
                            "graded, only the lighting")
        else:
            bind(var, uni_table, "uniform", unis)

    if "vPosition" not in attrs:
        problems.append(SourceProblem(
            vertex_file, None,
            "the vertex shader has no position attribute the harness can feed (expected `attribute vec4 "
            "vPosition;` or `in vec4 vPosition;`, and it must be used for gl_Position). The harness provides "
            + provided_summary() + ".", "contract"))
    if "vNormal" not in attrs:
        warnings.append(SourceProblem(
            vertex_file, None,
            "the vertex shader does not use the normal attribute `vNormal`, so nothing it computes can depend on "
            "the surface orientation (is the lighting missing?).", "contract"))

    active_names = {v.name for v in active}
    dropped: list[str] = []
    for name, (_, file, line) in sorted(declared.items(), key=lambda kv: (kv[1][1], kv[1][2])):
        role = uni_table.lookup(name)
        if name not in active_names and role is not None:
            dropped.append(name)
            warnings.append(SourceProblem(
                file, line,
                f"`{name}` ({role.meaning}) is declared but never used: the compiler removed it. "
                "A computed value that never reaches the output is a likely bug.", "contract"))

    return BindingPlan(tuple(attrs.values()), tuple(unis.values()), tuple(problems), tuple(warnings),
                       tuple(consts), tuple(samplers), tuple(unbound), tuple(dropped))


def _light_words(key: str) -> str:
    """`lightColor@2` -> "3"; `lightColor@point1` -> "point 2" (as a student counts them)."""
    slot = key.split("@", 1)[1] if "@" in key else "0"
    m = re.fullmatch(r"([a-z]*)(\d+)", slot)
    return f"{m.group(1)} {int(m.group(2)) + 1}".strip() if m else slot


def map_colour(sampler: SamplerBinding, values: dict[str, np.ndarray]) -> np.ndarray:
    """A lighting map's colour in one render: the first of its material colours that render has on
    (the diffuse map is the ambient colour in the ambient term's render), or black."""
    for role in sampler.roles:
        v = np.asarray(values[role], dtype="f4").reshape(-1)[:3]
        if v.any():
            return v
    return np.zeros(3, dtype="f4")


def zero_terms(values: dict[str, np.ndarray], keep: str, held: frozenset[str] = frozenset()) -> dict[str, np.ndarray]:
    """Canonical values with every term but `keep` switched off (term checks). The `held` roles, which
    the framework fixes, stay: where kd = ks = 1 always, a program may read either for the other,
    and the colours switch the terms off all the same."""
    out = dict(values)
    for key, value in values.items():
        role = _BY_NAME.get(base_role(key))
        if role is not None and role.term and role.name not in DERIVED and role.name not in held \
                and keep not in role.term.split():
            out[key] = np.zeros_like(value)
    return out


_BY_NAME = {r.name: r for r in UNIFORMS}


def adapt(binding: Binding, values: dict[str, np.ndarray]) -> np.ndarray:
    """The bytes-ready value for one binding, converted losslessly to the declared type."""
    if binding.elements:  # an array: each element as its own binding, one after the other
        return np.concatenate([adapt(Binding(k, binding.name, binding.glsl_type, binding.alias, binding.adapted),
                                     values) for k in binding.elements])
    t = binding.glsl_type
    if binding.role == "kCoeff":
        v = np.array([values["ka"], values["kd"], values["ks"], 0.0], dtype="f4")
        return v[:4 if t == "vec4" else 3]
    role = base_role(binding.role)
    if role in DERIVED:  # a product light x coefficient x material, alpha 1 as Angel's code makes it
        slot = binding.role[len(role):]  # the light's (`diffuseProduct@2` is the third light's)
        parts = [r + slot if r in LIGHT_ROLES else r for r in DERIVED[role]]
        light, k, material = (np.asarray(value_of(values, r), dtype="f4") for r in parts)
        rgb = light.reshape(-1)[:3] * float(k) * material.reshape(-1)[:3]
        return np.append(rgb, 1.0).astype("f4")[:4 if t == "vec4" else 3]
    v = np.asarray(value_of(values, binding.role), dtype="f4")
    if binding.role == "normalMatrix" and t == "mat4":
        m = np.eye(4, dtype="f4")
        m[:3, :3] = v
        return m.T.copy()  # GL reads matrices column-major
    if t in ("mat3", "mat4"):
        return v.T.copy()
    if t == "int":
        return np.array([int(round(float(v)))], dtype="i4")
    if t in ("vec3", "vec4") and v.ndim == 0:  # a coefficient declared as a vector: splat
        return np.full(int(t[-1]), float(v), dtype="f4")
    if t == "vec3":
        return v.reshape(-1)[:3].copy()
    return v.reshape(-1)


def adapt_constant(binding: Binding, value: np.ndarray | None) -> np.ndarray:
    """An assignment constant as the declared type reads it (0 in a scene that does not set it).

    Matrices are given column-major, as GL stores them, so they go up as written.
    """
    t = binding.glsl_type
    dtype = "f4" if t.startswith(("float", "vec", "mat")) else "u4" if t.startswith("u") else "i4"
    copies = max(1, len(binding.elements))  # an array: every element the constant
    if value is None:
        return np.zeros(COMPONENTS[t] * copies, dtype=dtype)
    v = np.asarray(value, dtype="f8").reshape(-1)
    if t.startswith(("bool", "bvec")):
        out: np.ndarray = np.tile((v != 0).astype(dtype), copies)
        return out
    return np.tile((v if dtype == "f4" else np.rint(v)).astype(dtype), copies)


def constant_of(binding: Binding, values: dict[str, np.ndarray]) -> np.ndarray:
    """A constant's bytes-ready value in one render: the assignment's (by its name), or the one
    inferred for this submission."""
    return adapt_constant(binding, np.array(binding.value) if binding.value is not None else values.get(binding.name))


def lossy_int_warning(binding: Binding, values: dict[str, np.ndarray]) -> str | None:
    if binding.glsl_type == "int" and not binding.elements:
        v = float(value_of(values, binding.role))
        if abs(v - round(v)) > 1e-6:
            return f"`{binding.name}` is an int, so the exponent {v:g} was rounded to {round(v)}"
    return None

