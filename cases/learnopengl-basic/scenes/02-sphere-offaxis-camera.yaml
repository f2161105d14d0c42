title: Sphere seen from the upper left
notes: >-
  The eye off the axis: catches a view vector from the origin instead of viewPos, and view and light vectors swapped.
mesh: {shape: sphere, segments: 48, rings: 24}
transform: {translate: [0.2, 0, -0.3]}
camera: {eye: [-2.0, 1.5, 2.5], target: [0.2, 0, -0.3], fov_deg: 40}
light: {position: [2.0, 0.5, 1.5, 1], color: [0.8, 0.9, 1.0, 1], ambient: [0.8, 0.9, 1.0, 1], specular: [0.8, 0.9, 1.0, 1]}
material: {ambient: [0.4, 0.7, 0.9, 1], diffuse: [0.4, 0.7, 0.9, 1], specular: [0.4, 0.7, 0.9, 1], shininess: 32, ka: 0.1, kd: 1.0, ks: 0.5}
points: 10
