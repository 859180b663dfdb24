/* The little vector and matrix arithmetic the renderer needs. Matrices are
 * column-major, as GLSL reads them. */
#ifndef SF_MATH_H
#define SF_MATH_H

#include <math.h>

typedef struct sf_vec3 { float x, y, z; } sf_vec3;
typedef struct sf_mat4 { float m[16]; } sf_mat4; /* m[column * 4 + row] */

static inline sf_vec3 sf_vec3_from(const float v[3]) { return (sf_vec3){v[0], v[1], v[2]}; }
static inline sf_vec3 sf_vec3_add(sf_vec3 a, sf_vec3 b) { return (sf_vec3){a.x + b.x, a.y + b.y, a.z + b.z}; }
static inline sf_vec3 sf_vec3_sub(sf_vec3 a, sf_vec3 b) { return (sf_vec3){a.x - b.x, a.y - b.y, a.z - b.z}; }
static inline sf_vec3 sf_vec3_scale(sf_vec3 a, float s) { return (sf_vec3){a.x * s, a.y * s, a.z * s}; }
static inline float sf_vec3_dot(sf_vec3 a, sf_vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
static inline float sf_vec3_length(sf_vec3 a) { return sqrtf(sf_vec3_dot(a, a)); }
static inline sf_vec3 sf_vec3_cross(sf_vec3 a, sf_vec3 b)
{
    return (sf_vec3){a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
static inline sf_vec3 sf_vec3_normalise(sf_vec3 a)
{
    float length = sf_vec3_length(a);
    return length > 0 ? sf_vec3_scale(a, 1.0f / length) : a;
}

static inline sf_mat4 sf_mat4_multiply(sf_mat4 a, sf_mat4 b)
{
    sf_mat4 r;
    for (int column = 0; column < 4; column++)
        for (int row = 0; row < 4; row++) {
            float sum = 0;
            for (int k = 0; k < 4; k++)
                sum += a.m[k * 4 + row] * b.m[column * 4 + k];
            r.m[column * 4 + row] = sum;
        }
    return r;
}

/* Right-handed view matrix looking from eye toward target. */
static inline sf_mat4 sf_mat4_look_at(sf_vec3 eye, sf_vec3 target, sf_vec3 up)
{
    sf_vec3 f = sf_vec3_normalise(sf_vec3_sub(target, eye));
    sf_vec3 s = sf_vec3_normalise(sf_vec3_cross(f, up));
    sf_vec3 u = sf_vec3_cross(s, f);
    return (sf_mat4){{s.x, u.x, -f.x, 0, s.y, u.y, -f.y, 0, s.z, u.z, -f.z, 0,
                      -sf_vec3_dot(s, eye), -sf_vec3_dot(u, eye), sf_vec3_dot(f, eye), 1}};
}

/* OpenGL perspective projection (depth -1..1). */
static inline sf_mat4 sf_mat4_perspective(float fov_y_radians, float aspect,
                                          float near_plane, float far_plane)
{
    float f = 1.0f / tanf(0.5f * fov_y_radians);
    float depth = near_plane - far_plane;
    return (sf_mat4){{f / aspect, 0, 0, 0, 0, f, 0, 0, 0, 0,
                      (far_plane + near_plane) / depth, -1, 0, 0,
                      2 * far_plane * near_plane / depth, 0}};
}

/* OpenGL orthographic projection of the box [-half, half]^2 x [near, far]
 * in front of the eye (depth -1..1). */
static inline sf_mat4 sf_mat4_orthographic(float half_size, float near_plane, float far_plane)
{
    float depth = far_plane - near_plane;
    return (sf_mat4){{1 / half_size, 0, 0, 0, 0, 1 / half_size, 0, 0, 0, 0, -2 / depth, 0, 0,
                      0, -(far_plane + near_plane) / depth, 1}};
}

#endif
