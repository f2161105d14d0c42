title: "Sphere with averaged normals, light-blue light to the left"
notes: >-
  a light colour with channels between 0 and 1: a light colour applied twice shows
size: [256, 256]
mesh: {shape: sphere, radius: 0.5, segments: 50, rings: 50}
matrices:   # the skeleton's, hard-coded in its vertex shader (column-major)
  model: [1, 0, 0, 0,  0, 1, 0, 0,  0, 0, 1, 0,  0, 0, -3, 1]
  view: [1, 0, 0, 0,  0, 1, 0, 0,  0, 0, 1, 0,  0, 0, 0, 1]
  proj: [1, 0, 0, 0,  0, 1, 0, 0,  0, 0, 0.11, 0,  0, 0, 0, 1]
background: [1, 1, 1]
light: {position: [-2, 1.5, 1, 1], color: [0.5, 0.8, 1, 1], ambient: [0, 0, 0, 1]}
material: {diffuse: [0.9, 0.9, 0.6, 1], kd: 1}
points: 10
