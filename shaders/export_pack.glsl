// Exports: one file's texels. Output channel i is offset[i] + scale[i] *
// (component[i] of the texture on unit 8 + i): a copy (1, 0), an inverse
// (-1, 1: smoothness, DirectX green) or a constant (0, c: metallic 0);
// where srgb[i] is set, then encoded with the sRGB curve, the config's
// "sRGB - Texture" (platform/colour/skinforge.ocio: exponent 2.4 with a
// linear segment, offset 0.055), as colour textures are stored.
// Written as the file stores it, into a buffer: rows top down, `channels`
// samples a texel of `sample_bytes` each (1: 8-bit, 2: 16-bit unsigned
// or half, 4: float), packed tight. The buffer is host memory mapped for
// good (export.c, struct readback), so these are the very bytes the
// encoder reads: no read-back copy, no conversion on the CPU. (Reading a
// float texture back as 8- or 16-bit samples of fewer channels makes the
// driver convert every texel on the CPU: seconds at 4096² on the H100's
// host.) One invocation a 32-bit word of the file.
layout(local_size_x = 64) in;

layout(binding = 8) uniform sampler2D source_0;
layout(binding = 9) uniform sampler2D source_1;
layout(binding = 10) uniform sampler2D source_2;
layout(binding = 11) uniform sampler2D source_3;
layout(std430, binding = 1) writeonly buffer packed_buffer { uint packed_words[]; };

uniform ivec4 component;
uniform vec4 scale;
uniform vec4 offset;
uniform bvec4 srgb;
uniform int size;          // texels a side
uniform int channels;      // 1 to 4
uniform int sample_bytes;  // 1, 2 or 4
uniform bool half_float;   // 2-byte samples as halves, not unsigned integers

vec4 srgb_encode(vec4 linear)
{
    vec4 curve = 1.055 * pow(max(linear, vec4(0.0)), vec4(1.0 / 2.4)) - 0.055;
    return mix(curve, 12.92 * linear, lessThanEqual(linear, vec4(0.0031308)));
}

// Sample `index` of the file (texel index / channels, top row first).
float file_sample(uint index)
{
    int texel = int(index / uint(channels)), channel = int(index % uint(channels));
    ivec2 at = ivec2(texel % size, size - 1 - texel / size); // GL's rows go up
    float from = channel == 0   ? texelFetch(source_0, at, 0)[component.x]
                 : channel == 1 ? texelFetch(source_1, at, 0)[component.y]
                 : channel == 2 ? texelFetch(source_2, at, 0)[component.z]
                                : texelFetch(source_3, at, 0)[component.w];
    float value = offset[channel] + scale[channel] * from;
    return srgb[channel] ? srgb_encode(vec4(value)).x : value;
}

void main()
{
    uint word = gl_GlobalInvocationID.y * gl_NumWorkGroups.x * 64u + gl_GlobalInvocationID.x;
    uint samples = uint(size) * uint(size) * uint(channels);
    uint per_word = 4u / uint(sample_bytes);
    uint first = word * per_word;
    if (first >= samples)
        return;
    uint bits = 0u;
    for (uint k = 0u; k < per_word && first + k < samples; k++) {
        float value = file_sample(first + k);
        // Unsigned samples round to nearest, as GL's conversion does.
        if (sample_bytes == 4)
            bits = floatBitsToUint(value);
        else if (sample_bytes == 2)
            bits |= (half_float ? packHalf2x16(vec2(value, 0.0))
                                : uint(round(clamp(value, 0.0, 1.0) * 65535.0))) << (16u * k);
        else
            bits |= uint(round(clamp(value, 0.0, 1.0) * 255.0)) << (8u * k);
    }
    packed_words[word] = bits;
}
