id: angel-phong
title: "Blinn-Phong shading per fragment, Angel and Shreiner's set-up"
model: phong
# Angel and Shreiner, "Interactive Computer Graphics" (docs/textbooks.md): the application
# multiplies light and material into AmbientProduct, DiffuseProduct and SpecularProduct, sends
# LightPosition in eye coordinates, and the shaders use the halfway vector H = normalize(L + E).
# Desktop GLSL and WebGL (#version 300 es, or ES 1.00 with precision qualifiers) both grade; the
# WebGL editions send normals as vec4(n, 0).
specular_model: blinn
light_space: eye
normal_w: 0
files:
  vertex: [vshader.glsl, vertex.glsl, vertex-shader.glsl, phong.vert, shader.vert]
  fragment: [fshader.glsl, fragment.glsl, fragment-shader.glsl, phong.frag, shader.frag]
variants:
  clamp_diffuse: [true]             # the book: Kd = max(dot(L, N), 0.0)
  gate_specular: [true, false]      # the book zeroes the highlight where dot(L, N) < 0
  normal_matrix: [model_view, inverse_transpose]   # ModelView * vec4(vNormal, 0) early, normalMatrix later
# The lecture assignment's scenes (coloured highlights and ambient light, a light behind the
# surface, non-uniform scale, a coarse mesh with a highlight inside one triangle) and a close-up.
scenes: ["../phong/scenes/*.yaml", "scenes/*.yaml"]
tolerance: {abs: 4, unit: u8}
credit: {full: 0.99, zero: 0.80, term_weight: 0.5}
passing_score: 0.8
term_checks: true
fixed:
  light.attenuation: "the book's shaders have no distance attenuation"
