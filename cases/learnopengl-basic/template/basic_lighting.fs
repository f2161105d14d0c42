#version 330 core
out vec4 FragColor;

in vec3 Normal;
in vec3 FragPos;

uniform vec3 lightPos;
uniform vec3 viewPos;
uniform vec3 lightColor;
uniform vec3 objectColor;

void main()
{
    float ambientStrength = 0.1;
    vec3 ambient = ambientStrength * lightColor;

    vec3 norm = normalize(Normal);
    vec3 lightDir = normalize(lightPos - FragPos);
    float diff = max(dot(norm, lightDir), 0.0);
    vec3 diffuse = diff * lightColor;

    // TODO: the specular term, with specularStrength = 0.5 and the exponent 32:
    //       viewDir = normalize(viewPos - FragPos), reflectDir = reflect(-lightDir, norm),
    //       spec = pow(max(dot(viewDir, reflectDir), 0.0), 32), specular = specularStrength * spec * lightColor
    vec3 specular = vec3(0.0);

    vec3 result = (ambient + diffuse + specular) * objectColor;
    FragColor = vec4(result, 1.0);
}
