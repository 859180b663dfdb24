/* skinforge bench --quick --json on the test machine's GL (llvmpipe in CI):
 * every row of the matrix present and run, positive medians, each frame's
 * passes and each bake's GPU steps adding up to its GPU time within the
 * timer's resolution, the export's split adding up to its sum, and the
 * radius sweep's rows (their presence, not their speed: llvmpipe's times
 * say nothing of a GPU's). */
#include "sf_file.h"
#include "sf_mesh_bake.h"
#include "test_util.h"

#include <dirent.h>
#include <jansson.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

static char output[1 << 16];

static const char *const frame_rows[] = {
    "table1-65k", "table1-259k", "skin-65k", "skin-259k", "thesis-2160p-lightmap-4096",
    "skin-2160p-lightmap-4096", "radius-x1", "radius-x4", "radius-x16",
};

static json_t *find_row(json_t *rows, const char *name)
{
    size_t i;
    json_t *row;
    json_array_foreach(rows, i, row)
        if (strcmp(json_string_value(json_object_get(row, "name")), name) == 0)
            return row;
    return NULL;
}

static double median(json_t *spread)
{
    return json_number_value(json_object_get(spread, "median_ms"));
}

/* The timed parts of a whole (a frame's passes, a bake's steps; each with
 * its name and samples): every median positive, and in each of the
 * whole's samples the parts adding up to it within the timer's resolution
 * (they are differences of consecutive GL timestamps). whole NULL: the
 * medians only. */
static void check_parts(json_t *parts, json_t *whole, double resolution_ms, const char *name)
{
    size_t p;
    json_t *part;
    json_array_foreach(parts, p, part)
        CHECK_MSG(median(part) > 0, "%s: %s median %g ms", name,
                  json_string_value(json_object_get(part, "name")), median(part));
    json_t *samples = json_object_get(whole, "samples_ms");
    double tolerance = resolution_ms * (double)(json_array_size(parts) + 1);
    for (size_t i = 0; i < json_array_size(samples); i++) {
        double sum = 0;
        json_array_foreach(parts, p, part)
            sum += json_number_value(json_array_get(json_object_get(part, "samples_ms"), i));
        double total = json_number_value(json_array_get(samples, i));
        CHECK_MSG(sum - total <= tolerance && total - sum <= tolerance,
                  "%s sample %zu: the parts add up to %.9f ms, the whole is %.9f ms", name, i,
                  sum, total);
    }
}

/* Positive medians; the passes of every frame add up to its GPU time and
 * to the recorded sum. */
static void check_frame_row(json_t *row, const char *name, double resolution_ms)
{
    json_t *frame = json_object_get(row, "frame_gpu_ms");
    json_t *passes = json_object_get(row, "passes");
    CHECK_MSG(median(frame) > 0 && median(json_object_get(row, "frame_wall_ms")) > 0,
              "%s: frame medians %g ms GPU, %g ms wall", name, median(frame),
              median(json_object_get(row, "frame_wall_ms")));
    CHECK_MSG(json_array_size(passes) >= 4, "%s: %zu passes", name, json_array_size(passes));
    json_t *samples = json_object_get(frame, "samples_ms");
    CHECK_MSG(json_array_size(samples) == 3, "%s: %zu frames, expected --quick's 3", name,
              json_array_size(samples));
    json_t *sums = json_object_get(row, "passes_sum_gpu_ms");
    CHECK_MSG(json_array_size(json_object_get(sums, "samples_ms")) == json_array_size(samples),
              "%s: passes_sum_gpu_ms", name);
    check_parts(passes, frame, resolution_ms, name);
    check_parts(passes, sums, resolution_ms, name);
}

/* A bake of the 259K level, every run traced (no cache): positive medians
 * and each run's GPU steps adding up to its GPU time (the steps are
 * differences of consecutive GL timestamps, renderer/mesh_bake.c). */
static void check_bake_row(json_t *row, const char *name, int rays, json_int_t triangles,
                           double resolution_ms)
{
    json_t *settings = json_object_get(row, "settings");
    CHECK_MSG(json_integer_value(json_object_get(settings, "ao_rays")) == rays &&
                  json_integer_value(json_object_get(settings, "triangles")) == triangles &&
                  json_is_false(json_object_get(settings, "cache")),
              "%s: %lld rays, %lld triangles (table1-259k's: %lld)", name,
              (long long)json_integer_value(json_object_get(settings, "ao_rays")),
              (long long)json_integer_value(json_object_get(settings, "triangles")),
              (long long)triangles);
    /* A hierarchy built: traced, not read from a cache. */
    CHECK_MSG(json_integer_value(json_object_get(row, "bvh_nodes")) > 0, "%s: no BVH built",
              name);
    json_t *gpu = json_object_get(row, "gpu_ms");
    CHECK_MSG(median(gpu) > 0 && median(json_object_get(row, "wall_ms")) > 0,
              "%s: medians %g ms GPU, %g ms wall", name, median(gpu),
              median(json_object_get(row, "wall_ms")));
    json_t *steps = json_object_get(row, "gpu_steps");
    json_t *cpu_steps = json_object_get(row, "cpu_steps");
    CHECK_MSG(json_array_size(steps) == 4 && json_array_size(cpu_steps) == 3,
              "%s: %zu GPU steps, %zu CPU steps", name, json_array_size(steps),
              json_array_size(cpu_steps));
    json_t *samples = json_object_get(gpu, "samples_ms");
    CHECK_MSG(json_array_size(samples) == 3, "%s: %zu runs, expected --quick's 3", name,
              json_array_size(samples));
    check_parts(steps, gpu, resolution_ms, name);
    check_parts(cpu_steps, NULL, resolution_ms, name);
}

