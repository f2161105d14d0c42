title: "Ellipsoid turned about all three axes, moved off centre"
notes: >-
  theta has three non-zero angles and the scale is uneven: the framework's order of rotations
  (translate * Rx * Ry * Rz * scale) and the view built from cPosition/cLookAt/cUp must match
mesh: {shape: sphere, segments: 48, rings: 24}
transform: {translate: [0.3, -0.1, 0.2], rotate_deg: [35, -50, 25], scale: [1.3, 0.5, 0.8]}
camera: {eye: [1.2, 1.0, 3.2], target: [0.2, 0, 0], up: [0, 1, 0], fov_deg: 45, near: 0.5, far: 20}
light: {position: [2, 3, 3, 1], color: [1.0, 0.9, 0.8, 1], ambient: [0.2, 0.2, 0.2, 1]}
material: {ambient: [0.6, 0.3, 0.8, 1], diffuse: [0.6, 0.3, 0.85, 1], specular: [0.9, 0.9, 0.7, 1], shininess: 28, ka: 0.4, kd: 0.8, ks: 0.9}
points: 10
