id: phong-diffuse
title: "Phong shading, diffuse only (the in-class stage, per fragment)"
model: phong
diffuse_only: true     # I = Id kd Od (N.L); the scenes set kd = 1, as the lecture's code has no kd
files:
  vertex: [phong.vert, vshader.glsl, vertex.glsl, shader.vert]
  fragment: [phong.frag, fshader.glsl, fragment.glsl, shader.frag]
variants:
  clamp_diffuse: [true, false]
  gate_specular: [false]
  normal_matrix: [inverse_transpose, model_view]
scenes: "scenes/*.yaml"
tolerance: {abs: 4, unit: u8}
credit: {full: 0.99, zero: 0.80}
passing_score: 0.8
term_checks: false     # one term only
# What the framework or the lecture fixes (validate --mutants keeps these in its probes and
# reports what only they would show as blind spots, with the reason)
fixed:
  material.kd: "the lecture's diffuse line has no kd: the scenes set kd = 1"
  light.attenuation: "the lecture's code has no attenuation, so no scene attenuates (f_att = 1)"
