title: Smooth sphere, light upper right in front
notes: >-
  The basic case; the highlight sits where R points at the eye. LearnOpenGL's Light has ambient,
  diffuse and specular colours of its own: light.color is light.diffuse, light.specular the
  highlight's light.
mesh: {rings: 24, segments: 48, shape: sphere}
camera: {eye: [0, 0, 3], fov_deg: 45, target: [0, 0, 0], up: [0, 1, 0]}
light: {ambient: [0.2, 0.2, 0.2, 1], color: [0.6, 0.55, 0.45, 1], position: [2, 2, 3, 1], specular: [1.0, 1.0, 0.9, 1]}
material: {ambient: [1.0, 0.5, 0.31, 1], diffuse: [1.0, 0.5, 0.31, 1], ka: 1.0, kd: 1.0, ks: 1.0, shininess: 32, specular: [0.5, 0.5, 0.5, 1]}
points: 10
...
