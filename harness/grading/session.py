"""What grading a submission keeps for as long as it lives: meshes, textures, scene plans, the
reference programs and the reference store (grading/store.py). It asks the GL side (gl/seam.py) for
the renders the store lacks, and binds a program's names to the roles the framework sets.
"""

from __future__ import annotations

from collections import OrderedDict
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field, replace
from functools import partial

import numpy as np

from .. import reference
from ..assignment import Assignment
from ..cache import frames as refcache
from ..cache import validated
from ..contract import ActiveVar, BindingPlan, plan_bindings, zero_terms
from ..diagnosis import fitting
from ..diagnosis.catalogue import Mistake, catalogue
from ..frame import DrawState, Frame, Mesh, Sketch, Texture
from ..gl.seam import GLBackend, Program, Rendered
from ..glsl import Reads, ShaderSource, SourceProblem, declared_io, declared_uniforms, unwritten_varyings
from ..mesh import build_mesh
from ..reference import Variant
from ..scene import SceneSpec
from . import judge
from .compare import Deferred
from .store import ReferenceStore, RefKey

MAX_SKETCHED = 256  # requests whose sketches a session keeps (a batch's scenes' mistakes and fitting values)


@dataclass
class Bound:
    """A linked program and how its names bind to the roles, constants and samplers."""

    program: Program
    plan: BindingPlan


@dataclass(frozen=True)
class ScenePlan:
    """What grading a scene needs that no student changes: worked out once per Session."""

    variants: tuple[Variant, ...]  # accepted, the default first, none that cannot differ here
    terms: tuple[str, ...]  # the term checks, () when off
    passes: tuple[dict[str, np.ndarray], ...]  # uniform values of the full render, then of each term's
    rules: judge.Rules
    state: DrawState  # the framework's culling, winding and textures


