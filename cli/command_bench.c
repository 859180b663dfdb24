/* skinforge bench: a fixed matrix of frames, model bakes, generations, an
 * export's work short of encoding and a hot reload, headless, as a table
 * and (--json) a record (docs/performance.md). The thesis's Table 1 is the
 * yardstick: its own frame rates are printed beside ours. A row that
 * cannot run here (the GPU's limits, a missing preset) says why, and the
 * rest go on. */
#include "frame_timings.h"
#include "render_options.h"
#include "skinforge.h"
#include "sf_file.h"
#include "sf_gpu_limits.h"

#include <dirent.h>
#include <jansson.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static const char usage[] =
    "usage: skinforge bench [--quick] [--frames N] [--json FILE] [--model M]\n"
    "                       [--unit-mm U] [--presets DIR] [--gl LIST]\n"
    "\n"
    "Runs a fixed matrix headless and prints one line per row: the median GPU\n"
    "time (GL timer queries) and wall time (to glFinish) of N frames with their\n"
    "minimum and maximum, each pass's median under it. Rows: the thesis's\n"
    "Table 1 (1920x1080, 17x17 blur, the head at --subdivide 1 and 2, thesis\n"
    "mode) beside its own frame rates on a GTX 560; skin mode at the same\n"
    "settings with shadows; 3840x2160 with a 4096 lightmap; a scatter-radius\n"
    "sweep (x1, x4, x16); the model's bakes (the head at --subdivide 2 into\n"
    "2048x2048, 64 and 16 rays, no bake cache) with each step's time; every\n"
    "shipped preset generated at 2048 and 4096, and octopus at 8192 and 16384\n"
    "(no file writes); octopus exported at 4096 for gltf, unreal and unity-hdrp\n"
    "(generate, pad, pack; no encoding, no files); a hot reload, from a saved\n"
    "preset edit to the next finished frame. A row that cannot run on this GPU\n"
    "says why.\n"
    "\n"
    "  --quick        every row at small sizes and 3 frames, for llvmpipe\n"
    "  --frames N     frames per row, 1-1000 (default 30; bakes, generations,\n"
    "                 exports and reloads run at most 5 times)\n"
    "  --json FILE    also write the record: GPU, driver, backend, version,\n"
    "                 every setting, each row's samples (written atomically)\n"
    "  --model M      the model (default: " "../shared/assets/head/LeePerrySmith.glb\n"
    "                 at --unit-mm 50, else the creature)\n"
    "  --unit-mm U    its file unit in mm\n"
    "  --presets DIR  the shipped presets (default: presets)\n"
    "  --gl LIST      GL backend preference (default egl,osmesa)\n";

/* The shared head scan, from the repository root (the Makefile's HEAD):
 * about 50 mm a file unit. */
static const char head_path[] = "../shared/assets/head/LeePerrySmith.glb";
enum { HEAD_UNIT_MM = 50 };

enum { DEFAULT_FRAMES = 30, QUICK_FRAMES = 3, MAX_FRAMES = 1000, GENERATE_RUNS = 5,
       MAX_PRESETS = 32 };

/* Quick rows shrink every size by these factors: llvmpipe on 2 cores draws
 * a 192x108 frame of the 282,944-triangle head in tens of ms. */
enum { QUICK_FRAME_DIVISOR = 10, QUICK_LIGHTMAP_DIVISOR = 16, QUICK_TEXTURE_DIVISOR = 64 };

/* Table 1 of the thesis (GTX 560, 1920x1080, 17x17): frame rate, and the
 * geometry pass and SSAO in ms from its bottom half. */
typedef struct thesis_figures {
    double fps, geometry_pass_ms, ssao_ms;
} thesis_figures;

typedef enum bench_kind {
    BENCH_FRAME, BENCH_BAKE, BENCH_GENERATE, BENCH_EXPORT, BENCH_RELOAD
} bench_kind;

typedef struct bench_row {
    const char *name;
    const char *group;
    bench_kind kind;
    sf_shading shading;
    int model_level;          /* 0: about 65K triangles, 1: about 259K (bakes: 1) */
    int width, height, lightmap_size;
    float translucency;       /* thesis: kernel texels; skin: x the scatter radius */
    const char *preset;       /* generations, exports, reloads: a file of --presets;
                               * NULL: each */
    int texture_size;         /* bakes: the bake's size */
    int ao_rays;              /* bakes: 0 = SF_BAKE_DEFAULT_AO_RAYS */
    thesis_figures thesis;    /* fps 0: none */
} bench_row;

/* A frame row: mode, model level, frame and lightmap size, translucency. */
#define FRAME_ROW(row_name, row_group, row_shading, level, w, h, lightmap, kernel)         \
    .name = row_name, .group = row_group, .kind = BENCH_FRAME, .shading = row_shading,     \
    .model_level = level, .width = w, .height = h, .lightmap_size = lightmap,              \
    .translucency = kernel
/* Issue 10's bakes: the head at --subdivide 2 (282,944 triangles) into
 * 2048x2048. */
#define BAKE_ROW(row_name, rays)                                                           \
    .name = row_name, .group = "bakes", .kind = BENCH_BAKE, .model_level = 1,              \
    .texture_size = 2048, .ao_rays = rays
#define GENERATE_ROW(file, size)                                                           \
    .name = "generate", .group = "generator", .kind = BENCH_GENERATE, .preset = file,      \
    .texture_size = size

