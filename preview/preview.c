/* The preview's frame loop and its actions (preview/preview.h).
 *
 * One frame: poll the window, run the script's actions that are due, move
 * the camera and lights from the mouse, reload the preset when its file was
 * saved (or regenerate after an edit: the generator's cache re-runs only
 * the nodes downstream of it), draw through the renderer, copy the
 * presented view into the window, draw the panel over it, swap. */
#include "preview.h"
#include "sf_file.h"
#include <glad/gl.h>
#include "sf_preview.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

void preview_report(preview *p, const char *format, ...)
{
    va_list args;
    va_start(args, format);
    vsnprintf(p->status, sizeof p->status, format, args);
    va_end(args);
    printf("preview: %s\n", p->status);
    fflush(stdout);
}

/* --- The preset -------------------------------------------------------------- */

/* Runs the generator into the session's set; on failure the set is left as
 * it was (sf_generator_run), so the last good skin stays on screen. The
 * generator is made on first use: a preview opened on no preset, or on one
 * that did not load, has none yet. */
static bool generate(preview *p, const sf_preset *preset, sf_error *err)
{
    if (!p->session.generator &&
        !(p->session.generator = sf_generator_create(p->session.colour, err)))
        return false;
    double start = sf_seconds_now();
    sf_generate_desc desc;
    if (!sf_session_generate_desc(&p->session, &p->session_desc, preset, p->texture_size,
                                  &desc, err) ||
        !sf_generator_run(p->session.generator, preset, &desc, &p->session.set,
                          &p->last_generate, err))
        return false;
    sf_session_lay_maps(&p->session, &p->session_desc);
    glFinish(); /* the wall time is the measure (llvmpipe's timer queries are not) */
    p->last_generate_ms = (sf_seconds_now() - start) * 1e3;
    return true;
}

/* The skin values the reloaded file changed, and only those: what the
 * sliders set stays unless the file now says otherwise. */
static void apply_changed_skin(preview *p, const sf_preset *before, const sf_preset *after)
{
    sf_texture_set old_skin, new_skin, changed;
    sf_texture_set_defaults(&old_skin);
    sf_texture_set_defaults(&new_skin);
    sf_texture_set_defaults(&changed);
    if (before)
        sf_preset_skin(before, &old_skin);
    sf_preset_skin(after, &new_skin);
    for (int k = 0; k < SF_SKIN_KEY_COUNT; k++) {
        unsigned bit = 1u << k;
        if ((new_skin.skin_set & bit) &&
            (!(old_skin.skin_set & bit) ||
             memcmp(old_skin.skin[k], new_skin.skin[k], sizeof new_skin.skin[k]) != 0)) {
            memcpy(changed.skin[k], new_skin.skin[k], sizeof new_skin.skin[k]);
            changed.skin_set |= bit;
        }
    }
    sf_render_settings_apply_texture_set(&p->settings, &changed);
    p->settings.profile = new_skin.profile; /* none given: d'Eon's again */
}

static bool reload_failed(preview *p, sf_error *err)
{
    snprintf(p->preset_error, sizeof p->preset_error, "%s", err->message);
    preview_report(p, "reload failed, the last good skin stays: %s", err->message);
    return false;
}

/* A preset that loaded and generated takes the place of the shown one:
 * the skin values it gives over those of `before` (NULL: all it gives). */
static void take_preset(preview *p, sf_preset *fresh, const sf_preset *before)
{
    apply_changed_skin(p, before, fresh);
    sf_preset_free(p->preset);
    p->preset = fresh;
    p->preset_error[0] = '\0';
    p->preset_edited = false;
}

/* "skinforge preview - PATH" (path may be NULL). */
static void window_title(const char *path, char *out, size_t size)
{
    snprintf(out, size, "skinforge preview%s%s", path ? " - " : "", path ? path : "");
}

