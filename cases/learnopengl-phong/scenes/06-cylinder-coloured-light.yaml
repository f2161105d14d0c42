title: Cylinder under a yellow light, blue-grey specular
notes: >-
  Light colour and specular colour are not white: catches a specular term without the light
  colour, a light colour applied twice, and a hard-coded white highlight. LearnOpenGL's Light has
  ambient, diffuse and specular colours of its own: light.color is light.diffuse, light.specular
  the highlight's light.
mesh: {height: 1.6, radius: 0.7, segments: 48, shape: cylinder}
transform: {rotate_deg: [-20, -30, 0], scale: [1.0, 0.8, 1.3]}
camera: {eye: [0, 0.5, 3.4], fov_deg: 45, target: [0, 0, 0], up: [0, 1, 0]}
light: {ambient: [0.2, 0.2, 0.25, 1], color: [0.65, 0.55, 0.25, 1], position: [-0.5, 1.0, 3.5, 1], specular: [0.4, 0.7, 1.0, 1]}
material: {ambient: [0.3, 0.5, 0.9, 1], diffuse: [0.35, 0.55, 0.95, 1], ka: 1.0, kd: 1.0, ks: 1.0, shininess: 12, specular: [0.6, 0.8, 1.0, 1]}
points: 10
...
