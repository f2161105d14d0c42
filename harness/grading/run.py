"""Grade one submission against one assignment.

`iter_grade` yields events as cases finish, so a caller keeps every case already graded even if
the driver later hangs or dies. The GL side is either the local context (tests, trusted code) or
a render server (gl/server.py) that runs the student's shaders in a child process; then all
renders are queued first and each case is compared while the next one renders.

The Session (grading/session.py) keeps what no student changes (meshes, reference programs, scene plans) and a
ReferenceStore (grading/store.py) of reference frames, in memory and on disk; grade_case has the
session resolve a case's inputs and judges them with grading/judge.py's `judge_case` (pure).
"""

from __future__ import annotations

import re
import time
from collections.abc import Iterator
from dataclasses import dataclass, replace
from functools import lru_cache

import numpy as np

from .. import reference
from ..assignment import Assignment
from ..contract import BindingPlan, lossy_int_warning
from ..diagnosis import fitting
from ..errors import DriverLimitError, HarnessError
from ..frame import Frame
from ..gl.seam import Rendered, RenderFault
from ..glsl import NEEDS_NEWER, ShaderSource, SourceProblem, declared_uniforms, lowered_version
from ..reference import Variant
from ..results import BoundName, CaseResult, Diagnosis, ErrorKind, Phrase, Status, TermResult, phrase
from ..scene import SceneSpec, has_value
from ..submission import Submission
from . import compare as cmp
from . import infer, judge, phrases
from .session import Bound, Session, bind, plan_for, submit_student


@dataclass(frozen=True)
class Header:
    """Everything known once the student's program is linked (or failed to)."""

    errors: tuple[SourceProblem, ...]
    warnings: tuple[SourceProblem, ...]
    bindings: tuple[BoundName, ...]
    environment: dict[str, str]
    notes: tuple[str, ...] = ()  # how the sources were compiled (a #version above the driver's)


@dataclass(frozen=True)
class CaseStarted:
    index: int
    id: str


@dataclass(frozen=True)
class CaseDone:
    index: int
    result: CaseResult
    images: dict[str, np.ndarray] | None  # student, reference, diff (u8 RGB) when asked for


Event = Header | CaseStarted | CaseDone


def grade_case(r: Session, assignment: Assignment, scene: SceneSpec, student: Bound, rendered: Rendered, *,
               images: bool) -> tuple[CaseResult, dict[str, np.ndarray] | None]:
    """The student's frames for a scene, judged (grading/judge.py `judge_case`, pure, on the
    inputs the session resolves), then fitted where a known story may explain a failing case."""
    t0 = time.perf_counter()
    inputs = r.case_inputs(assignment, scene, student, rendered)
    rules = r.scene_plan(assignment, scene).rules
    judged = judge.judge_case(inputs, rules)
    found = judged.result.diagnosis
    if judged.suspected:  # an input the student never reads? (the second, optional fetch)
        found = fitting.merge(found, _fits(r, assignment, scene, judged.variant, student, inputs.frame,
                                           judged.reference, judged.terms, rules))
    result = replace(judged.result, diagnosis=found)
    if _ignores_lighting(result) and _changes_with_light(r, assignment, scene, student, inputs.frame, rules):
        result = _light_elsewhere(result)
    result = replace(result, elapsed_s=round(time.perf_counter() - t0, 6))
    return result, judge.pictures(inputs, replace(judged, result=result), rules) if images else None


_IGNORES = phrase("output-ignores-lighting")


def _ignores_lighting(case: CaseResult) -> bool:
    return case.why is not None and case.why.kind == "unlit" and case.why.get("cause") == _IGNORES


def _changes_with_light(r: Session, assignment: Assignment, scene: SceneSpec, student: Bound, frame: Frame,
                        rules: judge.Rules) -> bool:
    """Whether the student's render changes with the light on the other side of the object: one
    more render, only for a render that shows no lighting and has no other cause for it."""
    sp = r.scene_plan(assignment, scene)
    values = dict(sp.passes[0])
    if "lightPosition" not in values:
        return False
    moved = np.array(values["lightPosition"], dtype=np.float32)
    moved[:3] = -moved[:3]
    values["lightPosition"] = moved
    try:
        [other] = r.gl.submit_passes(student.program, student.plan, r.mesh(scene), [values], scene.size,
                                     scene.background, sp.state).result()
    except RenderFault:
        return False
    return cmp.match_fractions(frame, [other], tolerance=rules.tolerance, nan_matches_nan=True)[0] < 0.999


