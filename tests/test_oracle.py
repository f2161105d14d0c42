"""An independent oracle: the lecture's formula evaluated in numpy, against the reference shaders.

Phong: ray-sphere intersection gives the exact surface point and normal for every pixel; the
reference Phong shader on a finely tessellated sphere must agree. Gouraud: the formula at the
mesh's vertices, interpolated perspective-correctly over each triangle, must agree with the
reference Gouraud render at every pixel inside a front-facing triangle. These tests fail if the
reference shaders drift from the lecture's illumination model.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from shadergrade.assignment import Assignment
from shadergrade.mesh import build_mesh
from shadergrade.reference import variants
from shadergrade.scene import (
    AssignmentSpec,
    CameraSpec,
    FilesSpec,
    LightSpec,
    MaterialSpec,
    MeshSpec,
    SceneSpec,
    TransformSpec,
)

TOLERANCE = 4  # 8-bit units, as the grader uses

SCENES = [
    SceneSpec(id="front", camera=CameraSpec(eye=(0, 0, 3)),
              light=LightSpec(position=(2, 2, 3, 1)),
              material=MaterialSpec(shininess=32)),
    SceneSpec(id="off-axis", camera=CameraSpec(eye=(-2.0, 1.5, 2.5), target=(0.2, 0, -0.3), fov_deg=40),
              transform=TransformSpec(translate=(0.2, 0.0, -0.3)),
              light=LightSpec(position=(3, 1, 0.5, 1), color=(1.0, 0.9, 0.6, 1), ambient=(0.1, 0.15, 0.2, 1)),
              material=MaterialSpec(ambient=(0.1, 0.3, 0.9, 1), diffuse=(0.2, 0.5, 0.9, 1),
                                    specular=(0.9, 0.9, 0.5, 1), shininess=12, ka=0.6, kd=0.8, ks=0.7)),
    SceneSpec(id="attenuated", camera=CameraSpec(eye=(0.5, -1.0, 3.2)),
              light=LightSpec(position=(-1.2, 1.0, 1.6, 1), attenuation=(0.6, 0.2, 0.1)),
              material=MaterialSpec(diffuse=(0.9, 0.6, 0.2, 1), shininess=80, ka=0.3, kd=1.0, ks=1.0)),
    SceneSpec(id="scaled-up", camera=CameraSpec(eye=(0, 0, 5)),
              transform=TransformSpec(scale=(1.4, 1.4, 1.4)),
              light=LightSpec(position=(0.5, -2.5, 3, 1), ambient=(0.3, 0.3, 0.3, 1)),
              material=MaterialSpec(shininess=5, ka=0.8, kd=0.6, ks=0.4)),
]
# the classic lights (issue 25): several of them, of each kind, each with colours of its own
LIGHTS = [
    SceneSpec(id="two-points-and-the-sun", camera=CameraSpec(eye=(0.4, 0.8, 3.2)),
              lights=(LightSpec(position=(2, 1.5, 2, 1), color=(0.9, 0.3, 0.2, 1), ambient=(0.05, 0.05, 0.05, 1)),
                      LightSpec(position=(-2, 0.5, 1.5, 1), color=(0.2, 0.4, 0.9, 1), ambient=(0.1, 0.0, 0.0, 1),
                                attenuation=(0.8, 0.1, 0.05)),
                      LightSpec(kind="directional", direction=(0.3, -1.0, -0.4), color=(0.4, 0.4, 0.3, 1),
                                specular=(0.2, 0.2, 0.2, 1), ambient=(0.0, 0.0, 0.1, 1))),
              material=MaterialSpec(diffuse=(0.8, 0.8, 0.8, 1), shininess=24, ka=0.6, kd=0.9, ks=0.8)),
    SceneSpec(id="hard-spot-with-exponent", camera=CameraSpec(eye=(0, 0, 3)),
              lights=(LightSpec(kind="spot", position=(0.3, 0.6, 2.5, 1), direction=(-0.1, -0.25, -1),
                                cutoff_deg=20, spot_exponent=8, attenuation=(1, 0.05, 0.0)),),
              global_ambient=(0.15, 0.15, 0.2),
              material=MaterialSpec(shininess=40, ka=0.4, kd=0.8, ks=0.9)),
    SceneSpec(id="soft-spot-and-angel-sun", camera=CameraSpec(eye=(-0.5, 0.3, 3)),
              lights=(LightSpec(kind="spot", position=(-0.5, 0.3, 3, 1), direction=(0.16, -0.1, -1),
                                cutoff_deg=12.5, outer_cutoff_deg=17.5, attenuation=(1.0, 0.09, 0.032),
                                ambient=(0.1, 0.1, 0.1, 1)),
                      LightSpec(position=(1.0, 2.0, 1.0, 0), color=(0.3, 0.3, 0.3, 1))),  # w = 0: towards it
              material=MaterialSpec(diffuse=(0.3, 0.7, 0.4, 1), shininess=16, ka=1.0, kd=1.0, ks=0.6)),
]


def lecture_formula(P, N, eye, scene: SceneSpec, attenuate_ambient: bool = False) -> np.ndarray:
    """I = Iga ka Oa + sum over the lights of Ia ka Oa + f_att spot [Id kd Od max(N.L, 0) + Is ks Os max(R.V, 0)^n];
    world space, (..., 3), unclamped. The lecture's is one point light, no global ambient.

    Per light, as the textbooks define it: a directional light's L is minus its direction and it
    has no attenuation; a spot light's factor is 1 inside its cut-off cone and 0 outside (OpenGL,
    Angel), or falls linearly from 1 at the cut-off to 0 at the outer cut-off, measured in cosines
    (LearnOpenGL), times (cos angle)^exponent (OpenGL). LearnOpenGL dims each light's ambient too."""
    m = scene.material
    Oa, Od, Os = np.array(m.ambient[:3]), np.array(m.diffuse[:3]), np.array(m.specular[:3])
    V = eye - P
    V /= np.linalg.norm(V, axis=-1, keepdims=True)
    total = np.array((scene.global_ambient or (0, 0, 0))[:3]) * m.ka * Oa + np.zeros_like(P)
    for light in scene.all_lights:
        Ia, Id = np.array(light.ambient[:3]), np.array(light.color[:3])
        Is = np.array((light.specular or light.color)[:3])
        directional = light.kind == "directional" or (light.kind is None and light.position[3:] == (0,))
        if directional:
            towards = -np.array(light.direction) if light.direction else np.array(light.position[:3])
            L = np.broadcast_to(towards / np.linalg.norm(towards), P.shape)
            fatt = np.ones(P.shape[:-1] + (1,))
        else:
            to_light = np.array(light.position[:3]) - P
            d = np.linalg.norm(to_light, axis=-1, keepdims=True)
            L = to_light / d
            c, lin, q = light.attenuation
            fatt = 1.0 / (c + lin * d + q * d * d)
        if light.kind == "spot":
            axis = np.array(light.direction) / np.linalg.norm(light.direction)
            cos_angle = np.sum(-L * axis, axis=-1, keepdims=True)
            inner = np.cos(np.radians(light.cutoff_deg))
            if light.outer_cutoff_deg is None:
                spot = (cos_angle >= inner).astype(float)
            else:
                outer = np.cos(np.radians(light.outer_cutoff_deg))
                spot = np.clip((cos_angle - outer) / (inner - outer), 0.0, 1.0)
            if light.spot_exponent:
                spot = spot * np.maximum(cos_angle, 0.0) ** light.spot_exponent
            fatt = fatt * spot
        NdotL = np.sum(N * L, axis=-1, keepdims=True)
        R = 2 * NdotL * N - L  # the mirror of L about N
        RdotV = np.maximum(np.sum(R * V, axis=-1, keepdims=True), 0.0)
        ambient = Ia * m.ka * Oa * (fatt if attenuate_ambient else 1.0)
        lit = Id * m.kd * Od * np.maximum(NdotL, 0.0) + Is * m.ks * Os * RdotV ** m.shininess
        total = total + ambient + fatt * lit
    return total


