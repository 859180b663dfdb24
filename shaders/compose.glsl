// The screen-space shading and composition, Equation 4 (thesis 6.1):
//   SSS        = AmbDif_blur * SSAO + Specular * Skin_spec
//   Reflection = EnvMap(reflect) * Skin_refl * SSAO              (4.1, 4.2)
//   Final      = SSS * Albedo + Reflection
// (with --ao gtao, GTAO's visibility stands for SSAO: through its
// multi-bounce fit on AmbDif_blur, as it is on the reflection).
// AmbDif_blur is the blurred lightmap looked up through the G-buffer's UV
// (2.3.3); Specular is Phong from every light with the bumped normal;
// EnvMap is the environment in the view vector reflected about the normal
// (Equation 3), attenuated by SSAO as the thesis's self-reflection trick.
// Background pixels show the environment.
layout(local_size_x = 8, local_size_y = 8) in;

#include "compose_inputs.glsl"

layout(binding = 13) uniform sampler2D lightmap_blurred;
ivec2 lightmap_size() { return textureSize(lightmap_blurred, 0); }
vec4 lightmap_texel(ivec2 texel) { return texelFetch(lightmap_blurred, texel, 0); }
vec3 diffused_light_at(vec2 lightmap_point) { return lightmap_bilinear(lightmap_point); }

void main()
{
    ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
    screen_point point;
    if (!screen_surface(pixel, point))
        return;
    vec3 n = point.normal, to_camera = point.to_camera;

    vec3 specular = vec3(0.0);
    if (effects.w != 0) {
        for (int i = 0; i < light_count; i++) {
            vec3 radiance;
            vec3 l = light_direction(i, point.position, radiance);
            if (dot(n, l) > 0.0)
                specular += radiance * pow(max(dot(reflect(-l, n), to_camera), 0.0), skin_lighting.w);
        }
        specular *= skin_lighting.z * point.normal_specular.a;
    }
    vec3 sss = diffused_light(pixel) * point.diffuse_occlusion + specular;

    vec3 reflection = vec3(0.0);
    if (effects.z != 0) {
        // Equation 3: v_r = 2 (v . n) n - v, v the unit vector to the viewer.
        vec3 reflected = 2.0 * dot(to_camera, n) * n - to_camera;
        reflection = environment_radiance(reflected) * skin_surface.y * point.albedo_map.a * point.occlusion;
    }
    vec3 terms[5] = vec3[5](sss * point.albedo_map.rgb + reflection, sss, specular, reflection,
                            vec3(point.occlusion));
    imageStore(hdr_colour, pixel, vec4(terms[output_term], 1.0));
}
