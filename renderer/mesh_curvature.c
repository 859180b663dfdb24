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

/* The curvature bake's budget is 10 ms, and both of its steps, the fits
 * and the welding of a position's copies, run a thread per core: at least
 * 16K items a thread, below which a thread costs more than it saves. */
enum { MOST_THREADS = 64, LEAST_SPAN = 16384 };

static uint32_t thread_count(uint32_t items)
{
    long cores = sysconf(_SC_NPROCESSORS_ONLN);
    uint32_t threads = cores > 1 ? (uint32_t)cores : 1;
    threads = threads > MOST_THREADS ? MOST_THREADS : threads;
    if (threads > items / LEAST_SPAN)
        threads = items / LEAST_SPAN > 1 ? items / LEAST_SPAN : 1;
    return threads;
}

/* One thread's share of the work: a run of triangles [first, end) whose
 * curvature and area it fits, then the positions whose key falls to
 * `share` of `shares`, which it welds. */
typedef struct curvature_job {
    const sf_mesh *mesh;
    uint32_t first, end, share, shares;
    float *curvature, *area; /* per triangle */
    uint64_t *keys;          /* per vertex */
    uint32_t *welded;        /* per vertex: the first vertex at its position */
    bool ok;
} curvature_job;

static void fit_span(void *item)
{
    curvature_job *job = item;
    const sf_mesh *mesh = job->mesh;
    for (uint32_t t = job->first; t < job->end; t++)
        job->curvature[t] = triangle_mean_curvature(mesh, &mesh->indices[3 * t], &job->area[t]);
    uint32_t v_first = (uint32_t)((uint64_t)mesh->vertex_count * job->share / job->shares),
             v_end = (uint32_t)((uint64_t)mesh->vertex_count * (job->share + 1) / job->shares);
    for (uint32_t i = v_first; i < v_end; i++)
        job->keys[i] = position_key(mesh->vertices[i].position);
}

static uint32_t key_share(uint64_t key, uint32_t shares)
{
    return (uint32_t)((key * 0x9e3779b97f4a7c15ull) >> 32) % shares;
}

/* Copies of one position (split at UV seams or hard edges) share one
 * accumulator, the first copy's, found through a hash map (linear in the
 * vertices, where a sort was n log n). Each thread keeps the map of its
 * share of the keys and goes through the vertices in order, so the first
 * copy is the same as one thread would find: the map's random reads were
 * two thirds of the serial curvature's time (21 of 31 ms for the head on
 * the development machine). */
static void weld_share(void *item)
{
    curvature_job *job = item;
    uint32_t n = job->mesh->vertex_count, count = 0;
    for (uint32_t i = 0; i < n; i++)
        count += key_share(job->keys[i], job->shares) == job->share;
    sf_key_map positions = {0};
    if (!(job->ok = sf_key_map_init(&positions, count)))
        return;
    for (uint32_t i = 0; i < n; i++) {
        if (key_share(job->keys[i], job->shares) != job->share)
            continue;
        size_t slot = sf_key_map_slot(&positions, job->keys[i]);
        if (!positions.keys[slot]) {
            positions.keys[slot] = job->keys[i];
            positions.values[slot] = i;
        }
        job->welded[i] = positions.values[slot];
    }
    sf_key_map_free(&positions);
}

bool sf_mesh_mean_curvature(const sf_mesh *mesh, float *per_vertex)
{
    uint32_t n = mesh->vertex_count;
    uint32_t *welded = malloc(sizeof *welded * n);
    uint64_t *keys = malloc(sizeof *keys * n);
    double *sum = calloc(n, sizeof *sum), *weight = calloc(n, sizeof *weight);
    float *curvature = malloc(sizeof *curvature * mesh->triangle_count),
          *area = malloc(sizeof *area * mesh->triangle_count);
    bool ok = welded && keys && sum && weight && ((curvature && area) || mesh->triangle_count == 0);
    if (ok) {
        uint32_t count = mesh->triangle_count > n ? mesh->triangle_count : n,
                 threads = thread_count(count);
        curvature_job jobs[MOST_THREADS];
        for (uint32_t i = 0; i < threads; i++)
            jobs[i] = (curvature_job){mesh, (uint32_t)((uint64_t)mesh->triangle_count * i / threads),
                                      (uint32_t)((uint64_t)mesh->triangle_count * (i + 1) / threads),
                                      i, threads, curvature, area, keys, welded, true};
        sf_parallel_each(jobs, sizeof *jobs, (int)threads, fit_span);
        sf_parallel_each(jobs, sizeof *jobs, (int)threads, weld_share);
        for (uint32_t i = 0; i < threads; i++)
            ok = ok && jobs[i].ok;
    }
    if (ok) {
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
    free(curvature);
    free(area);
    free(keys);
    free(welded);
    free(sum);
    free(weight);
    return ok;
}
