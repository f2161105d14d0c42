title: Sphere in clip space, light upper left
mesh: {shape: sphere, radius: 0.8, segments: 48, rings: 24}
camera: identity
light: {position: [-1.5, 1.5, -2.0, 1], color: [1, 1, 1, 1]}
material: {diffuse: [0.89, 0.1, 0.1, 1], kd: 1.0}
points: 10
