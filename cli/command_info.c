/* skinforge info: what the GL backend can do, or what a model holds. */
#include "render_options.h"
#include "sf_gl_context.h"
#include "sf_mesh.h"

#include <stdio.h>
#include <string.h>

static const char usage[] =
    "usage: skinforge info [--gl LIST] [--model M [--subdivide N] [--no-fit] [--unit-mm N]]\n"
    "\n"
    "Without --model: starts a GL context and prints the backend, GL vendor,\n"
    "renderer and version and the limits that matter to skinforge.\n"
    "With --model: loads the model (a file, or creature, sphere, plane) and\n"
    "prints vertex and triangle counts, UV charts, bounds, units and its size\n"
    "in mm (the unit skin mode measures scattering in).\n"
    "\n"
    "  --gl LIST        backend preference, e.g. egl,osmesa (default: $SKINFORGE_GL\n"
    "                   or egl,osmesa)\n"
    "  --model M        a mesh file (glTF/GLB, OBJ, FBX, PLY, ...) or a built-in\n"
    "  --subdivide N    rounds of 1-to-4 triangle subdivision (0-4)\n"
    "  --no-fit         keep the file's coordinates (default: unit sphere)\n"
    "  --unit-mm N      one file unit in mm (default: the file's; glTF 1000)\n";

static void print_gl_info(const sf_gl_context *context)
{
    printf("backend:   %s: %s\n", sf_gl_context_backend(context),
           sf_gl_context_description(context));
    sf_gl_info info = sf_gl_info_query();
    printf("vendor:    %s\n", info.vendor);
    printf("renderer:  %s\n", info.renderer);
    printf("version:   %s\n", info.version);
    printf("glsl:      %s\n", info.glsl);
    for (int i = 0; i < info.limit_count; i++) {
        const sf_gl_limit *limit = &info.limits[i];
        if (limit->count == 3)
            printf("%-28s %d x %d x %d\n", limit->label, limit->value[0], limit->value[1],
                   limit->value[2]);
        else
            printf("%-28s %d\n", limit->label, limit->value[0]);
    }
}

static void print_mesh_info(const char *name, const sf_mesh *mesh)
{
    sf_mesh_bounds bounds = sf_mesh_compute_bounds(mesh);
    printf("model:     %s\n", name);
    printf("vertices:  %u\n", mesh->vertex_count);
    printf("triangles: %u\n", mesh->triangle_count);
    printf("uv charts: %u\n", sf_mesh_count_uv_charts(mesh));
    printf("bounds:    min (%.4g, %.4g, %.4g) max (%.4g, %.4g, %.4g)\n", bounds.min[0],
           bounds.min[1], bounds.min[2], bounds.max[0], bounds.max[1], bounds.max[2]);
    printf("radius:    %.6g about (%.4g, %.4g, %.4g)\n", bounds.radius,
           bounds.centre[0], bounds.centre[1], bounds.centre[2]);
    printf("fit:       scale %.6g, centre (%.4g, %.4g, %.4g)\n", mesh->fit_scale,
           mesh->fit_centre[0], mesh->fit_centre[1], mesh->fit_centre[2]);
    printf("units:     1 file unit = %g m; 1 scene unit = %.6g m\n",
           mesh->metres_per_unit, mesh->metres_per_unit / mesh->fit_scale);
    float mm = sf_mesh_mm_per_unit(mesh);
    printf("size:      %.4g x %.4g x %.4g mm (height %.4g mm)\n",
           (bounds.max[0] - bounds.min[0]) * mm, (bounds.max[1] - bounds.min[1]) * mm,
           (bounds.max[2] - bounds.min[2]) * mm, (bounds.max[1] - bounds.min[1]) * mm);
    printf("hash:      %016llx\n", (unsigned long long)sf_mesh_hash(mesh));
}

int sf_command_info(int argc, char **argv)
{
    sf_args args = {argc, argv, 0, "info"};
    sf_error err = {0};
    const char *gl = NULL;
    sf_mesh_load_desc mesh_desc = {0};
    bool ok = true;
    while (ok && args.next < argc) {
        if (sf_args_flag(&args, "--help", NULL, &ok, &err)) {
            fputs(usage, stdout);
            return 0;
        } else if (sf_args_flag(&args, "--gl", &gl, &ok, &err)) {
        } else if (sf_model_flag(&args, &mesh_desc, &ok, &err)) {
        } else {
            sf_error_set(&err, "info: unknown option '%s' (see skinforge info --help)",
                         argv[args.next]);
            ok = false;
        }
    }
    if (!ok)
        return sf_cli_fail(&err);

    if (mesh_desc.path) {
        sf_mesh mesh = {0};
        if (!sf_mesh_open(&mesh_desc, &mesh, &err))
            return sf_cli_fail(&err);
        print_mesh_info(mesh_desc.path, &mesh);
        sf_mesh_free(&mesh);
        return 0;
    }
    sf_gl_context_desc context_desc = {.preference = gl};
    sf_gl_context *context = sf_gl_context_create(&context_desc, &err);
    if (!context)
        return sf_cli_fail(&err);
    print_gl_info(context);
    sf_gl_context_destroy(context);
    return 0;
}
