id: course2013-phong
title: "Phong shading on the course's 2013 skeleton: diffuse + specular, per fragment"
model: phong
# The 2013-2014 skeleton (shared/student-patterns.md, "The course's frameworks"; docs/frameworks.md):
# the vertex shader hard-codes its matrices (model = translate(0, 0, -3), view = identity,
# "projection" = identity with z scaled by 0.11), so every scene gives exactly those as
# `matrices:`; back-face culling is on (without a perspective divide or a z flip, the depth test
# alone would keep the far side of the sphere); the clear colour is white; there is no ambient
# term and no ka/kd/ks (the scenes set ka = 0, kd = ks = 1). The C++ side sends lightPosition,
# lightColor and diffuseColor; students added their own specular uniforms (specColor, specExp).
files:
  vertex: [vshader.glsl, phong.vert, vertex.glsl]
  fragment: [fshader.glsl, phong.frag, fragment.glsl]
variants:
  clamp_diffuse: [true, false]      # the handed-out diffuse line does not clamp N.L
  gate_specular: [false, true]
  normal_matrix: [model_view, inverse_transpose]   # the skeleton's; the same here (no rotation, no scale)
cull: back
front_face: ccw
scenes: "scenes/*.yaml"
tolerance: {abs: 4, unit: u8}
credit: {full: 0.99, zero: 0.80, term_weight: 0.5}
passing_score: 0.8
term_checks: true
# What the framework or the lecture fixes (validate --mutants keeps these in its probes and
# reports what only they would show as blind spots, with the reason)
fixed:
  model: "the skeleton hard-codes its model matrix, translate(0, 0, -3)"
  view: "the skeleton hard-codes its view matrix, the identity"
  light.ambient: "the skeleton has no ambient term (ka = 0)"
  material.ambient: "the skeleton has no ambient term (ka = 0)"
  material.ka: "the skeleton has no ambient term (ka = 0)"
  material.kd: "the skeleton has no kd: the scenes set kd = 1"
  material.ks: "the skeleton has no ks: the scenes set ks = 1"
  light.attenuation: "the lecture's code has no attenuation, so no scene attenuates (f_att = 1)"
