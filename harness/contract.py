"""The contract between the harness and a student's shaders (design §3, docs/contract.md).

The harness knows each value by its *role* (canonical name from the lecture). A student's program
is bound by role through an alias table, with lossless type adaptation. Everything here is pure:
the renderer describes the linked program as plain `ActiveVar`s and gets a `BindingPlan` back.
"""

from __future__ import annotations

import difflib
from dataclasses import dataclass

import numpy as np

from harness.glsl import SourceProblem


@dataclass(frozen=True)
class Role:
    name: str  # canonical name, also what the reference shaders declare
    glsl_type: str  # canonical type
    meaning: str
    aliases: tuple[str, ...] = ()
    accepts: tuple[str, ...] = ()  # other declared types adapted without loss
    term: str | None = None  # the lighting term this value feeds: zeroed for term checks


def _r(name: str, t: str, meaning: str, aliases: str = "", accepts: str = "", term: str | None = None) -> Role:
    return Role(name, t, meaning, tuple(aliases.split()), tuple(accepts.split()), term)


ATTRIBUTES: tuple[Role, ...] = (
    _r("vPosition", "vec4", "vertex position in model space, w = 1",
       "position aPosition a_position vertexPosition inPosition in_position vertex vPos aPos pos", "vec3"),
    _r("vNormal", "vec3", "unit vertex normal in model space",
       "normal aNormal a_normal vertexNormal inNormal in_normal vNorm aNorm", "vec4"),
)

UNIFORMS: tuple[Role, ...] = (
    _r("modelMatrix", "mat4", "model -> world", "model modelMat model_matrix mModel mMatrix M uModelMatrix"),
    _r("viewMatrix", "mat4", "world -> eye (eye at the origin, looking down -z)",
       "view viewMat view_matrix camera cameraMatrix mView vMatrix V lookAt lookAtMatrix"),
    _r("projMatrix", "mat4", "eye -> clip",
       "projectionMatrix projection proj projMat projection_matrix perspectiveMatrix perspective mProjection "
       "pMatrix P"),
    _r("modelViewMatrix", "mat4", "viewMatrix * modelMatrix", "modelView mvMatrix MV model_view_matrix mv"),
    _r("mvpMatrix", "mat4", "projMatrix * viewMatrix * modelMatrix",
       "modelViewProjectionMatrix modelViewProjection MVP mvp_matrix"),
    _r("normalMatrix", "mat3", "inverse transpose of the upper 3x3 of viewMatrix * modelMatrix",
       "normalMat normal_matrix nMatrix", "mat4"),
    _r("lightPosition", "vec4", "light position in WORLD space, w = 1",
       "lightPos lightSourcePosition light_position lightPosition_world lPosition light_pos lightLocation "
       "lightSourcePos", "vec3"),
    _r("lightColor", "vec4", "light colour I_d (also I_s)",
       "lightSourceColor light_color lightColour lightIntensity lightDiffuse Id Il lightSourceColour", "vec3",
       term="diffuse specular"),
    _r("ambientLight", "vec4", "ambient light I_a",
       "ambientLightColor ambient_light ambientLightColour ambientIntensity Ia ambientLightIntensity", "vec3",
       term="ambient"),
    _r("ambientColor", "vec4", "material ambient colour O_a",
       "ambient ambient_color ambientColour Oa m_ambient materialAmbient ambientMaterial", "vec3", term="ambient"),
    _r("diffuseColor", "vec4", "material diffuse colour O_d",
       "diffuse diffuse_color diffuseColour Od m_diffuse materialDiffuse diffuseMaterial", "vec3", term="diffuse"),
    _r("specularColor", "vec4", "material specular colour O_s",
       "specColor specular specular_color specularColour specColour Os m_specular materialSpecular "
       "specularMaterial", "vec3", term="specular"),
    _r("shininess", "float", "specular exponent n",
       "specExp specularExponent specular_exponent sExponent exponent Ns shine specExponent materialShininess "
       "specPower specularPower", "int", term="specular"),
    _r("ka", "float", "ambient reflection coefficient k_a",
       "ambientReflectionCoefficient ambient_reflection_coefficient ambientCoefficient ambientCoeff kAmbient",
       "vec3 vec4", term="ambient"),
    _r("kd", "float", "diffuse reflection coefficient k_d",
       "diffuseReflectionCoefficient diffuse_reflection_coefficient diffuseCoefficient diffuseCoeff kDiffuse",
       "vec3 vec4", term="diffuse"),
    _r("ks", "float", "specular reflection coefficient k_s",
       "specularReflectionCoefficient specular_reflection_coefficient specularCoefficient specularCoeff "
       "kSpecular", "vec3 vec4", term="specular"),
    _r("kCoeff", "vec3", "(k_a, k_d, k_s) packed", "kCoeffs kCoefficients coefficients reflectionCoefficients",
       "vec4", term="ambient diffuse specular"),
    _r("attenuation", "vec3", "(constant, linear, quadratic) distance attenuation",
       "lightAttenuation attenuationCoefficients attenuationFactors"),
    _r("cameraPosition", "vec4", "eye position in WORLD space, w = 1",
       "eyePosition cameraPos eyePos viewPosition viewPos camPos eye camera_position", "vec3"),
)

