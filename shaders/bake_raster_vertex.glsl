// Mesh bakes, first step: each vertex goes to its UV position over the
// whole [0, 1] square (the bakes' own layout, not the lightmap's), so each
// texel gets the surface point that maps to it.
#include "mesh_attributes.glsl"

layout(location = 4) in float mean_curvature; // 1/mm (renderer/mesh_curvature.c, over mm per unit)

out vec3 surface_position;
out vec3 surface_normal;
out float surface_curvature;

void main()
{
    surface_position = position;
    surface_normal = normal;
    surface_curvature = mean_curvature;
    gl_Position = vec4(uv * 2.0 - 1.0, 0.0, 1.0);
}
