// What the mesh_* nodes share (include/skinforge/sf_node.h, sf_node_mesh_map): a
// model's bakes (include/skinforge/sf_mesh_maps.h), bound by the framework at units
// 8 and 9 when there is a model (has_mesh_maps). Include after
// node_common.glsl.
layout(binding = 8) uniform sampler2D mesh_occlusion; // rgb bent normal, a AO (1 open)
layout(binding = 9) uniform sampler2D mesh_surface;   // r thickness mm, g mean curvature
                                                      // 1/mm (> 0 convex), a has a value
uniform bool has_mesh_maps;

// The bakes at uv, from the mip level of the node's texel size, so a bake
// larger than the node is averaged, not aliased. Texels beyond a chart's
// padding hold zeros and no value (surface.a = 0); where filtering mixes
// them in, dividing by surface.a takes the valued texels' mean. False
// without a model or where there is no value: the node gives its constant.
bool mesh_maps_at(vec2 uv, out vec4 occlusion, out vec4 surface)
{
    occlusion = vec4(0.0);
    surface = vec4(0.0);
    if (!has_mesh_maps)
        return false;
    float lod = max(log2(float(textureSize(mesh_surface, 0).x) / float(node_size)), 0.0);
    surface = textureLod(mesh_surface, uv, lod);
    if (surface.a < 0.5)
        return false;
    occlusion = textureLod(mesh_occlusion, uv, lod) / surface.a;
    surface /= surface.a;
    return true;
}
