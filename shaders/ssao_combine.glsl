// Each SSAO map blurred by a 3x3 Gaussian (thesis 3.2.3), then the three
// combined by Equation 2, a weighted geometric mean:
//   SSAO = (High^a * Medium^b * Low^c)^(1 / (a + b + c))
layout(local_size_x = 8, local_size_y = 8) in;

layout(binding = 8) uniform sampler2D occlusion_raw;
layout(rgba16f, binding = 0) writeonly uniform image2D occlusion;
uniform vec3 weights; // a, b, c

void main()
{
    ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
    ivec2 size = imageSize(occlusion);
    if (any(greaterThanEqual(pixel, size)))
        return;
    vec3 sum = vec3(0.0);
    for (int y = -1; y <= 1; y++)
        for (int x = -1; x <= 1; x++) {
            float weight = float((2 - abs(x)) * (2 - abs(y))); // 1 2 1 / 2 4 2 / 1 2 1
            sum += weight * texelFetch(occlusion_raw, clamp(pixel + ivec2(x, y), ivec2(0), size - 1), 0).rgb;
        }
    vec3 blurred = sum / 16.0;
    float total = max(weights.x + weights.y + weights.z, 1e-6);
    vec3 safe = max(blurred, vec3(1e-4)); // a fully occluded map would give log(0)
    float combined = exp(dot(weights, log(safe)) / total);
    imageStore(occlusion, pixel, vec4(blurred, combined));
}
