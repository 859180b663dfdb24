#include "node_common.glsl"
// hsv (generator/nodes/hsv.c): rotates the hue by hue_shift degrees and
// multiplies saturation and value, in Smith's HSV hexcone model ("Color
// Gamut Transform Pairs", SIGGRAPH 1978), with Sam Hocevar's branchless
// conversions ("Fast branchless RGB to HSV conversion in GLSL",
// lolengine.net, 2013). Saturation stays in [0, 1] (beyond 1 a channel
// would go negative); value may pass 1, the maps being scene-linear.
layout(binding = 8) uniform sampler2D input_in;
uniform bool has_input_in;
uniform float hue_shift;
uniform float saturation;
uniform float value;

vec3 rgb_to_hsv(vec3 c)
{
    vec4 k = vec4(0.0, -1.0 / 3.0, 2.0 / 3.0, -1.0);
    vec4 p = mix(vec4(c.bg, k.wz), vec4(c.gb, k.xy), step(c.b, c.g));
    vec4 q = mix(vec4(p.xyw, c.r), vec4(c.r, p.yzx), step(p.x, c.r));
    float d = q.x - min(q.w, q.y);
    return vec3(abs(q.z + (q.w - q.y) / (6.0 * d + 1e-10)), d / (q.x + 1e-10), q.x);
}

vec3 hsv_to_rgb(vec3 c)
{
    vec3 p = abs(fract(c.xxx + vec3(1.0, 2.0 / 3.0, 1.0 / 3.0)) * 6.0 - 3.0);
    return c.z * mix(vec3(1.0), clamp(p - 1.0, 0.0, 1.0), c.y);
}

vec4 evaluate(vec2 uv)
{
    vec4 c = textureLod(input_in, uv, 0.0);
    vec3 hsv = rgb_to_hsv(c.rgb);
    hsv.x += hue_shift / 360.0;  // hsv_to_rgb wraps the hue (fract)
    hsv.y = clamp(hsv.y * saturation, 0.0, 1.0);
    hsv.z *= value;
    return vec4(hsv_to_rgb(hsv), c.a);
}
