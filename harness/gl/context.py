"""All OpenGL lives here: one headless EGL context per process, programs, offscreen draws.

Everything outside this module sees plain data: `ActiveVar`s, `SourceProblem`s and `Frame`s.
moderngl's quirks are wrapped once: it strips leading whitespace (line numbers shift, see
glsl.leading_lines_stripped), reports compile errors as one formatted string, and raises
KeyError for a uniform the linker dropped.
"""

from __future__ import annotations

import os
import platform
import re
from typing import Any

import numpy as np

from ..contract import ActiveVar, BindingPlan, adapt, constant_of, map_colour
from ..errors import GLEnvironmentError
from ..frame import WHITE, DrawState, Frame, Mesh, Texture
from ..glsl import (
    ShaderSource,
    SourceProblem,
    driver_text,
    glsl_version,
    implied_es100,
    link_problems,
    parse_compile_log,
)
from .seam import Done, Program

_GL_TYPES = {
    5126: "float", 35664: "vec2", 35665: "vec3", 35666: "vec4", 5124: "int", 35667: "ivec2", 35668: "ivec3",
    35669: "ivec4", 5125: "uint", 36294: "uvec2", 36295: "uvec3", 36296: "uvec4", 35670: "bool", 35671: "bvec2",
    35672: "bvec3", 35673: "bvec4", 35674: "mat2", 35675: "mat3", 35676: "mat4", 35677: "sampler1D",
    35678: "sampler2D", 35679: "sampler3D", 35680: "samplerCube", 35682: "sampler2DShadow",
    36289: "sampler2DArray", 36298: "isampler2D", 36306: "usampler2D",
}


NO_STATE = DrawState()  # no culling, counter-clockwise front faces, no textures


def _glsl_of(gl_version: int) -> str:
    """The highest desktop GLSL a GL version compiles (GL 3.3 on: the same number)."""
    glsl = {200: 110, 210: 120, 300: 130, 310: 140, 320: 150}.get(gl_version, gl_version)
    return f"{glsl // 100}.{glsl % 100:02d}" if glsl else ""


