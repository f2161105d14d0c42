"""A GL backend on the CPU, for testing the grading logic without EGL (backend.GLBackend).

Programs are Python: a `FakeShader` has a vertex stage (clip positions and varyings per vertex)
and a fragment stage (a colour per pixel from the interpolated varyings). A small rasteriser in
numpy draws triangles with perspective-correct interpolation, a depth test and culling, so the
frames are real renders of the scene, only slower. The reference shaders are understood from
their defines (policy variants and the MISTAKE_* switches that `lighting_shader` implements),
with the lecture's formula, as the oracle in tests/test_oracle.py evaluates it; a student's
program is named by a `// fakegl: NAME` line in its vertex shader and looked up in `shaders`.

Faults can be injected (`fail_on`): a render that raises RenderFault, as a hung or crashed render
server would, after which the backend's generation grows as a restarted server's does.
"""

from __future__ import annotations

import re
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

from ..contract import ActiveVar, BindingPlan, adapt, constant_of
from ..frame import DrawState, Frame, Mesh
from ..glsl import ShaderSource, SourceProblem, declared_io, declared_uniforms, reads, resolve_conditionals
from ..roles import COMPONENTS, UNIFORMS
from .seam import Done, FaultKind, Program

Values = dict[str, np.ndarray]  # uniform values by the program's own names, as GL would hold them


class _Uniforms(dict[str, np.ndarray]):
    """A uniform nothing set reads 0, as in GL: as many zeros as its role's type has (16 for a
    name no role has)."""

    def __missing__(self, name: str) -> np.ndarray:
        return np.zeros(_UNSET_SIZES.get(name, 16))


_UNSET_SIZES = {r.name: COMPONENTS[r.glsl_type] for r in UNIFORMS}

Varyings = dict[str, np.ndarray]  # name -> (n, k) per vertex, or (m, k) per pixel


@dataclass(frozen=True)
class FakeShader:
    vertex: Callable[[Values, Mesh], tuple[np.ndarray, Varyings]]  # -> clip positions (n, 4), varyings
    fragment: Callable[[Values, Varyings], np.ndarray]  # -> (m, 3) colour, unclamped


def _n(v: np.ndarray) -> np.ndarray:
    out: np.ndarray = v / np.maximum(np.linalg.norm(v, axis=-1, keepdims=True), 1e-12)
    return out


def _mat(values: Values, name: str) -> np.ndarray:
    """A mat4/mat3 uniform as uploaded (column-major) back to a row-major matrix."""
    v = np.asarray(values[name], dtype=np.float64).reshape(-1)
    k = 4 if v.size == 16 else 3
    return v.reshape(k, k).T


