// One separable half of one Gaussian of the skin's diffusion profile
// (d'Eon and Luebke, GPU Gems 3 ch. 14): the profile is a sum of Gaussians,
// and a Gaussian of variance v_i is the previous one (v_(i-1)) blurred by
// one of variance v_i - v_(i-1), so six Gaussians are six successive
// two-pass blurs, each of seven taps whatever its width. The v pass writes
// the Gaussian into its own layer; the passes that read the diffused light
// sum the layers with their RGB weights (shaders/profile_gaussians.glsl).
// Widths are in mm per colour channel (the profile scaled by the scatter
// radius) and become texels through the stretch map at the texel (length
// per UV unit), so the profile keeps its size in mm across the UV layout.
// A tap counts only if it lies on the same UV chart (alpha = chart + 1):
// charts side by side in the atlas never bleed into each other.
// A work group writes LINES segments of SEGMENT texels along the pass and
// first loads them, with as many texels either side as its farthest tap
// reaches (up to REACH_MAX), into shared memory: the taps, one sigma apart,
// then read the segment once from the image and seven times from the
// tile, where each was a load of its own from the image (through L2: taps
// a sigma apart rarely share a cache line). A farther tap is loaded as
// before.
layout(local_size_x = 256) in; // SEGMENT x LINES, along the pass first

#include "frame_uniforms.glsl"

layout(binding = 9) uniform sampler2D texture_stretch; // r, g: scene units per UV unit
layout(rgba16f, binding = 1) readonly uniform image2D source; // RGB light, a = chart + 1
layout(rgba16f, binding = 0) writeonly uniform image2D target;

uniform ivec2 step_direction;  // (1, 0): along u, (0, 1): along v
uniform vec3 variance_mm2;     // what this Gaussian adds, per channel
uniform float mm_per_unit;

const int TAPS = 3;            // each side of the centre: seven in all
const float NEGLIGIBLE_TAP_SIGMAS = 4.08; // sqrt(2 ln 2^12), as the taps explain
const int SEGMENT = 32;        // texels along the pass a work group writes (pass_skin_diffusion.c)
const int LINES = 8;           // its segments side by side
const int REACH_MAX = 48;      // texels either side the tile holds: 3 sigma of the widest
                               // Gaussian at radius x1 on a head at 2048 (about 15 texels)
const int TILE = SEGMENT + 2 * REACH_MAX;
shared vec4 tile[LINES * TILE];
shared int group_reach;        // the farthest tap of the group's texels, up to REACH_MAX

ivec2 size;
int along, line;               // this invocation's place in the group's tile

// The source `offset` texels along the pass from this invocation's texel:
// from the tile where it holds it, else from the image; 0 off the image.
vec4 source_at(ivec2 texel, int offset)
{
    if (abs(offset) <= group_reach)
        return tile[line * TILE + REACH_MAX + along + offset];
    ivec2 at = texel + offset * step_direction;
    return all(greaterThanEqual(at, ivec2(0))) && all(lessThan(at, size)) ? imageLoad(source, at)
                                                                       : vec4(0.0);
}

void main()
{
    size = imageSize(target);
    along = int(gl_LocalInvocationIndex) % SEGMENT;
    line = int(gl_LocalInvocationIndex) / SEGMENT;
    ivec2 across = step_direction.yx;
    ivec2 origin = step_direction * (int(gl_WorkGroupID.x) * SEGMENT) +
                   across * (int(gl_WorkGroupID.y) * LINES);
    ivec2 texel = origin + step_direction * along + across * line;
    bool inside = all(lessThan(texel, size));
    vec4 centre = inside ? imageLoad(source, texel) : vec4(0.0);

    vec2 stretch = texelFetch(texture_stretch, min(texel, size - 1), 0).rg;
    float along_uv = step_direction.x != 0 ? stretch.x : stretch.y;
    float texel_mm = max(along_uv * mm_per_unit * lightmap_uv.y / float(size.x), 1e-6);
    // Per channel, in texels. Taps one sigma apart (the seven span +-3
    // sigma), or one texel apart for a Gaussian narrower than a texel, which
    // then weighs the centre alone.
    vec3 sigma = sqrt(variance_mm2) / texel_mm;
    vec3 spacing = max(sigma, vec3(1.0));
    vec3 inverse_variance = 1.0 / max(sigma * sigma, vec3(1e-6));
    // Narrower than a texel, a tap k texels out weighs exp(-k^2 / 2 sigma^2):
    // below 2^-12 (under the RGBA16F target's precision, 2^-11, both sides
    // together) past k = sigma sqrt(2 ln 2^12) = 4.08 sigma, so those taps
    // are not fetched: the profile's first Gaussians, a fraction of a texel
    // wide at the usual lightmap sizes, take few taps or none.
    int taps = min(TAPS, int(NEGLIGIBLE_TAP_SIGMAS * max(max(sigma.r, sigma.g), sigma.b)));
    ivec3 farthest = ivec3(round(float(taps) * spacing));
    int reach = inside && centre.a != 0.0 ? max(max(farthest.x, farthest.y), farthest.z) : 0;

    // The tile: every invocation reaches the barriers (no return before them).
    if (gl_LocalInvocationIndex == 0u)
        group_reach = 0;
    barrier();
    atomicMax(group_reach, min(reach, REACH_MAX));
    barrier();
    int width = SEGMENT + 2 * group_reach;
    for (int i = int(gl_LocalInvocationIndex); group_reach > 0 && i < LINES * width;
         i += SEGMENT * LINES) {
        int tile_line = i / width, tile_along = i % width - group_reach;
        ivec2 at = origin + step_direction * tile_along + across * tile_line;
        tile[tile_line * TILE + REACH_MAX + tile_along] =
            all(greaterThanEqual(at, ivec2(0))) && all(lessThan(at, size)) ? imageLoad(source, at)
                                                                           : vec4(0.0);
    }
    barrier();

    if (!inside)
        return;
    if (centre.a == 0.0) { // no skin here
        imageStore(target, texel, vec4(0.0));
        return;
    }
    vec3 sum = centre.rgb, weight_sum = vec3(1.0);
    for (int k = -taps; k <= taps; k++) {
        if (k == 0)
            continue;
        ivec3 offset = ivec3(round(float(k) * spacing));
        // Channels whose taps land on the same texel share one read (all
        // of them where the scatter radius is the same in R, G and B).
        vec4 tap;
        for (int c = 0; c < 3; c++) {
            if (c == 0 || offset[c] != offset[c - 1])
                tap = source_at(texel, offset[c]);
            float x = float(offset[c]);
            float weight = tap.a == centre.a ? exp(-0.5 * x * x * inverse_variance[c]) : 0.0;
            sum[c] += weight * tap[c];
            weight_sum[c] += weight;
        }
    }
    imageStore(target, texel, vec4(sum / weight_sum, centre.a));
}
