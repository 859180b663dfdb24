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
layout(local_size_x = 8, local_size_y = 8) in;

#include "frame_uniforms.glsl"

layout(binding = 9) uniform sampler2D texture_stretch; // r, g: scene units per UV unit
layout(rgba16f, binding = 1) readonly uniform image2D source; // RGB light, a = chart + 1
layout(rgba16f, binding = 0) writeonly uniform image2D target;

uniform ivec2 step_direction;  // (1, 0): along u, (0, 1): along v
uniform vec3 variance_mm2;     // what this Gaussian adds, per channel
uniform float added_variance_texels2; // what resampling to this size added, per axis
uniform float mm_per_unit;

const int TAPS = 3;            // each side of the centre: seven in all
const float NEGLIGIBLE_TAP_SIGMAS = 4.08; // sqrt(2 ln 2^12), as the taps explain

// Per channel, in texels of the target, along an axis whose stretch (scene
// units per UV unit) is `along`.
vec3 sigma_texels(float along, int size)
{
    float texel_mm = max(along * mm_per_unit * lightmap_uv.y / float(size), 1e-6);
    return sqrt(max(variance_mm2 - added_variance_texels2 * texel_mm * texel_mm, vec3(0.0))) /
           texel_mm;
}

void main()
{
    ivec2 texel = ivec2(gl_GlobalInvocationID.xy);
    ivec2 size = imageSize(target);
    if (any(greaterThanEqual(texel, size)))
        return;
    vec4 centre = imageLoad(source, texel);
    if (centre.a == 0.0) { // no skin here
        imageStore(target, texel, vec4(0.0));
        return;
    }
    // The stretch map is the lightmap's size; a half-size target reads it
    // at the first of its 2 x 2 texels.
    vec2 stretch = texelFetch(texture_stretch, texel * textureSize(texture_stretch, 0) / size, 0).rg;
    // Taps one sigma apart (the seven span +-3 sigma), or one texel apart
    // for a Gaussian narrower than a texel, which then weighs the centre
    // alone.
    vec3 sigma = sigma_texels(step_direction.x != 0 ? stretch.x : stretch.y, size.x);
    vec3 spacing = max(sigma, vec3(1.0));
    vec3 inverse_variance = 1.0 / max(sigma * sigma, vec3(1e-6));
    vec3 sum = centre.rgb, weight_sum = vec3(1.0);
    // Narrower than a texel, a tap k texels out weighs exp(-k^2 / 2 sigma^2):
    // below 2^-12 (under the RGBA16F target's precision, 2^-11, both sides
    // together) past k = sigma sqrt(2 ln 2^12) = 4.08 sigma, so those taps
    // are not fetched: the profile's first Gaussians, a fraction of a texel
    // wide at the usual lightmap sizes, take few taps or none.
    int taps = min(TAPS, int(NEGLIGIBLE_TAP_SIGMAS * max(max(sigma.r, sigma.g), sigma.b)));
    if (variance_mm2.r == variance_mm2.g && variance_mm2.g == variance_mm2.b) {
        // One width in R, G and B (the same scatter radius in each): one
        // offset, one fetch and one weight a tap, the same numbers the
        // channels would each compute below, at a third of the
        // exponentials (a pass is bound by its taps' arithmetic on the lent
        // H100, not by its bytes: docs/renderer.md).
        for (int k = -taps; k <= taps; k++) {
            if (k == 0)
                continue;
            int offset = int(round(float(k) * spacing.r));
            ivec2 at = texel + offset * step_direction;
            vec4 tap = all(greaterThanEqual(at, ivec2(0))) && all(lessThan(at, size))
                           ? imageLoad(source, at)
                           : vec4(0.0);
            float x = float(offset);
            float weight = tap.a == centre.a ? exp(-0.5 * x * x * inverse_variance.r) : 0.0;
            sum += weight * tap.rgb;
            weight_sum += weight;
        }
        imageStore(target, texel, vec4(sum / weight_sum, centre.a));
        return;
    }
    for (int k = -taps; k <= taps; k++) {
        if (k == 0)
            continue;
        ivec3 offset = ivec3(round(float(k) * spacing));
        // Channels whose taps land on the same texel share one fetch (all
        // of them where the scatter radius is the same in R, G and B).
        vec4 tap;
        for (int c = 0; c < 3; c++) {
            ivec2 at = texel + offset[c] * step_direction;
            if (c == 0 || offset[c] != offset[c - 1])
                tap = all(greaterThanEqual(at, ivec2(0))) && all(lessThan(at, size))
                          ? imageLoad(source, at)
                          : vec4(0.0);
            float x = float(offset[c]);
            float weight = tap.a == centre.a ? exp(-0.5 * x * x * inverse_variance[c]) : 0.0;
            sum[c] += weight * tap[c];
            weight_sum[c] += weight;
        }
    }
    imageStore(target, texel, vec4(sum / weight_sum, centre.a));
}
