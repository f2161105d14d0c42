"""What a course's set-up must be for its own solution to grade right, found from renders.

The search `init` runs (issue 26), each step kept only where the solution's renders then match
the reference better:
1. the set-up: each shipped assignment binds the solution's names its own way (and infers the
   names nothing sets, infer.py, with a wider budget than a grade's); small probe renders rank
   them, and of those that explain the solution equally, the one whose file names and order
   the solution's are wins;
2. the lighting model, only where that set-up does not already explain every scene: Phong's R·V
   or Blinn's N·H, diffuse only, the space the light arrives in, per vertex or per fragment, the
   normal's w, the clamps and gating (every combination accepted while searching, the one
   matched reported), each a coordinate of a descent from the set-up's own choices;
3. the values the shaders hard-code (constants.py): a scene field whose role the solution does
   not read takes the literal it writes, in every scene.
Every render here is the solution's own or the reference's: no student code runs.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Mapping
from dataclasses import dataclass, field, replace
from functools import lru_cache
from typing import Any

from ..assignment import Assignment, load_assignment
from ..contract import BindingPlan
from ..frame import Frame
from ..glsl import SourceProblem
from ..grading import compare as cmp
from ..grading import infer
from ..grading.run import no_value
from ..grading.session import Bound, Session, bind, plan_for
from ..reference import Variant, variants
from ..roles import UNIFORMS, base_role
from ..scene import SceneSpec, VariantsSpec
from ..submission import Submission
from . import constants

TIE = 0.002  # a change of the mean match fraction smaller than this is none
MATCHED = 0.999  # a scene the solution matches: nothing left to fit there
PROBE_SIZE = (64, 64)
# the roles that feed one term alone (a light colour feeds two, and tells nothing of the terms)
_ROLE_TERMS = {r.name: r.term for r in UNIFORMS if r.term and len(r.term.split()) == 1}
PROBE_SCENES = 4
INIT_RENDERS = 400  # probe renders inference may spend on the solution, per set-up tried
ALL_VARIANTS = VariantsSpec(clamp_diffuse=(True, False), gate_specular=(False, True),
                            normal_matrix=("inverse_transpose", "model_view"))


@dataclass(frozen=True)
class Finding:
    """One decision `init` took, and how sure it is: said beside the value in the YAML."""

    key: str  # the assignment key it sets (`specular_model`, `aliases.lightPosition`, `material.shininess`)
    value: Any
    how: str  # how it was found, in words
    sure: str  # "certain" | "likely" | "a guess"


@dataclass
class Fitted:
    """The set-up found: the assignment in memory, and what was decided on the way."""

    base: str  # the shipped assignment it started from
    assignment: Assignment
    bound: Bound
    findings: list[Finding] = field(default_factory=list)
    questions: list[str] = field(default_factory=list)
    fractions: list[float] = field(default_factory=list)  # per scene, the solution against the reference
    constants: dict[str, constants.Constant] = field(default_factory=dict)
    inferred: tuple[infer.Inferred, ...] = ()
    ranking: list[tuple[str, float]] = field(default_factory=list)  # the set-ups tried, by probe match
    added: list[tuple[str, SceneSpec]] = field(default_factory=list)  # scenes init made (more lights), by their source


Progress = Callable[[str], None]


def _quiet(_: str) -> None:
    pass


# -- candidates in memory --------------------------------------------------------------------------

def vary(a: Assignment, **changes: Any) -> Assignment:
    """The assignment with some of its spec's fields changed, its scenes completed to match."""
    spec = replace(a.spec, **changes)
    scenes = tuple(replace(s, light_space=spec.light_space, lighting_space=spec.lighting_space) for s in a.scenes)
    return Assignment(spec, scenes, a.folder, digest=a.digest)


def with_field(scene: SceneSpec, name: str, value: Any) -> SceneSpec:
    """A scene with one FIELD_ROLES field set (`material.shininess`); a light's is the first light's."""
    part, attr = name.split(".")
    return replace(scene, **{part: replace(getattr(scene, part), **{attr: value})})