static const bench_row rows[] = {
    {FRAME_ROW("table1-65k", "thesis Table 1", SF_SHADING_THESIS, 0, 1920, 1080, 2048, 17),
     .thesis = {21, 6.8, 12.1}},
    {FRAME_ROW("table1-259k", "thesis Table 1", SF_SHADING_THESIS, 1, 1920, 1080, 2048, 17),
     .thesis = {20, 9.0, 13.2}},
    {FRAME_ROW("skin-65k", "skin mode", SF_SHADING_SKIN, 0, 1920, 1080, 2048, 1)},
    {FRAME_ROW("skin-259k", "skin mode", SF_SHADING_SKIN, 1, 1920, 1080, 2048, 1)},
    {FRAME_ROW("thesis-2160p-lightmap-4096", "large", SF_SHADING_THESIS, 1, 3840, 2160, 4096,
               17)},
    {FRAME_ROW("skin-2160p-lightmap-4096", "large", SF_SHADING_SKIN, 1, 3840, 2160, 4096, 1)},
    {FRAME_ROW("radius-x1", "radius sweep", SF_SHADING_SKIN, 1, 1920, 1080, 2048, 1)},
    {FRAME_ROW("radius-x4", "radius sweep", SF_SHADING_SKIN, 1, 1920, 1080, 2048, 4)},
    {FRAME_ROW("radius-x16", "radius sweep", SF_SHADING_SKIN, 1, 1920, 1080, 2048, 16)},
    {BAKE_ROW("bake-259k-2048", 0)},
    {BAKE_ROW("bake-259k-2048-16-rays", 16)},
    {GENERATE_ROW(NULL, 2048)},
    {GENERATE_ROW(NULL, 4096)},
    {GENERATE_ROW("octopus.json", 8192)},
    {GENERATE_ROW("octopus.json", 16384)},
    /* Issue 11: export presets/octopus.json --target gltf --target unreal
     * --target unity-hdrp --size 4096, all but the encoding. */
    {.name = "export-octopus-4096", .group = "export", .kind = BENCH_EXPORT,
     .preset = "octopus.json", .texture_size = 4096},
    /* What the preview does on a save (preview/preview.c): load, generate
     * through the cache, draw; human's skin_tone drives two nodes. */
    {.name = "reload", .group = "hot reload", .kind = BENCH_RELOAD, .shading = SF_SHADING_SKIN,
     .model_level = 0, .width = 1920, .height = 1080, .lightmap_size = 2048,
     .translucency = 1, .preset = "human.json", .texture_size = 2048},
};
#define COUNT(array) (sizeof array / sizeof array[0])

typedef struct bench_options {
    bool quick;
    int frames;
    const char *json, *model, *presets, *gl;
    float unit_mm;
} bench_options;

typedef struct bench {
    const bench_options *options;
    render_options render;    /* the session's: model, scene, default skin */
    sf_session_desc session_desc; /* render's */
    sf_session session;
    sf_generator *generator;  /* the generation rows' own: the session's set stays */
    sf_mesh_baker *baker;     /* the bake rows' own: the session's maps stay */
    int subdivide[2];         /* --subdivide of model levels 0 and 1 */
    char presets[MAX_PRESETS][256];
    int preset_count;
    json_t *rows;
} bench;

static int scaled(int size, int divisor, bool quick, int least)
{
    int s = quick ? size / divisor : size;
    return s < least ? least : s;
}

/* The samples in the order measured, and their median and extremes. */
static json_t *spread_json(const double *samples, int count)
{
    json_t *json = json_object(), *list = json_array();
    double *sorted = malloc((size_t)count * sizeof sorted[0]);
    if (!sorted || !count) {
        free(sorted);
        json_decref(list);
        return json;
    }
    for (int i = 0; i < count; i++) {
        json_array_append_new(list, json_real(samples[i]));
        sorted[i] = samples[i];
    }
    sf_ms_spread spread = sf_ms_spread_of(sorted, count);
    free(sorted);
    json_object_set_new(json, "median_ms", json_real(spread.median_ms));
    json_object_set_new(json, "min_ms", json_real(spread.min_ms));
    json_object_set_new(json, "max_ms", json_real(spread.max_ms));
    json_object_set_new(json, "samples_ms", list);
    return json;
}

static json_t *timed_json(const sf_timed_frames *timed, int which)
{
    double *samples = malloc((size_t)timed->count * sizeof samples[0]);
    for (int f = 0; samples && f < timed->count; f++)
        samples[f] = sf_timed_frames_value(timed, which, f);
    json_t *json = spread_json(samples, samples ? timed->count : 0);
    free(samples);
    return json;
}

/* gpu NULL: the timer query could not be believed (sf_cli_gpu_time_known). */
static void print_row(const char *name, const char *settings, const sf_ms_spread *gpu,
                      sf_ms_spread wall, const char *beside)
{
    char gpu_text[64] = "unknown";
    if (gpu)
        snprintf(gpu_text, sizeof gpu_text, "%.3f (%.3f-%.3f)", gpu->median_ms, gpu->min_ms,
                 gpu->max_ms);
    printf("%-27s %-56s %-26s %.3f (%.3f-%.3f)%s\n", name, settings, gpu_text,
           wall.median_ms, wall.min_ms, wall.max_ms, beside);
}

/* The spread of a row's runs, the samples left in the order measured. */
static sf_ms_spread runs_spread(const double *samples, int runs)
{
    double sorted[GENERATE_RUNS];
    memcpy(sorted, samples, (size_t)runs * sizeof sorted[0]);
    return sf_ms_spread_of(sorted, runs);
}

/* A generation's or bake's GPU times, where every run's is believable; else
 * NULL and the record says why. */
static const sf_ms_spread *runs_gpu(const double *gpu_ms, const double *wall_ms, int runs,
                                    json_t *json, const char *key, sf_ms_spread *out)
{
    for (int run = 0; run < runs; run++) {
        if (!sf_cli_gpu_time_known(gpu_ms[run], wall_ms[run])) {
            json_object_set_new(json, key, json_null());
            json_object_set_new(json, "gpu_unknown",
                                json_string("the driver's timer query read next to nothing or "
                                            "more than the wall time (llvmpipe's compute)"));
            return NULL;
        }
    }
    json_object_set_new(json, key, spread_json(gpu_ms, runs));
    *out = runs_spread(gpu_ms, runs);
    return out;
}

static json_t *row_json(const char *name, const bench_row *row, json_t *settings)
{
    static const char *const kinds[] = {"frame", "bake", "generate", "export", "reload"};
    json_t *json = json_object();
    json_object_set_new(json, "name", json_string(name));
    json_object_set_new(json, "group", json_string(row->group));
    json_object_set_new(json, "kind", json_string(kinds[row->kind]));
    json_object_set_new(json, "settings", settings);
    return json;
}

/* A row that could not run: why, in the table and the record. */
static void skip_row(bench *b, const char *name, const bench_row *row, json_t *settings,
                     const sf_error *why)
{
    printf("%-27s skipped: %s\n", name, why->message);
    json_t *json = row_json(name, row, settings);
    json_object_set_new(json, "skipped", json_string(why->message));
    json_array_append_new(b->rows, json);
}

/* The frame rows' settings from the row, over the session's (its default
 * skin's) own. */
