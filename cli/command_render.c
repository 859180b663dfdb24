/* skinforge render: one frame of a model in an environment, headless, to
 * PNG (display-referred, through the OCIO view) or EXR (scene-linear). */
#include "cli.h"
#include "sf_colour.h"
#include "sf_environment.h"
#include "sf_file.h"
#include "sf_gl_context.h"
#include "sf_image.h"
#include "sf_mesh.h"
#include "sf_renderer.h"
#include "sf_scene.h"
#include "sf_texture_set.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <sys/stat.h>

static const char usage[] =
    "usage: skinforge render [options]\n"
    "\n"
    "Renders the model in the environment and writes one image. Defaults: the\n"
    "creature bust in the procedural studio, three lights, 1280x720. A scene\n"
    "file sets camera, lights, environment, model and size (docs/scene.md);\n"
    "flags given after it override it.\n"
    "\n"
    "scene:\n"
    "  --scene FILE              a scene file (JSON)\n"
    "  --model M                 mesh file (glTF/GLB, OBJ, FBX, PLY) or creature,\n"
    "                            sphere, plane\n"
    "  --subdivide N             rounds of 1-to-4 subdivision (0-4)\n"
    "  --no-fit                  keep the file's coordinates and units\n"
    "  --env FILE                equirectangular .hdr or .exr (default: studio)\n"
    "  --env-intensity X         scales the environment (default 1)\n"
    "  --env-rotation DEGREES    turns it about +Y\n"
    "  --camera-position X,Y,Z   --camera-target X,Y,Z   --camera-up X,Y,Z\n"
    "  --fov DEGREES             vertical field of view (default 30)\n"
    "  --light TYPE:X,Y,Z[:R,G,B[:INTENSITY]]\n"
    "                            directional (X,Y,Z: the direction light travels)\n"
    "                            or point (X,Y,Z: position); repeat for more; the\n"
    "                            first --light replaces the scene's lights\n"
    "  --no-lights               remove all lights (environment only)\n"
    "  --size WxH                output size in pixels\n"
    "material:\n"
    "  --albedo-map FILE         colour map, decoded from sRGB to linear\n"
    "  --normal-map FILE         tangent-space normal map (OpenGL, +Y up)\n"
    "  --specular-map FILE       scales the highlight per texel\n"
    "  --albedo R,G,B            constant linear albedo (default 0.8,0.8,0.8)\n"
    "  --specular X              highlight strength (default 0.25)\n"
    "  --specular-exponent X     Blinn-Phong exponent (default 40)\n"
    "  --normal-strength X       normal map strength (default 1)\n"
    "output:\n"
    "  --out FILE                .png (display-referred) or .exr (scene-linear);\n"
    "                            default render.png; folders are created\n"
    "  --exposure STOPS          exposure before the display transform\n"
    "  --display NAME --view NAME  OCIO display and view (default: the config's)\n"
    "  --gl LIST                 GL backend preference (default egl,osmesa)\n";

typedef struct render_options {
    sf_scene scene;
    sf_render_settings settings;
    const char *gl, *out, *display, *view;
    const char *maps[SF_CHANNEL_COUNT];
    float albedo[3];
    int has_albedo;
    int lights_from_flags;
} render_options;

/* "directional:0,-1,0:1,1,1:2" */
static bool parse_light(const char *text, sf_scene *scene, sf_error *err)
{
    if (scene->light_count == SF_MAX_LIGHTS)
        return sf_error_set(err, "--light: at most %d lights", SF_MAX_LIGHTS);
    sf_light light = {.colour = {1, 1, 1}, .intensity = 1};
    char copy[256];
    snprintf(copy, sizeof copy, "%s", text);
    char *parts[4] = {0};
    int count = 0;
    for (char *cursor = copy, *part; count < 4 && (part = strsep(&cursor, ":"));)
        parts[count++] = part;
    if (count < 2)
        return sf_error_set(err, "--light: expected TYPE:X,Y,Z[:R,G,B[:INTENSITY]], got '%s'",
                            text);
    if (strcmp(parts[0], "directional") == 0)
        light.type = SF_LIGHT_DIRECTIONAL;
    else if (strcmp(parts[0], "point") == 0)
        light.type = SF_LIGHT_POINT;
    else
        return sf_error_set(err, "--light: unknown type '%s' (expected directional or point)",
                            parts[0]);
    float *where = light.type == SF_LIGHT_DIRECTIONAL ? light.direction : light.position;
    if (!sf_parse_vector3("--light", parts[1], where, err) ||
        (parts[2] && !sf_parse_vector3("--light colour", parts[2], light.colour, err)) ||
        (parts[3] && !sf_parse_float("--light intensity", parts[3], 0, 1e9f,
                                     &light.intensity, err)))
        return false;
    if (light.type == SF_LIGHT_DIRECTIONAL && light.direction[0] == 0 &&
        light.direction[1] == 0 && light.direction[2] == 0)
        return sf_error_set(err, "--light: a directional light needs a non-zero direction");
    scene->lights[scene->light_count++] = light;
    return true;
}

