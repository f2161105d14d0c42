"""The raster limit of a batch: the same passes a batch draws for a class, in a tight moderngl loop.

For every student whose shaders link, a batch draws each scene of the assignment once with the
full uniforms and once per term check, side by side in one framebuffer, and reads the colour and
depth back (render.GLContext.render_passes). This draws exactly those passes with the reference
shader on the same meshes at the same sizes, with nothing around them: no binding, no
comparing, no queueing. benchmarks/batch.py divides a batch's CPU per student by it.

    .venv/bin/python benchmarks/raster_limit.py ASSIGNMENT STUDENTS_THAT_LINK [REPEAT]
    .venv/bin/python benchmarks/raster_limit.py ASSIGNMENT --own SUBMISSION...

prints the CPU milliseconds for that many students (the mean of REPEAT runs); then, on its last
line, what compiling that many distinct programs costs on top (the reference's sources with a
comment of each student's, compiled, linked and drawn once: llvmpipe compiles a program's code
at its first draw), since every student's program is a new one to the driver.

With --own, it prints for each submission the CPU milliseconds of its own program drawing
those passes (- where it does not bind), the raster limit of a class of such programs.
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

import numpy as np

# a scene as plain data: its vertex buffers (each attribute's bytes and format, by name), every
# pass's uniform bytes by name, its size, background, culling and winding
STRIDE = {"4f": 16, "3f 4x": 16, "3f": 12}  # bytes a vertex, by buffer format
Scene = tuple[list[tuple[str, bytes, str]], list[list[tuple[str, bytes]]], tuple[int, int],
              tuple[float, float, float], tuple[str, str]]


def passes(assignment_name: str, submission: Path | None = None) -> tuple[str, str, list[Scene]] | None:
    """The reference's driver sources (or a submission's: None when it does not bind) and, per
    scene, what a grade draws as plain data (`scene_data`), the program bound as a grade binds it
    (session.bind: the framework's arrays of lights with their lengths, a submission's constants)."""
    from shadergrade.assignment import load_assignment
    from shadergrade.gl.context import GLContext
    from shadergrade.glsl import driver_text, implied_es100
    from shadergrade.grading.session import Session, bind
    from shadergrade.reference import Model, reference_sources, variants
    from shadergrade.submission import load_submission

    a = load_assignment(assignment_name)
    gl = GLContext.get()  # the product's context, with its driver settings
    if submission is None:
        sources = reference_sources(Model.of(a.spec), variants(a.spec)[0])
        bound = bind(gl, *sources)
        assert not isinstance(bound, list) and bound.plan.ok, bound
    else:
        sub = load_submission(submission, a.spec.files)
        sources = (sub.vertex, sub.fragment)
        bound = bind(gl, *sources, a)
        if isinstance(bound, list) or not bound.plan.ok:
            return None
    plan = bound.plan
    plan_source = Session(gl)  # for its scene plans
    scenes: list[Scene] = []
    for scene in a.scenes:
        sp = plan_source.scene_plan(a, scene)
        scenes.append(scene_data(plan, plan_source.mesh(scene), list(sp.passes), scene.size, scene.background,
                                 sp.state))
    gl.release(bound.program)
    vs, fs, _ = implied_es100(*sources)  # the text the driver is given, as GLContext.compile gives it
    return driver_text(vs), driver_text(fs), scenes


def recorded(assignment_name: str, submission: Path) -> list[tuple[str, str, list[Scene]]]:
    """What one grade of `submission` compiles and draws, as plain data: each program the grade
    links (the driver's sources), with every request it draws (`scene_data`), in the order they
    were first linked. Run with an empty cache (SHADERGRADE_CACHE), it is what a cold grade
    draws: the reference's variants, the probes of an inference, the student's passes."""
    from shadergrade.assignment import load_assignment
    from shadergrade.gl.context import NO_STATE, GLContext
    from shadergrade.grading.worker import grade_inline
    from shadergrade.submission import load_submission

    # by the id of the driver's program, which each entry holds, so that no id is used again
    programs: dict[int, tuple[object, str, str, list[Scene]]] = {}
    link, render = GLContext._link, GLContext.render_passes

    def linked(self, vs, fs):  # type: ignore[no-untyped-def]
        prog = link(self, vs, fs)
        programs[id(prog)] = (prog, vs, fs, [])
        return prog

    def drawn(self, program, plan, mesh, values, size, background, state=NO_STATE):  # type: ignore[no-untyped-def]
        programs[id(program.gl)][3].append(scene_data(plan, mesh, list(values), size, background, state))
        return render(self, program, plan, mesh, values, size, background, state)

    GLContext._link, GLContext.render_passes = linked, drawn  # type: ignore[method-assign]
    try:
        a = load_assignment(assignment_name)
        grade_inline(a, load_submission(submission, a.spec.files))
    finally:
        GLContext._link, GLContext.render_passes = link, render  # type: ignore[method-assign]
    return [(vs, fs, requests) for _, vs, fs, requests in programs.values()]


def scene_data(plan, mesh, values: list, size: tuple[int, int], background: tuple[float, float, float],  # type: ignore[no-untyped-def]
               state) -> Scene:
    """One request of a grade (GLContext.render_passes' arguments) as plain data: the mesh's
    buffers as the render server fills them (a vec4 normal with the framework's w), every
    pass's uniform bytes, the size, background and culling."""
    from shadergrade.contract import adapt, constant_of

    normals = mesh.normals.astype("f4")
    buffers = []
    for b in plan.attributes:
        if b.role == "vPosition":
            buffers.append((b.name, mesh.positions.astype("f4").tobytes(), "4f" if b.glsl_type == "vec4" else "3f 4x"))
        elif b.glsl_type == "vec4" and state.normal_w != 1.0:
            w = np.full((len(normals), 1), state.normal_w, "f4")
            buffers.append((b.name, np.hstack([normals, w]).tobytes(), "4f"))
        else:
            buffers.append((b.name, normals.tobytes(), "3f"))
    uniforms = [[(b.name, adapt(b, v).tobytes()) for b in plan.uniforms]
                + [(b.name, constant_of(b, v).tobytes()) for b in plan.constants] for v in values]
    return buffers, uniforms, size, background, (state.cull, state.front_face)


def draw_all(ctx, vs: str, fs: str, scenes: list[Scene], fbos: dict | None = None):  # type: ignore[no-untyped-def]
    """Compile the program and set up each scene's buffers; the returned function draws every
    scene's passes side by side in one framebuffer and reads the colour and depth back. `fbos`
    (by size) lets several programs share their framebuffers, as a grade's do."""
    import moderngl

    prog = ctx.program(vertex_shader=vs, fragment_shader=fs)
    fbos = {} if fbos is None else fbos
    draws = []
    for buffers, uniforms, (w, h), bg, faces in scenes:
        vao = ctx.vertex_array(prog, [(ctx.buffer(data), fmt, name) for name, data, fmt in buffers])
        size = (w * len(uniforms), h)
        if size not in fbos:
            fbos[size] = ctx.framebuffer([ctx.renderbuffer(size, 4, dtype="f4")], ctx.depth_renderbuffer(size))
        draws.append((vao, fbos[size], uniforms, (w, h), bg, faces))

    def one_student() -> None:
        for vao, fbo, uniforms, (w, h), bg, (cull, front_face) in draws:
            fbo.use()
            fbo.clear(*bg, 1.0, depth=1.0)
            ctx.enable(moderngl.DEPTH_TEST)
            ctx.front_face = front_face
            if cull == "none":
                ctx.disable(moderngl.CULL_FACE)
            else:
                ctx.cull_face = cull
                ctx.enable(moderngl.CULL_FACE)
            for i, values in enumerate(uniforms):
                for name, data in values:
                    prog[name].write(data)
                ctx.viewport = (i * w, 0, w, h)
                vao.render(moderngl.TRIANGLES)
            ctx.viewport = (0, 0, w * len(uniforms), h)
            np.frombuffer(fbo.read(components=3, dtype="f4"), dtype="f4")
            np.frombuffer(fbo.read(attachment=-1, components=1, dtype="f4"), dtype="f4")

    return one_student


def main(assignment_name: str, students: int, repeat: int = 3) -> tuple[float, float]:
    import moderngl

    from shadergrade.gl.context import GLContext

    made = passes(assignment_name)
    assert made is not None
    vs, fs, scenes = made
    ctx = GLContext.get().ctx
    one_student = draw_all(ctx, vs, fs, scenes)
    one_student()  # compile and upload outside the clock
    t0 = time.process_time()
    for _ in range(repeat * students):
        one_student()
    draws_ms = 1000 * (time.process_time() - t0) / repeat

    buffers, _, (w, h), _, _ = scenes[0]
    fbo = ctx.simple_framebuffer((w, h))
    t0 = time.process_time()
    for i in range(students):
        own = f"\n// student {i} of {time.time_ns()}\n"  # a program the driver's cache has never seen
        p = ctx.program(vertex_shader=vs + own, fragment_shader=fs + own)
        v = ctx.vertex_array(p, [(ctx.buffer(data[:3 * STRIDE[fmt]]), fmt, name)  # one triangle
                                 for name, data, fmt in buffers])
        fbo.use()
        v.render(moderngl.TRIANGLES)
        fbo.read(components=3, dtype="f4")
        v.release()
        p.release()
    compile_ms = 1000 * (time.process_time() - t0)
    return draws_ms, compile_ms


def own(assignment_name: str, folders: list[Path], repeat: int = 3) -> list[float | None]:
    """The CPU milliseconds of each submission's own program drawing every pass of a grade (the
    mean of `repeat`), None for one that does not bind: a class's raster limit is its students'
    programs', which cost more or less than the reference's (a framework's specialised
    functions against the reference's general loop over lights)."""
    from shadergrade.gl.context import GLContext

    ctx = GLContext.get().ctx
    out: list[float | None] = []
    fbos: dict = {}  # type: ignore[type-arg]
    for folder in folders:
        made = passes(assignment_name, folder)
        if made is None:
            out.append(None)
            continue
        one_student = draw_all(ctx, *made, fbos)
        one_student()  # compile and upload outside the clock
        t0 = time.process_time()
        for _ in range(repeat):
            one_student()
        out.append(1000 * (time.process_time() - t0) / repeat)
    return out


if __name__ == "__main__":
    if len(sys.argv) > 2 and sys.argv[2] == "--own":
        for folder, ms in zip(sys.argv[3:], own(sys.argv[1], [Path(x) for x in sys.argv[3:]]), strict=True):
            print(f"{'-' if ms is None else f'{ms:.1f}'} {folder}")
        sys.exit()
    draws_ms, compile_ms = main(sys.argv[1], int(sys.argv[2]), int(sys.argv[3]) if len(sys.argv) > 3 else 3)
    print(f"{draws_ms:.1f}")
    print(f"{compile_ms:.1f}")
