#version 120
// Reference Phong shading, fragment stage: the illumination model per pixel, with the
// interpolated normal renormalised (interpolation shortens it).

#ifndef LIGHTING_WORLD
#define LIGHTING_WORLD 0
#endif

#include "lighting.glsl"

#if LIGHTING_WORLD
uniform vec4 cameraPosition;  // world space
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
    gl_FragColor = vec4(illuminate(lPos, vPos, vNorm, eye), 1.0);
}
