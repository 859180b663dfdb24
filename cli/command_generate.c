/* skinforge generate: a preset to a texture set on disk (the files:
 * sf_texture_set_write in platform/sf_texture_set.h). */
#include "cli.h"
#include "render_session.h"
#include "sf_generator.h"
#include "sf_gl.h"

#include <stdio.h>
#include <string.h>

static const char usage[] =
    "usage: skinforge generate PRESET --out DIR [--size N] [--seed S] [--exr]\n"
    "                          [--preset-parameter NAME=X ...] [--gl LIST]\n"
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
    "  --gl LIST      GL backend preference\n";

enum { MAX_PRESET_PARAMETERS = 16 };

static bool generate(const char *preset_path, const char *out, int size, uint32_t seed,
                     bool exr, const char *gl, const char *const *parameters,
                     int parameter_count, sf_error *err)
{
    sf_preset *preset = sf_preset_load(preset_path, err);
    if (!preset)
        return false;
    for (int i = 0; i < parameter_count; i++) {
        char name[64];
        float value;
        char tail;
        bool parsed = sscanf(parameters[i], "%63[^=]=%f%c", name, &value, &tail) == 2;
        if (!parsed)
            sf_error_set(err, "--preset-parameter: expected NAME=NUMBER, got '%s'",
                         parameters[i]);
        if (!parsed || !sf_preset_set_parameter(preset, name, value, err)) {
            sf_preset_free(preset);
            return false;
        }
    }
    sf_colour_config *colour = sf_colour_config_load(err);
    sf_gl_context *context = NULL;
    sf_generator *generator = NULL;
    bool ok = colour &&
              (context = sf_gl_context_create(&(sf_gl_context_desc){.preference = gl}, err)) &&
              (generator = sf_generator_create(colour, err));
    sf_texture_set set;
    sf_texture_set_defaults(&set);
    sf_generate_stats stats = {0};
    sf_generate_desc desc = {.size = size, .seed = seed};
    double start = sf_cli_seconds_now();
    int final_size = size ? size : sf_preset_resolution(preset);
    /* Sets of 1024 and up take a second or more (mostly the file writes). */
    if (ok && final_size >= 1024) {
        printf("generating %s at %dx%d...\n", sf_preset_name(preset), final_size, final_size);
        fflush(stdout);
    }
    ok = ok && sf_generator_run(generator, preset, &desc, &set, &stats, err);
    /* The GPU time comes from a timer query, which llvmpipe does not keep
     * reliably; the wall time to glFinish is the measure there. */
    if (ok)
        glFinish();
    double generated = sf_cli_seconds_now();
    sf_texture_set_write_desc write = {
        .folder = out, .exr = exr, .preset = sf_preset_name(preset),
        .seed = seed ? seed : sf_preset_seed(preset)};
    ok = ok && sf_texture_set_write(&set, colour, &write, err);
    double generate_ms = (generated - start) * 1e3;
    char gpu[64] = "GPU time unknown (the driver's timer query is not usable)";
    /* A GPU time longer than the wall time around it is no measurement
     * (OSMesa's llvmpipe reports timestamps there). */
    if (stats.gpu_ms > 0 && stats.gpu_ms <= generate_ms)
        snprintf(gpu, sizeof gpu, "%.2f ms GPU (timer query)", stats.gpu_ms);
    if (ok)
        printf("generated %s at %dx%d: %d nodes, %d passes, %s, %.0f ms to generate, "
               "%.0f ms with the files -> %s\n",
               sf_preset_name(preset), final_size, final_size, stats.nodes, stats.passes_run,
               gpu, generate_ms, (sf_cli_seconds_now() - start) * 1e3, out);
    sf_generator_destroy(generator);
    sf_gl_context_destroy(context);
    sf_colour_config_free(colour);
    sf_preset_free(preset);
    return ok;
}

int sf_command_generate(int argc, char **argv)
{
    sf_args args = {argc, argv, 0, "generate"};
    sf_error err = {{0}};
    const char *preset = NULL, *out = NULL, *gl = NULL, *value = NULL;
    const char *parameters[MAX_PRESET_PARAMETERS];
    int parameter_count = 0;
    int size = 0, seed = 0;
    bool exr = false, ok = true;
    while (ok && args.next < argc) {
        if (sf_args_flag(&args, "--help", NULL, &ok, &err)) {
            fputs(usage, stdout);
            return 0;
        } else if (sf_args_flag(&args, "--out", &out, &ok, &err)) {
        } else if (sf_args_flag(&args, "--gl", &gl, &ok, &err)) {
        } else if (sf_args_flag(&args, "--preset-parameter", &value, &ok, &err)) {
            if (ok && parameter_count == MAX_PRESET_PARAMETERS)
                ok = sf_error_set(&err, "--preset-parameter: at most %d", MAX_PRESET_PARAMETERS);
            else if (ok)
                parameters[parameter_count++] = value;
        } else if (sf_args_flag(&args, "--exr", NULL, &ok, &err)) {
            exr = true;
        } else if (sf_args_flag(&args, "--size", &value, &ok, &err)) {
            ok = ok && sf_parse_int("--size", value, SF_MIN_TEXTURE_SIZE, SF_MAX_TEXTURE_SIZE,
                                    &size, &err);
        } else if (sf_args_flag(&args, "--seed", &value, &ok, &err)) {
            ok = ok && sf_parse_int("--seed", value, 1, 2147483647, &seed, &err);
        } else if (argv[args.next][0] != '-' && !preset) {
            preset = argv[args.next++];
        } else {
            ok = sf_error_set(&err, "generate: unknown option '%s' (see skinforge generate "
                              "--help)", argv[args.next]);
        }
    }
    if (ok && (!preset || !out))
        ok = sf_error_set(&err, "generate: expected a PRESET file and --out DIR (see "
                          "skinforge generate --help)");
    if (!ok || !generate(preset, out, size, (uint32_t)seed, exr, gl, parameters,
                         parameter_count, &err))
        return sf_cli_fail(&err);
    return 0;
}
