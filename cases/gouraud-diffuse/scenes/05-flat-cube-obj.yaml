title: Tilted cube from an OBJ file (no normals in the file), flat shaded
notes: each face gets its own normal; a light vector left unnormalised changes face brightness
mesh: {file: ../meshes/tilted-cube.obj, smooth: false}
camera: identity
light: {position: [-1.0, 1.5, -2.5, 1], color: [1, 1, 1, 1]}
material: {diffuse: [0.3, 0.5, 0.95, 1], kd: 1.0}
points: 10
