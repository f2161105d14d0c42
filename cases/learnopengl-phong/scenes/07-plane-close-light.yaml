title: Tilted plane, light close above it, low exponent
notes: >-
  A flat surface lit from close by: L and V vary across it, so a light treated as a direction (w
  ignored), a vertex-only computation or a single sign flip in reflect all show; exponent 8
  differs from the others, so an ignored or hard-coded shininess shows too. LearnOpenGL's Light
  has ambient, diffuse and specular colours of its own: light.color is light.diffuse,
  light.specular the highlight's light.
mesh: {shape: plane, size: 2.4, subdivisions: 2}
transform: {rotate_deg: [-60, 0, 0]}
camera: {eye: [0, 1.0, 3.0], fov_deg: 50, target: [0, 0, 0], up: [0, 1, 0]}
light: {ambient: [0.15, 0.15, 0.15, 1], color: [0.6, 0.58, 0.45, 1], position: [0.3, 0.8, 0.4, 1], specular: [1.0, 0.9, 0.8, 1]}
material: {ambient: [0.9, 0.9, 0.9, 1], diffuse: [0.7, 0.7, 0.75, 1], ka: 1.0, kd: 1.0, ks: 1.0, shininess: 8, specular: [0.5, 0.7, 0.9, 1]}
points: 10
...
