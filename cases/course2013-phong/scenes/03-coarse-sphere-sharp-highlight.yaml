title: "Coarse sphere (12 x 8), smooth normals, sharp highlight"
notes: >-
  large triangles and exponent 60: lighting per vertex loses the highlight, an interpolated normal that is not renormalised darkens the triangle centres
size: [256, 256]
mesh: {shape: sphere, radius: 0.5, segments: 12, rings: 8}
matrices:   # the skeleton's, hard-coded in its vertex shader (column-major)
  model: [1, 0, 0, 0,  0, 1, 0, 0,  0, 0, 1, 0,  0, 0, -3, 1]
  view: [1, 0, 0, 0,  0, 1, 0, 0,  0, 0, 1, 0,  0, 0, 0, 1]
  proj: [1, 0, 0, 0,  0, 1, 0, 0,  0, 0, 0.11, 0,  0, 0, 0, 1]
background: [1, 1, 1]
light: {position: [1.5, 2, 2, 1], color: [0.9, 0.8, 0.6, 1], ambient: [0, 0, 0, 1]}
material: {diffuse: [0.3, 0.8, 0.3, 1], specular: [0.9, 0.9, 1, 1], shininess: 60, ka: 0, kd: 1, ks: 1}
points: 10
