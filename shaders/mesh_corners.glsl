// A mesh's triangles read from its own buffers in compute (the G-buffer's
// resolve, the bakes' surface): sf_vertex (include/skinforge/sf_mesh.h),
// 48 bytes read as three vec4s, position.xyz normal.x | normal.yz
// tangent.xy | tangent.zw uv, and three indices a triangle.
layout(std430, binding = 1) readonly buffer mesh_vertex_buffer { vec4 mesh_vertices[]; };
layout(std430, binding = 2) readonly buffer mesh_index_buffer { uint mesh_indices[]; };

struct mesh_corner {
    uint vertex;   // its index, for attributes kept beside the vertex buffer
    vec3 position; // the mesh's own space
    vec3 normal;
    vec4 tangent;
    vec2 uv;
};

// Corner k (0, 1, 2) of a triangle.
mesh_corner mesh_corner_read(uint triangle, uint k)
{
    uint vertex = mesh_indices[3u * triangle + k];
    vec4 a = mesh_vertices[3u * vertex], b = mesh_vertices[3u * vertex + 1u],
         c = mesh_vertices[3u * vertex + 2u];
    return mesh_corner(vertex, a.xyz, vec3(a.w, b.xy), vec4(b.zw, c.xy), c.zw);
}

// The weights w of corners 1 and 2 (and 1 - w.x - w.y of corner 0).
#define interpolate(a, b, c, w) ((a) * (1.0 - (w).x - (w).y) + (b) * (w).x + (c) * (w).y)
