"""Names nothing sets (issue 26, point 3): a submission's uniforms that are no role, that the
assignment does not set, bound by what its render shows.

A course whose framework left the names to each student (the 2015 skeleton's empty `setUpPhong`)
gets `uniform vec4 Position;` and `uniform float reflectionCoefficient;`: read as 0, they leave the
render unlit. Each such name is tried as each role of its type the program does not bind yet (and
an int or bool as a small flag value), on small probe renders of a few scenes, and a binding is
kept only where it makes the render match the reference clearly better on most of them (names
that only show together, a light position and its colour, are tried together). A name the
set-up sets, or that the program binds, is never touched; a bounded number of renders is spent
(MAX_RENDERS), so a class is not much slower. A binding the picture needs little, or one of a name
like no role's that leaves the picture short of right, is dropped, so that a guess cannot mend a
mistake (tests/test_infer.py grades the catalogue's mistakes written with unknown names).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, replace

from ..assignment import Assignment
from ..contract import Binding, BindingPlan, Unbound, common_run
from ..gl.seam import Rendered
from ..glsl import SourceProblem
from ..roles import ATTRIBUTES, UNIFORMS, Role
from ..scene import SceneSpec, has_value
from . import compare as cmp
from .session import Bound, ScenePlan, Session

MAX_RENDERS = 96  # probe renders a submission may spend (64 x 64 each: about 0.2 s on llvmpipe)
PROBE_SIZE = (64, 64)
PROBE_SCENES = 3  # the assignment's first visible scenes
FLAG_VALUES = (0.0, 1.0, 2.0, 3.0)  # an int or bool a framework sets as a mode
GAIN = 0.05  # how much more of the probes' pixels must match, on average, for a binding to be kept
PER_NAME = 5  # each name's candidates tried: the roles it is most like (and flag values)
MAX_NAMES = 4  # names tried (the first ones declared)
ROUNDS = 2
TIE = 0.002  # a change of the first probe's match fraction smaller than this is none
LIKELY = 0.9  # how much of the probes a name like no role's must then match, to be bound
_BY_NAME: dict[str, Role] = {r.name: r for r in UNIFORMS}


@dataclass(frozen=True)
class Inferred:
    """A name bound by its render: to a role, or to a constant value."""

    name: str
    glsl_type: str
    role: str | None  # the role it was bound to; None for a flag value
    value: float | None  # the flag's value
    before: float  # the probes' mean match fraction without it (with what was inferred before it)
    after: float  # and with it

    def words(self) -> str:
        what = (f"as {self.role} ({_BY_NAME[self.role].meaning})" if self.role is not None
                else f"to {self.value:g}")
        return (f"`{self.name}` is not a name the assignment sets: bound {what}, inferred from your render "
                f"(it then matches the reference at {100 * self.after:.0f} % of the probe pixels, "
                f"{100 * self.before:.0f} % without)")


def candidates(var: Unbound, taken: set[str], scenes: list[SceneSpec]) -> list[Binding]:
    """What an unset name might be: each role of its type the program does not bind and every probe
    scene gives a value, or for an int or bool a small flag value."""
    out = []
    given = [s.uniform_values() for s in scenes]  # once: each call copies the scene's values
    for role in UNIFORMS:
        fits = var.glsl_type == role.glsl_type or var.glsl_type in role.accepts
        if fits and role.name not in taken and all(has_value(v, role.name) for v in given):
            out.append(Binding(role.name, var.name, var.glsl_type, True, var.glsl_type != role.glsl_type,
                               inferred=True))
    if var.glsl_type in ("int", "bool"):
        values = FLAG_VALUES if var.glsl_type == "int" else (0.0, 1.0)
        out += [Binding(var.name, var.name, var.glsl_type, False, False, value=v, inferred=True) for v in values]
    return out


def _with(plan: BindingPlan, b: Binding) -> BindingPlan:
    if b.value is not None:
        return replace(plan, constants=(*plan.constants, b))
    return replace(plan, uniforms=(*plan.uniforms, b))


Asked = list[tuple[SceneSpec, ScenePlan, Rendered]]  # a probe's scene, its plan and its render in flight


@dataclass
class _Probes:
    """The probe scenes, and a budget of student renders against their references."""

    session: Session
    assignment: Assignment
    bound: Bound
    scenes: list[SceneSpec]
    tolerance: float
    left: int = MAX_RENDERS

    def ask(self, plan: BindingPlan, scenes: list[int]) -> Asked:
        """The renders of the program bound by `plan` on some probe scenes, asked for now and charged
        to the budget when `fractions` takes them: the render server draws while others are compared."""
        r, asked = self.session, []
        for i in scenes:
            scene = self.scenes[i]
            sp = r.scene_plan(self.assignment, scene)
            asked.append((scene, sp, r.gl.submit_passes(self.bound.program, plan, r.mesh(scene), [sp.passes[0]],
                                                        scene.size, scene.background, sp.state)))
            for v in sp.variants:
                r.prefetch(self.assignment, scene, v, (None,))
        return asked

    def charge(self, renders: int) -> bool:
        """Take `renders` from the budget; False, taking nothing, when it has fewer left."""
        if self.left < renders:
            return False
        self.left -= renders
        return True

    def fractions(self, plan: BindingPlan, scenes: list[int], asked: Asked | None = None) -> list[float] | None:
        """The match fractions of the program bound by `plan` on some probe scenes, each against the
        accepted variant it is nearest; None when the budget is spent. `asked`: its renders, asked
        for before (`ask`)."""
        if not self.charge(len(scenes)):
            return None
        r, out = self.session, []
        for scene, sp, rendered in asked if asked is not None else self.ask(plan, scenes):
            [frame] = rendered.result()
            accepted = [r.reference_frames(self.assignment, scene, v, (None,))[0] for v in sp.variants]
            out.append(max(cmp.match_fractions(frame, accepted, tolerance=self.tolerance, nan_matches_nan=True)))
        return out


_PROBE_SCENES: dict[tuple[int, str], SceneSpec] = {}


def _probe_scene(scene: SceneSpec) -> SceneSpec:
    """The scene at PROBE_SIZE: one object per scene, so the session's plans and frames for it are
    worked out once for a class."""
    key = (id(scene), scene.render_key)
    if key not in _PROBE_SCENES:
        _PROBE_SCENES[key] = replace(scene, id=f"{scene.id}.probe", size=PROBE_SIZE)
    return _PROBE_SCENES[key]


def infer(r: Session, assignment: Assignment, bound: Bound, *, max_renders: int = MAX_RENDERS,
          max_names: int = MAX_NAMES, per_name: int = PER_NAME) -> tuple[Bound, tuple[Inferred, ...]]:
    """The program with the names nothing set bound where its renders show what they are.

    Names that only show together (a light position while the light has no colour) are tried
    together: every name starts at the role its name is most like, then each name in turn tries
    its other candidates (and being left unset), twice round, keeping what matches the reference
    better on the first probe scene. A binding the picture does not need is dropped again, and the
    rest is kept only where it matches clearly better on most probe scenes. `init` searches wider
    (an instructor's solution, once) than a grade does (every student)."""
    plan = bound.plan
    attribute_names = {a.name for a in ATTRIBUTES}
    unknown = [u for u in plan.unbound if u.why == "unknown" and not u.is_attribute and u.name not in attribute_names
               and "[" not in u.name][:max_names]
    # scenes that give every parameter the program reads (a scene with matrices has no `theta`)
    visible = [s for s in assignment.scenes if not s.hidden and _gives(s, plan)][:PROBE_SCENES]
    if not unknown or not visible or not plan.ok:
        return bound, ()
    scenes = [_probe_scene(s) for s in visible]
    probes = _Probes(r, assignment, bound, scenes, assignment.tolerance(visible[0]).abs, max_renders)
    taken = plan.roles() | {b.role for b in plan.uniforms}
    options: list[list[Binding | None]] = []
    for u in unknown:
        ranked = sorted(candidates(u, taken, scenes), key=_by_likeness(u.name))
        options.append([None, *ranked[:per_name]])
    combo: list[Binding | None] = [o[1] if o[1:] and o[1] is not None and _likeness(u.name, o[1]) > 0 else None
                                   for u, o in zip(unknown, options, strict=True)]
    combo = [b if _distinct([*combo[:i], b]) else None for i, b in enumerate(combo)]

    measured: dict[tuple[int, ...], float] = {}  # each combination's first probe, by its bindings' ids
    asked: dict[tuple[int, ...], Asked] = {}

    def key(c: list[Binding | None]) -> tuple[int, ...]:
        return tuple(map(id, c))

    def score(c: list[Binding | None]) -> float | None:
        k = key(c)
        if k in measured:  # drawn before, it draws the same: charged as a render, the budget as it was
            return measured[k] if probes.charge(1) else None
        f = probes.fractions(_with_all(plan, c, unknown), [0], asked.pop(k, None))
        if f is not None:
            measured[k] = f[0]
        return None if f is None else f[0]

    def ask_ahead(i: int, choices: list[Binding | None]) -> None:
        """Every render name i's step may draw, asked for at once: none depends on another's answer
        (the step changes only combo[i]). Only where the budget pays for all of them, so that the
        step draws just what it would one at a time."""
        if probes.left < len(choices):
            return
        for o in choices:
            trial = [*combo[:i], o, *combo[i + 1:]]
            k = key(trial)
            if o is not combo[i] and _distinct(trial) and k not in measured and k not in asked:
                asked[k] = probes.ask(_with_all(plan, trial, unknown), [0])

    best = score(combo)
    for _ in range(ROUNDS):
        start = list(combo)
        for i, choices in enumerate(options):
            if best is not None:
                ask_ahead(i, choices)
            for o in choices:
                if o is combo[i] or best is None:
                    continue
                trial = [*combo[:i], o, *combo[i + 1:]]
                if not _distinct(trial):
                    continue
                got = score(trial)
                if got is None:
                    break
                # better, or as good and more like its name: the first probe may not tell (a camera
                # looking at the origin draws the same with `at` unset as with it cLookAt)
                if got > best + TIE or (got >= best - TIE and _like(unknown[i], o) > _like(unknown[i], combo[i])):
                    combo, best = trial, max(best, got)
        if combo == start:  # a round that changed nothing: another would not either
            break
    unset = Bound(bound.program, _with_all(plan, [None] * len(unknown), unknown))  # as it was: every name 0
    every = list(range(len(scenes)))

    last: list[tuple[list[Binding | None], list[float]]] = []  # the latest combination measured, and how

    def mean(c: list[Binding | None]) -> float | None:
        f = probes.fractions(_with_all(plan, c, unknown), every)
        if f is None:
            return None
        last[:] = [(c, f)]
        return sum(f) / len(f)

    if best is None or not any(combo):
        return unset, ()
    after = mean(combo)
    for i in range(len(combo)):  # a binding the picture needs little is no finding: it may only mend a mistake
        if combo[i] is not None and after is not None:
            trial = [*combo[:i], None, *combo[i + 1:]]
            got = mean(trial)
            if got is not None and got > after - GAIN:
                combo, after = trial, got
    now = probes.fractions(unset.plan, every)
    if now is None or after is None or not any(combo):
        return unset, ()
    confirmed = last[0][1] if last and last[0][0] is combo else probes.fractions(_with_all(plan, combo, unknown), every)
    if confirmed is None:
        return unset, ()
    before = sum(now) / len(now)
    better = sum(c > n + 0.01 for c, n in zip(confirmed, now, strict=True))
    if after < before + GAIN or better * 2 <= len(scenes):
        return unset, ()
    # a name like no role's is bound only where the picture then is right: a guess must not mend a mistake
    if after < LIKELY and any(b is not None and _likeness(v.name, b) == 0 for b, v in zip(combo, unknown, strict=True)):
        return unset, ()
    found = tuple(Inferred(b.name, b.glsl_type, None if b.value is not None else b.role, b.value, before, after)
                  for b in combo if b is not None)
    chosen = _with_all(plan, combo, unknown)
    names = {f.name for f in found}
    told = [SourceProblem(u.file, u.line, f.words(), "contract") for f in found for u in unknown if u.name == f.name]
    chosen = replace(chosen, unbound=tuple(u for u in chosen.unbound if u.name not in names),
                     warnings=(*(w for w in chosen.warnings if not any(f"`{n}`" in w.message for n in names)), *told))
    return Bound(bound.program, chosen), found


def _gives(scene: SceneSpec, plan: BindingPlan) -> bool:
    values = scene.uniform_values()
    return all(has_value(values, b.role) for b in plan.uniforms)


def _like(var: Unbound, b: Binding | None) -> float:
    return 0.0 if b is None else _likeness(var.name, b)


def _by_likeness(name: str) -> Callable[[Binding], float]:
    return lambda b: -_likeness(name, b)


def _likeness(name: str, b: Binding) -> float:
    """How much a name looks like a role's: the longest run of letters it shares with the role's
    name or an alias, as a share of the name (`Position` is wholly in lightPosition's name,
    `reflectionCoefficient` in ka's alias ambientReflectionCoefficient), a name of two letters
    the end or start of one (`at` of cLookAt); 0 for a flag value."""
    if b.value is not None:
        return 0.0
    role = _BY_NAME[b.role]
    key = name.replace("_", "").lower()
    names = [a.replace("_", "").lower() for a in (role.name, *role.aliases)]
    if len(key) < 3:  # `at`, `up`: a short name is like a role whose name ends (or starts) with it (cLookAt, cUp)
        return 0.9 if key and any(n != key and (n.endswith(key) or n.startswith(key)) for n in names) else 0.0
    best = max(common_run(key, n) for n in names)
    return best / len(key) if best >= 3 else 0.0


def _distinct(combo: list[Binding | None]) -> bool:
    roles = [b.role for b in combo if b is not None and b.value is None]
    return len(roles) == len(set(roles))


def _with_all(plan: BindingPlan, combo: list[Binding | None], names: list[Unbound]) -> BindingPlan:
    """The plan with a combination's bindings, and the names it leaves unset sent 0 in every render:
    GL keeps a uniform's last value, and a probe may have set it."""
    for b, var in zip(combo, names, strict=True):
        if b is None:  # a constant no scene sets: 0
            plan = replace(plan, constants=(*plan.constants, Binding(var.name, var.name, var.glsl_type, False, False)))
        else:
            plan = _with(plan, b)
    return plan