static void frame_settings(const bench *b, const bench_row *row, sf_scene *scene,
                           sf_render_settings *settings)
{
    bool quick = b->options->quick;
    *scene = b->render.scene;
    scene->width = scaled(row->width, QUICK_FRAME_DIVISOR, quick, 16);
    scene->height = scaled(row->height, QUICK_FRAME_DIVISOR, quick, 16);
    *settings = b->render.settings;
    sf_render_settings_set_shading(settings, row->shading);
    settings->skin.translucency = row->translucency;
    settings->lightmap_size =
        scaled(row->lightmap_size, QUICK_LIGHTMAP_DIVISOR, quick, SF_MIN_LIGHTMAP_SIZE);
}

static json_t *frame_settings_json(const bench *b, const sf_scene *scene,
                                   const sf_render_settings *settings)
{
    const sf_skin_parameters *skin = &settings->skin;
    json_t *json = json_object(), *radius = json_array();
    for (int c = 0; c < 3; c++)
        json_array_append_new(radius, json_real(skin->scatter_radius_mm[c]));
    json_object_set_new(json, "shading", json_string(sf_shading_name(settings->shading)));
    json_object_set_new(json, "model", json_string(scene->model));
    json_object_set_new(json, "unit_mm", json_real(scene->unit_mm));
    json_object_set_new(json, "subdivide", json_integer(scene->subdivide));
    json_object_set_new(json, "triangles", json_integer(b->session.mesh.triangle_count));
    json_object_set_new(json, "width", json_integer(scene->width));
    json_object_set_new(json, "height", json_integer(scene->height));
    json_object_set_new(json, "lightmap_size", json_integer(settings->lightmap_size));
    json_object_set_new(json, "texture_size", json_integer(b->render.texture_size));
    json_object_set_new(json, "translucency", json_real(skin->translucency));
    json_object_set_new(json, "scatter_radius_mm", radius);
    json_object_set_new(json, "ao", json_string(sf_ao_mode_name(
                                        sf_ao_mode_resolve(settings->ao, settings->shading))));
    json_object_set_new(json, "shadows", json_boolean(settings->effects.shadows));
    json_object_set_new(json, "transmission", json_boolean(settings->effects.transmission));
    json_object_set_new(json, "lights", json_integer(scene->light_count));
    json_object_set_new(json, "environment", json_string(scene->environment_file[0]
                                                             ? scene->environment_file
                                                             : "studio"));
    return json;
}

/* The session's model at the row's level. */
static bool use_level(bench *b, int level, sf_error *err)
{
    render_options *o = &b->render;
    if (o->scene.subdivide == b->subdivide[level])
        return true;
    o->scene.subdivide = b->subdivide[level];
    return sf_session_set_model(&b->session, &b->session_desc, err);
}

/* The session's model at the row's level, baked where the settings read
 * bakes (skin mode's default AO). */
static bool use_model(bench *b, int level, const sf_render_settings *settings, sf_error *err)
{
    return use_level(b, level, err) &&
           (b->session.mesh_maps || !sf_render_settings_need_bakes(settings) ||
            sf_session_bake(&b->session, &b->session_desc, err));
}

/* Each pass's median under the row, the first frame's own passes after. */
static void print_passes(const sf_timed_frames *timed, const thesis_figures *thesis)
{
    printf("    GPU ms:");
    for (int i = 0; i < timed->frames[0].pass_count; i++)
        printf(" %s %.3f", timed->frames[0].pass_names[i],
               sf_timed_frames_spread(timed, i).median_ms);
    for (int i = 0; i < timed->first.pass_count; i++)
        if (!sf_timed_frames_every_frame(timed, i))
            printf(" | first frame: %s %.3f", timed->first.pass_names[i],
                   timed->first.gpu_ms[i]);
    if (thesis->fps)
        printf(" | GTX 560: geometry pass %.1f, SSAO %.1f", thesis->geometry_pass_ms,
               thesis->ssao_ms);
    printf("\n");
}

static json_t *passes_json(const sf_timed_frames *timed, json_t **first_frame)
{
    json_t *passes = json_array();
    *first_frame = json_array();
    for (int i = 0; i < timed->frames[0].pass_count; i++) {
        json_t *pass = timed_json(timed, i);
        json_object_set_new(pass, "name", json_string(timed->frames[0].pass_names[i]));
        json_array_append_new(passes, pass);
    }
    for (int i = 0; i < timed->first.pass_count; i++)
        if (!sf_timed_frames_every_frame(timed, i))
            json_array_append_new(*first_frame,
                                  json_pack("{s:s, s:f}", "name", timed->first.pass_names[i],
                                            "gpu_ms", timed->first.gpu_ms[i]));
    return passes;
}

