#version 120
// The 2015-2021 framework's Gouraud shading: the whole model lit per vertex (the starting point).

attribute vec4 vPosition;
attribute vec3 vNormal;

// transformation parameters sent by the framework
uniform vec3 theta;     // rotation about x, y, z in degrees
uniform vec3 trans;
uniform vec3 scale;

// camera
uniform vec3 cPosition;
uniform vec3 cLookAt;
uniform vec3 cUp;

// view volume
uniform float left;
uniform float right;
uniform float top;
uniform float bottom;
uniform float near;
uniform float far;

uniform vec4 lightPosition;   // world space
uniform vec4 lightColor;
uniform vec4 ambientLight;
uniform vec4 ambientColor;
uniform vec4 diffuseColor;
uniform vec4 specularColor;
uniform float specExp;
uniform float ka;
uniform float kd;
uniform float ks;

varying vec4 colour;          // lit here, per vertex: the rasteriser interpolates it

void main()
{
    // model matrix: scale, rotate z, rotate y, rotate x, translate
    vec3 angles = radians(theta);
    vec3 c = cos(angles);
    vec3 s = sin(angles);

    mat4 rx = mat4(1.0,  0.0,  0.0, 0.0,
                   0.0,  c.x,  s.x, 0.0,
                   0.0, -s.x,  c.x, 0.0,
                   0.0,  0.0,  0.0, 1.0);
    mat4 ry = mat4(c.y, 0.0, -s.y, 0.0,
                   0.0, 1.0,  0.0, 0.0,
                   s.y, 0.0,  c.y, 0.0,
                   0.0, 0.0,  0.0, 1.0);
    mat4 rz = mat4( c.z, s.z, 0.0, 0.0,
                   -s.z, c.z, 0.0, 0.0,
                    0.0, 0.0, 1.0, 0.0,
                    0.0, 0.0, 0.0, 1.0);
    mat4 tm = mat4(1.0, 0.0, 0.0, 0.0,
                   0.0, 1.0, 0.0, 0.0,
                   0.0, 0.0, 1.0, 0.0,
                   trans.x, trans.y, trans.z, 1.0);
    mat4 sm = mat4(scale.x, 0.0, 0.0, 0.0,
                   0.0, scale.y, 0.0, 0.0,
                   0.0, 0.0, scale.z, 0.0,
                   0.0, 0.0, 0.0, 1.0);
    mat4 modelMat = tm * rx * ry * rz * sm;

    // view matrix (look-at)
    vec3 n = normalize(cPosition - cLookAt);
    vec3 u = normalize(cross(cUp, n));
    vec3 v = normalize(cross(n, u));
    mat4 viewMat = mat4(u.x, v.x, n.x, 0.0,
                        u.y, v.y, n.y, 0.0,
                        u.z, v.z, n.z, 0.0,
                        -dot(u, cPosition), -dot(v, cPosition), -dot(n, cPosition), 1.0);

    // projection matrix (frustum)
    mat4 projMat = mat4(2.0 * near / (right - left), 0.0, 0.0, 0.0,
                        0.0, 2.0 * near / (top - bottom), 0.0, 0.0,
                        (right + left) / (right - left), (top + bottom) / (top - bottom), -(far + near) / (far - near), -1.0,
                        0.0, 0.0, -2.0 * far * near / (far - near), 0.0);

    mat4 modelView = viewMat * modelMat;
    vec4 vertexInEye = modelView * vPosition;

    vec3 P = vertexInEye.xyz;
    vec3 N = normalize((modelView * vec4(vNormal, 0.0)).xyz);   // no inverse() in GLSL 1.20
    vec3 L = normalize((viewMat * lightPosition).xyz - P);
    vec3 V = normalize(-P);
    vec3 R = reflect(-L, N);

    vec4 ambient = ka * ambientColor * ambientLight;
    vec4 diffuse = kd * diffuseColor * lightColor * max(dot(N, L), 0.0);
    // TODO: the specular term, ks * specularColor * lightColor * (R . V)^specExp, R . V clamped at 0
    vec4 specular = vec4(0.0);
    colour = vec4((ambient + diffuse + specular).rgb, 1.0);

    gl_Position = projMat * vertexInEye;
}