@dataclass
class Session:
    """Meshes, reference programs and the reference store, kept for as long as it lives; it asks
    the GL side for the renders the store lacks."""

    gl: GLBackend  # gl/context.GLContext, gl/server.RemoteGL or gl/fake.FakeGL
    store: ReferenceStore = field(default_factory=ReferenceStore)
    meshes: dict[tuple[str, str], Mesh] = field(default_factory=dict)
    programs: dict[RefKey, Bound] = field(default_factory=dict)  # by RefKey.program
    _plans: dict[tuple[int, int], tuple[Assignment, SceneSpec, ScenePlan]] = field(default_factory=dict)
    textures: dict[str, Texture] = field(default_factory=dict)  # by repr of the scene's texture value
    _ref_plans: dict[RefKey, BindingPlan] = field(default_factory=dict)  # by RefKey.program: reference_plan
    _code: str | None = None  # this shadergrade's code, for reference_plan's disk key
    _sketches: OrderedDict[str, tuple[Sketch | None, ...]] = field(default_factory=OrderedDict)  # `sketched`'s
    _source_keys: dict[RefKey, str] = field(default_factory=dict)  # by RefKey.program: _disk_base's

    def scene_plan(self, assignment: Assignment, scene: SceneSpec) -> ScenePlan:
        key = (id(assignment), id(scene))
        entry = self._plans.get(key)
        if entry is None or entry[0] is not assignment or entry[1] is not scene:  # ids of objects since freed
            terms = _term_checks(assignment, scene)
            values = scene.uniform_values()
            spec = assignment.spec
            rules = judge.Rules(assignment.tolerance(scene).abs, spec.silhouette_allowance, spec.credit)
            sp = ScenePlan(tuple(_variants_for(assignment, scene)), terms,
                           (values, *(zero_terms(values, t, assignment.held_roles) for t in terms)), rules,
                           self.draw_state(scene, spec.normal_w))
            entry = self._plans[key] = (assignment, scene, sp)
        return entry[2]

    def draw_state(self, scene: SceneSpec, normal_w: float = 1.0) -> DrawState:
        from ..texture import build_texture

        textures = []
        for name, value in (scene.textures or {}).items():
            k = repr(value)
            if k not in self.textures:
                self.textures[k] = build_texture(value)
            textures.append((name, self.textures[k]))
        return DrawState(scene.cull or "none", scene.front_face or "ccw", tuple(textures), float(normal_w))

    def mesh(self, scene: SceneSpec) -> Mesh:
        key = (repr(scene.mesh), str(scene.base_dir))
        if key not in self.meshes:
            self.meshes[key] = build_mesh(scene.mesh, scene.base_dir)
        return self.meshes[key]

    def reference(self, assignment: Assignment, variant: Variant, mistake: Mistake | None = None) -> Bound:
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

    def reference_plan(self, assignment: Assignment, variant: Variant, mistake: Mistake | None = None) -> BindingPlan:
        """How the reference program's names bind (what fitting asks of it), without compiling it
        where the disk cache knows what the driver made of its sources: a grade whose reference
        frames all come from disk then compiles no reference program, about 10-30 ms of the render
        server's time each. The active names are kept in the signed store, keyed by the sources,
        the driver and this shadergrade's code (cache/validated.py), like a validated assignment."""
        key = RefKey.of(assignment, variant, mistake)
        plan = self._ref_plans.get(key)
        if plan is None:
            vs, fs = _sources(assignment, variant, mistake)
            disk = self._active_key(vs, fs)
            bound = self.programs.get(key)
            active = None if bound is not None or disk is None else \
                validated.load("programs", disk, tuple[ActiveVar, ...])
            if active is not None:
                plan = plan_for(Program(None, list(active)), vs, fs, None)
            else:
                bound = bound or self.reference(assignment, variant, mistake)
                plan = bound.plan
                if disk is not None:
                    validated.store("programs", disk, tuple(bound.program.active))
            self._ref_plans[key] = plan
        return plan

    def _active_key(self, vs: ShaderSource, fs: ShaderSource) -> str | None:
        """The disk key of a reference program's active names (None: no key can be made)."""
        if self._code is None:
            self._code = validated.key(()) or ""  # once a session: it reads the package's files
        env = self.gl.environment()
        return refcache.key("active", self._code, vs.text, fs.text, env["renderer"], env["gl_version"]) \
            if self._code else None

    def prefetch(self, assignment: Assignment, scene: SceneSpec, variant: Variant,
                 terms: tuple[str | None, ...], mistake: Mistake | None = None) -> list[RefKey]:
        """Start the reference renders that the store lacks (one request for all); their keys."""
        keys = [RefKey.of(assignment, variant, mistake, scene, t) for t in terms]
        self._prefetch(keys, assignment, scene, variant, mistake)
        return keys

    def _prefetch(self, keys: list[RefKey], assignment: Assignment, scene: SceneSpec, variant: Variant,
                  mistake: Mistake | None) -> None:
        todo = self.store.missing(keys, generation=self.gl.generation,
                                  disk_base=lambda: self._disk_base(assignment, scene, variant, mistake))
        if todo:
            ref = self.reference(assignment, variant, mistake)
            sp = self.scene_plan(assignment, scene)
            # Each pass is drawn where the student's same pass is, side by side: llvmpipe's
            # interpolation differs by one 8-bit step here and there from one place in the
            # framebuffer to the next, so a frame drawn elsewhere (the ambient term first, when the
            # disk held the full render) is not the same frame. Missing only some: the passes up to
            # the last of them are drawn, and each is taken from its own place.
            places = [(None, *sp.terms).index(k.term) for k in todo]
            ticket = self.gl.submit_passes(ref.program, ref.plan, self.mesh(scene), list(sp.passes[:max(places) + 1]),
                                           scene.size, scene.background, sp.state, whose="reference")
            self.store.expect(todo, ticket, places)

    def case_inputs(self, assignment: Assignment, scene: SceneSpec, student: Bound, rendered: Rendered
                    ) -> judge.CaseInputs:
        """What judging one case reads: the student's frames (waited for) and the case's references."""
        sp = self.scene_plan(assignment, scene)
        frame, *term_frames = rendered.result()
        refs = _SceneReferences(self, assignment, scene, sp.variants[0], sp.terms)
        return judge.CaseInputs(scene, frame, tuple(term_frames), sp.variants, sp.terms, student.plan,
                                assignment.mistakes, refs)

    def reference_frames(self, assignment: Assignment, scene: SceneSpec, variant: Variant,
                         terms: tuple[str | None, ...], mistake: Mistake | None = None) -> list[Frame]:
        """The reference's full render (term None) and term renders, or a known mistake's."""
        keys = self.prefetch(assignment, scene, variant, terms, mistake)
        return [self.stored(key, assignment, scene, variant, mistake) for key in keys]

    def stored(self, key: RefKey, assignment: Assignment, scene: SceneSpec, variant: Variant,
               mistake: Mistake | None = None) -> Frame:
        """The frame of a key `prefetch` gave."""
        frame = self.store.get(key)
        if frame is None:  # dropped from memory since: from disk, or rendered again
            self._prefetch([key], assignment, scene, variant, mistake)
            frame = self.store.get(key)
            assert frame is not None
        return frame

    def reference_overridden(self, assignment: Assignment, scene: SceneSpec, variant: Variant,
                             candidates: list[fitting.Candidate]) -> list[Frame]:
        """The reference's full render with some uniform values replaced, one per candidate: stored
        like any reference render (a student who runs the grader again asks for the same ones),
        and the missing ones rendered one request each, where the full render is drawn."""
        sp = self.scene_plan(assignment, scene)
        direction, keys = _overridden_keys(assignment, scene, variant, candidates)
        by_key = dict(zip(keys, candidates, strict=True))
        for as_dir in (False, True):
            mistake = direction if as_dir else None
            mine = [k for k, c in by_key.items() if c.as_direction == as_dir]
            def base(m: Mistake | None = mistake) -> str:
                return self._disk_base(assignment, scene, variant, m)

            todo = self.store.missing(mine, generation=self.gl.generation, disk_base=base)
            if todo:
                ref = self.reference(assignment, variant, mistake)
                for k in todo:  # each where the student's full render is (`prefetch` says why): one request each
                    self.store.expect([k], self.gl.submit_passes(ref.program, ref.plan, self.mesh(scene),
                                                                 [{**sp.passes[0], **by_key[k].overrides}],
                                                                 scene.size, scene.background, sp.state,
                                                                 whose="reference"))
        out = []
        for key in keys:
            frame = self.store.get(key)
            if frame is None:  # loaded from disk, then dropped from memory by the others: once more
                out += self.reference_overridden(assignment, scene, variant, [by_key[key]])
            else:
                out.append(frame)
        return out

    def overridden_sketched(self, assignment: Assignment, scene: SceneSpec, variant: Variant,
                            candidates: list[fitting.Candidate]) -> list[Frame | Deferred]:
        """`reference_overridden`'s frames, or their sketches where the disk keeps them (`sketched`)."""
        direction, keys = _overridden_keys(assignment, scene, variant, candidates)
        by_key = dict(zip(keys, candidates, strict=True))

        def base(k: RefKey) -> Callable[[], str]:
            return partial(self._disk_base, assignment, scene, variant, direction if by_key[k].as_direction else None)

        return self.sketched(keys, base, lambda ks: self.reference_overridden(assignment, scene, variant,
                                                                              [by_key[k] for k in ks]))

    def sketched(self, keys: list[RefKey], base: Callable[[RefKey], Callable[[], str]],
                 fetch: Callable[[list[RefKey]], list[Frame]]) -> list[Frame | Deferred]:
        """The frames of `keys`, asked for together (`fetch` gets them, rendering what it must).
        Where the disk keeps the request's sketches, each frame that neither memory nor a render on
        its way holds comes as a `Deferred`, read only if its sketch cannot tell it apart from the
        student's render: a failing case ranks its mistakes' and fitting values' frames against
        diagnosis's bar, most of them far below it, and a frame read costs a read and a signature
        check of all its bytes (learnopengl-basic: some 900 frames a failing student). Without
        sketches on disk, every frame is fetched and their sketches are kept for the next time."""
        if all(self.store.holds(k) for k in keys):
            return list(fetch(keys))
        index = refcache.key("sketches", *(self.store.disk_key(k, base(k)) for k in keys))
        sketches = self._sketches.pop(index, None)
        if sketches is None:
            sketches = refcache.load_sketches(index, len(keys))
        frames: list[Frame | Deferred]
        if sketches is None:
            fetched = fetch(keys)
            sketches, frames = tuple(Sketch.of(f) for f in fetched), list(fetched)
            refcache.store_sketches(index, sketches)
        else:
            now = [k for k, s in zip(keys, sketches, strict=True) if s is None or self.store.holds(k)]
            got = dict(zip(now, fetch(now), strict=True)) if now else {}
            frames = [got[k] if s is None or k in got else Deferred(s, partial(_first, fetch, k))
                      for k, s in zip(keys, sketches, strict=True)]
        self._sketches[index] = sketches
        if len(self._sketches) > MAX_SKETCHED:
            self._sketches.popitem(last=False)
        return frames

    def _disk_base(self, assignment: Assignment, scene: SceneSpec, variant: Variant, mistake: Mistake | None) -> str:
        """What a reference render's frames depend on, for the disk cache's key: the program's
        sources by their digest, worked out once a program (a failing case asks for some forty
        renders of each of a scene's mistakes' programs, the same programs on every scene)."""
        program = RefKey.of(assignment, variant, mistake)
        sources = self._source_keys.get(program)
        if sources is None:
            vs, fs = _sources(assignment, variant, mistake)
            sources = self._source_keys[program] = refcache.key("sources", vs.text, fs.text)
        mesh_file = ""
        if scene.mesh.file:
            p = (scene.base_dir / scene.mesh.file).resolve()
            st = p.stat() if p.exists() else None
            mesh_file = f"{p}:{st.st_size}:{st.st_mtime_ns}" if st else str(p)
        env = self.gl.environment()
        return refcache.key(sources, scene.render_key, mesh_file, env["renderer"], env["gl_version"])


