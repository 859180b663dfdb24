// Scene-linear HDR to the display: exposure, then the OCIO display/view
// transform. The function sf_ocio_display is OCIO's own GLSL for the chosen
// view (platform/colour_ocio.cpp), pasted in before this file.
layout(local_size_x = 8, local_size_y = 8) in;

layout(binding = 0) uniform sampler2D hdr_colour;
layout(rgba8, binding = 0) writeonly uniform image2D display_colour;
uniform float exposure_scale; // 2^exposure

void main()
{
    ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(pixel, imageSize(display_colour))))
        return;
    vec4 linear = texelFetch(hdr_colour, pixel, 0);
    vec4 display = sf_ocio_display(vec4(linear.rgb * exposure_scale, 1.0));
    imageStore(display_colour, pixel, vec4(clamp(display.rgb, 0.0, 1.0), linear.a));
}
