#version 300 es
precision mediump float;

in vec3 fN;
in vec3 fL;
in vec3 fE;

uniform vec4 AmbientProduct, DiffuseProduct, SpecularProduct;
uniform float Shininess;

out vec4 fColor;

void main()
{
    vec3 N = normalize(fN);
    vec3 L = normalize(fL);
    vec3 E = normalize(fE);

    vec4 ambient = AmbientProduct;
    float Kd = max(dot(L, N), 0.0);
    vec4 diffuse = Kd * DiffuseProduct;

    // TODO: the specular term with the halfway vector H = normalize(L + E):
    //       Ks = pow(max(dot(N, H), 0.0), Shininess), specular = Ks * SpecularProduct,
    //       and no highlight where the light is behind the surface (dot(L, N) < 0.0).
    vec4 specular = vec4(0.0, 0.0, 0.0, 1.0);

    fColor = ambient + diffuse + specular;
    fColor.a = 1.0;
}
