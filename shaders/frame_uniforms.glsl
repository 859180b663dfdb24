// Per-frame data every pass reads (renderer/renderer_internal.h mirrors it).
const int MAX_LIGHTS = 8;

layout(std140, binding = 0) uniform frame_uniforms {
    mat4 view_projection;
    vec4 camera_position;
    vec4 camera_right;      // w: tan(fov_y / 2) * aspect
    vec4 camera_up;         // w: tan(fov_y / 2)
    vec4 camera_forward;
    vec4 light_vector[MAX_LIGHTS];   // w 0: direction toward the light; w 1: position
    vec4 light_radiance[MAX_LIGHTS]; // colour * intensity
    vec4 irradiance_sh[9];           // times the environment intensity
    vec4 environment;                // x intensity, y cos(rotation), z sin(rotation)
    vec4 material;                   // x specular, y exponent, z normal strength
    int light_count;
};
