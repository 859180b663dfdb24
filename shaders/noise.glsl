// Deterministic, tileable noise shared by the generator's nodes.
//
// Every function works in lattice units: p = uv * period, and a lattice cell
// is hashed only after wrapping it into [0, period), so a pattern repeats
// exactly across u = 0/1 and v = 0/1 whenever period is a whole number of
// cells per UV side. Nodes pass node_seed (or node_seed + k for a second,
// independent field); tests reproduce the hash on the CPU, so keep it plain
// 32-bit integer arithmetic.

// PCG3D (Jarzynski & Olano 2020, "Hash Functions for GPU Rendering", JCGT
// 9(3)): an LCG step then two rounds of cross-multiplication, a good 3D hash
// for small, correlated inputs such as neighbouring cells.
uvec3 noise_pcg3d(uvec3 v)
{
    v = v * 1664525u + 1013904223u;
    v.x += v.y * v.z; v.y += v.z * v.x; v.z += v.x * v.y;
    v ^= v >> 16u;
    v.x += v.y * v.z; v.y += v.z * v.x; v.z += v.x * v.y;
    return v;
}

// One lattice cell's hash; the seed is the third coordinate.
uvec3 noise_hash(ivec2 cell, uint seed)
{
    return noise_pcg3d(uvec3(uvec2(cell), seed));
}

// Three uniform floats in [0, 1): the top 24 bits, exact in a float.
vec3 noise_random3(ivec2 cell, uint seed)
{
    return vec3(noise_hash(cell, seed) >> 8u) * (1.0 / 16777216.0);
}

float noise_random(ivec2 cell, uint seed)
{
    return noise_random3(cell, seed).x;
}

// Euclidean modulo: GLSL leaves % undefined for negative operands, so
// divide in float and correct the quotient by one either way.
int noise_wrap(int c, int period)
{
    int r = c - period * int(floor(float(c) / float(period)));
    return r < 0 ? r + period : (r >= period ? r - period : r);
}

ivec2 noise_wrap(ivec2 cell, int period)
{
    return ivec2(noise_wrap(cell.x, period), noise_wrap(cell.y, period));
}

// Perlin's improved-noise fade 6t^5 - 15t^4 + 10t^3 (Perlin 2002, "Improving
// Noise"): C2 across cell borders, so no visible creases in derivatives.
vec2 noise_fade(vec2 t)
{
    return t * t * t * (t * (t * 6.0 - 15.0) + 10.0);
}

// Value noise: a random value in [-1, 1] per lattice point, blended with
// the fade. p in lattice units, period in cells; result in [-1, 1].
float noise_value(vec2 p, int period, uint seed)
{
    ivec2 c = ivec2(floor(p));
    vec2 w = noise_fade(p - vec2(c));
    float v00 = noise_random(noise_wrap(c, period), seed);
    float v10 = noise_random(noise_wrap(c + ivec2(1, 0), period), seed);
    float v01 = noise_random(noise_wrap(c + ivec2(0, 1), period), seed);
    float v11 = noise_random(noise_wrap(c + ivec2(1, 1), period), seed);
    return mix(mix(v00, v10, w.x), mix(v01, v11, w.x), w.y) * 2.0 - 1.0;
}

// Gradient noise (Perlin 1985; fade and construction of Perlin 2002): a
// random unit gradient per lattice point, dot with the offset, faded. The
// 2D extreme with unit gradients is sqrt(1/2), so scale by sqrt(2) to
// [-1, 1].
float noise_gradient_corner(ivec2 c, vec2 offset, int period, uint seed)
{
    float angle = 6.28318530718 * noise_random(noise_wrap(c, period), seed);
    return dot(vec2(cos(angle), sin(angle)), offset);
}

float noise_perlin(vec2 p, int period, uint seed)
{
    ivec2 c = ivec2(floor(p));
    vec2 f = p - vec2(c);
    vec2 w = noise_fade(f);
    float g00 = noise_gradient_corner(c, f, period, seed);
    float g10 = noise_gradient_corner(c + ivec2(1, 0), f - vec2(1, 0), period, seed);
    float g01 = noise_gradient_corner(c + ivec2(0, 1), f - vec2(0, 1), period, seed);
    float g11 = noise_gradient_corner(c + ivec2(1, 1), f - vec2(1, 1), period, seed);
    float n = mix(mix(g00, g10, w.x), mix(g01, g11, w.x), w.y) * 1.41421356;
    return clamp(n, -1.0, 1.0);
}

