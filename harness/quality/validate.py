"""`shadergrade validate`: would this assignment's scenes catch the known mistakes, and the
mistakes nobody listed?

Each mistake the assignment counts is rendered by the reference shaders with its MISTAKE_*
switches, then graded like a student's submission. A mistake is *caught* when it scores below
the assignment's passing score. The reference itself must score 100 %.

With `--mutants`, the same is done for every mutant of the reference (quality/mutate.py), and those that
pass are rendered on probe scenes (quality/probes.py) to tell survivors from equivalents.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, replace
from typing import Literal

from ..assignment import Assignment
from ..diagnosis.catalogue import MINOR_COST, Mistake
from ..grading.run import CaseDone, grade_case, grade_scenes, no_value
from ..grading.session import Bound, Session, bind, submit_student
from ..grading.worker import grade_inline
from ..reference import Model, reference_sources, variants
from ..results import CaseResult, GradeResult
from ..scene import SceneSpec
from ..submission import Submission
from . import mutate
from .mutate import Mutant
from .probes import Probe
from .probes import constant as probes_constant
from .probes import describe as probes_describe
from .probes import probes as probe_scenes

SCHEMA = "shadergrade.validate/1"


@dataclass(frozen=True)
class MistakeRow:
    mistake: Mistake
    result: GradeResult

    @property
    def caught(self) -> bool:
        """Below the passing score; a minor mistake, when it costs at least MINOR_COST of the points."""
        if self.mistake.minor:
            return self.result.score <= 1.0 - MINOR_COST + 1e-9
        return not self.result.passed

    def credit(self, scene_id: str) -> float:
        case = next(c for c in self.result.cases if c.id == scene_id)
        return case.points / case.max_points if case.max_points else 0.0


@dataclass(frozen=True)
class Validation:
    assignment: Assignment
    reference: GradeResult
    rows: tuple[MistakeRow, ...]

    @property
    def ok(self) -> bool:
        return self.reference.score >= 1.0 - 1e-9 and all(r.caught for r in self.rows)


def _as_submission(label: str, sources: tuple[object, object]) -> Submission:
    vs, fs = sources
    return Submission(folder=label, vertex=vs, fragment=fs)  # type: ignore[arg-type]


def validate_assignment(assignment: Assignment, session: Session) -> Validation:
    spec = assignment.spec
    default = variants(spec)[0]
    # graded without the catalogue: the matrix needs the credits, not what diagnosis would name
    plain = replace(assignment, mistakes=())
    ref = _as_submission("reference", reference_sources(Model.of(spec), default))
    reference, _ = grade_inline(plain, ref, session=session)
    rows = []
    for mistake in assignment.mistakes:
        sub = _as_submission(f"mistake:{mistake.id}", mistake.sources(Model.of(spec), default))
        result, _ = grade_inline(plain, sub, session=session)
        rows.append(MistakeRow(mistake, result))
    return Validation(assignment, reference, tuple(rows))


# -- mutation analysis -----------------------------------------------------------------------------

KILL_TARGET = 0.95  # of the mutants the scenes could show, the share an assignment must fail
Outcome = Literal["stillborn", "killed", "survived", "blind", "equivalent"]


@dataclass(frozen=True)
class MutantRow:
    mutant: Mutant
    outcome: Outcome
    score: float | None  # on the assignment's scenes (None: not compiled, or stopped once below passing)
    where: str = ""  # the scene or probe where it shows most (survivors and blind spots)
    fix: str = ""  # survivors: the scene change that catches it; blind: the held group that hides it


@dataclass(frozen=True)
class MutationAnalysis:
    assignment: Assignment
    rows: tuple[MutantRow, ...]
    probes: int  # how many probe scenes it rendered

    @property
    def fixed(self) -> dict[str, str]:
        """What the assignment fixes (field -> why): probes keep it."""
        return self.assignment.held

    @property
    def constant(self) -> tuple[str, ...]:
        """The fields every scene keeps the same, fixed or not."""
        return probes_constant(self.assignment.scenes)

    def count(self, outcome: Outcome) -> int:
        return sum(r.outcome == outcome for r in self.rows)

    @property
    def kill_rate(self) -> float:
        """Killed among the mutants that differ from the reference where the scenes can show it."""
        k, s = self.count("killed"), self.count("survived")
        return k / (k + s) if k + s else 1.0

    @property
    def ok(self) -> bool:
        return self.kill_rate >= KILL_TARGET - 1e-9

    def of(self, outcome: Outcome) -> tuple[MutantRow, ...]:
        return tuple(r for r in self.rows if r.outcome == outcome)


MIN_COVER = 0.02  # a probe whose reference covers less of the frame shows nothing (turned out of view)


def _draws(r: Session, assignment: Assignment, scene: SceneSpec) -> bool:
    sp = r.scene_plan(assignment, scene)
    frame = r.reference_frames(assignment, scene, sp.variants[0], (None,))[0]
    return bool(frame.covered.mean() >= MIN_COVER)


def _grade_on(r: Session, assignment: Assignment, bound: Bound, scenes: list[SceneSpec]) -> list[CaseResult]:
    """A linked program graded on `scenes` (probes), by grade's own per-scene loop."""
    done = {e.index: e.result for e in grade_scenes(r, assignment, bound, tuple(scenes)) if isinstance(e, CaseDone)}
    return [done[i] for i in range(len(scenes))]


def _credit(case: CaseResult) -> float:
    return case.points / case.max_points if case.max_points else 0.0