bool preview_reload(preview *p, double saved_at, sf_error *err)
{
    if (!p->preset_path[0])
        return sf_error_set(err, "reload: the preview has no preset (give one: skinforge "
                            "preview PRESET)");
    sf_preset *fresh = sf_preset_load(p->preset_path, err);
    if (!fresh)
        return reload_failed(p, err);
    if (!generate(p, fresh, err)) {
        sf_preset_free(fresh);
        return reload_failed(p, err);
    }
    take_preset(p, fresh, p->preset);
    p->reload_started = saved_at; /* the frame that shows it ends the measure */
    return true;
}

bool preview_open_preset(preview *p, const char *path, sf_error *err)
{
    sf_preset *opened = sf_preset_load(path, err);
    if (!opened)
        return false;
    sf_file_watch watch = {.descriptor = -1};
    if (!sf_file_watch_open(&watch, path, err) || !generate(p, opened, err)) {
        sf_file_watch_close(&watch);
        sf_preset_free(opened);
        return false;
    }
    sf_file_watch_close(&p->watch);
    p->watch = watch;
    take_preset(p, opened, NULL);
    snprintf(p->preset_path, sizeof p->preset_path, "%s", path);
    snprintf(p->save_path, sizeof p->save_path, "%s", path);
    if (p->windowed) {
        char title[4200];
        window_title(path, title, sizeof title);
        glfwSetWindowTitle(sf_gl_context_window(p->session.context), title);
    }
    preview_report(p, "opened %s (%d nodes)", path, p->last_generate.nodes);
    return true;
}

bool preview_replace_preset(preview *p, const char *source, sf_error *err)
{
    if (!p->preset_path[0])
        return sf_error_set(err, "replace_preset: the preview has no preset");
    char *text;
    size_t size;
    if (!sf_file_read(source, &text, &size, err))
        return false;
    /* As an editor saves: a whole new file renamed over the old one. */
    p->saved_at = sf_seconds_now();
    bool ok = sf_file_write_atomic(p->preset_path, text, size, err);
    free(text);
    return ok;
}

bool preview_save_preset(preview *p, const char *path, sf_error *err)
{
    if (!p->preset)
        return sf_error_set(err, "save: the preview has no preset");
    /* Skin sliders moved away from what the preset gives are saved with it. */
    sf_texture_set given;
    sf_texture_set_defaults(&given);
    sf_preset_skin(p->preset, &given);
    sf_render_settings defaults = sf_render_settings_defaults();
    for (int k = 0; k < SF_SKIN_KEY_COUNT; k++) {
        const float *now = sf_render_settings_skin_field(&p->settings, (sf_skin_key)k);
        const float *base = given.skin_set & (1u << k)
                                ? given.skin[k]
                                : sf_render_settings_skin_field(&defaults, (sf_skin_key)k);
        if (memcmp(now, base, sizeof(float) * (size_t)sf_skin_key_components(k)) != 0)
            sf_preset_set_skin(p->preset, (sf_skin_key)k, now);
    }
    if (!sf_preset_save(p->preset, path, err))
        return false;
    preview_report(p, "saved %s", path ? path : p->preset_path);
    return true;
}

bool preview_write_textures(preview *p, const char *folder, bool exr, sf_error *err)
{
    if (!folder || !folder[0])
        return sf_error_set(err, "write textures: give a folder");
    sf_texture_set_write_desc desc = {
        .folder = folder, .exr = exr,
        .preset = p->preset ? sf_preset_name(p->preset) : "",
        .seed = p->preset ? sf_preset_seed(p->preset) : 0};
    if (!sf_texture_set_write(&p->session.set, p->session.colour, &desc, err))
        return false;
    preview_report(p, "wrote the texture set to %s", folder);
    return true;
}

/* --- View, camera, lights ------------------------------------------------------ */

bool preview_set_view(preview *p, const char *name, sf_error *err)
{
    sf_render_view view;
    if (!sf_render_view_from_name(name, &view))
        return sf_error_set(err, "view '%s': no such view", name);
    p->settings.view = view;
    return true;
}

void preview_cycle_view(preview *p, int step)
{
    p->settings.view = (sf_render_view)((p->settings.view + step + SF_VIEW_COUNT) % SF_VIEW_COUNT);
}

