/* GPU limits checked before anything is allocated (docs/reliability.md,
 * "GPU limits"): an image one texel wider than GL_MAX_TEXTURE_SIZE (asked
 * of the driver here: llvmpipe's is 16384) is refused from its header, as
 * a map, an image node's file and --albedo-map, and a lightmap past the
 * free GPU memory (capped with SKINFORGE_GPU_MEMORY_MIB, so the case is the
 * same on any machine) is refused before the renderer makes any target;
 * each with the limit and the need named, in under a second, leaving no GL
 * error. The messages themselves are checked on made-up limits first. */
#include "sf_generator.h"
#include "sf_gl.h"
#include "sf_gl_context.h"
#include "sf_gpu_limits.h"
#include "sf_mesh.h"
#include "sf_texture_set.h"
#include "test_util.h"

#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <time.h>

static double seconds_now(void)
{
    struct timespec now;
    clock_gettime(CLOCK_MONOTONIC, &now);
    return (double)now.tv_sec + now.tv_nsec * 1e-9;
}

static void check_messages(void)
{
    sf_gpu_limits limits = {.max_texture_size = 1024, .free_bytes = 4.0 * 1073741824,
                            .free_source = "GL_NVX_gpu_memory_info"};
    sf_error err = {0};
    CHECK(!sf_gpu_limits_check(&limits, &(sf_gpu_need){"the lightmap", 2048, 2048, 1, 0},
                               &err));
    CHECK_MSG(strcmp(err.message, "the lightmap is 2048x2048, past this GPU's texture limit "
                                  "of 1024 a side (GL_MAX_TEXTURE_SIZE)") == 0,
              "%s", err.message);
    CHECK(!sf_gpu_limits_check(&limits,
                               &(sf_gpu_need){"the lightmap", 1024, 1024, 6.0 * 1073741824, 0},
                               &err));
    CHECK_MSG(strcmp(err.message, "the lightmap needs 6.0 GiB of GPU memory; this GPU has "
                                  "4.0 GiB free (GL_NVX_gpu_memory_info)") == 0,
              "%s", err.message);
    /* What the targets it replaces free counts as free. */
    CHECK(sf_gpu_limits_check(&limits,
                              &(sf_gpu_need){"the lightmap", 1024, 1024, 6.0 * 1073741824,
                                             2.5 * 1073741824},
                              &err));
    /* A driver that does not say how much is free: the size limit alone. */
    limits.free_bytes = -1;
    CHECK(sf_gpu_limits_check(&limits, &(sf_gpu_need){"the image", 1024, 1, 1e15, 0}, &err));
    CHECK(sf_gpu_mip_levels(4, 2) == 3 && sf_gpu_mip_levels(1, 1) == 1);
    /* 4x2 + 2x1 + 1x1 texels of 4 bytes. */
    CHECK(sf_gpu_texture_bytes(GL_RGBA8, 4, 2, 3) == 44);
}

/* One error line from the CLI, naming expected; in_child (may be NULL)
 * runs in the child before exec, given value. */
static void check_cli_refuses(const char *const *arguments, void (*in_child)(unsigned long),
                              unsigned long value, const char *expected)
{
    char output[8192];
    int from_child;
    pid_t pid = sf_test_start_cli(arguments, in_child, value, &from_child);
    int status = pid < 0 ? -1 : sf_test_finish_cli(pid, from_child, output, sizeof output);
    const char *newline = strchr(output, '\n');
    CHECK_MSG(WIFEXITED(status) && WEXITSTATUS(status) == 1 && newline && !newline[1] &&
                  strstr(output, expected),
              "%s: status %#x, printed:\n%s\nexpected one line containing: %s",
              arguments[0], status, output, expected);
}

