#include "node_common.glsl"
// warp (generator/nodes/warp.c): domain distortion (Perlin, "An Image
// Synthesizer", SIGGRAPH 1985; Quilez, "Domain Warping", 2002): the input is
// read at uv moved by the warp field's red and green channels, centred on
// 0.5 and scaled so that 0 and 1 move by -strength and +strength UV units:
//   out(uv) = in(uv + (by.rg - 0.5) * 2 * strength)
// The input repeats, so where the warp field tiles the result tiles too.
layout(binding = 8) uniform sampler2D input_in;
layout(binding = 9) uniform sampler2D input_by;
uniform bool has_input_in;
uniform bool has_input_by;
uniform float strength;

vec4 evaluate(vec2 uv)
{
    vec2 offset = (textureLod(input_by, uv, 0.0).rg - 0.5) * 2.0 * strength;
    return textureLod(input_in, uv + offset, 0.0);
}
