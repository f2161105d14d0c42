title: Smooth sphere under the sun, four coloured point lights and the flashlight
notes: >-
  Every light shows: the directional light from above, the four point lights from four sides in
  colours of their own (a light read from the wrong array element lands on the wrong side), and the
  flashlight's disc in the middle with its soft edge.
mesh: {shape: sphere, segments: 48, rings: 24}
camera: {eye: [0, 0, 3], target: [0, 0, 0]}
lights:
  - {kind: directional, direction: [-0.2, -1.0, -0.3], ambient: [0.05, 0.05, 0.05], color: [0.3, 0.3, 0.3], specular: [0.4, 0.4, 0.4]}
  - {position: [1.6, 1.0, 1.8, 1], ambient: [0.05, 0.04, 0.03], color: [0.7, 0.45, 0.25], specular: [0.9, 0.7, 0.5], attenuation: [1, 0.09, 0.032]}
  - {position: [-2.0, 0.4, 1.2, 1], ambient: [0.02, 0.03, 0.06], color: [0.2, 0.35, 0.8], specular: [0.5, 0.6, 1.0], attenuation: [1, 0.09, 0.032]}
  - {position: [0.2, -2.2, 1.4, 1], ambient: [0.02, 0.05, 0.02], color: [0.25, 0.7, 0.3], specular: [0.5, 0.9, 0.5], attenuation: [1, 0.09, 0.032]}
  - {position: [0.6, 2.4, -0.8, 1], ambient: [0.04, 0.04, 0.04], color: [0.6, 0.6, 0.6], specular: [0.8, 0.8, 0.8], attenuation: [1, 0.09, 0.032]}
  - {kind: spot, position: [0, 0, 3, 1], direction: [0, 0, -1], cutoff_deg: 12.5, outer_cutoff_deg: 17.5, ambient: [0, 0, 0], color: [0.6, 0.6, 0.55], specular: [0.8, 0.8, 0.8], attenuation: [1, 0.09, 0.032]}
material: {ambient: [0.8, 0.55, 0.3, 1], diffuse: [0.8, 0.55, 0.3, 1], specular: [0.6, 0.6, 0.6, 1], shininess: 32, ka: 1.0, kd: 1.0, ks: 1.0}
points: 10
