title: Coarse icosphere, sharp highlight inside one triangle
notes: >-
  80 triangles and a high exponent: lighting per vertex (Gouraud) loses the highlight, and an
  interpolated normal that is not renormalised visibly darkens the triangle centres. LearnOpenGL's
  Light has ambient, diffuse and specular colours of its own: light.color is light.diffuse,
  light.specular the highlight's light.
size: [256, 256]
mesh: {shape: icosphere, smooth: true, subdivisions: 1}
camera: {eye: [0, 0, 3], fov_deg: 45, target: [0, 0, 0], up: [0, 1, 0]}
light: {ambient: [0.2, 0.2, 0.2, 1], color: [0.5, 0.6, 0.65, 1], position: [1.2, 1.0, 3, 1], specular: [0.8, 0.75, 1.0, 1]}
material: {ambient: [0.9, 0.6, 0.1, 1], diffuse: [0.9, 0.55, 0.1, 1], ka: 1.0, kd: 1.0, ks: 1.0, shininess: 100, specular: [0.8, 0.7, 1.0, 1]}
points: 10
...
