"""The contract between the harness and a student's shaders (docs/contract.md).

The harness knows each value by its *role* (canonical name from the lecture, roles.py). A
student's program is bound by role through an alias table, with lossless type adaptation.
Everything here is pure: the renderer describes the linked program as plain `ActiveVar`s and
gets a `BindingPlan` back.
"""

from __future__ import annotations

import re
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from .glsl import SourceProblem
from .roles import ATTRIBUTES, COMPONENTS, DERIVED, SAMPLER_TYPES, STRUCT_GROUPS, UNIFORMS, Role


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

    def suggest(self, name: str) -> str | None:
        """A role whose name or alias is a typo away from `name` (none for short names)."""
        key = _norm(name)
        if len(key) < 4:
            return None
        allowed = max(1, len(key) // 5)
        best = min(((d, role.name) for alias, role in self.by_name.items() if len(alias) >= 4
                    for d in (_distance(key, alias),) if d <= allowed), default=None)
        return best[1] if best else None


@dataclass(frozen=True)
class ActiveVar:
    """One active uniform or attribute of a linked program, as the driver reports it."""

    name: str
    glsl_type: str
    is_attribute: bool


@dataclass(frozen=True)
class Binding:
    role: str  # the role; for an assignment's constant (`uniforms:`), its name
    name: str  # the student's name for it
    glsl_type: str  # as declared
    alias: bool  # bound through an alias rather than the canonical name
    adapted: bool  # declared type differs from the canonical one


@dataclass(frozen=True)
class SamplerBinding:
    name: str
    glsl_type: str
    unit: int  # texture unit
    textured: bool  # every scene gives it a texture; otherwise it gets a 1x1 white one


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
        """The roles the program reads, a derived one's parts included (a product reads the light)."""
        bound = {b.role for b in self.uniforms}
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
    attributes: Where | None = None,
    vertex_file: str = "vertex shader",
    read: Callable[[str], bool] | None = None,
) -> BindingPlan:
    """Bind a linked program's active variables to roles.

    `declared` maps every uniform name the sources declare to (type, file, line): a declared,
    role-bound uniform that is not active was optimised away, which nearly always means the
    student computed something and never used it. `constants` are the assignment's `uniforms:`
    (name -> number of components), set by their exact name before any role; `textures` the
    samplers every scene gives a texture; `attributes` where the attributes are declared. `read`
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

    def bind(var: ActiveVar, table: AliasTable, kind: str, seen: dict[str, Binding]) -> None:
        role = table.lookup(var.name)
        file, line = where(var)
        later = re.search(r"\[([1-9]\d*)\]", var.name)
        if later:  # lights[1].colour: the scenes light with one, the first; the others stay off (the first is told)
            unbound.append(Unbound(var.name, var.glsl_type, var.is_attribute, file, line, "array"))
            return
        if role is None:
            hint = table.suggest(var.name)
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
        if role.name in seen:
            other = seen[role.name].name
            if read is not None and not (read(var.name) and read(other)):
                if read(var.name):  # the one the code reads is the student's name for the role
                    seen[role.name] = Binding(role.name, var.name, var.glsl_type, var.name != role.name,
                                              var.glsl_type != role.glsl_type)
                return
            problems.append(SourceProblem(
                file, line,
                f"both `{other}` and `{var.name}` mean {role.name} ({role.meaning}); keep one of them.", "contract"))
            return
        seen[role.name] = Binding(role.name, var.name, var.glsl_type, var.name != role.name,
                                  var.glsl_type != role.glsl_type)

    attrs: dict[str, Binding] = {}
    unis: dict[str, Binding] = {}
    consts: list[Binding] = []
    samplers: list[SamplerBinding] = []
    for var in active:
        if var.is_attribute:
            bind(var, attr_table, "attribute", attrs)
        elif var.name in constants:
            if fits_constant(var.glsl_type, constants[var.name]):
                consts.append(Binding(var.name, var.name, var.glsl_type, False, False))
            else:
                n = constants[var.name]
                leave_unset(var, "type", f"uniform `{var.name}` is declared `{var.glsl_type}`, but the assignment "
                            f"sets it to {'one number' if n == 1 else f'{n} numbers'}, so it stays 0")
        elif var.glsl_type.startswith(("sampler", "isampler", "usampler")):
            textured = var.name in textures
            samplers.append(SamplerBinding(var.name, var.glsl_type, len(samplers), textured))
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


def zero_terms(values: dict[str, np.ndarray], keep: str, held: frozenset[str] = frozenset()) -> dict[str, np.ndarray]:
    """Canonical values with every term but `keep` switched off (term checks). The `held` roles, which
    the framework fixes, stay: where kd = ks = 1 always, a program may read either for the other,
    and the colours switch the terms off all the same."""
    out = dict(values)
    for role in UNIFORMS:
        if role.term and role.name not in DERIVED and role.name not in held and keep not in role.term.split() \
                and role.name in values:
            out[role.name] = np.zeros_like(values[role.name])
    return out


def adapt(binding: Binding, values: dict[str, np.ndarray]) -> np.ndarray:
    """The bytes-ready value for one binding, converted losslessly to the declared type."""
    t = binding.glsl_type
    if binding.role == "kCoeff":
        v = np.array([values["ka"], values["kd"], values["ks"], 0.0], dtype="f4")
        return v[:4 if t == "vec4" else 3]
    if binding.role in DERIVED:  # a product light x coefficient x material, alpha 1 as Angel's code makes it
        light, k, material = (np.asarray(values[r], dtype="f4") for r in DERIVED[binding.role])
        rgb = light.reshape(-1)[:3] * float(k) * material.reshape(-1)[:3]
        return np.append(rgb, 1.0).astype("f4")[:4 if t == "vec4" else 3]
    v = np.asarray(values[binding.role], dtype="f4")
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
    if value is None:
        return np.zeros(COMPONENTS[t], dtype=dtype)
    v = np.asarray(value, dtype="f8").reshape(-1)
    if t.startswith(("bool", "bvec")):
        out: np.ndarray = (v != 0).astype(dtype)
        return out
    return (v if dtype == "f4" else np.rint(v)).astype(dtype)


def lossy_int_warning(binding: Binding, values: dict[str, np.ndarray]) -> str | None:
    if binding.glsl_type == "int":
        v = float(values[binding.role])
        if abs(v - round(v)) > 1e-6:
            return f"`{binding.name}` is an int, so the exponent {v:g} was rounded to {round(v)}"
    return None

