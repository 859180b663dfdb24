// The screen-space shading and composition, Equation 4 (thesis 6.1):
//   SSS        = AmbDif_blur * SSAO + Specular * Skin_spec
//   Reflection = EnvMap(reflect) * Skin_refl * SSAO              (4.1, 4.2)
//   Final      = SSS * Albedo + Reflection
// AmbDif_blur is the blurred lightmap looked up through the G-buffer's UV
// (2.3.3); Specular is Phong from every light with the bumped normal;
// EnvMap is the environment in the view vector reflected about the normal
// (Equation 3), attenuated by SSAO as the thesis's self-reflection trick.
// Background pixels show the environment.
layout(local_size_x = 8, local_size_y = 8) in;

#include "environment.glsl"
#include "view_space.glsl"

layout(binding = 0) uniform sampler2D environment_map;
layout(binding = 8) uniform sampler2D depth_buffer;
layout(binding = 9) uniform sampler2D view_normals;
layout(binding = 10) uniform sampler2D albedo_buffer;
layout(binding = 11) uniform sampler2D uv_buffer;
layout(binding = 12) uniform sampler2D occlusion;
layout(binding = 13) uniform sampler2D lightmap_blurred;
layout(rgba16f, binding = 0) writeonly uniform image2D hdr_colour;
uniform int output_term; // 0 final, 1 SSS, 2 specular, 3 reflection

vec3 environment_radiance(vec3 direction)
{
    return environment.x * textureLod(environment_map, environment_uv(direction), 0.0).rgb;
}

// Bilinear lookup that weights the four texels by their alpha (covered or
// reached by the blur), so a chart's edge never averages in black.
vec3 lightmap_at(vec2 uv)
{
    vec2 size = vec2(textureSize(lightmap_blurred, 0));
    vec2 position = uv * size - 0.5;
    ivec2 base = ivec2(floor(position));
    vec2 f = position - vec2(base);
    vec3 sum = vec3(0.0);
    float weight_sum = 0.0;
    for (int y = 0; y < 2; y++)
        for (int x = 0; x < 2; x++) {
            ivec2 at = clamp(base + ivec2(x, y), ivec2(0), ivec2(size) - 1);
            vec4 texel = texelFetch(lightmap_blurred, at, 0);
            float weight = (x == 1 ? f.x : 1.0 - f.x) * (y == 1 ? f.y : 1.0 - f.y) * texel.a;
            sum += weight * texel.rgb;
            weight_sum += weight;
        }
    return weight_sum > 0.0 ? sum / weight_sum : vec3(0.0);
}

void main()
{
    ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(pixel, ivec2(depth_range.zw))))
        return;
    float depth = texelFetch(depth_buffer, pixel, 0).r;
    vec3 view_p = view_position(vec2(pixel) + 0.5, min(depth, 0.999999));
    mat3 view_to_world = transpose(mat3(view));
    vec3 to_camera = -normalize(view_to_world * view_p);
    if (depth >= 1.0) {
        vec3 background = output_term == 0 ? environment_radiance(-to_camera) : vec3(0.0);
        imageStore(hdr_colour, pixel, vec4(background, 1.0));
        return;
    }
    vec4 normal_specular = texelFetch(view_normals, pixel, 0);
    vec4 albedo_reflectivity = texelFetch(albedo_buffer, pixel, 0);
    vec3 n = normalize(view_to_world * normal_specular.xyz);
    vec3 world_p = camera_position.xyz - to_camera * length(view_p);
    float ssao = effects.y != 0 ? texelFetch(occlusion, pixel, 0).a : 1.0;

    vec3 specular = vec3(0.0);
    if (effects.w != 0) {
        for (int i = 0; i < light_count; i++) {
            vec3 radiance;
            vec3 l = light_direction(i, world_p, radiance);
            if (dot(n, l) > 0.0)
                specular += radiance * pow(max(dot(reflect(-l, n), to_camera), 0.0), skin_lighting.w);
        }
        specular *= skin_lighting.z * normal_specular.a;
    }
    vec3 ambient_diffuse = lightmap_at(texelFetch(uv_buffer, pixel, 0).xy);
    vec3 sss = ambient_diffuse * ssao + specular;

    vec3 reflection = vec3(0.0);
    if (effects.z != 0) {
        // Equation 3: v_r = 2 (v . n) n - v, v the unit vector to the viewer.
        vec3 reflected = 2.0 * dot(to_camera, n) * n - to_camera;
        reflection = environment_radiance(reflected) * skin_surface.y * albedo_reflectivity.a * ssao;
    }
    vec3 terms[4] = vec3[4](sss * albedo_reflectivity.rgb + reflection, sss, specular, reflection);
    imageStore(hdr_colour, pixel, vec4(terms[output_term], 1.0));
}
