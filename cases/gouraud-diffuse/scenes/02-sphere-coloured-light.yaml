title: Sphere, cyan light from the lower right
notes: the light colour multiplies the diffuse colour channel by channel
mesh: {shape: sphere, radius: 0.7, segments: 48, rings: 24}
camera: identity
light: {position: [2.0, -1.0, -1.0, 1], color: [0.3, 0.9, 1.0, 1]}
material: {diffuse: [0.9, 0.9, 0.6, 1], kd: 1.0}
points: 10