static bool parse_size(const char *text, sf_scene *scene, sf_error *err)
{
    int width, height;
    char tail;
    if (sscanf(text, "%dx%d%c", &width, &height, &tail) != 2 || width < 1 ||
        height < 1 || width > 16384 || height > 16384)
        return sf_error_set(err, "--size: expected WIDTHxHEIGHT, each 1 to 16384, got '%s'",
                            text);
    scene->width = width;
    scene->height = height;
    return true;
}

static bool copy_path(const char *flag, const char *value, char *out, size_t size,
                      sf_error *err)
{
    if (strlen(value) >= size)
        return sf_error_set(err, "%s: path too long", flag);
    memcpy(out, value, strlen(value) + 1);
    return true;
}

static bool parse_options(int argc, char **argv, render_options *o, bool *help,
                          sf_error *err)
{
    sf_args args = {argc, argv, 0, "render"};
    sf_scene *scene = &o->scene;
    sf_render_settings *settings = &o->settings;
    bool ok = true;
    const char *value = NULL;
    while (ok && args.next < argc) {
        if (sf_args_flag(&args, "--help", NULL, &ok, err)) {
            *help = true;
            return true;
        } else if (sf_args_flag(&args, "--scene", &value, &ok, err)) {
            ok = ok && sf_scene_load_file(value, scene, err);
        } else if (sf_args_flag(&args, "--model", &value, &ok, err)) {
            ok = ok && copy_path("--model", value, scene->model, sizeof scene->model, err);
        } else if (sf_args_flag(&args, "--subdivide", &value, &ok, err)) {
            ok = ok && sf_parse_int("--subdivide", value, 0, 4, &scene->subdivide, err);
        } else if (sf_args_flag(&args, "--no-fit", NULL, &ok, err)) {
            scene->fit = 0;
        } else if (sf_args_flag(&args, "--env", &value, &ok, err)) {
            ok = ok && copy_path("--env", value, scene->environment_file,
                                 sizeof scene->environment_file, err);
        } else if (sf_args_flag(&args, "--env-intensity", &value, &ok, err)) {
            ok = ok && sf_parse_float("--env-intensity", value, 0, 1e6f,
                                      &scene->environment_intensity, err);
        } else if (sf_args_flag(&args, "--env-rotation", &value, &ok, err)) {
            ok = ok && sf_parse_float("--env-rotation", value, -3600, 3600,
                                      &scene->environment_rotation_degrees, err);
        } else if (sf_args_flag(&args, "--camera-position", &value, &ok, err)) {
            ok = ok && sf_parse_vector3("--camera-position", value, scene->camera.position, err);
        } else if (sf_args_flag(&args, "--camera-target", &value, &ok, err)) {
            ok = ok && sf_parse_vector3("--camera-target", value, scene->camera.target, err);
        } else if (sf_args_flag(&args, "--camera-up", &value, &ok, err)) {
            ok = ok && sf_parse_vector3("--camera-up", value, scene->camera.up, err);
        } else if (sf_args_flag(&args, "--fov", &value, &ok, err)) {
            ok = ok && sf_parse_float("--fov", value, 0.1f, 179.0f,
                                      &scene->camera.fov_y_degrees, err);
        } else if (sf_args_flag(&args, "--light", &value, &ok, err)) {
            if (ok && !o->lights_from_flags)
                scene->light_count = 0;
            o->lights_from_flags = 1;
            ok = ok && parse_light(value, scene, err);
        } else if (sf_args_flag(&args, "--no-lights", NULL, &ok, err)) {
            scene->light_count = 0;
        } else if (sf_args_flag(&args, "--size", &value, &ok, err)) {
            ok = ok && parse_size(value, scene, err);
        } else if (sf_args_flag(&args, "--albedo-map", &value, &ok, err)) {
            o->maps[SF_CHANNEL_ALBEDO] = value;
        } else if (sf_args_flag(&args, "--normal-map", &value, &ok, err)) {
            o->maps[SF_CHANNEL_NORMAL] = value;
        } else if (sf_args_flag(&args, "--specular-map", &value, &ok, err)) {
            o->maps[SF_CHANNEL_SPECULAR] = value;
        } else if (sf_args_flag(&args, "--albedo", &value, &ok, err)) {
            ok = ok && sf_parse_vector3("--albedo", value, o->albedo, err);
            o->has_albedo = 1;
        } else if (sf_args_flag(&args, "--specular", &value, &ok, err)) {
            ok = ok && sf_parse_float("--specular", value, 0, 1e3f, &settings->specular, err);
        } else if (sf_args_flag(&args, "--specular-exponent", &value, &ok, err)) {
            ok = ok && sf_parse_float("--specular-exponent", value, 1, 1e5f,
                                      &settings->specular_exponent, err);
        } else if (sf_args_flag(&args, "--normal-strength", &value, &ok, err)) {
            ok = ok && sf_parse_float("--normal-strength", value, 0, 100,
                                      &settings->normal_strength, err);
        } else if (sf_args_flag(&args, "--out", &value, &ok, err)) {
            o->out = value;
        } else if (sf_args_flag(&args, "--exposure", &value, &ok, err)) {
            ok = ok && sf_parse_float("--exposure", value, -32, 32, &settings->exposure, err);
        } else if (sf_args_flag(&args, "--display", &value, &ok, err)) {
            o->display = value;
        } else if (sf_args_flag(&args, "--view", &value, &ok, err)) {
            o->view = value;
        } else if (sf_args_flag(&args, "--gl", &value, &ok, err)) {
            ok = ok && sf_gl_preference_check(value, err);
            o->gl = value;
        } else {
            return sf_error_set(err, "render: unknown option '%s' (see skinforge render --help)",
                                argv[args.next]);
        }
    }
    return ok;
}

