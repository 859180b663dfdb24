// worley (generator/nodes/worley.c): Worley 1996 cellular noise, distances
// in cell sizes, so F1 is 0 at the feature points and the look is the same
// at any resolution. Not clamped: F2 (and, with full jitter, rarely F1)
// can pass 1.
#include "node_common.glsl"
#include "noise.glsl"

uniform int cells;    // per UV side; also the period
uniform float jitter;
uniform int mode;     // 0 f1, 1 f2, 2 f2_minus_f1

vec4 evaluate(vec2 uv)
{
    int period = max(cells, 1);
    noise_cell_result r = noise_worley(uv * float(period), period, jitter, node_seed);
    float value = mode == 0 ? r.f1 : (mode == 1 ? r.f2 : r.f2 - r.f1);
    return vec4(vec3(value), 1.0);
}
