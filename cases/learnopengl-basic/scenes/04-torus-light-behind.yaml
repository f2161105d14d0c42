title: Torus with the light behind it, to the left
notes: >-
  Most of the surface faces away from the light: catches an unclamped N.L and the light on the wrong side.
mesh: {shape: torus, radius: 0.8, minor_radius: 0.3, segments: 24, rings: 12}
transform: {rotate_deg: [60, 0, 20]}
camera: {eye: [0, 0.5, 3.2], target: [0, 0, 0]}
light: {position: [-2.0, 1.0, -1.5, 1], color: [0.9, 1.0, 0.8, 1], ambient: [0.9, 1.0, 0.8, 1], specular: [0.9, 1.0, 0.8, 1]}
material: {ambient: [0.3, 0.8, 0.4, 1], diffuse: [0.3, 0.8, 0.4, 1], specular: [0.3, 0.8, 0.4, 1], shininess: 32, ka: 0.1, kd: 1.0, ks: 0.5}
points: 10
