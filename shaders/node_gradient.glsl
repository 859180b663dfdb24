// gradient (generator/nodes/gradient.c): a linear ramp mixed in
// scene-linear. The ramp's length is the UV square's extent along the
// direction, |cos| + |sin|, so it runs corner to corner at any angle.
#include "node_common.glsl"

uniform vec3 colour_a;
uniform vec3 colour_b;
uniform float angle;   // degrees from +u toward +v
uniform float offset;  // in ramp lengths

vec4 evaluate(vec2 uv)
{
    float a = radians(angle);
    vec2 direction = vec2(cos(a), sin(a));
    float extent = abs(direction.x) + abs(direction.y);
    float t = dot(uv - 0.5, direction) / extent + 0.5 - offset;
    return vec4(mix(colour_a, colour_b, clamp(t, 0.0, 1.0)), 1.0);
}
