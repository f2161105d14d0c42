id: angel-phong-reflect
title: "Phong shading per fragment with R·V, on Angel and Shreiner's set-up"
model: phong
# Angel and Shreiner's application (angel-phong, docs/textbooks.md: AmbientProduct,
# DiffuseProduct and SpecularProduct, LightPosition in eye coordinates, normals vec4(n, 0) in the
# WebGL editions) with the lecture's highlight: many courses on the book teach Phong's reflection
# vector, R = reflect(-L, N) and (R·V)^n, instead of the book's halfway vector, and do not zero the
# highlight where the light is behind the surface.
specular_model: phong
light_space: eye
normal_w: 0
files:
  vertex: [vshader.glsl, vertex.glsl, vertex-shader.glsl, phong.vert, shader.vert]
  fragment: [fshader.glsl, fragment.glsl, fragment-shader.glsl, phong.frag, shader.frag]
variants:
  clamp_diffuse: [true]             # the book: Kd = max(dot(L, N), 0.0)
  gate_specular: [false, true]      # ungated as the lecture's R·V code; the book's gating is accepted
  normal_matrix: [model_view, inverse_transpose]   # ModelView * vec4(vNormal, 0) early, normalMatrix later
scenes: ["../phong/scenes/*.yaml", "../angel-phong/scenes/*.yaml"]
tolerance: {abs: 4, unit: u8}
credit: {full: 0.99, zero: 0.80, term_weight: 0.5}
passing_score: 0.8
term_checks: true
fixed:
  light.attenuation: "the book's shaders have no distance attenuation"
