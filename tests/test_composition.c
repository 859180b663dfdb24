/* Composition, Equation 4 (thesis 6.1), and environment mapping (4):
 *   SSS        = AmbDif_blur * SSAO + Specular * Skin_spec
 *   Reflection = EnvMap(v_r) * Skin_refl * SSAO,  v_r = 2 (v . n) n - v  (Eq. 3)
 *   Final      = SSS * Albedo + Reflection
 *  - reflectivity 0: the reflection term is 0 everywhere and the model's
 *    pixels are SSS x Albedo: no environment on the model (the background
 *    still shows it);
 *  - a mirror sphere (albedo 0, reflectivity 1, no SSAO, no highlight)
 *    shows the environment in the direction Equation 3 gives for the
 *    analytic sphere normal, sampled on the CPU (sf_environment.h's mapping,
 *    bilinear), within 1.5%;
 *  - on the creature with every effect on, Final = SSS x Albedo +
 *    Reflection per pixel, from four views of the same frame;
 *  - the skin model's parameters change in real time (5): twenty frames
 *    changing every parameter, the SSAO settings and the effects create no
 *    GL object and link no program, at one view and again cycling through
 *    every view (sf_renderer.h: only lightmap_size may allocate); changing
 *    the lightmap size does allocate (so the counters can move);
 *  - the timings a live loop reads without waiting (the ring of the last
 *    frames' timer queries) name a recent frame, and after glFinish the
 *    last one, as the waiting read does. */
#include "sf_colour.h"
#include "sf_environment.h"
#include "sf_gl.h"
#include "sf_gl_context.h"
#include "sf_renderer.h"
#include "test_util.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

enum { SIZE = 128 };

static const double pi = 3.14159265358979323846;

typedef struct fixture {
    sf_gl_context *context;
    sf_colour_config *colour;
    sf_renderer *renderer;
    sf_texture_set set;
    sf_scene scene;
    sf_render_settings settings;
} fixture;

/* The spacing of half floats (11 significant bits) around v: what one
 * store to an RGBA16F target may move a value by (llvmpipe rounds toward
 * zero, so a whole spacing, not half of one). */
static double half_spacing(double v)
{
    v = fabs(v);
    return v < 1.0 / 16384 ? 1.0 / 16777216 : ldexp(1.0, ilogb(v) - 10);
}

static bool draw_view(fixture *f, sf_render_view view, sf_image *out)
{
    sf_error err = {0};
    f->settings.view = view;
    bool ok = sf_renderer_draw(f->renderer, &f->scene, &f->settings, &err) &&
              sf_renderer_read_linear(f->renderer, out, &err);
    CHECK_MSG(ok, "%s", err.message);
    return ok;
}

static const float *pixel(const sf_image *image, int i)
{
    return (const float *)image->pixels + 4 * (size_t)i;
}

/* Views of one frame, drawn with the same settings (the renderer is
 * deterministic, so five draws show five buffers of one frame): the terms
 * of Equation 4 and the depth that tells model from background. */
enum { TERM_SSS, TERM_ALBEDO, TERM_REFLECTION, TERM_FINAL, TERM_DEPTH, TERM_COUNT };

static void free_terms(sf_image terms[TERM_COUNT])
{
    for (int k = 0; k < TERM_COUNT; k++)
        sf_image_free(&terms[k]);
}

static bool draw_terms(fixture *f, sf_image terms[TERM_COUNT])
{
    static const sf_render_view views[TERM_COUNT] = {SF_VIEW_SSS, SF_VIEW_ALBEDO,
                                                     SF_VIEW_REFLECTION, SF_VIEW_FINAL,
                                                     SF_VIEW_DEPTH};
    memset(terms, 0, TERM_COUNT * sizeof *terms);
    for (int k = 0; k < TERM_COUNT; k++)
        if (!draw_view(f, views[k], &terms[k])) {
            free_terms(terms);
            return false;
        }
    return true;
}

/* The worst |Final - (SSS x Albedo + Reflection)| over the model's pixels
 * (depth view below 1), as a fraction of what the half-float stores allow:
 * one spacing for Final's own store, and SSS and Reflection each stored
 * once before we read them (Albedo is read as the G-buffer holds it). */
