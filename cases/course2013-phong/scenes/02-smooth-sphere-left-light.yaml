title: "Sphere with averaged normals, white light to the left"
notes: >-
  the lecture's CPU side averages the face normals at each vertex; the light off the eye axis moves the highlight, so a flipped reflect() shows
size: [256, 256]
mesh: {shape: sphere, radius: 0.5, segments: 50, rings: 50}
matrices:   # the skeleton's, hard-coded in its vertex shader (column-major)
  model: [1, 0, 0, 0,  0, 1, 0, 0,  0, 0, 1, 0,  0, 0, -3, 1]
  view: [1, 0, 0, 0,  0, 1, 0, 0,  0, 0, 1, 0,  0, 0, 0, 1]
  proj: [1, 0, 0, 0,  0, 1, 0, 0,  0, 0, 0.11, 0,  0, 0, 0, 1]
background: [1, 1, 1]
light: {position: [-2, 1.5, 1, 1], color: [1, 1, 1, 1], ambient: [0, 0, 0, 1]}
material: {diffuse: [0.2, 0.5, 0.9, 1], specular: [1, 1, 1, 1], shininess: 30, ka: 0, kd: 1, ks: 1}
points: 10
