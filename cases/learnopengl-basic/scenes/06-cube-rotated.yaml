title: The chapter's cube, turned
notes: >-
  Flat faces at three angles, the light close: each face one shade, the highlight on the face towards the eye.
mesh: {shape: cube, size: 1.2}
transform: {rotate_deg: [25, 35, 0]}
camera: {eye: [0, 0.4, 3.0]}
light: {position: [1.2, 1.0, 2.0, 1], color: [1.0, 0.85, 0.75, 1], ambient: [1.0, 0.85, 0.75, 1], specular: [1.0, 0.85, 0.75, 1]}
material: {ambient: [1.0, 0.5, 0.31, 1], diffuse: [1.0, 0.5, 0.31, 1], specular: [1.0, 0.5, 0.31, 1], shininess: 32, ka: 0.1, kd: 1.0, ks: 0.5}
points: 10