def to_u8(colour: np.ndarray) -> np.ndarray:
    """As the window shows it: clamped to [0, 1] (after interpolation, as GL does), 8 bits."""
    return np.rint(np.clip(colour, 0.0, 1.0) * 255).astype(int)


def assignment(model: str, scene: SceneSpec | None = None, attenuate_ambient: bool = False) -> Assignment:
    spec = AssignmentSpec(id=f"oracle-{model}", title="oracle", model=model,
                          files=FilesSpec(vertex=("a.vert",), fragment=("a.frag",)),
                          light_slots=scene.light_slots if scene else 0, attenuate_ambient=attenuate_ambient)
    return Assignment(spec, (), __import__("pathlib").Path("."))


def eye_and_rays(scene: SceneSpec) -> tuple[np.ndarray, np.ndarray]:
    """World-space eye and a unit ray through every pixel centre (rows from the top)."""
    w, h = scene.size
    _, view, proj = scene.matrices_rowmajor()
    inv = np.linalg.inv(proj @ view)
    xs = (np.arange(w) + 0.5) / w * 2 - 1
    ys = 1 - (np.arange(h) + 0.5) / h * 2
    X, Y = np.meshgrid(xs, ys)
    far = np.stack([X, Y, np.ones_like(X), np.ones_like(X)], -1) @ inv.T
    far = far[..., :3] / far[..., 3:]
    eye = (np.linalg.inv(view) @ [0, 0, 0, 1.0])[:3]
    rays = far - eye
    return eye, rays / np.linalg.norm(rays, axis=-1, keepdims=True)


