// Writes the world-space position, geometric normal and tangent of each
// covered texel. Alpha 1 marks coverage: the targets start at alpha 0
// (cleared once), so the blur can tell skin from background (2.3.2, Fig. 12).
// The normal's alpha is the texel's UV chart + 1 (a seam gutter's texels:
// the chart they extend, so the diffusion crosses seams). The stretch
// target holds how long one UV unit is on the surface along u and v
// (d'Eon and Luebke, GPU Gems 3 ch. 14, "stretch correction": the profile
// keeps its width in mm where the UVs are denser or sparser), alone in a
// two-channel target: each of the diffusion's twelve passes reads it at
// every texel. Here the screen is UV space, so the position's screen
// derivatives over the UV's are exactly dP/du and dP/dv.
in vec3 world_position;
in vec3 world_normal;
in vec4 world_tangent;
in vec2 surface_uv;

layout(std430, binding = 0) readonly buffer triangle_charts { uint chart_of_triangle[]; };
uniform uint primitive_offset; // the seam gutter's triangles follow the mesh's

layout(location = 0) out vec4 position_out;
layout(location = 1) out vec4 normal_out;
layout(location = 2) out vec4 tangent_out;
layout(location = 3) out vec2 stretch_out;

void main()
{
    // Half floats hold whole numbers exactly up to 2048: charts past that
    // share codes, which matters only if such charts touch in the atlas.
    float chart = float(chart_of_triangle[uint(gl_PrimitiveID) + primitive_offset] % 2047u + 1u);
    position_out = vec4(world_position, 1.0);
    normal_out = vec4(normalize(world_normal), chart);
    tangent_out = vec4(normalize(world_tangent.xyz), world_tangent.w < 0.0 ? -1.0 : 1.0);
    float along_u = length(dFdx(world_position)) / max(abs(dFdx(surface_uv.x)), 1e-12);
    float along_v = length(dFdy(world_position)) / max(abs(dFdy(surface_uv.y)), 1e-12);
    stretch_out = vec2(along_u, along_v);
}