static void run_frame_row(bench *b, const bench_row *row)
{
    sf_scene scene;
    sf_render_settings settings;
    frame_settings(b, row, &scene, &settings);
    sf_error err = {0};
    sf_timed_frames timed = {0};
    bool ok = use_model(b, row->model_level, &settings, &err);
    scene.subdivide = b->render.scene.subdivide;
    json_t *settings_json = frame_settings_json(b, &scene, &settings);
    /* The first frame pays for the texture-space raster and the shadow
     * maps (sf_time_frames keeps its timings apart). */
    ok = ok && sf_renderer_draw(b->session.renderer, &scene, &settings, &err) &&
         sf_time_frames(b->session.renderer, &scene, &settings, b->options->frames, &timed,
                        &err);
    if (!ok) {
        sf_timed_frames_free(&timed);
        skip_row(b, row->name, row, settings_json, &err);
        return;
    }
    char described[128], beside[96] = "";
    snprintf(described, sizeof described, "%s %dx%d, %u tri, lightmap %d, %s%g%s",
             sf_shading_name(settings.shading), scene.width, scene.height,
             b->session.mesh.triangle_count, settings.lightmap_size,
             settings.shading == SF_SHADING_THESIS ? "blur " : "radius x",
             settings.skin.translucency,
             settings.shading == SF_SHADING_SKIN && settings.effects.shadows ? ", shadows" : "");
    sf_ms_spread wall = sf_timed_frames_spread(&timed, SF_TIMED_FRAME_WALL);
    json_t *json = row_json(row->name, row, settings_json), *first_frame;
    if (row->thesis.fps) {
        /* Table 1's frame against ours to glFinish: how many times faster,
         * at Table 1's size only (not --quick's). */
        double thesis_ms = 1e3 / row->thesis.fps, ratio = thesis_ms / wall.median_ms;
        bool same_size = scene.width == row->width && scene.height == row->height;
        snprintf(beside, sizeof beside, "  GTX 560 at %dx%d: %g fps = %.1f ms", row->width,
                 row->height, row->thesis.fps, thesis_ms);
        if (same_size)
            snprintf(beside + strlen(beside), sizeof beside - strlen(beside), ", %.1fx", ratio);
        json_t *thesis = json_pack("{s:s, s:f, s:f, s:f, s:f}", "gpu", "GeForce GTX 560",
                                   "fps", row->thesis.fps, "frame_ms", thesis_ms,
                                   "geometry_pass_ms", row->thesis.geometry_pass_ms,
                                   "ssao_ms", row->thesis.ssao_ms);
        json_object_set_new(thesis, "speed_up_wall", same_size ? json_real(ratio) : json_null());
        json_object_set_new(json, "thesis", thesis);
    }
    sf_ms_spread gpu = sf_timed_frames_spread(&timed, SF_TIMED_FRAME_GPU);
    print_row(row->name, described, &gpu, wall, beside);
    print_passes(&timed, &row->thesis);
    /* The passes' sum beside the frame: equal within the timestamps'
     * resolution, as the passes are consecutive (tests/test_bench.c). */
    double *sums = calloc((size_t)timed.count, sizeof sums[0]);
    for (int f = 0; sums && f < timed.count; f++)
        for (int i = 0; i < timed.frames[f].pass_count; i++)
            sums[f] += timed.frames[f].gpu_ms[i];
    json_object_set_new(json, "frame_gpu_ms", timed_json(&timed, SF_TIMED_FRAME_GPU));
    json_object_set_new(json, "passes_sum_gpu_ms", spread_json(sums, sums ? timed.count : 0));
    free(sums);
    json_object_set_new(json, "frame_wall_ms", timed_json(&timed, SF_TIMED_FRAME_WALL));
    json_object_set_new(json, "passes", passes_json(&timed, &first_frame));
    json_object_set_new(json, "first_frame_passes", first_frame);
    json_array_append_new(b->rows, json);
    sf_timed_frames_free(&timed);
}

static int generate_runs(const bench *b)
{
    return b->options->frames < GENERATE_RUNS ? b->options->frames : GENERATE_RUNS;
}

/* A bake's steps in sf_mesh_bake_stats. The GPU's are differences of
 * consecutive GL timestamps (renderer/mesh_bake.c), so they add up to its
 * gpu_ms (tests/test_bench.c); the CPU's come before them. */
typedef struct bake_step {
    const char *name;
    size_t offset;
} bake_step;
static const bake_step gpu_steps[] = {
    {"raster", offsetof(sf_mesh_bake_stats, raster_ms)},
    {"occlusion", offsetof(sf_mesh_bake_stats, occlusion_ms)},
    {"thickness", offsetof(sf_mesh_bake_stats, thickness_ms)},
    {"padding", offsetof(sf_mesh_bake_stats, padding_ms)},
};
static const bake_step cpu_steps[] = {
    {"bvh", offsetof(sf_mesh_bake_stats, bvh_ms)},
    {"curvature", offsetof(sf_mesh_bake_stats, curvature_ms)},
    {"upload", offsetof(sf_mesh_bake_stats, upload_ms)},
};

/* Each step's runs for the record, and its median printed. */
static json_t *steps_json(const bake_step *steps, size_t count,
                          const sf_mesh_bake_stats *stats, int runs)
{
    json_t *list = json_array();
    for (size_t i = 0; i < count; i++) {
        double samples[GENERATE_RUNS];
        for (int run = 0; run < runs; run++)
            samples[run] = *(const double *)((const char *)&stats[run] + steps[i].offset);
        json_t *step = spread_json(samples, runs);
        json_object_set_new(step, "name", json_string(steps[i].name));
        json_array_append_new(list, step);
        printf(" %s %.3f", steps[i].name, runs_spread(samples, runs).median_ms);
    }
    return list;
}

/* Issue 10's budgets, GPU ms, at 2048x2048 of the 282,944-triangle head:
 * the whole bake, its thickness, its curvature (docs/renderer.md, "Mesh
 * bakes"). */
enum { BAKE_BUDGET_MS = 50, THICKNESS_BUDGET_MS = 10, CURVATURE_BUDGET_MS = 10 };

/* The session's model at the row's level baked again and again, with no
 * cache folder, so every run traces (the cache would answer the second). */
static void run_bake_row(bench *b, const bench_row *row)
{
    sf_mesh_bake_desc desc = {.size = scaled(row->texture_size, QUICK_TEXTURE_DIVISOR,
                                             b->options->quick, SF_BAKE_MIN_SIZE),
                              .ao_rays = row->ao_rays};
    sf_error err = {0};
    bool ok = sf_mesh_bake_desc_resolve(&desc, &desc, &err) &&
              use_level(b, row->model_level, &err);
    const sf_scene *scene = &b->render.scene;
    json_t *settings = json_pack(
        "{s:s, s:f, s:i, s:i, s:i, s:i, s:f, s:f, s:b}", "model", scene->model, "unit_mm",
        scene->unit_mm, "subdivide", scene->subdivide, "triangles",
        b->session.mesh.triangle_count, "size", desc.size, "ao_rays", desc.ao_rays,
        "ao_distance_mm", desc.ao_distance_mm, "thickness_max_mm", desc.thickness_max_mm,
        "cache", 0);
    int runs = generate_runs(b);
    sf_mesh_bake_stats stats[GENERATE_RUNS] = {0};
    for (int run = 0; ok && run < runs; run++) {
        sf_mesh_maps maps = {0};
        ok = sf_mesh_bake(b->baker, &b->session.mesh, &desc, &maps, &stats[run], &err);
        sf_mesh_maps_release(&maps);
    }
    if (!ok) {
        skip_row(b, row->name, row, settings, &err);
        return;
    }
    double gpu_ms[GENERATE_RUNS], wall_ms[GENERATE_RUNS];
    for (int run = 0; run < runs; run++) {
        gpu_ms[run] = stats[run].gpu_ms;
        wall_ms[run] = stats[run].wall_ms;
    }
    char described[128];
    snprintf(described, sizeof described, "%u tri into %dx%d, %d rays, no cache",
             b->session.mesh.triangle_count, desc.size, desc.size, desc.ao_rays);
    json_t *json = row_json(row->name, row, settings);
    json_object_set_new(json, "bvh_nodes", json_integer(stats[0].bvh_nodes));
    sf_ms_spread gpu;
    const sf_ms_spread *known = runs_gpu(gpu_ms, wall_ms, runs, json, "gpu_ms", &gpu);
    json_object_set_new(json, "wall_ms", spread_json(wall_ms, runs));
    print_row(row->name, described, known, runs_spread(wall_ms, runs), "");
    printf("    GPU ms:");
    json_object_set_new(json, "gpu_steps", steps_json(gpu_steps, COUNT(gpu_steps), stats, runs));
    printf(" | CPU ms:");
    json_object_set_new(json, "cpu_steps", steps_json(cpu_steps, COUNT(cpu_steps), stats, runs));
    printf(" | issue 10 at 2048x2048: GPU < %d, thickness < %d, curvature < %d\n", BAKE_BUDGET_MS,
           THICKNESS_BUDGET_MS, CURVATURE_BUDGET_MS);
    json_object_set_new(json, "budget_ms",
                        json_pack("{s:i, s:i, s:i}", "gpu", BAKE_BUDGET_MS, "thickness",
                                  THICKNESS_BUDGET_MS, "curvature", CURVATURE_BUDGET_MS));
    json_array_append_new(b->rows, json);
}

