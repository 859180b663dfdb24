/* Skin mode's light in texture space (shaders/skin_irradiance.glsl), on
 * models built here in mm from the procedural sphere and plane:
 *  - shadows: a sphere over a plane, one light straight down: the plane
 *    under the sphere is dark in the lightmap (the shadowed irradiance) and
 *    after diffusion, and the diffused shadow's edge is wider in red than
 *    in blue (red scatters farthest: d'Eon's red-fringed shadows);
 *  - transmission: two slabs, 1 mm and 3 mm thick, lit from above: their
 *    undersides receive E (0.3 - n.l) T(d), T(d) = sum_i w_i exp(-d^2 / v_i)
 *    (Jimenez et al. 2010) with d from the shadow map: the thin slab more,
 *    red >= green >= blue, and nothing with transmission off. */
#include "sf_colour.h"
#include "sf_gl_context.h"
#include "sf_renderer.h"
#include "test_util.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

typedef sf_test_skin fixture;

/* Appends `piece` (freed) to `mesh`: positions times `scale` plus `offset`
 * (mm), normals turned over when `flip`, UVs into the rectangle u0, v0,
 * u1, v1, so every piece is its own chart of the atlas. */
static bool append(sf_mesh *mesh, sf_mesh *piece, float scale, const float offset[3],
                   bool flip, const float uv[4])
{
    uint32_t vertices = mesh->vertex_count + piece->vertex_count;
    uint32_t triangles = mesh->triangle_count + piece->triangle_count;
    sf_vertex *v = realloc(mesh->vertices, vertices * sizeof *v);
    if (v)
        mesh->vertices = v;
    uint32_t *i = realloc(mesh->indices, (size_t)triangles * 3 * sizeof *i);
    if (i)
        mesh->indices = i;
    if (!v || !i) {
        sf_mesh_free(piece);
        CHECK_MSG(false, "out of memory building the model");
        return false;
    }
    for (uint32_t k = 0; k < piece->vertex_count; k++) {
        sf_vertex vertex = piece->vertices[k];
        for (int a = 0; a < 3; a++) {
            vertex.position[a] = vertex.position[a] * scale + offset[a];
            vertex.normal[a] *= flip ? -1.0f : 1.0f;
        }
        for (int a = 0; a < 2; a++)
            vertex.uv[a] = uv[a] + vertex.uv[a] * (uv[a + 2] - uv[a]);
        v[mesh->vertex_count + k] = vertex;
    }
    for (uint32_t k = 0; k < piece->triangle_count * 3; k++)
        i[mesh->triangle_count * 3 + k] = piece->indices[k] + mesh->vertex_count;
    mesh->vertex_count = vertices;
    mesh->triangle_count = triangles;
    sf_mesh_free(piece);
    return true;
}

static void start_model(sf_mesh *mesh)
{
    memset(mesh, 0, sizeof *mesh);
    mesh->fit_scale = 1.0f;
    mesh->metres_per_unit = 0.001f; /* one unit, one mm */
}

static bool append_plane(sf_mesh *mesh, float size_mm, const float offset[3], bool flip,
                         const float uv[4])
{
    sf_mesh plane;
    sf_error err = {0};
    bool ok = sf_mesh_make_plane(&(sf_plane_desc){.size = 1}, &plane, &err);
    CHECK_MSG(ok, "%s", err.message);
    return ok && append(mesh, &plane, size_mm, offset, flip, uv);
}

static float at(const sf_image *image, int x, int y, int c)
{
    return ((const float *)image->pixels)[4 * ((size_t)y * image->width + x) + c];
}

static bool draw(fixture *f, sf_render_view view, sf_image *out)
{
    f->settings.view = view;
    return sf_test_draw(f->renderer, &f->scene, &f->settings, out);
}

/* Where a normalised edge profile first reaches `level` (texels from
 * `from`, linearly interpolated), or -1. */
