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


def main(assignment_name: str, students: int, repeat: int = 3) -> tuple[float, float]:
    import moderngl

    from shadergrade.assignment import load_assignment
    from shadergrade.contract import ActiveVar, adapt, plan_bindings
    from shadergrade.glsl import driver_text
    from shadergrade.mesh import build_mesh
    from shadergrade.reference import Model, reference_sources, variants
    from shadergrade.render import _GL_TYPES, GLContext
    from shadergrade.renderer import Renderer

    a = load_assignment(assignment_name)
    ctx = GLContext.get().ctx  # the product's context, with its driver settings
    vs, fs = reference_sources(Model.of(a.spec), variants(a.spec)[0])
    prog = ctx.program(vertex_shader=driver_text(vs), fragment_shader=driver_text(fs))
    plan_source = Renderer(GLContext.get())  # for its scene plans
    active = [n for n in prog if isinstance(prog[n], moderngl.Uniform)]
    plan = plan_bindings([ActiveVar(n, _GL_TYPES[prog[n].gl_type], False) for n in active]
                         + [ActiveVar("vPosition", "vec4", True), ActiveVar("vNormal", "vec3", True)], {})
    draws = []
    for scene in a.scenes:
        mesh = build_mesh(scene.mesh, scene.base_dir)
        sp = plan_source.scene_plan(a, scene)
        passes = [[(b.name, adapt(b, values).tobytes()) for b in plan.uniforms] for values in sp.passes]
        vao = ctx.vertex_array(prog, [(ctx.buffer(mesh.positions.tobytes()), "4f", "vPosition"),
                                      (ctx.buffer(mesh.normals.tobytes()), "3f", "vNormal")])
        w, h = scene.size
        fbo = ctx.framebuffer([ctx.renderbuffer((w * len(passes), h), 4, dtype="f4")],
                              ctx.depth_renderbuffer((w * len(passes), h)))
        draws.append((vao, fbo, passes, (w, h), scene.background))

    def one_student() -> None:
        for vao, fbo, passes, (w, h), bg in draws:
            fbo.use()
            fbo.clear(*bg, 1.0, depth=1.0)
            ctx.enable(moderngl.DEPTH_TEST)
            for i, uniforms in enumerate(passes):
                for name, data in uniforms:
                    prog[name].write(data)
                ctx.viewport = (i * w, 0, w, h)
                vao.render(moderngl.TRIANGLES)
            ctx.viewport = (0, 0, w * len(passes), h)
            np.frombuffer(fbo.read(components=3, dtype="f4"), dtype="f4")
            np.frombuffer(fbo.read(attachment=-1, components=1, dtype="f4"), dtype="f4")

    one_student()  # compile and upload outside the clock
    t0 = time.process_time()
    for _ in range(repeat * students):
        one_student()
    draws_ms = 1000 * (time.process_time() - t0) / repeat

    fbo0 = draws[0][1]
    mesh = build_mesh(a.scenes[0].mesh, a.scenes[0].base_dir)
    t0 = time.process_time()
    for i in range(students):
        own = f"\n// student {i} of {time.time_ns()}\n"  # a program the driver's cache has never seen
        p = ctx.program(vertex_shader=driver_text(vs) + own, fragment_shader=driver_text(fs) + own)
        v = ctx.vertex_array(p, [(ctx.buffer(mesh.positions[:3].tobytes()), "4f", "vPosition"),
                                 (ctx.buffer(mesh.normals[:3].tobytes()), "3f", "vNormal")])
        fbo0.use()
        v.render(moderngl.TRIANGLES)
        fbo0.read(components=3, dtype="f4")
        v.release()
        p.release()
    compile_ms = 1000 * (time.process_time() - t0)
    return draws_ms, compile_ms


if __name__ == "__main__":
    draws_ms, compile_ms = main(sys.argv[1], int(sys.argv[2]), int(sys.argv[3]) if len(sys.argv) > 3 else 3)
    print(f"{draws_ms:.1f}")
    print(f"{compile_ms:.1f}")