def lighting_shader(model: str, defines: dict[str, int]) -> FakeShader:
    """The reference's model in numpy: the uniforms by their canonical names, the variant and the
    mistakes by the reference's own defines."""
    d = defines.get

    def light(values: Values, p: np.ndarray, n: np.ndarray, l_eye: np.ndarray) -> np.ndarray:
        def c(name: str) -> np.ndarray:
            return np.asarray(values[name], np.float64).reshape(-1)[:3]

        def f(name: str) -> float:
            return float(np.asarray(values[name]).reshape(-1)[0])

        N = _n(n)
        L = _n(l_eye - p) if not d("MISTAKE_LIGHT_AS_DIRECTION") else _n(np.broadcast_to(l_eye, p.shape))
        V = _n(-p)
        ndotl = np.sum(N * L, axis=-1, keepdims=True)
        R = 2 * ndotl * N - L  # reflect(-L, N)
        if d("MISTAKE_REFLECT_SIGN"):
            R = -R
        dist = np.linalg.norm(l_eye - p, axis=-1, keepdims=True)
        att = c("attenuation")
        fatt = 1.0 / (att[0] + att[1] * dist + att[2] * dist * dist)
        diffuse_ndotl = np.maximum(ndotl, 0.0) if d("CLAMP_DIFFUSE", 1) else ndotl
        diffuse = f("kd") * c("diffuseColor") * diffuse_ndotl
        if d("MISTAKE_NO_DIFFUSE"):
            diffuse = diffuse * 0
        if d("DIFFUSE_ONLY"):
            out: np.ndarray = fatt * c("lightColor") * diffuse
            return out
        H = _n(L + V)
        rdotv = np.maximum(np.sum((N * H) if d("HALFWAY") else (R * V), axis=-1, keepdims=True), 0.0)
        specular = f("ks") * c("specularColor") * rdotv ** f("shininess")
        if d("GATE_SPECULAR"):
            specular = np.where(ndotl > 0, specular, 0.0)
        if d("MISTAKE_NO_SPECULAR"):
            specular = specular * 0
        ambient = c("ambientLight") * f("ka") * c("ambientColor")
        if d("MISTAKE_NO_AMBIENT"):
            ambient = ambient * 0
        light_spec = c("lightSpecular" if "lightSpecular" in values else "lightColor")  # a student's: one colour
        total: np.ndarray = ambient + fatt * (c("lightColor") * diffuse + light_spec * specular)
        return total

    def eye_space(values: Values, mesh: Mesh) -> tuple[np.ndarray, Varyings]:
        model_m, view = _mat(values, "modelMatrix"), _mat(values, "viewMatrix")
        mv = view @ model_m
        p = mesh.positions.astype(np.float64) @ mv.T
        normal = (mesh.normals.astype(np.float64) @ (mv[:3, :3] if d("NORMAL_MODEL_VIEW")
                                                     else _mat(values, "normalMatrix")).T)
        if d("NORMALIZE_VERTEX"):  # normalised per vertex, then interpolated
            normal = normal / np.maximum(np.linalg.norm(normal, axis=1, keepdims=True), 1e-12)
        l_world = np.asarray(values["lightPosition"], np.float64).reshape(-1)
        if l_world.size == 3:  # declared vec3: a point, w = 1
            l_world = np.append(l_world, 1.0)
        l_eye = (l_world if d("MISTAKE_LIGHT_WORLD") or d("LIGHT_IN_EYE") else view @ l_world)[:3]
        clip = p @ _mat(values, "projMatrix").T
        return clip, {"p": p[:, :3], "n": normal, "l": np.broadcast_to(l_eye, (len(p), 3)).copy()}

    if model == "gouraud":
        def gouraud_vertex(values: Values, mesh: Mesh) -> tuple[np.ndarray, Varyings]:
            clip, v = eye_space(values, mesh)
            return clip, {"color": light(values, v["p"], v["n"], v["l"])}

        return FakeShader(gouraud_vertex, lambda values, v: v["color"])
    return FakeShader(eye_space, lambda values, v: light(values, v["p"], v["n"], v["l"]))


def _defines(text: str) -> dict[str, int]:
    return {m.group(1): int(m.group(2)) for m in re.finditer(r"^#define (\w+) (-?\d+)$", text, re.M)}


