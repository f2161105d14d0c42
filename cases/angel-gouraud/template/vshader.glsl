#version 150
// Blinn-Phong shading per vertex (Gouraud), in the style of Angel and Shreiner's desktop
// examples. The application sends ModelView and Projection, the light position in EYE
// coordinates and the light x material products. The colour is computed here, per vertex.

in vec4 vPosition;
in vec3 vNormal;
out vec4 color;

uniform vec4 AmbientProduct, DiffuseProduct, SpecularProduct;
uniform mat4 ModelView;
uniform mat4 Projection;
uniform vec4 LightPosition;   // eye coordinates
uniform float Shininess;

void main()
{
    vec3 pos = (ModelView * vPosition).xyz;
    vec3 L = normalize(LightPosition.xyz - pos);
    vec3 E = normalize(-pos);
    vec3 N = normalize((ModelView * vec4(vNormal, 0.0)).xyz);

    vec4 ambient = AmbientProduct;
    float Kd = max(dot(L, N), 0.0);
    vec4 diffuse = Kd * DiffuseProduct;

    // TODO: the specular term with the halfway vector H = normalize(L + E):
    //       Ks = pow(max(dot(N, H), 0.0), Shininess), specular = Ks * SpecularProduct,
    //       and no highlight where the light is behind the surface (dot(L, N) < 0.0).
    vec4 specular = vec4(0.0, 0.0, 0.0, 1.0);

    gl_Position = Projection * ModelView * vPosition;
    color = ambient + diffuse + specular;
    color.a = 1.0;
}
