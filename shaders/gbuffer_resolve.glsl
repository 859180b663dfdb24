// The G-buffer from the visibility buffer (gbuffer_fragment.glsl): per
// pixel, the triangle's corners read from the mesh's own buffers, their
// attributes interpolated at the point where the pixel's view ray meets the
// triangle (perspective-correct, as the rasteriser's), and what the
// screen-space passes need written: the view-space bumped normal (SSAO
// samples around it, 3.2.2) and the specular map; the linear albedo and the
// reflectivity map (skin mode: the roughness map); the UV that finds the
// blurred lightmap. Position comes back from depth. The albedo's mip is
// chosen from the UV's change to the neighbouring pixels' rays, where a
// fragment shader has its quad's derivatives.
layout(local_size_x = 8, local_size_y = 8) in;

#include "bump.glsl"
#include "mesh_corners.glsl"
#include "view_space.glsl"

layout(binding = 8) uniform usampler2D visibility;
layout(binding = 9) uniform sampler2D depth_buffer;
layout(rgba16f, binding = 0) writeonly uniform image2D normal_out;
layout(rgba16f, binding = 1) writeonly uniform image2D albedo_out;
layout(rg32f, binding = 2) writeonly uniform image2D uv_out;

// A corner with its position in view space.
mesh_corner read_corner(uint triangle, uint k)
{
    mesh_corner corner = mesh_corner_read(triangle, k);
    corner.position = (view * vec4(corner.position, 1.0)).xyz;
    return corner;
}

// The weights of corners 1 and 2 where the ray meets the triangle's plane
// (Moller and Trumbore 1997 with the ray from the origin, no range test:
// a neighbour's ray may pass beside the triangle, as a quad's does).
vec2 ray_barycentrics(vec3 ray, vec3 p0, vec3 edge1, vec3 edge2)
{
    vec3 p = cross(ray, edge2);
    float det = dot(edge1, p);
    if (abs(det) < 1e-30)
        return vec2(1.0 / 3.0); // edge-on: the triangle's centre
    vec3 s = -p0, q = cross(s, edge1);
    return vec2(dot(s, p), dot(ray, q)) / det;
}

void main()
{
    ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(pixel, ivec2(depth_range.zw))))
        return;
    // The background keeps what it had: later passes read only where depth
    // is a surface (and the visibility buffer is not cleared).
    if (texelFetch(depth_buffer, pixel, 0).r >= 1.0)
        return;
    uint triangle = texelFetch(visibility, pixel, 0).r - 1u;
    mesh_corner v0 = read_corner(triangle, 0u), v1 = read_corner(triangle, 1u),
                v2 = read_corner(triangle, 2u);
    vec3 p0 = v0.position, edge1 = v1.position - p0, edge2 = v2.position - p0;
    vec2 centre = vec2(pixel) + 0.5;
    vec2 w = ray_barycentrics(view_ray(centre), p0, edge1, edge2);
    vec2 w_x = ray_barycentrics(view_ray(centre + vec2(1.0, 0.0)), p0, edge1, edge2);
    vec2 w_y = ray_barycentrics(view_ray(centre + vec2(0.0, 1.0)), p0, edge1, edge2);
    vec2 surface_uv = interpolate(v0.uv, v1.uv, v2.uv, w);
    vec2 uv_dx = interpolate(v0.uv, v1.uv, v2.uv, w_x) - surface_uv;
    vec2 uv_dy = interpolate(v0.uv, v1.uv, v2.uv, w_y) - surface_uv;

    vec3 n = normalize(interpolate(v0.normal, v1.normal, v2.normal, w));
    // The rasteriser's front face: counter-clockwise as the camera sees it.
    // Open meshes show their inside, whose normal faces away.
    if (dot(cross(edge1, edge2), p0) > 0.0)
        n = -n;
    if (effects.x != 0)
        n = bumped_normal(n, interpolate(v0.tangent, v1.tangent, v2.tangent, w), surface_uv,
                          skin_surface.x);
    vec3 view_normal = normalize(mat3(view) * n);
    float specular_map = channel_at_lod(CHANNEL_SPECULAR, surface_uv, 0.0).r;
    // Skin mode has no Skin_refl; its roughness map takes the place.
    float surface_map = channel_at_lod(skin_effects.z != 0 ? CHANNEL_ROUGHNESS
                                                           : CHANNEL_REFLECTIVITY,
                                       surface_uv, 0.0).r;
    vec3 albedo = channel_has_map[CHANNEL_ALBEDO] != 0
                      ? textureGrad(channel_map[CHANNEL_ALBEDO], surface_uv, uv_dx, uv_dy).rgb
                      : channel_constant[CHANNEL_ALBEDO].rgb;
    imageStore(normal_out, pixel, vec4(view_normal, specular_map));
    imageStore(albedo_out, pixel, vec4(albedo, surface_map));
    imageStore(uv_out, pixel, vec4(surface_uv, 0.0, 0.0));
}
