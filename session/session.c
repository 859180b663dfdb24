/* Everything a frame needs, open at once (include/skinforge/sf_session.h). */
#include "sf_session.h"
#include "sf_file.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

/* PNG or EXR, from the extension. */
bool sf_output_kind(const char *path, bool *exr, sf_error *err)
{
    const char *dot = strrchr(path, '.');
    *exr = dot && strcasecmp(dot, ".exr") == 0;
    if (*exr || (dot && strcasecmp(dot, ".png") == 0))
        return true;
    return sf_error_set(err, "%s: expected an output file ending in .png or .exr", path);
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
        return sf_error_set(err, "--display-view '%s': display '%s' has the views: %s", view,
                            display, names);
    }
    return true;
}

/* The scene and settings given, or the defaults (made in *defaults) where
 * none is: the one place that decides them, for a descriptor and for
 * sf_session_draw (which then copies nothing a frame). */
static const sf_scene *scene_or_defaults(const sf_scene *given, sf_scene *defaults)
{
    if (given)
        return given;
    sf_scene_defaults(defaults);
    return defaults;
}

static const sf_render_settings *settings_or_defaults(const sf_render_settings *given,
                                                      sf_render_settings *defaults)
{
    if (given)
        return given;
    *defaults = sf_render_settings_defaults();
    return defaults;
}

/* How the scene's model is loaded: path, fit, subdivision, unit. */
static sf_mesh_load_desc scene_mesh_desc(const sf_scene *scene)
{
    return (sf_mesh_load_desc){.path = scene->model, .no_fit = !scene->fit,
                               .subdivide = scene->subdivide, .unit_mm = scene->unit_mm};
}

bool sf_session_open(sf_session *session, const sf_session_desc *desc, sf_error *err)
{
    memset(session, 0, sizeof *session);
    sf_texture_set_defaults(&session->set);
    sf_texture_set_defaults(&session->maps);
    session->set.owns_textures = 0; /* the generator's and session->maps' */
    sf_scene default_scene;
    sf_render_settings default_settings;
    const sf_scene *scene = scene_or_defaults(desc->scene, &default_scene);
    const sf_render_settings *settings = settings_or_defaults(desc->settings, &default_settings);
    sf_mesh_load_desc mesh_desc = scene_mesh_desc(scene);
    bool ok =
        (session->colour = sf_colour_config_load(err)) &&
        check_display_view(session->colour, desc->display, desc->view, err) &&
        sf_mesh_open(&mesh_desc, &session->mesh, err) &&
        (scene->environment_file[0]
             ? sf_environment_load(scene->environment_file, &session->environment, err)
             : sf_environment_make_studio(0, &session->environment, err)) &&
        (desc->current_context
             ? sf_gl_load(desc->current_context, err)
             : (session->context = sf_gl_context_create(&desc->context, err)) != NULL) &&
        (session->renderer = sf_renderer_create(
             &(sf_renderer_desc){.colour = session->colour, .display = desc->display,
                                 .view = desc->view},
             err));
    /* From here on the GL objects are made: close must release them. */
    session->gl_open = ok || session->context;
    if (ok && desc->preset) {
        /* Generated straight into GL textures: no file round trip. */
        sf_generate_desc generate;
        ok = sf_session_generate_desc(session, desc, desc->preset, desc->texture_size,
                                      &generate, err) &&
             (session->generator = sf_generator_create(session->colour, err)) &&
             sf_generator_run(session->generator, desc->preset, &generate, &session->set,
                              &session->generated, err);
    }
    for (int c = 0; ok && c < SF_CHANNEL_COUNT; c++)
        ok = !desc->maps[c] ||
             sf_texture_set_load_image(&session->maps, c, desc->maps[c], session->colour, err);
    if (ok)
        sf_session_lay_maps(session, desc);
    ok = ok && sf_renderer_set_mesh(session->renderer, &session->mesh, err) &&
         (sf_renderer_set_environment(session->renderer, &session->environment, err) ||
          sf_error_prefix(err, "%s", scene->environment_file[0] ? scene->environment_file
                                                                : "studio"));
    if (ok && !session->mesh_maps && sf_render_settings_need_bakes(settings))
        ok = sf_session_bake(session, desc, err);
    if (!ok) {
        sf_session_close(session);
        return false;
    }
    sf_renderer_set_texture_set(session->renderer, &session->set);
    return true;
}

bool sf_session_draw(sf_session *session, const sf_scene *scene,
                     const sf_render_settings *settings, sf_error *err)
{
    sf_scene default_scene;
    sf_render_settings default_settings;
    return sf_renderer_draw(session->renderer, scene_or_defaults(scene, &default_scene),
                            settings_or_defaults(settings, &default_settings), err);
}

