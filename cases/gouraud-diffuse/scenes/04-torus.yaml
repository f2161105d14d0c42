title: Torus, light from above
mesh: {shape: torus, radius: 0.55, minor_radius: 0.25, segments: 48, rings: 24}
camera: identity
light: {position: [0.0, 2.0, -1.0, 1], color: [1, 1, 1, 1]}
material: {diffuse: [0.4, 0.8, 0.3, 1], kd: 1.0}
points: 10
