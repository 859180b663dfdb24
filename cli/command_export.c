/* skinforge export: presets to the files other engines take
 * (include/skinforge/sf_export.h; docs/export.md). Every target of one set (a preset
 * and a seed) reuses one generation; each set is written whole or not at
 * all, all its targets' folders together, and sets are independent of
 * each other (a batch spreads over machines as one job per set). */
#include "sf_session.h"
#include "render_options.h"
#include "sf_export.h"
#include "sf_generator.h"
#include "sf_gl_context.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const char usage_head[] =
    "usage: skinforge export PRESET... --target T [--target T ...] --out DIR\n"
    "                        [--size N] [--seed S | --seeds A-B,C,...] [--exr-layers]\n"
    "                        [--no-mesh]\n"
    "                        [--preset-parameter NAME=X ...] [--gl LIST]\n"
    "                        [--model M [--subdivide N] [--no-fit] [--unit-mm N]\n"
    "                         [--bake-size N] [--ao-distance MM] [--ao-rays N]\n"
    "                         [--thickness-max MM]]\n"
    "\n"
    "Generates each preset on the GPU once per seed and writes it for each target\n"
    "into DIR/TARGET/ (one preset, one seed) or DIR/PRESET/seed-S/TARGET/ (a batch),\n"
    "every map padded past its UV charts (docs/export.md says what each file is).\n"
    "Targets:\n";
static const char usage_tail[] =
    "\n"
    "  --out DIR        the folder (created)\n"
    "  --size N         texels per side (default: the preset's resolution)\n"
    "  --seed S         random seed (default: the preset's)\n"
    "  --seeds LIST     a batch: seeds as ranges and numbers, e.g. 1-100 or 3,7,9-12\n"
    "  --exr-layers     maps: also layers.exr, every channel a named layer\n"
    "  --no-mesh        gltf: the material alone, NAME.gltf with its PNGs beside it,\n"
    "                   instead of NAME.glb with the model and view.html\n"
    "  --preset-parameter NAME=X\n"
    "                   set one of the preset's parameters (each preset must have it)\n"
    "  --model M        the model whose UVs give the charts the padding grows from\n"
    "                   (default creature) and whose AO and thickness are baked (at a\n"
    "                   quarter of the size, at most 1024; kept in the bake cache);\n"
    "                   without one, AO and thickness are 1. The model and bake flags\n"
    "                   are render's (see skinforge render --help)\n"
    "  --gl LIST        GL backend preference\n";

enum { MAX_PRESETS = 64, MAX_TARGETS = 16, MAX_SEEDS = 100000 };

typedef struct export_options {
    const char *presets[MAX_PRESETS];
    int preset_count;
    const sf_export_target *targets[MAX_TARGETS];
    int target_count;
    const char *out, *gl, *seeds;
    bool exr_layers, no_mesh;
    sf_generate_flags flags;   /* model path NULL: the creature's charts, no bakes */
} export_options;

/* "1-100" or "3,7,9-12" into seeds (malloc'd). */
static bool parse_seeds(const char *text, uint32_t **seeds, int *count, sf_error *err)
{
    *seeds = NULL;
    *count = 0;
    for (const char *at = text; *at;) {
        char *end;
        long first = strtol(at, &end, 10), last = first;
        if (end != at && *end == '-') {
            const char *second = end + 1;
            last = strtol(second, &end, 10);
            if (end == second)
                last = -1;
        }
        if (end == at || first < 1 || last < first || first > 2147483647 ||
            last > 2147483647 || (*end && *end != ',') || *count + (last - first + 1) > MAX_SEEDS) {
            free(*seeds);
            *seeds = NULL;
            return sf_error_set(err, "--seeds: expected numbers and ranges from 1, such as 1-100 "
                                "or 3,7,9-12 (at most %d seeds), got '%s'", MAX_SEEDS, text);
        }
        uint32_t *grown = realloc(*seeds, sizeof **seeds * (size_t)(*count + last - first + 1));
        if (!grown) {
            free(*seeds);
            *seeds = NULL;
            return sf_error_set(err, "--seeds: out of memory");
        }
        *seeds = grown;
        for (long s = first; s <= last; s++)
            (*seeds)[(*count)++] = (uint32_t)s;
        at = *end ? end + 1 : end;
    }
    return *count > 0 || sf_error_set(err, "--seeds: expected at least one seed");
}

/* What every set shares: the context, the generator (its cache), the
 * model, its bakes and the exporter. */
typedef struct export_session {
    const export_options *o;
    sf_colour_config *colour;
    sf_gl_context *context;
    sf_generator *generator;
    sf_exporter *exporter;
    sf_mesh mesh;
    sf_model_bakes bakes;
    bool batch;
    double bake_ms;
} export_session;

