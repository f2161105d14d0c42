title: "Cylinder under a light-blue light, tinted specular"
notes: >-
  light colour and specular colour not white: a specular term without the light colour, a light colour applied twice and a hard-coded white highlight show
size: [256, 256]
mesh: {shape: cylinder, radius: 0.5, height: 1, segments: 40}
matrices:   # the skeleton's, hard-coded in its vertex shader (column-major)
  model: [1, 0, 0, 0,  0, 1, 0, 0,  0, 0, 1, 0,  0, 0, -3, 1]
  view: [1, 0, 0, 0,  0, 1, 0, 0,  0, 0, 1, 0,  0, 0, 0, 1]
  proj: [1, 0, 0, 0,  0, 1, 0, 0,  0, 0, 0.11, 0,  0, 0, 0, 1]
background: [1, 1, 1]
light: {position: [3, 1, 1, 1], color: [0.5, 0.8, 1, 1], ambient: [0, 0, 0, 1]}
material: {diffuse: [0.8, 0.7, 0.3, 1], specular: [0.6, 0.8, 1, 1], shininess: 20, ka: 0, kd: 1, ks: 1}
points: 10