/* PNG or EXR, from the extension. */
static bool output_kind(const char *path, bool *exr, sf_error *err)
{
    const char *dot = strrchr(path, '.');
    *exr = dot && strcasecmp(dot, ".exr") == 0;
    if (*exr || (dot && strcasecmp(dot, ".png") == 0))
        return true;
    return sf_error_set(err, "%s: expected an output file ending in .png or .exr", path);
}

/* mkdir -p of the output's folder, so `--out out/x.png` works from a clean
 * checkout. */
static bool make_parent_folders(const char *path, sf_error *err)
{
    char folder[4096];
    sf_file_dirname(path, folder, sizeof folder);
    for (char *slash = folder + 1;; slash++) {
        char saved = *slash;
        if (saved != '/' && saved != '\0')
            continue;
        *slash = '\0';
        if (mkdir(folder, 0755) != 0 && errno != EEXIST)
            return sf_error_set(err, "%s: cannot create folder %s: %s", path, folder,
                                strerror(errno));
        *slash = saved;
        if (!saved)
            return true;
    }
}

/* Drops the alpha channel: renders are opaque (the environment is behind). */
static bool to_rgb(const sf_image *rgba, sf_image *rgb, sf_error *err)
{
    if (!sf_image_alloc(rgb, rgba->width, rgba->height, 3, rgba->type, err))
        return false;
    size_t sample = sf_pixel_type_size(rgba->type);
    size_t count = (size_t)rgba->width * rgba->height;
    const unsigned char *from = rgba->pixels;
    unsigned char *to = rgb->pixels;
    for (size_t i = 0; i < count; i++)
        memcpy(to + i * 3 * sample, from + i * 4 * sample, 3 * sample);
    return true;
}

/* Lists names for a message: "a, b, c". */
static void join_names(char *out, size_t size, int count,
                       const char *(*name)(const sf_colour_config *, const char *, int),
                       const sf_colour_config *colour, const char *display)
{
    out[0] = '\0';
    for (int i = 0; i < count; i++) {
        size_t used = strlen(out);
        snprintf(out + used, size - used, "%s%s", i ? ", " : "", name(colour, display, i));
    }
}

static const char *display_name_at(const sf_colour_config *colour, const char *unused, int i)
{
    (void)unused;
    return sf_colour_display_name(colour, i);
}

/* The display and view must exist in the config; said before any GL work,
 * with the names that do exist. */
