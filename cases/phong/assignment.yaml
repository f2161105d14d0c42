id: phong
title: "Phong shading: ambient + diffuse + specular, per fragment"
model: phong
files:
  vertex: [phong.vert, vshader.glsl, vertex.glsl, shader.vert]
  fragment: [phong.frag, fshader.glsl, fragment.glsl, shader.frag]
# The lecture leaves these open; every combination listed here counts as correct.
variants:
  clamp_diffuse: [true, false]      # the lecture's code does not clamp N.L
  gate_specular: [false, true]      # nor gate the highlight by N.L > 0
  normal_matrix: [inverse_transpose, model_view]   # the skeleton uses the model-view matrix
scenes: "scenes/*.yaml"
tolerance: {abs: 4, unit: u8}
credit: {full: 0.99, zero: 0.80, term_weight: 0.5}
passing_score: 0.8
term_checks: true
# What the framework or the lecture fixes (validate --mutants keeps these in its probes and
# reports what only they would show as blind spots, with the reason)
fixed:
  light.attenuation: "the lecture's code has no attenuation, so no scene attenuates (f_att = 1)"
