#version 120

// Phong shading, fragment shader: the illumination model for every pixel.
//
//   I = Ia ka Oa  +  f_att Id [ kd Od (N . L)  +  ks Os (R . V)^n ]
//
// All vectors are in eye space: the camera sits at the origin, looking down -z.

// Light
uniform vec4 lightColor;      // Id
uniform vec4 ambientLight;    // Ia

// Material
uniform vec4 ambientColor;    // Oa
uniform vec4 diffuseColor;    // Od
uniform vec4 specularColor;   // Os
uniform float shininess;      // n, the specular exponent
uniform float ka;             // ambient reflection coefficient
uniform float kd;             // diffuse reflection coefficient
uniform float ks;             // specular reflection coefficient

// From the vertex shader, in eye space
varying vec3 lPos;
varying vec3 vPos;
varying vec3 vNorm;

void main()
{
    // Interpolation shortens the normal: normalise it again for every pixel
    vec3 N = normalize(vNorm);
    vec3 L = normalize(lPos - vPos);           // from the surface to the light

    vec3 ambient = ka * ambientLight.rgb * ambientColor.rgb;
    vec3 diffuse = kd * diffuseColor.rgb * max(dot(N, L), 0.0);

    // TODO (the assignment): add the specular component to complete the Phong model.
    //   V: from the surface to the camera (the camera is at the origin in eye space)
    //   R: L reflected about N; use GLSL's reflect(). Mind its sign: reflect(I, N)
    //      expects I pointing *towards* the surface.
    //   specular = ks * Os * max(R . V, 0)^n   (clamp before pow!)
    vec3 specular = vec3(0.0);

    gl_FragColor = vec4(ambient + lightColor.rgb * (diffuse + specular), 1.0);
}
