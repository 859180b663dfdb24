// Texture-space pass, first phase (thesis 2.3.1, d'Eon et al. 2007): each
// vertex goes to its UV position, so the fragment shader writes a lightmap
// texel per surface point, visible or not.
#include "frame_uniforms.glsl"
#include "mesh_attributes.glsl"

out vec3 world_position;
out vec3 world_normal;
out vec4 world_tangent;
out vec2 surface_uv;

void main()
{
    world_position = position;
    world_normal = normal;
    world_tangent = tangent;
    surface_uv = uv;
    gl_Position = vec4(uv_to_lightmap(uv) * 2.0 - 1.0, 0.0, 1.0);
}