static void check_image_too_wide(const char *tmp, const sf_colour_config *colour,
                                 int max_size)
{
    char path[4200], expected[4600];
    snprintf(path, sizeof path, "%s/wide.png", tmp);
    sf_image wide = {0};
    sf_error err = {0};
    CHECK(sf_image_alloc(&wide, max_size + 1, 1, 1, SF_PIXEL_U8, &err));
    CHECK_MSG(sf_image_write(path, &wide, NULL, &err), "%s", err.message);
    sf_image_free(&wide);
    snprintf(expected, sizeof expected, "%s: the image is %dx1, past this GPU's texture limit "
             "of %d a side (GL_MAX_TEXTURE_SIZE)", path, max_size + 1, max_size);

    double start = seconds_now();
    unsigned texture = sf_texture_load_image(path, colour, SF_DECODE_COLOUR, &err);
    double took = seconds_now() - start;
    CHECK(texture == 0);
    CHECK_MSG(strcmp(err.message, expected) == 0, "got: %s\nexpected: %s", err.message,
              expected);
    CHECK_MSG(took < 1, "refusing the image took %.2f s", took);
    CHECK(glGetError() == GL_NO_ERROR);
    printf("%dx1 image refused in %.3f s: %s\n", max_size + 1, took, err.message);

    /* As an image node's file. */
    char preset_path[4200];
    snprintf(preset_path, sizeof preset_path, "%s/wide.json", tmp);
    CHECK(sf_test_write_file(preset_path,
                             "{\"name\": \"wide\", \"nodes\": {\n"
                             "  \"picture\": {\"type\": \"image\", \"params\": {\"file\": "
                             "\"wide.png\"}}\n"
                             "}, \"outputs\": {\"albedo\": \"picture\"}}\n"));
    sf_preset *preset = sf_preset_load(preset_path, &err);
    sf_generator *generator = sf_generator_create(colour, &err);
    CHECK_MSG(preset && generator, "%s", err.message);
    sf_texture_set set;
    sf_texture_set_defaults(&set);
    if (preset && generator) {
        CHECK(!sf_generator_run(generator, preset, &(sf_generate_desc){.size = 64}, &set, NULL,
                                &err));
        CHECK_MSG(strstr(err.message, expected), "%s", err.message);
    }
    sf_generator_destroy(generator);
    sf_preset_free(preset);

    char out[4200];
    snprintf(out, sizeof out, "%s/out.png", tmp);
    check_cli_refuses((const char *[]){"render", "--albedo-map", path, "--size", "32x32",
                                       "--lightmap-size", "64", "--out", out, NULL},
                      NULL, 0, expected);
}

/* A lightmap that needs more than is free: refused before any target is
 * made (the renderer's counters do not move), then a smaller one draws. */
static void check_lightmap_past_memory(sf_renderer *renderer)
{
    sf_mesh sphere = {0};
    sf_error err = {0};
    CHECK_MSG(sf_mesh_make_sphere(&(sf_sphere_desc){0}, &sphere, &err), "%s", err.message);
    if (!sf_test_set_mesh(renderer, &sphere) || !sf_test_set_studio(renderer, 16))
        return;
    sf_scene scene;
    sf_scene_defaults(&scene);
    scene.width = scene.height = 32;
    sf_render_settings settings = sf_render_settings_defaults();
    settings.lightmap_size = 2048;
    setenv("SKINFORGE_GPU_MEMORY_MIB", "64", 1);
    sf_renderer_counters before = sf_renderer_get_counters(renderer);
    double start = seconds_now();
    bool drawn = sf_renderer_draw(renderer, &scene, &settings, &err);
    double took = seconds_now() - start;
    sf_renderer_counters after = sf_renderer_get_counters(renderer);
    CHECK(!drawn);
    CHECK_MSG(strncmp(err.message, "the lightmap needs ", 19) == 0 &&
                  strstr(err.message, " MiB of GPU memory; this GPU has 64 MiB free "
                                      "(SKINFORGE_GPU_MEMORY_MIB)"),
              "%s", err.message);
    CHECK_MSG(after.gl_objects_created == before.gl_objects_created,
              "%lu GL objects made before the refusal",
              after.gl_objects_created - before.gl_objects_created);
    CHECK_MSG(took < 1, "refusing the lightmap took %.2f s", took);
    CHECK(glGetError() == GL_NO_ERROR);
    printf("2048 lightmap under a 64 MiB cap refused in %.3f s: %s\n", took, err.message);
    unsetenv("SKINFORGE_GPU_MEMORY_MIB");
    settings.lightmap_size = 64;
    CHECK_MSG(sf_renderer_draw(renderer, &scene, &settings, &err), "%s", err.message);
}

static void set_memory_cap(unsigned long mib)
{
    char value[32];
    snprintf(value, sizeof value, "%lu", mib);
    setenv("SKINFORGE_GPU_MEMORY_MIB", value, 1);
}

int main(void)
{
    check_messages();
    const char *tmp = sf_test_tmpdir("gpu_limits");
    sf_gl_context *context;
    sf_colour_config *colour;
    sf_renderer *renderer;
    if (sf_test_open_renderer(&context, &colour, &renderer)) {
        sf_gpu_limits limits = sf_gpu_limits_query();
        GLint max_size = 0;
        glGetIntegerv(GL_MAX_TEXTURE_SIZE, &max_size);
        CHECK(limits.max_texture_size == max_size);
        printf("GL_MAX_TEXTURE_SIZE %d; free memory %.0f MiB (%s)\n", max_size,
               limits.free_bytes / 1048576,
               limits.free_source ? limits.free_source : "the driver does not say");
        check_image_too_wide(tmp, colour, max_size);
        check_lightmap_past_memory(renderer);
    }
    sf_test_close_renderer(context, colour, renderer);

    char out[4200];
    snprintf(out, sizeof out, "%s/cap.png", tmp);
    check_cli_refuses((const char *[]){"render", "--lightmap-size", "2048", "--size", "32x32",
                                       "--out", out, NULL},
                      set_memory_cap, 64,
                      "MiB of GPU memory; this GPU has 64 MiB free (SKINFORGE_GPU_MEMORY_MIB)");
    CHECK(!sf_test_file_exists(out));
    return sf_test_finish("test_gpu_limits");
}
