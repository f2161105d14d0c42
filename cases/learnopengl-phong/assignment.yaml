id: learnopengl-phong
title: "Phong lighting in world space with Material and Light structs (LearnOpenGL, Materials)"
model: phong
# LearnOpenGL's lighting chapters (docs/textbooks.md): model/view/projection, lighting in world
# space with FragPos = vec3(model * vec4(aPos, 1.0)) and
# Normal = mat3(transpose(inverse(model))) * aNormal, the eye position sent as viewPos, and the
# Materials chapter's `uniform Material material;` and `uniform Light light;` with
# ambient/diffuse/specular colours of their own (no ka, kd, ks: the scenes set them to 1).
lighting_space: world
files:
  vertex: [shader.vs, materials.vs, lighting.vs, vertex.vs, phong.vert, shader.vert]
  fragment: [shader.fs, materials.fs, lighting.fs, fragment.fs, phong.frag, shader.frag]
variants:
  clamp_diffuse: [true]             # the tutorial: max(dot(norm, lightDir), 0.0)
  gate_specular: [false, true]      # the tutorial does not gate the highlight
  normal_matrix: [inverse_transpose]   # the tutorial explains why mat3(model) is wrong under scale
scenes: "scenes/*.yaml"
tolerance: {abs: 4, unit: u8}
credit: {full: 0.99, zero: 0.80, term_weight: 0.5}
passing_score: 0.8
term_checks: true
fixed:
  material.ka: "the tutorial's Material has no coefficients: ka = 1"
  material.kd: "the tutorial's Material has no coefficients: kd = 1"
  material.ks: "the tutorial's Material has no coefficients: ks = 1"
  light.attenuation: "the Materials chapter has no attenuation (that comes with light casters)"
