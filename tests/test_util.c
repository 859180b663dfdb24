#include "test_util.h"
#include "sf_colour.h"
#include "sf_environment.h"
#include "sf_gl_context.h"
#include "sf_mesh.h"
#include "sf_renderer.h"

#include <dirent.h>
#include <errno.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

int sf_test_failures;

int sf_test_finish(const char *name)
{
    if (sf_test_failures) {
        fprintf(stderr, "%s: %d check(s) failed\n", name, sf_test_failures);
        return 1;
    }
    printf("%s: all checks passed\n", name);
    return 0;
}

void sf_test_skip(const char *format, ...)
{
    va_list args;
    va_start(args, format);
    printf("SKIP: ");
    vprintf(format, args);
    printf("\n");
    va_end(args);
    fflush(stdout);
    exit(77);
}

static void remove_tree(const char *path)
{
    char command[4200];
    snprintf(command, sizeof command, "rm -rf '%s'", path);
    if (system(command) != 0)
        fprintf(stderr, "warning: could not remove %s\n", path);
}

const char *sf_test_tmpdir(const char *name)
{
    static char path[4096];
    mkdir(SKINFORGE_TEST_TMP, 0755);
    snprintf(path, sizeof path, "%s/%s", SKINFORGE_TEST_TMP, name);
    remove_tree(path);
    if (mkdir(path, 0755) != 0) {
        fprintf(stderr, "cannot create %s: %s\n", path, strerror(errno));
        exit(1);
    }
    return path;
}

bool sf_test_write_file(const char *path, const char *text)
{
    FILE *file = fopen(path, "wb");
    if (!file)
        return false;
    bool ok = fputs(text, file) >= 0;
    return fclose(file) == 0 && ok;
}

bool sf_test_file_exists(const char *path)
{
    struct stat info;
    return stat(path, &info) == 0;
}

int sf_test_count_temporaries(const char *folder, bool recursive)
{
    int count = 0;
    DIR *dir = opendir(folder);
    for (struct dirent *entry; dir && (entry = readdir(dir));) {
        if (strcmp(entry->d_name, ".") == 0 || strcmp(entry->d_name, "..") == 0)
            continue;
        count += strstr(entry->d_name, ".tmp-") != NULL;
        char path[8192];
        struct stat info;
        snprintf(path, sizeof path, "%s/%s", folder, entry->d_name);
        if (recursive && lstat(path, &info) == 0 && S_ISDIR(info.st_mode))
            count += sf_test_count_temporaries(path, true);
    }
    if (dir)
        closedir(dir);
    return count;
}

int sf_test_run_cli(const char *arguments, char *out, size_t size)
{
    char command[8192];
    snprintf(command, sizeof command, "'%s' %s", SKINFORGE_EXE, arguments);
    return sf_test_run(command, out, size);
}