bool sf_session_set_model(sf_session *session, const sf_session_desc *desc, sf_error *err)
{
    sf_mesh mesh;
    sf_scene default_scene;
    sf_mesh_load_desc mesh_desc = scene_mesh_desc(scene_or_defaults(desc->scene, &default_scene));
    if (!sf_mesh_open(&mesh_desc, &mesh, err))
        return false;
    if (!sf_renderer_set_mesh(session->renderer, &mesh, err)) {
        sf_mesh_free(&mesh);
        return false;
    }
    sf_mesh_free(&session->mesh);
    session->mesh = mesh;
    /* Maps of the old mesh would shade the new one wrongly. */
    return !session->mesh_maps || sf_session_bake(session, desc, err);
}

bool sf_session_bake(sf_session *session, const sf_session_desc *desc, sf_error *err)
{
    int texture_size = desc->texture_size ? desc->texture_size
                       : desc->preset     ? sf_preset_resolution(desc->preset)
                                          : SF_BAKE_DEFAULT_SIZE;
    sf_render_settings default_settings;
    int lightmap_size = settings_or_defaults(desc->settings, &default_settings)->lightmap_size;
    sf_mesh_bake_desc bake = desc->bake;
    bake.size = sf_model_bakes_size(&desc->bake, texture_size > lightmap_size ? texture_size
                                                                               : lightmap_size);
    if (!sf_model_bakes_update(&session->bakes, &session->mesh, &bake, err)) {
        sf_scene default_scene;
        return sf_error_prefix(err, "%s", scene_or_defaults(desc->scene, &default_scene)->model);
    }
    session->mesh_maps = &session->bakes.maps;
    if (session->renderer)
        sf_renderer_set_mesh_maps(session->renderer, session->mesh_maps);
    return true;
}

bool sf_render_settings_need_bakes(const sf_render_settings *settings)
{
    sf_ao_mode ao = sf_ao_mode_resolve(settings->ao, settings->shading);
    sf_render_view view = settings->view;
    return (settings->effects.ssao && (ao == SF_AO_BAKED || ao == SF_AO_BAKED_GTAO)) ||
           view == SF_VIEW_BAKE_AO || view == SF_VIEW_BAKE_BENT_NORMAL ||
           view == SF_VIEW_BAKE_THICKNESS || view == SF_VIEW_BAKE_CURVATURE;
}

bool sf_session_generate_desc(sf_session *session, const sf_session_desc *desc,
                              const sf_preset *preset, int size, sf_generate_desc *out,
                              sf_error *err)
{
    *out = (sf_generate_desc){.size = size};
    if (!sf_preset_uses_mesh_maps(preset))
        return true;
    if (!sf_session_bake(session, desc, err))
        return false;
    out->mesh_maps = session->mesh_maps;
    return true;
}

bool sf_session_size_note(const sf_session *session, const sf_session_desc *desc, char *note,
                          size_t note_size)
{
    sf_scene default_scene;
    sf_render_settings default_settings;
    const sf_scene *scene = scene_or_defaults(desc->scene, &default_scene);
    if (settings_or_defaults(desc->settings, &default_settings)->shading != SF_SHADING_SKIN ||
        scene->unit_mm > 0)
        return false;
    sf_mesh_bounds bounds = sf_mesh_compute_bounds(&session->mesh);
    float height_mm = (bounds.max[1] - bounds.min[1]) * sf_mesh_mm_per_unit(&session->mesh);
    if (height_mm <= 3000.0f && height_mm >= 10.0f)
        return false;
    snprintf(note, note_size, "%s is %.4g mm tall at %.4g mm per file unit; skin scatters "
             "about a millimetre, so give its unit (--unit-mm, model.unit_mm)",
             scene->model, height_mm, 1000.0f * session->mesh.metres_per_unit);
    return true;
}

void sf_session_close(sf_session *session)
{
    if (session->gl_open) {
        sf_texture_set_release(&session->maps);
        sf_model_bakes_release(&session->bakes);
        sf_generator_destroy(session->generator);
        sf_renderer_destroy(session->renderer);
        sf_gl_context_destroy(session->context);
    }
    sf_colour_config_free(session->colour);
    sf_environment_free(&session->environment);
    sf_mesh_free(&session->mesh);
    memset(session, 0, sizeof *session);
}

void sf_session_lay_maps(sf_session *session, const sf_session_desc *desc)
{
    for (int c = 0; c < SF_CHANNEL_COUNT; c++)
        if (session->maps.textures[c])
            session->set.textures[c] = session->maps.textures[c];
    if (desc->albedo)
        memcpy(session->set.constants[SF_CHANNEL_ALBEDO], desc->albedo, 3 * sizeof(float));
}

bool sf_session_write(sf_session *session, const char *path, sf_error *err)
{
    bool exr;
    if (!sf_output_kind(path, &exr, err))
        return false;
    sf_image frame = {0}, rgb = {0};
    bool ok = (exr ? sf_renderer_read_linear(session->renderer, &frame, err)
                   : sf_renderer_read_display(session->renderer, &frame, err)) &&
              to_rgb(&frame, &rgb, err) && sf_file_make_parent_folders(path, err) &&
              sf_image_write(path, &rgb,
                             &(sf_image_write_desc){.file_type = exr ? SF_PIXEL_HALF : SF_PIXEL_U8},
                             err);
    sf_image_free(&frame);
    sf_image_free(&rgb);
    return ok;
}
