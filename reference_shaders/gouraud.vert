#version 120
// Reference Gouraud shading: the illumination model at each vertex; the rasteriser
// interpolates the colour across the triangle.

#ifndef NORMAL_MODEL_VIEW
#define NORMAL_MODEL_VIEW 0
#endif
#ifndef LIGHT_IN_EYE
#define LIGHT_IN_EYE 0
#endif
#ifndef LIGHTING_WORLD
#define LIGHTING_WORLD 0
#endif

#include "lighting.glsl"

attribute vec4 vPosition;
attribute vec3 vNormal;

uniform mat4 modelMatrix;
uniform mat4 viewMatrix;
uniform mat4 projMatrix;
uniform mat3 normalMatrix;
uniform vec4 lightPosition;   // world space (eye space with LIGHT_IN_EYE)
#if LIGHTING_WORLD
uniform vec4 cameraPosition;  // world space
#endif

varying vec4 color;

void main()
{
    mat4 modelViewMatrix = viewMatrix * modelMatrix;
    vec4 vertexInEye = modelViewMatrix * vPosition;
#if LIGHTING_WORLD
    vec3 lightInEye = lightPosition.xyz;          // "in eye" read as "in the lighting space"
    vec3 point = (modelMatrix * vPosition).xyz;
    vec3 eye = cameraPosition.xyz;
#if NORMAL_MODEL_VIEW
    vec3 normalInEye = mat3(modelMatrix) * vNormal;
#else
    vec3 normalInEye = normalMatrix * vNormal;
#endif
#else
#if LIGHT_IN_EYE
    vec3 lightInEye = lightPosition.xyz;
#else
    vec3 lightInEye = (viewMatrix * lightPosition).xyz;
#endif
    vec3 point = vertexInEye.xyz;
    vec3 eye = vec3(0.0);
#if NORMAL_MODEL_VIEW
    vec3 normalInEye = (modelViewMatrix * vec4(vNormal, 0.0)).xyz;
#else
    vec3 normalInEye = normalMatrix * vNormal;
#endif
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
#if defined(MISTAKE_NORMAL_NOT_INVERSE)
#if LIGHTING_WORLD
    normalInEye = mat3(modelMatrix) * vNormal;
#else
    normalInEye = (modelViewMatrix * vec4(vNormal, 0.0)).xyz;
#endif
#endif
#if defined(MISTAKE_POSITION_MODEL)
    point = vPosition.xyz;
#endif

#if LIGHTS
#if LIGHTING_WORLD || LIGHT_IN_EYE || defined(MISTAKE_LIGHT_WORLD)
    mat4 toSpace = mat4(1.0);
#elif defined(MISTAKE_LIGHT_MODEL)
    mat4 toSpace = modelViewMatrix;
#else
    mat4 toSpace = viewMatrix;
#endif
    color = vec4(illuminate_all(toSpace, point, normalInEye, eye), 1.0);
#else
    color = vec4(illuminate(lightInEye, point, normalInEye, eye), 1.0);
#endif
    gl_Position = projMatrix * vertexInEye;
}
