/* Skin mode's diffusion across UV seams (issue 9, point 5): at the largest
 * shipped scatter radius (presets/octopus.json: 2.5, 2.2, 1.8 mm, times
 * translucency 1) the rendered step across a seam must be no larger than
 * the pixel-to-pixel change next to it, on a UV sphere whose seam runs
 * through the lit side and on the shared head scan.
 *
 * Where the seams are on screen comes from the G-buffer's UV, shown by the
 * albedo view: the albedo is a float texture whose every texel holds its
 * own UV, read nearest and clamped, so no filtering mixes the two sides. A
 * seam crossing is a pair of 4-neighbour pixels a, b = a + d (d one pixel
 * along x or y) whose UVs differ by more than JUMP_UV (16 lightmap texels;
 * next to each other on one chart they differ by about 2 at these frames).
 *
 * The metric, on the sss view (albedo x diffused light, the albedo a
 * constant: the diffused light itself) in red, the channel that scatters
 * farthest and so shows a blur cut at the seam most: with I(k) the value
 * at a + k d,
 *   step   = |I(1) - I(0)|                    the change across the seam
 *   beside = mean of |I(k + 1) - I(k)| over k = 2, 3, 4 and k = -2, -3, -4
 *                                             three pixel pairs each side,
 *                                             the pair next to the seam left
 *                                             out (it may be touched by it)
 *   ratio  = step / beside.
 * A crossing counts where the ten pixels a - 4d ... a + 5d all lie on the
 * surface, their UVs are continuous but across the seam itself, and depth
 * and normal are continuous across the seam too (its pair changes them no
 * more than twice as much as the mean pair does): a seam along a crease
 * (the scan's cut base) has a real step in the light. Crossings where the
 * light hardly changes (beside below MIN_BESIDE, four half-float steps of
 * the lightmap at the values here) are left out: their ratio is noise.
 *
 * Over the crossings of a view, the test checks the median ratio against
 * 1 + TOLERANCE. The median, not the 90th percentile (printed too): a
 * single ratio is noisy where the light changes slowly, and the head's
 * seams include places where the gutter cannot be exact (docs/models.md,
 * its limits). The tolerance is what the metric reads on a smooth image
 * with no seam effect: the same views with diffusion off give medians of
 * 0.96 (head) and 1.00 (sphere), from the curvature of the light over the
 * ten pixels and half-float rounding; 10% is a margin above that, far
 * below what a blur cut at the seam gives (the controls: 5.7 and 13).
 *
 * Each mesh is measured as it comes and with its UVs squeezed into [1/16,
 * 15/16]. The seam gutter is rasterised at its unfolded UVs, so where a
 * chart reaches the lightmap's border (the sphere's seam lies on u = 0 / 1;
 * the head's main chart spans u = 0.01 to 0.99, its seam down the back)
 * the gutter falls outside the lightmap and the blur is cut there as
 * before. Squeezed, the gutter has room: skin mode must pass there, and
 * the control (thesis mode, which has no gutter, at the same blur width in
 * texels) must show the seam, so the metric can see one. As the meshes
 * come, the check fails today (sphere median 7.1, head 1.3). */
#include "renderer_internal.h"
#include "sf_gl_context.h"
#include "test_util.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

enum { FRAME = 256, LIGHTMAP = 1024, UV_CODE = 1024, REACH = 5 };

static const float JUMP_UV = 16.0f / LIGHTMAP;
static const double MIN_BESIDE = 0.002;
static const double TOLERANCE = 0.10;
/* UVs squeezed into [1/16, 15/16] leave the seam gutter (at most 1/16 UV
 * wide, renderer.c) room inside the lightmap. */
static const float SQUEEZE = 1.0f / 16;

/* The largest shipped radius: presets/octopus.json's. */
static const float octopus_mm[3] = {2.5f, 2.2f, 1.8f};

typedef sf_test_skin fixture;

static const float *at(const sf_image *image, int x, int y)
{
    return (const float *)image->pixels + 4 * ((size_t)y * image->width + x);
}