# each scene, and one with each light's ambient dimmed as LearnOpenGL's light casters do
CASES = [(s, False) for s in (*SCENES, *LIGHTS)] + [(LIGHTS[-1], True)]
IDS = [s.id + ("+attenuated-ambient" if dim else "") for s, dim in CASES]


@pytest.mark.parametrize(("scene", "dim"), CASES, ids=IDS)
def test_reference_phong_matches_the_formula_on_an_analytic_sphere(scene, dim, session):
    fine = replace(scene, mesh=MeshSpec(shape="sphere", segments=256, rings=128))
    a = assignment("phong", scene, dim)
    [frame] = session.reference_frames(a, fine, variants(a.spec)[0], (None,))

    centre = np.array(scene.transform.translate)
    radius = scene.transform.scale[0]
    eye, rays = eye_and_rays(scene)
    oc = eye - centre
    b = rays @ oc
    disc = b * b - (oc @ oc - radius * radius)
    hit = disc > 0
    t = -b - np.sqrt(np.where(hit, disc, 0.0))
    P = eye + t[..., None] * rays
    N = (P - centre) / radius
    expected = to_u8(lecture_formula(P, N, eye, scene, dim))

    both = hit & frame.covered
    assert both.sum() > 0.1 * hit.size  # the sphere fills a good part of the picture
    got = np.moveaxis(frame.planes, 0, -1).astype(int)  # uint8: differences need a signed type
    ok = np.abs(got - expected).max(-1) <= TOLERANCE
    fraction = ok[both].mean()
    assert fraction >= 0.99, f"{scene.id}: {100 * fraction:.2f} % of pixels agree with the formula"


@pytest.mark.parametrize(("scene", "dim"), CASES, ids=IDS)
def test_reference_gouraud_matches_the_formula_interpolated_from_the_vertices(scene, dim, session):
    coarse = replace(scene, mesh=MeshSpec(shape="icosphere", subdivisions=2))
    a = assignment("gouraud", scene, dim)
    [frame] = session.reference_frames(a, coarse, variants(a.spec)[0], (None,))

    mesh = build_mesh(coarse.mesh)
    model, view, proj = coarse.matrices_rowmajor()
    world = mesh.positions.astype(float) @ model.T
    normals = mesh.normals.astype(float) @ np.linalg.inv(model[:3, :3])  # inverse transpose, row vectors
    normals /= np.linalg.norm(normals, axis=1, keepdims=True)
    eye = (np.linalg.inv(view) @ [0, 0, 0, 1.0])[:3]
    colours = lecture_formula(world[:, :3], normals, eye, coarse, dim)  # per vertex, as Gouraud does

    clip = world @ (proj @ view).T
    w, h = coarse.size
    sx = (clip[:, 0] / clip[:, 3] + 1) / 2 * w
    sy = (1 - clip[:, 1] / clip[:, 3]) / 2 * h  # rows from the top
    got = np.moveaxis(frame.planes, 0, -1).astype(int)  # uint8: differences need a signed type
    checked = agreed = 0
    for tri in range(mesh.triangles):
        i = slice(3 * tri, 3 * tri + 3)
        x, y, cw, col = sx[i], sy[i], clip[i, 3], colours[i]
        area = (x[1] - x[0]) * (y[2] - y[0]) - (x[2] - x[0]) * (y[1] - y[0])
        if area >= 0:  # back-facing (rows run downwards, so front faces have negative area here)
            continue
        px, py = np.meshgrid(np.arange(int(x.min()), int(x.max()) + 1), np.arange(int(y.min()), int(y.max()) + 1))
        cx, cy = px + 0.5, py + 0.5
        b0 = ((x[1] - cx) * (y[2] - cy) - (x[2] - cx) * (y[1] - cy)) / area
        b1 = ((x[2] - cx) * (y[0] - cy) - (x[0] - cx) * (y[2] - cy)) / area
        b2 = 1 - b0 - b1
        inside = (b0 > 0.02) & (b1 > 0.02) & (b2 > 0.02)  # clear of the edges, where ownership is shared
        if not inside.any():
            continue
        bary = np.stack([b0[inside], b1[inside], b2[inside]], -1) / cw  # perspective-correct weights
        expected = (bary @ col) / bary.sum(-1, keepdims=True)
        actual = got[py[inside], px[inside]]
        checked += len(actual)
        agreed += int((np.abs(actual - to_u8(expected)).max(-1) <= TOLERANCE).sum())
    assert checked > 5000
    assert agreed / checked >= 0.99, f"{scene.id}: {100 * agreed / checked:.2f} % of {checked} pixels agree"
