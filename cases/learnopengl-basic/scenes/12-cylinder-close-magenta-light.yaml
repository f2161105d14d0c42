title: A green cylinder, a magenta light beside the eye
notes: >-
  The light's colour is far from white and from the object's: every term shows which colours it
  multiplies, and the highlight runs down the cylinder.
mesh: {shape: cylinder, radius: 0.6, height: 1.8, segments: 48}
transform: {rotate_deg: [10, 20, 0]}
camera: {eye: [0, 0.2, 2.8]}
light: {position: [0.5, 0.4, 2.2, 1], color: [0.95, 0.45, 0.85, 1], ambient: [0.95, 0.45, 0.85, 1], specular: [0.95, 0.45, 0.85, 1]}
material: {ambient: [0.4, 0.9, 0.35, 1], diffuse: [0.4, 0.9, 0.35, 1], specular: [0.4, 0.9, 0.35, 1], shininess: 32, ka: 0.1, kd: 1.0, ks: 0.5}
points: 10
