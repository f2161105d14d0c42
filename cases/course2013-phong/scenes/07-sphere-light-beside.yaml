title: "Sphere lit from the side and behind"
notes: >-
  the light grazes the visible surface: negative R.V without a clamp (pow of a negative base) and a flipped reflect show near the rim
size: [256, 256]
mesh: {shape: sphere, radius: 0.5, segments: 50, rings: 50}
matrices:   # the skeleton's, hard-coded in its vertex shader (column-major)
  model: [1, 0, 0, 0,  0, 1, 0, 0,  0, 0, 1, 0,  0, 0, -3, 1]
  view: [1, 0, 0, 0,  0, 1, 0, 0,  0, 0, 1, 0,  0, 0, 0, 1]
  proj: [1, 0, 0, 0,  0, 1, 0, 0,  0, 0, 0.11, 0,  0, 0, 0, 1]
background: [1, 1, 1]
light: {position: [2.5, 0.3, -3.6, 1], color: [1, 1, 1, 1], ambient: [0, 0, 0, 1]}
material: {diffuse: [0.89, 0, 0, 1], specular: [1, 1, 1, 1], shininess: 10, ka: 0, kd: 1, ks: 1}
points: 10
