title: Faceted icosphere, stretched, each light's highlight in another colour than its diffuse light
notes: >-
  Each light's specular colour differs from its diffuse colour, and the specular map from the
  diffuse map: catches a highlight with the diffuse light or the diffuse map, and a light's
  ambient taken for its diffuse colour.
mesh: {shape: icosphere, subdivisions: 2, smooth: false}
transform: {rotate_deg: [10, 20, 0], scale: [1.25, 0.8, 1.0]}
camera: {eye: [0.2, 0.2, 3.0], target: [0, 0, 0]}
lights:
  - {kind: directional, direction: [0.3, -0.8, -0.5], ambient: [0.06, 0.04, 0.04], color: [0.35, 0.25, 0.2], specular: [0.2, 0.4, 0.6]}
  - {position: [1.8, 1.2, 1.6, 1], ambient: [0.05, 0.05, 0.08], color: [0.6, 0.3, 0.1], specular: [0.3, 0.6, 1.0], attenuation: [1, 0.09, 0.032]}
  - {position: [-1.8, 1.0, 1.6, 1], ambient: [0.08, 0.05, 0.05], color: [0.1, 0.3, 0.6], specular: [1.0, 0.6, 0.3], attenuation: [1, 0.09, 0.032]}
  - {position: [0.0, -2.0, 1.8, 1], ambient: [0.05, 0.08, 0.05], color: [0.3, 0.6, 0.2], specular: [0.9, 0.3, 0.9], attenuation: [1, 0.09, 0.032]}
  - {position: [0.0, 0.5, -2.5, 1], ambient: [0.03, 0.03, 0.03], color: [0.4, 0.4, 0.4], specular: [0.6, 0.6, 0.3], attenuation: [1, 0.09, 0.032]}
  - {kind: spot, position: [0.2, 0.2, 3.0, 1], direction: [-0.05, -0.05, -1], cutoff_deg: 11, outer_cutoff_deg: 14, ambient: [0.02, 0.02, 0.02], color: [0.35, 0.35, 0.35], specular: [0.9, 0.9, 0.4], attenuation: [1, 0.09, 0.032]}
material: {ambient: [0.9, 0.8, 0.6, 1], diffuse: [0.9, 0.8, 0.6, 1], specular: [0.4, 0.7, 0.9, 1], shininess: 20, ka: 1.0, kd: 1.0, ks: 1.0}
points: 10