/* One preset at one seed, every target, whole or not at all
 * (sf_export_write). */
static bool export_set(export_session *s, sf_preset *preset, uint32_t seed, const char *preset_path,
                       char *summary, size_t summary_size, sf_error *err)
{
    const export_options *o = s->o;
    char folder[4096];
    if (s->batch)
        snprintf(folder, sizeof folder, "%s/%s/seed-%u", o->out, sf_preset_name(preset),
                 seed ? seed : sf_preset_seed(preset));
    else
        snprintf(folder, sizeof folder, "%s", o->out);
    /* Before the generation, so that a --out that cannot be made fails at
     * once rather than after the GPU's work. */
    bool ok = sf_export_check_folders(o->targets, o->target_count, folder, err);
    double start = sf_seconds_now();
    sf_texture_set set;
    sf_texture_set_defaults(&set);
    bool reads_bakes = o->flags.model.path && sf_preset_uses_mesh_maps(preset);
    sf_generate_desc desc = {.size = o->flags.size, .seed = seed,
                             .mesh_maps = reads_bakes ? &s->bakes.maps : NULL};
    ok = ok && sf_generator_run(s->generator, preset, &desc, &set, NULL, err);
    if (ok)
        sf_gl_finish();
    double generated = sf_seconds_now();
    sf_export_desc export = {
        .textures = &set, .mesh = &s->mesh, .bakes = o->flags.model.path ? &s->bakes.maps : NULL,
        .name = sf_preset_name(preset), .preset = preset_path, .model = o->flags.model.path,
        .seed = seed ? seed : sf_preset_seed(preset), .exr_layers = o->exr_layers,
        .no_mesh = o->no_mesh};
    sf_export_stats e = {0};
    ok = ok && sf_export_write(s->exporter, &export, o->targets, o->target_count, folder, &e, err);
    int size = o->flags.size ? o->flags.size : sf_preset_resolution(preset);
    if (ok)
        snprintf(summary, summary_size,
                 "%s seed %u at %dx%d: generate %.0f ms, bake %.0f ms, pad %.0f ms, pack %.0f "
                 "ms, encode %.0f ms -> %s",
                 sf_preset_name(preset), export.seed, size, size, (generated - start) * 1e3,
                 s->bake_ms, e.pad_ms, e.pack_ms, e.encode_ms, folder);
    s->bake_ms = 0;  /* once per run: later sets read the same bakes */
    return ok;
}

static bool run_export(const export_options *o, sf_error *err)
{
    uint32_t single = (uint32_t)o->flags.seed, *seeds = &single;
    int seed_count = 1;
    if (o->seeds && !parse_seeds(o->seeds, &seeds, &seed_count, err))
        return false;
    export_session s = {.o = o, .batch = o->preset_count > 1 || o->seeds};
    /* Every preset is read and checked before any GL work. */
    sf_preset *presets[MAX_PRESETS] = {0};
    bool ok = true;
    for (int p = 0; ok && p < o->preset_count; p++)
        ok = (presets[p] = sf_preset_load(o->presets[p], err)) &&
             sf_cli_set_preset_parameters(presets[p], o->flags.parameters, o->flags.parameter_count, err);
    sf_mesh_load_desc charts = o->flags.model.path ? o->flags.model : (sf_mesh_load_desc){.path = "creature"};
    ok = ok && sf_mesh_open(&charts, &s.mesh, err) && (s.colour = sf_colour_config_load(err)) &&
         (s.context = sf_gl_context_create(&(sf_gl_context_desc){.preference = o->gl}, err)) &&
         (s.generator = sf_generator_create(s.colour, err)) &&
         (s.exporter = sf_exporter_create(s.colour, err));
    int size = o->flags.size ? o->flags.size : ok ? sf_preset_resolution(presets[0]) : 0;
    if (ok && o->flags.model.path) {
        double start = sf_seconds_now();
        sf_mesh_bake_desc bake = o->flags.bake;
        bake.size = sf_model_bakes_size(&o->flags.bake, size);
        ok = sf_model_bakes_update(&s.bakes, &s.mesh, &bake, err);
        s.bake_ms = (sf_seconds_now() - start) * 1e3;
    }
    int total = o->preset_count * seed_count, done = 0;
    double batch_start = sf_seconds_now();
    for (int p = 0; ok && p < o->preset_count; p++)
        for (int i = 0; ok && i < seed_count; i++) {
            char summary[8192];
            double start = sf_seconds_now();
            ok = export_set(&s, presets[p], seeds[i], o->presets[p], summary, sizeof summary,
                            err);
            done++;
            double now = sf_seconds_now();
            if (ok && s.batch)
                printf("[%d/%d] %s; %.1f s this set, %d left (about %.0f s)\n", done, total,
                       summary, now - start, total - done,
                       (now - batch_start) / done * (total - done));
            else if (ok)
                printf("exported %s\n", summary);
            fflush(stdout);
        }
    if (ok && s.batch)
        printf("exported %d sets in %.1f s -> %s\n", total, sf_seconds_now() - batch_start,
               o->out);
    if (seeds != &single)
        free(seeds);
    sf_model_bakes_release(&s.bakes);
    sf_exporter_destroy(s.exporter);
    sf_generator_destroy(s.generator);
    sf_gl_context_destroy(s.context);
    sf_colour_config_free(s.colour);
    sf_mesh_free(&s.mesh);
    for (int p = 0; p < o->preset_count; p++)
        sf_preset_free(presets[p]);
    return ok;
}

