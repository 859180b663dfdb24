// The environment seen behind the model: the camera ray of each empty pixel
// looks up the equirectangular map.
#include "environment.glsl"

in vec2 screen_position;
layout(binding = 0) uniform sampler2D environment_map;
layout(location = 0) out vec4 hdr_colour;

void main()
{
    vec3 ray = camera_forward.xyz
             + screen_position.x * camera_right.w * camera_right.xyz
             + screen_position.y * camera_up.w * camera_up.xyz;
    // Level 0: the background shows the map at full resolution; the seam at
    // u = 0/1 would otherwise pick a small mip from the derivative jump.
    hdr_colour = vec4(environment.x * textureLod(environment_map, environment_uv(ray), 0.0).rgb, 1.0);
}
