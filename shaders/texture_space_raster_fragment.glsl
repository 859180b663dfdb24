// Writes the world-space position, geometric normal and tangent of each
// covered texel. Alpha 1 marks coverage: the targets start at alpha 0
// (cleared once), so the blur can tell skin from background (2.3.2, Fig. 12).
in vec3 world_position;
in vec3 world_normal;
in vec4 world_tangent;

layout(location = 0) out vec4 position_out;
layout(location = 1) out vec4 normal_out;
layout(location = 2) out vec4 tangent_out;

void main()
{
    position_out = vec4(world_position, 1.0);
    normal_out = vec4(normalize(world_normal), 1.0);
    tangent_out = vec4(normalize(world_tangent.xyz), world_tangent.w < 0.0 ? -1.0 : 1.0);
}
