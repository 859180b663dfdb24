#include "node_common.glsl"
// curvature (generator/nodes/curvature.c): a cavity map from the Laplacian
// of the height (red channel) at `radius` UV units, with the isotropic
// 9-point stencil (axial neighbours weighted 4, diagonal ones 1; Patra and
// Karttunen, "Stencils with isotropic discretization error for differential
// operators", 2006):
//   ring = (4 * sum(axial) + sum(diagonal)) / 20,  ring - h = 0.3 r^2 lap(h)
//   out  = clamp(0.5 + strength * (h - ring), 0, 1)
// 0.5 where flat or evenly sloped, lower in cavities (h below its
// surroundings, lap > 0), higher on ridges. Sampling at a UV distance keeps
// it the same at any resolution; the input repeats, so it wraps.
layout(binding = 8) uniform sampler2D input_height;
uniform bool has_input_height;
uniform float radius;
uniform float strength;

float height_at(vec2 uv)
{
    return textureLod(input_height, uv, 0.0).r;
}

vec4 evaluate(vec2 uv)
{
    vec2 r = vec2(radius, 0.0);
    float axial = height_at(uv + r.xy) + height_at(uv - r.xy)
                + height_at(uv + r.yx) + height_at(uv - r.yx);
    float diagonal = height_at(uv + r.xx) + height_at(uv - r.xx)
                   + height_at(uv + vec2(radius, -radius)) + height_at(uv - vec2(radius, -radius));
    float h = height_at(uv);
    float ring = (4.0 * axial + diagonal) / 20.0;
    return vec4(vec3(clamp(0.5 + strength * (h - ring), 0.0, 1.0)), 1.0);
}
