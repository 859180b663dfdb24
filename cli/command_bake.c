/* skinforge bake: a model's ambient occlusion, bent normals, thickness and
 * curvature baked into its UV space on the GPU (include/skinforge/sf_mesh_bake.h)
 * and written as files (sf_mesh_maps_write in include/skinforge/sf_mesh_maps.h). */
#include "sf_session.h"
#include "render_options.h"
#include "sf_gl_context.h"

#include <stdio.h>
#include <string.h>

static const char usage_head[] =
    "usage: skinforge bake --out DIR [--model M] [--size N] [--ao-distance MM]\n"
    "                      [--ao-rays N] [--thickness-max MM] [--subdivide N]\n"
    "                      [--no-fit] [--unit-mm N] [--gl LIST]\n"
    "\n"
    "Bakes the model's shape into its UV space on the GPU (rays from every\n"
    "texel against a hierarchy of its triangles) and writes, all or nothing:\n"
    "  ao.png           ambient occlusion, 16-bit grey (1 = open)\n"
    "  bent_normal.png  the mean unoccluded direction, world space (glTF frame,\n"
    "                   +Y up), n * 0.5 + 0.5, 16-bit RGB\n"
    "  thickness.exr    distance through the model along the inward normal, mm\n"
    "  curvature.exr    mean curvature, 1/mm (> 0 convex)\n"
    "  curvature.png    for display: 0.5 + 0.5 clamp(H x 10 mm, -1, 1), 16-bit\n"
    "  bake.json        what each file is: model, settings, error bound, timings\n"
    "\n"
    "  --out DIR                 the folder (created; other files in it stay)\n"
    "  --model M                 mesh file (glTF/GLB, OBJ, FBX, PLY) or creature,\n"
    "                            sphere, plane (default creature)\n"
    "  --size N                  texels per side, 16-8192 (default 1024)\n";
static const char usage_tail[] =
    "  --subdivide N             rounds of 1-to-4 subdivision (0-4)\n"
    "  --no-fit                  keep the file's coordinates\n"
    "  --unit-mm N               one model file unit in mm (glTF: 1000); distances\n"
    "                            and the maps are in mm of the model's real size\n"
    "  --gl LIST                 GL backend preference (default egl,osmesa)\n";

static bool bake(const sf_mesh_load_desc *model, const sf_mesh_bake_desc *settings,
                 const char *out, const char *gl, sf_error *err)
{
    sf_mesh_bake_desc resolved;
    sf_mesh mesh = {0};
    if (!sf_mesh_bake_desc_resolve(settings, &resolved, err) ||
        !sf_mesh_open(model, &mesh, err))
        return false;
    double start = sf_seconds_now();
    sf_model_bakes bakes = {0};
    sf_gl_context *context = sf_gl_context_create(&(sf_gl_context_desc){.preference = gl}, err);
    /* Seconds on llvmpipe at the default size: say what is coming. */
    if (context && resolved.size >= 1024) {
        printf("baking %s at %dx%d, %d rays per texel...\n", model->path, resolved.size,
               resolved.size, resolved.ao_rays);
        fflush(stdout);
    }
    bool ok = context && sf_model_bakes_update(&bakes, &mesh, &resolved, err);
    const sf_mesh_bake_stats *stats = &bakes.stats;
    char gpu[64];
    bool gpu_known = sf_cli_gpu_time(stats->gpu_ms, stats->wall_ms, gpu, sizeof gpu);
    sf_mesh_maps_write_desc write = {
        .folder = out, .model = model->path, .mesh_hash = sf_mesh_hash(&mesh),
        .triangle_count = mesh.triangle_count, .mm_per_unit = sf_mesh_mm_per_unit(&mesh),
        .ao_rays = resolved.ao_rays, .gpu_ms = gpu_known ? stats->gpu_ms : 0,
        .wall_ms = stats->wall_ms};
    ok = ok && sf_mesh_maps_write(&bakes.maps, &write, err);
    if (ok)
        printf("baked %s at %dx%d: %u triangles, %d rays per texel within %g mm, %s, %.0f ms "
               "to bake, %.0f ms with the files -> %s\n",
               model->path, resolved.size, resolved.size, mesh.triangle_count,
               resolved.ao_rays, resolved.ao_distance_mm, gpu, stats->wall_ms,
               (sf_seconds_now() - start) * 1e3, out);
    if (ok && gpu_known)
        printf("  GPU steps: raster %.2f ms (position, normal, curvature), occlusion rays %.2f "
               "ms, thickness rays %.2f ms (with the occlusion's upsampling), padding %.2f ms; "
               "on the CPU: hierarchy %.0f ms (%d nodes), curvature %.0f ms, upload %.0f ms%s\n",
               stats->raster_ms, stats->occlusion_ms, stats->thickness_ms, stats->padding_ms,
               stats->bvh_ms, stats->bvh_nodes, stats->curvature_ms, stats->upload_ms,
               stats->from_cache ? "; read from the bake cache" : "");
    sf_model_bakes_release(&bakes);
    sf_gl_context_destroy(context);
    sf_mesh_free(&mesh);
    return ok;
}

int sf_command_bake(int argc, char **argv)
{
    sf_args args = {argc, argv, 0, "bake"};
    sf_error err = {0};
    sf_mesh_load_desc model = {.path = "creature"};
    sf_mesh_bake_desc settings = {0};
    const char *out = NULL, *gl = NULL;
    bool ok = true;
    while (ok && args.next < argc) {
        if (sf_args_flag(&args, "--help", NULL, &ok, &err)) {
            fputs(usage_head, stdout);
            fputs(sf_bake_flags_usage, stdout);
            fputs(usage_tail, stdout);
            return 0;
        } else if (sf_args_flag(&args, "--out", &out, &ok, &err)) {
        } else if (sf_args_flag(&args, "--gl", &gl, &ok, &err)) {
            ok = ok && sf_gl_preference_check(gl, &err);
        } else if (sf_model_flag(&args, &model, &ok, &err) ||
                   sf_bake_flag(&args, "--size", &settings, &ok, &err)) {
        } else {
            ok = sf_error_set(&err, "bake: unknown option '%s' (see skinforge bake --help)",
                              argv[args.next]);
        }
    }
    if (ok && !out)
        ok = sf_error_set(&err, "bake: --out DIR is required (see skinforge bake --help)");
    if (!ok || !bake(&model, &settings, out, gl, &err))
        return sf_cli_fail(&err);
    return 0;
}
