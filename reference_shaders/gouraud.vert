#version 120
// Reference Gouraud shading: the illumination model at each vertex; the rasteriser
// interpolates the colour across the triangle.

#ifndef NORMAL_MODEL_VIEW
#define NORMAL_MODEL_VIEW 0
#endif

#include "lighting.glsl"

attribute vec4 vPosition;
attribute vec3 vNormal;

uniform mat4 modelMatrix;
uniform mat4 viewMatrix;
uniform mat4 projMatrix;
uniform mat3 normalMatrix;
uniform vec4 lightPosition;   // world space

varying vec4 color;

void main()
{
    mat4 modelViewMatrix = viewMatrix * modelMatrix;
    vec4 vertexInEye = modelViewMatrix * vPosition;
    vec3 lightInEye = (viewMatrix * lightPosition).xyz;
#if NORMAL_MODEL_VIEW
    vec3 normalInEye = (modelViewMatrix * vec4(vNormal, 0.0)).xyz;
#else
    vec3 normalInEye = normalMatrix * vNormal;
#endif

    // Known mistakes (mistakes.yaml), for diagnosis only
#if defined(MISTAKE_LIGHT_WORLD)
    lightInEye = lightPosition.xyz;
#endif
#if defined(MISTAKE_LIGHT_MODEL)
    lightInEye = (modelViewMatrix * lightPosition).xyz;
#endif
#if defined(MISTAKE_NORMAL_UNTRANSFORMED)
    normalInEye = vNormal;
#endif

    color = vec4(illuminate(lightInEye, vertexInEye.xyz, normalInEye), 1.0);
    gl_Position = projMatrix * vertexInEye;
}
