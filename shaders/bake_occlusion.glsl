// Mesh bakes, second step: from each covered texel, rays against the mesh
// (shaders/bvh.glsl).
//   Ambient occlusion: ray_count rays from the normal's hemisphere,
//   cosine-distributed (Malley's method: a stratified point of the unit
//   disc lifted to the hemisphere), so the fraction that travel
//   ao_distance without a hit is the cosine-weighted visibility
//   A = (1/pi) integral V(w) (n.w) dw, as Cycles' AO pass measures it.
//   The point set is Hammersley's, turned per texel (Cranley-Patterson
//   rotation), so neighbouring texels' errors do not line up into bands.
//   The bent normal is the mean open direction.
//   Thickness: the distance along -n to the first hit, up to thickness_max.
// The rays go in batches, one dispatch each, summed in `accumulated`
// (xyz: open directions, w: open rays); the last batch writes the maps.
// Batches keep each invocation's loops short: llvmpipe ends a shader's
// loops after 65535 iterations in all, which a thousand rays of BVH
// traversal pass, and a GPU's watchdog ends long dispatches.
layout(local_size_x = 8, local_size_y = 8) in;

#include "bvh.glsl"

layout(binding = 8) uniform sampler2D baked_position;  // a = coverage
layout(binding = 9) uniform sampler2D baked_normal;    // a = mean curvature, 1/mm
layout(binding = 10) uniform sampler2D baked_geometric_normal; // the triangle's, same side
layout(rgba16f, binding = 0) writeonly uniform image2D occlusion_out;
layout(rgba32f, binding = 1) writeonly uniform image2D surface_out;
layout(rgba32f, binding = 2) uniform image2D accumulated;

uniform int ray_count;         // in all
uniform int ray_first, ray_batch; // this dispatch's
uniform float ao_distance;     // mesh units
uniform float thickness_max;   // mesh units
uniform float ray_offset;      // mesh units: start this far off the surface
uniform float mm_per_unit;

const float PI = 3.14159265358979;

float radical_inverse(uint bits)
{
    bits = (bits << 16u) | (bits >> 16u);
    bits = ((bits & 0x55555555u) << 1u) | ((bits & 0xAAAAAAAAu) >> 1u);
    bits = ((bits & 0x33333333u) << 2u) | ((bits & 0xCCCCCCCCu) >> 2u);
    bits = ((bits & 0x0F0F0F0Fu) << 4u) | ((bits & 0xF0F0F0F0u) >> 4u);
    bits = ((bits & 0x00FF00FFu) << 8u) | ((bits & 0xFF00FF00u) >> 8u);
    return float(bits) * 2.3283064365386963e-10;
}

uint hash(uint x)
{
    x ^= x >> 16u;
    x *= 0x7feb352du;
    x ^= x >> 15u;
    x *= 0x846ca68bu;
    return x ^ (x >> 16u);
}

void main()
{
    ivec2 texel = ivec2(gl_GlobalInvocationID.xy);
    ivec2 size = imageSize(occlusion_out);
    if (any(greaterThanEqual(texel, size)))
        return;
    vec4 position = texelFetch(baked_position, texel, 0);
    vec4 normal_curvature = texelFetch(baked_normal, texel, 0);
    bool last = ray_first + ray_batch >= ray_count;
    if (position.a < 0.5) {
        if (last) {
            imageStore(occlusion_out, texel, vec4(0.0));
            imageStore(surface_out, texel, vec4(0.0));
        }
        return;
    }
    vec3 n = normalize(normal_curvature.xyz);
    vec3 tangent = normalize(abs(n.z) < 0.999 ? cross(n, vec3(0.0, 0.0, 1.0))
                                              : cross(n, vec3(1.0, 0.0, 0.0)));
    vec3 bitangent = cross(n, tangent);
    // Rays start off the triangle's own plane, and one the smooth normal's
    // hemisphere sends below that plane is mirrored above it: else the
    // facets of a convex surface would shadow themselves at grazing angles.
    vec3 geometric = texelFetch(baked_geometric_normal, texel, 0).xyz;
    vec3 origin = position.xyz + geometric * ray_offset;
    uint seed = hash(uint(texel.x) * 73856093u ^ uint(texel.y) * 19349663u);
    vec2 rotation = vec2(float(hash(seed) >> 8) / 16777216.0, float(hash(seed + 1u) >> 8) / 16777216.0);
    vec4 open = ray_first == 0 ? vec4(0.0) : imageLoad(accumulated, texel);
    for (int i = ray_first; i < min(ray_first + ray_batch, ray_count); i++) {
        vec2 xi = fract(vec2((float(i) + 0.5) / float(ray_count), radical_inverse(uint(i))) + rotation);
        float radius = sqrt(xi.x), angle = 2.0 * PI * xi.y;
        vec3 direction = tangent * (radius * cos(angle)) + bitangent * (radius * sin(angle)) +
                         n * sqrt(max(1.0 - xi.x, 0.0));
        direction -= 2.0 * min(dot(direction, geometric), 0.0) * geometric;
        if (bvh_trace(origin, direction, ray_offset, ao_distance, true) > ao_distance)
            open += vec4(direction, 1.0);
    }
    if (!last) {
        imageStore(accumulated, texel, open);
        return;
    }
    float occlusion = open.w / float(ray_count);
    vec3 bent = open.w > 0.0 ? normalize(open.xyz) : n;
    float thickness = min(bvh_trace(position.xyz - geometric * ray_offset, -n, ray_offset, thickness_max,
                                    false), thickness_max);
    imageStore(occlusion_out, texel, vec4(bent, occlusion));
    imageStore(surface_out, texel,
               vec4(thickness * mm_per_unit, normal_curvature.a, 1.0, 1.0));
}