static double worst_equation_4(const sf_image terms[TERM_COUNT], long *model_pixels)
{
    double worst = 0;
    *model_pixels = 0;
    for (int i = 0; i < SIZE * SIZE; i++) {
        if (pixel(&terms[TERM_DEPTH], i)[0] >= 1.0f)
            continue;
        (*model_pixels)++;
        const float *sss = pixel(&terms[TERM_SSS], i), *albedo = pixel(&terms[TERM_ALBEDO], i);
        const float *reflection = pixel(&terms[TERM_REFLECTION], i);
        const float *final = pixel(&terms[TERM_FINAL], i);
        for (int c = 0; c < 3; c++) {
            double expected = (double)sss[c] * albedo[c] + reflection[c];
            double allowed = half_spacing(final[c]) + albedo[c] * half_spacing(sss[c]) +
                             half_spacing(reflection[c]);
            worst = fmax(worst, fabs(final[c] - expected) / allowed);
        }
    }
    return worst;
}

/* Reflectivity 0: nothing of the environment on the model. With the
 * default reflectivity the same frame must differ, or this proves
 * nothing. */
static void check_no_reflection(fixture *f)
{
    sf_image terms[TERM_COUNT];
    f->settings.skin.reflectivity = 0;
    if (draw_terms(f, terms)) {
        long nonzero = 0, model = 0, background_lit = 0;
        for (int i = 0; i < SIZE * SIZE; i++) {
            const float *reflection = pixel(&terms[TERM_REFLECTION], i);
            nonzero += reflection[0] != 0 || reflection[1] != 0 || reflection[2] != 0;
            if (pixel(&terms[TERM_DEPTH], i)[0] >= 1.0f)
                background_lit += pixel(&terms[TERM_FINAL], i)[1] > 0;
        }
        double worst = worst_equation_4(terms, &model);
        printf("reflectivity 0: %ld reflection values not 0; on %ld model pixels Final vs "
               "SSS x Albedo: worst %.2f of the half-float bound; %ld background pixels "
               "show the environment\n", nonzero, model, worst, background_lit);
        CHECK(nonzero == 0);
        CHECK(model > SIZE * SIZE / 8);
        CHECK(worst <= 1.0);
        CHECK(background_lit > SIZE * SIZE / 8);
        free_terms(terms);
    }
    f->settings.skin.reflectivity = sf_render_settings_defaults().skin.reflectivity;
    sf_image sss = {0}, albedo = {0}, final = {0};
    if (draw_view(f, SF_VIEW_SSS, &sss) && draw_view(f, SF_VIEW_ALBEDO, &albedo) &&
        draw_view(f, SF_VIEW_FINAL, &final)) {
        double brightest = 0;
        for (int i = 0; i < SIZE * SIZE; i++)
            if (pixel(&albedo, i)[0] > 0)
                brightest = fmax(brightest, pixel(&final, i)[0] -
                                                pixel(&sss, i)[0] * pixel(&albedo, i)[0]);
        printf("reflectivity %.2f: Final - SSS x Albedo up to %.4f\n",
               f->settings.skin.reflectivity, brightest);
        CHECK(brightest > 0.01);
    }
    sf_image_free(&sss);
    sf_image_free(&albedo);
    sf_image_free(&final);
}

/* A smooth environment: radiance linear in the direction, so filtering
 * differences do not matter and there is no seam or pole to straddle. */
static void gradient_radiance(const double d[3], float out[3])
{
    out[0] = (float)(0.5 + 0.4 * d[0]);
    out[1] = (float)(0.5 + 0.4 * d[1]);
    out[2] = (float)(0.5 + 0.4 * d[2]);
}

