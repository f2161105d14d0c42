id: course2015-gouraud
title: "Gouraud shading on the course's 2015-2021 framework: ambient + diffuse + specular, per vertex"
model: gouraud
# The 2015-2021 framework's set-up (course2015-phong, docs/frameworks.md: matrices built in the
# vertex shader from `theta`, `trans` and `scale` with rotation_order zyx, the camera from
# `cPosition`/`cLookAt`/`cUp`, the frustum from `left` ... `far`; the 2021 edition's `tMat` ...
# `pMat`), with the lighting done per vertex: its Gouraud hand-ins, which the lecture's `gouraud`
# assignment would rotate about the wrong axis first.
files:
  vertex: [vshader.glsl, gouraud.vert, vertex.glsl, shader.vert]
  fragment: [fshader.glsl, gouraud.frag, fragment.glsl, shader.frag]
variants:
  clamp_diffuse: [true, false]
  gate_specular: [false, true]
  normal_matrix: [inverse_transpose, model_view]   # GLSL 1.20 has no inverse(): many use the model-view matrix
rotation_order: zyx
# the lecture's scenes (the coarse icosphere and the plane tell per vertex from per fragment) and
# course2015-phong's rotations about several axes at once, where the framework's order matters
scenes: ["../phong/scenes/*.yaml", "../course2015-phong/scenes/*.yaml"]
tolerance: {abs: 4, unit: u8}
credit: {full: 0.99, zero: 0.80, term_weight: 0.5}
passing_score: 0.8
term_checks: true
fixed:
  light.attenuation: "the lecture's code has no attenuation, so no scene attenuates (f_att = 1)"
