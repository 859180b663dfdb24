// What both modes' composition passes read (renderer/pass_compose.c,
// renderer/pass_skin_compose.c): the G-buffer, SSAO or GTAO, the diffused
// lightmap and the environment, and the surface point behind a pixel.
#include "environment.glsl"
#include "view_space.glsl"
#include "mesh_maps.glsl"
#include "bilinear_footprint.glsl"

layout(binding = 0) uniform sampler2D environment_map;
layout(binding = 8) uniform sampler2D depth_buffer;
layout(binding = 9) uniform sampler2D view_normals;
layout(binding = 10) uniform sampler2D albedo_buffer;
layout(binding = 11) uniform sampler2D uv_buffer;
layout(binding = 12) uniform sampler2D occlusion;
layout(binding = 14) uniform sampler2D gtao_visibility;
layout(rgba16f, binding = 0) writeonly uniform image2D hdr_colour;
uniform int output_term; // 0 final, 1 SSS (skin: diffuse), 2 specular, 3 reflection,
                         // 4 the ambient occlusion applied (visibility, grey)

vec3 environment_radiance(vec3 direction)
{
    return environment.x * textureLod(environment_map, environment_uv(direction), 0.0).rgb;
}

// Each composition's diffused lightmap, at binding 13, a texel at a time:
// rgb its light, a > 0 where covered or reached by the blur (compose.glsl:
// the blurred lightmap; skin_compose.glsl: the profile's Gaussians summed),
// and its light at a point of the lightmap (0..1 coordinates): compose.glsl
// takes lightmap_bilinear, skin_compose.glsl a faster lookup where it can.
ivec2 lightmap_size();
vec4 lightmap_texel(ivec2 texel);
vec3 diffused_light_at(vec2 lightmap_point);

// Bilinear lookup that weights the four texels by their alpha, so a
// chart's edge never averages in black.
vec3 lightmap_bilinear(vec2 lightmap_point)
{
    bilinear_footprint footprint = bilinear_footprint_at(lightmap_point, lightmap_size());
    vec3 sum = vec3(0.0);
    float weight_sum = 0.0;
    for (int i = 0; i < 4; i++) {
        vec4 texel = lightmap_texel(footprint.at[i]);
        float weight = footprint.weight[i] * texel.a;
        sum += weight * texel.rgb;
        weight_sum += weight;
    }
    return weight_sum > 0.0 ? sum / weight_sum : vec3(0.0);
}

// effects.y: the screen-space occlusion the --ao mode applies (renderer.c).
const int OCCLUSION_NONE = 0, OCCLUSION_SSAO = 1, OCCLUSION_GTAO = 2;

// GTAO's multi-bounce fit (Jimenez et al. 2016, Eq. 14): the ambient light
// that still arrives once it may bounce between nearby surfaces of albedo
// rho, a cubic in the visibility fitted to path-traced references; never
// below the visibility itself, never above 1 (nothing occluded).
vec3 multi_bounce(float visibility, vec3 rho)
{
    vec3 a = 2.0404 * rho - 0.3324;
    vec3 b = -4.7951 * rho + 0.6417;
    vec3 c = 2.7552 * rho + 0.6903;
    return clamp(((a * visibility + b) * visibility + c) * visibility, vec3(visibility),
                 vec3(1.0));
}

struct screen_point {
    vec3 position;    // world
    vec3 normal;      // world, bump mapped
    vec3 to_camera;   // unit
    vec4 normal_specular;     // the G-buffer's: view normal, specular map
    vec4 albedo_map;          // albedo, a: reflectivity (thesis) or roughness (skin) map
    float occlusion;          // the visibility: reflections take it (specular occlusion)
    vec3 diffuse_occlusion;   // what diffuse light takes
};

// False for pixels outside the frame, and for background pixels after
// writing the environment behind them (or black for the other terms).
bool screen_surface(ivec2 pixel, out screen_point point)
{
    if (any(greaterThanEqual(pixel, ivec2(depth_range.zw))))
        return false;
    float depth = texelFetch(depth_buffer, pixel, 0).r;
    vec3 view_p = view_position(vec2(pixel) + 0.5, min(depth, 0.999999));
    mat3 view_to_world = transpose(mat3(view));
    point.to_camera = -normalize(view_to_world * view_p);
    if (depth >= 1.0) {
        vec3 background = output_term == 0 ? environment_radiance(-point.to_camera) : vec3(0.0);
        imageStore(hdr_colour, pixel, vec4(background, 1.0));
        return false;
    }
    point.normal_specular = texelFetch(view_normals, pixel, 0);
    point.albedo_map = texelFetch(albedo_buffer, pixel, 0);
    point.normal = normalize(view_to_world * point.normal_specular.xyz);
    point.position = camera_position.xyz - point.to_camera * length(view_p);
    float screen_occlusion = effects.y == OCCLUSION_SSAO ? texelFetch(occlusion, pixel, 0).a
                           : effects.y == OCCLUSION_GTAO ? texelFetch(gtao_visibility, pixel, 0).r
                           : 1.0;
    // The model's texture-space bake (--ao baked, baked+gtao), through the
    // G-buffer's UV (1 where the mode has none: shaders/mesh_maps.glsl).
    vec2 uv = texelFetch(uv_buffer, pixel, 0).xy;
    float baked = baked_occlusion(uv, point.normal).a;
    point.occlusion = baked * screen_occlusion;
    // Skin mode took the bake before diffusion (skin_irradiance.glsl): its
    // diffuse light takes only the screen's share here. The thesis's SSAO
    // as the thesis applies it; any other occlusion through the
    // multi-bounce fit with the pixel's albedo.
    float diffuse_visibility = skin_effects.z != 0 ? screen_occlusion : point.occlusion;
    point.diffuse_occlusion = effects.y == OCCLUSION_SSAO
                                  ? vec3(diffuse_visibility)
                                  : multi_bounce(diffuse_visibility, point.albedo_map.rgb);
    return true;
}

vec3 diffused_light(ivec2 pixel)
{
    return diffused_light_at(uv_to_lightmap(texelFetch(uv_buffer, pixel, 0).xy));
}
