// Bump mapping (thesis 1.4 and 2.3.1): a greyscale height map in tangent
// space tilts the normal by the height's slope, scaled by bumpiness (5.1);
// bumpiness 0 or a flat map leaves the geometric normal. The slope is taken
// per UV unit, so a map looks the same at any resolution: heights are in
// units of 1/128 of the UV square (a rise of 1 over 1/128 of it, at
// bumpiness 1, tilts the normal 45 degrees; on a head-sized UV layout,
// height 1 is a few millimetres).
// Without a height map, a tangent-space normal map (if any) is used instead.
#include "texture_set.glsl"

const float BUMP_UV_SCALE = 1.0 / 128.0;

vec3 bumped_normal(vec3 n, vec4 tangent, vec2 uv, float bumpiness)
{
    vec3 t = normalize(tangent.xyz - n * dot(n, tangent.xyz));
    vec3 b = tangent.w * cross(n, t);
    if (channel_has_map[CHANNEL_HEIGHT] != 0) {
        if (bumpiness == 0.0)
            return n;
        vec2 texel = 1.0 / vec2(textureSize(channel_map[CHANNEL_HEIGHT], 0));
        float du = textureLod(channel_map[CHANNEL_HEIGHT], uv + vec2(texel.x, 0.0), 0.0).r
                 - textureLod(channel_map[CHANNEL_HEIGHT], uv - vec2(texel.x, 0.0), 0.0).r;
        float dv = textureLod(channel_map[CHANNEL_HEIGHT], uv + vec2(0.0, texel.y), 0.0).r
                 - textureLod(channel_map[CHANNEL_HEIGHT], uv - vec2(0.0, texel.y), 0.0).r;
        vec2 slope = bumpiness * BUMP_UV_SCALE * vec2(du, dv) / (2.0 * texel);
        return normalize(n - slope.x * t - slope.y * b);
    }
    if (channel_has_map[CHANNEL_NORMAL] != 0) {
        vec3 tangent_normal = textureLod(channel_map[CHANNEL_NORMAL], uv, 0.0).xyz * 2.0 - 1.0;
        tangent_normal.xy *= bumpiness;
        return normalize(mat3(t, b, n) * tangent_normal);
    }
    return n;
}
