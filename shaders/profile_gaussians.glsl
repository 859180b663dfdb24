// The diffused light at a lightmap texel: the irradiance blurred by each
// Gaussian of the profile (renderer/pass_skin_diffusion.c leaves one layer
// of this array each) summed with the Gaussians' RGB weights, d'Eon and
// Luebke's sum of Gaussians (GPU Gems 3 ch. 14). It is summed where it is
// read, the composition reading only the texels the frame shows, not by
// every blur pass into a sum over the whole lightmap: that sum's read and
// write were about a quarter of the diffusion's memory traffic
// (docs/renderer.md, "The Gaussians summed where they are read").
layout(binding = 13) uniform sampler2DArray profile_gaussians;
uniform int profile_gaussian_count;
uniform vec3 profile_gaussian_weight[8];

// rgb: the diffused light; a: 1 on skin (a Gaussian's alpha is its chart +
// 1), 0 elsewhere.
vec4 diffused_texel(ivec2 texel)
{
    vec4 sum = vec4(0.0);
    for (int g = 0; g < profile_gaussian_count; g++) {
        vec4 gaussian = texelFetch(profile_gaussians, ivec3(texel, g), 0);
        sum += vec4(profile_gaussian_weight[g] * gaussian.rgb, gaussian.a);
    }
    return vec4(sum.rgb, sum.a > 0.0 ? 1.0 : 0.0);
}
