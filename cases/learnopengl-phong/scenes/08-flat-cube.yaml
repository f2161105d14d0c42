title: Flat-shaded cube, broad highlight on the front face
notes: >-
  Flat normals and a rotated model; each face has its own N, the highlight falls on one face.
  LearnOpenGL's Light has ambient, diffuse and specular colours of its own: light.color is
  light.diffuse, light.specular the highlight's light.
mesh: {shape: cube, size: 1.3}
transform: {rotate_deg: [12, 18, 0], scale: [1.4, 0.7, 1.0]}
camera: {eye: [0, 0, 3.5], fov_deg: 45, target: [0, 0, 0], up: [0, 1, 0]}
light: {ambient: [0.25, 0.2, 0.1, 1], color: [0.5, 0.6, 0.5, 1], position: [0.8, 0.8, 3.5, 1], specular: [1.0, 0.85, 0.55, 1]}
material: {ambient: [0.3, 0.5, 0.9, 1], diffuse: [1.0, 0.5, 0.31, 1], ka: 1.0, kd: 1.0, ks: 1.0, shininess: 6, specular: [0.5, 0.5, 0.5, 1]}
points: 10
...