@dataclass(frozen=True)
class _SceneReferences:
    """judge.References for one scene: each frame from the session's store, rendered on first ask."""

    session: Session
    assignment: Assignment
    scene: SceneSpec
    default: Variant
    term_names: tuple[str, ...]

    def full(self, variant: Variant) -> Frame:
        # the default's term renders are asked for with it: one request, most cases need them
        terms = (None, *self.term_names) if variant == self.default else (None,)
        return self.session.reference_frames(self.assignment, self.scene, variant, terms)[0]

    def terms(self, variant: Variant) -> list[Frame]:
        return self.session.reference_frames(self.assignment, self.scene, variant, self.term_names)

    def mistakes(self, variant: Variant, mistakes: Sequence[Mistake]) -> list[Frame | Deferred]:
        r, a, scene = self.session, self.assignment, self.scene
        keys = [RefKey.of(a, variant, m, scene) for m in mistakes]
        by_key = dict(zip(keys, mistakes, strict=True))

        def fetch(some: list[RefKey]) -> list[Frame]:
            # all asked for first: a render server draws them one after the other
            asked = [r.prefetch(a, scene, variant, (None,), by_key[k])[0] for k in some]
            return [r.stored(k, a, scene, variant, by_key[k]) for k in asked]

        return r.sketched(keys, lambda k: partial(r._disk_base, a, scene, variant, by_key[k]), fetch)


