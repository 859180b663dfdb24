/* skinforge preview: the live authoring window (preview/). Takes the render
 * options (scene, maps, skin, renderer) plus its own. */
#include "cli.h"
#include "sf_file.h"
#include "sf_preview.h"

#include <stdio.h>
#include <string.h>
#include <unistd.h>

static const char usage_intro[] =
    "usage: skinforge preview [PRESET] [--script FILE] [--no-vsync] [options]\n"
    "\n"
    "Opens a window on the model with the skin the preset generates, and a\n"
    "panel for every skin parameter, effect, SSAO setting, the preset's own\n"
    "parameters and node values, the buffer shown, lights and camera. Saving\n"
    "the preset file in an editor regenerates the skin; an error shows in the\n"
    "panel and the last good skin stays. F1 or ? lists the keys and mouse\n"
    "(docs/preview.md).\n"
    "\n"
    "  --script FILE             run timed actions (docs/preview.md): replay a\n"
    "                            session, screenshots, benchmarks; with a headless\n"
    "                            --gl (egl, osmesa) the same frame loop runs offscreen\n"
    "  --no-vsync                draw as fast as the machine can\n"
    "  --gl-debug                a debug GL context: every GL error is counted\n"
    "                            (scripts' \"report\") and fails the session\n"
    "  --size WxH                the 3D view's size (default 1280x720); the\n"
    "                            window adds the panel at its left (Tab hides it)\n"
    "  --gl LIST                 default glfw (a window)\n"
    "\n";

int sf_command_preview(int argc, char **argv)
{
    render_options options;
    sf_render_options_defaults(&options);
    sf_preview_desc desc = {.options = &options};
    sf_error err = {0};
    sf_args args = {argc, argv, 0, "preview"};
    bool preset_given = argc > 0 && argv[0][0] != '-';
    bool ok = preset_given || sf_render_options_take_default_skin(&options, argc, argv, &err);
    while (ok && args.next < argc) {
        const char *arg = argv[args.next];
        if (sf_args_flag(&args, "--help", NULL, &ok, &err)) {
            fputs(usage_intro, stdout);
            fputs(sf_render_options_usage, stdout);
            sf_render_options_free(&options);
            return 0;
        }
        if (sf_args_flag(&args, "--script", &desc.script, &ok, &err))
            continue;
        if (sf_args_flag(&args, "--no-vsync", NULL, &ok, &err)) {
            desc.no_vsync = true;
            continue;
        }
        if (sf_args_flag(&args, "--gl-debug", NULL, &ok, &err)) {
            desc.gl_debug = true;
            continue;
        }
        if (arg[0] != '-' && args.next == 0) {
            /* The preset the window watches. One that does not load yet
             * opens anyway, its error in the panel, to be fixed and saved. */
            desc.preset_path = arg;
            args.next++;
            int fd = sf_file_open_input(arg, SF_INPUT_TEXT, NULL, &err);
            if (fd < 0) {
                ok = false;
                continue;
            }
            close(fd);
            sf_preset *preset = sf_preset_load(arg, &desc.preset_error);
            if (preset)
                sf_render_options_take_preset(&options, preset);
            continue;
        }
        ok = sf_render_options_parse(&args, &options, &err);
    }
    /* A preset that does not load yet opens the window anyway (its error
     * in the panel) and is generated once fixed. */
    options.own_presets = desc.preset_path != NULL;
    ok = ok && sf_render_options_check(&options, "preview", &err);
    ok = ok && sf_preview_run(&desc, &err);
    sf_render_options_free(&options);
    return ok ? 0 : sf_cli_fail(&err);
}
