"""Grade one submission against one assignment.

`iter_grade` yields events as cases finish, so a caller keeps every case already graded even if
the driver later hangs or dies. The GL side is either the local context (tests, trusted code) or
a render server (renderserver.py) that runs the student's shaders in a child process; then all
renders are queued first and each case is compared while the next one renders.

Reference renders are cached in memory for the life of the Renderer, up to MAX_FRAME_BYTES (a
batch renders each scene, variant and term once for the whole class), and on disk (refcache.py).
"""

from __future__ import annotations

import time
from collections import OrderedDict
from collections.abc import Iterator
from dataclasses import dataclass, field, replace

import numpy as np

from harness import compare as cmp
from harness import diagnose, explain, limits, refcache, reference, score
from harness.assignment import Assignment
from harness.backend import GLBackend, Program, Rendered
from harness.contract import BindingPlan, lossy_int_warning, plan_bindings, zero_terms
from harness.frame import DrawState, Frame, Mesh, Texture
from harness.glsl import ShaderSource, SourceProblem, declared_io, declared_uniforms, unwritten_varyings
from harness.mesh import build_mesh
from harness.mistakes import Mistake
from harness.reference import Variant
from harness.renderserver import RenderFault
from harness.results import BoundName, CaseResult, Diagnosis, ErrorKind, Phrase, Status, TermResult, phrase
from harness.scene import SceneSpec
from harness.submission import Submission


@dataclass(frozen=True)
class Header:
    """Everything known once the student's program is linked (or failed to)."""

    errors: tuple[SourceProblem, ...]
    warnings: tuple[SourceProblem, ...]
    bindings: tuple[BoundName, ...]
    environment: dict[str, str]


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


@dataclass
class _Bound:
    program: Program
    plan: BindingPlan


# Reference frames a Renderer keeps in memory (a batch worker's lives for the whole class). The
# shipped assignments need about 350 (all variants, terms and mistakes); beyond the cap the least
# recently used are dropped and come back from the disk cache when needed again.
MAX_FRAME_BYTES = limits.MAX_FRAME_BYTES


def _footprint(frame: Frame) -> int:
    h, w = frame.covered.shape
    return 8 * h * w  # 8-bit planes, two masks, and the edge, valid and brightest masks worked out from them


@dataclass(frozen=True)
class ScenePlan:
    """What grading a scene needs that no student changes: worked out once per Renderer."""

    variants: tuple[Variant, ...]  # accepted, the default first, none that cannot differ here
    terms: tuple[str, ...]  # the term checks, () when off
    passes: tuple[dict[str, np.ndarray], ...]  # uniform values of the full render, then of each term's
    tolerance: float
    state: DrawState  # the framework's culling, winding and textures


