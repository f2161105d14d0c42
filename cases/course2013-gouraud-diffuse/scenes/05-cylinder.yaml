title: "Cylinder, light to the right"
size: [256, 256]
mesh: {shape: cylinder, radius: 0.5, height: 1, segments: 40}
matrices:   # the skeleton's, hard-coded in its vertex shader (column-major)
  model: [1, 0, 0, 0,  0, 1, 0, 0,  0, 0, 1, 0,  0, 0, -3, 1]
  view: [1, 0, 0, 0,  0, 1, 0, 0,  0, 0, 1, 0,  0, 0, 0, 1]
  proj: [1, 0, 0, 0,  0, 1, 0, 0,  0, 0, 0.11, 0,  0, 0, 0, 1]
background: [1, 1, 1]
light: {position: [3, 1, 1, 1], color: [1, 0.85, 0.6, 1], ambient: [0, 0, 0, 1]}
material: {diffuse: [0.8, 0.6, 0.9, 1], kd: 1}
points: 10
