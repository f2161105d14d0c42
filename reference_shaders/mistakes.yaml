# Known mistakes: what real student shaders for this assignment get wrong (shared/student-patterns.md).
#
# Each entry is rendered by the reference shaders with the listed MISTAKE_* defines (or by the
# other reference model, for lighting in the wrong stage). The grader uses the renders to name a
# mistake when a student's frame matches it much better than the reference, and
# `shadergrade validate` shows which of an assignment's scenes catch which mistake.
#
#   id           stable name (in JSON results)
#   title        one line for tables
#   hint         what to tell the student; they read it next to their failing scene
#   hints        the same in an assignment's own words (assignment id -> hint), where its names differ
#   terms        the lighting terms it changes (diagnosis agrees with the term checks)
#   assignments  the shipped assignments that count it as a mistake
#   render       defines: [MISTAKE_...] on the assignment's reference; model: phong | gouraud
#   needs        what a set-up must have for the mistake to show (harness/blindspots.py): without
#                it the render equals the reference's, and `validate` lists it as one the set-up
#                cannot show
#   ignores      the role whose input the mistake leaves unused (a constant instead): diagnosis
#                fits that constant when the student's shader does not read the role (judge.fitted)
#   minor        true for a small error a TA takes points off for without failing the work: the
#                scenes must make it cost 5 % of the points, not push it below the passing score

- id: light-not-in-eye-space
  title: Light position left in world space
  hint: >-
    The light position arrives in world space; move it to eye space with the view matrix
    (lightInEye = viewMatrix * lightPosition) so that it lives in the same space as the vertex
    and the normal.
  terms: [diffuse, specular]
  assignments: [phong, gouraud, phong-diffuse]
  render: {defines: [MISTAKE_LIGHT_WORLD]}
  needs: [view-transform]

- id: light-moved-by-model-matrix
  title: Light position multiplied by the model matrix
  hint: >-
    The light does not move with the object: transform lightPosition by the view matrix only,
    not by modelViewMatrix.
  terms: [diffuse, specular]
  assignments: [phong, gouraud, phong-diffuse]
  render: {defines: [MISTAKE_LIGHT_MODEL]}
  needs: [model-transform]

- id: normal-not-transformed
  title: Normal used in model space
  hint: >-
    Transform the normal into eye space too: N = normalMatrix * vNormal (the inverse transpose of
    the model-view matrix), then normalise it.
  hints:   # this assignment's own words
    angel-phong: >-
      Transform the normal into eye coordinates too: N = normalize((ModelView * vec4(vNormal,
      0.0)).xyz), or NormalMatrix * vNormal, then normalise it.
    angel-phong-reflect: >-
      Transform the normal into eye coordinates too: N = normalize((ModelView * vec4(vNormal,
      0.0)).xyz), or NormalMatrix * vNormal, then normalise it.
    angel-gouraud: >-
      Transform the normal into eye coordinates too: N = normalize((ModelView * vec4(vNormal,
      0.0)).xyz), or NormalMatrix * vNormal.
  terms: [diffuse, specular]
  assignments: [phong, gouraud, phong-diffuse, angel-phong, angel-gouraud, angel-phong-reflect]
  render: {defines: [MISTAKE_NORMAL_UNTRANSFORMED]}
  needs: [normal-transform]

- id: normal-not-renormalised
  title: Interpolated normal not renormalised
  hint: >-
    Interpolation across a triangle shortens the normal: normalise it again in the fragment
    shader (N = normalize(vNorm)), even if the vertex shader already did.
  terms: [diffuse, specular]
  assignments: [phong, phong-diffuse, angel-phong, learnopengl-phong, angel-phong-reflect, learnopengl-basic]
  render: {defines: [MISTAKE_NO_RENORMALIZE]}
  needs: [smooth-normals]

- id: light-position-as-direction
  title: Light position (w = 1) used as a direction
  hint: >-
    The light position is a point (w = 1), not a direction: the light vector runs from the surface
    to the light, L = normalize(lightInEye - positionInEye) in eye space (LearnOpenGL's
    lightDir = normalize(light.position - FragPos) in world space).
  terms: [diffuse, specular]
  assignments: [phong, gouraud, phong-diffuse, gouraud-diffuse, angel-phong, angel-gouraud, learnopengl-phong, angel-phong-reflect, learnopengl-basic]
  render: {defines: [MISTAKE_LIGHT_AS_DIRECTION]}