def rasterise(clip: np.ndarray, varyings: Varyings, size: tuple[int, int], state: DrawState
              ) -> tuple[np.ndarray, np.ndarray, Varyings]:
    """Triangles (three vertices each) to pixels: (covered (h, w), pixel indices of the covered
    pixels, varyings interpolated there, perspective-correct), with GL's depth test and culling.

    Every triangle at once, as arrays (a loop over them made the fast loop 7 s longer): each
    triangle's box of pixels is tested, then each pixel keeps its nearest fragment, the earliest
    triangle's on a tie, which is what drawing them in order with a `<` depth test leaves."""
    w, h = size
    tris = clip.reshape(-1, 3, 4)
    with np.errstate(divide="ignore", invalid="ignore"):  # a vertex at w = 0 is dropped below
        ndc = tris[..., :3] / tris[..., 3:4]
    x, y, z = (ndc[..., 0] + 1) * w / 2, (1 - ndc[..., 1]) * h / 2, ndc[..., 2]  # row 0 at the top
    with np.errstate(invalid="ignore"):
        area = (x[:, 1] - x[:, 0]) * (y[:, 2] - y[:, 0]) - (x[:, 2] - x[:, 0]) * (y[:, 1] - y[:, 0])
    ccw = area < 0  # y points down on screen: counter-clockwise in GL is negative here
    front = ccw == (state.front_face == "ccw")
    # behind the eye: GL would clip it; the fake only drops it
    keep = ~np.any(tris[..., 3] <= 1e-9, axis=1) & (np.abs(area) >= 1e-12) & np.isfinite(area)
    keep &= ~((state.cull == "back") & ~front) & ~((state.cull == "front") & front)
    t = np.flatnonzero(keep)
    # each box clamped to the frame while still float: a vertex far off screen is no int64
    x0, x1 = (np.clip(e, 0, w).astype(np.int64) for e in (np.floor(x[t].min(1)), np.ceil(x[t].max(1)) + 1))
    y0, y1 = (np.clip(e, 0, h).astype(np.int64) for e in (np.floor(y[t].min(1)), np.ceil(y[t].max(1)) + 1))
    bw, bh = x1 - x0, y1 - y0
    counts = bw * bh
    # one row a pixel of a triangle's box: the triangle (as an index into t) and the pixel
    k = np.repeat(np.arange(len(t)), counts)
    local = np.arange(len(k)) - np.repeat(np.cumsum(counts) - counts, counts)
    ix, iy = x0[k] + local % bw[k], y0[k] + local // bw[k]
    px, py = ix + 0.5, iy + 0.5
    tx, ty, tz, ta = x[t][k], y[t][k], z[t][k], area[t][k]
    b0 = ((tx[:, 1] - px) * (ty[:, 2] - py) - (tx[:, 2] - px) * (ty[:, 1] - py)) / ta
    b1 = ((tx[:, 2] - px) * (ty[:, 0] - py) - (tx[:, 0] - px) * (ty[:, 2] - py)) / ta
    b2 = 1 - b0 - b1
    zz = b0 * tz[:, 0] + b1 * tz[:, 1] + b2 * tz[:, 2]
    inside = (b0 >= 0) & (b1 >= 0) & (b2 >= 0) & (zz >= -1) & (zz <= 1)
    k, b0, b1, b2, zz = k[inside], b0[inside], b1[inside], b2[inside], zz[inside]
    pixel = iy[inside] * w + ix[inside]
    first = np.lexsort((k, zz, pixel))  # by pixel, then depth, then drawing order
    first = first[np.r_[True, pixel[first][1:] != pixel[first][:-1]]] if len(first) else first
    tri, pixel = t[k[first]], pixel[first]  # each covered pixel's triangle, in the whole draw
    tw = tris[tri, :, 3]
    # perspective-correct weights: barycentrics over w, renormalised
    pw = np.stack([b0[first] / tw[:, 0], b1[first] / tw[:, 1], b2[first] / tw[:, 2]], -1)
    pw /= pw.sum(-1, keepdims=True)
    lit = np.zeros(h * w, bool)
    lit[pixel] = True
    ys, xs = np.divmod(pixel, w)  # lexsort left the pixels in row-major order, as np.nonzero gives them
    interpolated = {name: np.einsum("mk,mkc->mc", pw, v.reshape(-1, 3, v.shape[-1])[tri])
                    for name, v in varyings.items()}
    return lit.reshape(h, w), np.stack([ys, xs]), interpolated


