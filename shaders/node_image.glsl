// image (generator/nodes/image.c): the file the framework decoded to
// scene-linear and bound at unit 8, looked up through the inverse of the
// node's transform (scale about the UV centre, rotate, move by offset).
#include "node_common.glsl"

layout(binding = 8) uniform sampler2D input_image;
uniform float scale;     // repeats across the UV square
uniform vec2 offset;     // UV units
uniform float rotation;  // degrees, counter-clockwise
uniform int tiling;      // 0 repeat, 1 mirror, 2 clamp

vec4 evaluate(vec2 uv)
{
    float a = radians(-rotation);  // the inverse turn maps output to image
    mat2 turn = mat2(cos(a), sin(a), -sin(a), cos(a));
    vec2 st = turn * (uv - 0.5 - offset) * scale + 0.5;
    if (tiling == 1)
        st = 1.0 - abs(1.0 - mod(st, 2.0));  // 0..1..0 triangle wave
    else if (tiling == 2)
        st = clamp(st, 0.5 / vec2(textureSize(input_image, 0)),
                   1.0 - 0.5 / vec2(textureSize(input_image, 0)));
    // The texture wraps (GL_REPEAT), so repeat needs nothing; level 0: the
    // upload has no mipmaps.
    return textureLod(input_image, st, 0.0);
}
