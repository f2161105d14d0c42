id: learnopengl-multiple-lights
title: "Multiple lights: a directional light, four point lights and a flashlight (LearnOpenGL, Multiple lights)"
model: phong
# LearnOpenGL's Lighting > Multiple lights chapter (docs/textbooks.md): lighting in world space as
# in the earlier chapters, with `uniform DirLight dirLight;`, `uniform PointLight
# pointLights[NR_POINT_LIGHTS];` (4) and `uniform SpotLight spotLight;`, each with ambient, diffuse
# and specular colours of its own, the point and spot lights attenuated (constant, linear,
# quadratic), the spot light's soft edge between cutOff and outerCutOff (cosines), and every
# light's ambient dimmed with it. The material is the Lighting maps chapter's: sampler2D diffuse
# and specular maps, which stand for the scenes' material colours (`maps:`), the ambient term's
# colour the diffuse map's.
lighting_space: world
attenuate_ambient: true
files:
  vertex: [multiple_lights.vs, 6.multiple_lights.vs, shader.vs, lighting.vs, vertex.vs, phong.vert, shader.vert]
  fragment: [multiple_lights.fs, 6.multiple_lights.fs, shader.fs, lighting.fs, fragment.fs, phong.frag, shader.frag]
variants:
  clamp_diffuse: [true]             # the chapter: max(dot(normal, lightDir), 0.0)
  gate_specular: [false, true]      # the chapter does not gate the highlight
  normal_matrix: [inverse_transpose]   # mat3(transpose(inverse(model))), as the earlier chapters explain
scenes: "scenes/*.yaml"
tolerance: {abs: 4, unit: u8}
credit: {full: 0.99, zero: 0.80, term_weight: 0.5}
passing_score: 0.8
term_checks: true
maps: {material.diffuse: [diffuseColor, ambientColor], material.specular: specularColor}
fixed:
  material.ka: "the chapter's Material has no coefficients: ka = 1"
  material.kd: "the chapter's Material has no coefficients: kd = 1"
  material.ks: "the chapter's Material has no coefficients: ks = 1"