def with_fields(a: Assignment, values: dict[str, Any]) -> Assignment:
    scenes = a.scenes
    for name, value in values.items():
        scenes = tuple(with_field(s, name, value) for s in scenes)
    return replace(a, scenes=scenes)


# -- measuring -------------------------------------------------------------------------------------

@dataclass
class Measure:
    """The solution's renders against the reference's, on one session."""

    session: Session
    submission: Submission

    problems: list[str] = field(default_factory=list)  # why it did not bind, where it did not

    program: Bound | None = None  # compiled once: each set-up binds its names its own way

    def bind(self, a: Assignment) -> Bound | None:
        vs, fs = self.submission.vertex, self.submission.fragment
        assert vs and fs
        if self.program is not None and self.program.program.generation == self.session.gl.generation:
            bound: Bound | list[SourceProblem] = Bound(self.program.program, plan_for(self.program.program, vs, fs, a))
        else:
            bound = bind(self.session.gl, vs, fs, a)
            if not isinstance(bound, list):
                self.program = bound
        if isinstance(bound, list):  # it does not compile or link: the same on every set-up
            self.problems[:] = [f"{p.file} line {p.line}: {p.message}" if p.line else f"{p.file}: {p.message}"
                                for p in bound]
            return None
        if not bound.plan.ok:
            self.problems.append(f"on `{a.id}`: " + "; ".join(p.message for p in bound.plan.problems))
        return bound

    def frame(self, a: Assignment, bound: Bound, scene: SceneSpec) -> Frame:
        """The solution's full render of a scene."""
        r, sp = self.session, self.session.scene_plan(a, scene)
        [frame] = r.gl.submit_passes(bound.program, bound.plan, r.mesh(scene), [sp.passes[0]], scene.size,
                                     scene.background, sp.state).result()
        return frame

    def fractions(self, a: Assignment, bound: Bound, scenes: Iterable[SceneSpec] | None = None) -> list[float]:
        """Per scene, the solution's full render against the nearest accepted reference variant."""
        r, out = self.session, []
        for scene in a.scenes if scenes is None else scenes:
            if no_value(bound.plan, scene):  # it reads a framework parameter this set-up's scene lacks
                out.append(0.0)
                continue
            frame, tol = self.frame(a, bound, scene), a.tolerance(scene).abs
            best = 0.0
            for v in r.scene_plan(a, scene).variants:  # the default first: where it matches, the rest need no render
                ref = r.reference_frames(a, scene, v, (None,))[0]
                best = max(best, cmp.match_fractions(frame, [ref], tolerance=tol, nan_matches_nan=True)[0])
                if best >= MATCHED:
                    break
            out.append(best)
        return out

    def nearest_variant(self, a: Assignment, bound: Bound) -> Variant:
        """The accepted variant the solution matches best over all scenes (the first of equals)."""
        every = variants(a.spec)
        totals = dict.fromkeys(every, 0.0)
        for scene in a.scenes:
            if no_value(bound.plan, scene):
                continue
            refs = [self.session.reference_frames(a, scene, v, (None,))[0] for v in every]
            got = cmp.match_fractions(self.frame(a, bound, scene), refs, tolerance=a.tolerance(scene).abs,
                                      nan_matches_nan=True)
            for v, f in zip(every, got, strict=True):
                totals[v] += f
        best = max(totals.values())
        return next(v for v in every if totals[v] >= best - 1e-9)


def _probe_scenes(a: Assignment) -> tuple[SceneSpec, ...]:
    visible = [s for s in a.scenes if not s.hidden] or list(a.scenes)
    return tuple(replace(s, id=f"{s.id}.probe", size=PROBE_SIZE) for s in visible[:PROBE_SCENES])


@lru_cache(maxsize=None)
def shipped(name: str) -> Assignment:
    """A shipped assignment, read once a process (init tries each on every solution)."""
    return load_assignment(name)


def _mean(xs: list[float]) -> float:
    return sum(xs) / len(xs) if xs else 0.0


# -- 1. the set-up ---------------------------------------------------------------------------------

