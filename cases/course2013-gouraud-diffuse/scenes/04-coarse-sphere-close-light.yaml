title: "Coarse sphere (12 x 8), close light"
notes: >-
  large triangles and a close light: per-fragment lighting differs plainly from per-vertex
size: [256, 256]
mesh: {shape: sphere, radius: 0.5, segments: 12, rings: 8}
matrices:   # the skeleton's, hard-coded in its vertex shader (column-major)
  model: [1, 0, 0, 0,  0, 1, 0, 0,  0, 0, 1, 0,  0, 0, -3, 1]
  view: [1, 0, 0, 0,  0, 1, 0, 0,  0, 0, 1, 0,  0, 0, 0, 1]
  proj: [1, 0, 0, 0,  0, 1, 0, 0,  0, 0, 0.11, 0,  0, 0, 0, 1]
background: [1, 1, 1]
light: {position: [0.3, 0.5, -1.8, 1], color: [1, 0.9, 0.8, 1], ambient: [0, 0, 0, 1]}
material: {diffuse: [0.95, 0.7, 0.2, 1], kd: 1}
points: 10
