title: Camera up and to the left, light to the right, object moved
notes: >-
  view and model matrices far from identity and the light off the eye axis: catches a light
  left in world space, a light moved by the model matrix, and vectors mixed across spaces
mesh: {shape: sphere, segments: 48, rings: 24}
transform: {translate: [0.4, -0.2, -0.5], rotate_deg: [0, 40, 0]}
camera: {eye: [-2.2, 1.6, 2.4], target: [0.4, -0.2, -0.5], up: [0, 1, 0], fov_deg: 40}
light: {position: [3, 1, 0.5, 1], color: [0.9, 0.95, 1.0, 1], ambient: [0.1, 0.15, 0.25, 1]}
material: {ambient: [0.1, 0.3, 0.9, 1], diffuse: [0.2, 0.4, 0.9, 1], specular: [0.9, 0.75, 0.4, 1], shininess: 24, ka: 0.6, kd: 0.8, ks: 0.9}
points: 10