static bool check_display_view(const sf_colour_config *colour, const char *display,
                               const char *view, sf_error *err)
{
    char names[512];
    int count = sf_colour_display_count(colour);
    bool found = !display;
    for (int i = 0; display && i < count; i++)
        found |= strcmp(display, sf_colour_display_name(colour, i)) == 0;
    if (!found) {
        join_names(names, sizeof names, count, display_name_at, colour, NULL);
        return sf_error_set(err, "--display '%s': the colour config (%s) has the displays: %s",
                            display, sf_colour_config_source(colour), names);
    }
    if (!display)
        display = sf_colour_default_display(colour);
    count = sf_colour_view_count(colour, display);
    found = !view;
    for (int i = 0; view && i < count; i++)
        found |= strcmp(view, sf_colour_view_name(colour, display, i)) == 0;
    if (!found) {
        join_names(names, sizeof names, count, sf_colour_view_name, colour, display);
        return sf_error_set(err, "--view '%s': display '%s' has the views: %s", view,
                            display, names);
    }
    return true;
}

/* Everything after the options: inputs first (so a bad file fails before
 * any GL work), then the frame, then one atomic write. */
static bool render(render_options *o, sf_error *err)
{
    const sf_scene *scene = &o->scene;
    const char *out = o->out ? o->out : "render.png";
    bool exr;
    if (!output_kind(out, &exr, err))
        return false;

    sf_mesh mesh = {0};
    sf_environment environment = {0};
    sf_colour_config *colour = NULL;
    sf_gl_context *context = NULL;
    sf_renderer *renderer = NULL;
    sf_texture_set set;
    sf_texture_set_defaults(&set);
    sf_image frame = {0}, rgb = {0};
    bool ok = false;

    if (!(colour = sf_colour_config_load(err)) ||
        !check_display_view(colour, o->display, o->view, err))
        goto done;
    sf_mesh_load_desc mesh_desc = {
        .path = scene->model, .no_fit = !scene->fit, .subdivide = scene->subdivide};
    if (!sf_mesh_open(&mesh_desc, &mesh, err))
        goto done;
    if (scene->environment_file[0] ? !sf_environment_load(scene->environment_file, &environment, err)
                                : !sf_environment_make_studio(0, &environment, err))
        goto done;
    if (!(context = sf_gl_context_create(&(sf_gl_context_desc){.preference = o->gl}, err)))
        goto done;
    sf_renderer_desc renderer_desc = {.colour = colour, .display = o->display, .view = o->view};
    if (!(renderer = sf_renderer_create(&renderer_desc, err)))
        goto done;
    for (int c = 0; c < SF_CHANNEL_COUNT; c++)
        if (o->maps[c] && !sf_texture_set_load_image(&set, c, o->maps[c], colour, err))
            goto done;
    if (o->has_albedo)
        memcpy(set.constants[SF_CHANNEL_ALBEDO], o->albedo, sizeof o->albedo);
    sf_renderer_set_texture_set(renderer, &set);
    if (!sf_renderer_set_mesh(renderer, &mesh, err) ||
        !sf_renderer_set_environment(renderer, &environment, err) ||
        !sf_renderer_draw(renderer, scene, &o->settings, err))
        goto done;
    if (!(exr ? sf_renderer_read_linear(renderer, &frame, err)
              : sf_renderer_read_display(renderer, &frame, err)))
        goto done;
    ok = to_rgb(&frame, &rgb, err) && make_parent_folders(out, err) &&
         sf_image_write(out, &rgb, &(sf_image_write_desc){.file_type = exr ? SF_PIXEL_HALF : SF_PIXEL_U8},
                        err);
    if (ok)
        printf("wrote %s (%dx%d, %s, %s)\n", out, rgb.width, rgb.height,
               sf_gl_context_backend(context),
               exr ? "scene-linear" : "display-referred");
done:
    sf_image_free(&rgb);
    sf_image_free(&frame);
    if (context) {
        sf_texture_set_release(&set);
        sf_renderer_destroy(renderer);
        sf_gl_context_destroy(context);
    }
    sf_colour_config_free(colour);
    sf_environment_free(&environment);
    sf_mesh_free(&mesh);
    return ok;
}

int sf_command_render(int argc, char **argv)
{
    render_options options = {.settings = sf_render_settings_defaults()};
    sf_scene_defaults(&options.scene);
    sf_error err = {{0}};
    bool help = false;
    if (!parse_options(argc, argv, &options, &help, &err))
        return sf_cli_fail(&err);
    if (help) {
        fputs(usage, stdout);
        return 0;
    }
    return render(&options, &err) ? 0 : sf_cli_fail(&err);
}