def _identical(case: CaseResult, baseline: CaseResult) -> bool:
    """As close to the reference as the reference's own program, graded as a student's, comes
    (on a probe a pixel or two along an edge can differ between two links of the same code)."""
    return case.match_fraction >= baseline.match_fraction - 1e-9 and _credit(case) >= _credit(baseline) - 1e-9


def analyse_mutants(assignment: Assignment, session: Session,
                    only: Callable[[Mutant], bool] | None = None,
                    progress: Callable[[int, int], None] | None = None) -> MutationAnalysis:
    """Grade every mutant of the assignment's reference on its scenes; probe those that pass.

    killed: it scores below the passing score. Of those that pass: survived when a free probe shows
    it (with the one-field scene change that shows it most); blind when only a held probe does
    (the set-up fixes what would show it); equivalent when no probe does (an accepted variant, or
    a change no render can show)."""
    spec = assignment.spec
    default = variants(spec)[0]
    model = Model.of(spec)
    other = replace(model, stage="gouraud" if spec.model == "phong" else "phong")
    found = mutate.mutants(*reference_sources(model, default), reference_sources(other, default))
    if only is not None:
        found = tuple(m for m in found if only(m))
    all_probes = [p for p in probe_scenes(spec.id, assignment.scenes, tuple(assignment.held), spec.same)
                  if _draws(session, assignment, p.scene)]
    free = [p for p in all_probes if p.held_group is None]
    held_probes = [p for p in all_probes if p.held_group is not None]
    ref = bind(session.gl, *reference_sources(model, default), assignment)
    assert not isinstance(ref, list)
    try:
        cases = _grade_on(session, assignment, ref, [p.scene for p in all_probes])
    finally:
        session.gl.release(ref.program)
    baseline = {p.scene.id: c for p, c in zip(all_probes, cases, strict=True)}
    rows = []
    for i, m in enumerate(found):
        if progress is not None:
            progress(i, len(found))  # (mutants graded, all of them): about 90 ms each here
        rows.append(_row(session, assignment, m, free, held_probes, baseline))
    return MutationAnalysis(assignment, tuple(rows), len(all_probes))


def _row(r: Session, assignment: Assignment, m: Mutant, free: list[Probe], held_probes: list[Probe],
         baseline: dict[str, CaseResult]) -> MutantRow:
    bound = bind(r.gl, m.vertex, m.fragment, assignment)
    if isinstance(bound, list):
        return MutantRow(m, "stillborn", None)
    try:
        if not bound.plan.ok:  # a contract error: 0 points
            return MutantRow(m, "killed", 0.0)
        score = _score_unless_failing(r, assignment, bound)
        if score is None:
            return MutantRow(m, "killed", None)
        return _probe(r, assignment, m, score, bound, free, held_probes, baseline)
    finally:
        r.gl.release(bound.program)


def _score_unless_failing(r: Session, assignment: Assignment, bound: Bound) -> float | None:
    """The mutant's score on the assignment's scenes, as grading a submission gives it; None as
    soon as the points lost so far keep it below the passing score (most mutants: two scenes).
    Scene by scene, not by grade_scenes, which queues every scene first: most mutants stop early."""
    total = assignment.max_points
    need = assignment.spec.passing_score * total - 1e-9
    earned = lost = 0.0
    for scene in assignment.scenes:
        if no_value(bound.plan, scene):
            points = 0.0
        else:
            ticket = submit_student(r, assignment, scene, bound)
            points = grade_case(r, assignment, scene, bound, ticket, images=False)[0].points
        earned += points
        lost += scene.points - points
        if total - lost < need:
            return None
    return earned / total if total else 1.0


def _probe(r: Session, assignment: Assignment, m: Mutant, score: float, bound: Bound, free: list[Probe],
           held_probes: list[Probe], baseline: dict[str, CaseResult]) -> MutantRow:
    cases = _grade_on(r, assignment, bound, [p.scene for p in free])
    worst = min(range(len(cases)), key=lambda i: (_credit(cases[i]), cases[i].match_fraction))
    if any(not _identical(c, baseline[p.scene.id]) for p, c in zip(free, cases, strict=True)):
        return MutantRow(m, "survived", score, free[worst].scene.id,
                         _fix(r, assignment, bound, free[worst], cases[worst]))
    for p, case in zip(held_probes, _grade_on(r, assignment, bound, [p.scene for p in held_probes]), strict=True):
        if not _identical(case, baseline[p.scene.id]):  # fix: the held group
            return MutantRow(m, "blind", score, p.scene.id, p.held_group or "")
    return MutantRow(m, "equivalent", score)


def _fix(r: Session, assignment: Assignment, bound: Bound, probe: Probe, case: CaseResult) -> str:
    """The one-field change of the probe's base scene that shows the mutant most, in words."""
    names = [f for f, _ in probe.changes]
    singles = _grade_on(r, assignment, bound, [probe.one(f) for f in names])
    k = min(range(len(names)), key=lambda i: (_credit(singles[i]), singles[i].match_fraction))
    if _credit(singles[k]) < 1.0 - 1e-9:
        return (f"scene `{probe.base.id}` with {probes_describe(probe.one(names[k]), names[k])} "
                f"(it scores {_credit(singles[k]):.2f} there)")
    changes = ", ".join(probes_describe(probe.scene, f) for f in names)
    return f"a scene like `{probe.base.id}` with {changes} (it scores {_credit(case):.2f} there)"
