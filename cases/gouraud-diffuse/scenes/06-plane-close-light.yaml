title: Plane facing the viewer, light very close
notes: L varies strongly across a 4x4 grid; per-fragment lighting or a light used as a direction shows
mesh: {shape: plane, size: 1.6, subdivisions: 2}
camera: identity
light: {position: [0.2, 0.3, 0.35, 1], color: [1, 1, 1, 1]}
material: {diffuse: [0.9, 0.9, 0.9, 1], kd: 1.0}
points: 10
