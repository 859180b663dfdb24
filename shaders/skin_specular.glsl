// Skin's specular reflection (skin mode): two GGX lobes (Walter et al. 2007)
// with height-correlated Smith visibility (Heitz 2014) and Schlick's Fresnel
// at F0 = ((ior - 1) / (ior + 1))^2, 0.028 for skin's 1.4 (d'Eon and Luebke,
// GPU Gems 3 ch. 14). The lobes are a dual specular for skin as current
// engines have it: 0.85 of a lobe at the roughness and 0.15 of one at 1.5 x,
// so an oily sheen sits in a wider glow. The main lobe has the roughness a
// user gives (glTF's and Blender's highlight width: the fidelity benchmark
// against Cycles, docs/renderer.md). Roughness is perceptual: alpha =
// roughness^2.
// tests/test_skin_specular.c evaluates the same functions on the CPU.
#include "environment.glsl"

const vec2 SKIN_LOBE_ROUGHNESS = vec2(1.0, 1.5);
const vec2 SKIN_LOBE_WEIGHT = vec2(0.85, 0.15);

float skin_lobe_roughness(float roughness, int lobe)
{
    return clamp(roughness * SKIN_LOBE_ROUGHNESS[lobe], 0.02, 1.0);
}

// D * V of one GGX lobe; times F, n.l and irradiance it is reflected radiance.
float ggx_lobe(float n_dot_h, float n_dot_v, float n_dot_l, float roughness)
{
    float alpha = roughness * roughness, alpha2 = alpha * alpha;
    float distribution = ggx_distribution(n_dot_h, alpha);
    float lambda_v = n_dot_l * sqrt(n_dot_v * n_dot_v * (1.0 - alpha2) + alpha2);
    float lambda_l = n_dot_v * sqrt(n_dot_l * n_dot_l * (1.0 - alpha2) + alpha2);
    return distribution * 0.5 / max(lambda_v + lambda_l, 1e-7);
}

float fresnel_schlick(float f0, float cosine)
{
    return f0 + (1.0 - f0) * pow(1.0 - clamp(cosine, 0.0, 1.0), 5.0);
}

// The BRDF of both lobes, for unit n, v (toward the viewer), l (toward the light).
float skin_specular_brdf(vec3 n, vec3 v, vec3 l, float roughness, float f0)
{
    float n_dot_l = dot(n, l), n_dot_v = dot(n, v);
    if (n_dot_l <= 0.0 || n_dot_v <= 0.0)
        return 0.0;
    vec3 h = normalize(v + l);
    float n_dot_h = max(dot(n, h), 0.0);
    float lobes = 0.0;
    for (int lobe = 0; lobe < 2; lobe++)
        lobes += SKIN_LOBE_WEIGHT[lobe] *
                 ggx_lobe(n_dot_h, n_dot_v, n_dot_l, skin_lobe_roughness(roughness, lobe));
    return fresnel_schlick(f0, dot(v, h)) * lobes;
}

// How much of the light arriving at cosine `cosine` both lobes reflect (the
// BRDF table of the same GGX lobe, F0 A + B); the rest enters the skin
// (energy conservation, d'Eon's rho_dt).
float skin_specular_albedo(float cosine, float roughness, float f0)
{
    float albedo = 0.0;
    for (int lobe = 0; lobe < 2; lobe++) {
        vec2 terms = environment_brdf(cosine, skin_lobe_roughness(roughness, lobe));
        albedo += SKIN_LOBE_WEIGHT[lobe] * (f0 * terms.x + terms.y);
    }
    return clamp(albedo, 0.0, 1.0);
}
