#include "node_common.glsl"
// colour_ramp (generator/nodes/colour_ramp.c): a gradient map. The input's
// red channel x picks a colour along the first stop_count stops
// (position_i, colour_i; colours arrive scene-linear), linear between
// neighbouring stops and held at the end colours outside them. Each segment
// moves the colour from its first stop's to its second's as x crosses it:
// with ascending positions, segments already passed contribute their end
// colour and later ones nothing, so a stop's colour is reached exactly at
// the stop; two stops at one position make a hard step.
layout(binding = 8) uniform sampler2D input_in;
uniform bool has_input_in;
uniform int stop_count;
uniform float position_0;
uniform vec3 colour_0;
uniform float position_1;
uniform vec3 colour_1;
uniform float position_2;
uniform vec3 colour_2;
uniform float position_3;
uniform vec3 colour_3;

vec4 evaluate(vec2 uv)
{
    float x = textureLod(input_in, uv, 0.0).r;
    float p[4] = float[4](position_0, position_1, position_2, position_3);
    vec3 c[4] = vec3[4](colour_0, colour_1, colour_2, colour_3);
    vec3 result = c[0];
    for (int i = 1; i < clamp(stop_count, 2, 4); i++) {
        float t = clamp((x - p[i - 1]) / max(p[i] - p[i - 1], 1e-6), 0.0, 1.0);
        result = mix(result, c[i], t);
    }
    return vec4(result, 1.0);
}
