#version 300 es
// Blinn-Phong shading per fragment, in the style of Angel and Shreiner's WebGL examples.
// The application sends ModelView, Projection and NormalMatrix, the light position in EYE
// coordinates, and the products of light and material (AmbientProduct = light ambient x
// material ambient, and so on). Pass the eye-space vectors on; normalise them per fragment.

in vec4 vPosition;
in vec3 vNormal;

uniform mat4 ModelView;
uniform mat4 Projection;
uniform mat3 NormalMatrix;
uniform vec4 LightPosition;   // eye coordinates

out vec3 fN;
out vec3 fL;
out vec3 fE;

void main()
{
    vec3 pos = (ModelView * vPosition).xyz;
    fN = NormalMatrix * vNormal;
    fL = LightPosition.xyz - pos;
    fE = -pos;                    // the eye sits at the origin of eye coordinates
    gl_Position = Projection * ModelView * vPosition;
}
