/* skinforge generate: a preset to a texture set on disk. Colour maps as
 * PNG in sRGB, data maps as 16-bit PNG (or float EXR), and a JSON sidecar
 * that says what each file is. The files are written to temporary names
 * and renamed together at the end, so a failure leaves no partial set. */
#include "cli.h"
#include "render_session.h"
#include "sf_file.h"
#include "sf_generator.h"
#include "sf_gl.h"

#include <jansson.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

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

/* Reads a channel's texture, rows top-down, in the file's encoding. */
static bool read_channel(const sf_colour_config *colour, GLuint texture, sf_channel channel,
                         int size, sf_image *out, sf_error *err)
{
    int channels = channel == SF_CHANNEL_ALBEDO || channel == SF_CHANNEL_NORMAL ? 3 : 1;
    sf_image rgba = {0};
    if (!sf_image_alloc(&rgba, size, size, 4, SF_PIXEL_FLOAT, err))
        return false;
    glGetTextureImage(texture, 0, GL_RGBA, GL_FLOAT, (GLsizei)sf_image_size_bytes(&rgba),
                      rgba.pixels);
    sf_image_flip_rows(&rgba);
    bool ok = sf_image_alloc(out, size, size, channels, SF_PIXEL_FLOAT, err);
    const float *from = rgba.pixels;
    float *to = out->pixels;
    for (size_t i = 0; ok && i < (size_t)size * size; i++)
        for (int c = 0; c < channels; c++)
            to[i * channels + c] = from[i * 4 + c];
    sf_image_free(&rgba);
    /* Albedo files are sRGB-encoded, as painted textures are. */
    if (ok && channel == SF_CHANNEL_ALBEDO)
        ok = sf_colour_from_scene_linear(colour, NULL, out, err);
    return ok;
}

typedef struct written_file {
    char temporary[4096], final[4096];
} written_file;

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
    written_file files[SF_CHANNEL_COUNT + 1];
    int file_count = 0;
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
    json_t *sidecar = json_object(), *channels = json_object();
    for (int c = 0; ok && c < SF_CHANNEL_COUNT; c++) {
        if (!set.textures[c])
            continue;
        bool data_exr = exr && c != SF_CHANNEL_ALBEDO;
        char name[64];
        snprintf(name, sizeof name, "%s.%s", sf_channel_name(c), data_exr ? "exr" : "png");
        written_file *file = &files[file_count];
        sf_file_join(out, name, file->final, sizeof file->final);
        sf_image image = {0};
        sf_image_write_desc write = {
            .file_type = c == SF_CHANNEL_ALBEDO ? SF_PIXEL_U8
                         : data_exr             ? SF_PIXEL_FLOAT
                                                : SF_PIXEL_U16};
        ok = read_channel(colour, set.textures[c], c, final_size, &image, err) &&
             sf_make_parent_folders(file->final, err) &&
             sf_file_temp_path(file->final, file->temporary, sizeof file->temporary, err) &&
             sf_image_write(file->temporary, &image, &write, err);
        sf_image_free(&image);
        if (!ok)
            break;
        file_count++;
        static const char *const meanings[SF_CHANNEL_COUNT] = {
            [SF_CHANNEL_ALBEDO] = "diffuse colour (reflectance)",
            [SF_CHANNEL_HEIGHT] = "bump height, 0..1, in units of 1/128 of the UV square",
            [SF_CHANNEL_NORMAL] = "tangent-space normal, n * 0.5 + 0.5, OpenGL (+Y up)",
            [SF_CHANNEL_REFLECTIVITY] = "scales the environment reflection (Skin_refl)",
            [SF_CHANNEL_SPECULAR] = "scales the specular highlight (Skin_spec)",
        };
        json_object_set_new(channels, sf_channel_name(c),
                            json_pack("{s:s, s:s, s:s}", "file", name, "meaning", meanings[c],
                                      "colour_space",
                                      c == SF_CHANNEL_ALBEDO ? "sRGB - Texture" : "Raw (data)"));
    }
    if (ok) {
        json_object_set_new(sidecar, "preset", json_string(sf_preset_name(preset)));
        json_object_set_new(sidecar, "seed",
                            json_integer(seed ? seed : sf_preset_seed(preset)));
        json_object_set_new(sidecar, "size", json_integer(final_size));
        json_object_set_new(sidecar, "uv_origin", json_string("bottom-left (OpenGL)"));
        json_object_set_new(sidecar, "normal_convention", json_string("OpenGL, +Y up"));
        json_object_set_new(sidecar, "height_units", json_string("1/128 of the UV square"));
        json_object_set_new(sidecar, "channels", channels);
        channels = NULL;
        char *text = json_dumps(sidecar, JSON_INDENT(2) | JSON_PRESERVE_ORDER);
        written_file *file = &files[file_count];
        sf_file_join(out, "textures.json", file->final, sizeof file->final);
        ok = text && sf_file_temp_path(file->final, file->temporary, sizeof file->temporary,
                                       err);
        FILE *stream = ok ? fopen(file->temporary, "wb") : NULL;
        ok = stream && fputs(text, stream) >= 0 && fputc('\n', stream) != EOF;
        if (stream && fclose(stream) != 0)
            ok = false;
        if (!ok && !err->message[0])
            sf_error_set(err, "%s: cannot write", file->final);
        free(text);
        if (ok)
            file_count++;
    }
    json_decref(channels);
    json_decref(sidecar);
    /* Rename every file now, or remove every temporary (a rename that fails
     * part-way leaves the earlier files renamed, each of them whole). */
    for (int i = 0; i < file_count; i++)
        if (!ok)
            sf_file_discard(files[i].temporary);
        else
            ok = sf_file_commit(files[i].temporary, files[i].final, err);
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
            ok = ok && sf_parse_int("--size", value, 16, 16384, &size, &err);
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
