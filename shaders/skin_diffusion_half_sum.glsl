// Skin diffusion's last step where its wide Gaussians are at half size
// (renderer/pass_skin_diffusion.c): their sum with the profile's weights,
// so that the composition filters one texture for all of them
// (profile_gaussians.glsl) instead of one a layer. a: the chart + 1, as
// the layers have it.
layout(local_size_x = 8, local_size_y = 8) in;

layout(binding = 14) uniform sampler2DArray gaussians_half;
layout(rgba32f, binding = 0) writeonly uniform image2D half_sum;
uniform int profile_gaussian_count;
uniform int profile_first_half;
uniform vec3 profile_gaussian_weight[8];

void main()
{
    ivec2 texel = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(texel, imageSize(half_sum))))
        return;
    vec3 sum = vec3(0.0);
    for (int g = profile_first_half; g < profile_gaussian_count; g++)
        sum += profile_gaussian_weight[g] * texelFetch(gaussians_half, ivec3(texel, g), 0).rgb;
    imageStore(half_sum, texel,
               vec4(sum, texelFetch(gaussians_half, ivec3(texel, profile_first_half), 0).a));
}
