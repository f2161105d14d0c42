"""Grade one submission against one assignment.

`iter_grade` yields events as cases finish, so a caller keeps every case already graded even if
the driver later hangs or dies. The GL side is either the local context (tests, trusted code) or
a render server (renderserver.py) that runs the student's shaders in a child process; then all
renders are queued first and each case is compared while the next one renders.

The Renderer keeps what no student changes (meshes, reference programs, scene plans) and a
ReferenceStore (refstore.py) of reference frames, in memory and on disk; grade_case fetches the
frames a case needs and judges them with the pure steps of judge.py.
"""

from __future__ import annotations

import time
from collections.abc import Iterator
from dataclasses import dataclass, field, replace

import numpy as np

from harness import explain, judge, refcache, reference
from harness.assignment import Assignment
from harness.backend import GLBackend, Program, Rendered
from harness.contract import BindingPlan, lossy_int_warning, plan_bindings, zero_terms
from harness.frame import DrawState, Frame, Mesh, Texture
from harness.glsl import ShaderSource, SourceProblem, declared_io, declared_uniforms, unwritten_varyings
from harness.mesh import build_mesh
from harness.mistakes import Mistake
from harness.reference import Variant
from harness.refstore import ReferenceStore, RefKey
from harness.renderserver import RenderFault
from harness.results import BoundName, CaseResult, ErrorKind, Phrase, Status, phrase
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


@dataclass(frozen=True)
class ScenePlan:
    """What grading a scene needs that no student changes: worked out once per Renderer."""

    variants: tuple[Variant, ...]  # accepted, the default first, none that cannot differ here
    terms: tuple[str, ...]  # the term checks, () when off
    passes: tuple[dict[str, np.ndarray], ...]  # uniform values of the full render, then of each term's
    rules: judge.Rules
    state: DrawState  # the framework's culling, winding and textures