/* The export short of encoding: positive medians, and each run's sum the
 * generation's, padding's and packing's wall times. */
static void check_export_row(json_t *row)
{
    static const char *const parts[] = {"generate_wall_ms", "pad_ms", "pack_ms"};
    json_t *sums = json_object_get(json_object_get(row, "sum_ms"), "samples_ms");
    CHECK_MSG(json_array_size(sums) == 3, "export: %zu runs, expected --quick's 3",
              json_array_size(sums));
    for (int p = 0; p < 3; p++)
        CHECK_MSG(median(json_object_get(row, parts[p])) > 0, "export: %s median %g", parts[p],
                  median(json_object_get(row, parts[p])));
    for (size_t run = 0; run < json_array_size(sums); run++) {
        double sum = 0;
        for (int p = 0; p < 3; p++)
            sum += json_number_value(
                json_array_get(json_object_get(json_object_get(row, parts[p]), "samples_ms"), run));
        double recorded = json_number_value(json_array_get(sums, run));
        CHECK_MSG(recorded - sum <= 1e-9 && sum - recorded <= 1e-9,
                  "export run %zu: sum_ms %.9f, its parts %.9f", run, recorded, sum);
    }
    CHECK(json_integer_value(json_object_get(row, "budget_ms")) == 100);
    /* Issue 11's three targets, each packing something: the glTF its
     * embedded maps (base colour, ORM, normal, thickness), Unreal its 3
     * files, HDRP its 4. */
    json_t *targets = json_object_get(json_object_get(row, "settings"), "targets");
    CHECK_MSG(json_array_size(targets) == 3, "export: %zu targets", json_array_size(targets));
    json_int_t files = 0;
    size_t t;
    json_t *target;
    json_array_foreach(targets, t, target) {
        json_int_t packed = json_integer_value(json_object_get(target, "files"));
        CHECK_MSG(packed > 0, "export: target %zu packs %lld files", t, (long long)packed);
        files += packed;
    }
    CHECK_MSG(files == 11, "export: %lld files packed (expected 4 + 3 + 4)", (long long)files);
}

