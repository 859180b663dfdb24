// The frame every generator node shader shares (include/skinforge/sf_node.h): one
// invocation per texel of the node's square output; the node's own file
// defines evaluate(uv). Inputs are bound from texture unit 8 on, in the
// order the node's descriptor lists them.
layout(local_size_x = 8, local_size_y = 8) in;

layout(rgba16f, binding = 0) writeonly uniform image2D node_output;
uniform int node_size;   // texels per side
uniform uint node_seed;  // the preset's seed mixed with the node's id

vec4 evaluate(vec2 uv);

void main()
{
    ivec2 texel = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(texel, ivec2(node_size))))
        return;
    vec2 uv = (vec2(texel) + 0.5) / float(node_size);
    imageStore(node_output, texel, evaluate(uv));
}
