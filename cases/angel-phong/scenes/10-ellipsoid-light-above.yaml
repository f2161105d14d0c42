title: Ellipsoid (non-uniform scale) lit from high above the eye
notes: >-
  The normal matrix matters here, and per vertex so does renormalising: ModelView * vec4(vNormal,
  0) changes the normals' length under the scale, which a per-vertex N left unnormalised shows.
  The light high above makes most of the lower half face away from it, so an unclamped N . L
  darkens it below the ambient product; the camera close by makes an eye vector built from a
  vec4 with w = 1 visibly too short.
mesh: {shape: sphere, segments: 48, rings: 24}
transform: {rotate_deg: [0, 0, 35], scale: [1.5, 0.55, 0.9]}
camera: {eye: [0, 0.35, 2.0], target: [0, 0, 0], up: [0, 1, 0], fov_deg: 70}
light: {position: [0.65, 2.9, 4.9, 1], color: [0.95, 0.9, 1.0, 1], ambient: [0.3, 0.25, 0.2, 1]}
material: {ambient: [0.5, 0.7, 0.3, 1], diffuse: [0.8, 0.3, 0.2, 1], specular: [0.9, 0.9, 0.6, 1], shininess: 60, ka: 0.5, kd: 0.7, ks: 0.8}
points: 10
