// wrinkles (generator/nodes/wrinkles.c): ridged (Musgrave) sums of Gabor
// noise (noise.glsl, Lagae et al. 2009). A Gabor kernel is a cosine across
// the creases under an envelope about one cell wide, so its zero crossings
// are creases one cell long; 1 - |n| puts a sharp ridge on each crossing.
// The cell grid (a whole number per UV side, so it tiles) is sized so that
// a cell is `anisotropy` crease spacings long; a cosine crosses zero twice
// per cycle, hence scale / 2 cycles per UV.
#include "node_common.glsl"
#include "noise.glsl"

uniform float angle;       // the creases' direction, degrees from +u toward +v
uniform float scale;       // creases per UV across the direction
uniform float anisotropy;  // crease length / crease spacing
uniform int octaves;

vec4 evaluate(vec2 uv)
{
    float a = radians(angle);
    vec2 across = vec2(-sin(a), cos(a));  // the cosine runs across the creases
    int period = max(int(round(scale / max(anisotropy, 1.0))), 1);
    float frequency = 0.5 * scale / float(period);  // cycles per cell
    float sum = 0.0, amplitude = 1.0, total = 0.0;
    for (int i = 0; i < clamp(octaves, 1, 6); i++) {
        float n = noise_gabor(uv * float(period), period, across, frequency, 6,
                              node_seed + uint(i) * 0x9E3779B9u);
        // Unit-variance noise: |n| / 2 stays below 1 almost everywhere.
        float ridge = clamp(1.0 - 0.5 * abs(n), 0.0, 1.0);
        sum += amplitude * ridge * ridge;  // squared: sharper creases
        total += amplitude;
        amplitude *= 0.5;
        period *= 2;  // twice as many cells, same cycles per cell
    }
    return vec4(vec3(sum / total), 1.0);
}
