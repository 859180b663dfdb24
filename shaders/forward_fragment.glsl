// The simple forward pass: Lambert diffuse from each light and from the
// environment's irradiance, a Blinn-Phong highlight, all scene-linear.
// Tangent-space normal map with the mesh's per-vertex tangent frame
// (bitangent = w * cross(n, t), the convention of sf_mesh.h / MikkTSpace).
#include "environment.glsl"

in vec3 world_position;
in vec3 world_normal;
in vec4 world_tangent;
in vec2 surface_uv;

layout(binding = 1) uniform sampler2D albedo_map;
layout(binding = 3) uniform sampler2D normal_map;
layout(binding = 5) uniform sampler2D specular_map;
uniform vec4 albedo_constant;
uniform vec4 normal_constant;
uniform vec4 specular_constant;
uniform bvec4 has_map; // albedo, normal, specular

layout(location = 0) out vec4 hdr_colour;

vec3 shading_normal()
{
    vec3 n = normalize(world_normal);
    vec3 t = normalize(world_tangent.xyz - n * dot(n, world_tangent.xyz));
    vec3 b = world_tangent.w * cross(n, t);
    vec3 tangent_normal = (has_map.y ? texture(normal_map, surface_uv) : normal_constant).xyz * 2.0 - 1.0;
    tangent_normal.xy *= material.z;
    vec3 bumped = normalize(mat3(t, b, n) * tangent_normal);
    return gl_FrontFacing ? bumped : -bumped;
}

void main()
{
    vec3 albedo = (has_map.x ? texture(albedo_map, surface_uv) : albedo_constant).rgb;
    float specular_scale = (has_map.z ? texture(specular_map, surface_uv) : specular_constant).r;
    vec3 n = shading_normal();
    vec3 v = normalize(camera_position.xyz - world_position);

    // Diffuse: the light's intensity already carries the Lambertian 1/pi
    // (renderer/sf_scene.h); the environment's irradiance does not.
    vec3 diffuse = environment_irradiance(n) / PI;
    vec3 highlight = vec3(0.0);
    for (int i = 0; i < light_count; i++) {
        vec3 to_light = light_vector[i].xyz;
        vec3 radiance = light_radiance[i].rgb;
        if (light_vector[i].w > 0.5) {
            to_light = light_vector[i].xyz - world_position;
            float distance_squared = max(dot(to_light, to_light), 1e-8);
            radiance /= distance_squared;
        }
        vec3 l = normalize(to_light);
        float cosine = max(dot(n, l), 0.0);
        diffuse += radiance * cosine;
        vec3 h = normalize(l + v);
        // Normalised Blinn-Phong, so the exponent changes the shape, not
        // the energy, of the highlight.
        float normalisation = (material.y + 8.0) / 8.0;
        highlight += radiance * cosine * normalisation * pow(max(dot(n, h), 0.0), material.y);
    }
    hdr_colour = vec4(albedo * diffuse + material.x * specular_scale * highlight, 1.0);
}