static double crossing(const sf_image *image, int row, int from, int to, int c, double dark,
                       double lit, double level)
{
    double previous = 0;
    for (int x = from; x <= to; x++) {
        double p = (at(image, x, row, c) - dark) / (lit - dark);
        if (p >= level)
            return x == from ? 0 : x - from - 1 + (level - previous) / (p - previous);
        previous = p;
    }
    return -1;
}

/* A sphere of radius 8 mm centred 12 mm over a 60 mm plane; the plane is
 * the lower half of a 512 lightmap (0.117 mm per texel along u), the
 * sphere the upper. Along the row of the plane's centre line the shadow
 * ends at x = 8 mm. Tolerances: under the sphere below 5% of the lit
 * plane's irradiance before diffusion, 10% after; the 10%-90% width of
 * the diffused edge at least twice as wide in red as in blue (d'Eon's
 * profile: red's variance 1.38 mm^2, blue's 0.025). */
static void check_shadow(fixture *f)
{
    enum { LIGHTMAP = 512, ROW = LIGHTMAP - 1 - LIGHTMAP / 4, CENTRE = LIGHTMAP / 2 };
    const double plane_mm = 60, texel_mm = plane_mm / LIGHTMAP;
    sf_mesh mesh;
    sf_sphere_desc sphere_desc = {0};
    sf_mesh sphere;
    sf_error err = {0};
    start_model(&mesh);
    if (!sf_mesh_make_sphere(&sphere_desc, &sphere, &err)) {
        CHECK_MSG(false, "%s", err.message);
        return;
    }
    if (!append(&mesh, &sphere, 8, (float[3]){0, 12, 0}, false, (float[4]){0, 0.5f, 1, 1}) ||
        !append_plane(&mesh, (float)plane_mm, (float[3]){0, 0, 0}, false,
                      (float[4]){0, 0, 1, 0.5f}) ||
        !sf_test_set_mesh(f->renderer, &mesh))
        return;
    f->settings.lightmap_size = LIGHTMAP;
    sf_image lightmap = {0}, blurred = {0};
    if (!draw(f, SF_VIEW_LIGHTMAP, &lightmap) || !draw(f, SF_VIEW_LIGHTMAP_BLURRED, &blurred)) {
        sf_image_free(&lightmap);
        return;
    }
    const int lit_x = CENTRE + (int)(25 / texel_mm);
    double width[3];
    for (int c = 0; c < 3; c++) {
        double dark = at(&blurred, CENTRE, ROW, c), lit = at(&blurred, lit_x, ROW, c);
        double raw_dark = at(&lightmap, CENTRE, ROW, c), raw_lit = at(&lightmap, lit_x, ROW, c);
        double low = crossing(&blurred, ROW, CENTRE, lit_x, c, dark, lit, 0.1);
        double high = crossing(&blurred, ROW, CENTRE, lit_x, c, dark, lit, 0.9);
        double raw_low = crossing(&lightmap, ROW, CENTRE, lit_x, c, raw_dark, raw_lit, 0.1);
        double raw_high = crossing(&lightmap, ROW, CENTRE, lit_x, c, raw_dark, raw_lit, 0.9);
        width[c] = (high - low) * texel_mm;
        printf("shadow channel %d: under the sphere %.4f of lit %.4f (lightmap), %.4f of "
               "%.4f (diffused); edge 10%%-90%% %.3f mm diffused (at %.2f mm), %.3f mm in "
               "the lightmap\n", c, raw_dark, raw_lit, dark, lit, width[c],
               0.5 * (low + high) * texel_mm, (raw_high - raw_low) * texel_mm);
        CHECK(raw_lit > 0.5 && raw_dark < 0.05 * raw_lit);
        CHECK(dark < 0.1 * lit);
        CHECK(low >= 0 && high > low);
    }
    CHECK(width[0] >= 2 * width[2]);
    CHECK(width[0] > width[1] && width[1] >= width[2]);
    sf_image_free(&lightmap);
    sf_image_free(&blurred);
}

