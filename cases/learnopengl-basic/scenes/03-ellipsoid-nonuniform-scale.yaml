title: Ellipsoid (non-uniform scale), light from the side
notes: >-
  Only the inverse transpose of the model matrix keeps the normals right: catches Normal = aNormal and mat3(model) * aNormal.
mesh: {shape: sphere, segments: 48, rings: 24}
transform: {rotate_deg: [0, 0, 30], scale: [1.5, 0.6, 0.9]}
camera: {eye: [0, 0, 3.2]}
light: {position: [2.0, 1.5, 1.5, 1], color: [1.0, 0.9, 0.7, 1], ambient: [1.0, 0.9, 0.7, 1], specular: [1.0, 0.9, 0.7, 1]}
material: {ambient: [0.8, 0.6, 0.3, 1], diffuse: [0.8, 0.6, 0.3, 1], specular: [0.8, 0.6, 0.3, 1], shininess: 32, ka: 0.1, kd: 1.0, ks: 0.5}
points: 10