@dataclass
class _Candidate:
    name: str
    assignment: Assignment
    bound: Bound
    inferred: tuple[infer.Inferred, ...]
    probe: float
    named: int  # where the solution's file names come in the set-up's lists (0: its own names)
    unknown: int  # names neither it nor inference binds
    untested: int  # terms the solution computes that the set-up's reference lacks


def _file_names(sub: Submission) -> tuple[str, str]:
    assert sub.vertex and sub.fragment
    return sub.vertex.file.rsplit("/", 1)[-1], sub.fragment.file.rsplit("/", 1)[-1]


def choose_base(m: Measure, names: list[str], progress: Progress = _quiet) -> list[_Candidate]:
    """The shipped set-ups ranked for the solution: those with every term it computes first, then
    by how much of the probe renders match, then
    by the solution's file names among the set-up's (its own first), then by names left unbound,
    then as listed."""
    out: list[_Candidate] = []
    checked = False
    vs_name, fs_name = _file_names(m.submission)
    for i, name in enumerate(names):
        progress(f"set-up {i + 1}/{len(names)}: {name}")
        a = shipped(name)
        bound = m.bind(a)
        if bound is None or not bound.plan.ok:
            continue
        if not out and not checked:  # one full render first: a shader that hangs stops init here, not 14 times
            m.fractions(a, bound, a.scenes[:1])
            checked = True
        bound, found = infer.infer(m.session, a, bound, max_renders=INIT_RENDERS, max_names=8, per_name=8)
        # the values the shaders write under their names in place: a set-up is ranked as it would grade
        probe = named_constants(m, replace(a, scenes=_probe_scenes(a)), bound)
        score = _mean(m.fractions(probe, bound))
        files = a.spec.files
        named = _place(vs_name, files.vertex) + _place(fs_name, files.fragment)
        unknown = sum(u.why == "unknown" for u in bound.plan.unbound)
        # a term the solution computes that the set-up's reference has not (a highlight on a diffuse
        # assignment, whose scenes may then show none) is one the set-up would not grade
        terms = {_ROLE_TERMS[r] for r in bound.plan.roles() if r in _ROLE_TERMS}
        untested = len(terms - set(a.spec.terms))
        out.append(_Candidate(name, a, bound, found, score, named, unknown, untested))
    order = {n: i for i, n in enumerate(names)}
    best = max((c.probe for c in out), default=0.0)
    # equals within a few probe pixels are told apart by the names
    out.sort(key=lambda c: (c.untested, -(round(c.probe, 2) if c.probe < best - 0.01 else round(best, 2)), c.named,
                            c.unknown, order[c.name]))
    return out


def _place(name: str, names: tuple[str, ...]) -> int:
    """Where a file name comes in a set-up's list: 0 for the framework's own name, more for the
    names it also takes, most for none."""
    lowered = [n.lower() for n in names]
    return lowered.index(name.lower()) if name.lower() in lowered else 50


# -- 2. the lighting model -------------------------------------------------------------------------

def _spaces() -> list[dict[str, Any]]:
    return [{"light_space": "world", "lighting_space": "eye"}, {"light_space": "eye", "lighting_space": "eye"},
            {"light_space": "world", "lighting_space": "world"}]


def _dimensions(a: Assignment, plan: BindingPlan) -> list[tuple[str, list[dict[str, Any]]]]:
    """Each open choice of the model, as the alternatives of the spec fields it sets."""
    dims: list[tuple[str, list[dict[str, Any]]]] = [
        ("specular_model", [{"specular_model": "phong"}, {"specular_model": "blinn"}]),
        ("diffuse_only", [{"diffuse_only": False}, {"diffuse_only": True}]),
        ("light_space", _spaces()),
        ("model", [{"model": "phong"}, {"model": "gouraud"}]),
    ]
    if any(b.glsl_type == "vec4" and b.role == "vNormal" for b in plan.attributes):
        dims.append(("normal_w", [{"normal_w": 1}, {"normal_w": 0}]))
    if any(light.attenuation != (1.0, 0.0, 0.0) or light.resolved_kind == "spot"
           for s in a.scenes for light in s.all_lights):
        dims.append(("attenuate_ambient", [{"attenuate_ambient": False}, {"attenuate_ambient": True}]))
    return dims


