// The environment: equirectangular radiance and its irradiance as spherical
// harmonics. Mapping as renderer/sf_environment.h states, the
// convention of Blender and three.js: u = 0.5 + atan2(d.z, d.x) / (2 pi),
// v = 0.5 + asin(d.y) / pi, v = 1 at the file's top row.
#include "frame_uniforms.glsl"

// Texture coordinates of direction d in the map's own frame. Rows are
// stored top row first, so t = 1 - v = acos(d.y) / pi.
vec2 equirect_uv(vec3 d)
{
    return vec2(0.5 + atan(d.z, d.x) / (2.0 * PI), acos(clamp(d.y, -1.0, 1.0)) / PI);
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