/* One preset at one size, again and again from nothing: each run another
 * seed, so that no node comes from the cache, and no intermediates kept.
 * The model's bakes are not given (as `generate` without --model). */
static void run_generate_row(bench *b, const bench_row *row, const char *file)
{
    int size = scaled(row->texture_size, QUICK_TEXTURE_DIVISOR, b->options->quick,
                      SF_MIN_TEXTURE_SIZE);
    char path[512], name[96], preset_name[64];
    snprintf(path, sizeof path, "%s/%s", b->options->presets, file);
    snprintf(preset_name, sizeof preset_name, "%.*s", (int)(strcspn(file, ".")), file);
    snprintf(name, sizeof name, "generate-%s-%d", preset_name, row->texture_size);
    json_t *settings = json_pack("{s:s, s:i, s:b}", "preset", path, "size", size,
                                 "model_bakes", 0);
    sf_error err = {0};
    sf_preset *preset = sf_preset_load(path, &err);
    int runs = generate_runs(b);
    double gpu_ms[GENERATE_RUNS], wall_ms[GENERATE_RUNS];
    sf_generate_stats stats = {0};
    sf_texture_set set;
    sf_texture_set_defaults(&set);
    bool ok = preset != NULL;
    for (int run = 0; ok && run < runs; run++) {
        sf_generate_desc desc = {.size = size, .seed = sf_preset_seed(preset) + 1 + (uint32_t)run,
                                 .cache_mib = -1};
        double start = sf_seconds_now();
        ok = sf_generator_run(b->generator, preset, &desc, &set, &stats, &err);
        sf_gl_finish();
        wall_ms[run] = (sf_seconds_now() - start) * 1e3;
        gpu_ms[run] = stats.gpu_ms;
    }
    sf_preset_free(preset);
    if (!ok) {
        skip_row(b, name, row, settings, &err);
        return;
    }
    char described[128];
    snprintf(described, sizeof described, "%s %dx%d, %d nodes", preset_name, size, size,
             stats.nodes);
    json_t *json = row_json(name, row, settings);
    json_object_set_new(json, "nodes", json_integer(stats.nodes));
    json_object_set_new(json, "passes_run", json_integer(stats.passes_run));
    sf_ms_spread gpu;
    const sf_ms_spread *known = runs_gpu(gpu_ms, wall_ms, runs, json, "gpu_ms", &gpu);
    json_object_set_new(json, "wall_ms", spread_json(wall_ms, runs));
    print_row(name, described, known, runs_spread(wall_ms, runs), "");
    json_array_append_new(b->rows, json);
}

/* Issue 11's export: its targets, and its budget for all but the encoding. */
static const char *const export_targets[] = {"gltf", "unreal", "unity-hdrp"};
enum { EXPORT_BUDGET_MS = 100 };

typedef struct export_runs {
    sf_exporter *exporter;
    sf_mesh charts;           /* the creature's UVs: export without --model */
    sf_preset *preset;
    const sf_export_target *targets[COUNT(export_targets)];
    double generate_gpu_ms[GENERATE_RUNS], generate_ms[GENERATE_RUNS], pad_ms[GENERATE_RUNS],
        pack_ms[GENERATE_RUNS], sum_ms[GENERATE_RUNS];
} export_runs;

/* What a target packs: its files, and the maps its writer embeds (the
 * glTF's). Without a model's bakes the glTF writer leaves its thickness
 * map out, which this packs anyway: a little over, never under. */
static int target_file_count(const sf_export_target *target)
{
    return sf_export_file_count(target->files) + sf_export_file_count(target->embedded);
}

/* What `skinforge export` does for one set (cli/command_export.c) up to
 * the encoding: generate at another seed (so that no node comes from the
 * generator's cache), pad (sf_export_prepare), pack every file of every
 * target, read back; the exporter's stats time pad and pack to the bytes
 * on the CPU. Nothing is encoded or written. */
static bool export_run(bench *b, export_runs *e, const char *path, int size, int run,
                       sf_error *err)
{
    sf_texture_set set;
    sf_texture_set_defaults(&set);
    sf_generate_stats generated = {0};
    uint32_t seed = sf_preset_seed(e->preset) + 1 + (uint32_t)run;
    double start = sf_seconds_now();
    sf_generate_desc generate = {.size = size, .seed = seed};
    bool ok = sf_generator_run(b->generator, e->preset, &generate, &set, &generated, err);
    sf_gl_finish();
    e->generate_ms[run] = (sf_seconds_now() - start) * 1e3;
    e->generate_gpu_ms[run] = generated.gpu_ms;
    sf_export_desc desc = {.textures = &set, .mesh = &e->charts,
                           .name = sf_preset_name(e->preset), .preset = path, .seed = seed};
    sf_export_context *context = ok ? sf_export_prepare(e->exporter, &desc, err) : NULL;
    ok = context != NULL;
    for (size_t t = 0; ok && t < COUNT(export_targets); t++) {
        /* The pixels are the exporter's, valid until its next pack. */
        const sf_export_target *target = e->targets[t];
        sf_image images[SF_EXPORT_MAX_FILES];
        int files = sf_export_file_count(target->files),
            embedded = sf_export_file_count(target->embedded);
        ok = (!files || sf_export_pack(context, target->files, files, target->normal, images,
                                       err)) &&
             (!embedded || sf_export_pack(context, target->embedded, embedded, target->normal,
                                          images, err));
    }
    if (ok) {
        sf_export_stats stats = sf_export_stats_of(context);
        e->pad_ms[run] = stats.pad_ms;
        e->pack_ms[run] = stats.pack_ms;
        e->sum_ms[run] = e->generate_ms[run] + stats.pad_ms + stats.pack_ms;
    }
    sf_export_context_free(context);
    return ok;
}

