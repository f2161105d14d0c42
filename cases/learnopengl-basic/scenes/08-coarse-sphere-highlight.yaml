title: A coarse smooth sphere, the highlight between its vertices
notes: >-
  Large triangles: interpolated normals come out short between the vertices (not normalising
  them again dims the light), and the highlight falls inside a triangle, so lighting per vertex
  misses it: the Gouraud exercise is accepted as a variant, a normal left short is not.
mesh: {shape: sphere, segments: 10, rings: 6}
transform: {rotate_deg: [15, 10, 0]}
camera: {eye: [0, 0, 2.6]}
light: {position: [0.4, 0.5, 3.0, 1], color: [0.85, 0.95, 1.0, 1], ambient: [0.85, 0.95, 1.0, 1], specular: [0.85, 0.95, 1.0, 1]}
material: {ambient: [0.9, 0.6, 0.8, 1], diffuse: [0.9, 0.6, 0.8, 1], specular: [0.9, 0.6, 0.8, 1], shininess: 32, ka: 0.1, kd: 1.0, ks: 0.5}
points: 10
