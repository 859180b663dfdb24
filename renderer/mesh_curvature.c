/* Mean curvature per vertex (mesh_internal.h), for the curvature bake. */
#include "mesh_internal.h"
#include "sf_parallel.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static void sub(const float *a, const float *b, float *out)
{
    for (int k = 0; k < 3; k++)
        out[k] = a[k] - b[k];
}
static float dot(const float *a, const float *b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
static void cross(const float *a, const float *b, float *out)
{
    out[0] = a[1] * b[2] - a[2] * b[1];
    out[1] = a[2] * b[0] - a[0] * b[2];
    out[2] = a[0] * b[1] - a[1] * b[0];
}

/* One triangle's mean curvature, (e + g) / 2 of its second fundamental
 * form [e f; f g] in the frame (u, v) of its plane, by least squares over
 * the three edges: II (edge.u, edge.v) = (dn.u, dn.v), six equations in e,
 * f, g (Rusinkiewicz 2004, eq. 4). Sets *area (0 for a degenerate one). */
static float triangle_mean_curvature(const sf_mesh *mesh, const uint32_t *corner, float *area)
{
    const sf_vertex *v[3] = {&mesh->vertices[corner[0]], &mesh->vertices[corner[1]],
                             &mesh->vertices[corner[2]]};
    float e0[3], e1[3], n[3];
    sub(v[1]->position, v[0]->position, e0);
    sub(v[2]->position, v[0]->position, e1);
    cross(e0, e1, n);
    float twice_area = sqrtf(dot(n, n)), length0 = sqrtf(dot(e0, e0));
    *area = 0.5f * twice_area;
    if (twice_area <= 0 || length0 <= 0)
        return 0;
    float u[3], w[3];
    for (int k = 0; k < 3; k++) {
        u[k] = e0[k] / length0;
        n[k] /= twice_area;
    }
    cross(n, u, w);
    /* Normal equations A^T A x = A^T b of the 6 x 3 system, x = (e, f, g):
     * each edge gives the rows (a, b, 0) -> dn.u and (0, a, b) -> dn.v,
     * with (a, b) the edge in (u, w). */
    double m[3][3] = {{0}}, r[3] = {0};
    for (int i = 0; i < 3; i++) {
        const sf_vertex *from = v[(i + 1) % 3], *to = v[(i + 2) % 3];
        float edge[3], dn[3];
        sub(to->position, from->position, edge);
        sub(to->normal, from->normal, dn);
        double a = dot(edge, u), b = dot(edge, w), du = dot(dn, u), dw = dot(dn, w);
        m[0][0] += a * a, m[0][1] += a * b;
        m[1][1] += a * a + b * b, m[1][2] += a * b;
        m[2][2] += b * b;
        r[0] += a * du, r[1] += b * du + a * dw, r[2] += b * dw;
    }
    m[1][0] = m[0][1], m[2][1] = m[1][2];
    /* Cramer's rule on the symmetric 3 x 3. */
    double det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
                 m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
                 m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
    if (fabs(det) < 1e-30)
        return 0;
    double e = (r[0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
                m[0][1] * (r[1] * m[2][2] - m[1][2] * r[2]) +
                m[0][2] * (r[1] * m[2][1] - m[1][1] * r[2])) / det;
    double g = (m[0][0] * (m[1][1] * r[2] - r[1] * m[2][1]) -
                m[0][1] * (m[1][0] * r[2] - r[1] * m[2][0]) +
                r[0] * (m[1][0] * m[2][1] - m[1][1] * m[2][0])) / det;
    return (float)(0.5 * (e + g));
}

/* A position's three floats folded into a key for sf_key_map (never 0);
 * -0 reads as +0, as the two compare equal. Two different positions share
 * a key with a chance of about n^2 / 2^65 (6e-10 for the head's 141K
 * vertices); their curvatures would then be averaged together. */
static uint64_t position_key(const float position[3])
{
    uint32_t bits[3];
    for (int k = 0; k < 3; k++) {
        float coordinate = position[k] + 0.0f;
        memcpy(&bits[k], &coordinate, sizeof bits[k]);
    }
    uint64_t key = ((uint64_t)bits[0] << 32 | bits[1]) ^ (uint64_t)bits[2] * 0x9e3779b97f4a7c15ull;
    return key ? key : 1;
}

/* A run of triangles whose curvature and area one thread computes. */
typedef struct triangle_span {
    const sf_mesh *mesh;
    uint32_t first, end;
    float *curvature, *area; /* per triangle */
} triangle_span;

static void curve_span(void *item)
{
    triangle_span *span = item;
    for (uint32_t t = span->first; t < span->end; t++)
        span->curvature[t] =
            triangle_mean_curvature(span->mesh, &span->mesh->indices[3 * t], &span->area[t]);
}

/* The triangles' curvatures, a thread per core (at least 16K triangles a
 * thread, below which a thread costs more than it saves): the fits are
 * most of the work, and the curvature bake's budget is 10 ms. */
static void curve_triangles(const sf_mesh *mesh, float *curvature, float *area)
{
    enum { MOST_THREADS = 64, LEAST_SPAN = 16384 };
    long cores = sysconf(_SC_NPROCESSORS_ONLN);
    uint32_t count = mesh->triangle_count, threads = cores > 1 ? (uint32_t)cores : 1;
    threads = threads > MOST_THREADS ? MOST_THREADS : threads;
    if (threads > count / LEAST_SPAN)
        threads = count / LEAST_SPAN > 1 ? count / LEAST_SPAN : 1;
    triangle_span spans[MOST_THREADS];
    for (uint32_t i = 0; i < threads; i++)
        spans[i] = (triangle_span){mesh, (uint32_t)((uint64_t)count * i / threads),
                                   (uint32_t)((uint64_t)count * (i + 1) / threads), curvature,
                                   area};
    sf_parallel_each(spans, sizeof *spans, (int)threads, curve_span);
}

bool sf_mesh_mean_curvature(const sf_mesh *mesh, float *per_vertex)
{
    uint32_t n = mesh->vertex_count;
    sf_key_map positions = {0};
    uint32_t *welded = malloc(sizeof *welded * n);
    double *sum = calloc(n, sizeof *sum), *weight = calloc(n, sizeof *weight);
    float *curvature = malloc(sizeof *curvature * mesh->triangle_count),
          *area = malloc(sizeof *area * mesh->triangle_count);
    bool ok = sf_key_map_init(&positions, n) && welded && sum && weight &&
              ((curvature && area) || mesh->triangle_count == 0);
    if (ok) {
        curve_triangles(mesh, curvature, area);
        /* Copies of one position (split at UV seams or hard edges) share
         * one accumulator, the first copy's, found through a hash map
         * (linear in the vertices, where a sort was n log n). */
        for (uint32_t i = 0; i < n; i++) {
            uint64_t key = position_key(mesh->vertices[i].position);
            size_t slot = sf_key_map_slot(&positions, key);
            if (!positions.keys[slot]) {
                positions.keys[slot] = key;
                positions.values[slot] = i;
            }
            welded[i] = positions.values[slot];
        }
        /* In triangle order, as one thread would: the sums do not depend
         * on the thread count. */
        for (uint32_t t = 0; t < mesh->triangle_count; t++)
            for (int c = 0; c < 3; c++) {
                uint32_t to = welded[mesh->indices[3 * t + c]];
                sum[to] += (double)curvature[t] * area[t];
                weight[to] += area[t];
            }
        for (uint32_t i = 0; i < n; i++) {
            uint32_t from = welded[i];
            per_vertex[i] = weight[from] > 0 ? (float)(sum[from] / weight[from]) : 0.0f;
        }
    }
    sf_key_map_free(&positions);
    free(curvature);
    free(area);
    free(welded);
    free(sum);
    free(weight);
    return ok;
}
