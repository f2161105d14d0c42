title: The flashlight aimed at the sphere's upper left, its soft edge across the surface
notes: >-
  The flashlight lights a disc away from the middle, with a wide soft edge: catches a cone test
  with the direction not negated, degrees for cosines, a hard edge, and the cone left out. The
  other lights are faint.
mesh: {shape: sphere, segments: 48, rings: 24}
camera: {eye: [0.3, 0.2, 3.2], target: [0, 0, 0]}
lights:
  - {kind: directional, direction: [0.5, -0.6, -0.6], ambient: [0.03, 0.03, 0.03], color: [0.15, 0.15, 0.15], specular: [0.2, 0.2, 0.2]}
  - {position: [2.5, -1.5, 1.0, 1], ambient: [0.0, 0.0, 0.0], color: [0.2, 0.1, 0.05], specular: [0.3, 0.2, 0.1], attenuation: [1, 0.09, 0.032]}
  - {position: [-2.5, -1.5, 1.0, 1], ambient: [0.0, 0.0, 0.0], color: [0.05, 0.1, 0.2], specular: [0.1, 0.2, 0.3], attenuation: [1, 0.09, 0.032]}
  - {position: [0.0, 3.0, -2.0, 1], ambient: [0.0, 0.0, 0.0], color: [0.1, 0.1, 0.1], specular: [0.1, 0.1, 0.1], attenuation: [1, 0.09, 0.032]}
  - {position: [0.0, -3.0, -2.0, 1], ambient: [0.0, 0.0, 0.0], color: [0.1, 0.1, 0.1], specular: [0.1, 0.1, 0.1], attenuation: [1, 0.09, 0.032]}
  - {kind: spot, position: [0.5, -0.2, 3.0, 1], direction: [-0.25, 0.2, -1], cutoff_deg: 10, outer_cutoff_deg: 20, ambient: [0.05, 0.05, 0.05], color: [0.9, 0.85, 0.7], specular: [1, 1, 1], attenuation: [1, 0.09, 0.032]}
material: {ambient: [0.3, 0.6, 0.85, 1], diffuse: [0.3, 0.6, 0.85, 1], specular: [0.5, 0.5, 0.5, 1], shininess: 16, ka: 1.0, kd: 1.0, ks: 1.0}
points: 10
