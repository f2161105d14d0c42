title: Ellipsoid (non-uniform scale) between two point lights
notes: >-
  The model matrix scales unevenly, so only the inverse transpose keeps the normals right; two
  point lights on either side show where each normal points.
mesh: {shape: sphere, segments: 48, rings: 24}
transform: {rotate_deg: [0, 0, 35], scale: [1.4, 0.6, 0.9]}
camera: {eye: [0, 0, 3.4], target: [0, 0, 0]}
lights:
  - {kind: directional, direction: [0, -1, -0.2], ambient: [0.04, 0.04, 0.04], color: [0.2, 0.2, 0.2], specular: [0.3, 0.3, 0.3]}
  - {position: [2.2, 1.2, 1.5, 1], ambient: [0.04, 0.03, 0.02], color: [0.75, 0.5, 0.3], specular: [1.0, 0.8, 0.6], attenuation: [1, 0.09, 0.032]}
  - {position: [-2.2, -1.0, 1.5, 1], ambient: [0.02, 0.03, 0.04], color: [0.3, 0.5, 0.75], specular: [0.6, 0.8, 1.0], attenuation: [1, 0.09, 0.032]}
  - {position: [0.0, 0.0, -4.0, 1], ambient: [0.0, 0.0, 0.0], color: [0.2, 0.2, 0.2], specular: [0.2, 0.2, 0.2], attenuation: [1, 0.09, 0.032]}
  - {position: [0.0, 3.0, 0.0, 1], ambient: [0.02, 0.02, 0.02], color: [0.2, 0.2, 0.2], specular: [0.3, 0.3, 0.3], attenuation: [1, 0.09, 0.032]}
  - {kind: spot, position: [0, 0, 3.4, 1], direction: [0.1, 0.05, -1], cutoff_deg: 8, outer_cutoff_deg: 12, ambient: [0, 0, 0], color: [0.5, 0.5, 0.5], specular: [0.6, 0.6, 0.6], attenuation: [1, 0.09, 0.032]}
material: {ambient: [0.6, 0.75, 0.35, 1], diffuse: [0.6, 0.75, 0.35, 1], specular: [0.5, 0.5, 0.5, 1], shininess: 24, ka: 1.0, kd: 1.0, ks: 1.0}
points: 10
