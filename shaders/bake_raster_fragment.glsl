// The triangle under each texel, its number + 1 (0, the target's clear
// when made: none). Four bytes a texel through the ROPs, the H100's narrowest path
// (../shared/notes/gpu-facts.md); bake_resolve.glsl makes the surface from
// it in compute. Where UV charts overlap, the last triangle drawn wins, as
// the rasteriser writes in primitive order.
layout(location = 0) out uint triangle_out;

void main()
{
    triangle_out = uint(gl_PrimitiveID) + 1u;
}
