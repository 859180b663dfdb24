// Ground-truth ambient occlusion, GTAO (Jimenez, Wu, Pesce and Jarabo 2016,
// "Practical Real-Time Strategies for Accurate Indirect Occlusion",
// section 4 and its Algorithm 1): the cosine-weighted visibility of the
// hemisphere about the normal n, out to radius_mm,
//   A = 1/pi  integral over the hemisphere of V(w) (n . w)+ dw,
// 1 for an open surface. The hemisphere is cut into slices, the planes
// through the view vector v at screen angles phi in [0, pi); in a slice a
// direction is its angle theta from v, and V = 1 between the two horizons
// h0 <= 0 <= h1, the highest occluders found by stepping through the depth
// buffer on either side of the pixel. With gamma the angle from v of the
// normal projected into the slice, n_p, the inner integral has a closed
// form (Eq. 10, the cosine weighting):
//   a(h) = (cos gamma + 2 h sin gamma - cos(2 h - gamma)) / 4,
//   A = 1/pi  integral over phi of |n_p| (a(h0) + a(h1)) dphi,
// |n_p| being the projected-normal correction (the slice's share of n . w).
// The outer integral takes SLICES slices a pixel, turned by a per-pixel
// offset that gtao_denoise.glsl averages over neighbours. Nothing is
// clamped to 1 here: a plane seen off axis gives slices on both sides of 1
// that average to 1; the denoise's last pass clamps.
layout(local_size_x = 8, local_size_y = 8) in;

#include "gbuffer_surface.glsl"

layout(r16f, binding = 0) writeonly uniform image2D visibility;
uniform float radius_mm;

const int SLICES = 2;  // a pixel; 16 offsets of them over the 4x4 noise tile
// Depth samples on each side of a slice. Against Cycles' AO pass (make
// fidelity, docs/renderer.md) 16 read correlation 0.903 where 8 (with
// the fifth-of-R falloff) read 0.898, and 3 slices of 12 0.902, of 10
// 0.898 (more samples, no better): at a radius
// of tens of pixels, 8 steps skip thin occluders (ears, the neck seen
// from the floor) one pixel and find them the next, a noise the denoise
// cannot average away.
const int STEPS = 16;
// Within the radius every occluder counts in full (the distance of a
// ray-traced AO, as the bakes and the path tracer have it); past it an
// occluder fades out over this fraction of the radius, so that the cut
// does not show as a contour. A fifth of R (as before) darkened the floor
// around Cycles' cut: MAE 0.039 against 0.037 at 0.05.
const float FALLOFF = 0.05;
const float GOLDEN = 0.61803399; // the golden ratio's fraction: low-discrepancy steps

// The 4x4 Bayer matrix: the 16 pixels of a tile take 16 different slice
// offsets, and the denoise, which weighs a tile's 16 pixels equally, sees
// 16 x SLICES directions.
const int BAYER[16] = int[16](0, 8, 2, 10, 12, 4, 14, 6, 3, 11, 1, 9, 15, 7, 13, 5);

// One half of Eq. 10's inner integral: from v to the horizon at angle h.
float arc_integral(float h, float gamma, float cos_gamma, float sin_gamma)
{
    return 0.25 * (cos_gamma + 2.0 * h * sin_gamma - cos(2.0 * h - gamma));
}

void main()
{
    ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
    if (!in_frame(vec2(pixel)))
        return;
    vec3 p, n;
    bool surface = gbuffer_surface(pixel, p, n);
    float radius = radius_mm / skin_specular.w; // scene units
    float radius_pixels = radius / view_pixel_size(-p.z);
    // The background, and a surface so far away that the radius covers
    // under two pixels (no depth sample could find an occluder), are open.
    if (!surface || radius_pixels < 2.0) {
        imageStore(visibility, pixel, vec4(1.0));
        return;
    }
    vec3 v = normalize(-p);
    int tile = BAYER[(pixel.y & 3) * 4 + (pixel.x & 3)];
    float slice_offset = (float(tile) + 0.5) / 16.0;
    float step_offset = fract(0.5 + float(tile) * GOLDEN);

    float sum = 0.0;
    for (int slice = 0; slice < SLICES; slice++) {
        // The slice's screen direction and its plane in view space, which
        // holds v and (omega, 0) exactly: a line on the screen is a plane
        // through the eye.
        float phi = (float(slice) + slice_offset) * PI / float(SLICES);
        vec2 omega = vec2(cos(phi), sin(phi));
        vec3 direction = vec3(omega, 0.0);
        vec3 along = normalize(direction - dot(direction, v) * v); // in the slice, square to v
        vec3 axis = cross(along, v);                                // the slice plane's normal
        vec3 projected = n - axis * dot(n, axis);
        float projected_length = length(projected);
        float cos_gamma = clamp(dot(projected, v) / max(projected_length, 1e-6), 0.0, 1.0);
        float gamma = sign(dot(projected, along)) * acos(cos_gamma);
        float sin_gamma = sin(gamma);
        // The horizons start at the tangent plane, theta = gamma + pi/2 on
        // the +omega side and gamma - pi/2 on the other: the paper's clamp
        // of each horizon to the hemisphere.
        float low[2] = float[2](cos(gamma + 0.5 * PI), cos(gamma - 0.5 * PI));
        float horizon[2] = low;
        for (int side = 0; side < 2; side++) {
            vec2 side_direction = side == 0 ? omega : -omega;
            for (int k = 0; k < STEPS; k++) {
                float jitter = fract(step_offset + float(slice * STEPS + k) * GOLDEN);
                float s = (float(k) + jitter) / float(STEPS);
                // s^1.5: denser near the pixel, where the small creases
                // are, yet the far reach not sampled too thinly: on
                // tests/test_gtao.c's corner, A(c = 0.5) reads 0.039 too
                // open with s^2, 0.029 with s^1.5, 0.019 with s. A pixel
                // away at least.
                float offset = 1.0 + s * sqrt(s) * (radius_pixels - 1.0);
                vec2 at = vec2(pixel) + 0.5 + side_direction * offset;
                if (!in_frame(at))
                    continue; // off screen: nothing known, nothing occludes
                // On the slice's line, not snapped to a pixel centre: a
                // sample off the slice on an open plane would read as a
                // horizon above it. The depth buffer's value is affine in
                // screen position over a plane, so its bilinear filter
                // puts the sample on the surface.
                float sample_depth = textureLod(depth_buffer, at / depth_range.zw, 0.0).r;
                if (sample_depth >= 1.0)
                    continue;
                vec3 delta = view_position(at, sample_depth) - p;
                float distance = length(delta);
                float weight = clamp((radius * (1.0 + FALLOFF) - distance) /
                                     (FALLOFF * radius), 0.0, 1.0);
                float cosine = mix(low[side], dot(delta, v) / distance, weight);
                horizon[side] = max(horizon[side], cosine);
            }
        }
        // Angles from v, positive toward +omega (rounding may leave a
        // cosine a hair past 1).
        float h0 = -acos(clamp(horizon[1], -1.0, 1.0));
        float h1 = acos(clamp(horizon[0], -1.0, 1.0));
        sum += projected_length * (arc_integral(h0, gamma, cos_gamma, sin_gamma) +
                                   arc_integral(h1, gamma, cos_gamma, sin_gamma));
    }
    imageStore(visibility, pixel, vec4(sum / float(SLICES)));
}