def _light_elsewhere(case: CaseResult) -> CaseResult:
    """The unlit case told that its render does depend on the light: from the wrong side."""
    assert case.why is not None
    cause = phrase("light-from-elsewhere")
    details = tuple(phrase("unlit-causes", what=p.get("what"), causes=[cause]) if p.kind == "unlit-causes" else p
                    for p in case.details)
    return replace(case, why=phrase("unlit", what=case.why.get("what"), cause=cause), details=details)


def _fits(r: Session, assignment: Assignment, scene: SceneSpec, variant: Variant, student: Bound, frame: Frame,
          ref_frame: Frame, terms: tuple[TermResult, ...], rules: judge.Rules) -> tuple[Diagnosis, ...]:
    """Diagnoses of the lighting inputs the student's program does not read (diagnosis/fitting.py): the
    candidate renders are made only when such an input exists, and only when one could be named:
    a fit must match MIN_MATCH (90 %) of the student's pixels, and a NaN/Inf pixel matches no
    pixel of a reference render (finite), so a render more than half NaN/Inf gets none."""
    if 2 * int(np.count_nonzero(frame.nonfinite)) > frame.covered_count:
        return ()
    missing = fitting.ignored(r.reference_plan(assignment, variant).roles(), student.plan.roles(), terms)
    if not missing:
        return ()
    # a visible scene's candidates are drawn from the visible scenes' values: a diagnosis a student
    # reads never names a value only a hidden scene uses
    pool = assignment.scenes if scene.hidden else tuple(s for s in assignment.scenes if not s.hidden)
    cands = [c for role in missing for c in fitting.candidates(role, scene, pool)]
    return judge.fitted(frame, ref_frame, cands, r.overridden_sketched(assignment, scene, variant, cands), scene,
                        assignment.mistakes, terms, rules)


def error_case(scene: SceneSpec, kind: ErrorKind, why: Phrase) -> CaseResult:
    return CaseResult(id=scene.id, title=scene.title, status=Status.ERROR, points=0.0, max_points=scene.points,
                      hidden=scene.hidden, why=why, error_kind=kind)


def iter_grade(assignment: Assignment, submission: Submission, *, software: bool = False,
               images: bool = False, session: Session | None = None) -> Iterator[Event]:
    if session is None:
        from ..gl.context import GLContext

        session = Session(GLContext.get(software=software))
    r = session
    scenes = assignment.scenes
    env = r.gl.environment()
    if not submission.complete or submission.problems:
        problems = tuple(submission.problems)
        yield Header(problems, (), (), env)
        # a character no compiler reads is the student's compile error; a missing or unreadable file is input
        kind: ErrorKind = "compile" if problems and all(p.kind == "compile" for p in problems) else "input"
        why = phrases.problem_phrase(kind, problems)
        for i, scene in enumerate(scenes):
            yield CaseDone(i, error_case(scene, kind, why), None)
        return
    assert submission.vertex and submission.fragment
    vertex, fragment, notes = _within_driver(submission.vertex, submission.fragment, env)
    # The hidden scenes are drawn last: a hang, a crash or the submission's time running out on
    # one of them can then cost only hidden scenes, so nothing a student sees depends on them.
    order = [i for i, s in enumerate(scenes) if not s.hidden] + [i for i, s in enumerate(scenes) if s.hidden]
    try:
        bound = bind(r.gl, vertex, fragment, assignment)
    except RenderFault as fault:
        yield Header((), (), (), env, notes)
        yield from _fault_cases(scenes, order, fault)
        return
    if isinstance(bound, list):
        newer = next((p for p in bound if NEEDS_NEWER.search(p.message)), None) if notes else None
        if newer is not None:  # the machine's limit, not the student's error: no grade at all
            raise DriverLimitError(
                f"{newer.file} line {newer.line}: {newer.message}: the shader asks for a newer GLSL than "
                f"{env['glsl_version']}, the highest the grading machine's driver compiles",
                hint="grade it where the driver has the GLSL it asks for (a GPU's driver, a newer Mesa), "
                     "or ask the student for the #version the course uses")
        yield Header(tuple(bound), (), (), env, notes)
        failed: ErrorKind = "link" if all(p.kind == "link" for p in bound) else "compile"
        why = phrases.problem_phrase(failed, bound)
        for i, scene in enumerate(scenes):
            yield CaseDone(i, error_case(scene, failed, why), None)
        return
    if bound.plan.ok:
        try:  # names nothing sets, bound by what the render shows (infer.py)
            bound, _ = infer.infer(r, assignment, bound)
        except RenderFault:  # a shader that hangs or crashes on the probes: graded, and told, as it is
            again = _rebound(r, vertex, fragment, assignment)
            if again is None:
                yield Header((), (), (), env, notes)
                yield from _fault_cases(scenes, order, RenderFault("crash", "the render process was restarted"))
                return
            bound = again
    plan = bound.plan
    warnings = list(plan.warnings)
    shown = [s for s in scenes if not s.hidden]  # a student's warnings say nothing of a hidden scene's values
    for b in (b for b in plan.uniforms if b.glsl_type == "int"):  # an int exponent may lose a fraction
        lossy = next(filter(None, (lossy_int_warning(b, s.uniform_values()) for s in shown)), None)
        if lossy:
            warnings.append(SourceProblem(submission.fragment.file, None, lossy, "contract"))
    bindings = tuple(BoundName(b.role, b.name, b.glsl_type, b.alias, b.adapted, b.inferred)
                     for b in (*plan.attributes, *plan.uniforms))
    missing = [no_value(plan, s) for s in scenes] if plan.ok else []
    if missing and all(missing):  # written for a framework that sends what this one does not: said once
        names = sorted({n for m in missing for n in m})
        roles = sorted({b.role for b in plan.uniforms if b.name in names})
        problem = SourceProblem(vertex.file, None, other_framework_words(names, roles, assignment, bound, vertex,
                                                                         fragment), "contract")
        yield Header((*plan.problems, problem), tuple(warnings), bindings, env, notes)
        for i, scene in enumerate(scenes):
            yield CaseDone(i, error_case(scene, "contract", phrase("other-framework", names=names)), None)
        r.gl.release(bound.program)
        return
    yield Header(tuple(plan.problems), tuple(warnings), bindings, env, notes)
    if not plan.ok:
        why = phrases.problem_phrase("contract", plan.problems)
        for i, scene in enumerate(scenes):
            yield CaseDone(i, error_case(scene, "contract", why), None)
        return
    try:
        yield from grade_scenes(r, assignment, bound, scenes, order, images=images)
    finally:
        r.gl.release(bound.program)