@dataclass
class Renderer:
    """Meshes, reference programs and the reference store, kept for as long as it lives; it asks
    the GL side for the renders the store lacks."""

    gl: GLBackend  # render.GLContext, renderserver.RemoteGL or fakegl.FakeGL
    store: ReferenceStore = field(default_factory=ReferenceStore)
    meshes: dict[tuple[str, str], Mesh] = field(default_factory=dict)
    programs: dict[RefKey, _Bound] = field(default_factory=dict)  # by RefKey.program
    _plans: dict[tuple[int, int], tuple[Assignment, SceneSpec, ScenePlan]] = field(default_factory=dict)
    textures: dict[str, Texture] = field(default_factory=dict)  # by repr of the scene's texture value

    def scene_plan(self, assignment: Assignment, scene: SceneSpec) -> ScenePlan:
        key = (id(assignment), id(scene))
        entry = self._plans.get(key)
        if entry is None or entry[0] is not assignment or entry[1] is not scene:  # ids of objects since freed
            terms = _term_checks(assignment, scene)
            values = scene.uniform_values()
            spec = assignment.spec
            rules = judge.Rules(assignment.tolerance(scene).abs, spec.silhouette_allowance, spec.credit)
            sp = ScenePlan(tuple(_variants_for(assignment, scene)), terms,
                           (values, *(zero_terms(values, t) for t in terms)), rules, self.draw_state(scene))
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
        key = RefKey.of(assignment, variant, mistake)
        bound = self.programs.get(key)
        if bound is None or bound.program.generation != self.gl.generation:  # a restarted server
            vs, fs = _sources(assignment, variant, mistake)
            built = bind(self.gl, vs, fs)
            if isinstance(built, list) or not built.plan.ok:
                raise RuntimeError(f"the reference shader does not build: {built}")  # a bug of ours
            self.programs[key] = bound = built
        return bound

    def prefetch(self, assignment: Assignment, scene: SceneSpec, variant: Variant,
                 terms: tuple[str | None, ...], mistake: Mistake | None = None) -> None:
        """Start the reference renders that the store lacks (one request for all)."""
        keys = [RefKey.of(assignment, variant, mistake, scene, t) for t in terms]
        todo = self.store.missing(keys, generation=self.gl.generation,
                                  disk_base=lambda: self._disk_base(assignment, scene, variant, mistake))
        if todo:
            ref = self.reference(assignment, variant, mistake)
            sp = self.scene_plan(assignment, scene)
            by_term = dict(zip((None, *sp.terms), sp.passes, strict=True))  # the student's passes, the same values
            ticket = self.gl.submit_passes(ref.program, ref.plan, self.mesh(scene), [by_term[k.term] for k in todo],
                                           scene.size, scene.background, sp.state, whose="reference")
            self.store.expect(todo, ticket)

    def reference_frames(self, assignment: Assignment, scene: SceneSpec, variant: Variant,
                         terms: tuple[str | None, ...], mistake: Mistake | None = None) -> list[Frame]:
        """The reference's full render (term None) and term renders, or a known mistake's."""
        self.prefetch(assignment, scene, variant, terms, mistake)
        out = []
        for t in terms:
            key = RefKey.of(assignment, variant, mistake, scene, t)
            frame = self.store.get(key)
            if frame is None:  # dropped from memory since: from disk, or rendered again
                self.prefetch(assignment, scene, variant, (t,), mistake)
                frame = self.store.get(key)
                assert frame is not None
            out.append(frame)
        return out

    def _disk_base(self, assignment: Assignment, scene: SceneSpec, variant: Variant, mistake: Mistake | None) -> str:
        """What a reference render's frames depend on, for the disk cache's key."""
        vs, fs = _sources(assignment, variant, mistake)
        mesh_file = ""
        if scene.mesh.file:
            p = (scene.base_dir / scene.mesh.file).resolve()
            st = p.stat() if p.exists() else None
            mesh_file = f"{p}:{st.st_size}:{st.st_mtime_ns}" if st else str(p)
        env = self.gl.environment()
        return refcache.key(vs.text, fs.text, scene.render_key, mesh_file, env["renderer"], env["gl_version"])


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
    """The student's frames for a scene, judged: the references each step needs are fetched here,
    the steps themselves (judge.py) are pure."""
    t0 = time.perf_counter()
    sp = r.scene_plan(assignment, scene)
    rules = sp.rules
    frame, *term_frames = rendered.result()

    def references(variant: Variant, terms: tuple[str | None, ...] = (None,),
                   mistake: Mistake | None = None) -> list[Frame]:
        return r.reference_frames(assignment, scene, variant, terms, mistake)

    # the default variant comes with its term renders in the same pass; the others only if needed
    ref_frame = references(sp.variants[0], (None, *sp.terms))[0]
    full, k = judge.compare_full(frame, ref_frame, rules), 0
    if full.matched < full.pixels and len(sp.variants) > 1:
        candidates = [ref_frame, *(references(v)[0] for v in sp.variants[1:])]
        k, full = judge.best_variant(frame, full, candidates, rules)
        ref_frame = candidates[k]
    variant = sp.variants[k]
    terms = judge.term_results(sp.terms, term_frames, references(variant, sp.terms), rules)
    credit, status = judge.verdict(full, terms, rules)
    unlit = judge.no_lighting(frame, ref_frame, status, terms, student.plan, rules)
    suspected = judge.suspects(assignment.mistakes, status, terms, unlit)
    found = judge.diagnosis(frame, ref_frame, suspected, [references(variant, (None,), m)[0] for m in suspected],
                            terms, rules)
    why, details = judge.explanation(full, terms, status, student.plan, rules, unlit,
                                     places_with_matrices=not scene.matrices_are_identity())
    result = judge.case_result(scene, credit=credit, status=status, full=full, variant=variant, terms=terms,
                               why=why, details=details, found=found, elapsed_s=time.perf_counter() - t0)
    return result, judge.pictures(frame, ref_frame) if images else None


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
