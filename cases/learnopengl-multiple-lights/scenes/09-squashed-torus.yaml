title: A squashed, coarse torus lit from the front
notes: >-
  Scaled much more along x than along y, and coarse: normals by the model matrix itself tilt
  towards the long axis, and normals left short between vertices dim the light.
mesh: {shape: torus, radius: 0.75, minor_radius: 0.35, segments: 20, rings: 10}
transform: {rotate_deg: [50, 0, 0], scale: [1.5, 0.55, 1.0]}
camera: {eye: [0, 0.3, 3.4], target: [0, 0, 0]}
lights:
  - {kind: directional, direction: [0.3, -0.6, -0.7], ambient: [0.05, 0.05, 0.05], color: [0.4, 0.4, 0.35], specular: [0.6, 0.6, 0.55]}
  - {position: [1.8, 1.4, 1.8, 1], ambient: [0.02, 0.02, 0.02], color: [0.7, 0.55, 0.4], specular: [1.0, 0.9, 0.7], attenuation: [1, 0.09, 0.032]}
  - {position: [-1.8, 1.0, 1.8, 1], ambient: [0.02, 0.02, 0.02], color: [0.4, 0.5, 0.75], specular: [0.7, 0.8, 1.0], attenuation: [1, 0.09, 0.032]}
  - {position: [0.0, -2.0, 1.0, 1], ambient: [0.02, 0.02, 0.02], color: [0.3, 0.6, 0.3], specular: [0.5, 0.9, 0.5], attenuation: [1, 0.09, 0.032]}
  - {position: [0.0, 2.5, -1.0, 1], ambient: [0.02, 0.02, 0.02], color: [0.3, 0.3, 0.3], specular: [0.4, 0.4, 0.4], attenuation: [1, 0.09, 0.032]}
  - {kind: spot, position: [0, 0.3, 3.4, 1], direction: [0.15, -0.1, -1], cutoff_deg: 9, outer_cutoff_deg: 13, ambient: [0, 0, 0], color: [0.45, 0.45, 0.45], specular: [0.7, 0.7, 0.7], attenuation: [1, 0.09, 0.032]}
material: {ambient: [0.45, 0.7, 0.75, 1], diffuse: [0.45, 0.7, 0.75, 1], specular: [0.75, 0.75, 0.75, 1], shininess: 28, ka: 1.0, kd: 1.0, ks: 1.0}
points: 10
