title: Sphere seen from close by, light beside the eye
notes: >-
  The eye close to the surface: E = normalize(-pos) changes fast across the sphere, so an eye
  vector made from a vec4 with w = 1 (too short) visibly moves the halfway vector and the
  highlight, per vertex as well as per fragment. The book's colours: a magenta ambient, an orange
  diffuse and specular.
mesh: {shape: sphere, segments: 64, rings: 32}
camera: {eye: [0.2, 0.15, 1.4], target: [0, 0, 0], up: [0, 1, 0], fov_deg: 80}
light: {position: [0.9, 0.7, 1.8, 1], color: [1.0, 1.0, 1.0, 1], ambient: [0.2, 0.2, 0.2, 1]}
material: {ambient: [1.0, 0.0, 1.0, 1], diffuse: [1.0, 0.8, 0.0, 1], specular: [1.0, 0.8, 0.0, 1], shininess: 16, ka: 0.4, kd: 0.5, ks: 1.0}
points: 10
