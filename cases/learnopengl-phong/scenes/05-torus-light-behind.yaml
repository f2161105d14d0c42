title: Torus, light low and behind, ambient on
notes: >-
  Much of the visible surface faces away from the light: with ambient on, the dark side shows
  ambient multiplied by N.L, a missing ambient term and the direction of the light vector.
  LearnOpenGL's Light has ambient, diffuse and specular colours of its own: light.color is
  light.diffuse, light.specular the highlight's light.
mesh: {minor_radius: 0.32, radius: 0.8, rings: 24, segments: 48, shape: torus}
transform: {rotate_deg: [60, 0, 15], scale: [1.2, 1.0, 0.7]}
camera: {eye: [0, 0, 3.2], fov_deg: 45, target: [0, 0, 0], up: [0, 1, 0]}
light: {ambient: [0.3, 0.3, 0.3, 1], color: [0.7, 0.55, 0.6, 1], position: [1.5, -1.0, -2.0, 1], specular: [1.0, 0.9, 0.6, 1]}
material: {ambient: [0.7, 0.25, 0.55, 1], diffuse: [0.8, 0.2, 0.6, 1], ka: 1.0, kd: 1.0, ks: 1.0, shininess: 16, specular: [0.9, 0.6, 0.7, 1]}
points: 10
...