_WORDS: dict[str, dict[Any, str]] = {
    "specular_model": {"phong": "Phong's (R·V)^n", "blinn": "Blinn's halfway vector (N·H)^n"},
    "diffuse_only": {False: "ambient, diffuse and specular", True: "diffuse only"},
    "model": {"phong": "lit per fragment", "gouraud": "lit per vertex"},
    "normal_w": {1: "w = 1", 0: "w = 0 (vec4(n, 0))"},
    "attenuate_ambient": {False: "ambient not attenuated", True: "ambient attenuated with the light"},
}


def _said(dim: str, change: dict[str, Any]) -> str:
    if dim == "light_space":
        return {("world", "eye"): "the light sent in world space, lit in eye space",
                ("eye", "eye"): "the light sent in eye space (Angel's)",
                ("world", "world"): "lit in world space with the eye's position sent (LearnOpenGL's)"}[
            (change["light_space"], change["lighting_space"])]
    [(_, v)] = change.items()
    return _WORDS[dim][v]


def fit_model(m: Measure, fitted: Fitted, progress: Progress = _quiet) -> None:
    """Coordinate descent over the model's open choices, from the set-up's own, every variant
    accepted while searching; the spec's fields changed where the solution then matches better."""
    a = fitted.assignment
    wide = vary(a, variants=replace(ALL_VARIANTS, stage=None))
    now = m.fractions(wide, fitted.bound)
    best = _mean(now)
    dims = _dimensions(a, fitted.bound.plan)
    chosen = {d: next(c for c in alts if all(getattr(a.spec, k) == v for k, v in c.items()))
              if any(all(getattr(a.spec, k) == v for k, v in c.items()) for c in alts) else alts[0]
              for d, alts in dims}
    for round_ in range(2):
        changed = False
        for d, alts in dims:
            if min(now) >= MATCHED:
                break
            for alt in alts:
                if alt == chosen[d]:
                    continue
                progress(f"model, round {round_ + 1}: trying {_said(d, alt)}")
                try:
                    trial = vary(wide, **alt)
                except ValueError:  # a combination no spec allows
                    continue
                got = m.fractions(trial, fitted.bound)
                if _mean(got) > best + TIE:
                    wide, now, best, chosen[d], changed = trial, got, _mean(got), alt, True
        if not changed:
            break
    for d, _ in dims:
        alt = chosen[d]
        was = {k: getattr(a.spec, k) for k in alt}
        if alt != was:
            for k, v in alt.items():
                fitted.findings.append(Finding(k, v, f"{_said(d, alt)}: the solution's renders match the reference "
                                                     f"at {100 * best:.1f} % of pixels with it", "likely"))
    # the accepted variants: the set-up's own, and the one the solution draws where it has none of them
    variant = m.nearest_variant(wide, fitted.bound)
    spec = wide.spec
    base_v = a.spec.variants
    new_v = VariantsSpec(
        clamp_diffuse=_with_first(base_v.clamp_diffuse, variant.clamp_diffuse),
        gate_specular=_with_first(base_v.gate_specular, variant.gate_specular),
        normal_matrix=_with_first(base_v.normal_matrix, variant.normal_matrix),
        stage=base_v.stage if base_v.stage is None or spec.model in base_v.stage else (spec.model, *base_v.stage))
    if new_v != base_v:
        fitted.findings.append(Finding("variants", new_v, f"the solution draws {variant.name}", "certain"))
    fitted.assignment = vary(wide, variants=new_v)
    fitted.fractions = now


def _with_first(values: tuple[Any, ...], found: Any) -> tuple[Any, ...]:
    return values if found in values else (found, *values)


# -- 3. constants in the shader --------------------------------------------------------------------

def _sources(sub: Submission) -> dict[str, str]:
    assert sub.vertex and sub.fragment
    return {sub.vertex.file.rsplit("/", 1)[-1]: sub.vertex.text, sub.fragment.file.rsplit("/", 1)[-1]:
            sub.fragment.text}


