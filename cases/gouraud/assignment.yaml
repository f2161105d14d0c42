id: gouraud
title: "Gouraud shading: ambient + diffuse + specular, per vertex"
model: gouraud
files:
  vertex: [gouraud.vert, vshader.glsl, vertex.glsl, shader.vert]
  fragment: [gouraud.frag, fshader.glsl, fragment.glsl, shader.frag]
variants:
  clamp_diffuse: [true, false]
  gate_specular: [false, true]
  normal_matrix: [inverse_transpose, model_view]
# The same scenes as the Phong assignment: on the coarse icosphere and the plane, lighting done
# per fragment differs plainly from the per-vertex reference.
scenes: "../phong/scenes/*.yaml"
tolerance: {abs: 4, unit: u8}
credit: {full: 0.99, zero: 0.80, term_weight: 0.5}
passing_score: 0.8
term_checks: true
# What the framework or the lecture fixes (validate --mutants keeps these in its probes and
# reports what only they would show as blind spots, with the reason)
fixed:
  light.attenuation: "the lecture's code has no attenuation, so no scene attenuates (f_att = 1)"