/* A float texture whose texel (i, j) holds its centre's UV, read nearest
 * and clamped; 0 when out of memory. */
static GLuint make_uv_texture(void)
{
    float *texels = malloc((size_t)UV_CODE * UV_CODE * 4 * sizeof *texels);
    if (!texels)
        return 0;
    for (int j = 0; j < UV_CODE; j++)
        for (int i = 0; i < UV_CODE; i++) {
            float *t = texels + 4 * ((size_t)j * UV_CODE + i);
            t[0] = (i + 0.5f) / UV_CODE;
            t[1] = (j + 0.5f) / UV_CODE;
            t[2] = 0;
            t[3] = 1;
        }
    GLuint texture;
    glCreateTextures(GL_TEXTURE_2D, 1, &texture);
    glTextureStorage2D(texture, 1, GL_RGBA32F, UV_CODE, UV_CODE);
    glTextureSubImage2D(texture, 0, 0, 0, UV_CODE, UV_CODE, GL_RGBA, GL_FLOAT, texels);
    const GLenum nearest_clamped[4][2] = {{GL_TEXTURE_MIN_FILTER, GL_NEAREST},
                                          {GL_TEXTURE_MAG_FILTER, GL_NEAREST},
                                          {GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE},
                                          {GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE}};
    for (int i = 0; i < 4; i++)
        glTextureParameteri(texture, nearest_clamped[i][0], (GLint)nearest_clamped[i][1]);
    free(texels);
    return texture;
}

/* One camera's view of the mesh: G-buffer UV, depth, normal (the same in
 * every mode) and the sss view of the last settings drawn. */
typedef struct frame {
    sf_image uv, depth, normal, sss;
} frame;

static void free_frame(frame *fr)
{
    sf_image_free(&fr->uv);
    sf_image_free(&fr->depth);
    sf_image_free(&fr->normal);
    sf_image_free(&fr->sss);
}

static bool draw_view(fixture *f, const sf_render_settings *settings, sf_render_view view,
                      sf_image *out)
{
    sf_render_settings s = *settings;
    s.view = view;
    sf_image_free(out);
    return sf_test_draw(f->renderer, &f->scene, &s, out);
}

static bool draw_geometry(fixture *f, GLuint uv_texture, frame *out)
{
    sf_texture_set coded;
    sf_texture_set_defaults(&coded);
    coded.textures[SF_CHANNEL_ALBEDO] = uv_texture;
    sf_renderer_set_texture_set(f->renderer, &coded);
    bool ok = draw_view(f, &f->settings, SF_VIEW_ALBEDO, &out->uv);
    sf_renderer_set_texture_set(f->renderer, NULL); /* the constant albedo */
    return ok && draw_view(f, &f->settings, SF_VIEW_DEPTH, &out->depth) &&
           draw_view(f, &f->settings, SF_VIEW_NORMAL, &out->normal);
}

static bool on_surface(const frame *fr, int x, int y)
{
    return x >= 0 && y >= 0 && x < fr->depth.width && y < fr->depth.height &&
           at(&fr->depth, x, y)[0] < 1.0f;
}

/* The largest change of the first `channels` channels between two pixels. */
static double change(const sf_image *image, int channels, int x0, int y0, int x1, int y1)
{
    const float *p = at(image, x0, y0), *q = at(image, x1, y1);
    double largest = 0;
    for (int c = 0; c < channels; c++)
        largest = fmax(largest, fabs((double)p[c] - q[c]));
    return largest;
}

/* No pair of neighbours along the ten pixels changes `image` more than
 * twice as much as the mean pair (plus `floor`). */
static bool continuous(const sf_image *image, int channels, int x, int y, int dx, int dy,
                       double floor)
{
    double pair[2 * REACH - 1], mean = 0;
    for (int k = -REACH + 1; k < REACH; k++) {
        int px = x + k * dx, py = y + k * dy;
        pair[k + REACH - 1] = change(image, channels, px, py, px + dx, py + dy);
        mean += pair[k + REACH - 1] / (2 * REACH - 1);
    }
    for (int i = 0; i < 2 * REACH - 1; i++)
        if (pair[i] > 2 * mean + floor)
            return false;
    return true;
}

