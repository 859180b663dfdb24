// The diffused light at a lightmap texel: the irradiance blurred by each
// Gaussian of the profile (renderer/pass_skin_diffusion.c leaves one layer
// of profile_gaussians each) summed with the Gaussians' RGB weights, d'Eon and
// Luebke's sum of Gaussians (GPU Gems 3 ch. 14). It is summed where it is
// read, the composition reading only the texels the frame shows, not by
// every blur pass into a sum over the whole lightmap: that sum's read and
// write were about a quarter of the diffusion's memory traffic
// (docs/renderer.md, "The Gaussians summed where they are read"). The
// wide ones, from profile_first_half on, are made at half the size, and
// read summed, one texture (profile_half_sum).
#include "bilinear_footprint.glsl"

layout(binding = 13) uniform sampler2DArray profile_gaussians;
layout(binding = 15) uniform sampler2D profile_half_sum; // skin_diffusion_half_sum.glsl
uniform int profile_gaussian_count;
uniform int profile_first_half;
uniform vec3 profile_gaussian_weight[8];
uniform vec3 profile_half_weight; // the half-size Gaussians' weights summed

// The half-size Gaussians' weighted sum at a point of the lightmap (0..1
// coordinates), bilinear: by the texture unit where skin covers all four
// texels around it, else weighing the four by hand by their coverage (as
// compose_inputs.glsl's lightmap_bilinear does), else, where none of them
// is skin (a sliver of a chart under half-size texels of another),
// `nearest`, the last full-size Gaussian, under their weights.
vec3 half_size_light(vec2 lightmap_point, vec3 nearest)
{
    if (profile_first_half >= profile_gaussian_count)
        return vec3(0.0);
    vec4 alpha = textureGather(profile_half_sum, lightmap_point, 3);
    if (all(greaterThan(alpha, vec4(0.0))))
        return texture(profile_half_sum, lightmap_point).rgb;
    bilinear_footprint footprint =
        bilinear_footprint_at(lightmap_point, textureSize(profile_half_sum, 0));
    vec3 sum = vec3(0.0);
    float weight_sum = 0.0;
    for (int i = 0; i < 4; i++) {
        vec4 texel = texelFetch(profile_half_sum, footprint.at[i], 0);
        float weight = texel.a > 0.0 ? footprint.weight[i] : 0.0;
        sum += weight * texel.rgb;
        weight_sum += weight;
    }
    return weight_sum > 0.0 ? sum / weight_sum : profile_half_weight * nearest;
}

// rgb: the diffused light; a: 1 on skin (a Gaussian's alpha is its chart +
// 1), 0 elsewhere.
vec4 diffused_texel(ivec2 texel)
{
    vec4 sum = vec4(0.0), gaussian = vec4(0.0);
    for (int g = 0; g < min(profile_gaussian_count, profile_first_half); g++) {
        gaussian = texelFetch(profile_gaussians, ivec3(texel, g), 0);
        sum += vec4(profile_gaussian_weight[g] * gaussian.rgb, gaussian.a);
    }
    if (sum.a > 0.0)
        sum.rgb += half_size_light((vec2(texel) + 0.5) / vec2(textureSize(profile_gaussians, 0).xy),
                                   gaussian.rgb);
    return vec4(sum.rgb, sum.a > 0.0 ? 1.0 : 0.0);
}
