#version 120
// Reference Gouraud shading, fragment stage: the interpolated vertex colour, nothing more.

varying vec4 color;

void main()
{
    gl_FragColor = color;
}
