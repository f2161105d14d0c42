id: course2015-phong
title: "Phong shading on the course's 2015-2021 framework: ambient + diffuse + specular, per fragment"
model: phong
# The later framework (docs/frameworks.md): the vertex shader builds its matrices from uniforms,
# the model transform from `theta` (degrees), `trans` and `scale` as translate * Rx * Ry * Rz *
# scale ("scale, rotate z, rotate y, rotate x, translate": rotation_order zyx), the view from
# `cPosition`/`cLookAt`/`cUp`, the projection from `left` ... `far` (glFrustum). Its 2021 edition
# sends the same pieces as matrices (`tMat`, `xMat`, `yMat`, `zMat`, `sMat`, `vMat`, `pMat`). The
# light position arrives in world space; ambient and ka/kd/ks are there. Every scene must use
# `transform:` and `camera:` (not `matrices:`), since that is what the framework sends.
files:
  vertex: [vshader.glsl, phong.vert, vertex.glsl, shader.vert]
  fragment: [fshader.glsl, phong.frag, fragment.glsl, shader.frag]
variants:
  clamp_diffuse: [true, false]
  gate_specular: [false, true]
  normal_matrix: [inverse_transpose, model_view]   # GLSL 1.20 has no inverse(): many use the model-view matrix
rotation_order: zyx
# the lecture's Phong scenes (all placed with transform: and camera:), plus rotations about
# several axes at once, where the framework's order of rotations matters
scenes: ["../phong/scenes/*.yaml", "scenes/*.yaml"]
tolerance: {abs: 4, unit: u8}
credit: {full: 0.99, zero: 0.80, term_weight: 0.5}
passing_score: 0.8
term_checks: true
# What the framework or the lecture fixes (validate --mutants keeps these in its probes and
# reports what only they would show as blind spots, with the reason)
fixed:
  light.attenuation: "the lecture's code has no attenuation, so no scene attenuates (f_att = 1)"