def _first(fetch: Callable[[list[RefKey]], list[Frame]], key: RefKey) -> Frame:
    return fetch([key])[0]


def _overridden_keys(assignment: Assignment, scene: SceneSpec, variant: Variant,
                     candidates: list[fitting.Candidate]) -> tuple[Mistake, list[RefKey]]:
    """The mistake that renders the light as a direction, and the keys of the candidates' renders."""
    direction = next(m for m in catalogue() if m.id == "light-position-as-direction")
    return direction, [replace(RefKey.of(assignment, variant, direction if c.as_direction else None, scene),
                               overrides=c.digest) for c in candidates]


def _sources(assignment: Assignment, variant: Variant,
             mistake: Mistake | None) -> tuple[ShaderSource, ShaderSource]:
    spec = assignment.spec
    if mistake is None:
        return reference.reference_sources(reference.Model.of(spec), variant)
    return mistake.sources(reference.Model.of(spec), variant)


def bind(gl: GLBackend, vs: ShaderSource, fs: ShaderSource, assignment: Assignment | None = None
         ) -> Bound | list[SourceProblem]:
    """Compile and link, then bind by role what the assignment's scenes provide (all of it for
    the reference, which declares only roles)."""
    program = gl.compile(vs, fs, whose="student" if assignment is not None else "reference")
    if isinstance(program, list):
        return program
    return Bound(program, plan_for(program, vs, fs, assignment))


