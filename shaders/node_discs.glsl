// discs (generator/nodes/discs.c): random sparse placement on a tileable
// grid (the "jittered grid" of Worley 1996): each cell, with probability
// `probability`, holds one disc centred anywhere in it. A disc of radius at
// most one cell reaches only its neighbours, so 3x3 cells cover a texel;
// overlapping discs take the maximum.
#include "node_common.glsl"
#include "noise.glsl"

uniform int cells;
uniform float radius;         // fraction of a cell
uniform float radius_jitter;  // random shrink, 0..1
uniform float probability;
uniform float softness;       // edge width, fraction of the radius
uniform int shape;            // 0 flat, 1 dome, 2 ring

// Height at d = distance / radius: 1 inside, 0 outside, soft at the edge.
float profile(float d)
{
    float edge = clamp((1.0 - d) / max(softness, 1e-4), 0.0, 1.0);
    if (shape == 1)
        return edge * sqrt(max(1.0 - d * d, 0.0));  // hemisphere
    if (shape == 2)
        return edge * mix(0.25, 1.0, smoothstep(0.2, 0.75, d));  // cup + rim
    return edge;
}

vec4 evaluate(vec2 uv)
{
    int period = max(cells, 1);
    vec2 p = uv * float(period);
    ivec2 base = ivec2(floor(p));
    float value = 0.0;
    for (int y = -1; y <= 1; y++)
        for (int x = -1; x <= 1; x++) {
            ivec2 c = base + ivec2(x, y);
            ivec2 wrapped = noise_wrap(c, period);
            vec3 r = noise_random3(wrapped, node_seed);  // xy centre, z presence
            if (r.z >= probability)
                continue;
            float shrink = noise_random(wrapped, node_seed ^ 0x68E31DA4u);
            float rad = radius * (1.0 - radius_jitter * shrink);
            float d = distance(p, vec2(c) + r.xy) / max(rad, 1e-6);
            value = max(value, profile(d));
        }
    return vec4(vec3(value), 1.0);
}
