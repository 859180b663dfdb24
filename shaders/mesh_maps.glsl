// The model's bakes (include/skinforge/sf_mesh_maps.h, renderer/mesh_bake.c), over
// the UV square, bound for every pass (renderer/renderer_internal.h).
// skin_effects.w says whether there are any.
#include "frame_uniforms.glsl"
layout(binding = 28) uniform sampler2D mesh_occlusion; // rgb bent normal, a ambient occlusion
layout(binding = 29) uniform sampler2D mesh_surface;   // thickness mm, curvature 1/mm, coverage, value

// Ambient occlusion (a) and bent normal (rgb) at a UV point; open and
// along `normal` where there are no bakes.
vec4 baked_occlusion(vec2 uv, vec3 normal)
{
    if (skin_effects.w == 0)
        return vec4(normal, 1.0);
    return textureLod(mesh_occlusion, uv, 0.0);
}