def plan_for(program: Program, vs: ShaderSource, fs: ShaderSource, assignment: Assignment | None) -> BindingPlan:
    """How a linked program's names bind on an assignment (init asks for one program on each
    shipped set-up)."""
    declared = {n: (t, vs.file, line) for n, (t, line) in declared_uniforms(vs.text).items()}
    declared.update({n: (t, fs.file, line) for n, (t, line) in declared_uniforms(fs.text).items()
                     if n not in declared})
    attributes = {n: (t, vs.file, line) for n, (q, t, line) in declared_io(vs.text).items() if q in ("attribute", "in")}
    plan = plan_bindings(program.active, declared, attributes=attributes, vertex_file=vs.file,
                         read=Reads((vs.text, fs.text)) if assignment is not None else None,
                         extra_aliases=assignment.spec.aliases if assignment else None,
                         constants=assignment.constants if assignment else None,
                         textures=assignment.textured if assignment else frozenset(),
                         maps=assignment.spec.map_roles if assignment else None)
    if assignment is not None:  # what the linker lets through in GLSL 1.30+, told in both files
        plan = replace(plan, warnings=(*plan.warnings, *unwritten_varyings(vs, fs)))
    return plan


def _variants_for(assignment: Assignment, scene: SceneSpec) -> list[Variant]:
    """Accepted variants, without those that cannot differ on this scene."""
    out = []
    rigid = scene.normal_matrix_is_rigid()
    per_vertex = assignment.spec.model == "gouraud"
    for v in reference.variants(assignment.spec):
        if rigid:  # model-view and inverse-transpose normals agree after normalising
            v = replace(v, normal_matrix="inverse_transpose")
        if rigid or per_vertex or v.stage == "gouraud":  # normals of one length, or lit per vertex: no difference
            v = replace(v, normalize_vertex=False)
        if assignment.spec.diffuse_only:
            v = replace(v, gate_specular=False)
        if v not in out:
            out.append(v)
    return out


def _term_checks(assignment: Assignment, scene: SceneSpec) -> tuple[str, ...]:
    spec = assignment.spec
    return spec.terms if assignment.term_checks(scene) and len(spec.terms) > 1 else ()


def submit_student(r: Session, assignment: Assignment, scene: SceneSpec, student: Bound) -> Rendered:
    """Queue the student's full render and its term renders for one scene (one request)."""
    sp = r.scene_plan(assignment, scene)
    return r.gl.submit_passes(student.program, student.plan, r.mesh(scene), list(sp.passes), scene.size,
                              scene.background, sp.state)
