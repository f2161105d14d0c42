// The lecture's illumination model, shared by the Phong (per fragment) and Gouraud (per vertex)
// references. All vectors are in one space: eye space (the eye at the origin), or world space
// with the eye position the framework sends (LIGHTING_WORLD, LearnOpenGL's).
//
//   I = Ia ka Oa + f_att [ Id kd Od max(N.L, 0) + Is ks Os max(R.V, 0)^n ]
//
// with Blinn's max(N.H, 0) for max(R.V, 0) where the assignment asks for it (HALFWAY, Angel's),
// H = normalize(L + V). Is is the light's specular colour, Id unless a scene gives it its own.
//
// Policy switches (the lecture leaves these open; an assignment lists which it accepts):
#ifndef CLAMP_DIFFUSE
#define CLAMP_DIFFUSE 1       // 0: use N.L as it is, like the lecture's code
#endif
#ifndef GATE_SPECULAR
#define GATE_SPECULAR 0       // 1: no highlight where the light is behind the surface (N.L <= 0)
#endif
#ifndef DIFFUSE_ONLY
#define DIFFUSE_ONLY 0        // 1: the in-class stage, I = f_att Id kd Od (N.L)
#endif
#ifndef HALFWAY
#define HALFWAY 0             // 1: Blinn-Phong, (N.H)^n
#endif
#ifndef LIGHTS
#define LIGHTS 0              // 0: the lecture's one point light; N: the scenes' N lights (illuminate_all)
#endif
#ifndef ATTENUATE_AMBIENT
#define ATTENUATE_AMBIENT 0   // 1: each light's ambient dimmed with its distance and cone (LearnOpenGL's)
#endif
//
// With N lights, I = Iga ka Oa + the sum over the lights of the terms above, each light with its
// own colours and attenuation, and: a directional light (position w = 0, the direction towards it)
// is not attenuated; a spot light is scaled by its cone: 1 inside cosCutoff and 0 outside
// (OpenGL's, Angel's), or from 1 at cosCutoff down to 0 at cosOuter (LearnOpenGL's soft edge),
// times (cos angle)^exponent (OpenGL's fall-off). The one light's code below is the lecture's with
// those additions under `#if LIGHTS`, so the lecture's assignments compile what they always did.
//
// MISTAKE_* switches reproduce the known student mistakes of reference_shaders/mistakes.yaml,
// for diagnosis and `shadergrade validate`. With none defined this is the model solution.

#if LIGHTS
// each light's values, an array each (roles.LIGHT_ROLES: `lightPositions` is each light's lightPosition)
uniform vec4 lightPositions[LIGHTS];      // world space (eye space with LIGHT_IN_EYE); w = 0: directional
uniform vec3 lightDirections[LIGHTS];     // a spot light's axis, same space
uniform vec4 lightColors[LIGHTS];
uniform vec4 lightSpeculars[LIGHTS];
uniform vec4 ambientLights[LIGHTS];
uniform vec3 lightAttenuations[LIGHTS];
uniform float lightCutoffs[LIGHTS];       // cosines; -1: no spot light
uniform float lightOuterCutoffs[LIGHTS];
uniform float lightSpotExponents[LIGHTS];
uniform vec4 globalAmbient;               // Iga
// the light being lit (illuminate_all sets them one light after the other)
vec4 lightColor;
vec4 lightSpecular;
vec4 ambientLight;
vec3 attenuation;
float lightW;                             // 0: directional
vec3 spotAxis;
float spotCos;
float spotOuterCos;
float spotExponent;
#else
uniform vec4 lightColor;      // Id
uniform vec4 lightSpecular;   // Is
uniform vec4 ambientLight;    // Ia
#endif
uniform vec4 ambientColor;    // Oa
uniform vec4 diffuseColor;    // Od
uniform vec4 specularColor;   // Os
uniform float shininess;      // n
uniform float ka;
uniform float kd;
uniform float ks;
#if !LIGHTS
uniform vec3 attenuation;     // (constant, linear, quadratic)
#endif

