#version 330 core
out vec4 FragColor;

struct Material {
    vec3 ambient;
    vec3 diffuse;
    vec3 specular;
    float shininess;
};

struct Light {
    vec3 position;
    vec3 ambient;
    vec3 diffuse;
    vec3 specular;
};

in vec3 FragPos;
in vec3 Normal;

uniform vec3 viewPos;
uniform Material material;
uniform Light light;

void main()
{
    // ambient
    vec3 ambient = light.ambient * material.ambient;

    // diffuse
    vec3 norm = normalize(Normal);
    vec3 lightDir = normalize(light.position - FragPos);
    float diff = max(dot(norm, lightDir), 0.0);
    vec3 diffuse = light.diffuse * (diff * material.diffuse);

    // TODO: specular, Phong's reflection: viewDir = normalize(viewPos - FragPos),
    //       reflectDir = reflect(-lightDir, norm),
    //       spec = pow(max(dot(viewDir, reflectDir), 0.0), material.shininess),
    //       specular = light.specular * (spec * material.specular)
    vec3 specular = vec3(0.0);

    FragColor = vec4(ambient + diffuse + specular, 1.0);
}
