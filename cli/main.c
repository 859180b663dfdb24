/* skinforge: procedural skin materials, rendered in real time.
 * Dispatches to one function per command (cli/command_*.c). */
#include "cli.h"
#include "sf_file.h"
#include "skinforge.h"

#include <stdio.h>
#include <string.h>

static const char usage[] =
    "usage: skinforge COMMAND [options]\n"
    "\n"
    "commands:\n"
    "  preview   a window to author skins live: panel, hot reload, buffer views\n"
    "  render    render a model in an environment to PNG or EXR (headless)\n"
    "  generate  evaluate a skin preset on the GPU and write its texture set\n"
    "  export    write a preset's maps for other engines (Unreal, Unity, Godot, Blender)\n"
    "  bake      bake a model's ambient occlusion, thickness and curvature to files\n"
    "  nodes     list the generator's node types and their parameters\n"
    "  figures   write the thesis's comparison figures as labelled contact sheets\n"
    "  info      print the GL backend and its limits, or a model's statistics\n"
    "  bench     time the thesis's Table 1 and more: frames, generations, reloads\n"
    "\n"
    "'skinforge COMMAND --help' describes each command's options;\n"
    "'skinforge --version' prints the library's version.\n"
    "Environment: SKINFORGE_GL (backend preference, e.g. egl,osmesa),\n"
    "SKINFORGE_EGL_DEVICE (EGL device index), SKINFORGE_GPU_MEMORY_MIB (the most\n"
    "GPU memory counted as free), OCIO (colour config).\n";

int main(int argc, char **argv)
{
    /* Ctrl-C or a kill while files are written leaves no temporaries. */
    sf_file_install_cleanup_handlers();
    if (argc < 2 || strcmp(argv[1], "--help") == 0 || strcmp(argv[1], "-h") == 0 ||
        strcmp(argv[1], "help") == 0) {
        fputs(usage, argc < 2 ? stderr : stdout);
        return argc < 2 ? 2 : 0;
    }
    /* The library's version, which the program reports as its own: the
     * two are one release (and help2man reads it for the man page). */
    if (strcmp(argv[1], "--version") == 0) {
        printf("skinforge %s\n", sf_version());
        return 0;
    }
    if (strcmp(argv[1], "preview") == 0)
        return sf_command_preview(argc - 2, argv + 2);
    if (strcmp(argv[1], "render") == 0)
        return sf_command_render(argc - 2, argv + 2);
    if (strcmp(argv[1], "generate") == 0)
        return sf_command_generate(argc - 2, argv + 2);
    if (strcmp(argv[1], "export") == 0)
        return sf_command_export(argc - 2, argv + 2);
    if (strcmp(argv[1], "bake") == 0)
        return sf_command_bake(argc - 2, argv + 2);
    if (strcmp(argv[1], "nodes") == 0)
        return sf_command_nodes(argc - 2, argv + 2);
    if (strcmp(argv[1], "figures") == 0)
        return sf_command_figures(argc - 2, argv + 2);
    if (strcmp(argv[1], "info") == 0)
        return sf_command_info(argc - 2, argv + 2);
    if (strcmp(argv[1], "bench") == 0)
        return sf_command_bench(argc - 2, argv + 2);
    fprintf(stderr, "skinforge: error: unknown command '%s' (expected preview, render, generate, export, bake, nodes, figures, info or bench; "
            "see skinforge --help)\n", argv[1]);
    return 2;
}
