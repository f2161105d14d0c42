title: Camera up and to the left, light to the right, object moved
notes: >-
  View and model matrices far from identity and the light off the eye axis: catches a light left
  in world space, a light moved by the model matrix, and vectors mixed across spaces.
  LearnOpenGL's Light has ambient, diffuse and specular colours of its own: light.color is
  light.diffuse, light.specular the highlight's light.
mesh: {rings: 24, segments: 48, shape: sphere}
transform: {rotate_deg: [0, 40, 20], translate: [0.4, -0.2, -0.5], scale: [1.25, 0.8, 1.0]}
camera: {eye: [-2.2, 1.6, 2.4], fov_deg: 40, target: [0.4, -0.2, -0.5], up: [0, 1, 0]}
light: {ambient: [0.15, 0.2, 0.3, 1], color: [0.55, 0.6, 0.7, 1], position: [3, 1, 0.5, 1], specular: [0.9, 0.8, 0.5, 1]}
material: {ambient: [0.2, 0.5, 0.9, 1], diffuse: [0.3, 0.5, 0.9, 1], ka: 1.0, kd: 1.0, ks: 1.0, shininess: 24, specular: [0.7, 0.6, 0.4, 1]}
points: 10
...