def constant_options(m: Measure, a: Assignment, bound: Bound) -> dict[str, list[constants.Constant | None]]:
    """Per scene field whose role the solution does not read: None (the scenes' own value), then
    the values the shaders write for it, the likeliest first."""
    sources = _sources(m.submission)
    read = {base_role(r) for r in bound.plan.roles()}
    spec = a.spec
    options: dict[str, list[constants.Constant | None]] = {}
    for name, (role,) in constants.FIELDS.items():
        if role in read or name in spec.fixed or name == "light.specular":  # that one is light.color unless given
            continue
        if (name.startswith("material.k") and not _uses_k(a)) or (
                spec.diffuse_only and name in ("material.specular", "material.ks", "material.shininess")):
            continue
        found = constants.candidates(name, sources)
        if name == "light.position":  # a place the shader writes in world or in eye space: the set-up's first
            spaces = sorted(("world", "eye"), key=lambda sp: sp != spec.light_space)
            found = [replace(c, space=sp) for c in found for sp in spaces
                     if not (sp == "eye" and spec.lighting_space == "world")]
        if found:
            options[name] = [None, *found]
    return options


def with_constants(a: Assignment, combo: Mapping[str, constants.Constant | None]) -> Assignment:
    """The scenes with the shader's values (and the light's space, where its place is one)."""
    light = combo.get("light.position")
    base = vary(a, light_space=light.space) if light and light.space != a.spec.light_space else a
    return with_fields(base, {k: c.value for k, c in combo.items() if c})


def named_constants(m: Measure, a: Assignment, bound: Bound) -> Assignment:
    """The set-up with the values the shaders write under a name like the field's (to rank set-ups)."""
    options = constant_options(m, a, bound)
    return with_constants(a, {f: next((c for c in o[1:] if c and c.named), None) for f, o in options.items()})


def fit_constants(m: Measure, fitted: Fitted, progress: Progress = _quiet) -> None:
    """The scene fields whose roles the solution does not read, set to the values it hard-codes:
    all the named ones at once first (a highlight written with three constants shows right only
    with all three), then each field in turn tries its other candidates and the scenes' own value,
    twice round, keeping what matches better; a value the picture does not need is left out."""
    a = fitted.assignment
    spec = a.spec
    options = constant_options(m, a, fitted.bound)
    if not options:
        return
    fields = list(options)

    def measure(combo: dict[str, constants.Constant | None]) -> list[float]:
        progress("constants: " + (", ".join(f"{k} = {c.value}" for k, c in combo.items() if c) or "none"))
        return m.fractions(with_constants(a, combo), fitted.bound)

    combo = {f: next((c for c in options[f][1:] if c and c.named), None) for f in fields}
    now = measure(combo)
    for _ in range(2):
        changed = False
        for f in fields:
            for c in options[f]:
                if c is combo[f] or min(now) >= MATCHED:
                    continue
                trial = {**combo, f: c}
                got = measure(trial)
                if _mean(got) > _mean(now) + TIE:
                    combo, now, changed = trial, got, True
        if not changed:
            break
    for f in fields:  # what the picture does not need is no finding
        if combo[f] is not None:
            trial = {**combo, f: None}
            got = measure(trial)
            if _mean(got) >= _mean(now) - TIE / 2:
                combo, now = trial, got
    kept = {k: c for k, c in combo.items() if c is not None}
    if not kept:
        return
    # held: the term checks leave them as they are, as the solution cannot zero a constant, and
    # validate --mutants keeps them
    held = {**spec.fixed, **{k: f"the solution hard-codes it ({c.how})" for k, c in kept.items()}}
    built = with_constants(a, kept)
    fitted.assignment = replace(built, spec=replace(built.spec, fixed=held))
    light = kept.get("light.position")
    if light is not None and light.space != spec.light_space:
        fitted.findings.append(Finding("light_space", light.space, f"the light position the solution hard-codes is "
                                       f"in {light.space} space", "likely"))
    fitted.fractions = now
    for k, c in kept.items():
        fitted.constants[k] = c
        fitted.findings.append(Finding(k, c.value, f"{c.how}; the solution reads no {constants.FIELDS[k][0]}",
                                       "certain" if c.named else "likely"))


