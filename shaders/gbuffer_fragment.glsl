// The G-buffer: what the screen-space passes need and nothing more (the
// H100's ROPs are slow, ../shared/notes/gpu-facts.md): the view-space bumped
// normal (SSAO samples around it, 3.2.2) and the specular map; the linear
// albedo and the reflectivity map (skin mode: the roughness map); the UV that
// finds the blurred lightmap.
// Position comes back from depth.
#include "frame_uniforms.glsl"
#include "bump.glsl"

in vec3 world_normal;
in vec4 world_tangent;
in vec2 surface_uv;

layout(location = 0) out vec4 normal_out;
layout(location = 1) out vec4 albedo_out;
layout(location = 2) out vec2 uv_out;

void main()
{
    vec3 n = normalize(world_normal);
    if (!gl_FrontFacing) // open meshes: the inside faces the camera
        n = -n;
    if (effects.x != 0)
        n = bumped_normal(n, world_tangent, surface_uv, skin_surface.x);
    vec3 view_normal = normalize(mat3(view) * n);
    float specular_map = channel_at_lod(CHANNEL_SPECULAR, surface_uv, 0.0).r;
    // Skin mode has no Skin_refl; its roughness map takes the place.
    float surface_map = channel_at_lod(skin_effects.z != 0 ? CHANNEL_ROUGHNESS
                                                           : CHANNEL_REFLECTIVITY,
                                       surface_uv, 0.0).r;
    vec3 albedo = channel_has_map[CHANNEL_ALBEDO] != 0
                      ? texture(channel_map[CHANNEL_ALBEDO], surface_uv).rgb
                      : channel_constant[CHANNEL_ALBEDO].rgb;
    normal_out = vec4(view_normal, specular_map);
    albedo_out = vec4(albedo, surface_map);
    uv_out = surface_uv;
}
