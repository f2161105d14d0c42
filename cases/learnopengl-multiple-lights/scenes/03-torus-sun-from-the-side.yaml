title: Torus lit mostly by the directional light, from the right
notes: >-
  The directional light dominates: catches its direction used without the minus sign (lit from
  the wrong side) and a directional light treated as a point light at its direction.
mesh: {shape: torus, radius: 0.8, minor_radius: 0.3, segments: 64, rings: 32}
transform: {rotate_deg: [60, 0, 20]}
camera: {eye: [0, 0.5, 3.2], target: [0, 0, 0]}
lights:
  - {kind: directional, direction: [-1.0, -0.4, -0.3], ambient: [0.08, 0.08, 0.08], color: [0.75, 0.7, 0.6], specular: [0.9, 0.9, 0.8]}
  - {position: [-2.0, 1.0, 2.0, 1], ambient: [0.02, 0.02, 0.02], color: [0.15, 0.2, 0.35], specular: [0.2, 0.2, 0.4], attenuation: [1, 0.09, 0.032]}
  - {position: [0.0, -2.0, 2.0, 1], ambient: [0.02, 0.02, 0.02], color: [0.1, 0.25, 0.1], specular: [0.1, 0.3, 0.1], attenuation: [1, 0.09, 0.032]}
  - {position: [2.0, 2.0, -2.0, 1], ambient: [0.02, 0.02, 0.02], color: [0.2, 0.1, 0.1], specular: [0.2, 0.1, 0.1], attenuation: [1, 0.09, 0.032]}
  - {position: [0.0, 0.0, -3.0, 1], ambient: [0.02, 0.02, 0.02], color: [0.2, 0.2, 0.2], specular: [0.2, 0.2, 0.2], attenuation: [1, 0.09, 0.032]}
  - {kind: spot, position: [0, 0.5, 3.2, 1], direction: [0, -0.15, -1], cutoff_deg: 6, outer_cutoff_deg: 9, ambient: [0, 0, 0], color: [0.4, 0.4, 0.4], specular: [0.5, 0.5, 0.5], attenuation: [1, 0.09, 0.032]}
material: {ambient: [0.85, 0.3, 0.25, 1], diffuse: [0.85, 0.3, 0.25, 1], specular: [0.7, 0.7, 0.7, 1], shininess: 48, ka: 1.0, kd: 1.0, ks: 1.0}
points: 10