bool preview_set_display_view(preview *p, int index, sf_error *err)
{
    const char *display = p->options->display ? p->options->display
                                              : sf_colour_default_display(p->session.colour);
    if (index < 0 || index >= sf_colour_view_count(p->session.colour, display))
        return sf_error_set(err, "display view %d: display '%s' has %d", index, display,
                            sf_colour_view_count(p->session.colour, display));
    if (!sf_renderer_set_display(p->session.renderer, p->session.colour, display,
                                 sf_colour_view_name(p->session.colour, display, index), err))
        return false;
    p->display_view = index;
    return true;
}

void preview_frame_model(preview *p)
{
    sf_orbit_camera_frame(&p->orbit, &p->bounds);
}

void preview_reset_camera(preview *p)
{
    p->orbit = p->orbit_at_start;
}

bool preview_add_light(preview *p, sf_error *err)
{
    if (p->scene.light_count == SF_MAX_LIGHTS)
        return sf_error_set(err, "add light: at most %d lights", SF_MAX_LIGHTS);
    /* From the upper left behind the camera, white. */
    p->scene.lights[p->scene.light_count++] = (sf_light){
        .type = SF_LIGHT_DIRECTIONAL, .direction = {0.5f, -0.5f, -0.7071f},
        .colour = {1, 1, 1}, .intensity = 1};
    return true;
}

void preview_remove_light(preview *p, int index)
{
    if (index < 0 || index >= p->scene.light_count)
        return;
    memmove(&p->scene.lights[index], &p->scene.lights[index + 1],
            (size_t)(p->scene.light_count - index - 1) * sizeof p->scene.lights[0]);
    p->scene.light_count--;
}

