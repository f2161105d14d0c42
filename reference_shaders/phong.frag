#version 120
// Reference Phong shading, fragment stage: the illumination model per pixel, with the
// interpolated normal renormalised (interpolation shortens it).

#include "lighting.glsl"

varying vec3 lPos;
varying vec3 vPos;
varying vec3 vNorm;

void main()
{
    gl_FragColor = vec4(illuminate(lPos, vPos, vNorm), 1.0);
}
