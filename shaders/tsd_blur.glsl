// Texture-space diffusion (thesis 2.3.2, after d'Eon et al. 2007): one
// separable Gaussian over the lightmap, in u then in v, its kernel size in
// texels given by the translucency parameter (5.3). Every tap is weighted by
// the sample's coverage (alpha) and the sum renormalised, so the background
// around UV charts never leaks in (Figure 12). Both passes weight by the
// chart coverage of the rasterised lightmap; the u pass keeps it in alpha.
// The v pass marks every texel that received skin (alpha 1), so texels just
// outside a chart carry the blurred skin beside them and bilinear lookups
// at chart edges do not darken.
layout(local_size_x = 8, local_size_y = 8) in;

layout(binding = 8) uniform sampler2D source;
layout(rgba16f, binding = 0) writeonly uniform image2D target;
uniform ivec2 step_direction;  // (1, 0) for u, (0, 1) for v
uniform int radius;            // (kernel size - 1) / 2
uniform float sigma;           // kernel size / 6: the kernel spans +-3 sigma
uniform bool mark_reached;     // the v pass: alpha = 1 where any skin arrived

void main()
{
    ivec2 texel = ivec2(gl_GlobalInvocationID.xy);
    ivec2 size = imageSize(target);
    if (any(greaterThanEqual(texel, size)))
        return;
    vec3 sum = vec3(0.0);
    float weight_sum = 0.0;
    float coverage = texelFetch(source, texel, 0).a;
    for (int i = -radius; i <= radius; i++) {
        ivec2 at = clamp(texel + i * step_direction, ivec2(0), size - 1);
        vec4 sample_value = texelFetch(source, at, 0);
        float weight = exp(-0.5 * float(i * i) / (sigma * sigma)) * sample_value.a;
        sum += weight * sample_value.rgb;
        weight_sum += weight;
    }
    vec3 blurred = weight_sum > 0.0 ? sum / weight_sum : vec3(0.0);
    float alpha = mark_reached ? (weight_sum > 0.0 ? 1.0 : 0.0) : coverage;
    imageStore(target, texel, vec4(blurred, alpha));
}