static void run_export_row(bench *b, const bench_row *row)
{
    int size = scaled(row->texture_size, QUICK_TEXTURE_DIVISOR, b->options->quick,
                      SF_MIN_TEXTURE_SIZE);
    char path[512];
    snprintf(path, sizeof path, "%s/%s", b->options->presets, row->preset);
    json_t *settings = json_pack("{s:s, s:i, s:s, s:b}", "preset", path, "size", size,
                                 "charts", "creature", "model_bakes", 0);
    json_t *targets = json_array();
    json_object_set_new(settings, "targets", targets);
    export_runs e = {0};
    sf_error err = {0};
    bool ok = true;
    int files = 0;
    for (size_t t = 0; ok && t < COUNT(export_targets); t++) {
        ok = (e.targets[t] = sf_export_target_find(export_targets[t])) ||
             sf_error_set(&err, "export target '%s' is not in the registry", export_targets[t]);
        if (ok) {
            files += target_file_count(e.targets[t]);
            json_array_append_new(targets, json_pack("{s:s, s:i}", "name", export_targets[t],
                                                     "files", target_file_count(e.targets[t])));
        }
    }
    ok = ok && (e.preset = sf_preset_load(path, &err)) &&
         sf_mesh_open(&(sf_mesh_load_desc){.path = "creature"}, &e.charts, &err) &&
         (e.exporter = sf_exporter_create(b->session.colour, &err));
    int runs = generate_runs(b);
    for (int run = 0; ok && run < runs; run++)
        ok = export_run(b, &e, path, size, run, &err);
    sf_exporter_destroy(e.exporter);
    sf_mesh_free(&e.charts);
    sf_preset_free(e.preset);
    if (!ok) {
        skip_row(b, row->name, row, settings, &err);
        return;
    }
    char described[128];
    snprintf(described, sizeof described, "%dx%d, gltf unreal unity-hdrp: %d files packed",
             size, size, files);
    json_t *json = row_json(row->name, row, settings);
    sf_ms_spread gpu;
    const sf_ms_spread *known =
        runs_gpu(e.generate_gpu_ms, e.generate_ms, runs, json, "generate_gpu_ms", &gpu);
    json_object_set_new(json, "generate_wall_ms", spread_json(e.generate_ms, runs));
    json_object_set_new(json, "pad_ms", spread_json(e.pad_ms, runs));
    json_object_set_new(json, "pack_ms", spread_json(e.pack_ms, runs));
    json_object_set_new(json, "sum_ms", spread_json(e.sum_ms, runs));
    json_object_set_new(json, "budget_ms", json_integer(EXPORT_BUDGET_MS));
    print_row(row->name, described, known, runs_spread(e.sum_ms, runs),
              "  (GPU: the generation's; wall: generate + pad + pack)");
    printf("    wall ms: generate %.3f, bake 0 (no model), pad %.3f, pack %.3f: %.3f | issue "
           "11: < %d, encoding not run\n",
           runs_spread(e.generate_ms, runs).median_ms, runs_spread(e.pad_ms, runs).median_ms,
           runs_spread(e.pack_ms, runs).median_ms, runs_spread(e.sum_ms, runs).median_ms,
           EXPORT_BUDGET_MS);
    json_array_append_new(b->rows, json);
}

/* A copy of the preset in a folder of its own under $TMPDIR, which the
 * reload rewrites: the shipped file is never touched. */
static bool copy_preset(const char *from, char *folder, size_t folder_size, char *to,
                        size_t to_size, sf_error *err)
{
    const char *tmp = getenv("TMPDIR");
    snprintf(folder, folder_size, "%s/skinforge-bench-XXXXXX", tmp && tmp[0] ? tmp : "/tmp");
    if (!mkdtemp(folder))
        return sf_error_set(err, "%s: cannot make a temporary folder", folder);
    snprintf(to, to_size, "%s/%s", folder, strrchr(from, '/') ? strrchr(from, '/') + 1 : from);
    char *text = NULL;
    size_t length = 0;
    bool ok = sf_file_read(from, &text, &length, err) &&
              sf_file_write_atomic(to, text, length, err);
    free(text);
    return ok;
}

/* From a saved edit to the next finished frame, as the preview reloads
 * (preview/preview.c): load the file, generate through the session's
 * generator and its cache (only what the edit changes runs), draw, wait
 * for the GPU. Each run moves the preset's first named parameter by a tenth
 * of its range and saves the copy (sf_preset_save: only that value's text
 * changes) before the clock starts. */
