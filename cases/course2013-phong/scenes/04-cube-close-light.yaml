title: "Cube (front face), light close in front of it"
notes: >-
  one flat face of two triangles lit from close by: L and V vary across it, so a light used as a direction, lighting per vertex and a light moved by the model matrix all show
size: [256, 256]
mesh: {shape: cube, size: 1}
matrices:   # the skeleton's, hard-coded in its vertex shader (column-major)
  model: [1, 0, 0, 0,  0, 1, 0, 0,  0, 0, 1, 0,  0, 0, -3, 1]
  view: [1, 0, 0, 0,  0, 1, 0, 0,  0, 0, 1, 0,  0, 0, 0, 1]
  proj: [1, 0, 0, 0,  0, 1, 0, 0,  0, 0, 0.11, 0,  0, 0, 0, 1]
background: [1, 1, 1]
light: {position: [0.2, 0.3, -1.7, 1], color: [1, 0.9, 0.7, 1], ambient: [0, 0, 0, 1]}
material: {diffuse: [0.9, 0.6, 0.2, 1], specular: [1, 1, 1, 1], shininess: 8, ka: 0, kd: 1, ks: 1}
points: 10