- id: reflect-sign-flipped
  title: reflect() with the wrong sign
  hint: >-
    reflect(I, N) expects I pointing towards the surface: with L pointing from the surface to the
    light, compute R = reflect(-L, N) (LearnOpenGL's reflect(-lightDir, norm)), and V from the
    surface to the eye.
  terms: [specular]
  assignments: [phong, gouraud, learnopengl-phong, angel-phong-reflect, learnopengl-basic]
  render: {defines: [MISTAKE_REFLECT_SIGN]}

- id: blinn-half-vector
  title: Blinn's half vector instead of Phong's R
  hint: >-
    The assignment asks for Phong's specular term, max(R . V, 0)^n with R = reflect(-L, N);
    Blinn's N . H (H = normalize(L + V)) gives a wider highlight in another place.
  terms: [specular]
  assignments: [phong, gouraud, learnopengl-phong, angel-phong-reflect, learnopengl-basic]
  render: {defines: [MISTAKE_BLINN]}

- id: no-clamp-before-pow
  title: pow() of a negative base
  hint: >-
    Clamp R . V (or N . H) before raising it to the power: pow(max(dot(R, V), 0.0), shininess).
    pow() of a negative number is undefined and shows as black or NaN speckles.
  terms: [ambient, diffuse, specular]   # the NaN shows in every term's render: 0 * NaN is NaN
  assignments: [phong, gouraud, learnopengl-phong, angel-phong-reflect, learnopengl-basic]
  render: {defines: [MISTAKE_NO_CLAMP_POW]}

- id: specular-without-light-colour
  title: Specular term missing the light colour
  hint: >-
    Multiply the specular term by the light colour too: the lecture's model is
    Id [kd Od (N . L) + ks Os (R . V)^n]; under a coloured light the highlight takes its colour.
  terms: [specular]
  assignments: [phong, gouraud]
  render: {defines: [MISTAKE_SPEC_NO_LIGHT_COLOR]}

- id: light-colour-twice
  title: Light colour applied twice
  hint: >-
    The light colour multiplies the diffuse and specular terms once; check that lightColor does
    not appear in both a helper and the final sum.
  terms: [diffuse, specular]
  assignments: [phong, gouraud, phong-diffuse, gouraud-diffuse]
  render: {defines: [MISTAKE_LIGHT_COLOR_TWICE]}

- id: ambient-times-ndotl
  title: Ambient term multiplied by N . L
  hint: >-
    Ambient light comes from no direction: the ambient term Ia ka Oa is not multiplied by N . L,
    so the side facing away from the light keeps the ambient colour.
  hints:   # this assignment's own words
    learnopengl-basic: >-
      Ambient light comes from no direction: ambientStrength * lightColor is not multiplied by
      diff.
    angel-phong: >-
      Ambient light comes from no direction: AmbientProduct is added as it is, not multiplied by
      max(dot(L, N), 0.0).
    angel-phong-reflect: >-
      Ambient light comes from no direction: AmbientProduct is added as it is, not multiplied by
      max(dot(L, N), 0.0).
    angel-gouraud: >-
      Ambient light comes from no direction: AmbientProduct is added as it is, not multiplied by
      max(dot(L, N), 0.0).
    learnopengl-phong: >-
      Ambient light comes from no direction: light.ambient * material.ambient is not multiplied by
      diff.
  terms: [ambient]
  assignments: [phong, gouraud, angel-phong, angel-gouraud, learnopengl-phong, angel-phong-reflect, learnopengl-basic]
  render: {defines: [MISTAKE_AMBIENT_TIMES_NDOTL]}
  needs: [ambient-term]

- id: shininess-ignored
  title: Specular exponent hard-coded
  hint: >-
    Use the shininess uniform as the exponent (pow(max(dot(R, V), 0.0), shininess), Angel's
    Shininess, LearnOpenGL's material.shininess); a fixed number is right only for the scenes
    that happen to use it.
  terms: [specular]
  assignments: [phong, gouraud, angel-phong, angel-gouraud, learnopengl-phong, angel-phong-reflect]
  render: {defines: [MISTAKE_FIXED_SHININESS]}
  ignores: shininess

- id: specular-dropped
  title: Specular term missing
  hint: >-
    The specular highlight is missing: add ks * Os * max(R . V, 0)^n, times the light colour, to
    the output.
  hints:   # this assignment's own words
    learnopengl-basic: >-
      The highlight is missing: specular = specularStrength * spec * lightColor, with spec =
      pow(max(dot(viewDir, reflectDir), 0.0), 32), added before the sum is multiplied by
      objectColor.
    angel-phong: >-
      The highlight is missing: specular = pow(max(dot(N, H), 0.0), Shininess) * SpecularProduct,
      with H = normalize(L + E).
    angel-phong-reflect: >-
      The highlight is missing: specular = pow(max(dot(R, E), 0.0), Shininess) * SpecularProduct,
      with R = reflect(-L, N).
    angel-gouraud: >-
      The highlight is missing: specular = pow(max(dot(N, H), 0.0), Shininess) * SpecularProduct,
      with H = normalize(L + E).
    learnopengl-phong: >-
      The highlight is missing: specular = light.specular * (spec * material.specular), with spec
      = pow(max(dot(viewDir, reflectDir), 0.0), material.shininess).
  terms: [specular]
  assignments: [phong, gouraud, angel-phong, angel-gouraud, learnopengl-phong, angel-phong-reflect, learnopengl-basic]
  render: {defines: [MISTAKE_NO_SPECULAR]}

- id: diffuse-dropped
  title: Diffuse term missing
  hint: >-
    The diffuse term is computed but not in the output (or not computed): add
    kd * Od * max(N . L, 0), times the light colour.
  hints:   # this assignment's own words
    learnopengl-basic: >-
      The diffuse term is missing from the result: diffuse = max(dot(norm, lightDir), 0.0) *
      lightColor.
    angel-phong: >-
      The diffuse term is missing from the colour: diffuse = max(dot(L, N), 0.0) * DiffuseProduct.
    angel-phong-reflect: >-
      The diffuse term is missing from the colour: diffuse = max(dot(L, N), 0.0) * DiffuseProduct.
    angel-gouraud: >-
      The diffuse term is missing from the colour: diffuse = max(dot(L, N), 0.0) * DiffuseProduct.
    learnopengl-phong: >-
      The diffuse term is missing from the result: diffuse = light.diffuse * (max(dot(norm,
      lightDir), 0.0) * material.diffuse).
  terms: [diffuse]
  assignments: [phong, gouraud, angel-phong, angel-gouraud, learnopengl-phong, angel-phong-reflect, learnopengl-basic]
  render: {defines: [MISTAKE_NO_DIFFUSE]}

- id: ambient-dropped
  title: Ambient term missing
  hint: >-
    Add the ambient term Ia * ka * Oa (ambientLight * ka * ambientColor) to the output; without
    it the side facing away from the light is black.
  hints:   # this assignment's own words
    learnopengl-basic: >-
      Add the ambient term, ambientStrength * lightColor, to the result; without it the side
      facing away from the light is black.
    angel-phong: >-
      Add the ambient product to the colour (ambient = AmbientProduct); without it the side facing
      away from the light is black.
    angel-phong-reflect: >-
      Add the ambient product to the colour (ambient = AmbientProduct); without it the side facing
      away from the light is black.
    angel-gouraud: >-
      Add the ambient product to the colour (ambient = AmbientProduct); without it the side facing
      away from the light is black.
    learnopengl-phong: >-
      Add the ambient term, light.ambient * material.ambient, to the result; without it the side
      facing away from the light is black.
  terms: [ambient]
  assignments: [phong, gouraud, angel-phong, angel-gouraud, learnopengl-phong, angel-phong-reflect, learnopengl-basic]
  render: {defines: [MISTAKE_NO_AMBIENT]}
  needs: [ambient-term]

- id: per-vertex-lighting-in-phong
  title: Lighting per vertex in a Phong assignment
  hint: >-
    Phong shading lights every fragment: pass the eye-space position, normal and light position
    to the fragment shader and evaluate the model there, not in the vertex shader. If this is a
    Gouraud-shading hand-in, it belongs to a Gouraud assignment (`gouraud`, `course2015-gouraud`,
    `angel-gouraud`).
  hints:   # this assignment's own words
    phong: >-
      Phong shading lights every fragment: pass the eye-space position, normal and light position
      to the fragment shader and evaluate the model there, not in the vertex shader. If this is a
      Gouraud-shading hand-in, grade it on the Gouraud assignment of its framework: `gouraud`
      (the lecture's), `course2015-gouraud` (the 2015-2021 framework's).
    angel-phong: >-
      Phong shading lights every fragment: pass fN, fL and fE from the vertex shader and compute
      the colour in the fragment shader. If this is a Gouraud-shading hand-in, grade it on the
      `angel-gouraud` assignment.
    angel-phong-reflect: >-
      Phong shading lights every fragment: pass fN, fL and fE from the vertex shader and compute
      the colour in the fragment shader. If this is a Gouraud-shading hand-in, grade it on the
      `angel-gouraud` assignment.
    learnopengl-phong: >-
      Phong shading lights every fragment: pass FragPos and Normal from the vertex shader and
      light in the fragment shader. If this is the Gouraud exercise of Basic lighting, grade it on
      the `learnopengl-basic` assignment, which accepts either.
  terms: [diffuse, specular]
  assignments: [phong, phong-diffuse, angel-phong, learnopengl-phong, angel-phong-reflect]
  render: {model: gouraud}

- id: per-fragment-lighting-in-gouraud
  title: Lighting per fragment in a Gouraud assignment
  hint: >-
    Gouraud shading computes the colour in the vertex shader and lets the rasteriser interpolate
    it; the fragment shader only outputs the interpolated colour.
  terms: [diffuse, specular]
  assignments: [gouraud, gouraud-diffuse, angel-gouraud]
  render: {model: phong}

- id: diffuse-without-ndotl
  title: Diffuse term without N . L
  hint: >-
    The diffuse term is kd * Od * max(N . L, 0): without the N . L factor every side of the object
    is equally bright, as if it were lit from everywhere.
  hints:   # this assignment's own words
    learnopengl-basic: >-
      The diffuse term is diff * lightColor with diff = max(dot(norm, lightDir), 0.0): without
      it every side is equally bright.
    angel-phong: >-
      The diffuse term is Kd * DiffuseProduct with Kd = max(dot(L, N), 0.0): without it every side
      is equally bright.
    angel-phong-reflect: >-
      The diffuse term is Kd * DiffuseProduct with Kd = max(dot(L, N), 0.0): without it every side
      is equally bright.
    angel-gouraud: >-
      The diffuse term is Kd * DiffuseProduct with Kd = max(dot(L, N), 0.0): without it every side
      is equally bright.
    learnopengl-phong: >-
      The diffuse term is light.diffuse * (diff * material.diffuse) with diff = max(dot(norm,
      lightDir), 0.0): without it every side is equally bright.
  terms: [diffuse]
  assignments: [phong, gouraud, phong-diffuse, gouraud-diffuse, angel-phong, angel-gouraud, learnopengl-phong, angel-phong-reflect, learnopengl-basic]
  render: {defines: [MISTAKE_DIFFUSE_NO_NDOTL]}

- id: ndotl-on-ambient
  title: N . L applied to the ambient term instead of the diffuse
  hint: >-
    N . L belongs to the diffuse term, kd * Od * max(N . L, 0); the ambient term Ia * ka * Oa has
    no direction. Check which of the two your max(dot(N, L), 0.0) multiplies.
  hints:   # this assignment's own words
    learnopengl-basic: >-
      diff = max(dot(norm, lightDir), 0.0) belongs to the diffuse term; ambientStrength *
      lightColor has no direction.
    angel-phong: >-
      max(dot(L, N), 0.0) belongs to the diffuse term (Kd * DiffuseProduct); AmbientProduct has no
      direction.
    angel-phong-reflect: >-
      max(dot(L, N), 0.0) belongs to the diffuse term (Kd * DiffuseProduct); AmbientProduct has no
      direction.
    angel-gouraud: >-
      max(dot(L, N), 0.0) belongs to the diffuse term (Kd * DiffuseProduct); AmbientProduct has no
      direction.
    learnopengl-phong: >-
      diff = max(dot(norm, lightDir), 0.0) belongs to the diffuse term; light.ambient *
      material.ambient has no direction.
  terms: [ambient, diffuse]
  assignments: [phong, gouraud, angel-phong, angel-gouraud, learnopengl-phong, angel-phong-reflect, learnopengl-basic]
  render: {defines: [MISTAKE_NDOTL_ON_AMBIENT]}

- id: light-vector-w1
  title: Light vector built from a vec4 with w = 1
  hint: >-
    normalize() of a vec4 counts its w: a direction made from a point (w = 1) comes out too
    short. Compute L from vec3s, L = normalize(lightInEye.xyz - positionInEye.xyz), or set w to 0.
  terms: [diffuse, specular]
  assignments: [phong, gouraud, phong-diffuse, gouraud-diffuse, angel-phong, angel-gouraud, angel-phong-reflect]
  render: {defines: [MISTAKE_LIGHT_W1]}

- id: view-vector-w1
  title: View vector built from a vec4 with w = 1
  hint: >-
    normalize(-vertexInEye) on a vec4 counts its w = 1, so V comes out too short and the highlight
    too dim: use V = normalize(-vertexInEye.xyz).
  terms: [specular]
  assignments: [phong, gouraud, angel-phong, angel-gouraud, angel-phong-reflect]
  render: {defines: [MISTAKE_VIEW_W1]}

- id: specular-colour-ignored
  title: Material specular colour ignored
  hint: >-
    The highlight takes the material's specular colour: ks * Os * max(R . V, 0)^n, with Os the
    specularColor uniform, not a fixed white.
  hints:   # this assignment's own words
    learnopengl-basic: >-
      The highlight is part of the object's colour in this chapter: (ambient + diffuse +
      specular) * objectColor, not specular added after the multiplication.
  terms: [specular]
  assignments: [phong, gouraud, learnopengl-phong, learnopengl-basic]
  render: {defines: [MISTAKE_NO_SPECULAR_COLOR]}
  ignores: specularColor

# -- the textbooks' set-ups (docs/textbooks.md) ----------------------------------------------------

- id: light-moved-by-modelview
  title: Light position multiplied by ModelView again
  hint: >-
    In this set-up the application sends LightPosition in eye coordinates already: use
    LightPosition.xyz as it is (L = normalize(LightPosition.xyz - pos)). Multiplying it by
    ModelView moves the light with the object.
  terms: [diffuse, specular]
  assignments: [angel-phong, angel-gouraud, angel-phong-reflect]
  render: {defines: [MISTAKE_LIGHT_MODEL]}

- id: phong-reflection-instead-of-halfway
  title: Reflection R . V used instead of the halfway vector's N . H
  hint: >-
    This assignment uses the halfway vector: H = normalize(L + E) and
    Ks = pow(max(dot(N, H), 0.0), Shininess). reflect() gives Phong's R, whose highlight at the
    same exponent is smaller and sits elsewhere.
  terms: [specular]
  assignments: [angel-phong, angel-gouraud]
  render: {defines: [MISTAKE_PHONG_R]}

- id: half-vector-not-normalised
  title: Halfway vector not normalised
  hint: >-
    Normalise the halfway vector: H = normalize(L + E). L + E is up to twice unit length, so
    N . (L + E) raised to the exponent blows the highlight up.
  terms: [specular]
  assignments: [angel-phong, angel-gouraud]
  render: {defines: [MISTAKE_HALF_UNNORMALISED]}

- id: view-vector-flipped
  title: View vector pointing from the eye to the surface
  hint: >-
    The eye vector points from the surface to the eye: E = normalize(-pos) with pos in eye
    coordinates (the eye is at the origin). Yours points the other way, so the halfway vector and
    the highlight land where no mirror would put them.
  terms: [specular]
  # not for Phong's R . V: -V there gives the very image of reflect(L, N) (reflect-sign-flipped)
  assignments: [angel-phong, angel-gouraud]
  render: {defines: [MISTAKE_VIEW_SIGN]}

- id: normal-not-in-world-space
  title: Normal left in model space
  hint: >-
    Lighting is in world space, so the normal must be too: Normal = mat3(transpose(inverse(model)))
    * aNormal in the vertex shader. aNormal as it is ignores the object's rotation and scale.
  terms: [diffuse, specular]
  assignments: [learnopengl-phong, learnopengl-basic]
  render: {defines: [MISTAKE_NORMAL_UNTRANSFORMED]}
  needs: [normal-transform]

- id: normal-by-model-matrix
  title: Normal transformed by the model matrix, not its inverse transpose
  hint: >-
    mat3(model) * aNormal tilts the normals of a non-uniformly scaled object: use the inverse
    transpose, Normal = mat3(transpose(inverse(model))) * aNormal (or a normal matrix sent by the
    application).
  terms: [diffuse, specular]
  assignments: [learnopengl-phong, learnopengl-basic]
  render: {defines: [MISTAKE_NORMAL_NOT_INVERSE]}

- id: fragment-position-in-model-space
  title: Fragment position left in model space
  hint: >-
    FragPos must be the fragment's world position, FragPos = vec3(model * vec4(aPos, 1.0)): the
    light and viewPos are in world space, aPos is not.
  terms: [diffuse, specular]
  assignments: [learnopengl-phong, learnopengl-basic]
  render: {defines: [MISTAKE_POSITION_MODEL]}
  needs: [model-transform]

- id: view-vector-from-origin
  title: View vector taken from the origin in world space
  hint: >-
    In world space the eye is not at the origin: viewDir = normalize(viewPos - FragPos).
    normalize(-FragPos) is right only in view space, where the camera sits at (0, 0, 0).
  terms: [specular]
  assignments: [learnopengl-phong, learnopengl-basic]
  render: {defines: [MISTAKE_VIEW_FROM_ORIGIN]}

- id: specular-with-diffuse-light
  title: Highlight lit by the light's diffuse colour
  hint: >-
    The highlight takes the light's specular colour: specular = light.specular * (spec *
    material.specular), not light.diffuse.
  terms: [specular]
  assignments: [learnopengl-phong]
  render: {defines: [MISTAKE_SPEC_LIGHT_DIFFUSE]}

