title: A container-like cube, each face lit by another light
notes: >-
  Flat faces at three angles; the point lights are close, so their attenuation shows across each
  face, and the flashlight's edge crosses the front face.
mesh: {shape: cube, size: 1.4}
transform: {rotate_deg: [25, 35, 0]}
camera: {eye: [0, 0.3, 3.5], target: [0, 0, 0]}
lights:
  - {kind: directional, direction: [-0.3, -1.0, -0.4], ambient: [0.05, 0.05, 0.05], color: [0.3, 0.3, 0.3], specular: [0.4, 0.4, 0.4]}
  - {position: [1.4, 0.4, 1.4, 1], ambient: [0.05, 0.03, 0.02], color: [0.8, 0.5, 0.3], specular: [0.8, 0.6, 0.4], attenuation: [1, 0.35, 0.44]}
  - {position: [-1.4, 0.6, 1.2, 1], ambient: [0.02, 0.03, 0.05], color: [0.3, 0.45, 0.85], specular: [0.5, 0.6, 0.9], attenuation: [1, 0.35, 0.44]}
  - {position: [0.0, 1.6, 0.4, 1], ambient: [0.03, 0.05, 0.03], color: [0.35, 0.8, 0.35], specular: [0.5, 0.8, 0.5], attenuation: [1, 0.35, 0.44]}
  - {position: [0.0, -1.8, 1.0, 1], ambient: [0.03, 0.03, 0.03], color: [0.4, 0.4, 0.4], specular: [0.5, 0.5, 0.5], attenuation: [1, 0.35, 0.44]}
  - {kind: spot, position: [0, 0.3, 3.5, 1], direction: [0.05, -0.1, -1], cutoff_deg: 7, outer_cutoff_deg: 11, ambient: [0, 0, 0], color: [0.6, 0.6, 0.6], specular: [0.7, 0.7, 0.7], attenuation: [1, 0.09, 0.032]}
material: {ambient: [0.75, 0.6, 0.4, 1], diffuse: [0.75, 0.6, 0.4, 1], specular: [0.65, 0.65, 0.65, 1], shininess: 32, ka: 1.0, kd: 1.0, ks: 1.0}
points: 10
