title: A floor with the point lights just above it
notes: >-
  Close lights make attenuation and each light's position plain: pools of light in four colours,
  with highlights, and the flashlight's cone on the floor as an ellipse.
mesh: {shape: plane, size: 3.0, subdivisions: 4}
transform: {rotate_deg: [-70, 0, 0]}
camera: {eye: [0, 0.4, 3.0], target: [0, -0.2, 0]}
lights:
  - {kind: directional, direction: [0.2, -1.0, -0.3], ambient: [0.04, 0.04, 0.04], color: [0.15, 0.15, 0.15], specular: [0.2, 0.2, 0.2]}
  - {position: [-0.8, 0.3, 0.6, 1], ambient: [0.04, 0.02, 0.02], color: [0.9, 0.35, 0.3], specular: [1.0, 0.5, 0.4], attenuation: [1, 0.7, 1.8]}
  - {position: [0.8, 0.3, 0.6, 1], ambient: [0.02, 0.02, 0.04], color: [0.3, 0.4, 0.9], specular: [0.4, 0.5, 1.0], attenuation: [1, 0.7, 1.8]}
  - {position: [-0.6, 0.3, -0.6, 1], ambient: [0.02, 0.04, 0.02], color: [0.3, 0.85, 0.35], specular: [0.4, 1.0, 0.5], attenuation: [1, 0.7, 1.8]}
  - {position: [0.6, 0.3, -0.6, 1], ambient: [0.03, 0.03, 0.03], color: [0.8, 0.8, 0.4], specular: [0.9, 0.9, 0.5], attenuation: [1, 0.7, 1.8]}
  - {kind: spot, position: [0, 0.4, 3.0, 1], direction: [0, -0.35, -1], cutoff_deg: 9, outer_cutoff_deg: 13, ambient: [0, 0, 0], color: [0.5, 0.5, 0.5], specular: [0.6, 0.6, 0.6], attenuation: [1, 0.09, 0.032]}
material: {ambient: [0.7, 0.7, 0.7, 1], diffuse: [0.7, 0.7, 0.7, 1], specular: [0.8, 0.8, 0.8, 1], shininess: 64, ka: 1.0, kd: 1.0, ks: 1.0}
points: 10
