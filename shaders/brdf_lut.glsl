// Split-sum specular's second factor (Karis 2013, "Real Shading in Unreal
// Engine 4"): the directional albedo of the specular microfacet BRDF
// f = D F V, with GGX's D (alpha = roughness^2), Schlick's Fresnel
// F = F0 + (1 - F0) Fc, Fc = (1 - v.h)^5, and Smith's height-correlated
// visibility V = G2 / (4 n.l n.v) (Heitz 2014, "Understanding the
// masking-shadowing function in microfacet-based BRDFs", eq. 99), is
// F0 A + B with
//   A = integral of D V (1 - Fc) n.l dl,  B = integral of D V Fc n.l dl.
// Texel (x, y) holds (A, B) at n.v = (x + 0.5) / size, roughness =
// (y + 0.5) / size. Estimated by importance sampling GGX's half vectors:
// pdf(l) = D n.h / (4 v.h), so each sample weighs V n.l 4 v.h / n.h.
layout(local_size_x = 8, local_size_y = 8) in;

#include "environment.glsl"

const int SAMPLE_COUNT = 4096;

layout(rg16f, binding = 0) writeonly uniform image2D lut;

float smith_ggx_visibility(float n_dot_v, float n_dot_l, float alpha)
{
    float a2 = alpha * alpha;
    float from_v = n_dot_l * sqrt(n_dot_v * n_dot_v * (1.0 - a2) + a2);
    float from_l = n_dot_v * sqrt(n_dot_l * n_dot_l * (1.0 - a2) + a2);
    return 0.5 / (from_v + from_l);
}

void main()
{
    ivec2 size = imageSize(lut), texel = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(texel, size)))
        return;
    vec2 at = (vec2(texel) + 0.5) / vec2(size);
    float n_dot_v = at.x, alpha = at.y * at.y;
    vec3 n = vec3(0.0, 0.0, 1.0), v = vec3(sqrt(1.0 - n_dot_v * n_dot_v), 0.0, n_dot_v);
    vec2 sum = vec2(0.0);
    for (int i = 0; i < SAMPLE_COUNT; i++) {
        vec3 h = ggx_sample_half_vector(hammersley(uint(i), uint(SAMPLE_COUNT)), alpha, n);
        float v_dot_h = dot(v, h);
        vec3 l = 2.0 * v_dot_h * h - v;
        if (l.z <= 0.0 || v_dot_h <= 0.0)
            continue;
        float weight = smith_ggx_visibility(n_dot_v, l.z, alpha) * l.z * 4.0 * v_dot_h / h.z;
        float fc = pow(1.0 - v_dot_h, 5.0);
        sum += weight * vec2(1.0 - fc, fc);
    }
    imageStore(lut, texel, vec4(sum / float(SAMPLE_COUNT), 0.0, 0.0));
}
