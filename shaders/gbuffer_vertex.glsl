// The screen-space geometry pass (thesis 2.3.3, deferred shading 1.5).
#include "frame_uniforms.glsl"

#include "mesh_attributes.glsl"

out vec3 world_normal;
out vec4 world_tangent;
out vec2 surface_uv;

void main()
{
    // The mesh is in world space already (fitted, or as the file has it).
    world_normal = normal;
    world_tangent = tangent;
    surface_uv = uv;
    gl_Position = view_projection * vec4(position, 1.0);
}
