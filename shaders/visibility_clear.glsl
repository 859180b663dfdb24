// The visibility buffer's depth, cleared to the far plane in compute (a
// clear through the H100's ROPs costs ten times as much,
// ../shared/notes/gpu-facts.md). The triangle numbers are read only where
// depth is nearer, so they are not cleared.
layout(local_size_x = 8, local_size_y = 8) in;

layout(r32ui, binding = 0) writeonly uniform uimage2D depth_bits;

void main()
{
    ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
    if (all(lessThan(pixel, imageSize(depth_bits))))
        imageStore(depth_bits, pixel, uvec4(floatBitsToUint(1.0)));
}
