title: Flat-shaded cube, broad highlight on the front face
notes: "flat normals and a rotated model; each face has its own N, the highlight falls on one face"
mesh: {shape: cube, size: 1.3}
transform: {rotate_deg: [12, 18, 0], scale: [1.4, 0.7, 1.0]}
camera: {eye: [0, 0, 3.5], target: [0, 0, 0], up: [0, 1, 0], fov_deg: 45}
light: {position: [0.8, 0.8, 3.5, 1], color: [0.85, 1.0, 0.85, 1], ambient: [0.25, 0.2, 0.1, 1]}
material: {ambient: [0.3, 0.5, 0.9, 1], diffuse: [0.9, 0.5, 0.2, 1], specular: [0.95, 0.85, 0.55, 1], shininess: 6, ka: 0.4, kd: 0.7, ks: 0.9}
points: 10
