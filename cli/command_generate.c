/* skinforge generate: a preset to a texture set on disk (the files:
 * sf_texture_set_write in include/skinforge/sf_texture_set.h). */
#include "sf_session.h"
#include "render_options.h"
#include "sf_generator.h"
#include "sf_gl_context.h"

#include <stdio.h>
#include <string.h>

static const char usage[] =
    "usage: skinforge generate PRESET --out DIR [--size N] [--seed S] [--exr]\n"
    "                          [--preset-parameter NAME=X ...] [--gl LIST]\n"
    "                          [--model M [--subdivide N] [--no-fit] [--unit-mm N]\n"
    "                           [--bake-size N] [--ao-distance MM] [--ao-rays N]\n"
    "                           [--thickness-max MM]]\n"
    "\n"
    "Evaluates the preset's node graph on the GPU and writes its texture set:\n"
    "  albedo.png        colour, sRGB-encoded 8-bit (authored in sRGB, linear inside)\n"
    "  height.png        bump height, 16-bit grey (or .exr, float, with --exr)\n"
    "  normal.png        tangent-space normal, 16-bit RGB (OpenGL, +Y up)\n"
    "  reflectivity.png  environment reflection scale, 16-bit grey\n"
    "  specular.png      highlight scale, 16-bit grey\n"
    "  textures.json     what each file is: preset, seed, size, colour spaces\n"
    "Only the channels the preset's outputs name are written.\n"
    "\n"
    "  --out DIR      the folder (created)\n"
    "  --size N       texels per side (default: the preset's resolution)\n"
    "  --seed S       random seed (default: the preset's)\n"
    "  --exr          data maps as float EXR instead of 16-bit PNG\n"
    "  --preset-parameter NAME=X\n"
    "                 set one of the preset's parameters (e.g. skin_tone=0.8)\n"
    "  --model M      the model whose bakes (AO, thickness, curvature) the preset's\n"
    "                 mesh_* nodes read, baked at a quarter of the set's size (at\n"
    "                 most 1024); without one they read as an open, thick, flat\n"
    "                 surface. The model and bake flags are render's (see skinforge\n"
    "                 render --help)\n"
    "  --gl LIST      GL backend preference\n";

typedef struct generate_options {
    const char *preset, *out, *gl;
    bool exr;
    sf_generate_flags flags;
} generate_options;

static bool generate(const generate_options *o, sf_error *err)
{
    sf_preset *preset = sf_preset_load(o->preset, err);
    if (!preset ||
        !sf_cli_set_preset_parameters(preset, o->flags.parameters, o->flags.parameter_count, err)) {
        sf_preset_free(preset);
        return false;
    }
    /* The model is read before any GL work, and only when the preset
     * reads its bakes. */
    bool bakes_model = o->flags.model.path && sf_preset_uses_mesh_maps(preset);
    sf_mesh mesh = {0};
    bool ok = !bakes_model || sf_mesh_open(&o->flags.model, &mesh, err);
    sf_colour_config *colour = ok ? sf_colour_config_load(err) : NULL;
    sf_gl_context *context = NULL;
    sf_generator *generator = NULL;
    ok = colour &&
         (context = sf_gl_context_create(&(sf_gl_context_desc){.preference = o->gl}, err)) &&
         (generator = sf_generator_create(colour, err));
    sf_texture_set set;
    sf_texture_set_defaults(&set);
    sf_generate_stats stats = {0};
    double start = sf_seconds_now();
    int final_size = o->flags.size ? o->flags.size : sf_preset_resolution(preset);
    /* Sets of 1024 and up take a second or more (mostly the file writes). */
    if (ok && final_size >= 1024) {
        printf("generating %s at %dx%d...\n", sf_preset_name(preset), final_size, final_size);
        fflush(stdout);
    }
    sf_model_bakes bakes = {0};
    sf_mesh_bake_desc bake = o->flags.bake;
    bake.size = sf_model_bakes_size(&o->flags.bake, final_size);
    ok = ok && (!bakes_model || sf_model_bakes_update(&bakes, &mesh, &bake, err));
    double baked = sf_seconds_now();
    sf_generate_desc desc = {.size = o->flags.size, .seed = (uint32_t)o->flags.seed,
                             .mesh_maps = bakes_model ? &bakes.maps : NULL};
    ok = ok && sf_generator_run(generator, preset, &desc, &set, &stats, err);
    /* The GPU time comes from a timer query, which llvmpipe does not keep
     * reliably; the wall time to glFinish is the measure there. */
    if (ok)
        sf_gl_finish();
    double generated = sf_seconds_now();
    sf_texture_set_write_desc write = {
        .folder = o->out, .exr = o->exr, .preset = sf_preset_name(preset),
        .seed = o->flags.seed ? (uint32_t)o->flags.seed : sf_preset_seed(preset),
        .model = bakes_model ? o->flags.model.path : NULL};
    ok = ok && sf_texture_set_write(&set, colour, &write, err);
    double generate_ms = (generated - baked) * 1e3;
    char gpu[64], model[4200] = "";
    sf_cli_gpu_time(stats.gpu_ms, generate_ms, gpu, sizeof gpu);
    if (bakes_model)
        snprintf(model, sizeof model, ", %s baked in %.0f ms", o->flags.model.path,
                 (baked - start) * 1e3);
    /* After the write, so a failure is still one line. */
    if (ok && stats.note[0])
        printf("note: %s; give --model M to bake one\n", stats.note);
    if (ok && o->flags.model.path && !bakes_model)
        printf("note: %s reads no model bakes (no mesh_* node): --model %s is not used\n",
               sf_preset_name(preset), o->flags.model.path);
    if (ok)
        printf("generated %s at %dx%d: %d nodes, %d passes, %s, %.0f ms to generate%s, "
               "%.0f ms with the files -> %s\n",
               sf_preset_name(preset), final_size, final_size, stats.nodes, stats.passes_run,
               gpu, generate_ms, model, (sf_seconds_now() - start) * 1e3, o->out);
    sf_model_bakes_release(&bakes);
    sf_generator_destroy(generator);
    sf_gl_context_destroy(context);
    sf_colour_config_free(colour);
    sf_mesh_free(&mesh);
    sf_preset_free(preset);
    return ok;
}

int sf_command_generate(int argc, char **argv)
{
    sf_args args = {argc, argv, 0, "generate"};
    sf_error err = {0};
    generate_options o = {0};
    bool ok = true;
    while (ok && args.next < argc) {
        if (sf_args_flag(&args, "--help", NULL, &ok, &err)) {
            fputs(usage, stdout);
            return 0;
        } else if (sf_args_flag(&args, "--out", &o.out, &ok, &err)) {
        } else if (sf_args_flag(&args, "--gl", &o.gl, &ok, &err)) {
        } else if (sf_args_flag(&args, "--exr", NULL, &ok, &err)) {
            o.exr = true;
        } else if (sf_generate_flag(&args, &o.flags, &ok, &err)) {
        } else if (argv[args.next][0] != '-' && !o.preset) {
            o.preset = argv[args.next++];
        } else {
            ok = sf_error_set(&err, "generate: unknown option '%s' (see skinforge generate "
                              "--help)", argv[args.next]);
        }
    }
    if (ok && (!o.preset || !o.out))
        ok = sf_error_set(&err, "generate: expected a PRESET file and --out DIR (see "
                          "skinforge generate --help)");
    /* Flags that say how to load or bake a model, with no model to apply
     * them to, would be ignored. */
    ok = ok && sf_generate_flags_check("generate", &o.flags, &err);
    if (!ok || !generate(&o, &err))
        return sf_cli_fail(&err);
    return 0;
}