int sf_test_run(const char *command, char *out, size_t size)
{
    char joined[16400];
    snprintf(joined, sizeof joined, "%s 2>&1", command);
    FILE *pipe = popen(joined, "r");
    if (!pipe)
        return -1;
    size_t used = 0;
    if (size)
        out[0] = '\0';
    char chunk[4096];
    size_t got;
    while ((got = fread(chunk, 1, sizeof chunk, pipe)) > 0) {
        if (size && used + 1 < size) {
            size_t take = got < size - 1 - used ? got : size - 1 - used;
            memcpy(out + used, chunk, take);
            used += take;
            out[used] = '\0';
        }
    }
    int status = pclose(pipe);
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

pid_t sf_test_start_cli(const char *const *arguments, void (*in_child)(unsigned long value),
                        unsigned long value, int *from_child)
{
    const char *argv[32] = {SKINFORGE_EXE};
    for (int i = 0; arguments[i] && i < 30; i++)
        argv[i + 1] = arguments[i];
    int ends[2];
    if (pipe(ends) != 0)
        return -1;
    pid_t pid = fork();
    if (pid == 0) {
        dup2(ends[1], STDOUT_FILENO);
        dup2(ends[1], STDERR_FILENO);
        close(ends[0]);
        close(ends[1]);
        if (in_child)
            in_child(value);
        execv(SKINFORGE_EXE, (char *const *)argv);
        _exit(126);
    }
    close(ends[1]);
    *from_child = ends[0];
    return pid;
}

int sf_test_finish_cli(pid_t pid, int from_child, char *out, size_t size)
{
    size_t used = 0;
    ssize_t got;
    char chunk[4096];
    while ((got = read(from_child, chunk, sizeof chunk)) > 0) {
        size_t take = (size_t)got < size - 1 - used ? (size_t)got : size - 1 - used;
        memcpy(out + used, chunk, take);
        used += take;
    }
    out[used] = '\0';
    close(from_child);
    int status = -1;
    waitpid(pid, &status, 0);
    return status;
}

const char *sf_test_shared_asset(const char *name)
{
    static char path[4096];
    snprintf(path, sizeof path, "%s/%s", SKINFORGE_SHARED_ASSETS, name);
    if (!sf_test_file_exists(path))
        sf_test_skip("shared asset %s is absent", path);
    return path;
}

bool sf_test_open_renderer(sf_gl_context **context, sf_colour_config **colour,
                           sf_renderer **renderer)
{
    sf_error err = {0};
    *colour = NULL;
    *renderer = NULL;
    *context = sf_gl_context_create(NULL, &err);
    if (!*context)
        sf_test_skip("no GL context: %s", err.message);
    *colour = sf_colour_config_load(&err);
    CHECK_MSG(*colour, "%s", err.message);
    if (*colour)
        *renderer = sf_renderer_create(&(sf_renderer_desc){.colour = *colour}, &err);
    CHECK_MSG(*renderer, "%s", err.message);
    return *renderer != NULL;
}

void sf_test_close_renderer(sf_gl_context *context, sf_colour_config *colour,
                            sf_renderer *renderer)
{
    sf_renderer_destroy(renderer);
    sf_colour_config_free(colour);
    sf_gl_context_destroy(context);
}

bool sf_test_set_studio(sf_renderer *renderer, int height)
{
    sf_error err = {0};
    sf_environment studio;
    bool ok = sf_environment_make_studio(height, &studio, &err) &&
              sf_renderer_set_environment(renderer, &studio, &err);
    CHECK_MSG(ok, "%s", err.message);
    sf_environment_free(&studio);
    return ok;
}

bool sf_test_set_mesh(sf_renderer *renderer, sf_mesh *mesh)
{
    sf_error err = {0};
    bool ok = sf_renderer_set_mesh(renderer, mesh, &err);
    CHECK_MSG(ok, "%s", err.message);
    sf_mesh_free(mesh);
    return ok;
}

bool sf_test_draw(sf_renderer *renderer, const sf_scene *scene,
                  const sf_render_settings *settings, sf_image *out)
{
    sf_error err = {0};
    bool ok = sf_renderer_draw(renderer, scene, settings, &err) &&
              sf_renderer_read_linear(renderer, out, &err);
    CHECK_MSG(ok, "%s", err.message);
    return ok;
}

const sf_camera sf_test_corner_camera = {.position = {0, 2, 1}, .target = {0, 0, -1},
                                         .up = {0, 1, 0}, .fov_y_degrees = 40};

bool sf_test_make_corner(sf_mesh *out)
{
    static const float corners[8][3] = {
        {-2, 0, 1}, {2, 0, 1}, {2, 0, -1}, {-2, 0, -1},  /* floor */
        {-2, 0, -1}, {2, 0, -1}, {2, 2, -1}, {-2, 2, -1}, /* wall */
    };
    static const float uvs[8][2] = {
        {0, 0}, {0.45f, 0}, {0.45f, 1}, {0, 1},
        {0.55f, 0}, {1, 0}, {1, 1}, {0.55f, 1},
    };
    static const uint32_t indices[12] = {0, 1, 2, 0, 2, 3, 4, 5, 6, 4, 6, 7};
    memset(out, 0, sizeof *out);
    out->vertices = calloc(8, sizeof *out->vertices);
    out->indices = malloc(sizeof indices);
    if (!out->vertices || !out->indices) {
        sf_mesh_free(out);
        CHECK_MSG(false, "out of memory for the corner");
        return false;
    }
    out->vertex_count = 8;
    out->triangle_count = 4;
    out->fit_scale = 1;
    out->metres_per_unit = 0.1f;
    memcpy(out->indices, indices, sizeof indices);
    for (int i = 0; i < 8; i++) {
        sf_vertex *v = &out->vertices[i];
        memcpy(v->position, corners[i], sizeof v->position);
        memcpy(v->uv, uvs[i], sizeof v->uv);
        v->normal[i < 4 ? 1 : 2] = 1;
    }
    sf_mesh_compute_tangents(out);
    return true;
}

bool sf_test_make_impulse_plane(float width_mm, float depth_mm, int lightmap_size,
                                int texel_x, int texel_y, sf_mesh *out)
{
    const float u_lines[4] = {0, (float)texel_x / lightmap_size,
                              (float)(texel_x + 1) / lightmap_size, 1};
    const float v_lines[4] = {0, (float)texel_y / lightmap_size,
                              (float)(texel_y + 1) / lightmap_size, 1};
    memset(out, 0, sizeof *out);
    out->vertex_count = 36;
    out->triangle_count = 18;
    out->vertices = calloc(out->vertex_count, sizeof *out->vertices);
    out->indices = calloc((size_t)out->triangle_count * 3, sizeof *out->indices);
    out->fit_scale = 1.0f;
    out->metres_per_unit = 0.001f;
    if (!out->vertices || !out->indices) {
        sf_mesh_free(out);
        CHECK_MSG(false, "out of memory for the impulse plane");
        return false;
    }
    uint32_t *index = out->indices;
    for (int cell = 0; cell < 9; cell++) {
        int column = cell % 3, row = cell / 3;
        float facing = cell == 4 ? 1.0f : -1.0f;
        uint32_t first = 4 * (uint32_t)cell;
        for (int corner = 0; corner < 4; corner++) {
            sf_vertex *vertex = &out->vertices[first + (uint32_t)corner];
            float u = u_lines[column + (corner & 1)], v = v_lines[row + (corner >> 1)];
            vertex->position[0] = width_mm * (u - 0.5f);
            vertex->position[2] = depth_mm * (0.5f - v);
            vertex->normal[1] = facing;
            vertex->uv[0] = u;
            vertex->uv[1] = v;
        }
        const uint32_t corners[6] = {0, 1, 3, 0, 3, 2};
        for (int k = 0; k < 6; k++)
            *index++ = first + corners[k];
    }
    sf_mesh_compute_tangents(out);
    return true;
}

sf_test_spread sf_test_measure_spread(const sf_image *image, int channel, int cx, int cy)
{
    const float *p = image->pixels;
    double total = 0, xx = 0, yy = 0;
    for (int y = 0; y < image->height; y++)
        for (int x = 0; x < image->width; x++) {
            double value = p[4 * ((size_t)y * image->width + x) + channel];
            total += value;
            xx += value * (x - cx) * (x - cx);
            yy += value * (y - cy) * (y - cy);
        }
    return (sf_test_spread){total, total > 0 ? xx / total : 0, total > 0 ? yy / total : 0};
}

bool sf_test_open_skin(sf_test_skin *f)
{
    memset(f, 0, sizeof *f);
    f->settings = sf_render_settings_defaults();
    f->settings.effects.bump = f->settings.effects.ssao = false;
    return sf_test_open_renderer(&f->context, &f->colour, &f->renderer) &&
           sf_test_set_studio(f->renderer, 16);
}

void sf_test_close_skin(sf_test_skin *f)
{
    sf_test_close_renderer(f->context, f->colour, f->renderer);
}

void sf_test_light_from_above(sf_scene *scene)
{
    scene->light_count = 1;
    scene->lights[0] = (sf_light){.type = SF_LIGHT_DIRECTIONAL, .direction = {0, -1, 0},
                                  .colour = {1, 1, 1}, .intensity = 1};
    scene->environment_intensity = 0;
    scene->camera = (sf_camera){.position = {0, 100, 100}, .up = {0, 1, 0}, .fov_y_degrees = 40};
    scene->width = scene->height = 32;
}
