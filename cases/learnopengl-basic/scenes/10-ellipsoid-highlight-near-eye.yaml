title: A stretched ellipsoid, light and eye close together
notes: >-
  A large highlight on an unevenly scaled surface: catches the highlight left out, normals by
  the model matrix, and a view vector from the origin.
mesh: {shape: sphere, segments: 48, rings: 24}
transform: {rotate_deg: [20, -25, 0], scale: [0.8, 1.4, 0.9]}
camera: {eye: [0.3, 0.2, 2.8]}
light: {position: [0.8, 0.6, 2.6, 1], color: [0.95, 1.0, 1.0, 1], ambient: [0.95, 1.0, 1.0, 1], specular: [0.95, 1.0, 1.0, 1]}
material: {ambient: [0.55, 0.8, 0.95, 1], diffuse: [0.55, 0.8, 0.95, 1], specular: [0.55, 0.8, 0.95, 1], shininess: 32, ka: 0.1, kd: 1.0, ks: 0.5}
points: 10
