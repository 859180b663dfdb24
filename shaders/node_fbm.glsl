// fbm (generator/nodes/fbm.c): fractal Brownian motion (noise.glsl's
// noise_fbm) with `scale` lattice cells per UV side, so the first octave
// tiles with period `scale` and every finer octave with twice that.
#include "node_common.glsl"
#include "noise.glsl"

uniform int basis;    // 0 value, 1 perlin
uniform int scale;    // features of the first octave per UV side
uniform int octaves;
uniform float gain;

vec4 evaluate(vec2 uv)
{
    int period = max(scale, 1);
    float n = noise_fbm(uv * float(period), period, clamp(octaves, 1, 10), gain,
                        basis, node_seed);
    // noise_fbm is in [-1, 1]: map to a grey in [0, 1].
    return vec4(vec3(clamp(0.5 + 0.5 * n, 0.0, 1.0)), 1.0);
}