/* Writes the gradient as an EXR and loads it the way users load theirs. */
static bool load_gradient(const char *folder, sf_environment *environment)
{
    enum { WIDTH = 128, HEIGHT = 64 };
    sf_image image = {0};
    sf_error err = {0};
    if (!sf_image_alloc(&image, WIDTH, HEIGHT, 3, SF_PIXEL_FLOAT, &err)) {
        CHECK_MSG(false, "%s", err.message);
        return false;
    }
    for (int y = 0; y < HEIGHT; y++)
        for (int x = 0; x < WIDTH; x++) {
            /* The texel centre's direction (sf_environment.h). */
            double phi = ((x + 0.5) / WIDTH - 0.5) * 2 * pi, theta = (y + 0.5) / HEIGHT * pi;
            double d[3] = {sin(theta) * cos(phi), cos(theta), sin(theta) * sin(phi)};
            gradient_radiance(d, (float *)image.pixels + 3 * (y * WIDTH + x));
        }
    char path[4096];
    snprintf(path, sizeof path, "%s/gradient.exr", folder);
    bool ok = sf_image_write(path, &image, NULL, &err) &&
              sf_environment_load(path, environment, &err);
    CHECK_MSG(ok, "%s", err.message);
    sf_image_free(&image);
    return ok;
}

/* The environment in direction d, as the renderer maps it (u = 0.5 +
 * atan2(d.z, d.x) / 2 pi, rows from the top: acos(d.y) / pi = 1 - v) and GL
 * filters it: bilinear between texel centres, repeating around the
 * horizon, clamped at the poles. */
static void sample_environment(const sf_image *radiance, const double d[3], double out[3])
{
    double u = 0.5 + atan2(d[2], d[0]) / (2 * pi), v = acos(fmax(-1, fmin(1, d[1]))) / pi;
    double x = u * radiance->width - 0.5, y = v * radiance->height - 0.5;
    int x0 = (int)floor(x), y0 = (int)floor(y);
    double fx = x - x0, fy = y - y0;
    for (int c = 0; c < 3; c++)
        out[c] = 0;
    for (int j = 0; j < 2; j++)
        for (int i = 0; i < 2; i++) {
            int tx = ((x0 + i) % radiance->width + radiance->width) % radiance->width;
            int ty = y0 + j < 0 ? 0 : y0 + j >= radiance->height ? radiance->height - 1 : y0 + j;
            double weight = (i ? fx : 1 - fx) * (j ? fy : 1 - fy);
            const float *texel = (const float *)radiance->pixels +
                                 3 * ((size_t)ty * radiance->width + tx);
            for (int c = 0; c < 3; c++)
                out[c] += weight * texel[c];
        }
}

/* Where the camera ray through pixel (x, y) meets the unit sphere at the
 * origin, and the ray's direction; false if it misses or grazes
 * (n . v < 0.5, where a pixel's normals vary most). */
static bool hit_sphere(const sf_camera *camera, int x, int y, double hit[3], double ray[3])
{
    /* The camera looks down -z from +z with +y up. */
    double tan_half = tan(0.5 * camera->fov_y_degrees * pi / 180);
    double ndc_x = 2.0 * (x + 0.5) / SIZE - 1, ndc_y = 1 - 2.0 * (y + 0.5) / SIZE;
    double d[3] = {ndc_x * tan_half, ndc_y * tan_half, -1};
    double length = sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    double eye[3] = {camera->position[0], camera->position[1], camera->position[2]};
    for (int i = 0; i < 3; i++)
        ray[i] = d[i] / length;
    double b = eye[0] * ray[0] + eye[1] * ray[1] + eye[2] * ray[2];
    double c = eye[0] * eye[0] + eye[1] * eye[1] + eye[2] * eye[2] - 1;
    if (b * b - c <= 0)
        return false;
    double t = -b - sqrt(b * b - c);
    for (int i = 0; i < 3; i++)
        hit[i] = eye[i] + t * ray[i];
    return -(hit[0] * ray[0] + hit[1] * ray[1] + hit[2] * ray[2]) > 0.5;
}

