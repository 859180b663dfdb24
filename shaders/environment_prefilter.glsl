// Split-sum specular's first factor (Karis 2013, "Real Shading in Unreal
// Engine 4"): one level of the prefiltered environment, the radiance around
// each texel's direction r convolved with the GGX lobe of `roughness`
// (alpha = roughness^2). Karis's n = v = r makes the lobe the same about
// every direction, so one map serves every view; samples are weighted by
// n.l as he does.
//
// Filtered importance sampling (Krivanek and Colbert 2008, "Real-time
// shading with filtered importance sampling"; GPU Gems 3, ch. 20, eq. 13):
// each GGX sample reads the source at the mip level whose texels cover the
// sample's share of the sphere, 1 / (N pdf), so a small bright sun spreads
// over the lobe smoothly instead of landing as a few blown-out texels where
// a sample happens to hit it.
layout(local_size_x = 8, local_size_y = 8) in;

#include "environment.glsl"

const int SAMPLE_COUNT = 64;

layout(binding = 8) uniform sampler2D source; // equirect radiance with its mip chain
layout(rgba16f, binding = 0) writeonly uniform image2D level;
uniform float roughness;

void main()
{
    ivec2 size = imageSize(level), texel = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(texel, size)))
        return;
    vec3 r = equirect_direction((vec2(texel) + 0.5) / vec2(size));
    vec2 source_size = vec2(textureSize(source, 0));
    // No sample reads finer than the texel it writes: at roughness 0 (a
    // mirror, GGX a delta) this is the whole filter.
    float finest_lod = log2(source_size.x / float(size.x));
    if (roughness == 0.0) {
        imageStore(level, texel, vec4(textureLod(source, equirect_uv(r), finest_lod).rgb, 1.0));
        return;
    }
    float alpha = roughness * roughness;
    vec3 sum = vec3(0.0);
    float weight = 0.0;
    for (int i = 0; i < SAMPLE_COUNT; i++) {
        vec3 h = ggx_sample_half_vector(hammersley(uint(i), uint(SAMPLE_COUNT)), alpha, r);
        float r_dot_h = dot(r, h);
        vec3 l = 2.0 * r_dot_h * h - r;
        float n_dot_l = dot(r, l);
        if (n_dot_l <= 0.0)
            continue;
        // pdf(l) = D (n.h) / (4 v.h) = D / 4, since n = v. A source texel
        // at l covers (2 pi / width)(pi / height) sin(theta) (the map's
        // distortion, the paper's d(u)).
        float sample_solid_angle = 4.0 / (float(SAMPLE_COUNT) * ggx_distribution(r_dot_h, alpha));
        float texel_solid_angle = 2.0 * PI * PI / (source_size.x * source_size.y) *
                                  max(sqrt(1.0 - l.y * l.y), 1e-3);
        float lod = max(0.5 * log2(sample_solid_angle / texel_solid_angle) + 1.0, finest_lod);
        sum += textureLod(source, equirect_uv(l), lod).rgb * n_dot_l;
        weight += n_dot_l;
    }
    imageStore(level, texel, vec4(sum / weight, 1.0));
}
