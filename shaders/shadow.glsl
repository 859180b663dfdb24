// Shadow maps (renderer/pass_shadow_map.c): one depth layer per light, an
// orthographic view of the model's bounding sphere for a directional light,
// a perspective one for a point light. Read twice: compared (is the light
// blocked?) and raw (how much skin does it cross? for transmission).
#include "frame_uniforms.glsl"

layout(binding = 26) uniform sampler2DArrayShadow shadow_compare;
layout(binding = 27) uniform sampler2DArray shadow_depth;

// One shadow-map texel's width at the model, in scene units: the maps span
// the bounding sphere's diameter, far - near.
float shadow_texel_size(int i)
{
    return (light_shadow[i].w - light_shadow[i].z) / float(textureSize(shadow_depth, 0).x);
}

vec3 shadow_coordinates(int i, vec3 p)
{
    vec4 clip = light_view_projection[i] * vec4(p, 1.0);
    return clip.xyz / clip.w * 0.5 + 0.5;
}

// Distance from light i's eye plane (or eye) of a map depth, scene units.
float shadow_linear_depth(int i, float depth)
{
    float near_plane = light_shadow[i].z, far_plane = light_shadow[i].w;
    if (light_shadow[i].y < 0.5)
        return near_plane + depth * (far_plane - near_plane);
    float z = depth * 2.0 - 1.0;
    return 2.0 * near_plane * far_plane / (far_plane + near_plane - z * (far_plane - near_plane));
}

// The fraction of light i reaching p (n its geometric normal): 12 taps on a
// Poisson disc of 1.5 texels, each a hardware 2x2 comparison, so a shadow's
// edge is a soft ramp of about 3 texels before the skin profile widens it.
// The point is pushed along n by a texel (normal-offset) against acne.
// The first four taps lie on the disc's rim a quarter turn apart; where
// they agree (fully lit or fully shadowed, most of the skin) the other
// eight would too but for a shadow finer than the disc, so they are not
// taken: a third of the fetches there.
float shadow_visibility(int i, vec3 p, vec3 n)
{
    if (skin_effects.x == 0 || light_shadow[i].x < 0.5)
        return 1.0;
    const vec2 disc[12] = vec2[12](
        vec2(0.896, 0.412), vec2(-0.203, 0.621), vec2(-0.840, -0.074), vec2(0.185, -0.893),
        vec2(-0.326, -0.406), vec2(-0.696, 0.457), vec2(0.962, -0.195), vec2(0.473, -0.480),
        vec2(0.519, 0.767), vec2(0.507, 0.064), vec2(-0.322, -0.933), vec2(-0.792, -0.598));
    float texel = shadow_texel_size(i);
    vec3 c = shadow_coordinates(i, p + n * texel);
    vec2 radius = vec2(1.5 / float(textureSize(shadow_depth, 0).x));
    float lit = 0.0;
    for (int k = 0; k < 4; k++)
        lit += texture(shadow_compare, vec4(c.xy + disc[k] * radius, float(i), c.z));
    if (lit == 0.0 || lit == 4.0)
        return lit / 4.0;
    for (int k = 4; k < 12; k++)
        lit += texture(shadow_compare, vec4(c.xy + disc[k] * radius, float(i), c.z));
    return lit / 12.0;
}

// Scene units of model that light i crosses before reaching p: p's depth
// from the light minus that of the first surface the light meets (Jimenez,
// Whelan, Sundstedt and Gutierrez 2010, "Real-time realistic skin
// translucency"), with p shrunk inward as they do, by two texels. Near a
// silhouette seen from the light the first surface's depth changes fast
// from texel to texel; four filtered taps a texel apart keep the thickness,
// and so the glow behind a terminator, smooth. 0 without a map.
float shadow_thickness(int i, vec3 p, vec3 n)
{
    if (light_shadow[i].x < 0.5)
        return 0.0;
    vec3 c = shadow_coordinates(i, p - 2.0 * n * shadow_texel_size(i));
    float texel = 1.0 / float(textureSize(shadow_depth, 0).x);
    const vec2 taps[4] = vec2[4](vec2(-0.5, -0.5), vec2(0.5, -0.5), vec2(-0.5, 0.5),
                                 vec2(0.5, 0.5));
    float thickness = 0.0;
    for (int k = 0; k < 4; k++) {
        float first = texture(shadow_depth, vec3(c.xy + 2.0 * taps[k] * texel, float(i))).r;
        thickness += max(shadow_linear_depth(i, c.z) - shadow_linear_depth(i, first), 0.0);
    }
    return 0.25 * thickness;
}