def _norm(name: str) -> str:
    return name.replace("_", "").lower()


@dataclass(frozen=True)
class AliasTable:
    """Normalised name -> role. Matching ignores case and underscores, and a `u`/`u_` prefix."""

    by_name: dict[str, Role]

    @classmethod
    def build(cls, roles: tuple[Role, ...], extra: dict[str, list[str]] | None = None) -> AliasTable:
        table: dict[str, Role] = {}
        for role in roles:
            for alias in (role.name, *role.aliases, *(extra or {}).get(role.name, [])):
                table.setdefault(_norm(alias), role)
        return cls(table)

    def lookup(self, name: str) -> Role | None:
        key = _norm(name)
        if key in self.by_name:
            return self.by_name[key]
        for prefix in ("u", "a", "in"):  # uLightPosition, aNormal, inNormal
            if key.startswith(prefix) and key[len(prefix):] in self.by_name:
                return self.by_name[key[len(prefix):]]
        return None

    def suggest(self, name: str) -> str | None:
        close = difflib.get_close_matches(_norm(name), list(self.by_name), n=1, cutoff=0.75)
        return self.by_name[close[0]].name if close else None


@dataclass(frozen=True)
class ActiveVar:
    """One active uniform or attribute of a linked program, as the driver reports it."""

    name: str
    glsl_type: str
    is_attribute: bool


@dataclass(frozen=True)
class Binding:
    role: str
    name: str  # the student's name for it
    glsl_type: str  # as declared
    alias: bool  # bound through an alias rather than the canonical name
    adapted: bool  # declared type differs from the canonical one


@dataclass(frozen=True)
class BindingPlan:
    attributes: tuple[Binding, ...]
    uniforms: tuple[Binding, ...]
    problems: tuple[SourceProblem, ...] = ()  # contract errors: the program cannot be graded
    warnings: tuple[SourceProblem, ...] = ()  # likely bugs, reported but not fatal

    @property
    def ok(self) -> bool:
        return not self.problems

    def roles(self) -> set[str]:
        return {b.role for b in self.uniforms}


def provided_summary() -> str:
    attrs = ", ".join(f"{r.glsl_type} {r.name}" for r in ATTRIBUTES)
    unis = ", ".join(f"{r.glsl_type} {r.name}" for r in UNIFORMS)
    return f"attributes: {attrs}; uniforms: {unis}"