@dataclass
class Renderer:
    """Meshes, reference programs and reference frames, cached for as long as it lives."""

    gl: GLBackend  # render.GLContext, renderserver.RemoteGL or fakegl.FakeGL
    meshes: dict[tuple[str, str], Mesh] = field(default_factory=dict)
    programs: dict[tuple[object, ...], _Bound] = field(default_factory=dict)
    frames: OrderedDict[tuple[object, ...], Frame] = field(default_factory=OrderedDict)  # least recent first
    pending: dict[tuple[object, ...], tuple[Rendered, int]] = field(default_factory=dict)
    _disk_bases: dict[tuple[object, ...], str] = field(default_factory=dict)
    _plans: dict[tuple[int, int], tuple[Assignment, SceneSpec, ScenePlan]] = field(default_factory=dict)
    textures: dict[str, Texture] = field(default_factory=dict)  # by repr of the scene's texture value
    _frame_bytes: int = 0

    def scene_plan(self, assignment: Assignment, scene: SceneSpec) -> ScenePlan:
        key = (id(assignment), id(scene))
        entry = self._plans.get(key)
        if entry is None or entry[0] is not assignment or entry[1] is not scene:  # ids of objects since freed
            terms = _term_checks(assignment, scene)
            values = scene.uniform_values()
            sp = ScenePlan(tuple(_variants_for(assignment, scene)), terms,
                           (values, *(zero_terms(values, t) for t in terms)), assignment.tolerance(scene).abs,
                           self.draw_state(scene))
            entry = self._plans[key] = (assignment, scene, sp)
        return entry[2]

    def draw_state(self, scene: SceneSpec) -> DrawState:
        from harness.texture import build_texture

        textures = []
        for name, value in (scene.textures or {}).items():
            k = repr(value)
            if k not in self.textures:
                self.textures[k] = build_texture(value)
            textures.append((name, self.textures[k]))
        return DrawState(scene.cull or "none", scene.front_face or "ccw", tuple(textures))

    def mesh(self, scene: SceneSpec) -> Mesh:
        key = (repr(scene.mesh), str(scene.base_dir))
        if key not in self.meshes:
            self.meshes[key] = build_mesh(scene.mesh, scene.base_dir)
        return self.meshes[key]

    def reference(self, assignment: Assignment, variant: Variant, mistake: Mistake | None = None) -> _Bound:
        """The reference program for a variant, or a known mistake's version of it."""
        spec = assignment.spec
        key = (spec.model, spec.diffuse_only, variant, mistake.id if mistake else None)
        bound = self.programs.get(key)
        if bound is None or bound.program.generation != self.gl.generation:  # a restarted server
            vs, fs = _sources(assignment, variant, mistake)
            built = bind(self.gl, vs, fs)
            if isinstance(built, list) or not built.plan.ok:
                raise RuntimeError(f"the reference shader does not build: {built}")  # a bug of ours
            self.programs[key] = bound = built
        return bound

    def _key(self, assignment: Assignment, scene: SceneSpec, variant: Variant, term: str | None,
             mistake: Mistake | None = None) -> tuple[object, ...]:
        spec = assignment.spec
        return (spec.model, spec.diffuse_only, variant, mistake.id if mistake else None, scene.render_key,
                str(scene.base_dir), term)

    def prefetch(self, assignment: Assignment, scene: SceneSpec, variant: Variant,
                 terms: tuple[str | None, ...], mistake: Mistake | None = None) -> None:
        """Start the reference renders that neither memory nor disk holds (one request for all)."""
        todo = []
        for t in terms:
            key = self._key(assignment, scene, variant, t, mistake)
            pending = self.pending.get(key)
            if pending is not None and getattr(pending[0], "generation", self.gl.generation) != self.gl.generation:
                del self.pending[key]  # asked of a render server that has since been replaced
            if key in self.frames or key in self.pending:
                continue
            cached = refcache.load(self._disk_key(assignment, scene, variant, t, mistake))
            if cached is not None:
                self._keep(key, cached)
            else:
                todo.append(t)
        if todo:
            ref = self.reference(assignment, variant, mistake)
            sp = self.scene_plan(assignment, scene)
            by_term = dict(zip((None, *sp.terms), sp.passes, strict=True))  # the student's passes, the same values
            passes = [by_term[t] for t in todo]
            ticket = self.gl.submit_passes(ref.program, ref.plan, self.mesh(scene), passes, scene.size,
                                           scene.background, sp.state, whose="reference")
            for i, t in enumerate(todo):
                self.pending[self._key(assignment, scene, variant, t, mistake)] = (ticket, i)

    def reference_frames(self, assignment: Assignment, scene: SceneSpec, variant: Variant,
                         terms: tuple[str | None, ...], mistake: Mistake | None = None) -> list[Frame]:
        """The reference's full render (term None) and term renders, or a known mistake's."""
        self.prefetch(assignment, scene, variant, terms, mistake)
        out = []
        for t in terms:
            key = self._key(assignment, scene, variant, t, mistake)
            frame = self.frames.get(key)
            if frame is None and key not in self.pending:  # dropped from memory since: from disk, or again
                self.prefetch(assignment, scene, variant, (t,), mistake)
                frame = self.frames.get(key)
            if frame is None:
                ticket, i = self.pending.pop(key)
                frame = ticket.result()[i]
                refcache.store(self._disk_key(assignment, scene, variant, t, mistake), frame)
                self._keep(key, frame)
            else:
                self.frames.move_to_end(key)  # recently used: the last to be dropped
            out.append(frame)
        return out

    def _keep(self, key: tuple[object, ...], frame: Frame) -> None:
        """Remember a reference frame, dropping the least recently used beyond MAX_FRAME_BYTES."""
        if key in self.frames:
            return
        self.frames[key] = frame
        self._frame_bytes += _footprint(frame)
        while self._frame_bytes > MAX_FRAME_BYTES and len(self.frames) > 1:
            _, dropped = self.frames.popitem(last=False)
            self._frame_bytes -= _footprint(dropped)

    def _disk_key(self, assignment: Assignment, scene: SceneSpec, variant: Variant,
                  term: str | None, mistake: Mistake | None = None) -> str:
        spec = assignment.spec
        base_key = (spec.model, spec.diffuse_only, variant, mistake.id if mistake else None, scene)
        base = self._disk_bases.get(base_key)
        if base is None:
            vs, fs = _sources(assignment, variant, mistake)
            mesh_file = ""
            if scene.mesh.file:
                p = (scene.base_dir / scene.mesh.file).resolve()
                st = p.stat() if p.exists() else None
                mesh_file = f"{p}:{st.st_size}:{st.st_mtime_ns}" if st else str(p)
            env = self.gl.environment()
            base = refcache.key(vs.text, fs.text, scene.render_key, mesh_file, env["renderer"], env["gl_version"])
            self._disk_bases[base_key] = base
        return f"{base}-{term or 'full'}"


