id: course2013-gouraud-diffuse
title: "Gouraud diffuse on the course's 2013 skeleton (the in-class vertex shader)"
model: gouraud
diffuse_only: true
# The 2013-2014 skeleton's set-up (docs/frameworks.md): matrices hard-coded in the vertex shader
# (model = translate(0, 0, -3), view = identity, z scaled by 0.11), back-face culling, a white
# clear colour, lightPosition (0, 5, 2, 1), lightColor (1, 1, 0, 1) and diffuseColor
# (0.89, 0, 0, 1) in the default scene, no ambient term and no kd. The handed-out shader (unclamped
# N.L, normals moved by the model-view matrix) is correct here.
files:
  vertex: [vshader-g.glsl, vshader.glsl, gouraud.vert, vertex.glsl]
  fragment: [fshader-g.glsl, fshader.glsl, gouraud.frag, fragment.glsl]
variants:
  clamp_diffuse: [true, false]
  gate_specular: [false]
  normal_matrix: [model_view, inverse_transpose]
cull: back
front_face: ccw
scenes: "scenes/*.yaml"
tolerance: {abs: 4, unit: u8}
credit: {full: 0.99, zero: 0.80}
passing_score: 0.8
term_checks: false
# the in-class stage's mistakes, and what the skeleton's translated model matrix adds; the ones
# this set-up cannot show are listed by `shadergrade validate` and not looked for
mistakes: [light-moved-by-model-matrix, light-position-as-direction, light-colour-twice,
           per-fragment-lighting-in-gouraud, light-not-in-eye-space, normal-not-transformed]
# What the framework or the lecture fixes (validate --mutants keeps these in its probes and
# reports what only they would show as blind spots, with the reason)
fixed:
  model: "the skeleton hard-codes its model matrix, translate(0, 0, -3)"
  view: "the skeleton hard-codes its view matrix, the identity"
  material.kd: "the skeleton has no kd: the scenes set kd = 1"
  light.attenuation: "the lecture's code has no attenuation, so no scene attenuates (f_att = 1)"
