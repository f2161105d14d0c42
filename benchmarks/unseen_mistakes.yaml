# Mistakes students make that the catalogue (reference_shaders/mistakes.yaml) was not written
# for: each is the reference with lines changed. benchmarks/diagnosis.py --unseen grades them and
# counts right names, wrong names and honest "not a mistake shadergrade knows"; `name` is the
# catalogue entry that truly is the mistake (null: none is), `term` the term that differs, and
# `describe` the description kinds (diagnosis/describe.py) a TA would find the bug by.
- id: inverted-exponent
  assignment: phong
  edits: [["float n = shininess;", "float n = 1.0 / shininess;"]]
  name: null
  term: specular
  describe: [highlight-size]
- id: exponent-doubled
  assignment: phong
  edits: [["float n = shininess;", "float n = 2.0 * shininess;"]]
  name: null
  term: specular
  describe: [highlight-size]
- id: light-vector-reversed
  assignment: phong
  edits: [["vec3 L = normalize(lightInEye - pointInEye);   // surface -> light", "vec3 L = normalize(pointInEye - lightInEye);"]]
  name: null
  term: diffuse
  describe: [lit-wrong-side]
- id: diffuse-scaled
  assignment: phong
  edits: [["vec3 diffuse = kd * diffuseColor.rgb * NdotL;", "vec3 diffuse = 0.65 * kd * diffuseColor.rgb * NdotL;"]]
  name: null
  term: diffuse
  describe: [term-factor]
- id: ambient-doubled
  assignment: phong
  edits: [["vec3 ambient = ambientLight.rgb * ka * ambientColor.rgb;", "vec3 ambient = 2.0 * ambientLight.rgb * ka * ambientColor.rgb;"]]
  name: null
  term: ambient
  describe: [term-factor]
- id: abs-of-r-dot-v
  assignment: phong
  edits: [["float RdotV = max(dot(R, V), 0.0);             // clamp before pow: pow(negative, n) is undefined", "float RdotV = abs(dot(R, V));"]]
  name: null
  term: specular
  describe: [highlight-size, highlight-moved]
- id: abs-of-n-dot-l
  assignment: phong
  edits: [["float NdotL = dot(N, L);", "float NdotL = abs(dot(N, L));"]]
  name: null
  term: diffuse
  describe: [lit-dark-side]
- id: diffuse-channels-swapped
  assignment: phong
  edits: [["vec3 diffuse = kd * diffuseColor.rgb * NdotL;", "vec3 diffuse = kd * diffuseColor.bgr * NdotL;"]]
  name: null
  term: diffuse
  describe: [channels-swapped]
- id: hard-coded-attenuation
  assignment: phong
  edits: [["float fatt = 1.0 / (attenuation.x + attenuation.y * d + attenuation.z * d * d);", "float fatt = 1.0 / (1.0 + 0.2 * d);"]]
  name: null
  term: diffuse
  describe: [term-factor]
- id: highlight-in-diffuse-colour
  assignment: phong
  edits: [["vec3 specular = ks * specularColor.rgb * pow(RdotV, n);", "vec3 specular = ks * diffuseColor.rgb * pow(RdotV, n);"]]
  name: null
  term: specular
  describe: [term-fed-elsewhere, highlight-colour]
- id: specular-halved
  assignment: phong
  edits: [["vec3 specular = ks * specularColor.rgb * pow(RdotV, n);", "vec3 specular = 0.5 * ks * specularColor.rgb * pow(RdotV, n);"]]
  name: null
  term: specular
  describe: [term-factor]
- id: reflect-of-view
  assignment: phong
  edits: [["vec3 R = reflect(-L, N);                       // L mirrored about N", "vec3 R = reflect(-V, N);"]]
  name: null
  term: specular
  describe: [highlight-moved, highlight-size]
