// Skin diffusion's step to half size (renderer/pass_skin_diffusion.c):
// each half-size texel the mean of the 2 x 2 lightmap texels under it
// that lie on the chart of the first covered one (alpha = chart + 1), so
// charts side by side in the atlas stay apart as the blur keeps them
// (skin_diffusion.glsl). None covered: 0, no skin.
layout(local_size_x = 8, local_size_y = 8) in;

layout(rgba16f, binding = 1) readonly uniform image2D source;
layout(rgba16f, binding = 0) writeonly uniform image2D target;

void main()
{
    ivec2 texel = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(texel, imageSize(target))))
        return;
    ivec2 size = imageSize(source);
    vec4 sum = vec4(0.0);
    float chart = 0.0;
    for (int i = 0; i < 4; i++) {
        ivec2 at = 2 * texel + ivec2(i & 1, i >> 1);
        vec4 light = all(lessThan(at, size)) ? imageLoad(source, at) : vec4(0.0);
        chart = chart == 0.0 ? light.a : chart;
        if (light.a != 0.0 && light.a == chart)
            sum += vec4(light.rgb, 1.0);
    }
    imageStore(target, texel, sum.a > 0.0 ? vec4(sum.rgb / sum.a, chart) : vec4(0.0));
}
