#version 120
// Reference Phong shading, fragment stage: the illumination model per pixel, with the
// interpolated normal renormalised (interpolation shortens it).

#ifndef LIGHTING_WORLD
#define LIGHTING_WORLD 0
#endif
#ifndef LIGHT_IN_EYE
#define LIGHT_IN_EYE 0
#endif

#include "lighting.glsl"

#if LIGHTING_WORLD
uniform vec4 cameraPosition;  // world space
#endif
#if LIGHTS
uniform mat4 viewMatrix;
uniform mat4 modelMatrix;
#endif

varying vec3 lPos;
varying vec3 vPos;
varying vec3 vNorm;

void main()
{
#if LIGHTING_WORLD
    vec3 eye = cameraPosition.xyz;
#else
    vec3 eye = vec3(0.0);
#endif
#if LIGHTS
    // the lights' positions to the lighting space, as the vertex stage takes the lecture's one
#if LIGHTING_WORLD || LIGHT_IN_EYE || defined(MISTAKE_LIGHT_WORLD)
    mat4 toSpace = mat4(1.0);
#elif defined(MISTAKE_LIGHT_MODEL)
    mat4 toSpace = viewMatrix * modelMatrix;
#else
    mat4 toSpace = viewMatrix;
#endif
    gl_FragColor = vec4(illuminate_all(toSpace, vPos, vNorm, eye), 1.0);
#else
    gl_FragColor = vec4(illuminate(lPos, vPos, vNorm, eye), 1.0);
#endif
}
