title: Smooth sphere, the chapter's light upper right in front
notes: >-
  The chapter's colours: a white light and the coral object (1.0, 0.5, 0.31).
mesh: {shape: sphere, segments: 48, rings: 24}
transform: {translate: [0, 0, 0]}
camera: {eye: [0, 0, 3]}
light: {position: [1.2, 1.0, 2.0, 1], color: [1.0, 1.0, 1.0, 1], ambient: [1.0, 1.0, 1.0, 1], specular: [1.0, 1.0, 1.0, 1]}
material: {ambient: [1.0, 0.5, 0.31, 1], diffuse: [1.0, 0.5, 0.31, 1], specular: [1.0, 0.5, 0.31, 1], shininess: 32, ka: 0.1, kd: 1.0, ks: 0.5}
points: 10
