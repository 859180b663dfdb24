#include "node_common.glsl"
// blend (generator/nodes/blend.c): a is the base, b the layer. Per rgb
// channel, f(a, b) by mode (the usual Photoshop/Substance definitions):
//   0 mix           f = b
//   1 multiply      f = a * b
//   2 screen        f = 1 - (1 - a) * (1 - b)
//   3 overlay       f = a < 0.5 ? 2 * a * b : 1 - 2 * (1 - a) * (1 - b)
//   4 add           f = a + b            (no clamping: maps are float)
//   5 subtract      f = a - b
//   6 min           f = min(a, b)
//   7 max           f = max(a, b)
//   8 height_blend  f = mix(a, b, t), t = clamp((b.r - a.r) / w + 0.5, 0, 1),
//                   w = max(1 - contrast, 1/256): b shows where its height (red)
//                   stands above a's, across an edge w height units wide
//                   (height-based blending as in Substance's Height Blend and
//                   Mishkinis, "Advanced Terrain Texture Splatting", 2013).
// Then, with o = clamp(opacity * mask.r, 0, 1) (mask.r = 1 when unconnected):
//   out.rgb = mix(a.rgb, f, o) = a * (1 - o) + f * o,  out.a = mix(a.a, b.a, o).
layout(binding = 8) uniform sampler2D input_a;
layout(binding = 9) uniform sampler2D input_b;
layout(binding = 10) uniform sampler2D input_mask;
uniform bool has_input_a;
uniform bool has_input_b;
uniform bool has_input_mask;
uniform int mode;
uniform float opacity;
uniform float contrast;

vec3 blended(vec3 a, vec3 b)
{
    switch (mode) {
    case 1: return a * b;
    case 2: return 1.0 - (1.0 - a) * (1.0 - b);
    case 3: return mix(1.0 - 2.0 * (1.0 - a) * (1.0 - b), 2.0 * a * b, lessThan(a, vec3(0.5)));
    case 4: return a + b;
    case 5: return a - b;
    case 6: return min(a, b);
    case 7: return max(a, b);
    case 8: {
        float w = max(1.0 - contrast, 1.0 / 256.0);
        return mix(a, b, clamp((b.r - a.r) / w + 0.5, 0.0, 1.0));
    }
    default: return b;
    }
}

vec4 evaluate(vec2 uv)
{
    vec4 a = textureLod(input_a, uv, 0.0);
    vec4 b = textureLod(input_b, uv, 0.0);
    float mask = has_input_mask ? textureLod(input_mask, uv, 0.0).r : 1.0;
    float o = clamp(opacity * mask, 0.0, 1.0);
    return vec4(mix(a.rgb, blended(a.rgb, b.rgb), o), mix(a.a, b.a, o));
}
