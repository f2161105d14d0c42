title: Coarse icosphere with a point light close to its surface
notes: >-
  80 triangles and a point light just above the surface: the light vector turns a lot across each
  triangle, so normalising it per vertex and interpolating the unit vectors (exact only for the
  book's directional light) shows, per fragment as well as per vertex.
mesh: {shape: icosphere, subdivisions: 1, smooth: true}
camera: {eye: [0, 0, 3], target: [0, 0, 0], up: [0, 1, 0], fov_deg: 45}
light: {position: [0.35, 0.45, 1.25, 1], color: [1.0, 0.95, 0.85, 1], ambient: [0.15, 0.15, 0.2, 1]}
material: {ambient: [0.6, 0.2, 0.8, 1], diffuse: [0.2, 0.6, 0.9, 1], specular: [0.9, 0.9, 0.7, 1], shininess: 20, ka: 0.4, kd: 0.8, ks: 0.7}
points: 10
