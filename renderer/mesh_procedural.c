/* The simple built-in models, a UV sphere and a plane, and the names of all
 * built-ins. The creature has its own file (creature_bust.c). */
#include "sf_mesh.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* The sphere and the plane are about the size of the creature's head (a
 * unit-radius sphere is a 20 cm ball), so a material in millimetres looks
 * alike on every built-in. */
static const float builtin_metres_per_unit = 0.1f;

/* Beyond this many quads per side the index count nears 2^32. */
static const int max_grid_side = 16384;

static const double pi = 3.14159265358979323846;

/* A zeroed mesh with room for the counts, or false with out left empty. */
static bool allocate_mesh(const char *what, uint32_t vertex_count,
                          uint32_t triangle_count, sf_mesh *out, sf_error *err)
{
    memset(out, 0, sizeof *out);
    out->vertices = calloc(vertex_count, sizeof *out->vertices);
    out->indices = calloc((size_t)triangle_count * 3, sizeof *out->indices);
    if (!out->vertices || !out->indices) {
        sf_mesh_free(out);
        return sf_error_set(err, "%s: out of memory for %u vertices", what, vertex_count);
    }
    out->vertex_count = vertex_count;
    out->triangle_count = triangle_count;
    out->fit_scale = 1.0f;
    out->metres_per_unit = builtin_metres_per_unit;
    return true;
}

static void set_triangle(sf_mesh *mesh, uint32_t *written, uint32_t a, uint32_t b,
                         uint32_t c)
{
    uint32_t *corner = mesh->indices + 3 * (*written)++;
    corner[0] = a, corner[1] = b, corner[2] = c;
}

/* Vertex rows run from the north pole (row 0, v = 1) to the south pole (row
 * `rings`, v = 0). A pole row has one vertex per segment, at the middle of
 * the segment's u range, so every pole triangle has its own UVs and the chart
 * is a full rectangle; the other rows have segments + 1 vertices, the last a
 * copy of the first at u = 1 (the seam, at -Z, so u = 0.5 faces +Z). */
static uint32_t sphere_vertex(int segments, int row, int column)
{
    if (row == 0)
        return (uint32_t)column;
    return (uint32_t)segments + (uint32_t)(row - 1) * (uint32_t)(segments + 1) +
           (uint32_t)column;
}

bool sf_mesh_make_sphere(const sf_sphere_desc *desc, sf_mesh *out, sf_error *err)
{
    float radius = desc->radius != 0 ? desc->radius : 1.0f;
    int segments = desc->segments ? desc->segments : 64;
    int rings = desc->rings ? desc->rings : 32;
    memset(out, 0, sizeof *out);
    if (!(radius > 0) || !isfinite(radius))
        return sf_error_set(err, "sphere: radius %g must be positive", radius);
    if (segments < 3 || segments > max_grid_side || rings < 2 || rings > max_grid_side)
        return sf_error_set(err, "sphere: %d segments and %d rings: expected 3 to %d "
                            "segments and 2 to %d rings",
                            segments, rings, max_grid_side, max_grid_side);
    uint32_t vertex_count = 2 * (uint32_t)segments + (uint32_t)(rings - 1) * (uint32_t)(segments + 1);
    uint32_t triangle_count = 2 * (uint32_t)segments * (uint32_t)(rings - 1);
    if (!allocate_mesh("sphere", vertex_count, triangle_count, out, err))
        return false;

    for (int row = 0; row <= rings; row++) {
        double latitude = pi * row / rings; /* from the north pole */
        bool pole = row == 0 || row == rings;
        double ring_radius = pole ? 0 : sin(latitude);
        double height = row == 0 ? 1 : row == rings ? -1 : cos(latitude);
        int columns = pole ? segments : segments + 1;
        for (int column = 0; column < columns; column++) {
            /* The seam vertex repeats column 0 bit for bit. */
            int around = column == segments ? 0 : column;
            double longitude = 2 * pi * around / segments - pi;
            double direction[3] = {ring_radius * sin(longitude), height,
                                   ring_radius * cos(longitude)};
            sf_vertex *vertex = &out->vertices[sphere_vertex(segments, row, column)];
            for (int i = 0; i < 3; i++) {
                vertex->normal[i] = (float)direction[i];
                vertex->position[i] = (float)(radius * direction[i]);
            }
            vertex->uv[0] = (float)((column + (pole ? 0.5 : 0.0)) / segments);
            vertex->uv[1] = (float)(1.0 - (double)row / rings);
        }
    }
    /* Each quad between rows row, row + 1 and columns column, column + 1 is
     * two counter-clockwise triangles seen from outside; next to a pole one
     * side of it is a point, so one triangle remains. */
    uint32_t written = 0;
    for (int row = 0; row < rings; row++) {
        for (int column = 0; column < segments; column++) {
            uint32_t top_left = sphere_vertex(segments, row, column);
            uint32_t top_right = row == 0 ? top_left : top_left + 1;
            uint32_t bottom_left = sphere_vertex(segments, row + 1, column);
            uint32_t bottom_right = row + 1 == rings ? bottom_left : bottom_left + 1;
            if (row > 0)
                set_triangle(out, &written, top_left, bottom_left, top_right);
            if (row + 1 < rings)
                set_triangle(out, &written, top_right, bottom_left, bottom_right);
        }
    }
    sf_mesh_compute_tangents(out);
    return true;
}

bool sf_mesh_make_plane(const sf_plane_desc *desc, sf_mesh *out, sf_error *err)
{
    float size = desc->size != 0 ? desc->size : 2.0f;
    int divisions = desc->divisions ? desc->divisions : 1;
    memset(out, 0, sizeof *out);
    if (!(size > 0) || !isfinite(size))
        return sf_error_set(err, "plane: size %g must be positive", size);
    if (divisions < 1 || divisions > max_grid_side)
        return sf_error_set(err, "plane: %d divisions: expected 1 to %d", divisions,
                            max_grid_side);
    uint32_t side = (uint32_t)divisions + 1;
    if (!allocate_mesh("plane", side * side,
                       2 * (uint32_t)divisions * (uint32_t)divisions, out, err))
        return false;
    /* u runs along +X and v along -Z, so the tangent frame (+X, +Y normal,
     * bitangent -Z) is right-handed and a texture reads upright to a camera on
     * the +Z side. */
    for (uint32_t row = 0; row < side; row++) {
        for (uint32_t column = 0; column < side; column++) {
            sf_vertex *vertex = &out->vertices[row * side + column];
            double u = (double)column / divisions, v = (double)row / divisions;
            vertex->position[0] = (float)(size * (u - 0.5));
            vertex->position[2] = (float)(size * (0.5 - v));
            vertex->normal[1] = 1;
            vertex->uv[0] = (float)u;
            vertex->uv[1] = (float)v;
        }
    }
    uint32_t written = 0;
    for (uint32_t row = 0; row < (uint32_t)divisions; row++) {
        for (uint32_t column = 0; column < (uint32_t)divisions; column++) {
            uint32_t near_left = row * side + column, far_left = near_left + side;
            set_triangle(out, &written, near_left, near_left + 1, far_left);
            set_triangle(out, &written, far_left, near_left + 1, far_left + 1);
        }
    }
    sf_mesh_compute_tangents(out);
    return true;
}

bool sf_mesh_is_builtin_name(const char *name)
{
    return name && (strcmp(name, "creature") == 0 || strcmp(name, "sphere") == 0 ||
                     strcmp(name, "plane") == 0);
}
