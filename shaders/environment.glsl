// The environment: equirectangular radiance, its irradiance as spherical
// harmonics, and split-sum image-based specular (Karis 2013, "Real Shading
// in Unreal Engine 4"). Mapping as include/skinforge/sf_environment.h states, the
// convention of Blender and three.js: u = 0.5 + atan2(d.z, d.x) / (2 pi),
// v = 0.5 + asin(d.y) / pi, v = 1 at the file's top row.
#include "frame_uniforms.glsl"

// Split-sum specular's two tables, made once per environment
// (renderer/pass_environment_prefilter.c) and once per renderer
// (renderer/pass_brdf_lut.c); sf_renderer_draw binds them for every pass
// (SF_UNIT_ENVIRONMENT_PREFILTERED, SF_UNIT_BRDF_LUT).
layout(binding = 24) uniform sampler2D environment_prefiltered_map;
layout(binding = 25) uniform sampler2D environment_brdf_lut;

// Texture coordinates of direction d in the map's own frame. Rows are
// stored top row first, so t = 1 - v = acos(d.y) / pi.
vec2 equirect_uv(vec3 d)
{
    return vec2(0.5 + atan(d.z, d.x) / (2.0 * PI), acos(clamp(d.y, -1.0, 1.0)) / PI);
}

// The direction that texture coordinates (u, t) look at: equirect_uv's inverse.
vec3 equirect_direction(vec2 uv)
{
    float phi = (uv.x - 0.5) * 2.0 * PI, theta = uv.y * PI;
    return vec3(sin(theta) * cos(phi), cos(theta), sin(theta) * sin(phi));
}

// The environment turns about +Y by environment.yz = (cos, sin) of its
// rotation: a scene direction looks up the map at the inverse rotation.
vec3 environment_local_direction(vec3 d)
{
    float c = environment.y, s = environment.z;
    return vec3(c * d.x - s * d.z, d.y, s * d.x + c * d.z);
}

vec2 environment_uv(vec3 d)
{
    return equirect_uv(environment_local_direction(normalize(d)));
}

// Irradiance E(n) (Ramamoorthi and Hanrahan 2001, eq. 13 in polynomial
// form; renderer/environment.c projects the same basis).
vec3 environment_irradiance(vec3 n)
{
    n = environment_local_direction(n);
    float x = n.x, y = n.y, z = n.z;
    return irradiance_sh[0].rgb * 0.282095
         + irradiance_sh[1].rgb * 0.488603 * y
         + irradiance_sh[2].rgb * 0.488603 * z
         + irradiance_sh[3].rgb * 0.488603 * x
         + irradiance_sh[4].rgb * 1.092548 * x * y
         + irradiance_sh[5].rgb * 1.092548 * y * z
         + irradiance_sh[6].rgb * 0.315392 * (3.0 * z * z - 1.0)
         + irradiance_sh[7].rgb * 1.092548 * x * z
         + irradiance_sh[8].rgb * 0.546274 * (x * x - y * y);
}

// Split-sum specular (Karis 2013): the environment's specular light for a
// GGX surface is environment_prefiltered(r, roughness) * (F0 * brdf.x +
// brdf.y), brdf = environment_brdf(n.v, roughness), r the view vector
// reflected about n. Roughness is perceptual: alpha = roughness^2.

// Radiance around `direction` convolved with the GGX lobe of `roughness`,
// times the environment intensity, turned as environment_uv turns the map.
// Level k of the map holds roughness k / (levels - 1); between levels the
// trilinear filter blends the two lobes.
vec3 environment_prefiltered(vec3 direction, float roughness)
{
    float last_level = float(textureQueryLevels(environment_prefiltered_map) - 1);
    return environment.x * textureLod(environment_prefiltered_map, environment_uv(direction),
                                      clamp(roughness, 0.0, 1.0) * last_level).rgb;
}

// (A, B): the scale and bias of F0 in GGX's directional albedo.
vec2 environment_brdf(float n_dot_v, float roughness)
{
    return textureLod(environment_brdf_lut, vec2(n_dot_v, roughness), 0.0).rg;
}

// What both tables integrate with (Karis 2013's sample code): the i-th of n
// Hammersley points, low-discrepancy and the same for every texel.
vec2 hammersley(uint i, uint n)
{
    return vec2(float(i) / float(n), float(bitfieldReverse(i)) * 2.3283064365386963e-10);
}

// GGX's distribution of normals (Walter et al. 2007, eq. 33).
float ggx_distribution(float n_dot_h, float alpha)
{
    float a2 = alpha * alpha;
    float d = n_dot_h * n_dot_h * (a2 - 1.0) + 1.0;
    return a2 / (PI * d * d);
}

// A half vector about the unit normal n drawn with pdf D(h) (n.h), from the
// point xi of the unit square (Karis 2013, ImportanceSampleGGX).
vec3 ggx_sample_half_vector(vec2 xi, float alpha, vec3 n)
{
    float phi = 2.0 * PI * xi.x;
    float cos_theta = sqrt((1.0 - xi.y) / (1.0 + (alpha * alpha - 1.0) * xi.y));
    float sin_theta = sqrt(max(1.0 - cos_theta * cos_theta, 0.0));
    vec3 tangent = normalize(cross(abs(n.z) < 0.999 ? vec3(0.0, 0.0, 1.0) : vec3(1.0, 0.0, 0.0), n));
    vec3 bitangent = cross(n, tangent);
    return normalize((tangent * cos(phi) + bitangent * sin(phi)) * sin_theta + n * cos_theta);
}
