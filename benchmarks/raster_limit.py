"""The raster limit of a batch: the same passes a batch draws for a class, in a tight moderngl loop.

For every student whose shaders link, a batch draws each scene of the assignment once with the
full uniforms and once per term check, side by side in one framebuffer, and reads the colour and
depth back (render.GLContext.render_passes). This draws exactly those passes with the reference
shader on the same meshes at the same sizes, with nothing around them: no binding, no
comparing, no queueing. benchmarks/batch.py divides a batch's CPU per student by it.

    .venv/bin/python benchmarks/raster_limit.py ASSIGNMENT STUDENTS_THAT_LINK [REPEAT]

prints the CPU milliseconds for that many students (the mean of REPEAT runs); then, on its last
line, what compiling that many distinct programs costs on top (the reference's sources with a
comment of each student's, compiled, linked and drawn once: llvmpipe compiles a program's code
at its first draw), since every student's program is a new one to the driver.
"""

from __future__ import annotations

import sys
import time

import numpy as np

Scene = tuple[bytes, bytes, list[list[tuple[str, bytes]]], tuple[int, int], tuple[float, float, float]]


def passes(assignment_name: str) -> tuple[str, str, list[Scene]]:
    """The reference's driver sources and, per scene, its mesh (positions, normals) and every
    pass's uniform bytes, size and background: what a grade draws, as plain data."""
    import moderngl

    from shadergrade.assignment import load_assignment
    from shadergrade.contract import ActiveVar, adapt, plan_bindings
    from shadergrade.gl.context import _GL_TYPES, GLContext
    from shadergrade.glsl import driver_text
    from shadergrade.grading.session import Session
    from shadergrade.mesh import build_mesh
    from shadergrade.reference import Model, reference_sources, variants

    a = load_assignment(assignment_name)
    ctx = GLContext.get().ctx  # the product's context, with its driver settings
    vs, fs = (driver_text(x) for x in reference_sources(Model.of(a.spec), variants(a.spec)[0]))
    prog = ctx.program(vertex_shader=vs, fragment_shader=fs)
    plan_source = Session(GLContext.get())  # for its scene plans
    active = [n for n in prog if isinstance(prog[n], moderngl.Uniform)]
    plan = plan_bindings([ActiveVar(n, _GL_TYPES[prog[n].gl_type], False) for n in active]
                         + [ActiveVar("vPosition", "vec4", True), ActiveVar("vNormal", "vec3", True)], {})
    scenes: list[Scene] = []
    for scene in a.scenes:
        mesh = build_mesh(scene.mesh, scene.base_dir)
        sp = plan_source.scene_plan(a, scene)
        scenes.append((mesh.positions.tobytes(), mesh.normals.tobytes(),
                       [[(b.name, adapt(b, values).tobytes()) for b in plan.uniforms] for values in sp.passes],
                       scene.size, scene.background))
    prog.release()
    return vs, fs, scenes


def draw_all(ctx, vs: str, fs: str, scenes: list[Scene]):  # type: ignore[no-untyped-def]
    """Compile the program and set up each scene's buffers; the returned function draws every
    scene's passes side by side in one framebuffer and reads the colour and depth back."""
    import moderngl

    prog = ctx.program(vertex_shader=vs, fragment_shader=fs)
    draws = []
    for positions, normals, uniforms, (w, h), bg in scenes:
        vao = ctx.vertex_array(prog, [(ctx.buffer(positions), "4f", "vPosition"),
                                      (ctx.buffer(normals), "3f", "vNormal")])
        fbo = ctx.framebuffer([ctx.renderbuffer((w * len(uniforms), h), 4, dtype="f4")],
                              ctx.depth_renderbuffer((w * len(uniforms), h)))
        draws.append((vao, fbo, uniforms, (w, h), bg))

    def one_student() -> None:
        for vao, fbo, uniforms, (w, h), bg in draws:
            fbo.use()
            fbo.clear(*bg, 1.0, depth=1.0)
            ctx.enable(moderngl.DEPTH_TEST)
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

    vs, fs, scenes = passes(assignment_name)
    ctx = GLContext.get().ctx
    one_student = draw_all(ctx, vs, fs, scenes)
    one_student()  # compile and upload outside the clock
    t0 = time.process_time()
    for _ in range(repeat * students):
        one_student()
    draws_ms = 1000 * (time.process_time() - t0) / repeat

    positions, normals, _, (w, h), _ = scenes[0]
    fbo = ctx.simple_framebuffer((w, h))
    t0 = time.process_time()
    for i in range(students):
        own = f"\n// student {i} of {time.time_ns()}\n"  # a program the driver's cache has never seen
        p = ctx.program(vertex_shader=vs + own, fragment_shader=fs + own)
        v = ctx.vertex_array(p, [(ctx.buffer(positions[:48]), "4f", "vPosition"),  # one triangle
                                 (ctx.buffer(normals[:36]), "3f", "vNormal")])
        fbo.use()
        v.render(moderngl.TRIANGLES)
        fbo.read(components=3, dtype="f4")
        v.release()
        p.release()
    compile_ms = 1000 * (time.process_time() - t0)
    return draws_ms, compile_ms


if __name__ == "__main__":
    draws_ms, compile_ms = main(sys.argv[1], int(sys.argv[2]), int(sys.argv[3]) if len(sys.argv) > 3 else 3)
    print(f"{draws_ms:.1f}")
    print(f"{compile_ms:.1f}")
