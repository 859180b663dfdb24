/* Per-vertex tangents from UV gradients, after Lengyel ("Computing Tangent
 * Space Basis Vectors for an Arbitrary Mesh", 2001): every triangle adds its
 * dP/du to its corners, the sum is made orthogonal to the vertex normal
 * (Gram-Schmidt), and the handedness says on which side of the normal-tangent
 * plane the summed dP/dv lies.
 *
 * The tangents themselves serve as the accumulators, so the function needs
 * no memory of its own and cannot fail. */
#include "sf_mesh.h"

#include <math.h>

/* Below this |du1 dv2 - du2 dv1| (twice the UV area, about a thousandth of a
 * texel of a 16K map) a triangle's UVs give no usable direction. */
static const float min_uv_determinant = 1e-12f;

static float dot(const float a[3], const float b[3])
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

static void cross(const float a[3], const float b[3], float out[3])
{
    out[0] = a[1] * b[2] - a[2] * b[1];
    out[1] = a[2] * b[0] - a[0] * b[2];
    out[2] = a[0] * b[1] - a[1] * b[0];
}

/* dP/du and dP/dv across one triangle; false when its UVs are degenerate
 * (a sphere's pole, a UV chart squashed to a line). */
static bool triangle_gradients(const sf_mesh *mesh, uint32_t triangle,
                               float along_u[3], float along_v[3])
{
    const uint32_t *corner = mesh->indices + 3 * triangle;
    const sf_vertex *a = &mesh->vertices[corner[0]];
    const sf_vertex *b = &mesh->vertices[corner[1]];
    const sf_vertex *c = &mesh->vertices[corner[2]];
    float du1 = b->uv[0] - a->uv[0], dv1 = b->uv[1] - a->uv[1];
    float du2 = c->uv[0] - a->uv[0], dv2 = c->uv[1] - a->uv[1];
    float determinant = du1 * dv2 - du2 * dv1;
    if (!(fabsf(determinant) > min_uv_determinant))
        return false;
    for (int i = 0; i < 3; i++) {
        float edge1 = b->position[i] - a->position[i];
        float edge2 = c->position[i] - a->position[i];
        along_u[i] = (dv2 * edge1 - dv1 * edge2) / determinant;
        along_v[i] = (du1 * edge2 - du2 * edge1) / determinant;
    }
    return true;
}

/* Makes tangent orthogonal to the unit normal and unit length; where the UVs
 * gave no direction (or only one along the normal) any unit vector
 * orthogonal to the normal serves. */
static void orthonormalise(const float normal[3], float tangent[3])
{
    float along = dot(tangent, normal);
    for (int i = 0; i < 3; i++)
        tangent[i] -= along * normal[i];
    float length = sqrtf(dot(tangent, tangent));
    if (!(length > 1e-12f)) {
        /* The coordinate axis least aligned with the normal, crossed with it. */
        float axis[3] = {0, 0, 0};
        float x = fabsf(normal[0]), y = fabsf(normal[1]), z = fabsf(normal[2]);
        axis[x <= y && x <= z ? 0 : y <= z ? 1 : 2] = 1;
        cross(normal, axis, tangent);
        length = sqrtf(dot(tangent, tangent));
    }
    for (int i = 0; i < 3; i++)
        tangent[i] /= length;
}

void sf_mesh_compute_tangents(sf_mesh *mesh)
{
    for (uint32_t i = 0; i < mesh->vertex_count; i++)
        for (int k = 0; k < 4; k++)
            mesh->vertices[i].tangent[k] = 0;
    float along_u[3], along_v[3];
    for (uint32_t t = 0; t < mesh->triangle_count; t++) {
        if (!triangle_gradients(mesh, t, along_u, along_v))
            continue;
        for (int k = 0; k < 3; k++) {
            float *tangent = mesh->vertices[mesh->indices[3 * t + k]].tangent;
            for (int i = 0; i < 3; i++)
                tangent[i] += along_u[i];
        }
    }
    for (uint32_t i = 0; i < mesh->vertex_count; i++)
        orthonormalise(mesh->vertices[i].normal, mesh->vertices[i].tangent);

    /* Handedness: sign(dot(cross(n, t), sum of dP/dv)). With t fixed now the
     * dot product is linear in dP/dv, so tangent[3] can sum it triangle by
     * triangle in a second pass instead of storing the dP/dv sums. */
    for (uint32_t t = 0; t < mesh->triangle_count; t++) {
        if (!triangle_gradients(mesh, t, along_u, along_v))
            continue;
        for (int k = 0; k < 3; k++) {
            sf_vertex *vertex = &mesh->vertices[mesh->indices[3 * t + k]];
            float bitangent[3];
            cross(vertex->normal, vertex->tangent, bitangent);
            vertex->tangent[3] += dot(bitangent, along_v);
        }
    }
    for (uint32_t i = 0; i < mesh->vertex_count; i++)
        mesh->vertices[i].tangent[3] = mesh->vertices[i].tangent[3] < 0 ? -1.0f : 1.0f;
}
