#version 120

// Phong shading, vertex shader.
// Moves the vertex, its normal and the light into eye space and hands them to the
// fragment shader, which does the lighting for every pixel.

// Vertex position (in model space)
attribute vec4 vPosition;

// Normal vector at vertex (in model space)
attribute vec3 vNormal;

// Model, view and projection matrices (set by the framework)
uniform mat4 modelMatrix;
uniform mat4 viewMatrix;
uniform mat4 projMatrix;

// Inverse transpose of the upper 3x3 of viewMatrix * modelMatrix: transforms normals
// correctly even when the model is scaled unevenly (GLSL 1.20 has no inverse()).
uniform mat3 normalMatrix;

// Light position is given in world space
uniform vec4 lightPosition;

// Vectors and points passed to the fragment shader, in eye space
varying vec3 lPos;
varying vec3 vPos;
varying vec3 vNorm;

void main()
{
    mat4 modelViewMatrix = viewMatrix * modelMatrix;

    vec4 vertexInEye = modelViewMatrix * vPosition;
    vec4 lightInEye = viewMatrix * lightPosition;

    lPos = lightInEye.xyz;
    vPos = vertexInEye.xyz;
    vNorm = normalMatrix * vNormal;

    // convert to clip space (like a vertex shader should)
    gl_Position = projMatrix * vertexInEye;
}
