title: "Sphere, light at the eye, very sharp highlight"
notes: >-
  exponent 100 with the highlight in the middle; a missing or Blinn-shaped highlight shows
size: [256, 256]
mesh: {shape: sphere, radius: 0.5, segments: 50, rings: 50}
matrices:   # the skeleton's, hard-coded in its vertex shader (column-major)
  model: [1, 0, 0, 0,  0, 1, 0, 0,  0, 0, 1, 0,  0, 0, -3, 1]
  view: [1, 0, 0, 0,  0, 1, 0, 0,  0, 0, 1, 0,  0, 0, 0, 1]
  proj: [1, 0, 0, 0,  0, 1, 0, 0,  0, 0, 0.11, 0,  0, 0, 0, 1]
background: [1, 1, 1]
light: {position: [0.4, 0.3, 1, 1], color: [0.8, 1, 0.8, 1], ambient: [0, 0, 0, 1]}
material: {diffuse: [0.9, 0.5, 0.1, 1], specular: [1, 1, 1, 1], shininess: 100, ka: 0, kd: 1, ks: 1}
points: 10