static bool reload_runs(bench *b, const bench_row *row, const char *copy, int size,
                        json_t *settings_json, double *reload_ms, double *generate_gpu_ms,
                        sf_generate_stats *stats, sf_error *err)
{
    sf_session *s = &b->session;
    sf_scene scene;
    sf_render_settings settings;
    frame_settings(b, row, &scene, &settings);
    sf_preset *preset = sf_preset_load(copy, err);
    sf_generate_desc desc;
    bool ok = preset && use_model(b, row->model_level, &settings, err) &&
              sf_session_generate_desc(s, &b->session_desc, preset, size, &desc, err) &&
              sf_generator_run(s->generator, preset, &desc, &s->set, stats, err) &&
              sf_renderer_draw(s->renderer, &scene, &settings, err);
    if (ok && !sf_preset_parameter_count(preset))
        ok = sf_error_set(err, "%s: no named parameter to edit", copy);
    scene.subdivide = b->render.scene.subdivide;
    json_t *frame = frame_settings_json(b, &scene, &settings);
    json_object_update(settings_json, frame);
    json_decref(frame);
    json_object_set_new(settings_json, "texture_size", json_integer(size));
    sf_preset_parameter_info edited = {0};
    char edited_name[64] = "";
    if (ok) {
        /* The name outlives the preset it came from: each run loads another. */
        edited = sf_preset_parameter_at(preset, 0);
        snprintf(edited_name, sizeof edited_name, "%s", edited.name);
        edited.name = edited_name;
        json_object_set_new(settings_json, "edit", json_string(edited.name));
    }
    for (int run = 0; ok && run < generate_runs(b); run++) {
        /* Even runs move it, odd ones move it back. */
        float step = 0.1f * (edited.max - edited.min);
        if (edited.value + step > edited.max)
            step = -step;
        float value = run % 2 ? edited.value : edited.value + step;
        sf_preset *fresh = NULL;
        ok = sf_preset_set_parameter(preset, edited.name, value, err) &&
             sf_preset_save(preset, NULL, err);
        double start = sf_seconds_now();
        ok = ok && (fresh = sf_preset_load(copy, err)) &&
             sf_session_generate_desc(s, &b->session_desc, fresh, size, &desc, err) &&
             sf_generator_run(s->generator, fresh, &desc, &s->set, stats, err);
        if (ok) {
            sf_session_lay_maps(s, &b->session_desc);
            sf_render_settings_apply_texture_set(&settings, &s->set);
            ok = sf_renderer_draw(s->renderer, &scene, &settings, err);
            sf_gl_finish();
        }
        reload_ms[run] = (sf_seconds_now() - start) * 1e3;
        generate_gpu_ms[run] = stats->gpu_ms;
        sf_preset_free(preset);
        preset = fresh;
    }
    sf_preset_free(preset);
    return ok;
}

static void run_reload_row(bench *b, const bench_row *row)
{
    int size = scaled(row->texture_size, QUICK_TEXTURE_DIVISOR, b->options->quick,
                      SF_MIN_TEXTURE_SIZE);
    char from[512], folder[512], copy[1024];
    snprintf(from, sizeof from, "%s/%s", b->options->presets, row->preset);
    json_t *settings = json_pack("{s:s, s:i}", "preset", from, "texture_size", size);
    sf_error err = {0};
    double reload_ms[GENERATE_RUNS], generate_gpu_ms[GENERATE_RUNS];
    sf_generate_stats stats = {0};
    folder[0] = copy[0] = '\0';
    bool ok = copy_preset(from, folder, sizeof folder, copy, sizeof copy, &err) &&
              reload_runs(b, row, copy, size, settings, reload_ms, generate_gpu_ms, &stats,
                          &err);
    if (copy[0])
        unlink(copy);
    if (folder[0])
        rmdir(folder);
    if (!ok) {
        skip_row(b, row->name, row, settings, &err);
        return;
    }
    int runs = generate_runs(b);
    char described[128];
    snprintf(described, sizeof described, "%s %dx%d edit: %d of %d nodes ran",
             json_string_value(json_object_get(settings, "edit")), size, size,
             stats.passes_run, stats.nodes);
    json_t *json = row_json(row->name, row, settings);
    json_object_set_new(json, "nodes", json_integer(stats.nodes));
    json_object_set_new(json, "passes_run", json_integer(stats.passes_run));
    sf_ms_spread gpu;
    const sf_ms_spread *known =
        runs_gpu(generate_gpu_ms, reload_ms, runs, json, "generate_gpu_ms", &gpu);
    json_object_set_new(json, "reload_wall_ms", spread_json(reload_ms, runs));
    print_row(row->name, described, known, runs_spread(reload_ms, runs),
              "  (GPU: the generation's)");
    json_array_append_new(b->rows, json);
}

static int compare_names(const void *a, const void *b)
{
    return strcmp(a, b);
}

/* Every preset file of the folder but the schema, in name order. An empty
 * or missing folder gives none: the generation rows then say so. */
static void find_presets(bench *b)
{
    DIR *folder = opendir(b->options->presets);
    struct dirent *entry;
    while (folder && (entry = readdir(folder)) && b->preset_count < MAX_PRESETS) {
        size_t length = strlen(entry->d_name);
        if (length > 5 && length < sizeof b->presets[0] &&
            strcmp(entry->d_name + length - 5, ".json") == 0 &&
            strcmp(entry->d_name, "schema.json") != 0)
            memcpy(b->presets[b->preset_count++], entry->d_name, length + 1);
    }
    if (folder)
        closedir(folder);
    qsort(b->presets, (size_t)b->preset_count, sizeof b->presets[0], compare_names);
}

static void run_row(bench *b, const bench_row *row)
{
    if (row->kind == BENCH_FRAME) {
        run_frame_row(b, row);
    } else if (row->kind == BENCH_BAKE) {
        run_bake_row(b, row);
    } else if (row->kind == BENCH_EXPORT) {
        run_export_row(b, row);
    } else if (row->kind == BENCH_RELOAD) {
        run_reload_row(b, row);
    } else if (row->preset) {
        run_generate_row(b, row, row->preset);
    } else if (!b->preset_count) {
        sf_error err;
        char name[64];
        snprintf(name, sizeof name, "generate-%d", row->texture_size);
        sf_error_set(&err, "%s: no preset files (give --presets DIR)", b->options->presets);
        skip_row(b, name, row, json_object(), &err);
    } else {
        for (int i = 0; i < b->preset_count; i++)
            run_generate_row(b, row, b->presets[i]);
    }
    fflush(stdout);
}

/* What the record says of the machine: the GL strings, backend, limits. */
static json_t *machine_json(const bench *b)
{
    sf_gpu_limits limits = sf_gpu_limits_query();
    sf_gl_info info = sf_gl_info_query();
    json_t *gl = json_pack("{s:s, s:s, s:s, s:s, s:s, s:s, s:i}",
                           "backend", sf_gl_context_backend(b->session.context),
                           "context", sf_gl_context_description(b->session.context),
                           "vendor", info.vendor, "renderer", info.renderer,
                           "version", info.version, "glsl", info.glsl,
                           "max_texture_size", limits.max_texture_size);
    json_object_set_new(gl, "free_memory_mib", limits.free_bytes < 0
                                                   ? json_null()
                                                   : json_real(limits.free_bytes / 1048576.0));
    json_object_set_new(gl, "free_memory_source",
                        json_string(limits.free_source ? limits.free_source : ""));
    return gl;
}

