// The four texels around a point of a size-texel map (0..1 coordinates),
// clamped to the map, and their bilinear weights: for lookups that weigh
// the four by hand, by their coverage, where the texture unit's weights
// would average in texels that are not skin (compose_inputs.glsl,
// profile_gaussians.glsl).
struct bilinear_footprint {
    ivec2 at[4];
    float weight[4];
};

bilinear_footprint bilinear_footprint_at(vec2 point, ivec2 size)
{
    bilinear_footprint footprint;
    vec2 position = point * vec2(size) - 0.5;
    ivec2 base = ivec2(floor(position));
    vec2 f = position - vec2(base);
    for (int i = 0; i < 4; i++) {
        ivec2 corner = ivec2(i & 1, i >> 1);
        footprint.at[i] = clamp(base + corner, ivec2(0), size - 1);
        footprint.weight[i] = (corner.x == 1 ? f.x : 1.0 - f.x) * (corner.y == 1 ? f.y : 1.0 - f.y);
    }
    return footprint;
}