static void check_mirror_sphere(fixture *f, const char *folder)
{
    sf_environment gradient = {0};
    sf_error err = {0};
    if (!load_gradient(folder, &gradient))
        return;
    CHECK(sf_renderer_set_environment(f->renderer, &gradient, &err));
    sf_mesh sphere;
    CHECK(sf_mesh_make_sphere(&(sf_sphere_desc){.segments = 256, .rings = 128}, &sphere, &err));
    sf_test_set_mesh(f->renderer, &sphere);
    sf_scene scene = f->scene;
    sf_render_settings settings = f->settings;
    sf_texture_set set = f->set;
    f->scene.camera = (sf_camera){.position = {0, 0, 4}, .target = {0, 0, 0},
                                  .up = {0, 1, 0}, .fov_y_degrees = 35};
    f->scene.environment_intensity = 1;
    f->scene.environment_rotation_degrees = 0;
    for (int c = 0; c < 3; c++)
        f->set.constants[SF_CHANNEL_ALBEDO][c] = 0;
    f->settings.skin.reflectivity = 1;
    f->settings.effects.ssao = false;
    f->settings.effects.specular = false;

    sf_image image = {0};
    if (draw_view(f, SF_VIEW_FINAL, &image)) {
        double worst = 0, centre_expected[3] = {0}, centre_got[3] = {0};
        int samples = 0;
        for (int y = 0; y < SIZE; y += 4)
            for (int x = 0; x < SIZE; x += 4) {
                int px = x + (y / 4) % 4, py = y; /* staggered, and through the centre */
                if (y == SIZE / 2)
                    px = x;
                double n[3], ray[3];
                if (!hit_sphere(&f->scene.camera, px, py, n, ray))
                    continue;
                /* Equation 3 with v the unit vector to the viewer. */
                double v[3] = {-ray[0], -ray[1], -ray[2]};
                double v_dot_n = v[0] * n[0] + v[1] * n[1] + v[2] * n[2], reflected[3];
                for (int i = 0; i < 3; i++)
                    reflected[i] = 2 * v_dot_n * n[i] - v[i];
                double expected[3];
                sample_environment(&gradient.radiance, reflected, expected);
                const float *got = pixel(&image, py * SIZE + px);
                for (int c = 0; c < 3; c++)
                    worst = fmax(worst, fabs(got[c] - expected[c]) / expected[c]);
                if (px == SIZE / 2 && py == SIZE / 2)
                    for (int c = 0; c < 3; c++)
                        centre_expected[c] = expected[c], centre_got[c] = got[c];
                samples++;
            }
        printf("mirror sphere: centre (%.4f, %.4f, %.4f), expected (%.4f, %.4f, %.4f); "
               "%d pixels, worst relative error %.3f%%\n", centre_got[0], centre_got[1],
               centre_got[2], centre_expected[0], centre_expected[1], centre_expected[2],
               samples, 100 * worst);
        CHECK(samples > 100);
        CHECK(centre_expected[2] > 0.85); /* the centre reflects +Z, toward the camera */
        CHECK(worst <= 0.015);
        sf_image_free(&image);
    }
    sf_environment_free(&gradient);
    f->scene = scene;
    f->settings = settings;
    f->set = set;
}

/* Equation 4 on the default model with every effect on. */
static void check_equation_4(fixture *f)
{
    sf_image terms[TERM_COUNT];
    if (!draw_terms(f, terms))
        return;
    long model = 0, reflecting = 0, lit = 0;
    double worst = worst_equation_4(terms, &model);
    for (int i = 0; i < SIZE * SIZE; i++) {
        reflecting += pixel(&terms[TERM_REFLECTION], i)[0] > 0.01f;
        lit += pixel(&terms[TERM_SSS], i)[0] > 0.01f;
    }
    printf("creature, every effect on: Final vs SSS x Albedo + Reflection on %ld model "
           "pixels (%ld with SSS, %ld with a reflection over 0.01): worst %.2f of the "
           "half-float bound\n", model, lit, reflecting, worst);
    CHECK(model > SIZE * SIZE / 8);
    CHECK(lit > model / 2);
    CHECK(reflecting > model / 4);
    CHECK(worst <= 1.0);
    free_terms(terms);
}