# -- 4. the lights ---------------------------------------------------------------------------------

EXTRA_COLOURS = ((0.3, 0.5, 1.0, 1.0), (0.4, 1.0, 0.4, 1.0), (1.0, 0.4, 0.8, 1.0), (1.0, 1.0, 0.3, 1.0))
SCENES_WITH_MORE = 2  # scenes added, each the set-up's next visible scene with the solution's lights


def lights_read(plan: BindingPlan) -> tuple[int, dict[str, int]]:
    """How many lights the program reads: by number (`LightPosition2`, `lights[1]`), and by kind
    (`pointLights[3]`: 4 point lights)."""
    numbered, kinds = 1, dict[str, int]()
    for b in plan.uniforms:
        for key in b.elements or (b.role,):
            if "@" not in key:
                continue
            slot = key.split("@", 1)[1]
            if slot.isdigit():
                numbered = max(numbered, int(slot) + 1)
            else:
                kind = slot.rstrip("0123456789")
                kinds[kind] = max(kinds.get(kind, 0), int(slot[len(kind):] or 0) + 1)
    return numbered, kinds


def fit_lights(m: Measure, fitted: Fitted, progress: Progress = _quiet) -> None:
    """Where the solution reads more point lights than any scene has, scenes with that many: the
    set-up's first visible scenes with lights of other colours and places added, kept where the
    solution's renders of them match the reference (then the model lights with them all)."""
    numbered, kinds = lights_read(fitted.bound.plan)
    a = fitted.assignment
    want = max(numbered, kinds.get("point", 0))
    if set(kinds) - {"point"} or want <= max(len(s.all_lights) for s in a.scenes):
        if set(kinds) - {"point"} and not all(
                any(sum(x.resolved_kind == k for x in s.all_lights) >= n for s in a.scenes) for k, n in kinds.items()):
            fitted.questions.append(f"the solution reads lights of kinds {kinds}, more than the scenes have; add "
                                    "scenes with `lights:` of those kinds")
        return
    progress(f"lights: scenes with {want} point lights")
    added = []
    for scene in [s for s in a.scenes if not s.hidden][:SCENES_WITH_MORE]:
        first = scene.light
        more = [replace(first, kind=None, position=_placed(first.position, k), color=EXTRA_COLOURS[(k - 1) % 4],
                        ambient=(0.05, 0.05, 0.05, 1.0), specular=None)
                for k in range(1, want)]
        added.append(replace(scene, id=f"{scene.id}-{want}-lights", title=f"{scene.title}, with {want} lights",
                             notes=f"written by shadergrade init: the solution reads {want} lights",
                             light=first, lights=(first, *more)))
    scenes = (*a.scenes, *added)
    trial = replace(a, spec=replace(a.spec, light_slots=max(s.light_slots for s in scenes)), scenes=scenes)
    got = m.fractions(trial, fitted.bound, added)
    if min(got) >= MATCHED:
        fitted.assignment = trial
        fitted.added = [(s.id.rsplit(f"-{want}-lights", 1)[0], s) for s in added]
        fitted.fractions = [*fitted.fractions, *got]
        fitted.findings.append(Finding("lights", want, f"the solution reads {want} point lights (its names number "
                                       f"them); {len(added)} scenes with {want} lights added, which it renders right",
                                       "certain"))
    else:
        fitted.questions.append(f"the solution reads {want} lights, but its renders of scenes with {want} lights "
                                f"match the reference at {100 * min(got):.0f} % only: check the extra lights' names")


def _placed(position: tuple[float, ...], k: int) -> tuple[float, ...]:
    """Light k's place: the first light's mirrored left-right, then up-down, then both."""
    x, y, z, *w = position
    sx, sy = ((-1, 1), (1, -1), (-1, -1), (-0.5, 0.5))[(k - 1) % 4]
    return (x * sx if x else -2.0 * sx, y * sy, z, *(w or [1.0]))