void preview_rotate_light(preview *p, int index, float yaw_degrees, float pitch_degrees)
{
    if (index < 0 || index >= p->scene.light_count)
        return;
    sf_light *light = &p->scene.lights[index];
    /* A directional light turns its direction; a point light moves about
     * the camera's target. */
    float v[3];
    for (int i = 0; i < 3; i++)
        v[i] = light->type == SF_LIGHT_DIRECTIONAL ? light->direction[i]
                                                   : light->position[i] - p->orbit.target[i];
    float length = sqrtf(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    if (length <= 0)
        return;
    const float degrees = 3.14159265358979f / 180.0f;
    float azimuth = atan2f(v[0], v[2]) + yaw_degrees * degrees;
    float elevation = asinf(fmaxf(-1, fminf(1, v[1] / length))) + pitch_degrees * degrees;
    elevation = fmaxf(-89 * degrees, fminf(89 * degrees, elevation));
    v[0] = length * cosf(elevation) * sinf(azimuth);
    v[1] = length * sinf(elevation);
    v[2] = length * cosf(elevation) * cosf(azimuth);
    for (int i = 0; i < 3; i++) {
        if (light->type == SF_LIGHT_DIRECTIONAL)
            light->direction[i] = v[i];
        else
            light->position[i] = p->orbit.target[i] + v[i];
    }
}

/* --- Screenshots ------------------------------------------------------------------ */

static unsigned shown_framebuffer(const preview *p)
{
    return p->windowed ? 0 : p->headless_framebuffer;
}

/* The window as it is, panel included (PNG). */
static bool write_window(preview *p, const char *path, sf_error *err)
{
    sf_image rgba = {0}, rgb = {0};
    bool ok = sf_image_alloc(&rgba, p->width, p->height, 4, SF_PIXEL_U8, err) &&
              sf_image_alloc(&rgb, p->width, p->height, 3, SF_PIXEL_U8, err);
    if (ok) {
        glBindFramebuffer(GL_READ_FRAMEBUFFER, shown_framebuffer(p));
        glPixelStorei(GL_PACK_ALIGNMENT, 1);
        glReadPixels(0, 0, p->width, p->height, GL_RGBA, GL_UNSIGNED_BYTE, rgba.pixels);
        glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
        sf_image_flip_rows(&rgba);
        const unsigned char *from = rgba.pixels;
        unsigned char *to = rgb.pixels;
        for (size_t i = 0; i < (size_t)p->width * p->height; i++)
            memcpy(to + i * 3, from + i * 4, 3);
        ok = sf_file_make_parent_folders(path, err) && sf_image_write(path, &rgb, NULL, err);
    }
    sf_image_free(&rgba);
    sf_image_free(&rgb);
    return ok;
}

bool preview_screenshot(preview *p, const char *path, int width, int height, bool with_panel,
                        sf_error *err)
{
    bool exr;
    if (!path || !path[0])
        return sf_error_set(err, "screenshot: give a file name (.png or .exr)");
    if (!sf_output_kind(path, &exr, err))
        return false;
    if ((width || height) && (width < 16 || height < 16 || width > 16384 || height > 16384))
        return sf_error_set(err, "%s: a screenshot size of %dx%d (expected 16 to 16384 each, "
                            "or 0x0 for the view's)", path, width, height);
    bool view_size = (!width && !height) || (width == p->view_width && height == p->height);
    if (with_panel) {
        if (exr || !view_size)
            return sf_error_set(err, "%s: a screenshot of the whole window is a PNG of its "
                                "size", path);
        if (!write_window(p, path, err))
            return false;
    } else {
        if (!view_size) {
            /* Drawn again at the size asked for; the next frame is the
             * window's again. */
            sf_scene scene = p->scene;
            scene.width = width, scene.height = height;
            if (!sf_renderer_draw(p->session.renderer, &scene, &p->settings, err))
                return false;
        }
        if (!sf_session_write(&p->session, path, err))
            return false;
    }
    int shot_width = with_panel ? p->width : view_size ? p->view_width : width;
    preview_report(p, "wrote %s (%dx%d%s)", path, shot_width, view_size ? p->height : height,
                   with_panel ? ", the whole window" : "");
    return true;
}

/* --- Reports ---------------------------------------------------------------------- */

static double resident_mib(void)
{
    FILE *statm = fopen("/proc/self/statm", "r");
    long pages = 0, resident = 0;
    if (statm && fscanf(statm, "%ld %ld", &pages, &resident) != 2)
        resident = 0;
    if (statm)
        fclose(statm);
    return (double)resident * (double)sysconf(_SC_PAGESIZE) / 1048576.0;
}

/* The GL textures alive: the names below a new one's that are textures.
 * Mesa hands names out in increasing order and never again
 * (tests/test_composition.c), so every texture of the renderer, the
 * generator and the panel is counted; a driver that reuses freed names
 * would show only those below its lowest free one. */
static int live_textures(void)
{
    GLuint probe;
    glCreateTextures(GL_TEXTURE_2D, 1, &probe);
    int alive = 0;
    for (GLuint name = 1; name < probe; name++)
        alive += glIsTexture(name) == GL_TRUE;
    glDeleteTextures(1, &probe);
    return alive;
}

void preview_print_report(preview *p)
{
    sf_renderer_counters counters = sf_renderer_get_counters(p->session.renderer);
    char errors[64] = "GL errors not counted (no --gl-debug)";
    if (p->gl_debug)
        snprintf(errors, sizeof errors, "%lu GL errors",
                 sf_gl_context_errors(p->session.context, NULL, 0));
    printf("preview: frame %ld: resident %.1f MiB, renderer made %lu GL objects and linked %lu "
           "programs, %d GL textures alive, %s\n",
           p->frames, resident_mib(), counters.gl_objects_created, counters.programs_linked,
           live_textures(), errors);
}

/* --- Input ------------------------------------------------------------------------ */

void preview_report_failure(preview *p, bool ok, const sf_error *err)
{
    if (!ok)
        preview_report(p, "%s", err->message);
}

static void handle_input(preview *p, float seconds)
{
    sf_ui_input in = sf_ui_get_input(p->ui);
    float scale = 180.0f / (p->height > 0 ? p->height : 720); /* degrees per pixel */
    if (in.left && in.shift)
        preview_rotate_light(p, 0, in.mouse_dx * scale, -in.mouse_dy * scale);
    else if (in.left)
        sf_orbit_camera_rotate(&p->orbit, -in.mouse_dx * scale, in.mouse_dy * scale);
    if (in.right || in.middle)
        sf_orbit_camera_pan(&p->orbit, -in.mouse_dx / p->height, in.mouse_dy / p->height);
    if (in.wheel != 0)
        sf_orbit_camera_zoom(&p->orbit, powf(0.9f, in.wheel));
    if (p->turntable)
        sf_orbit_camera_rotate(&p->orbit, 30.0f * seconds, 0);

    sf_error err = {0};
    if (sf_ui_key_pressed(p->ui, GLFW_KEY_F1) || sf_ui_typed(p->ui, '?'))
        p->help_open = !p->help_open;
    if (sf_ui_key_pressed(p->ui, GLFW_KEY_F))
        preview_frame_model(p);
    if (sf_ui_key_pressed(p->ui, GLFW_KEY_R) && !in.control)
        preview_reset_camera(p);
    if (sf_ui_key_pressed(p->ui, GLFW_KEY_T))
        p->turntable = !p->turntable;
    if (sf_ui_key_pressed(p->ui, GLFW_KEY_V))
        preview_cycle_view(p, in.shift ? -1 : 1);
    if (sf_ui_key_pressed(p->ui, GLFW_KEY_F12))
        p->screenshot_requested = true;
    if (sf_ui_key_pressed(p->ui, GLFW_KEY_R) && in.control && p->preset_path[0])
        preview_reload(p, sf_seconds_now(), &err); /* it reports how it went */
    if (sf_ui_key_pressed(p->ui, GLFW_KEY_S) && in.control)
        preview_report_failure(p, preview_save_preset(p, p->save_path, &err), &err);
    if (sf_ui_key_pressed(p->ui, GLFW_KEY_E) && in.control)
        preview_report_failure(
            p, preview_write_textures(p, p->textures_path, p->textures_exr, &err), &err);
    if (sf_ui_key_pressed(p->ui, GLFW_KEY_Q) && in.control)
        p->quit = true;
    if (sf_ui_key_pressed(p->ui, GLFW_KEY_TAB))
        p->panel_shown = !p->panel_shown;
    if (sf_ui_key_pressed(p->ui, GLFW_KEY_ESCAPE))
        p->help_open = false;
}

/* --- The frame ------------------------------------------------------------------ */

/* Offscreen, the window is a framebuffer of its size. */
static bool ensure_headless_framebuffer(preview *p, sf_error *err)
{
    if (p->windowed || p->headless_framebuffer)
        return true;
    glCreateTextures(GL_TEXTURE_2D, 1, &p->headless_colour);
    glTextureStorage2D(p->headless_colour, 1, GL_RGBA8, p->width, p->height);
    glCreateFramebuffers(1, &p->headless_framebuffer);
    glNamedFramebufferTexture(p->headless_framebuffer, GL_COLOR_ATTACHMENT0, p->headless_colour, 0);
    if (glCheckNamedFramebufferStatus(p->headless_framebuffer, GL_FRAMEBUFFER) !=
        GL_FRAMEBUFFER_COMPLETE)
        return sf_error_set(err, "preview: the offscreen framebuffer is incomplete");
    return true;
}

/* The wall time from the previous frame's start to this one's (what the
 * frame rate counts), and the GPU times of the newest frame the GPU has
 * finished: a frame or two behind, so that the loop never waits for the
 * GPU and the GPU never waits for the loop. */
static void record_timings(preview *p, float seconds)
{
    sf_frame_timings finished;
    if (sf_renderer_finished_timings(p->session.renderer, &finished))
        p->timings = finished;
    p->frame_gpu_ms[p->history_at] = (float)p->timings.frame_gpu_ms;
    p->frame_wall_ms[p->history_at] = seconds * 1e3f;
    p->history_at = (p->history_at + 1) % PREVIEW_HISTORY;
}

/* Files dropped on the window: the first is opened in the next frame (a
 * callback is no place to generate a skin). */
static void dropped(GLFWwindow *window, int count, const char **paths)
{
    preview *p = glfwGetWindowUserPointer(window);
    if (count > 0)
        snprintf(p->dropped_path, sizeof p->dropped_path, "%s", paths[0]);
}

/* A preset file dropped on the window opens; a save of the preset file
 * reloads it; an edit in the panel or a script regenerates the skin.
 * Failures show in the panel (the last good skin stays). */
static void take_preset_changes(preview *p, double now)
{
    sf_error err = {0};
    if (p->dropped_path[0]) {
        preview_report_failure(p, preview_open_preset(p, p->dropped_path, &err), &err);
        p->dropped_path[0] = '\0';
    } else if (sf_file_watch_saved(&p->watch)) {
        double saved_at = p->saved_at > 0 ? p->saved_at : now;
        p->saved_at = 0;
        preview_reload(p, saved_at, &err);
    } else if (p->preset_edited) {
        p->preset_edited = false;
        if (generate(p, p->preset, &err))
            p->preset_error[0] = '\0';
        else
            reload_failed(p, &err);
    }
}

/* The frame drawn into the window: the view right of the panel, the panel
 * over a cleared strip, then a screenshot the panel or F12 asked for. */
static void show(preview *p)
{
    unsigned framebuffer = shown_framebuffer(p);
    sf_renderer_blit(p->session.renderer, framebuffer, p->view_x, 0, p->view_width, p->height);
    if (p->view_x > 0) {
        /* Under the panel: what the last frames left there would show through. */
        static const float panel_background[4] = {0.06f, 0.06f, 0.07f, 1};
        glEnable(GL_SCISSOR_TEST);
        glScissor(0, 0, p->view_x, p->height);
        glClearNamedFramebufferfv(framebuffer, GL_COLOR, 0, panel_background);
        glDisable(GL_SCISSOR_TEST);
    }
    preview_panel(p);
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
    glViewport(0, 0, p->width, p->height);
    sf_ui_render(p->ui);
    if (p->screenshot_requested) {
        p->screenshot_requested = false;
        sf_error err = {0};
        preview_report_failure(p,
                               preview_screenshot(p, p->screenshot_path, p->screenshot_size[0],
                                                  p->screenshot_size[1], p->screenshot_panel,
                                                  &err),
                               &err);
    }
}

static bool frame(preview *p, sf_error *err)
{
    double now = sf_seconds_now();
    float seconds = (float)(now - p->last_frame);
    if (p->windowed) {
        GLFWwindow *window = sf_gl_context_window(p->session.context);
        glfwPollEvents();
        if (glfwWindowShouldClose(window))
            p->quit = true;
        glfwGetFramebufferSize(window, &p->width, &p->height);
        if (p->width <= 0 || p->height <= 0) { /* minimised */
            glfwWaitEvents();
            return true;
        }
        int window_width, window_height;
        glfwGetWindowSize(window, &window_width, &window_height);
        p->framebuffer_scale = window_width > 0 ? (float)p->width / window_width : 1;
    }
    p->view_x = (int)lrintf(preview_panel_width(p) * p->framebuffer_scale);
    if (p->view_x > p->width - 16)
        p->view_x = p->width > 16 ? p->width - 16 : 0;
    p->view_width = p->width - p->view_x;
    sf_ui_begin_frame(p->ui, p->width, p->height, seconds);
    if (p->script && !preview_script_step(p->script, p, err))
        return false;
    handle_input(p, seconds);

    take_preset_changes(p, now);
    sf_orbit_camera_to(&p->orbit, &p->scene.camera);
    p->scene.width = p->view_width;
    p->scene.height = p->height;
    /* The panel or a script may turn on a mode or view that reads the
     * bakes: made the first time one does (then kept). */
    if (!p->session.mesh_maps && sf_render_settings_need_bakes(&p->settings) &&
        !sf_session_bake(&p->session, &p->session_desc, err))
        return false;
    if (!sf_renderer_draw(p->session.renderer, &p->scene, &p->settings, err) ||
        !ensure_headless_framebuffer(p, err))
        return false;
    show(p);
    if (p->script && !preview_script_after_frame(p->script, p, err))
        return false;
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    if (p->windowed)
        sf_gl_context_swap(p->session.context);
    if (p->reload_started > 0) {
        /* Save to a frame on screen: wait for the GPU to finish it. */
        glFinish();
        p->reload_ms = (sf_seconds_now() - p->reload_started) * 1e3;
        p->reload_started = 0;
        preview_report(p, "reloaded %s: %.1f ms from the save to the frame (generate %.1f ms, "
                       "%d of %d nodes ran)", p->preset_path, p->reload_ms, p->last_generate_ms,
                       p->last_generate.passes_run, p->last_generate.nodes);
    }
    record_timings(p, seconds);
    p->last_frame = now;
    p->frames++;
    if (p->script && preview_script_done(p->script) && !p->windowed)
        p->quit = true;
    return true;
}

/* --- Open, run, close -------------------------------------------------------------- */

/* Whether a window can open, asked before anything is loaded. GLFW stays
 * initialised for the window backend (platform/gl_context_glfw.c). */
static bool has_display(const char **reason)
{
    if (glfwInit())
        return true;
    glfwGetError(reason);
    return false;
}

static int compare_floats(const void *a, const void *b)
{
    float x = *(const float *)a, y = *(const float *)b;
    return (x > y) - (x < y);
}

static float median(const float *values, long count)
{
    float sorted[PREVIEW_HISTORY];
    int n = count < PREVIEW_HISTORY ? (int)count : PREVIEW_HISTORY;
    if (n == 0)
        return 0;
    memcpy(sorted, values, (size_t)n * sizeof *sorted);
    qsort(sorted, (size_t)n, sizeof *sorted, compare_floats);
    return sorted[n / 2];
}

static bool open_preview(preview *p, const sf_preview_desc *desc, sf_error *err)
{
    render_options *o = desc->options;
    const char *preference = o->gl ? o->gl : "glfw";
    const char *reason = NULL;
    if (strcmp(preference, "glfw") == 0 && !has_display(&reason))
        return sf_error_set(err, "preview: no display (%s), so no window; `skinforge render` "
                            "makes images without one", reason ? reason : "glfwInit failed");
    char title[4200];
    window_title(desc->preset_path, title, sizeof title);
    sf_gl_context_desc context = {.preference = preference, .width = o->scene.width,
                                  .height = o->scene.height, .title = title, .visible = 1,
                                  .debug = desc->gl_debug};
    p->gl_debug = desc->gl_debug;
    p->session_desc = sf_render_options_session(o);
    p->session_desc.context = context;
    if (!sf_session_open(&p->session, &p->session_desc, err))
        return false;
    /* The preview's own GL calls (the panel, the blit) go through its own
     * loader: skinforge's are the library's. */
    if (!gladLoadGL((GLADloadfunc)sf_gl_context_loader(p->session.context)))
        return sf_error_set(err, "preview: could not load OpenGL functions");
    GLFWwindow *window = sf_gl_context_window(p->session.context);
    p->windowed = window != NULL;
    if (!p->windowed && !desc->script)
        return sf_error_set(err, "preview: a headless context (--gl %s) shows nothing: give "
                            "--script FILE to run a session offscreen", preference);
    float scale = 1;
    if (window) {
        glfwSwapInterval(desc->no_vsync ? 0 : 1);
        glfwSetWindowUserPointer(window, p);
        glfwSetDropCallback(window, dropped);
        float y_scale;
        glfwGetWindowContentScale(window, &scale, &y_scale);
    }
    /* --size is the view's: the window adds the panel at its left. */
    p->ui_scale = scale;
    p->framebuffer_scale = 1;
    p->panel_shown = true;
    p->width = o->scene.width + (int)lrintf(preview_panel_width(p));
    p->height = o->scene.height;
    if (window)
        glfwSetWindowSize(window, p->width, p->height);
    snprintf(p->gpu_name, sizeof p->gpu_name, "%s", (const char *)glGetString(GL_RENDERER));
    if (!(p->ui = sf_ui_create(window, scale, err)))
        return false;
    p->scene = o->scene;
    p->settings = o->settings;
    p->orbit = p->orbit_at_start = sf_orbit_camera_from(&o->scene.camera);
    p->bounds = sf_mesh_compute_bounds(&p->session.mesh);
    p->texture_size = o->texture_size;
    const char *display = o->display ? o->display : sf_colour_default_display(p->session.colour);
    for (int i = 0; o->display_view && i < sf_colour_view_count(p->session.colour, display); i++)
        if (strcmp(sf_colour_view_name(p->session.colour, display, i), o->display_view) == 0)
            p->display_view = i;
    p->last_generate = p->session.generated;
    p->preset = o->preset; /* the preview's now: reloads replace it */
    o->preset = NULL;
    const char *preset_path = p->preset ? sf_preset_path(p->preset) : desc->preset_path;
    if (preset_path) {
        snprintf(p->preset_path, sizeof p->preset_path, "%s", preset_path);
        snprintf(p->save_path, sizeof p->save_path, "%s", p->preset_path);
        if (!sf_file_watch_open(&p->watch, p->preset_path, err))
            return false;
        if (!p->preset) {
            snprintf(p->preset_error, sizeof p->preset_error, "%s",
                     desc->preset_error.message);
            preview_report(p, "the preset does not load yet; fix it and save, the window "
                           "takes it then: %s", p->preset_error);
        }
    }
    snprintf(p->screenshot_path, sizeof p->screenshot_path, "preview.png");
    snprintf(p->textures_path, sizeof p->textures_path, "textures");
    /* Opening a sibling preset is typing its name. */
    if (p->preset_path[0]) {
        sf_file_dirname(p->preset_path, p->open_path, sizeof p->open_path - 1);
        strcat(p->open_path, "/");
    }
    if (desc->script && !(p->script = preview_script_load(desc->script, err)))
        return false;
    p->started = p->last_frame = sf_seconds_now();
    return true;
}

static void close_preview(preview *p)
{
    preview_script_free(p->script);
    sf_file_watch_close(&p->watch);
    sf_preset_free(p->preset);
    if (p->session.context) {
        sf_ui_destroy(p->ui);
        glDeleteFramebuffers(1, &p->headless_framebuffer);
        glDeleteTextures(1, &p->headless_colour);
    }
    sf_session_close(&p->session);
}

bool sf_preview_run(const sf_preview_desc *desc, sf_error *err)
{
    preview *p = calloc(1, sizeof *p);
    if (!p)
        return sf_error_set(err, "out of memory");
    p->options = desc->options;
    p->watch.descriptor = -1;
    bool ok = open_preview(p, desc, err);
    while (ok && !p->quit)
        ok = frame(p, err);
    if (ok && p->frames) {
        glFinish(); /* the frames still on the GPU count */
        double elapsed = sf_seconds_now() - p->started;
        printf("preview: %ld frames in %.2f s: %.1f frames/s at %dx%d (%s); median of the "
               "last %ld: GPU frame %.3f ms, frame wall %.2f ms\n",
               p->frames, elapsed, p->frames / elapsed, p->width, p->height,
               sf_gl_context_description(p->session.context),
               p->frames < PREVIEW_HISTORY ? p->frames : PREVIEW_HISTORY,
               median(p->frame_gpu_ms, p->frames), median(p->frame_wall_ms, p->frames));
    }
    char first[512];
    unsigned long errors =
        ok && p->gl_debug ? sf_gl_context_errors(p->session.context, first, sizeof first) : 0;
    if (errors)
        ok = sf_error_set(err, "preview: %lu GL errors (--gl-debug); the first: %s", errors,
                          first);
    close_preview(p);
    free(p);
    return ok;
}