def _rebound(r: Session, vertex: ShaderSource, fragment: ShaderSource, assignment: Assignment) -> Bound | None:
    """The program linked again after its render server was replaced (None if that fails too)."""
    try:
        again = bind(r.gl, vertex, fragment, assignment)
    except RenderFault:
        return None
    return again if not isinstance(again, list) else None


def grade_scenes(r: Session, assignment: Assignment, bound: Bound, scenes: tuple[SceneSpec, ...],
                 order: list[int] | None = None, *, images: bool = False) -> Iterator[Event]:
    """The per-scene loop that `grade` (iter_grade) and `validate` (its probes) share: a linked
    program's renders of `scenes`, in `order` (their indices; default: as given), each judged as
    it finishes. A hung or crashed render ends the loop with error cases for the scenes left."""
    order = list(range(len(scenes))) if order is None else order
    plan = bound.plan
    done = 0
    try:
        # Queue everything first, so a render server renders scene k+1 while we compare scene k;
        # each scene's mesh and plan are worked out as it is queued, so the server starts on the
        # first one at once (the student's program was sent ahead: Worker.grade). Each student
        # render is followed by its reference: if the driver dies on scene k, the scenes before
        # it have everything they need.
        tickets: dict[int, Rendered | None] = {}
        unset: dict[int, list[str]] = {}  # per scene, the parameters it cannot give
        for i in order:
            scene = scenes[i]
            unset[i] = no_value(plan, scene)
            if unset[i]:
                tickets[i] = None
                continue
            tickets[i] = submit_student(r, assignment, scene, bound)
            sp = r.scene_plan(assignment, scene)
            if sum(t is not None for t in tickets.values()) == 1 and _may_fit(r, assignment, plan):
                r.reference_plan(assignment, sp.variants[0])  # fitting may need it: after one draw, not all
            r.prefetch(assignment, scene, sp.variants[0], (None, *sp.terms))
        for i in order:
            scene = scenes[i]
            yield CaseStarted(i, scene.id)
            ticket = tickets[i]
            if ticket is None:
                yield CaseDone(i, error_case(scene, "contract", phrase("no-parameters", names=unset[i])), None)
            else:
                result, pictures = grade_case(r, assignment, scene, bound, ticket, images=images)
                yield CaseDone(i, result, pictures)
            done += 1
    except RenderFault as fault:
        yield from _fault_cases(scenes, order[done:], fault)


