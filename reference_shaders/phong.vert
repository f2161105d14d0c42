#version 120
// Reference Phong shading, vertex stage: move everything to the lighting space and hand it to the
// fragment shader, exactly as the lecture's Phong vertex shader does (with its typos fixed).

#ifndef NORMAL_MODEL_VIEW
#define NORMAL_MODEL_VIEW 0   // 1: transform normals by the model-view matrix (the course skeleton)
#endif
#ifndef LIGHT_IN_EYE
#define LIGHT_IN_EYE 0        // 1: the framework sends the light position in eye space already (Angel's)
#endif
#ifndef LIGHTING_WORLD
#define LIGHTING_WORLD 0      // 1: light in world space, the eye position sent (LearnOpenGL's)
#endif

attribute vec4 vPosition;     // model space, w = 1
attribute vec3 vNormal;       // model space, unit length

uniform mat4 modelMatrix;
uniform mat4 viewMatrix;
uniform mat4 projMatrix;
uniform mat3 normalMatrix;    // inverse transpose of the upper 3x3 of the matrix to the lighting space
uniform vec4 lightPosition;   // world space (eye space with LIGHT_IN_EYE)

varying vec3 lPos;            // light position, lighting space
varying vec3 vPos;            // surface point, lighting space
varying vec3 vNorm;           // surface normal, lighting space (not yet renormalised)

void main()
{
    mat4 modelViewMatrix = viewMatrix * modelMatrix;
    vec4 vertexInEye = modelViewMatrix * vPosition;

#if LIGHTING_WORLD
    lPos = lightPosition.xyz;
    vPos = (modelMatrix * vPosition).xyz;
#if NORMAL_MODEL_VIEW
    vNorm = mat3(modelMatrix) * vNormal;
#else
    vNorm = normalMatrix * vNormal;
#endif
#else
#if LIGHT_IN_EYE
    lPos = lightPosition.xyz;
#else
    lPos = (viewMatrix * lightPosition).xyz;
#endif
    vPos = vertexInEye.xyz;
#if NORMAL_MODEL_VIEW
    vNorm = (modelViewMatrix * vec4(vNormal, 0.0)).xyz;
#else
    vNorm = normalMatrix * vNormal;
#endif
#endif
#if defined(NORMALIZE_VERTEX)
    vNorm = normalize(vNorm);   // normalised per vertex, then interpolated (the course's skeleton)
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
#if defined(MISTAKE_NORMAL_NOT_INVERSE)
#if LIGHTING_WORLD
    vNorm = mat3(modelMatrix) * vNormal;
#else
    vNorm = (modelViewMatrix * vec4(vNormal, 0.0)).xyz;
#endif
#endif
#if defined(MISTAKE_POSITION_MODEL)
    vPos = vPosition.xyz;
#endif
#if defined(MISTAKE_NO_RENORMALIZE)
    vNorm = normalize(vNorm);   // unit length at the vertices only, as students then write it
#endif
#if defined(MISTAKE_L_PER_VERTEX)
    lPos = vPos + normalize(lPos - vPos);   // L normalised per vertex, then interpolated
#endif

    gl_Position = projMatrix * vertexInEye;
}