/* The ratio of the metric above at the crossing between a = (x, y) and
 * a + (dx, dy), or -1 where the crossing does not count. */
static double crossing_ratio(const frame *fr, int x, int y, int dx, int dy)
{
    double I[2 * REACH];
    for (int k = -REACH + 1; k <= REACH; k++) {
        int px = x + k * dx, py = y + k * dy;
        if (!on_surface(fr, px, py))
            return -1;
        if (k > -REACH + 1 && k != 1 && change(&fr->uv, 2, px - dx, py - dy, px, py) > JUMP_UV)
            return -1;
        I[k + REACH - 1] = at(&fr->sss, px, py)[0];
    }
    if (!continuous(&fr->depth, 1, x, y, dx, dy, 1e-4) ||
        !continuous(&fr->normal, 3, x, y, dx, dy, 1e-3))
        return -1;
    const double *v = I + REACH - 1; /* v[k], k = -4 ... 5 */
    double step = fabs(v[1] - v[0]), beside = 0;
    for (int k = 2; k <= 4; k++)
        beside += (fabs(v[k + 1] - v[k]) + fabs(v[-k + 1] - v[-k])) / 6;
    return beside >= MIN_BESIDE ? step / beside : -1;
}

static int compare_doubles(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* The ratios of every crossing that counts, sorted. */
typedef struct ratios {
    int count;
    double *value;
} ratios;

static ratios measure(const frame *fr)
{
    int w = fr->uv.width, h = fr->uv.height;
    ratios r = {0, malloc((size_t)w * h * 2 * sizeof(double))};
    CHECK(r.value != NULL);
    for (int y = 0; y < h && r.value; y++)
        for (int x = 0; x < w; x++)
            for (int axis = 0; axis < 2; axis++) {
                int dx = axis == 0, dy = axis == 1;
                if (!on_surface(fr, x, y) || !on_surface(fr, x + dx, y + dy) ||
                    change(&fr->uv, 2, x, y, x + dx, y + dy) <= JUMP_UV)
                    continue;
                double ratio = crossing_ratio(fr, x, y, dx, dy);
                if (ratio >= 0)
                    r.value[r.count++] = ratio;
            }
    if (r.value)
        qsort(r.value, (size_t)r.count, sizeof *r.value, compare_doubles);
    return r;
}

static double percentile(const ratios *r, double p)
{
    return r->count ? r->value[(int)(p * (r->count - 1) + 0.5)] : NAN;
}

/* Draws the sss view with `settings` over fr's geometry and prints its
 * ratios; returns the median (NAN when no crossing counts). */
static double measure_mode(fixture *f, const sf_render_settings *settings, frame *fr,
                           const char *name)
{
    if (!draw_view(f, settings, SF_VIEW_SSS, &fr->sss))
        return NAN;
    ratios r = measure(fr);
    double median = percentile(&r, 0.5);
    printf("%s: %d seam crossings, step / beside: median %.3f, 90th percentile %.3f, "
           "max %.3f\n", name, r.count, median, percentile(&r, 0.9),
           r.count ? r.value[r.count - 1] : NAN);
    CHECK_MSG(r.count >= 20, "%s: only %d seam crossings", name, r.count);
    free(r.value);
    return median;
}

/* Thesis mode's blur as wide in texels as skin mode's red profile: its
 * kernel spans +-3 sigma, sigma the RMS radius of d'Eon's red profile at
 * the octopus radius (sqrt(sum w_i v_i) x 2.5 mm = 2.94 mm) over the
 * lightmap's texel in mm. Thesis mode has no seam gutter (its lightmap
 * leaves the gutter's texels dark) and does not tell charts apart. */
static sf_render_settings thesis_like(const sf_render_settings *skin, double texel_mm)
{
    sf_diffusion_profile p = sf_diffusion_profile_deon();
    double variance = 0;
    for (int g = 0; g < p.count; g++)
        variance += p.weight[g][0] * p.variance_mm2[g];
    sf_render_settings s = *skin;
    sf_render_settings_set_shading(&s, SF_SHADING_THESIS);
    s.skin.translucency = (float)lrint(6 * sqrt(variance) * octopus_mm[0] / texel_mm);
    return s;
}

/* Squeezes every UV into [inset, 1 - inset]. */
static void squeeze_uv(sf_mesh *mesh, float inset)
{
    for (uint32_t i = 0; i < mesh->vertex_count; i++)
        for (int a = 0; a < 2; a++)
            mesh->vertices[i].uv[a] = inset + mesh->vertices[i].uv[a] * (1 - 2 * inset);
}

/* The checks on one view. As the mesh comes (inset 0): skin mode, and
 * skin mode with no diffusion, the metric's own spread. Squeezed (inset >
 * 0): skin mode, and the thesis-mode control, which must show the seam. */
static void check_view(fixture *f, frame *fr, float inset, double texel_mm, const char *name)
{
    char label[160];
    snprintf(label, sizeof label, "%s, skin mode", name);
    double skin = measure_mode(f, &f->settings, fr, label);
    CHECK_MSG(skin <= 1 + TOLERANCE, "%s: the seam shows: median step %.3f times the change "
              "beside it", name, skin);
    if (inset == 0) {
        sf_render_settings sharp = f->settings;
        sharp.effects.diffusion = false;
        snprintf(label, sizeof label, "%s, no diffusion (the metric's spread)", name);
        measure_mode(f, &sharp, fr, label);
        return;
    }
    sf_render_settings control = thesis_like(&f->settings, texel_mm / (1 - 2 * inset));
    snprintf(label, sizeof label, "%s, thesis mode, %g texels (control)", name,
             control.skin.translucency);
    double thesis = measure_mode(f, &control, fr, label);
    CHECK_MSG(thesis > 2, "%s: the control shows no seam (median %.3f)", name, thesis);
}

/* The procedural sphere (radius 1 = 100 mm, the built-ins' unit), its seam
 * meridian u = 0 / 1 at -Z (mesh_procedural.c) facing a camera on the -Z
 * axis, so it projects onto the frame's middle column line (x = 127 | 128;
 * about 0.9 mm per pixel there). The light comes from the camera's side and
 * from +X at 45 degrees: n.l is 0.71 at the seam and changes across it,
 * along u, as fast as anywhere. Lightmap texels are 0.61 mm along u. */
static void check_sphere(fixture *f, GLuint uv_texture, float inset, const char *name)
{
    sf_mesh sphere;
    sf_error err = {0};
    if (!sf_mesh_make_sphere(&(sf_sphere_desc){.segments = 128, .rings = 64}, &sphere, &err)) {
        CHECK_MSG(false, "%s", err.message);
        return;
    }
    squeeze_uv(&sphere, inset);
    if (!sf_test_set_mesh(f->renderer, &sphere))
        return;
    f->scene.camera = (sf_camera){.position = {0, 0, -3.2f}, .up = {0, 1, 0}, .fov_y_degrees = 40};
    const float light[3] = {-0.70710678f, 0, 0.70710678f};
    memcpy(f->scene.lights[0].direction, light, sizeof light);
    frame fr = {0};
    if (draw_geometry(f, uv_texture, &fr)) {
        /* The UV jumps found in the middle half of the rows and columns
         * must be the meridian's: away from the poles (whose triangles
         * each have their own UVs) and the limb (where the UV changes by
         * more than JUMP_UV a pixel, seen edge on). */
        int off_meridian = 0, on_meridian = 0;
        for (int y = FRAME / 4; y < 3 * FRAME / 4; y++)
            for (int x = FRAME / 4; x < 3 * FRAME / 4; x++)
                if (on_surface(&fr, x, y) && on_surface(&fr, x + 1, y) &&
                    change(&fr.uv, 2, x, y, x + 1, y) > JUMP_UV) {
                    if (x == FRAME / 2 - 1)
                        on_meridian++;
                    else
                        off_meridian++;
                }
        printf("%s: of the middle %d rows, %d jump in UV at x = %d | %d, %d elsewhere\n",
               name, FRAME / 2, on_meridian, FRAME / 2 - 1, FRAME / 2, off_meridian);
        CHECK(on_meridian == FRAME / 2 && off_meridian == 0);
        check_view(f, &fr, inset, 2 * 3.14159265 * 100 / LIGHTMAP, name);
    }
    free_frame(&fr);
}

/* The shared head scan, 50 mm per file unit (about 400 mm tall), seen from
 * behind, where its long seam runs down the back of the skull and the
 * neck (u = 0.99 | 0.01); the light from the camera's side and from -X at
 * 45 degrees, so the light changes across that seam. About 1.1 mm per
 * pixel, as on the sphere; lightmap texels about 0.63 mm along u there
 * (0.0039 UV per 2.5 mm measured across the back). */
static void check_head(fixture *f, GLuint uv_texture, const char *path, float inset,
                       const char *name)
{
    sf_mesh head;
    sf_error err = {0};
    if (!sf_mesh_open(&(sf_mesh_load_desc){.path = path, .unit_mm = 50}, &head, &err)) {
        CHECK_MSG(false, "%s", err.message);
        return;
    }
    sf_mesh_bounds b = sf_mesh_compute_bounds(&head);
    printf("%s: %.0f mm tall\n", name, (b.max[1] - b.min[1]) * sf_mesh_mm_per_unit(&head));
    squeeze_uv(&head, inset);
    if (!sf_test_set_mesh(f->renderer, &head))
        return;
    f->scene.camera = (sf_camera){.position = {0, 0.3f, -1.7f}, .target = {0, 0.3f, 0},
                                  .up = {0, 1, 0}, .fov_y_degrees = 40};
    const float light[3] = {0.70710678f, 0, 0.70710678f};
    memcpy(f->scene.lights[0].direction, light, sizeof light);
    frame fr = {0};
    if (draw_geometry(f, uv_texture, &fr))
        check_view(f, &fr, inset, 2.5 / (0.0039 * LIGHTMAP), name);
    free_frame(&fr);
}

int main(void)
{
    fixture f;
    GLuint uv_texture = 0;
    const char *head = SKINFORGE_SHARED_ASSETS "/head/LeePerrySmith.glb";
    bool head_found = true;
    if (!sf_test_open_skin(&f))
        goto done;
    f.scene.width = f.scene.height = FRAME;
    f.scene.environment_intensity = 0;
    f.scene.light_count = 1;
    f.scene.lights[0] = (sf_light){.type = SF_LIGHT_DIRECTIONAL, .colour = {1, 1, 1},
                                   .intensity = 1};
    f.settings.lightmap_size = LIGHTMAP;
    memcpy(f.settings.skin.scatter_radius_mm, octopus_mm, sizeof octopus_mm);
    uv_texture = make_uv_texture();
    CHECK(uv_texture != 0);
    if (!uv_texture)
        goto done;
    check_sphere(&f, uv_texture, 0, "sphere");
    check_sphere(&f, uv_texture, SQUEEZE, "sphere, UVs squeezed");
    head_found = sf_test_file_exists(head);
    if (head_found) {
        check_head(&f, uv_texture, head, 0, "head");
        check_head(&f, uv_texture, head, SQUEEZE, "head, UVs squeezed");
    }
done:
    if (uv_texture)
        glDeleteTextures(1, &uv_texture);
    sf_test_close_skin(&f);
    /* Without the head the test has not shown what it is for: skipped (77),
     * not passed, unless something already failed. */
    if (!head_found && !sf_test_failures)
        sf_test_skip("the head part: shared asset %s is absent", head);
    return sf_test_finish("test_skin_seams");
}
