#include "node_common.glsl"
// height_to_normal (generator/nodes/height_to_normal.c): the tangent-space
// normal of the height field (red channel), OpenGL convention (+x = +u,
// +y = +v, "Y up"), encoded n * 0.5 + 0.5. As in shaders/bump.glsl, the
// slope is a central difference one texel apart taken per UV unit, with
// heights in units of 1/128 of the UV square:
//   s = strength / 128 * (dh/du, dh/dv),   n = normalize(-s.x, -s.y, 1)
// so the map looks the same at any resolution, and at strength 1 the
// renderer's normal-map path (which scales n.xy by the bumpiness) gives the
// same normals as bump mapping this height directly.
layout(binding = 8) uniform sampler2D input_height;
uniform bool has_input_height;
uniform float strength;

const float HEIGHT_UV_SCALE = 1.0 / 128.0;  // bump.glsl's BUMP_UV_SCALE

float height_at(vec2 uv)
{
    return textureLod(input_height, uv, 0.0).r;
}

vec4 evaluate(vec2 uv)
{
    float texel = 1.0 / float(node_size);
    float du = height_at(uv + vec2(texel, 0.0)) - height_at(uv - vec2(texel, 0.0));
    float dv = height_at(uv + vec2(0.0, texel)) - height_at(uv - vec2(0.0, texel));
    vec2 s = strength * HEIGHT_UV_SCALE * vec2(du, dv) / (2.0 * texel);
    return vec4(normalize(vec3(-s, 1.0)) * 0.5 + 0.5, 1.0);
}
