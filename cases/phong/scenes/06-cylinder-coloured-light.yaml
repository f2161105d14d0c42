title: Cylinder under a yellow light, blue-grey specular
notes: >-
  light colour and specular colour are not white: catches a specular term without the light
  colour, a light colour applied twice, and a hard-coded white highlight
mesh: {shape: cylinder, radius: 0.7, height: 1.6, segments: 48}
transform: {rotate_deg: [-20, -30, 0]}
camera: {eye: [0, 0.5, 3.4], target: [0, 0, 0], up: [0, 1, 0], fov_deg: 45}
light: {position: [-0.5, 1.0, 3.5, 1], color: [1.0, 0.85, 0.35, 1], ambient: [0.2, 0.2, 0.25, 1]}
material: {ambient: [0.3, 0.5, 0.9, 1], diffuse: [0.35, 0.55, 0.95, 1], specular: [0.6, 0.8, 1.0, 1], shininess: 12, ka: 0.5, kd: 0.7, ks: 1.0}
points: 10