def plan_bindings(
    active: list[ActiveVar],
    declared: dict[str, tuple[str, str, int]],
    *,
    extra_aliases: dict[str, list[str]] | None = None,
    vertex_file: str = "vertex shader",
) -> BindingPlan:
    """Bind a linked program's active variables to roles.

    `declared` maps every uniform name the sources declare to (type, file, line): a declared,
    role-bound uniform that is not active was optimised away, which nearly always means the
    student computed something and never used it.
    """
    attr_table = AliasTable.build(ATTRIBUTES, extra_aliases)
    uni_table = AliasTable.build(UNIFORMS, extra_aliases)
    problems: list[SourceProblem] = []
    warnings: list[SourceProblem] = []

    def where(name: str) -> tuple[str, int | None]:
        d = declared.get(name)
        return (d[1], d[2]) if d else (vertex_file, None)

    def bind(var: ActiveVar, table: AliasTable, kind: str, seen: dict[str, Binding]) -> Binding | None:
        role = table.lookup(var.name)
        file, line = where(var.name)
        if role is None:
            hint = table.suggest(var.name)
            warnings.append(SourceProblem(
                file, line,
                f"{kind} `{var.name}` is not one the harness sets, so it stays 0"
                + (f"; did you mean `{hint}`?" if hint else " (see docs/contract.md for the names)"),
                "contract"))
            return None
        if var.glsl_type != role.glsl_type and var.glsl_type not in role.accepts:
            accepted = " or ".join((role.glsl_type, *role.accepts))
            problems.append(SourceProblem(
                file, line,
                f"{kind} `{var.name}` ({role.meaning}) is declared `{var.glsl_type}`, but the harness provides "
                f"it as {accepted}; change the declaration.", "contract"))
            return None
        if role.name in seen:
            other = seen[role.name].name
            problems.append(SourceProblem(
                file, line,
                f"both `{other}` and `{var.name}` mean {role.name} ({role.meaning}); keep one of them.", "contract"))
            return None
        b = Binding(role.name, var.name, var.glsl_type, var.name != role.name, var.glsl_type != role.glsl_type)
        seen[role.name] = b
        return b

    attrs: dict[str, Binding] = {}
    unis: dict[str, Binding] = {}
    for var in active:
        bind(var, attr_table if var.is_attribute else uni_table, "attribute" if var.is_attribute else "uniform",
             attrs if var.is_attribute else unis)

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
    for name, (_, file, line) in sorted(declared.items(), key=lambda kv: (kv[1][1], kv[1][2])):
        role = uni_table.lookup(name)
        if name not in active_names and role is not None:
            warnings.append(SourceProblem(
                file, line,
                f"`{name}` ({role.meaning}) is declared but never used: the compiler removed it. "
                "A computed value that never reaches the output is a likely bug.", "contract"))

    return BindingPlan(tuple(attrs.values()), tuple(unis.values()), tuple(problems), tuple(warnings))


def zero_terms(values: dict[str, np.ndarray], keep: str) -> dict[str, np.ndarray]:
    """Canonical values with every term but `keep` switched off (design §7, term checks)."""
    out = dict(values)
    for role in UNIFORMS:
        if role.term and role.name != "kCoeff" and keep not in role.term.split():
            out[role.name] = np.zeros_like(values[role.name])
    return out


def adapt(binding: Binding, values: dict[str, np.ndarray]) -> np.ndarray:
    """The bytes-ready value for one binding, converted losslessly to the declared type."""
    t = binding.glsl_type
    if binding.role == "kCoeff":
        v = np.array([values["ka"], values["kd"], values["ks"], 0.0], dtype="f4")
        return v[:4 if t == "vec4" else 3]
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


def lossy_int_warning(binding: Binding, values: dict[str, np.ndarray]) -> str | None:
    if binding.glsl_type == "int":
        v = float(values[binding.role])
        if abs(v - round(v)) > 1e-6:
            return f"`{binding.name}` is an int, so the exponent {v:g} was rounded to {round(v)}"
    return None

