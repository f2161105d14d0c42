title: Cylinder under a yellow light
notes: >-
  A light colour that is not white: catches the light colour left out of a term, or used twice.
mesh: {shape: cylinder, radius: 0.7, height: 1.6, segments: 48}
transform: {rotate_deg: [-20, -30, 0]}
camera: {eye: [0, 0.5, 3.4]}
light: {position: [-0.5, 1.0, 3.5, 1], color: [1.0, 0.85, 0.4, 1], ambient: [1.0, 0.85, 0.4, 1], specular: [1.0, 0.85, 0.4, 1]}
material: {ambient: [0.5, 0.6, 0.95, 1], diffuse: [0.5, 0.6, 0.95, 1], specular: [0.5, 0.6, 0.95, 1], shininess: 32, ka: 0.1, kd: 1.0, ks: 0.5}
points: 10