class GLContext:
    """The process's only GL context. Create it once with `GLContext.get()` and reuse it."""

    _instance: GLContext | None = None

    def __init__(self, *, software: bool = False) -> None:
        if software:
            os.environ["LIBGL_ALWAYS_SOFTWARE"] = "1"
            os.environ["GALLIUM_DRIVER"] = "llvmpipe"
        # llvmpipe's LLVM optimisation passes are half of compiling a shader and win a few per cent
        # drawing it: every student's program is compiled once and drawn for a few dozen passes. The
        # frames are the same bit for bit (benchmarks/frames_identical.py GALLIVM_PERF=nopt: all
        # 44,531 that grading the shipped assignments and fixtures renders). A GPU driver ignores it.
        os.environ.setdefault("GALLIVM_PERF", "nopt")
        try:
            import moderngl
        except ImportError as exc:
            raise GLEnvironmentError(f"moderngl cannot be imported: {exc}",
                                     hint="reinstall shadergrade; then run `shadergrade doctor`") from None
        self._mgl = moderngl
        try:
            self.ctx = moderngl.create_standalone_context(backend="egl")  # type: ignore[arg-type]  # stubs say dict
        except Exception as exc:  # glcontext raises bare Exceptions with the EGL reason
            from ..resources import mesa_packages

            raise GLEnvironmentError(
                f"cannot create a headless OpenGL context through EGL: {exc}",
                hint=f"install Mesa's EGL and llvmpipe (Debian/Ubuntu: apt-get install {mesa_packages()}), then run "
                     "`shadergrade doctor`") from None
        self.software = software
        self._environment: dict[str, str] | None = None
        self._buffers: dict[str, tuple[Any, Any, Any]] = {}
        self._normals4: dict[tuple[str, float], Any] = {}
        self._textures: dict[tuple[str, bool], Any] = {}  # (key, cube) -> GL texture
        self._pending_textures: dict[str, Texture] = {}
        self._colours: dict[bytes, Any] = {}  # RGBA float32 bytes -> a 1x1 texture of that colour
        self.generation = 0
        self._fbos: dict[tuple[int, int], Any] = {}
        self._zeros = self.ctx.buffer(bytes(3 * 16))  # three vertices of zeros: the warm-up draw's

    @classmethod
    def get(cls, *, software: bool = False) -> GLContext:
        if cls._instance is None:
            cls._instance = cls(software=software)
        return cls._instance

    def environment(self) -> dict[str, str]:
        if self._environment is None:
            self._environment = self._read_environment()
        return dict(self._environment)

    def _read_environment(self) -> dict[str, str]:
        info = self.ctx.info
        version = str(info.get("GL_VERSION", ""))
        mesa = re.search(r"Mesa (\S+)", version)
        return {
            "renderer": str(info.get("GL_RENDERER", "")),
            "vendor": str(info.get("GL_VENDOR", "")),
            "gl_version": version,
            "glsl_version": _glsl_of(int(getattr(self.ctx, "version_code", 0))),
            "mesa_version": mesa.group(1) if mesa else "",
            "moderngl_version": str(getattr(self._mgl, "__version__", "")),
            "numpy_version": np.__version__,
            "python_version": platform.python_version(),
            "software": str(self.software).lower(),
        }

    # -- programs ----------------------------------------------------------------------------------

    def _link(self, vs: str, fs: str) -> Any:
        return self.ctx.program(vertex_shader=vs, fragment_shader=fs)

    def compile(self, vertex: ShaderSource, fragment: ShaderSource,
                whose: str = "student") -> Program | list[SourceProblem]:
        """Link a program, or return every problem located in the student's files (`whose`: as
        in submit_passes)."""
        vertex, fragment, _ = implied_es100(vertex, fragment)
        try:
            prog = self._link(driver_text(vertex), driver_text(fragment))
        except self._mgl.Error as exc:
            return self._problems(str(exc), vertex, fragment)
        active = []
        for name in prog:
            member = prog[name]
            gl_type = getattr(member, "gl_type", 0)  # moderngl's stubs do not declare it
            if isinstance(member, self._mgl.Attribute):
                active.append(ActiveVar(name, _GL_TYPES.get(gl_type, f"type{gl_type}"), True))
            elif isinstance(member, self._mgl.Uniform) and ("[" not in name or "]." in name):  # lights[0].colour
                active.append(ActiveVar(name, _GL_TYPES.get(gl_type, f"type{gl_type}"), False,
                                        max(1, int(getattr(member, "array_length", 1)))))
        self._warm_up(prog, active)
        return Program(prog, active)

    def _warm_up(self, prog: Any, active: list[ActiveVar]) -> None:
        """Draw once where no fragment can land (three equal vertices), so that llvmpipe compiles
        the program's machine code now, as part of the compile, not in the first render: that
        costs up to a second for a long shader when Mesa's shader cache is cold, nothing when it
        is warm, and a render's time limit must not depend on which (limits.COMPILE_CPU_S). The
        state the compiled code depends on is the renders': the float target, depth test, the
        attributes' formats, a texture of the same format on each sampler."""
        formats = {"vec4": "4f", "vec3": "3f", "vec2": "2f", "float": "f"}
        content = [(self._zeros, formats[v.glsl_type], v.name) for v in active
                   if v.is_attribute and v.glsl_type in formats]
        try:
            for unit, v in enumerate(v for v in active if v.glsl_type in ("sampler2D", "samplerCube")):
                self._gl_texture(WHITE, v.glsl_type == "samplerCube").use(location=unit)
                prog[v.name].value = unit
            self._fbo((1, 1)).use()
            self.ctx.enable(self._mgl.DEPTH_TEST)
            self.ctx.disable(self._mgl.BLEND)
            vao = self.ctx.vertex_array(prog, content) if content else self.ctx.vertex_array(prog, [])
            vao.render(self._mgl.TRIANGLES, vertices=3)
            self.ctx.finish()
            vao.release()
        except (self._mgl.Error, KeyError, TypeError):  # an unusual program: its first render compiles it
            pass

    def _problems(self, message: str, vertex: ShaderSource, fragment: ShaderSource) -> list[SourceProblem]:
        if message.startswith("GLSL Linker failed"):
            body = message.split("\n", 1)[1] if "\n" in message else message
            return link_problems(body, vertex, fragment)
        parts = re.split(r"^(vertex_shader|fragment_shader)\n=+\n", message, flags=re.M)
        problems: list[SourceProblem] = []
        for stage, log in zip(parts[1::2], parts[2::2], strict=False):
            problems += parse_compile_log(log, vertex if stage == "vertex_shader" else fragment)
        if not problems:
            problems = parse_compile_log(message, vertex)
        if all(p.file == vertex.file for p in problems):
            # The driver stops at the first failing stage; compile the fragment shader against a
            # trivial vertex shader so the student sees all their errors at once.
            problems += [p for p in self._fragment_only_problems(fragment) if p.kind == "compile"]
        return problems

    def _fragment_only_problems(self, fragment: ShaderSource) -> list[SourceProblem]:
        version = glsl_version(fragment.text, fragment.header)
        header = f"#version {version}\n" if version != "110" else ""
        modern = version not in ("110", "120")
        vs = header + ("in vec4 p; void main() { gl_Position = p; }" if modern
                       else "attribute vec4 p; void main() { gl_Position = p; }")
        try:
            self._link(vs, driver_text(fragment))
        except self._mgl.Error as exc:
            msg = str(exc)
            if "fragment_shader\n" in msg and msg.startswith("GLSL Compiler failed"):
                log = msg.split("fragment_shader\n", 1)[1].split("\n", 1)[1]
                return parse_compile_log(log, fragment)
        return []

    # -- drawing -----------------------------------------------------------------------------------

    def _mesh_buffers(self, mesh: Mesh) -> tuple[Any, Any, Any]:
        if mesh.key not in self._buffers:
            uvs = mesh.uvs if mesh.uvs is not None else np.zeros((len(mesh.positions), 2), "f4")
            self._buffers[mesh.key] = (self.ctx.buffer(mesh.positions.tobytes()),
                                       self.ctx.buffer(mesh.normals.tobytes()), self.ctx.buffer(uvs.tobytes()))
        return self._buffers[mesh.key]

    def _normals_w(self, mesh: Mesh, w: float) -> Any:
        """The normals as four numbers with the framework's w (Angel's WebGL code sends (n, 0))."""
        key = (mesh.key, w)
        if key not in self._normals4:
            n = mesh.normals.astype("f4")
            self._normals4[key] = self.ctx.buffer(np.hstack([n, np.full((len(n), 1), w, "f4")]).tobytes())
        return self._normals4[key]

    def _vao(self, program: Program, plan: BindingPlan, mesh: Mesh, normal_w: float = 1.0) -> Any:
        key = (mesh.key, normal_w)
        if key not in program.vaos:
            pos, nrm, uv = self._mesh_buffers(mesh)
            content = []
            for b in plan.attributes:
                if b.role == "vPosition":
                    content.append((pos, "4f" if b.glsl_type == "vec4" else "3f 4x", b.name))
                elif b.role == "vTexCoord":
                    content.append((uv, "2f", b.name))  # GL fills a vec3/vec4's z with 0 and w with 1
                elif b.glsl_type == "vec4" and normal_w != 1.0:
                    content.append((self._normals_w(mesh, normal_w), "4f", b.name))
                else:
                    content.append((nrm, "3f", b.name))
            program.vaos[key] = self.ctx.vertex_array(program.gl, content)
        return program.vaos[key]

    def add_texture(self, texture: Texture) -> None:
        """Keep a texture's pixels by its key (the render server receives them before the draws)."""
        self._pending_textures[texture.key] = texture

    def _gl_texture(self, texture: Texture, cube: bool) -> Any:
        slot = (texture.key, cube)
        if slot not in self._textures:
            pixels = texture.pixels if texture.pixels is not None else self._pending_textures[texture.key].pixels
            assert pixels is not None
            h, w = pixels.shape[:2]
            if cube:  # every face the texture (its centre square)
                side = min(h, w)
                face = np.ascontiguousarray(pixels[(h - side) // 2:(h + side) // 2, (w - side) // 2:(w + side) // 2])
                self._textures[slot] = self.ctx.texture_cube((side, side), 4, face.tobytes() * 6)
            else:
                self._textures[slot] = self.ctx.texture((w, h), 4, np.ascontiguousarray(pixels).tobytes())
        return self._textures[slot]

    def _colour_texture(self, colour: np.ndarray) -> Any:
        """A 1x1 float texture of one colour (exact: a lighting map stands for the material's colour)."""
        rgba = np.ones(4, dtype="f4")
        rgba[:3] = np.asarray(colour, dtype="f4").reshape(-1)[:3]
        key = rgba.tobytes()
        if key not in self._colours:
            self._colours[key] = self.ctx.texture((1, 1), 4, key, dtype="f4")
        return self._colours[key]

    def _apply(self, program: Program, plan: BindingPlan, state: DrawState) -> None:
        """The framework's GL state for this draw: culling, winding, textures on their units."""
        mgl = self._mgl
        self.ctx.front_face = state.front_face
        if state.cull == "none":
            self.ctx.disable(mgl.CULL_FACE)
        else:
            self.ctx.cull_face = state.cull
            self.ctx.enable(mgl.CULL_FACE)
        bound = dict(state.textures)
        for s in plan.samplers:
            if s.glsl_type in ("sampler2D", "samplerCube"):
                self._gl_texture(bound.get(s.name, WHITE), s.glsl_type == "samplerCube").use(location=s.unit)
            program.gl[s.name].value = s.unit

    def _fbo(self, size: tuple[int, int]) -> Any:
        if size not in self._fbos:
            color = self.ctx.renderbuffer(size, 4, dtype="f4")
            depth = self.ctx.depth_renderbuffer(size)
            self._fbos[size] = self.ctx.framebuffer([color], depth)
        return self._fbos[size]

    def submit_passes(self, program: Program, plan: BindingPlan, mesh: Mesh, passes: list[dict[str, np.ndarray]],
                      size: tuple[int, int], background: tuple[float, float, float],
                      state: DrawState = NO_STATE, whose: str = "student") -> Done:
        """The interface the render server's client shares: here the render happens at once (and
        `whose` it is, which the render server's time limits tell apart, does not matter)."""
        return Done(self.render_passes(program, plan, mesh, passes, size, background, state))

    def render_passes(self, program: Program, plan: BindingPlan, mesh: Mesh, passes: list[dict[str, np.ndarray]],
                      size: tuple[int, int], background: tuple[float, float, float],
                      state: DrawState = NO_STATE) -> list[Frame]:
        """Draw the mesh once per set of uniform values, side by side in one framebuffer.

        One read-back for all passes: on llvmpipe each read is a full pipeline flush, so a term
        check (four passes) costs little more than a single render.
        """
        w, h = size
        n = len(passes)
        fbo = self._fbo((w * n, h))
        fbo.use()
        fbo.clear(*background, 1.0, depth=1.0)
        self.ctx.enable(self._mgl.DEPTH_TEST)
        self.ctx.disable(self._mgl.BLEND)
        self._apply(program, plan, state)
        vao = self._vao(program, plan, mesh, state.normal_w)
        maps = [s for s in plan.samplers if s.roles]
        for i, values in enumerate(passes):
            for s in maps:  # a lighting map: this pass's colour of the material (0 where a term check zeroes it)
                self._colour_texture(map_colour(s, values)).use(location=s.unit)
            for b in plan.uniforms:
                program.gl[b.name].write(adapt(b, values).tobytes())
            for b in plan.constants:
                program.gl[b.name].write(constant_of(b, values).tobytes())
            self.ctx.viewport = (i * w, 0, w, h)
            vao.render(self._mgl.TRIANGLES)
        self.ctx.viewport = (0, 0, w * n, h)
        rgb = np.frombuffer(fbo.read(components=3, dtype="f4"), dtype="f4").reshape(h, w * n, 3)[::-1]
        depth = np.frombuffer(fbo.read(attachment=-1, components=1, dtype="f4"), dtype="f4").reshape(h, w * n)[::-1]
        frames = []
        for i in range(n):
            tile = rgb[:, i * w:(i + 1) * w]
            covered = depth[:, i * w:(i + 1) * w] < 1.0
            frames.append(Frame.drawn(tile, covered))
        return frames

    def release(self, program: Program) -> None:
        for vao in program.vaos.values():
            vao.release()
        program.gl.release()
