// The surface at a lightmap texel, as the texture-space raster left it
// (renderer/pass_texture_space_raster.c): the lighting passes of both modes
// start here. Background texels (coverage 0) have no surface.
#include "bump.glsl"

layout(binding = 8) uniform sampler2D texture_position;
layout(binding = 9) uniform sampler2D texture_normal;   // a: the UV chart + 1
layout(binding = 10) uniform sampler2D texture_tangent;
layout(binding = 11) uniform sampler2D texture_stretch; // skin mode: length per UV unit
layout(rgba16f, binding = 1) writeonly uniform image2D bumped_normal_out;
// The bumped normal is kept only for the view that shows it
// (SF_VIEW_TEXTURE_NORMAL): it is 8 bytes a texel the frame would write
// for nothing else, 32 MiB at a 2048 lightmap.
uniform bool keep_bumped_normal;

void store_bumped_normal(ivec2 texel, vec4 normal)
{
    if (keep_bumped_normal)
        imageStore(bumped_normal_out, texel, normal);
}

struct texture_space_point {
    vec3 position;
    vec3 geometric_normal;
    vec3 normal;      // bump mapped when bump mapping is on
    vec2 uv;
};

bool texture_space_surface(ivec2 texel, ivec2 size, out texture_space_point point)
{
    vec4 position = texelFetch(texture_position, texel, 0);
    if (position.a < 0.5)
        return false;
    point.position = position.xyz;
    point.geometric_normal = texelFetch(texture_normal, texel, 0).xyz;
    point.uv = lightmap_to_uv((vec2(texel) + 0.5) / vec2(size));
    point.normal = point.geometric_normal;
    if (effects.x != 0)
        point.normal = bumped_normal(point.geometric_normal, texelFetch(texture_tangent, texel, 0),
                                     point.uv, skin_surface.x);
    return true;
}