def _sources(assignment: Assignment, variant: Variant,
             mistake: Mistake | None) -> tuple[ShaderSource, ShaderSource]:
    spec = assignment.spec
    if mistake is None:
        return reference.reference_sources(spec.model, variant, diffuse_only=spec.diffuse_only)
    return mistake.sources(spec.model, variant, diffuse_only=spec.diffuse_only)


def bind(gl: GLBackend, vs: ShaderSource, fs: ShaderSource, assignment: Assignment | None = None
         ) -> _Bound | list[SourceProblem]:
    """Compile and link, then bind by role what the assignment's scenes provide (all of it for
    the reference, which declares only roles)."""
    program = gl.compile(vs, fs, whose="student" if assignment is not None else "reference")
    if isinstance(program, list):
        return program
    declared = {n: (t, vs.file, line) for n, (t, line) in declared_uniforms(vs.text).items()}
    declared.update({n: (t, fs.file, line) for n, (t, line) in declared_uniforms(fs.text).items()
                     if n not in declared})
    attributes = {n: (t, vs.file, line) for n, (q, t, line) in declared_io(vs.text).items() if q in ("attribute", "in")}
    plan = plan_bindings(program.active, declared, attributes=attributes, vertex_file=vs.file,
                         extra_aliases=assignment.spec.aliases if assignment else None,
                         constants=assignment.constants if assignment else None,
                         textures=assignment.textured if assignment else frozenset())
    if assignment is not None:  # what the linker lets through in GLSL 1.30+, told in both files
        plan = replace(plan, warnings=(*plan.warnings, *unwritten_varyings(vs, fs)))
    return _Bound(program, plan)


def _variants_for(assignment: Assignment, scene: SceneSpec) -> list[Variant]:
    """Accepted variants, without those that cannot differ on this scene."""
    out = []
    rigid = scene.normal_matrix_is_rigid()
    for v in reference.variants(assignment.spec):
        if rigid:  # model-view and inverse-transpose normals agree after normalising
            v = Variant(v.clamp_diffuse, v.gate_specular, "inverse_transpose")
        if assignment.spec.diffuse_only:
            v = Variant(v.clamp_diffuse, False, v.normal_matrix)
        if v not in out:
            out.append(v)
    return out


def _term_checks(assignment: Assignment, scene: SceneSpec) -> tuple[str, ...]:
    spec = assignment.spec
    return spec.terms if assignment.term_checks(scene) and len(spec.terms) > 1 else ()


def submit_student(r: Renderer, assignment: Assignment, scene: SceneSpec, student: _Bound) -> Rendered:
    """Queue the student's full render and its term renders for one scene (one request)."""
    sp = r.scene_plan(assignment, scene)
    return r.gl.submit_passes(student.program, student.plan, r.mesh(scene), list(sp.passes), scene.size,
                              scene.background, sp.state)


