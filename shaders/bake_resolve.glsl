// Mesh bakes, the raster's second half: per texel, the triangle the raster
// found (bake_raster_*.glsl) read from the mesh's buffers and interpolated
// at the texel's centre in UV space, as the rasteriser would have: position
// (a = 1: covered; 0 everywhere with no triangle), and with surface, the
// normal (a = mean curvature, 1/mm) and the triangle's own normal, turned
// to the normal's side (the rays start off its plane, bake_occlusion.glsl).
layout(local_size_x = 8, local_size_y = 8) in;

#include "mesh_corners.glsl"

// renderer/mesh_curvature.c's, over mm per unit: one a vertex.
layout(std430, binding = 3) readonly buffer mean_curvature_buffer { float mean_curvatures[]; };
layout(r32ui, binding = 3) readonly uniform uimage2D triangle_ids;
layout(rgba32f, binding = 0) writeonly uniform image2D position_out;
layout(rgba16f, binding = 1) writeonly uniform image2D normal_out;
layout(rgba16f, binding = 2) writeonly uniform image2D geometric_out;

uniform bool surface; // false: the position and coverage alone (the chart mask)

float cross_2d(vec2 a, vec2 b) { return a.x * b.y - a.y * b.x; }

void main()
{
    ivec2 texel = ivec2(gl_GlobalInvocationID.xy);
    ivec2 size = imageSize(position_out);
    if (any(greaterThanEqual(texel, size)))
        return;
    uint id = imageLoad(triangle_ids, texel).r;
    if (id == 0u) {
        imageStore(position_out, texel, vec4(0.0));
        return;
    }
    uint triangle = id - 1u;
    mesh_corner v0 = mesh_corner_read(triangle, 0u), v1 = mesh_corner_read(triangle, 1u),
                v2 = mesh_corner_read(triangle, 2u);
    // The texel centre's weights in the triangle's UVs (the raster drew
    // it, so the triangle has area there).
    vec2 centre = (vec2(texel) + 0.5) / vec2(size);
    vec2 e1 = v1.uv - v0.uv, e2 = v2.uv - v0.uv, d = centre - v0.uv;
    float area = cross_2d(e1, e2);
    vec2 w = area != 0.0 ? vec2(cross_2d(d, e2), cross_2d(e1, d)) / area : vec2(1.0 / 3.0);
    imageStore(position_out, texel, vec4(interpolate(v0.position, v1.position, v2.position, w), 1.0));
    if (!surface)
        return;
    vec3 n = normalize(interpolate(v0.normal, v1.normal, v2.normal, w));
    float curvature = interpolate(mean_curvatures[v0.vertex], mean_curvatures[v1.vertex],
                                  mean_curvatures[v2.vertex], w);
    imageStore(normal_out, texel, vec4(n, curvature));
    vec3 across = cross(v1.position - v0.position, v2.position - v0.position);
    vec3 geometric = length(across) > 0.0 ? normalize(across) : n;
    imageStore(geometric_out, texel, vec4(dot(geometric, n) < 0.0 ? -geometric : geometric, 1.0));
}