static void print_usage(void)
{
    fputs(usage_head, stdout);
    for (int i = 0; i < sf_export_target_count(); i++)
        printf("  %-12s %s\n", sf_export_target_at(i)->name, sf_export_target_at(i)->summary);
    fputs(usage_tail, stdout);
}

int sf_command_export(int argc, char **argv)
{
    sf_args args = {argc, argv, 0, "export"};
    sf_error err = {0};
    export_options o = {0};
    const char *value = NULL;
    bool ok = true;
    while (ok && args.next < argc) {
        if (sf_args_flag(&args, "--help", NULL, &ok, &err)) {
            print_usage();
            return 0;
        } else if (sf_args_flag(&args, "--out", &o.out, &ok, &err)) {
        } else if (sf_args_flag(&args, "--gl", &o.gl, &ok, &err)) {
        } else if (sf_args_flag(&args, "--target", &value, &ok, &err)) {
            const sf_export_target *target = ok ? sf_export_target_find(value) : NULL;
            char names[512];
            sf_export_target_names(names, sizeof names);
            if (ok && !target)
                ok = sf_error_set(&err, "--target: unknown target '%s' (expected %s)", value,
                                  names);
            else if (ok && o.target_count == MAX_TARGETS)
                ok = sf_error_set(&err, "--target: at most %d", MAX_TARGETS);
            for (int t = 0; ok && t < o.target_count; t++)
                if (o.targets[t] == target)
                    ok = sf_error_set(&err, "--target: '%s' given twice", value);
            if (ok)
                o.targets[o.target_count++] = target;
        } else if (sf_args_flag(&args, "--exr-layers", NULL, &ok, &err)) {
            o.exr_layers = true;
        } else if (sf_args_flag(&args, "--no-mesh", NULL, &ok, &err)) {
            o.no_mesh = true;
        } else if (sf_args_flag(&args, "--seeds", &o.seeds, &ok, &err)) {
        } else if (sf_generate_flag(&args, &o.flags, &ok, &err)) {
        } else if (argv[args.next][0] != '-') {
            if (o.preset_count == MAX_PRESETS)
                ok = sf_error_set(&err, "export: at most %d presets", MAX_PRESETS);
            else
                o.presets[o.preset_count++] = argv[args.next++];
        } else {
            ok = sf_error_set(&err, "export: unknown option '%s' (see skinforge export --help)",
                              argv[args.next]);
        }
    }
    if (ok && (!o.preset_count || !o.target_count || !o.out))
        ok = sf_error_set(&err, "export: expected a PRESET file, --target T and --out DIR (see "
                          "skinforge export --help)");
    if (ok && o.flags.seed && o.seeds)
        ok = sf_error_set(&err, "export: --seed and --seeds: give one of them");
    bool layers_for_maps = !o.exr_layers, no_mesh_for_gltf = !o.no_mesh;
    for (int t = 0; t < o.target_count; t++) {
        layers_for_maps = layers_for_maps || strcmp(o.targets[t]->name, "maps") == 0;
        no_mesh_for_gltf = no_mesh_for_gltf || strcmp(o.targets[t]->name, "gltf") == 0;
    }
    if (ok && !layers_for_maps)
        ok = sf_error_set(&err, "export: --exr-layers is for --target maps");
    if (ok && !no_mesh_for_gltf)
        ok = sf_error_set(&err, "export: --no-mesh is for --target gltf");
    ok = ok && sf_generate_flags_check("export", &o.flags, &err);
    if (!ok || !run_export(&o, &err))
        return sf_cli_fail(&err);
    return 0;
}
