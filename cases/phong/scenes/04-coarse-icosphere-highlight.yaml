title: Coarse icosphere, sharp highlight inside one triangle
notes: >-
  80 triangles and a high exponent: lighting per vertex (Gouraud) loses the highlight, and an
  interpolated normal that is not renormalised visibly darkens the triangle centres
size: [256, 256]
mesh: {shape: icosphere, subdivisions: 1, smooth: true}
camera: {eye: [0, 0, 3], target: [0, 0, 0], up: [0, 1, 0], fov_deg: 45}
light: {position: [1.2, 1.0, 3, 1], color: [0.75, 0.9, 1.0, 1], ambient: [0.2, 0.2, 0.2, 1]}
material: {ambient: [0.9, 0.6, 0.1, 1], diffuse: [0.9, 0.55, 0.1, 1], specular: [0.85, 0.7, 1.0, 1], shininess: 100, ka: 0.4, kd: 0.8, ks: 1.0}
points: 10
