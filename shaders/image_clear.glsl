// One image cleared in compute to `value`: a clear through the H100's ROPs
// costs ten times as much (../shared/notes/gpu-facts.md). The prelude names
// IMAGE_FORMAT, the unsigned format of the texture's texel size, to which
// any texture of that size binds: the visibility buffer's R32F depth as
// r32ui (pass_visibility.c). `value` holds the texel's bits.
layout(local_size_x = 8, local_size_y = 8) in;

layout(IMAGE_FORMAT, binding = 0) writeonly uniform uimage2D target;
uniform uvec4 value;

void main()
{
    ivec2 texel = ivec2(gl_GlobalInvocationID.xy);
    if (all(lessThan(texel, imageSize(target))))
        imageStore(target, texel, value);
}
