title: Coarse icosphere, close light
notes: 80 triangles and a close light; lighting per fragment instead of per vertex shows here
mesh: {shape: icosphere, radius: 0.8, subdivisions: 1, smooth: true}
camera: identity
light: {position: [0.3, 0.4, -1.1, 1], color: [1, 1, 1, 1]}
material: {diffuse: [0.95, 0.7, 0.2, 1], kd: 1.0}
points: 10