- id: light-vector-normalised-per-vertex
  title: Light vector normalised per vertex, then interpolated
  hint: >-
    Pass the unnormalised light vector (or the light and surface positions) to the fragment
    shader and normalise it there: L = normalize(fL). A unit vector interpolated across a
    triangle is neither unit length nor the right direction when the point light is close.
  terms: [diffuse, specular]
  assignments: [angel-phong, learnopengl-phong, angel-phong-reflect, learnopengl-basic]
  render: {defines: [MISTAKE_L_PER_VERTEX]}
  needs: [one-light]   # the reference reproduces it for the lecture's one point light
  minor: true   # it shows only near a point light; the book's own examples use a directional one

- id: lighting-in-object-coordinates
  title: Lighting in object coordinates, as the book's 6th-edition per-fragment example
  hint: >-
    fN = vNormal, fE = vPosition.xyz and fL = LightPosition.xyz - vPosition.xyz light the object
    in its own coordinates, while LightPosition is in eye coordinates: move the position and the
    normal to eye coordinates first (pos = (ModelView * vPosition).xyz, fN = (ModelView *
    vec4(vNormal, 0.0)).xyz), then fL = LightPosition.xyz - pos and fE = -pos.
  terms: [diffuse, specular]
  assignments: [angel-phong, angel-gouraud, angel-phong-reflect]
  # the distributed example's code: position, normal and eye vector all in model space
  render: {defines: [MISTAKE_POSITION_MODEL, MISTAKE_NORMAL_UNTRANSFORMED, MISTAKE_VIEW_SIGN]}
  needs: [model-transform]

