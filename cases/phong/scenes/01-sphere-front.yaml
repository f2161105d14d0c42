title: Smooth sphere, light upper right in front
notes: the basic case; the highlight sits where R points at the eye
mesh: {shape: sphere, segments: 48, rings: 24}
camera: {eye: [0, 0, 3], target: [0, 0, 0], up: [0, 1, 0], fov_deg: 45}
light: {position: [2, 2, 3, 1], color: [1.0, 0.9, 0.7, 1], ambient: [0.2, 0.2, 0.2, 1]}
material: {ambient: [1, 0, 0, 1], diffuse: [0.89, 0, 0, 1], specular: [1, 1, 1, 1], shininess: 32, ka: 0.5, kd: 0.7, ks: 1.0}
points: 10