@dataclass
class FakeGL:
    """backend.GLBackend on the CPU. `shaders`: a student's programs by the name in their
    `// fakegl: NAME` line; `fail_on`: (the n-th student render, fault kind) to inject."""

    shaders: dict[str, FakeShader] = field(default_factory=dict)
    fail_on: tuple[int, FaultKind] | None = None
    generation: int = 1
    renders: int = 0  # student renders so far
    compiles: list[str] = field(default_factory=list)  # the vertex files compiled, in order

    def environment(self) -> dict[str, str]:
        return {"renderer": "fakegl (numpy)", "vendor": "shadergrade", "gl_version": "fake", "mesa_version": "",
                "moderngl_version": "", "numpy_version": np.__version__, "python_version": "", "software": "true"}

    def compile(self, vertex: ShaderSource, fragment: ShaderSource,
                whose: str = "student") -> Program | list[SourceProblem]:
        self.compiles.append(vertex.file)
        if vertex.file.startswith("reference/"):
            model = "gouraud" if vertex.file.endswith("gouraud.vert") else "phong"
            shader = lighting_shader(model, _defines(vertex.text) | _defines(fragment.text))
        else:
            m = re.search(r"//\s*fakegl:\s*([\w-]+)", vertex.text)
            if m is None or m.group(1) not in self.shaders:
                return [SourceProblem(vertex.file, 1, "the fake GL knows no shader for this program", "compile")]
            shader = self.shaders[m.group(1)]
        return Program(shader, _active(vertex, fragment), generation=self.generation)

    def submit_passes(self, program: Program, plan: BindingPlan, mesh: Mesh, passes: list[dict[str, np.ndarray]],
                      size: tuple[int, int], background: tuple[float, float, float],
                      state: DrawState = DrawState(), whose: str = "student") -> Done | _Faulty:  # noqa: B008
        from .seam import RenderFault

        if program.generation != self.generation:
            raise RenderFault("crash", "the render process was restarted")
        if whose == "student":
            self.renders += 1
            if self.fail_on and self.renders == self.fail_on[0]:
                return _Faulty(self, self.fail_on[1])  # a render server fails when its answer is awaited
        shader: FakeShader = program.gl
        frames = []
        for values in passes:
            named = _Uniforms({b.name: adapt(b, values) for b in plan.uniforms})  # as GL is sent them
            named |= {b.name: constant_of(b, values) for b in plan.constants}
            named |= {b.role: named[b.name] for b in plan.uniforms}  # lighting_shader reads the canonical names
            clip, varyings = shader.vertex(named, mesh)
            covered, (ys, xs), at_pixels = rasterise(clip, varyings, size, state)
            rgb = np.empty((size[1], size[0], 3), np.float32)
            rgb[:] = background
            if len(ys):
                rgb[ys, xs] = shader.fragment(named, at_pixels)
            frames.append(Frame.from_rgb(rgb, covered))
        return Done(frames)

    def release(self, program: Program) -> None:
        pass


@dataclass
class _Faulty:
    """A render that hangs or crashes: waiting for it raises, and the context is replaced."""

    gl: FakeGL
    kind: FaultKind

    def result(self) -> list[Frame]:
        from .seam import RenderFault

        self.gl.generation += 1  # as a render server is replaced after a fault
        raise RenderFault(self.kind, "stopped after 2 s" if self.kind == "timeout"
                          else "the GL driver crashed (signal 11)")


def _active(vertex: ShaderSource, fragment: ShaderSource) -> list[ActiveVar]:
    """What a linker would keep: every declared uniform and attribute the code uses."""
    vertex = ShaderSource(vertex.stage, vertex.file, resolve_conditionals(vertex.text))  # as a driver reads it
    fragment = ShaderSource(fragment.stage, fragment.file, resolve_conditionals(fragment.text))
    out: dict[str, ActiveVar] = {}
    for source in (vertex, fragment):
        for name, (t, _) in declared_uniforms(source.text).items():
            if reads(source.text, name) or any(reads(s.text, name) for s in (vertex, fragment) if s is not source):
                out.setdefault(name, ActiveVar(name, t, False))
    for name, (qualifier, t, _) in declared_io(vertex.text).items():
        if qualifier in ("attribute", "in") and reads(vertex.text, name):
            out[name] = ActiveVar(name, t, True)
    return list(out.values())


def fake_shader_source(name: str, uniforms: dict[str, str], attributes: dict[str, str] | None = None
                       ) -> tuple[ShaderSource, ShaderSource]:
    """A student's program for FakeGL: declarations the binding reads (name -> GLSL type, each
    used once so that it counts as active) and the `// fakegl: NAME` line that picks the shader."""
    attributes = attributes or {"vPosition": "vec4", "vNormal": "vec3"}
    decls = "".join(f"uniform {t} {n};\n" for n, t in uniforms.items())
    uses = " ".join(f"use({n});" for n in (*uniforms, *attributes))
    vs = (f"// fakegl: {name}\n" + "".join(f"attribute {t} {n};\n" for n, t in attributes.items()) + decls
          + f"void main() {{ {uses} }}\n")
    return (ShaderSource("vertex", "student.vert", vs),
            ShaderSource("fragment", "student.frag", "void main() { }\n"))
