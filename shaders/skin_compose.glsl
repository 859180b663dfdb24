// Skin mode's composition:
//   Final = Albedo * Diffused + Specular + Reflection
// Diffused is the texture-space irradiance after the diffusion profile
// (already shadowed, energy-conserving and with transmission), looked up
// through the G-buffer's UV; the albedo tints it after scattering (d'Eon's
// post-scatter texturing). Specular is the dual GGX lobe
// (shaders/skin_specular.glsl) from every light, shadowed, added after the
// albedo so a highlight is never tinted by it. Reflection is the
// environment by the split-sum approximation (Karis 2013): the radiance
// around the mirror direction at the lobe's roughness, times the lobe's
// directional albedo, times the ambient occlusion's visibility (specular
// occlusion). The specular map scales both. The thesis's SSAO darkens the
// reflection alone; GTAO (--ao gtao, baked+gtao) also darkens the
// environment's share of the diffused light, through its multi-bounce fit
// (Jimenez et al. 2016, Eq. 14), and leaves the lights' share to the
// shadow maps: docs/renderer.md says why.
layout(local_size_x = 8, local_size_y = 8) in;

#include "compose_inputs.glsl"
#include "profile_gaussians.glsl"
#include "shadow.glsl"
#include "skin_specular.glsl"

ivec2 lightmap_size() { return textureSize(profile_gaussians, 0).xy; }
vec4 lightmap_texel(ivec2 texel) { return diffused_texel(texel); }

// Where skin covers all four texels around the point (nearly every pixel)
// the texture unit filters each Gaussian: one fetch a Gaussian instead of
// four texel fetches of every layer. At a chart's edge the four are
// weighed by hand (lightmap_bilinear), since the unit's weights are
// rounded (to 1/256 on NVIDIA), which dividing by a small covered share
// would turn into a dark or bright pixel. Every layer covers the same
// texels (skin_diffusion.glsl), so the first layer's alphas tell which.
// The half-size Gaussians are filtered at their own size
// (profile_gaussians.glsl).
vec3 diffused_light_at(vec2 lightmap_point)
{
    vec4 alpha = textureGather(profile_gaussians, vec3(lightmap_point, 0.0), 3);
    if (!all(greaterThan(alpha, vec4(0.0))))
        return lightmap_bilinear(lightmap_point);
    vec3 sum = vec3(0.0), gaussian = vec3(0.0);
    for (int g = 0; g < min(profile_gaussian_count, profile_first_half); g++) {
        gaussian = texture(profile_gaussians, vec3(lightmap_point, float(g))).rgb;
        sum += profile_gaussian_weight[g] * gaussian;
    }
    return sum + half_size_light(lightmap_point, gaussian);
}

void main()
{
    ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
    screen_point point;
    if (!screen_surface(pixel, point))
        return;
    vec3 n = point.normal, v = point.to_camera;
    float roughness = skin_specular.x * point.albedo_map.a;
    float f0 = skin_specular.y;
    float specular_scale = skin_specular.z * point.normal_specular.a;

    vec3 specular = vec3(0.0);
    if (effects.w != 0) {
        for (int i = 0; i < light_count; i++) {
            vec3 radiance;
            vec3 l = light_direction(i, point.position, radiance);
            float n_dot_l = dot(n, l);
            if (n_dot_l > 0.0)
                // radiance is E / pi (docs/scene.md): the irradiance is pi times it.
                specular += PI * radiance * n_dot_l * skin_specular_brdf(n, v, l, roughness, f0) *
                            shadow_visibility(i, point.position, n);
        }
        specular *= specular_scale;
    }
    vec3 reflection = vec3(0.0);
    if (effects.z != 0) {
        vec3 mirror = reflect(-v, n);
        float n_dot_v = max(dot(n, v), 1e-4);
        for (int lobe = 0; lobe < 2; lobe++) {
            float lobe_roughness = skin_lobe_roughness(roughness, lobe);
            vec2 terms = environment_brdf(n_dot_v, lobe_roughness);
            reflection += SKIN_LOBE_WEIGHT[lobe] * (f0 * terms.x + terms.y) *
                          environment_prefiltered(mirror, lobe_roughness);
        }
        reflection *= specular_scale * point.occlusion;
    }
    vec3 diffused = diffused_light(pixel);
    if (effects.y != OCCLUSION_SSAO) {
        // The lightmap holds the lights' and the environment's light
        // diffused together. The environment's share, E(n)/pi (1 - rho(1/2))
        // as skin_irradiance.glsl adds it, changes little over the
        // profile's few mm, so evaluated here it stands for its diffused
        // self, and the occlusion takes it out: the part of it that the
        // occluded directions bring. Never more than there is.
        vec3 ambient = environment_irradiance(n) / PI *
                       (1.0 - skin_specular_albedo(0.5, roughness, f0));
        diffused -= (vec3(1.0) - point.diffuse_occlusion) * min(ambient, diffused);
    }
    vec3 diffuse = diffused * point.albedo_map.rgb;
    vec3 terms[5] = vec3[5](diffuse + specular + reflection, diffuse, specular, reflection,
                            vec3(point.occlusion));
    imageStore(hdr_colour, pixel, vec4(terms[output_term], 1.0));
}
