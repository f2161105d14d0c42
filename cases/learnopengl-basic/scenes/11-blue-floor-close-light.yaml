title: A blue floor under a warm light close above it
notes: >-
  A flat floor and a close light give a wide highlight in the light's colour times the object's:
  catches a highlight in the light's colour alone, or in white, or left out.
mesh: {shape: plane, size: 3.0, subdivisions: 4}
transform: {rotate_deg: [-60, 10, 0]}
camera: {eye: [0, 0.2, 2.6], target: [0, -0.1, 0]}
light: {position: [-0.2, 0.3, 0.9, 1], color: [1.0, 0.8, 0.55, 1], ambient: [1.0, 0.8, 0.55, 1], specular: [1.0, 0.8, 0.55, 1]}
material: {ambient: [0.25, 0.45, 0.95, 1], diffuse: [0.25, 0.45, 0.95, 1], specular: [0.25, 0.45, 0.95, 1], shininess: 32, ka: 0.1, kd: 1.0, ks: 0.5}
points: 10