// Fractional Brownian motion (Musgrave, in Ebert et al. 2003, "Texturing
// and Modeling"): octaves of the basis (0 = value, 1 = perlin) at
// lacunarity 2, each octave amplitude * gain. Doubling the period per octave
// keeps every octave tileable; each octave gets its own seed so the octaves
// are uncorrelated, and its own shift (golden-ratio steps, any shift keeps
// the period) so their lattice points, where value noise is flat, do not
// line up into a grid. Divided by the sum of amplitudes: in [-1, 1].
float noise_fbm(vec2 p, int period, int octaves, float gain, int basis, uint seed)
{
    float sum = 0.0, amplitude = 1.0, total = 0.0;
    for (int i = 0; i < octaves; i++) {
        uint s = seed + uint(i) * 0x9E3779B9u;
        vec2 q = p + fract(float(i) * vec2(0.6180340, 0.3819660));
        sum += amplitude * (basis == 0 ? noise_value(q, period, s)
                                       : noise_perlin(q, period, s));
        total += amplitude;
        amplitude *= gain;
        p *= 2.0;
        period *= 2;
    }
    return total > 0.0 ? sum / total : 0.0;
}

// Cellular noise (Worley 1996, "A Cellular Texture Basis Function"), one
// jittered feature point per cell of a cells x cells grid (period = cells):
// cell c's point is c + 0.5 + jitter * (noise_random3(c, seed).xy - 0.5).
// With jitter up to 1 a point can sit anywhere in its cell, so F1 and F2
// need the 5x5 neighbourhood, not 3x3, to be exact.
struct noise_cell_result {
    float f1;       // distance to the nearest feature point, in cells
    float f2;       // distance to the second nearest, in cells
    ivec2 cell;     // the nearest point's cell, wrapped into [0, cells)
    vec3 random;    // three uniform [0, 1) values of that cell (its "id")
    vec2 point;     // the nearest point, lattice units, unwrapped (near p)
};

noise_cell_result noise_worley(vec2 p, int cells, float jitter, uint seed)
{
    noise_cell_result r;
    r.f1 = 1e9; r.f2 = 1e9; r.cell = ivec2(0); r.point = p;
    ivec2 base = ivec2(floor(p));
    for (int y = -2; y <= 2; y++)
        for (int x = -2; x <= 2; x++) {
            ivec2 c = base + ivec2(x, y);
            ivec2 wrapped = noise_wrap(c, cells);
            vec2 point = vec2(c) + 0.5 + jitter * (noise_random3(wrapped, seed).xy - 0.5);
            float d = distance(p, point);
            if (d < r.f1) {
                r.f2 = r.f1; r.f1 = d; r.cell = wrapped; r.point = point;
            } else if (d < r.f2) {
                r.f2 = d;
            }
        }
    // A second hash for the cell's id, so it does not follow its position.
    r.random = noise_random3(r.cell, seed ^ 0x68E31DA4u);
    return r;
}

// Sparse-convolution Gabor noise (Lagae et al. 2009, "Procedural Noise using
// Sparse Gabor Convolution"): `impulses` random impulses per cell of a
// period x period grid, each a Gaussian envelope times a cosine of
// `frequency` cycles per cell along `direction` (unit vector), with a random
// phase (which also makes the sign random). Anisotropic at any angle yet
// still tileable, because the impulses repeat with the grid and each kernel
// is local. The envelope is windowed by (1 - r^2)^2 to end smoothly at one
// cell, so the 3x3 neighbourhood is exact. Roughly unit variance, unbounded.
float noise_gabor(vec2 p, int period, vec2 direction, float frequency,
                  int impulses, uint seed)
{
    float sum = 0.0;
    ivec2 base = ivec2(floor(p));
    for (int y = -1; y <= 1; y++)
        for (int x = -1; x <= 1; x++) {
            ivec2 c = base + ivec2(x, y);
            ivec2 wrapped = noise_wrap(c, period);
            for (int i = 0; i < impulses; i++) {
                vec3 r = noise_random3(wrapped, seed + uint(i) * 0x9E3779B9u);
                vec2 d = p - (vec2(c) + r.xy);
                float r2 = dot(d, d);
                float window = max(1.0 - r2, 0.0);
                float envelope = exp(-2.0 * r2) * window * window;
                sum += envelope * cos(6.28318530718 * (frequency * dot(direction, d) + r.z));
            }
        }
    // Variance = impulses * integral(envelope^2 / 2) = impulses * 0.1834.
    return sum / sqrt(float(impulses) * 0.1834);
}