def grade_case(r: Renderer, assignment: Assignment, scene: SceneSpec, student: _Bound, rendered: Rendered, *,
               images: bool) -> tuple[CaseResult, dict[str, np.ndarray] | None]:
    t0 = time.perf_counter()
    sp = r.scene_plan(assignment, scene)
    tol = sp.tolerance
    credit_spec = assignment.spec.credit
    silhouette = assignment.spec.silhouette_allowance
    terms_checked = sp.terms
    frame, *term_frames = rendered.result()

    accepted = sp.variants
    # the default variant comes with its term renders in the same pass; the others only if needed
    variant = accepted[0]
    (ref_frame, *_) = r.reference_frames(assignment, scene, variant, (None, *terms_checked))
    full = cmp.compare(frame, ref_frame, tolerance=tol, silhouette=silhouette)
    if full.matched < full.pixels and len(accepted) > 1:
        # rank every accepted variant by exact matches, then compare the best one fully
        refs = [ref_frame] + [r.reference_frames(assignment, scene, v, (None,))[0] for v in accepted[1:]]
        fractions = cmp.match_fractions(frame, refs, tolerance=tol)
        k = max(range(len(accepted)), key=lambda i: fractions[i])
        if k > 0:
            candidate = cmp.compare(frame, refs[k], tolerance=tol, silhouette=silhouette)
            if candidate.matched > full.matched:
                full, variant, ref_frame = candidate, accepted[k], refs[k]

    terms: list[TermResult] = []
    ref_terms = r.reference_frames(assignment, scene, variant, terms_checked)
    for term, st, rt in zip(terms_checked, term_frames, ref_terms, strict=True):
        ct = cmp.compare(st, rt, tolerance=tol, silhouette=silhouette, active_only=True, stats=False)
        lit = bool((rt.covered & (rt.brightest > tol)).any())
        present = bool((st.covered & (st.brightest > tol)).any())
        terms.append(score.term_result(term, ct, exercised=lit, present=present, credit=credit_spec))
    credit = score.case_credit(full, tuple(terms), credit_spec)
    status = score.status_for(credit)
    diagnosis: tuple[Diagnosis, ...] = ()
    look = cmp.flat_look(frame, tolerance=tol) if status is not Status.PASS else None
    unlit = status is not Status.PASS and diagnose.shows_no_lighting(
        look, cmp.flat_look(ref_frame, tolerance=tol) if look else None, tuple(terms), student.plan)
    candidates = diagnose.candidates(assignment.mistakes, tuple(terms)) if status is not Status.PASS and not unlit \
        else ()
    if candidates:
        # like against like: exact matches for the reference and the mistakes alike
        mistake_frames = [r.reference_frames(assignment, scene, variant, (None,), m)[0] for m in candidates]
        m_ref, *m_mistakes = cmp.match_fractions(frame, [ref_frame, *mistake_frames], tolerance=tol,
                                                 nan_matches_nan=True)
        diagnosis = diagnose.diagnose_case(m_ref, zip(candidates, m_mistakes, strict=True), tuple(terms))
    why, details = explain.case_phrases(full, tuple(terms), status, bound_roles=student.plan.roles(),
                                        tolerance=tol)
    if unlit:  # no known mistake: say what keeps the lighting from showing
        why, extra = explain.unlit_phrases(look, student.plan, places_with_matrices=not scene.matrices_are_identity())
        details = (*extra, *details)
    # what is reported is what the JSON holds (6 digits), so the model reads back from it unchanged
    result = CaseResult(
        id=scene.id, title=scene.title, status=status, points=round(scene.points * credit, 4),
        max_points=scene.points, hidden=scene.hidden, match_fraction=round(full.match_fraction, 6),
        pixels=full.pixels, coverage_errors=full.coverage_errors, nonfinite_pixels=full.nonfinite,
        mean_abs_error=round(full.mean_abs_error, 6), max_abs_error=full.max_abs_error, rmse=round(full.rmse, 6),
        worst_pixel=full.worst, variant=variant.name,
        terms=tuple(replace(t, match_fraction=round(t.match_fraction, 6), credit=round(t.credit, 6)) for t in terms),
        why=why, details=details, diagnosis=diagnosis, elapsed_s=round(time.perf_counter() - t0, 6),
    )
    pictures = None
    if images:
        pictures = {"student": frame.to_u8(), "reference": ref_frame.to_u8(),
                    "diff": cmp.diff_heatmap(frame, ref_frame)}
    return result, pictures


def error_case(scene: SceneSpec, kind: ErrorKind, why: Phrase) -> CaseResult:
    return CaseResult(id=scene.id, title=scene.title, status=Status.ERROR, points=0.0, max_points=scene.points,
                      hidden=scene.hidden, why=why, error_kind=kind)


