// solid (generator/nodes/solid.c): the colour everywhere. The framework has
// already decoded it from sRGB to scene-linear.
#include "node_common.glsl"

uniform vec3 colour;

vec4 evaluate(vec2 uv)
{
    return vec4(colour, 1.0);
}