/* An independent check of the renderer's own counters, on an assumption
 * about Mesa: it names a new texture one above the highest name it has
 * handed out, and does not hand out freed names again (Mesa 22.3 here: 6
 * textures made and deleted between two probes put them 7 apart). So with
 * no texture made in between, a second probe is named one more than the
 * first. A driver that reuses freed names would only see textures made and
 * kept; the counters see those made and deleted too. The first probe is
 * kept until the second exists, so they cannot share a name. */
static GLuint probe_texture(void)
{
    GLuint name;
    glCreateTextures(GL_TEXTURE_2D, 1, &name);
    return name;
}

/* Twenty frames that change every skin parameter, the SSAO settings, the
 * ambient occlusion's mode and GTAO's radius, the effects and, when
 * change_view, the view (5: "can be changed in
 * real-time, without any need for precomputation"; sf_renderer.h: without
 * compiling or allocating anything). Run once at a fixed view and once
 * cycling through every view, so a failure says which kind of change
 * allocated. */
static void check_frames_allocate_nothing(fixture *f, bool change_view)
{
    sf_error err = {0};
    sf_image ignored = {0};
    draw_view(f, SF_VIEW_FINAL, &ignored); /* targets exist */
    sf_image_free(&ignored);
    sf_renderer_counters before = sf_renderer_get_counters(f->renderer);
    GLuint first_probe = probe_texture();
    bool drawn = true;
    for (int frame = 0; frame < 20; frame++) {
        sf_render_settings s = f->settings;
        float t = (float)frame / 19;
        s.skin = (sf_skin_parameters){.bumpiness = 3 * t, .reflectivity = 0.7f * t,
                                      .translucency = 25 * t, .ambient = 1 - 0.5f * t,
                                      .diffuse = 0.5f + t, .specular = t,
                                      .specular_exponent = 5 + 60 * t};
        for (int k = 0; k < SF_SSAO_SCALES; k++)
            s.ssao[k] = (sf_ssao_scale){.samples = (frame + 4 * k) % 24,
                                        .radius_pixels = 5 + 40 * t * (k + 1),
                                        .weight = 0.5f + t * k};
        s.effects = (sf_effects){.bump = frame & 1, .diffusion = frame & 2, .ssao = frame & 4,
                                 .reflections = frame & 8, .specular = !(frame & 1)};
        s.ao = (sf_ao_mode)(frame % SF_AO_COUNT);
        s.gtao_radius_mm = 5 + 80 * t;
        s.exposure = -1 + 2 * t;
        s.view = change_view ? (sf_render_view)(frame % SF_VIEW_COUNT) : SF_VIEW_FINAL;
        unsigned long made = sf_renderer_get_counters(f->renderer).gl_objects_created;
        drawn &= sf_renderer_draw(f->renderer, &f->scene, &s, &err);
        made = sf_renderer_get_counters(f->renderer).gl_objects_created - made;
        if (made) /* say which change did it */
            printf("  frame %d (view %s after %s) created %lu GL objects\n", frame,
                   sf_render_view_name(s.view),
                   sf_render_view_name(frame ? (sf_render_view)((frame - 1) % SF_VIEW_COUNT)
                                             : SF_VIEW_FINAL),
                   made);
    }
    CHECK_MSG(drawn, "%s", err.message);
    GLuint second_probe = probe_texture();
    sf_renderer_counters after = sf_renderer_get_counters(f->renderer);
    printf("20 frames changing the parameters%s: GL objects %lu -> %lu, programs %lu -> %lu, "
           "probe texture names %u -> %u\n", change_view ? " and the view" : "",
           before.gl_objects_created, after.gl_objects_created, before.programs_linked,
           after.programs_linked, first_probe, second_probe);
    CHECK(after.gl_objects_created == before.gl_objects_created);
    CHECK(after.programs_linked == before.programs_linked);
    CHECK(second_probe == first_probe + 1);
    glDeleteTextures(1, &first_probe);
    glDeleteTextures(1, &second_probe);
}

/* Timings of a live loop: sf_renderer_finished_timings never names a frame
 * older than the ring holds, and once the GPU is done it names the last
 * frame, with the passes and times sf_renderer_timings (which waits) gives
 * and the passes adding up to the frame. */
