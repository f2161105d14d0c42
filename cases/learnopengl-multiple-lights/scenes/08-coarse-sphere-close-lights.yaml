title: A coarse smooth sphere with highlights between its vertices
notes: >-
  Few, large triangles: interpolated normals come out short between the vertices, so a normal
  not normalised again in the fragment shader dims the light there and moves the highlights.
mesh: {shape: sphere, segments: 10, rings: 6}
transform: {rotate_deg: [15, 10, 0]}
camera: {eye: [0, 0, 3], target: [0, 0, 0]}
lights:
  - {kind: directional, direction: [-0.4, -0.7, -0.6], ambient: [0.04, 0.04, 0.04], color: [0.35, 0.35, 0.3], specular: [0.6, 0.6, 0.5]}
  - {position: [1.2, 0.9, 1.6, 1], ambient: [0.03, 0.02, 0.02], color: [0.75, 0.5, 0.35], specular: [1.0, 0.85, 0.7], attenuation: [1, 0.09, 0.032]}
  - {position: [-1.4, -0.6, 1.5, 1], ambient: [0.02, 0.02, 0.03], color: [0.35, 0.5, 0.8], specular: [0.7, 0.8, 1.0], attenuation: [1, 0.09, 0.032]}
  - {position: [0.3, 1.8, 0.9, 1], ambient: [0.02, 0.03, 0.02], color: [0.35, 0.7, 0.35], specular: [0.6, 1.0, 0.6], attenuation: [1, 0.09, 0.032]}
  - {position: [0.0, -1.8, 1.2, 1], ambient: [0.02, 0.02, 0.02], color: [0.4, 0.4, 0.4], specular: [0.7, 0.7, 0.7], attenuation: [1, 0.09, 0.032]}
  - {kind: spot, position: [0, 0, 3, 1], direction: [0.1, 0.1, -1], cutoff_deg: 12, outer_cutoff_deg: 16, ambient: [0, 0, 0], color: [0.4, 0.4, 0.4], specular: [0.8, 0.8, 0.8], attenuation: [1, 0.09, 0.032]}
material: {ambient: [0.7, 0.45, 0.6, 1], diffuse: [0.7, 0.45, 0.6, 1], specular: [0.8, 0.8, 0.8, 1], shininess: 40, ka: 1.0, kd: 1.0, ks: 1.0}
points: 10
