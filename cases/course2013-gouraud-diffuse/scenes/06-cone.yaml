title: "Cone with per-face normals, light from above left"
size: [256, 256]
mesh: {shape: cone, radius: 0.5, height: 1, segments: 24, smooth: false}
matrices:   # the skeleton's, hard-coded in its vertex shader (column-major)
  model: [1, 0, 0, 0,  0, 1, 0, 0,  0, 0, 1, 0,  0, 0, -3, 1]
  view: [1, 0, 0, 0,  0, 1, 0, 0,  0, 0, 1, 0,  0, 0, 0, 1]
  proj: [1, 0, 0, 0,  0, 1, 0, 0,  0, 0, 0.11, 0,  0, 0, 0, 1]
background: [1, 1, 1]
light: {position: [-1, 3, 2, 1], color: [1, 1, 1, 1], ambient: [0, 0, 0, 1]}
material: {diffuse: [0.4, 0.8, 0.3, 1], kd: 1}
points: 10