static void check_finished_timings(fixture *f)
{
    sf_error err = {0};
    sf_frame_timings finished, waited;
    glFinish();
    long before = sf_renderer_finished_timings(f->renderer, &finished);
    CHECK(before > 0);
    bool drawn = true;
    for (int frame = 0; frame < 5; frame++) {
        drawn &= sf_renderer_draw(f->renderer, &f->scene, &f->settings, &err);
        long newest = sf_renderer_finished_timings(f->renderer, &finished);
        CHECK_MSG(newest == 0 || (newest > before + frame - SF_TIMED_FRAMES &&
                                  newest <= before + frame + 1),
                  "after frame %ld the newest finished is %ld", before + frame + 1, newest);
    }
    CHECK_MSG(drawn, "%s", err.message);
    glFinish();
    long last = sf_renderer_finished_timings(f->renderer, &finished);
    CHECK_MSG(last == before + 5, "finished %ld, drawn %ld", last, before + 5);
    CHECK(sf_renderer_timings(f->renderer, &waited, &err));
    CHECK(finished.pass_count == waited.pass_count && finished.pass_count >= 6);
    double sum = 0;
    for (int i = 0; i < finished.pass_count && i < waited.pass_count; i++) {
        CHECK(strcmp(finished.pass_names[i], waited.pass_names[i]) == 0);
        CHECK(finished.gpu_ms[i] == waited.gpu_ms[i] && finished.gpu_ms[i] >= 0);
        sum += finished.gpu_ms[i];
    }
    CHECK_NEAR(sum, finished.frame_gpu_ms, 1e-6);
    printf("timings of frame %ld: %d passes, %.3f ms on the GPU\n", last, finished.pass_count,
           finished.frame_gpu_ms);
}

/* The exception: a new lightmap size remakes the texture-space targets, so
 * the counters can move. */
static void check_lightmap_size_allocates(fixture *f)
{
    sf_image ignored = {0};
    sf_renderer_counters before = sf_renderer_get_counters(f->renderer);
    f->settings.lightmap_size *= 2;
    draw_view(f, SF_VIEW_FINAL, &ignored);
    sf_image_free(&ignored);
    sf_renderer_counters after = sf_renderer_get_counters(f->renderer);
    printf("lightmap size %d: GL objects %lu -> %lu\n", f->settings.lightmap_size,
           before.gl_objects_created, after.gl_objects_created);
    CHECK(after.gl_objects_created > before.gl_objects_created);
    CHECK(after.programs_linked == before.programs_linked);
    f->settings.lightmap_size /= 2;
}

int main(void)
{
    fixture f = {0};
    sf_error err = {0};
    if (!sf_test_open_renderer(&f.context, &f.colour, &f.renderer))
        return sf_test_finish("test_composition");
    const char *folder = sf_test_tmpdir("composition");

    /* The default model, lights and studio, a coloured albedo (so the
     * product is checked per channel), every effect on. */
    sf_mesh creature;
    CHECK(sf_mesh_make_creature(&(sf_creature_desc){.detail = 1}, &creature, &err));
    sf_mesh_fit_unit_sphere(&creature);
    sf_test_set_mesh(f.renderer, &creature);
    CHECK(sf_test_set_studio(f.renderer, 64));
    sf_texture_set_defaults(&f.set);
    const float albedo[3] = {0.7f, 0.5f, 0.4f};
    memcpy(f.set.constants[SF_CHANNEL_ALBEDO], albedo, sizeof albedo);
    sf_renderer_set_texture_set(f.renderer, &f.set);
    sf_scene_defaults(&f.scene);
    f.scene.width = f.scene.height = SIZE;
    f.settings = sf_render_settings_thesis_defaults();
    f.settings.lightmap_size = 256;

    check_no_reflection(&f);
    check_equation_4(&f);
    check_frames_allocate_nothing(&f, false);
    check_frames_allocate_nothing(&f, true);
    check_lightmap_size_allocates(&f);
    check_finished_timings(&f);
    check_mirror_sphere(&f, folder);

    sf_test_close_renderer(f.context, f.colour, f.renderer);
    return sf_test_finish("test_composition");
}
