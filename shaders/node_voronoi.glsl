// voronoi (generator/nodes/voronoi.c): every texel takes the value of its
// Worley cell (Worley 1996), chosen from the cell's own random number, so
// a cell is one flat colour or height. Edges: (F2 - F1) / 2 is 0 on a cell
// border and grows inward (exactly the distance to the border on the line
// between the two feature points), a cheap stand-in for the true distance.
// (The choice is `mode`, not `output`: GLSL reserves the word output.)
#include "node_common.glsl"
#include "noise.glsl"

uniform int cells;
uniform float jitter;
uniform int mode;          // 0 colour, 1 height
uniform vec3 colour_a;
uniform vec3 colour_b;
uniform float height_min;
uniform float height_max;
uniform float edge_width;  // in cells; 0 = no darkening

vec4 evaluate(vec2 uv)
{
    int period = max(cells, 1);
    noise_cell_result r = noise_worley(uv * float(period), period, jitter, node_seed);
    float t = r.random.x;
    vec3 value = mode == 0 ? mix(colour_a, colour_b, t)
                           : vec3(mix(height_min, height_max, t));
    if (edge_width > 0.0)
        value *= smoothstep(0.0, edge_width, 0.5 * (r.f2 - r.f1));
    return vec4(value, 1.0);
}
