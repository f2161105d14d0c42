title: A floor with the light just above it
notes: >-
  A close light: the diffuse pool and the highlight shift with a light or view vector taken from the wrong point.
mesh: {shape: plane, size: 3.0, subdivisions: 4}
transform: {rotate_deg: [-70, 0, 0]}
camera: {eye: [0, 0.4, 3.0], target: [0, -0.2, 0]}
light: {position: [0.3, 0.5, 0.6, 1], color: [1.0, 0.85, 0.6, 1], ambient: [1.0, 0.85, 0.6, 1], specular: [1.0, 0.85, 0.6, 1]}
material: {ambient: [0.6, 0.75, 0.5, 1], diffuse: [0.6, 0.75, 0.5, 1], specular: [0.6, 0.75, 0.5, 1], shininess: 32, ka: 0.1, kd: 1.0, ks: 0.5}
points: 10
