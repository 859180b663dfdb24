// Mesh bakes, second step: ambient occlusion by rays against the mesh
// (shaders/bvh.glsl), from one texel of each block x block texels (the
// first covered one, bake_surface.glsl): block 2 traces a quarter of the
// texels, which bake_upsample.glsl spreads to the rest; block 1 traces
// the texels it could not serve, those whose occlusion.a it left below 0.
//   ray_count rays from the normal's hemisphere, cosine-distributed
//   (Malley's method: a stratified point of the unit disc lifted to the
//   hemisphere), so the fraction that travel ao_distance without a hit is
//   the cosine-weighted visibility A = (1/pi) integral V(w) (n.w) dw, as
//   Cycles' AO pass measures it. The point set is Hammersley's, turned per
//   texel (Cranley-Patterson rotation), so neighbouring texels' errors do
//   not line up into bands. The bent normal is the mean open direction.
// The rays go in batches, one dispatch each, summed in `accumulated`
// (xyz: open directions, w: open rays); the last batch writes the result.
// Batches keep each invocation's loops short: llvmpipe ends a shader's
// loops after 65535 iterations in all, which a thousand rays of BVH
// traversal pass, and a GPU's watchdog ends long dispatches.
layout(local_size_x = 8, local_size_y = 8) in;

#include "bvh.glsl"
#include "bake_surface.glsl"

layout(rgba16f, binding = 0) uniform image2D occlusion; // per block: rgb bent normal, a AO
layout(rgba32f, binding = 2) uniform image2D accumulated;

uniform int block;             // texels a side that one traced texel stands for
uniform int ray_count;         // in all
uniform int ray_first, ray_batch; // this dispatch's
uniform float ao_distance;     // mesh units
uniform float ray_offset;      // mesh units: start this far off the surface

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
    ivec2 cell = ivec2(gl_GlobalInvocationID.xy), texel;
    if (any(greaterThanEqual(cell, imageSize(occlusion))) ||
        (block == 1 && imageLoad(occlusion, cell).a >= 0.0) || !bake_representative(cell, block, texel))
        return;
    vec3 position = texelFetch(baked_position, texel, 0).xyz;
    vec3 n = normalize(texelFetch(baked_normal, texel, 0).xyz);
    vec3 tangent = normalize(abs(n.z) < 0.999 ? cross(n, vec3(0.0, 0.0, 1.0))
                                              : cross(n, vec3(1.0, 0.0, 0.0)));
    vec3 bitangent = cross(n, tangent);
    // Rays start off the triangle's own plane, and one the smooth normal's
    // hemisphere sends below that plane is mirrored above it: else the
    // facets of a convex surface would shadow themselves at grazing angles.
    vec3 geometric = normalize(texelFetch(baked_geometric_normal, texel, 0).xyz);
    vec3 origin = position + geometric * ray_offset;
    uint seed = hash(uint(texel.x) * 73856093u ^ uint(texel.y) * 19349663u);
    vec2 rotation = vec2(float(hash(seed) >> 8) / 16777216.0, float(hash(seed + 1u) >> 8) / 16777216.0);
    vec4 open = ray_first == 0 ? vec4(0.0) : imageLoad(accumulated, cell);
    for (int i = ray_first; i < min(ray_first + ray_batch, ray_count); i++) {
        vec2 xi = fract(vec2((float(i) + 0.5) / float(ray_count), radical_inverse(uint(i))) + rotation);
        float radius = sqrt(xi.x), angle = 2.0 * PI * xi.y;
        vec3 direction = tangent * (radius * cos(angle)) + bitangent * (radius * sin(angle)) +
                         n * sqrt(max(1.0 - xi.x, 0.0));
        direction -= 2.0 * min(dot(direction, geometric), 0.0) * geometric;
        if (bvh_trace(origin, direction, ray_offset, ao_distance, true) > ao_distance)
            open += vec4(direction, 1.0);
    }
    if (ray_first + ray_batch < ray_count)
        imageStore(accumulated, cell, open);
    else
        imageStore(occlusion, cell, vec4(open.w > 0.0 ? normalize(open.xyz) : n, open.w / float(ray_count)));
}