def iter_grade(assignment: Assignment, submission: Submission, *, software: bool = False,
               images: bool = False, renderer: Renderer | None = None) -> Iterator[Event]:
    if renderer is None:
        from harness.render import GLContext

        renderer = Renderer(GLContext.get(software=software))
    r = renderer
    env = r.gl.environment()
    scenes = assignment.scenes
    if not submission.complete or submission.problems:
        problems = tuple(submission.problems)
        yield Header(problems, (), (), env)
        why = explain.problem_phrase("input", problems)
        for i, scene in enumerate(scenes):
            yield CaseDone(i, error_case(scene, "input", why), None)
        return
    assert submission.vertex and submission.fragment
    try:
        bound = bind(r.gl, submission.vertex, submission.fragment, assignment)
    except RenderFault as fault:
        yield Header((), (), (), env)
        yield from _fault_cases(scenes, 0, fault)
        return
    if isinstance(bound, list):
        yield Header(tuple(bound), (), (), env)
        why = explain.problem_phrase("link" if all(p.kind == "link" for p in bound) else "compile", bound)
        for i, scene in enumerate(scenes):
            yield CaseDone(i, error_case(scene, "compile", why), None)
        return
    plan = bound.plan
    warnings = list(plan.warnings)
    for b in (b for b in plan.uniforms if b.glsl_type == "int"):  # an int exponent may lose a fraction
        lossy = next(filter(None, (lossy_int_warning(b, s.uniform_values()) for s in scenes)), None)
        if lossy:
            warnings.append(SourceProblem(submission.fragment.file, None, lossy, "contract"))
    bindings = tuple(BoundName(b.role, b.name, b.glsl_type, b.alias, b.adapted)
                     for b in (*plan.attributes, *plan.uniforms))
    yield Header(tuple(plan.problems), tuple(warnings), bindings, env)
    if not plan.ok:
        why = explain.problem_phrase("contract", plan.problems)
        for i, scene in enumerate(scenes):
            yield CaseDone(i, error_case(scene, "contract", why), None)
        return
    done = 0
    try:
        # Queue everything first, so a render server renders scene k+1 while we compare scene k.
        # Each student render is followed by its reference: if the driver dies on scene k, the
        # scenes before it have everything they need.
        tickets: list[Rendered | None] = []
        unset = [_no_value(plan, scene) for scene in scenes]  # parameters a scene cannot give
        for scene, missing in zip(scenes, unset, strict=True):
            if missing:
                tickets.append(None)
                continue
            tickets.append(submit_student(r, assignment, scene, bound))
            sp = r.scene_plan(assignment, scene)
            r.prefetch(assignment, scene, sp.variants[0], (None, *sp.terms))
        for i, scene in enumerate(scenes):
            yield CaseStarted(i, scene.id)
            ticket = tickets[i]
            if ticket is None:
                yield CaseDone(i, error_case(scene, "contract", phrase("no-parameters", names=unset[i])), None)
            else:
                result, pictures = grade_case(r, assignment, scene, bound, ticket, images=images)
                yield CaseDone(i, result, pictures)
            done = i + 1
    except RenderFault as fault:
        yield from _fault_cases(scenes, done, fault)
        return
    finally:
        r.gl.release(bound.program)


def _no_value(plan: BindingPlan, scene: SceneSpec) -> list[str]:
    """The student's names for roles this scene has no value for (framework parameters of a
    scene that gives its matrices directly)."""
    values = scene.uniform_values()
    return [b.name for b in plan.uniforms if b.role not in values and b.role != "kCoeff"]


def _fault_cases(scenes: tuple[SceneSpec, ...], done: int, fault: RenderFault) -> Iterator[Event]:
    """Error results for the cases a hung or crashed render server did not finish."""
    why = explain.fault_phrase(fault.message, scenes[done].id if done < len(scenes) else None,
                               timeout=fault.kind == "timeout", scene=fault.scene)
    kind: ErrorKind = fault.kind if fault.kind in ("timeout", "crash", "memory") else "crash"  # type: ignore[assignment]
    for i in range(done, len(scenes)):
        yield CaseDone(i, error_case(scenes[i], kind, why if i == done else phrase("not-graded", because=why)), None)
