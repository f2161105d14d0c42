id: gouraud-diffuse
title: "Gouraud shading, diffuse only (the in-class vertex-shader exercise)"
model: gouraud
diffuse_only: true
files:
  vertex: [gouraud.vert, vshader.glsl, vertex.glsl, shader.vert, diffuse.vert]
  fragment: [gouraud.frag, fshader.glsl, fragment.glsl, shader.frag, diffuse.frag]
variants:
  clamp_diffuse: [true, false]
  gate_specular: [false]
  normal_matrix: [inverse_transpose, model_view]
# As on the lecture's slides, every matrix is the identity (`camera: identity`, no transform): the
# geometry lies in clip space and a shader with hard-coded identity matrices is right. (The
# course's real 2013 skeleton hard-codes other matrices: see course2013-gouraud-diffuse.)
# With the identity projection the depth test keeps the surface with the smallest z, so the
# visible side of a solid faces -z: the lights sit at negative z.
scenes: "scenes/*.yaml"
tolerance: {abs: 4, unit: u8}
credit: {full: 0.99, zero: 0.80}
passing_score: 0.8
term_checks: false
# What the framework or the lecture fixes (validate --mutants keeps these in its probes and
# reports what only they would show as blind spots, with the reason)
fixed:
  model: "as on the lecture's slides, every matrix is the identity"
  view: "as on the lecture's slides, every matrix is the identity"
  material.kd: "the lecture's diffuse line has no kd: the scenes set kd = 1"
  light.attenuation: "the lecture's code has no attenuation, so no scene attenuates (f_att = 1)"
