#include "node_common.glsl"
// transform (generator/nodes/transform.c): the input image scaled by
// `scale` and rotated counter-clockwise by `rotation` degrees about its
// centre, then moved by `offset` (UV units of one tile), repeated
// tile_count times across the UV square. Each output point is mapped back
// to the input by the inverse steps in reverse order:
//   p = fract(uv * tile_count) - offset - 0.5
//   in(R(-rotation) p / scale + 0.5)
// The input repeats, so the result tiles for any offset, scales of 1/k and
// rotations by multiples of 90 degrees.
layout(binding = 8) uniform sampler2D input_in;
uniform bool has_input_in;
uniform vec2 scale;
uniform vec2 offset;
uniform float rotation;
uniform int tile_count;

vec4 evaluate(vec2 uv)
{
    vec2 p = fract(uv * float(max(tile_count, 1))) - offset - 0.5;
    float c = cos(radians(rotation));
    float s = sin(radians(rotation));
    p = vec2(c * p.x + s * p.y, -s * p.x + c * p.y);  // R(-rotation) p
    return textureLod(input_in, p / scale + 0.5, 0.0);
}
