id: angel-gouraud
title: "Blinn-Phong shading per vertex (Gouraud), Angel and Shreiner's set-up"
model: gouraud
# Angel and Shreiner's per-vertex shader (docs/textbooks.md): the products, LightPosition in
# eye coordinates, H = normalize(L + E), the colour interpolated by the rasteriser.
specular_model: blinn
light_space: eye
normal_w: 0
files:
  vertex: [vshader.glsl, vertex.glsl, vertex-shader.glsl, gouraud.vert, shader.vert]
  fragment: [fshader.glsl, fragment.glsl, fragment-shader.glsl, gouraud.frag, shader.frag]
variants:
  clamp_diffuse: [true]
  gate_specular: [true, false]
  normal_matrix: [model_view, inverse_transpose]
scenes: ["../phong/scenes/*.yaml", "../angel-phong/scenes/*.yaml"]
tolerance: {abs: 4, unit: u8}
credit: {full: 0.99, zero: 0.80, term_weight: 0.5}
passing_score: 0.8
term_checks: true
fixed:
  light.attenuation: "the book's shaders have no distance attenuation"
