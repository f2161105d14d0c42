title: "The skeleton's default: sphere of 50 x 50 with per-face normals, yellow light above"
notes: >-
  the set-up exactly as handed out: lightPosition (0, 5, 2), lightColor (1, 1, 0), diffuseColor (0.89, 0, 0)
size: [256, 256]
mesh: {shape: sphere, radius: 0.5, segments: 50, rings: 50, smooth: false}
matrices:   # the skeleton's, hard-coded in its vertex shader (column-major)
  model: [1, 0, 0, 0,  0, 1, 0, 0,  0, 0, 1, 0,  0, 0, -3, 1]
  view: [1, 0, 0, 0,  0, 1, 0, 0,  0, 0, 1, 0,  0, 0, 0, 1]
  proj: [1, 0, 0, 0,  0, 1, 0, 0,  0, 0, 0.11, 0,  0, 0, 0, 1]
background: [1, 1, 1]
light: {position: [0, 5, 2, 1], color: [1, 1, 0, 1], ambient: [0, 0, 0, 1]}
material: {diffuse: [0.89, 0, 0, 1], kd: 1}
points: 10
