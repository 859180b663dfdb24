#include "node_common.glsl"
// levels (generator/nodes/levels.c), as Photoshop's Levels, the same for
// each of r, g and b (alpha passes through):
//   t = clamp((x - in_low) / max(in_high - in_low, 1e-6), 0, 1)
//   out = mix(out_low, out_high, pow(t, 1 / gamma))
// gamma > 1 lifts the midtones, like Photoshop's middle slider; the max()
// makes in_high <= in_low a hard threshold at in_low instead of a NaN.
layout(binding = 8) uniform sampler2D input_in;
uniform bool has_input_in;
uniform float in_low;
uniform float in_high;
uniform float gamma;
uniform float out_low;
uniform float out_high;

vec4 evaluate(vec2 uv)
{
    vec4 c = textureLod(input_in, uv, 0.0);
    vec3 t = clamp((c.rgb - in_low) / max(in_high - in_low, 1e-6), 0.0, 1.0);
    return vec4(mix(vec3(out_low), vec3(out_high), pow(t, vec3(1.0 / gamma))), c.a);
}