/* Jimenez's transmittance through d mm at scatter radius 1, channel c. */
static double transmittance(double d, int c)
{
    sf_diffusion_profile p = sf_diffusion_profile_deon();
    double t = 0;
    for (int g = 0; g < p.count; g++)
        t += p.weight[g][c] * exp(-d * d / p.variance_mm2[g]);
    return t;
}

/* Two open slabs 20 mm square, 1 mm and 3 mm thick (a top face and an
 * underside each, four charts in a 256 lightmap), light of intensity 1
 * straight down: each underside's centre (9 x 9 texels averaged) against
 * 1.3 T(d - two shadow-map texels), the shadow map's inward shrink; the
 * shadow map spans the bounding sphere (radius 27 mm) in 2048 texels.
 * Tolerance 5% relative, or 1e-5 for the faintest (3 mm green, blue). */
static void check_transmission(fixture *f)
{
    enum { LIGHTMAP = 256 };
    const float thickness[2] = {1, 3};
    sf_mesh mesh;
    start_model(&mesh);
    for (int s = 0; s < 2; s++) {
        float x = s == 0 ? -15.0f : 15.0f, v0 = 0.5f * (float)s;
        if (!append_plane(&mesh, 20, (float[3]){x, thickness[s], 0}, false,
                          (float[4]){0, v0, 0.5f, v0 + 0.5f}) ||
            !append_plane(&mesh, 20, (float[3]){x, 0, 0}, true,
                          (float[4]){0.5f, v0, 1, v0 + 0.5f}))
            return;
    }
    double radius = sqrt(25.0 * 25.0 + 1.5 * 1.5 + 10.0 * 10.0);
    double shadow_texel = 2 * radius / 2048;
    if (!sf_test_set_mesh(f->renderer, &mesh))
        return;
    f->settings.lightmap_size = LIGHTMAP;
    double got[2][2][3] = {{{0}}}; /* transmission off / on, slab, channel */
    for (int on = 0; on < 2; on++) {
        f->settings.effects.transmission = on;
        sf_image lightmap = {0};
        if (!draw(f, SF_VIEW_LIGHTMAP, &lightmap))
            return;
        for (int s = 0; s < 2; s++) {
            int cx = 3 * LIGHTMAP / 4, cy = LIGHTMAP - 1 - (LIGHTMAP / 4 + s * LIGHTMAP / 2);
            for (int c = 0; c < 3; c++) {
                for (int y = cy - 4; y <= cy + 4; y++)
                    for (int x = cx - 4; x <= cx + 4; x++)
                        got[on][s][c] += at(&lightmap, x, y, c) / 81.0;
            }
        }
        sf_image_free(&lightmap);
    }
    for (int s = 0; s < 2; s++) {
        for (int c = 0; c < 3; c++) {
            double want = 1.3 * transmittance(thickness[s] - 2 * shadow_texel, c);
            printf("transmission %g mm channel %d: underside %.5f (expected %.5f), %.5f "
                   "with transmission off\n", thickness[s], c, got[1][s][c], want,
                   got[0][s][c]);
            CHECK(fabs(got[1][s][c] - want) <= fmax(0.05 * want, 1e-5));
            CHECK(got[0][s][c] == 0);
        }
        CHECK(got[1][s][0] >= got[1][s][1] && got[1][s][1] >= got[1][s][2]);
    }
    for (int c = 0; c < 3; c++)
        CHECK(c == 2 ? got[1][0][c] >= got[1][1][c] : got[1][0][c] > got[1][1][c]);
}

int main(void)
{
    fixture f;
    if (!sf_test_open_skin(&f))
        goto done;
    sf_test_light_from_above(&f.scene);
    check_shadow(&f);
    check_transmission(&f);
done:
    sf_test_close_skin(&f);
    return sf_test_finish("test_skin_light");
}
