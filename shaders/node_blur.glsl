#include "node_common.glsl"
// blur (generator/nodes/blur.c): a Gaussian of standard deviation
// radius / 3 (the kernel is cut at radius, three sigma), in UV units so it
// looks the same at any resolution. One pass over a fixed budget of at most
// 15 x 15 taps: the 2D Gaussian is the product of two 1D ones, so this is
// the separable two-pass blur with the same taps done at once. The taps lie
// radius / n apart, n = the radius in texels rounded up, at most 7: up to a
// radius of 7 texels every texel is reached; beyond, the bilinear taps
// spread over the radius. The weights are normalised, so a constant stays
// constant; the input repeats, so the blur wraps and tiling is kept.
layout(binding = 8) uniform sampler2D input_in;
uniform bool has_input_in;
uniform float radius;

vec4 evaluate(vec2 uv)
{
    int n = min(7, int(ceil(radius * float(node_size))));
    if (n <= 0)
        return textureLod(input_in, uv, 0.0);
    float spacing = radius / float(n);
    vec4 sum = vec4(0.0);
    float total = 0.0;
    for (int j = -n; j <= n; j++) {
        for (int i = -n; i <= n; i++) {
            // exp(-d^2 / (2 sigma^2)) with d = |(i, j)| * spacing, sigma = n * spacing / 3
            float w = exp(-4.5 * float(i * i + j * j) / float(n * n));
            sum += w * textureLod(input_in, uv + vec2(i, j) * spacing, 0.0);
            total += w;
        }
    }
    return sum / total;
}
