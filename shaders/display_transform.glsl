// Scene-linear HDR to the display: exposure, then the OCIO display/view
// transform. The function sf_ocio_display is OCIO's own GLSL for the chosen
// view (platform/colour_ocio.cpp), pasted in before this file. Data views
// (normals, depth, occlusion) skip both and are written as they are.
layout(local_size_x = 8, local_size_y = 8) in;

layout(binding = 8) uniform sampler2D linear_colour;
layout(rgba8, binding = 0) writeonly uniform image2D display_colour;
uniform float exposure_scale; // 2^exposure
uniform bool is_colour;

void main()
{
    ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(pixel, imageSize(display_colour))))
        return;
    vec4 linear = texelFetch(linear_colour, pixel, 0);
    vec4 display = is_colour ? sf_ocio_display(vec4(linear.rgb * exposure_scale, 1.0)) : linear;
    imageStore(display_colour, pixel, vec4(clamp(display.rgb, 0.0, 1.0), 1.0));
}
