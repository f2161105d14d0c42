id: learnopengl-basic
title: "Basic lighting: ambient, diffuse and specular with one light and one object colour (LearnOpenGL, Basic lighting)"
model: phong
# LearnOpenGL's Lighting > Basic lighting chapter (docs/textbooks.md): lighting in world space with
# `lightPos`, `viewPos`, one `lightColor` and one `objectColor`, the strengths constants in the
# shader (ambientStrength 0.1, specularStrength 0.5, the exponent 32), and
#   result = (ambientStrength * lightColor + diff * lightColor + specularStrength * spec * lightColor) * objectColor
# The scenes give the light one colour (ambient = diffuse = specular = lightColor) and the object
# one (objectColor), with ka = 0.1, kd = 1, ks = 0.5 and n = 32 as the shader has them. The
# chapter's exercises are accepted: lighting in view space (the same picture) and Gouraud
# shading, the lighting done in the vertex shader (a variant).
lighting_space: world
files:
  vertex: [basic_lighting.vs, 2.2.basic_lighting.vs, shader.vs, lighting.vs, vertex.vs, phong.vert, shader.vert]
  fragment: [basic_lighting.fs, 2.2.basic_lighting.fs, shader.fs, lighting.fs, fragment.fs, phong.frag, shader.frag]
variants:
  clamp_diffuse: [true]                # max(dot(norm, lightDir), 0.0)
  gate_specular: [false, true]         # the chapter does not gate the highlight
  normal_matrix: [inverse_transpose]   # mat3(transpose(inverse(model))), as the chapter explains
  stage: [phong, gouraud]              # per fragment, or per vertex as the exercise asks
scenes: "scenes/*.yaml"
tolerance: {abs: 4, unit: u8}
credit: {full: 0.99, zero: 0.80, term_weight: 0.5}
passing_score: 0.8
# every term is lightColor x objectColor times a constant of the shader: nothing the application
# sends switches one term off, so there are no term renders to compare
term_checks: false
fixed:
  material.ka: "ambientStrength = 0.1 is a constant in the chapter's shader"
  material.kd: "the chapter's diffuse term has no coefficient: kd = 1"
  material.ks: "specularStrength = 0.5 is a constant in the chapter's shader"
  material.shininess: "the exponent 32 is a constant in the chapter's shader"
  light.attenuation: "the chapter has no attenuation"
# one light colour and one object colour, for every term
same: [[light.color, light.ambient, light.specular], [material.diffuse, material.ambient, material.specular]]