vec3 illuminate(vec3 lightInEye, vec3 pointInEye, vec3 normalInEye, vec3 eye)
{
    vec3 N = normalize(normalInEye);
    vec3 L = normalize(lightInEye - pointInEye);   // surface -> light
#if LIGHTS
    if (lightW == 0.0) L = normalize(lightInEye);  // a directional light: the direction towards it
#endif
    vec3 V = normalize(eye - pointInEye);          // surface -> eye
    vec3 R = reflect(-L, N);                       // L mirrored about N
#if defined(MISTAKE_NO_RENORMALIZE)
    N = normalInEye;
    R = reflect(-L, N);
#endif
#if defined(MISTAKE_LIGHT_AS_DIRECTION)
    L = normalize(lightInEye);                     // the point light's position taken as a direction
    R = reflect(-L, N);
#endif
#if defined(MISTAKE_REFLECT_SIGN)
    R = reflect(L, N);
#endif
#if defined(MISTAKE_LIGHT_W1)
    L = normalize(vec4(lightInEye - pointInEye, 1.0)).xyz;   // a vec4 with w = 1 as the light vector
    R = reflect(-L, N);
#endif
#if defined(MISTAKE_VIEW_W1)
    V = normalize(vec4(eye - pointInEye, 1.0)).xyz;          // -vertexInEye with its w kept
#endif
#if defined(MISTAKE_POSITION_NEGATED)
    L = normalize(lightInEye + pointInEye);                  // pos = -(ModelView * v): L = light - pos
    R = reflect(-L, N);
    V = normalize(pointInEye - eye);                         // E = normalize(-pos): away from the eye
#endif
#if defined(MISTAKE_VIEW_SIGN)
    V = normalize(pointInEye - eye);                         // eye -> surface
#endif
#if defined(MISTAKE_VIEW_FROM_ORIGIN)
    V = normalize(-pointInEye);                              // the eye taken at the origin of world space
#endif

    float d = length(lightInEye - pointInEye);
    float fatt = 1.0 / (attenuation.x + attenuation.y * d + attenuation.z * d * d);
#if LIGHTS
    if (lightW == 0.0) fatt = 1.0;
    if (spotCos > -1.0) {
        float c = dot(-L, normalize(spotAxis));
        float spot = spotOuterCos < spotCos ? clamp((c - spotOuterCos) / (spotCos - spotOuterCos), 0.0, 1.0)
                                            : step(spotCos, c);
        if (spotExponent > 0.0) spot *= pow(max(c, 0.0), spotExponent);
        fatt *= spot;
    }
#endif

    float NdotL = dot(N, L);
#if CLAMP_DIFFUSE
    NdotL = max(NdotL, 0.0);
#endif
    vec3 diffuse = kd * diffuseColor.rgb * NdotL;
#if defined(MISTAKE_DIFFUSE_NO_NDOTL) || defined(MISTAKE_NDOTL_ON_AMBIENT)
    diffuse = kd * diffuseColor.rgb;
#endif
#if defined(MISTAKE_NO_DIFFUSE)
    diffuse = vec3(0.0);
#endif
#if defined(MISTAKE_DIFFUSE_SPECULAR_COLOR)
    diffuse = kd * specularColor.rgb * NdotL;                // the highlight's colour on the diffuse term
#endif

#if DIFFUSE_ONLY
    vec3 light = lightColor.rgb;
#if defined(MISTAKE_LIGHT_COLOR_TWICE)
    light *= lightColor.rgb;
#endif
    return fatt * light * diffuse;
#else
    float n = shininess;
#if defined(MISTAKE_FIXED_SHININESS)
    n = 32.0;
#endif
#if HALFWAY
    float RdotV = max(dot(N, normalize(L + V)), 0.0);   // N.H, clamped before pow
#else
    float RdotV = max(dot(R, V), 0.0);             // clamp before pow: pow(negative, n) is undefined
#endif
#if defined(MISTAKE_BLINN)
    RdotV = max(dot(N, normalize(L + V)), 0.0);
#endif
#if defined(MISTAKE_PHONG_R)
    RdotV = max(dot(R, V), 0.0);                   // Phong's R.V where the assignment asks for N.H
#endif
#if defined(MISTAKE_HALF_UNNORMALISED)
    RdotV = max(dot(N, L + V), 0.0);               // H = L + V, not normalised
#endif
#if defined(MISTAKE_NO_CLAMP_POW)
#if HALFWAY
    RdotV = dot(N, normalize(L + V));
#else
    RdotV = dot(R, V);
#endif
#endif
    vec3 specular = ks * specularColor.rgb * pow(RdotV, n);
#if defined(MISTAKE_NO_SPECULAR_COLOR)
    specular = ks * vec3(pow(RdotV, n));                     // a white highlight whatever the material
#endif
#if GATE_SPECULAR
    if (dot(N, L) <= 0.0) specular = vec3(0.0);
#endif
#if defined(MISTAKE_NO_SPECULAR)
    specular = vec3(0.0);
#endif
    vec3 ambient = ambientLight.rgb * ka * ambientColor.rgb;
#if ATTENUATE_AMBIENT
    ambient *= fatt;
#endif
#if defined(MISTAKE_AMBIENT_TIMES_NDOTL) || defined(MISTAKE_NDOTL_ON_AMBIENT)
    ambient *= max(dot(N, L), 0.0);
#endif
#if defined(MISTAKE_NO_AMBIENT)
    ambient = vec3(0.0);
#endif
    vec3 light = lightColor.rgb;
    vec3 lightSpec = lightSpecular.rgb;
#if defined(MISTAKE_SPEC_LIGHT_DIFFUSE)
    lightSpec = lightColor.rgb;                    // the diffuse light colour on the highlight
#endif
#if defined(MISTAKE_LIGHT_COLOR_TWICE)
    light *= lightColor.rgb;
    lightSpec *= lightSpecular.rgb;
#endif
#if defined(MISTAKE_SPEC_NO_LIGHT_COLOR)
    lightSpec = vec3(1.0);
#endif
    return ambient + fatt * (light * diffuse + lightSpec * specular);
#endif
}

#if LIGHTS
// Every light, `toSpace` taking the positions sent to the lighting space
vec3 illuminate_all(mat4 toSpace, vec3 pointInEye, vec3 normalInEye, vec3 eye)
{
#if DIFFUSE_ONLY || defined(MISTAKE_NO_AMBIENT)
    vec3 c = vec3(0.0);
#else
    vec3 c = globalAmbient.rgb * ka * ambientColor.rgb;
#endif
    for (int i = 0; i < LIGHTS; i++) {
        lightColor = lightColors[i];
        lightSpecular = lightSpeculars[i];
        ambientLight = ambientLights[i];
        attenuation = lightAttenuations[i];
        lightW = lightPositions[i].w;
        spotAxis = (toSpace * vec4(lightDirections[i], 0.0)).xyz;
        spotCos = lightCutoffs[i];
        spotOuterCos = lightOuterCutoffs[i];
        spotExponent = lightSpotExponents[i];
        c += illuminate((toSpace * lightPositions[i]).xyz, pointInEye, normalInEye, eye);
    }
    return c;
}
#endif
