title: "Cube (front face), light close in front of it"
notes: >-
  a face of two triangles lit from close by: lighting per fragment, a light used as a direction and a light moved by the model matrix show
size: [256, 256]
mesh: {shape: cube, size: 1}
matrices:   # the skeleton's, hard-coded in its vertex shader (column-major)
  model: [1, 0, 0, 0,  0, 1, 0, 0,  0, 0, 1, 0,  0, 0, -3, 1]
  view: [1, 0, 0, 0,  0, 1, 0, 0,  0, 0, 1, 0,  0, 0, 0, 1]
  proj: [1, 0, 0, 0,  0, 1, 0, 0,  0, 0, 0.11, 0,  0, 0, 0, 1]
background: [1, 1, 1]
light: {position: [0.2, 0.3, -1.7, 1], color: [1, 1, 1, 1], ambient: [0, 0, 0, 1]}
material: {diffuse: [0.3, 0.5, 0.95, 1], kd: 1}
points: 10
