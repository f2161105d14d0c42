title: "Flat cube turned about all three axes, camera tilted"
notes: >-
  each face shows the rotation order plainly; the camera's up vector is tilted, so cUp matters
mesh: {shape: cube, size: 1.2}
transform: {rotate_deg: [20, 35, -40]}
camera: {eye: [-1.5, 1.5, 3.0], target: [0, 0, 0], up: [0.2, 1, 0], fov_deg: 40}
light: {position: [-1, 2.5, 3, 1], color: [0.9, 1.0, 0.9, 1], ambient: [0.25, 0.25, 0.25, 1]}
material: {ambient: [0.9, 0.5, 0.2, 1], diffuse: [0.9, 0.5, 0.2, 1], specular: [1, 1, 1, 1], shininess: 10, ka: 0.4, kd: 0.7, ks: 0.8}
points: 10