int main(void)
{
    const char *dir = sf_test_tmpdir("bench");
    char head[4096], json_path[4096], arguments[12288], model[4200];
    snprintf(head, sizeof head, "%s/head/LeePerrySmith.glb", SKINFORGE_SHARED_ASSETS);
    /* The head where the shared assets are, else the creature (bench says
     * so itself when it picks the model). */
    if (access(head, R_OK) == 0)
        snprintf(model, sizeof model, "--model '%s' --unit-mm 50", head);
    else
        snprintf(model, sizeof model, "--model creature");
    snprintf(json_path, sizeof json_path, "%s/record/bench.json", dir);
    snprintf(arguments, sizeof arguments, "bench --quick --json '%s' %s --presets '%s/presets'",
             json_path, model, SKINFORGE_SOURCE_DIR);
    time_t start = time(NULL);
    int status = sf_test_run_cli(arguments, output, sizeof output);
    printf("bench --quick: %ld s\n%s", (long)(time(NULL) - start), output);
    CHECK_MSG(status == 0, "'%s' exited %d", arguments, status);
    json_error_t error;
    json_t *record = json_load_file(json_path, 0, &error);
    CHECK_MSG(record != NULL, "%s: %s", json_path, error.text);
    if (!record)
        return sf_test_finish("test_bench");

    json_t *gl = json_object_get(record, "gl");
    CHECK(json_string_value(json_object_get(gl, "renderer")) != NULL);
    CHECK(json_string_value(json_object_get(gl, "version")) != NULL);
    CHECK(json_string_value(json_object_get(gl, "backend")) != NULL);
    CHECK(json_string_value(json_object_get(json_object_get(record, "skinforge"), "version")));
    CHECK(json_is_true(json_object_get(record, "quick")));
    /* shared_head: whether the model is the very file bench's default
     * names (../shared/... from the folder it runs in, which is this
     * test's), whatever the path it was given by. */
    bool is_shared = sf_file_same(head, "../shared/assets/head/LeePerrySmith.glb");
    CHECK(json_boolean_value(json_object_get(json_object_get(record, "model"), "shared_head")) ==
          is_shared);
    double resolution_ms = json_number_value(json_object_get(record, "timer_resolution_ms"));
    CHECK(resolution_ms > 0 && resolution_ms < 0.01);
    json_t *rows = json_object_get(record, "rows");

    /* No row skipped: at --quick's sizes everything fits anywhere. */
    size_t i;
    json_t *row;
    json_array_foreach(rows, i, row)
        CHECK_MSG(!json_object_get(row, "skipped"), "%s skipped: %s",
                  json_string_value(json_object_get(row, "name")),
                  json_string_value(json_object_get(row, "skipped")));

    for (size_t r = 0; r < sizeof frame_rows / sizeof frame_rows[0]; r++) {
        row = find_row(rows, frame_rows[r]);
        CHECK_MSG(row != NULL, "row %s missing", frame_rows[r]);
        if (row && !json_object_get(row, "skipped"))
            check_frame_row(row, frame_rows[r], resolution_ms);
    }
    /* Table 1's own numbers beside ours; the sweep at x1, x4 and x16. */
    json_t *thesis = json_object_get(find_row(rows, "table1-259k"), "thesis");
    CHECK(json_number_value(json_object_get(thesis, "fps")) == 20);
    const char *sweep[] = {"radius-x1", "radius-x4", "radius-x16"};
    const double scales[] = {1, 4, 16};
    for (int s = 0; s < 3; s++) {
        json_t *settings = json_object_get(find_row(rows, sweep[s]), "settings");
        CHECK_MSG(json_number_value(json_object_get(settings, "translucency")) == scales[s],
                  "%s: translucency %g", sweep[s],
                  json_number_value(json_object_get(settings, "translucency")));
    }

    /* The bakes at table1-259k's level, default and 16 rays; the export. */
    json_int_t triangles = json_integer_value(
        json_object_get(json_object_get(find_row(rows, "table1-259k"), "settings"), "triangles"));
    const char *bakes[] = {"bake-259k-2048", "bake-259k-2048-16-rays"};
    const int rays[] = {SF_BAKE_DEFAULT_AO_RAYS, 16};
    for (int b = 0; b < 2; b++) {
        row = find_row(rows, bakes[b]);
        CHECK_MSG(row != NULL, "row %s missing", bakes[b]);
        if (row && !json_object_get(row, "skipped"))
            check_bake_row(row, bakes[b], rays[b], triangles, resolution_ms);
    }
    row = find_row(rows, "export-octopus-4096");
    CHECK_MSG(row != NULL, "row export-octopus-4096 missing");
    if (row && !json_object_get(row, "skipped"))
        check_export_row(row);

    /* Every shipped preset at both sizes, generated whole each time; the
     * octopus's large sizes. */
    char presets[4096], name[512];
    snprintf(presets, sizeof presets, "%s/presets", SKINFORGE_SOURCE_DIR);
    DIR *folder = opendir(presets);
    CHECK(folder != NULL);
    struct dirent *entry;
    int preset_count = 0;
    while (folder && (entry = readdir(folder))) {
        size_t length = strlen(entry->d_name);
        if (length <= 5 || strcmp(entry->d_name + length - 5, ".json") != 0 ||
            strcmp(entry->d_name, "schema.json") == 0)
            continue;
        preset_count++;
        for (int size = 2048; size <= 4096; size *= 2) {
            snprintf(name, sizeof name, "generate-%.*s-%d", (int)(length - 5), entry->d_name,
                     size);
            row = find_row(rows, name);
            CHECK_MSG(row != NULL, "row %s missing", name);
            json_int_t nodes = json_integer_value(json_object_get(row, "nodes"));
            CHECK_MSG(nodes > 0 && json_integer_value(json_object_get(row, "passes_run")) == nodes,
                      "%s: %lld nodes, %lld passes", name, (long long)nodes,
                      (long long)json_integer_value(json_object_get(row, "passes_run")));
            CHECK_MSG(median(json_object_get(row, "wall_ms")) > 0, "%s: wall median", name);
        }
    }
    if (folder)
        closedir(folder);
    CHECK(preset_count >= 7);
    CHECK(find_row(rows, "generate-octopus-8192") != NULL);
    CHECK(find_row(rows, "generate-octopus-16384") != NULL);

    /* The reload: a saved edit reran part of the graph, not all of it. */
    row = find_row(rows, "reload");
    CHECK_MSG(row != NULL, "row reload missing");
    CHECK(median(json_object_get(row, "reload_wall_ms")) > 0);
    json_int_t ran = json_integer_value(json_object_get(row, "passes_run"));
    CHECK_MSG(ran > 0 && ran < json_integer_value(json_object_get(row, "nodes")),
              "reload: %lld passes of %lld nodes", (long long)ran,
              (long long)json_integer_value(json_object_get(row, "nodes")));
    json_decref(record);

    /* The options' errors are one line each. */
    status = sf_test_run_cli("bench --frames 0", output, sizeof output);
    CHECK_MSG(status == 1 && strstr(output, "--frames: expected an integer in [1, 1000]"),
              "bench --frames 0: %d, %s", status, output);
    status = sf_test_run_cli("bench --fast", output, sizeof output);
    CHECK_MSG(status == 1 && strstr(output, "bench: unknown option '--fast'"),
              "bench --fast: %d, %s", status, output);
    return sf_test_finish("test_bench");
}
