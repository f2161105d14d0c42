title: Ellipsoid (non-uniform scale), tilted
notes: >-
  Normals need the inverse transpose here: catches normals not transformed and, where an
  assignment does not accept it, the model-view matrix used for normals. LearnOpenGL's Light has
  ambient, diffuse and specular colours of its own: light.color is light.diffuse, light.specular
  the highlight's light.
mesh: {rings: 24, segments: 48, shape: sphere}
transform: {rotate_deg: [0, 0, 35], scale: [1.5, 0.55, 0.9]}
camera: {eye: [0, 0.4, 3.2], fov_deg: 45, target: [0, 0, 0], up: [0, 1, 0]}
light: {ambient: [0.25, 0.2, 0.25, 1], color: [0.6, 0.7, 0.45, 1], position: [-1.5, 2.5, 2.5, 1], specular: [0.8, 1.0, 0.7, 1]}
material: {ambient: [0.8, 0.3, 0.6, 1], diffuse: [0.2, 0.75, 0.25, 1], ka: 1.0, kd: 1.0, ks: 1.0, shininess: 40, specular: [0.6, 0.7, 0.5, 1]}
points: 10
...