def _may_fit(r: Session, assignment: Assignment, plan: BindingPlan) -> bool:
    """Whether the student's program leaves out an input the reference declares: fitting may then
    ask for the reference program's roles (`_fits`)."""
    if not assignment.mistakes or not assignment.scenes:
        return False
    variant = r.scene_plan(assignment, assignment.scenes[0]).variants[0]
    return bool(fitting.ignored(set(_declared(reference.Model.of(assignment.spec), variant)), plan.roles()))


@lru_cache(maxsize=16)
def _declared(model: reference.Model, variant: Variant) -> frozenset[str]:
    """The uniforms the reference program declares (once per model, not per student of a batch)."""
    vs, fs = reference.reference_sources(model, variant)
    return frozenset({*declared_uniforms(vs.text), *declared_uniforms(fs.text)})


def other_framework_words(names: list[str], roles: list[str], assignment: Assignment, bound: Bound,
                          vertex: ShaderSource, fragment: ShaderSource) -> str:
    """What a shader that builds its matrices from parameters nothing here sends is told, once:
    the shipped assignments that send them, those that bind the most of its other names (and
    whose file names it uses) first."""
    from ..assignment import load_assignment
    from ..resources import shipped_assignments

    ranked = []
    for name in shipped_assignments():
        try:
            other = load_assignment(name)
        except HarnessError:
            continue
        if not roles or not all(has_value(s.uniform_values(), role) for s in other.scenes for role in roles):
            continue
        plan = plan_for(bound.program, vertex, fragment, other)
        unknown = sum(u.why == "unknown" for u in plan.unbound) + 10 * len(plan.problems)
        file = vertex.file.rsplit("/", 1)[-1].lower()
        place = [f.lower() for f in other.spec.files.vertex].index(file) if file in \
            [f.lower() for f in other.spec.files.vertex] else 50
        # then a framework that composes its own rotations (it sends their angles), and the same model
        ranked.append((unknown, place, other.spec.rotation_order == "xyz", other.spec.model != assignment.spec.model,
                       name))
    fits = [r[-1] for r in sorted(ranked)[:2]]
    shown = ", ".join(f"`{n}`" for n in names)
    where = f" It is written for another framework, such as that of {' or '.join(f'`{f}`' for f in fits)}." \
        if fits else " It is written for another framework."
    return (f"your vertex shader builds its matrices from {shown}, which the framework of `{assignment.id}` does not "
            f"send: it gives whole matrices (or none).{where} Grade it on the assignment it was written for, or write "
            "the vertex shader this framework's way.")


def no_value(plan: BindingPlan, scene: SceneSpec) -> list[str]:
    """The student's names for roles this scene has no value for (framework parameters of a
    scene that gives its matrices directly)."""
    values = scene.uniform_values()
    return [b.name for b in plan.uniforms if not has_value(values, b.role)]


def _within_driver(vertex: ShaderSource, fragment: ShaderSource, env: dict[str, str]
                   ) -> tuple[ShaderSource, ShaderSource, tuple[str, ...]]:
    """Both stages with a #version above the driver's highest GLSL lowered to it, and the notes."""
    found = re.fullmatch(r"(\d+)\.(\d+)\b.*", env.get("glsl_version", ""))
    if not found:  # a backend that does not say (the fake): as written
        return vertex, fragment, ()
    highest = int(found.group(1)) * 100 + int(found.group(2)[:2].ljust(2, "0"))
    (vertex, a), (fragment, b) = lowered_version(vertex, highest), lowered_version(fragment, highest)
    return vertex, fragment, tuple(n for n in (a, b) if n)


def _fault_cases(scenes: tuple[SceneSpec, ...], left: list[int], fault: RenderFault) -> Iterator[Event]:
    """Error results for the cases a hung or crashed render server did not finish (`left`, in the
    order they were drawn: the first is the one it stopped on)."""
    why = phrases.fault_phrase(fault.message, scenes[left[0]].id if left else None,
                               timeout=fault.kind == "timeout", scene=fault.scene)
    kind: ErrorKind = fault.kind
    for n, i in enumerate(left):
        yield CaseDone(i, error_case(scenes[i], kind, why if n == 0 else phrase("not-graded", because=why)), None)