def _uses_k(a: Assignment) -> bool:
    """Whether the set-up's scenes vary the lecture's coefficients (ka, kd, ks) at all."""
    return any((s.material.ka, s.material.kd, s.material.ks) != (1.0, 1.0, 1.0) for s in a.scenes)


# -- all of it -------------------------------------------------------------------------------------

def fit(m: Measure, names: list[str], progress: Progress = _quiet) -> Fitted:
    ranked = choose_base(m, names, progress)
    if not ranked:
        from ..errors import SubmissionError

        said = "; ".join(m.problems[:3]) or "it reads inputs none of them gives"
        raise SubmissionError(f"the solution grades on none of the shipped set-ups: {said}",
                              hint="a solution must compile and link; `shadergrade grade --assignment NAME` on the "
                                   "nearest set-up shows what it lacks")
    top = ranked[0]
    # of the set-ups that explain the probes equally, the first that explains every scene
    tied = [c for c in ranked[:3] if c.probe >= ranked[0].probe - 0.01]
    explain = []
    for c in tied:
        progress(f"checking {c.name} on all its scenes")
        if min(m.fractions(c.assignment, c.bound)) >= MATCHED:
            explain.append(c.name)
    top = next((c for c in tied if c.name in explain), top)
    a, bound = top.assignment, top.bound
    if top.inferred:  # the names found become the assignment's own: bound by name from now on
        a = with_inferred(a, top.inferred)
        bound = m.bind(a) or bound
    fitted = Fitted(top.name, a, bound, inferred=top.inferred, ranking=[(c.name, c.probe) for c in ranked])
    for i in top.inferred:
        key, what = (f"aliases.{i.role}", f"as {i.role}") if i.role else (f"uniforms.{i.name}", f"to {i.value:g}")
        how = (f"`{i.name}` bound {what} by the solution's renders ({100 * i.after:.0f} % of probe pixels match, "
               f"{100 * i.before:.0f} % without)")
        fitted.findings.append(Finding(key, i.name if i.role else i.value, how, "likely"))
        fitted.questions.append(f"{how}: is that its meaning?")
    fitted.fractions = m.fractions(a, bound)
    # the values the shaders write first (a light the scenes place elsewhere leaves no model right),
    # then the model, then the values again for what the model changed
    if min(fitted.fractions) < MATCHED:
        fit_constants(m, fitted, progress)
    if min(fitted.fractions) < MATCHED:
        fit_model(m, fitted, progress)
    if min(fitted.fractions) < MATCHED and fitted.constants:
        fit_constants(m, fitted, progress)
    fit_lights(m, fitted, progress)
    for u in fitted.bound.plan.unbound:
        if u.why == "unknown" and not u.is_attribute:
            fitted.questions.append(
                f"`{u.name}` ({u.glsl_type}, {u.file}{f' line {u.line}' if u.line else ''}) is no name the set-up "
                "sets, and the solution's renders did not show what it is: it stays 0. If the framework sets it, "
                "add it to `uniforms:` (a value) or `aliases:` (a role)")
    others = [n for n in explain if n != top.name]
    if others:
        fitted.questions.append(
            f"the solution renders right on the set-up of {', '.join(others)} too; `{top.name}` was taken for "
            "its file names and the names it binds. If your framework is the other's, run init again with "
            "--like NAME")
    return fitted


def with_inferred(a: Assignment, inferred: tuple[infer.Inferred, ...]) -> Assignment:
    """The names inference bound, as the assignment's own aliases and constants."""
    aliases = {k: list(v) for k, v in a.spec.aliases.items()}
    uniforms = dict(a.spec.uniforms)
    for i in inferred:
        if i.role is not None:
            names = aliases.setdefault(i.role, [])
            if i.name not in names:
                names.append(i.name)
        elif i.value is not None:
            uniforms[i.name] = int(i.value) if i.glsl_type == "int" else bool(i.value) if i.glsl_type == "bool" \
                else i.value
    spec = replace(a.spec, aliases=aliases, uniforms=uniforms)
    scenes = tuple(replace(s, uniforms={**uniforms, **(s.uniforms or {})}) for s in a.scenes)
    return replace(a, spec=spec, scenes=scenes)
