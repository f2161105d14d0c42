title: Tilted plane, light close above it, low exponent
notes: >-
  a flat surface lit from close by: L and V vary across it, so a light treated as a direction
  (w ignored), a vertex-only computation or a single sign flip in reflect all show; exponent 8
  differs from the others, so an ignored or hard-coded shininess shows too
mesh: {shape: plane, size: 2.4, subdivisions: 2}
transform: {rotate_deg: [-60, 0, 0]}
camera: {eye: [0, 1.0, 3.0], target: [0, 0, 0], up: [0, 1, 0], fov_deg: 50}
light: {position: [0.3, 0.8, 0.4, 1], color: [1.0, 0.95, 0.75, 1], ambient: [0.15, 0.15, 0.15, 1]}
material: {ambient: [0.9, 0.9, 0.9, 1], diffuse: [0.7, 0.7, 0.75, 1], specular: [0.6, 0.85, 1.0, 1], shininess: 8, ka: 0.3, kd: 0.7, ks: 0.7}
points: 10
