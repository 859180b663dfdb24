// Mesh bakes, first step: each vertex goes to its UV position over the
// whole [0, 1] square (the bakes' own layout, not the lightmap's), so each
// texel gets the triangle that maps to it (bake_raster_fragment.glsl).
#include "mesh_attributes.glsl"

void main()
{
    gl_Position = vec4(uv * 2.0 - 1.0, 0.0, 1.0);
}