static bool write_record(const bench *b, json_t *machine, sf_error *err)
{
    const bench_options *o = b->options;
    json_t *model = json_pack("{s:s, s:f, s:[i, i]}", "path", b->render.scene.model,
                              "unit_mm", b->render.scene.unit_mm, "subdivide",
                              b->subdivide[0], b->subdivide[1]);
    /* By file identity, so "./x", an absolute path or a link to the shared
     * scan all read true; a copy of it elsewhere reads false. */
    json_object_set_new(model, "shared_head",
                        json_boolean(sf_file_same(b->render.scene.model, head_path)));
    /* GL_TIMESTAMP counts nanoseconds: each pass is the difference of two,
     * so the passes of a frame add up to it within that. */
    json_t *record = json_pack("{s:{s:s}, s:O, s:b, s:i, s:i, s:o, s:f, s:O}",
                               "skinforge", "version", sf_version(), "gl", machine,
                               "quick", o->quick, "frames", o->frames, "generate_runs",
                               generate_runs(b), "model", model, "timer_resolution_ms", 1e-6,
                               "rows", b->rows);
    char *text = record ? json_dumps(record, JSON_INDENT(2) | JSON_PRESERVE_ORDER) : NULL;
    json_decref(record);
    if (!text)
        return sf_error_set(err, "%s: out of memory", o->json);
    bool ok = sf_file_make_parent_folders(o->json, err) &&
              sf_file_write_atomic(o->json, text, strlen(text), err);
    free(text);
    return ok;
}

/* The model and its two levels: the head at --subdivide 1 and 2 (70,736
 * and 282,944 triangles: Table 1's 65K and 259K), a built-in model (its
 * own size: the creature has 98,240) at 0 and 1. */
static void choose_model(bench *b, const bench_options *o)
{
    sf_scene *scene = &b->render.scene;
    const char *model = o->model;
    if (!model && access(head_path, R_OK) == 0) {
        model = head_path;
        scene->unit_mm = HEAD_UNIT_MM;
    } else if (!model) {
        model = "creature";
        printf("note: %s is absent (bench runs from the repository root, beside ../shared): "
               "the creature stands in for the head\n", head_path);
    }
    snprintf(scene->model, sizeof scene->model, "%s", model);
    if (o->unit_mm > 0)
        scene->unit_mm = o->unit_mm;
    int base = sf_mesh_is_builtin_name(model) ? 0 : 1;
    b->subdivide[0] = base;
    b->subdivide[1] = base + 1;
    scene->subdivide = base;
}

static bool run_bench(const bench_options *o, sf_error *err)
{
    bench b = {.options = o};
    render_options *r = &b.render;
    sf_render_options_defaults(r);
    choose_model(&b, o);
    char *model_flag[] = {"--model", r->scene.model};
    r->gl = o->gl;
    if (o->quick) {
        /* Bakes of a few rays at the smallest size: llvmpipe bakes the
         * subdivided head's 282,944 triangles in about a second so. */
        r->bake.size = SF_BAKE_MIN_SIZE;
        r->bake.ao_rays = 4;
    }
    bool ok = sf_render_options_take_default_skin(r, 2, model_flag, err);
    r->texture_size = scaled(DEFAULT_SKIN_TEXTURE_SIZE, QUICK_TEXTURE_DIVISOR, o->quick,
                             SF_MIN_TEXTURE_SIZE);
    b.session_desc = sf_render_options_session(r);
    ok = ok && sf_session_open(&b.session, &b.session_desc, err);
    if (!ok) {
        sf_render_options_free(r);
        return false;
    }
    ok = (b.generator = sf_generator_create(b.session.colour, err)) &&
         (b.baker = sf_mesh_baker_create(err));
    b.rows = json_array();
    find_presets(&b);
    json_t *machine = machine_json(&b);
    printf("skinforge %s bench%s: %s | %s | %s: %s | median (min-max) of %d frames, %d "
           "runs\n", sf_version(), o->quick ? " --quick" : "",
           json_string_value(json_object_get(machine, "renderer")),
           json_string_value(json_object_get(machine, "version")),
           sf_gl_context_backend(b.session.context),
           sf_gl_context_description(b.session.context), o->frames, generate_runs(&b));
    printf("%-27s %-56s %-26s %s\n", "row", "settings", "GPU ms", "wall ms");
    for (size_t i = 0; ok && i < COUNT(rows); i++)
        run_row(&b, &rows[i]);
    ok = ok && (!o->json || write_record(&b, machine, err));
    if (ok && o->json)
        printf("wrote %s\n", o->json);
    json_decref(machine);
    json_decref(b.rows);
    sf_mesh_baker_destroy(b.baker);
    sf_generator_destroy(b.generator);
    sf_session_close(&b.session);
    sf_render_options_free(r);
    return ok;
}

int sf_command_bench(int argc, char **argv)
{
    sf_args args = {argc, argv, 0, "bench"};
    sf_error err = {0};
    bench_options o = {.presets = "presets"};
    const char *value = NULL;
    bool ok = true, frames_given = false;
    while (ok && args.next < argc) {
        if (sf_args_flag(&args, "--help", NULL, &ok, &err)) {
            fputs(usage, stdout);
            return 0;
        } else if (sf_args_flag(&args, "--quick", NULL, &ok, &err)) {
            o.quick = true;
        } else if (sf_args_flag(&args, "--frames", &value, &ok, &err)) {
            ok = ok && sf_parse_int("--frames", value, 1, MAX_FRAMES, &o.frames, &err);
            frames_given = true;
        } else if (sf_args_flag(&args, "--unit-mm", &value, &ok, &err)) {
            ok = ok && sf_parse_float("--unit-mm", value, &sf_scene_unit_mm, &o.unit_mm, &err);
        } else if (sf_args_flag(&args, "--json", &o.json, &ok, &err) ||
                   sf_args_flag(&args, "--model", &o.model, &ok, &err) ||
                   sf_args_flag(&args, "--presets", &o.presets, &ok, &err)) {
        } else if (sf_args_flag(&args, "--gl", &o.gl, &ok, &err)) {
            ok = ok && sf_gl_preference_check(o.gl, &err);
        } else {
            ok = sf_error_set(&err, "bench: unknown option '%s' (see skinforge bench --help)",
                              argv[args.next]);
        }
    }
    if (!frames_given)
        o.frames = o.quick ? QUICK_FRAMES : DEFAULT_FRAMES;
    if (!ok || !run_bench(&o, &err))
        return sf_cli_fail(&err);
    return 0;
}
