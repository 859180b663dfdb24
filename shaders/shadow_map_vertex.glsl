// A light's view of the mesh (renderer/pass_shadow_map.c): depth only.
#include "frame_uniforms.glsl"
#include "mesh_attributes.glsl"

uniform int light_index;

void main()
{
    gl_Position = light_view_projection[light_index] * vec4(position, 1.0);
}
