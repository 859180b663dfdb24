// The diffused lightmap as one texture, for the lightmap-blurred view alone
// (the composition sums the Gaussians where it reads them:
// shaders/profile_gaussians.glsl).
layout(local_size_x = 8, local_size_y = 8) in;

#include "profile_gaussians.glsl"

layout(rgba16f, binding = 0) writeonly uniform image2D diffused;

void main()
{
    ivec2 texel = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(texel, imageSize(diffused))))
        return;
    imageStore(diffused, texel, diffused_texel(texel));
}
