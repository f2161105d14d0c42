title: A squashed, coarse torus with the light beside the eye
notes: >-
  Scaled much more along x than along y, with broad highlights along the tube: normals by the
  model matrix itself tilt towards the long axis, and a missing highlight shows all along it.
mesh: {shape: torus, radius: 0.75, minor_radius: 0.35, segments: 20, rings: 10}
transform: {rotate_deg: [50, 0, 0], scale: [1.5, 0.55, 1.0]}
camera: {eye: [0, 0.3, 3.0]}
light: {position: [0.6, 0.8, 3.0, 1], color: [1.0, 1.0, 0.95, 1], ambient: [1.0, 1.0, 0.95, 1], specular: [1.0, 1.0, 0.95, 1]}
material: {ambient: [0.95, 0.85, 0.5, 1], diffuse: [0.95, 0.85, 0.5, 1], specular: [0.95, 0.85, 0.5, 1], shininess: 32, ka: 0.1, kd: 1.0, ks: 0.5}
points: 10
