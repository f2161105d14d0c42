title: Cylinder, light to the left
mesh: {shape: cylinder, radius: 0.5, height: 1.2, segments: 48}
camera: identity
light: {position: [-2.0, 0.5, -1.5, 1], color: [1, 0.9, 0.8, 1]}
material: {diffuse: [0.8, 0.6, 0.9, 1], kd: 1.0}
points: 10