- id: eye-position-negated
  title: The eye-space position negated, as the book's 7th to 9th editions write it
  hint: >-
    pos = -(ModelView * vPosition).xyz flips the point through the eye: L = normalize(LightPosition.xyz
    - pos) then points at the light's mirror image, and E = normalize(-pos) away from the eye. Use
    pos = (ModelView * vPosition).xyz, L = normalize(LightPosition.xyz - pos), E = normalize(-pos).
  terms: [diffuse, specular]
  assignments: [angel-phong, angel-gouraud, angel-phong-reflect]
  render: {defines: [MISTAKE_POSITION_NEGATED]}

- id: diffuse-with-specular-colour
  title: Diffuse term with the specular colour
  hint: >-
    The diffuse term reflects the material's diffuse colour: kd * Od * max(N . L, 0), not the
    specular colour Os, which belongs to the highlight alone.
  hints:   # this assignment's own words
    learnopengl-phong: >-
      The diffuse term reflects material.diffuse: diffuse = light.diffuse * (diff *
      material.diffuse), not material.specular, which belongs to the highlight alone.
  terms: [diffuse]
  assignments: [phong, gouraud, learnopengl-phong]   # and those that count the lecture's (course2015-*)
  render: {defines: [MISTAKE_DIFFUSE_SPECULAR_COLOR]}
