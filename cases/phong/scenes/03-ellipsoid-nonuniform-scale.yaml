title: Ellipsoid (non-uniform scale), tilted
notes: >-
  normals need the inverse transpose here: catches normals not transformed and, where an
  assignment does not accept it, the model-view matrix used for normals
mesh: {shape: sphere, segments: 48, rings: 24}
transform: {rotate_deg: [0, 0, 35], scale: [1.5, 0.55, 0.9]}
camera: {eye: [0, 0.4, 3.2], target: [0, 0, 0], up: [0, 1, 0], fov_deg: 45}
light: {position: [-1.5, 2.5, 2.5, 1], color: [0.85, 1.0, 0.6, 1], ambient: [0.2, 0.2, 0.2, 1]}
material: {ambient: [0.8, 0.3, 0.6, 1], diffuse: [0.2, 0.75, 0.25, 1], specular: [0.7, 0.9, 0.6, 1], shininess: 40, ka: 0.4, kd: 0.8, ks: 0.8}
points: 10
