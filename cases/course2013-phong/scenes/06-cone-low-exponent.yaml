title: "Cone, pink light from above left, exponent 5"
notes: >-
  a broad highlight and an exponent far from the others: a hard-coded exponent shows
size: [256, 256]
mesh: {shape: cone, radius: 0.5, height: 1, segments: 40}
matrices:   # the skeleton's, hard-coded in its vertex shader (column-major)
  model: [1, 0, 0, 0,  0, 1, 0, 0,  0, 0, 1, 0,  0, 0, -3, 1]
  view: [1, 0, 0, 0,  0, 1, 0, 0,  0, 0, 1, 0,  0, 0, 0, 1]
  proj: [1, 0, 0, 0,  0, 1, 0, 0,  0, 0, 0.11, 0,  0, 0, 0, 1]
background: [1, 1, 1]
light: {position: [-1, 3, 2, 1], color: [1, 0.6, 0.6, 1], ambient: [0, 0, 0, 1]}
material: {diffuse: [0.5, 0.5, 0.9, 1], specular: [1, 1, 0.6, 1], shininess: 5, ka: 0, kd: 1, ks: 1}
points: 10
