// Mesh bakes, third step, per texel: the ambient occlusion from the
// traced texels of the 3 x 3 blocks around it (bake_occlusion.glsl at
// block 2), a joint bilateral upsampling (Kopf et al. 2007) guided by the
// surface: a traced texel counts by a tent over its distance in texels
// (3), one over its distance on the model (`reach`, mesh units) and one
// over its normal's angle to this one's (none past 25 degrees), so a
// neighbour across a crease, a seam or a thin fold does not. A texel that
// none serves gets a < 0, for bake_occlusion.glsl at block 1 to trace.
// Ambient occlusion changes over millimetres of a head, where a 2048 bake's
// texels are a fifth of one: docs/renderer.md gives the error measured.
//   Thickness: the distance along -n to the first hit, up to thickness_max.
layout(local_size_x = 8, local_size_y = 8) in;

#include "bvh.glsl"
#include "bake_surface.glsl"

layout(binding = 11) uniform sampler2D traced; // per block of 2 x 2: rgb bent normal, a AO
layout(rgba16f, binding = 0) writeonly uniform image2D occlusion_out;
layout(rgba32f, binding = 1) writeonly uniform image2D surface_out;

uniform float reach;           // mesh units
uniform float thickness_max;   // mesh units
uniform float ray_offset;      // mesh units: start this far off the surface
uniform float mm_per_unit;

void main()
{
    ivec2 texel = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(texel, imageSize(occlusion_out))))
        return;
    vec4 position = texelFetch(baked_position, texel, 0);
    if (position.a < 0.5) {
        imageStore(occlusion_out, texel, vec4(0.0));
        imageStore(surface_out, texel, vec4(0.0));
        return;
    }
    vec4 normal_curvature = texelFetch(baked_normal, texel, 0);
    vec3 n = normalize(normal_curvature.xyz);
    vec4 sum = vec4(0.0);
    float weight = 0.0;
    for (int y = -1; y <= 1; y++)
        for (int x = -1; x <= 1; x++) {
            ivec2 cell = texel / 2 + ivec2(x, y), from;
            if (!bake_representative(cell, 2, from))
                continue;
            float w = max(1.0 - length(vec2(from - texel)) / 3.0, 0.0) *
                      max(1.0 - distance(texelFetch(baked_position, from, 0).xyz, position.xyz) / reach, 0.0) *
                      clamp((dot(normalize(texelFetch(baked_normal, from, 0).xyz), n) - 0.9) * 10.0, 0.0, 1.0);
            sum += w * texelFetch(traced, cell, 0);
            weight += w;
        }
    vec3 geometric = normalize(texelFetch(baked_geometric_normal, texel, 0).xyz);
    imageStore(occlusion_out, texel,
               weight > 0.0 ? vec4(length(sum.xyz) > 0.0 ? normalize(sum.xyz) : n, sum.w / weight)
                            : vec4(n, -1.0));
    float thickness = min(bvh_trace(position.xyz - geometric * ray_offset, -n, ray_offset, thickness_max,
                                    false), thickness_max);
    imageStore(surface_out, texel, vec4(thickness * mm_per_unit, normal_curvature.a, 1.0, 1.0));
}
