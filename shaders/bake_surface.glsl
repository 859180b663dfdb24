// Mesh bakes: the raster step's surface per texel (renderer/mesh_bake.c),
// as the ray passes (bake_occlusion.glsl, bake_upsample.glsl) read it.
layout(binding = 8) uniform sampler2D baked_position;  // a = coverage
layout(binding = 9) uniform sampler2D baked_normal;    // a = mean curvature, 1/mm
layout(binding = 10) uniform sampler2D baked_geometric_normal; // the triangle's, same side

bool bake_covered(ivec2 texel)
{
    return all(lessThan(texel, textureSize(baked_position, 0))) && all(greaterThanEqual(texel, ivec2(0))) &&
           texelFetch(baked_position, texel, 0).a >= 0.5;
}

// The texel that stands for the block x block texels at `cell`: the first
// covered one, row by row; false when none is.
bool bake_representative(ivec2 cell, int block, out ivec2 texel)
{
    for (int k = 0; k < block * block; k++) {
        texel = cell * block + ivec2(k % block, k / block);
        if (bake_covered(texel))
            return true;
    }
    return false;
}
