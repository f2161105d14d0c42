#version 120
// Reference Phong shading, vertex stage: move everything to eye space and hand it to the
// fragment shader, exactly as the lecture's Phong vertex shader does (with its typos fixed).

#ifndef NORMAL_MODEL_VIEW
#define NORMAL_MODEL_VIEW 0   // 1: transform normals by the model-view matrix (the course skeleton)
#endif

attribute vec4 vPosition;     // model space, w = 1
attribute vec3 vNormal;       // model space, unit length

uniform mat4 modelMatrix;
uniform mat4 viewMatrix;
uniform mat4 projMatrix;
uniform mat3 normalMatrix;    // inverse transpose of the upper 3x3 of viewMatrix * modelMatrix
uniform vec4 lightPosition;   // world space

varying vec3 lPos;            // light position, eye space
varying vec3 vPos;            // surface point, eye space
varying vec3 vNorm;           // surface normal, eye space (not yet renormalised)

void main()
{
    mat4 modelViewMatrix = viewMatrix * modelMatrix;
    vec4 vertexInEye = modelViewMatrix * vPosition;

    lPos = (viewMatrix * lightPosition).xyz;
    vPos = vertexInEye.xyz;
#if NORMAL_MODEL_VIEW
    vNorm = (modelViewMatrix * vec4(vNormal, 0.0)).xyz;
#else
    vNorm = normalMatrix * vNormal;
#endif

    // Known mistakes (mistakes.yaml), for diagnosis only
#if defined(MISTAKE_LIGHT_WORLD)
    lPos = lightPosition.xyz;
#endif
#if defined(MISTAKE_LIGHT_MODEL)
    lPos = (modelViewMatrix * lightPosition).xyz;
#endif
#if defined(MISTAKE_NORMAL_UNTRANSFORMED)
    vNorm = vNormal;
#endif
#if defined(MISTAKE_NO_RENORMALIZE)
    vNorm = normalize(vNorm);   // unit length at the vertices only, as students then write it
#endif

    gl_Position = projMatrix * vertexInEye;
}
