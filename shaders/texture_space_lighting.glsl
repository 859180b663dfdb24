// The lightmap (thesis 2.3.1, Equation 4 line 1 before the blur):
//   AmbDif = Ambient * Skin_amb + Diffuse * Skin_dif
// per covered texel, with the bump-mapped normal. Diffuse is Lambert from
// every light (the thesis adds one pass per light; one loop here), Ambient
// the environment's irradiance E(n) / pi. Specular is left to the screen
// pass: it is reflected at the surface and does not scatter (2.2).
layout(local_size_x = 8, local_size_y = 8) in;

#include "environment.glsl"
#include "texture_space_surface.glsl"

layout(rgba16f, binding = 0) writeonly uniform image2D lightmap;

void main()
{
    ivec2 texel = ivec2(gl_GlobalInvocationID.xy);
    ivec2 size = imageSize(lightmap);
    if (any(greaterThanEqual(texel, size)))
        return;
    texture_space_point point;
    if (!texture_space_surface(texel, size, point)) { // background: black, coverage 0
        imageStore(lightmap, texel, vec4(0.0));
        store_bumped_normal(texel, vec4(0.0));
        return;
    }
    vec3 n = point.normal;
    vec3 ambient = environment_irradiance(n) / PI;
    vec3 diffuse = vec3(0.0);
    for (int i = 0; i < light_count; i++) {
        vec3 radiance;
        vec3 l = light_direction(i, point.position, radiance);
        diffuse += radiance * max(dot(n, l), 0.0);
    }
    vec3 ambient_diffuse = ambient * skin_lighting.x + diffuse * skin_lighting.y;
    imageStore(lightmap, texel, vec4(ambient_diffuse, 1.0));
    store_bumped_normal(texel, vec4(n, 1.0));
}
