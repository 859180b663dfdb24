// The texture set's channels (include/skinforge/sf_texture_set.h): a map where the
// set has one, else its constant. Indices follow sf_channel.
const int CHANNEL_ALBEDO = 0;
const int CHANNEL_HEIGHT = 1;
const int CHANNEL_NORMAL = 2;
const int CHANNEL_REFLECTIVITY = 3;
const int CHANNEL_SPECULAR = 4;
const int CHANNEL_ROUGHNESS = 5;
const int CHANNEL_COUNT = 6;

layout(binding = 1) uniform sampler2D channel_map[CHANNEL_COUNT];
uniform vec4 channel_constant[CHANNEL_COUNT];
uniform int channel_has_map[CHANNEL_COUNT];

vec4 channel_at_lod(int channel, vec2 uv, float lod)
{
    return channel_has_map[channel] != 0 ? textureLod(channel_map[channel], uv, lod)
                                         : channel_constant[channel];
}
