// Skin mode's texture-space irradiance: the light that enters the skin at
// each texel, before the diffusion profile spreads it (d'Eon and Luebke,
// GPU Gems 3 ch. 14, "Texture-Space Diffusion"):
//   E = sum over lights of E_i (n.l) V_i (1 - rho(n.l))          direct, shadowed
//     + sum over lights behind of E_i T(d_i) (0.3 - n.l)+        transmitted
//     + E_env(n_bent) A (1 - rho(1/2))                            environment
// in the lightmap's unit, E / pi (what a white Lambertian surface would give
// back). V_i is the shadow map's visibility (shaders/shadow.glsl), so a
// shadow's edge is diffused with the rest and reddens as in d'Eon's figures.
// rho is the specular lobes' directional albedo: what they reflect does not
// enter (energy conservation). T(d) is Jimenez et al.'s (2010) transmittance
// through d mm of skin, the profile's Gaussians as functions of thickness:
// T(d) = sum_i w_i exp(-d^2 / v_i), red carrying farthest; the thickness
// comes from the shadow map. A is the baked ambient occlusion and n_bent
// the bent normal (the mean open direction, Landis 2002), tilted by the
// bump as n is (shaders/mesh_maps.glsl; 1 and n without bakes): occlusion
// enters before the profile, so the sky's shadow in a crease is diffused
// and reddens with the rest (the thesis, 6.1: SSAO "should be applied
// before the SSS"). Alpha: the texel's UV chart + 1, so the diffusion never
// mixes charts that lie side by side in the atlas.
layout(local_size_x = 8, local_size_y = 8) in;

#include "environment.glsl"
#include "texture_space_surface.glsl"
#include "shadow.glsl"
#include "skin_specular.glsl"
#include "mesh_maps.glsl"

layout(rgba16f, binding = 0) writeonly uniform image2D irradiance;

uniform int profile_count;
uniform float profile_variance_mm2[8];
uniform vec3 profile_weight[8];

vec3 transmittance(float thickness_mm)
{
    vec3 t = vec3(0.0);
    vec3 scale2 = max(scatter_radius.rgb * scatter_radius.rgb, vec3(1e-8));
    for (int g = 0; g < profile_count; g++)
        t += profile_weight[g] * exp(-thickness_mm * thickness_mm /
                                     (profile_variance_mm2[g] * scale2));
    return t;
}

void main()
{
    ivec2 texel = ivec2(gl_GlobalInvocationID.xy);
    ivec2 size = imageSize(irradiance);
    if (any(greaterThanEqual(texel, size)))
        return;
    texture_space_point point;
    if (!texture_space_surface(texel, size, point)) {
        imageStore(irradiance, texel, vec4(0.0));
        store_bumped_normal(texel, vec4(0.0));
        return;
    }
    vec3 n = point.normal, geometric = point.geometric_normal;
    float roughness = skin_specular.x * channel_at_lod(CHANNEL_ROUGHNESS, point.uv, 0.0).r;
    float f0 = skin_specular.y;
    vec4 occlusion = baked_occlusion(point.uv, geometric);
    vec3 bent = normalize(n + occlusion.xyz - geometric);
    vec3 e = environment_irradiance(bent) * occlusion.a / PI *
             (1.0 - skin_specular_albedo(0.5, roughness, f0));
    for (int i = 0; i < light_count; i++) {
        vec3 radiance;
        vec3 l = light_direction(i, point.position, radiance);
        float n_dot_l = dot(n, l);
        if (n_dot_l > 0.0)
            e += radiance * n_dot_l * (1.0 - skin_specular_albedo(n_dot_l, roughness, f0)) *
                 shadow_visibility(i, point.position, geometric);
        if (skin_effects.y != 0 && dot(geometric, l) < 0.0) {
            // A sheet with nothing behind it (an open scan's edge, a
            // single-sided part) measures no thickness: it gets no glow,
            // faded in over four shadow-map texels of depth.
            float thickness = shadow_thickness(i, point.position, geometric);
            float solid = smoothstep(0.0, 4.0 * shadow_texel_size(i), thickness);
            e += radiance * transmittance(thickness * skin_specular.w) * solid *
                 max(0.3 - n_dot_l, 0.0);
        }
    }
    float chart = texelFetch(texture_normal, texel, 0).a;
    imageStore(irradiance, texel, vec4(e, chart));
    store_bumped_normal(texel, vec4(n, 1.0));
}
