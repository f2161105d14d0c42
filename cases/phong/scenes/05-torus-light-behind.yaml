title: Torus, light low and behind, ambient on
notes: >-
  much of the visible surface faces away from the light: with ambient on, the dark side shows
  ambient multiplied by N.L, a missing ambient term and the direction of the light vector
mesh: {shape: torus, radius: 0.8, minor_radius: 0.32, segments: 48, rings: 24}
transform: {rotate_deg: [60, 0, 15]}
camera: {eye: [0, 0, 3.2], target: [0, 0, 0], up: [0, 1, 0], fov_deg: 45}
light: {position: [1.5, -1.0, -2.0, 1], color: [1.0, 0.8, 0.9, 1], ambient: [0.35, 0.35, 0.35, 1]}
material: {ambient: [0.8, 0.2, 0.6, 1], diffuse: [0.8, 0.2, 0.6, 1], specular: [1.0, 0.6, 0.7, 1], shininess: 16, ka: 0.6, kd: 0.8, ks: 0.8}
points: 10
