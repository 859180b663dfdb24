/* The preview's panel and help window (Dear ImGui through preview/sf_ui.h).
 * Every action here is also a key or a script action: each calls the same
 * preview_* function (preview/preview.c). */
#include "preview.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

static bool node_parameter(const sf_node_param *param, float *value)
{
    switch (param->kind) {
    case SF_PARAM_NUMBER:
        return sf_ui_slider_float(param->name, &value[0], param->min, param->max, "%.3f");
    case SF_PARAM_INTEGER: {
        int whole = (int)value[0];
        bool changed = sf_ui_slider_int(param->name, &whole, (int)param->min, (int)param->max);
        value[0] = (float)whole;
        return changed;
    }
    case SF_PARAM_COLOUR: return sf_ui_colour(param->name, value);
    case SF_PARAM_VECTOR2: {
        char label[96];
        snprintf(label, sizeof label, "%s x", param->name);
        bool changed = sf_ui_slider_float(label, &value[0], param->min, param->max, "%.3f");
        snprintf(label, sizeof label, "%s y", param->name);
        return sf_ui_slider_float(label, &value[1], param->min, param->max, "%.3f") || changed;
    }
    case SF_PARAM_CHOICE: {
        int count = 0;
        while (param->choices[count])
            count++;
        int index = (int)value[0];
        bool changed = sf_ui_combo(param->name, &index, param->choices, count);
        value[0] = (float)index;
        return changed;
    }
    case SF_PARAM_FILE: sf_ui_text("%s: an image file", param->name); return false;
    }
    return false;
}

static void open_row(preview *p)
{
    sf_error err = {0};
    sf_ui_input_text("##open", p->open_path, sizeof p->open_path);
    sf_ui_tooltip("a preset file; dropping one on the window opens it too");
    sf_ui_same_line();
    if (sf_ui_button("Open"))
        preview_report_failure(p, preview_open_preset(p, p->open_path, &err), &err);
}

static void preset_section(preview *p)
{
    if (!sf_ui_section("Preset", true))
        return;
    open_row(p);
    if (!p->preset_path[0]) {
        sf_ui_text("No preset: the maps are constants or --*-map files.");
        sf_ui_text("Open one above, or drop its file on the window.");
        return;
    }
    sf_ui_text("%s  (%s)", p->preset ? sf_preset_name(p->preset) : "not loaded", p->preset_path);
    sf_ui_tooltip("watched: saving the file regenerates the skin");
    if (p->preset_error[0])
        sf_ui_text_error("%s\n%s", p->preset_error,
                         p->preset ? "The last good skin stays on screen."
                                   : "Fix the file and save it: the window takes it then.");
    sf_error err = {0};
    if (!p->preset) {
        if (sf_ui_button("Reload (Ctrl+R)"))
            preview_reload(p, sf_seconds_now(), &err);
        return;
    }
    sf_ui_text("last run: %d of %d nodes, %.2f ms GPU", p->last_generate.passes_run,
               p->last_generate.nodes, p->last_generate.gpu_ms);
    char kept[96];
    snprintf(kept, sizeof kept, "%.0f MiB of node textures kept for the next edit",
             p->last_generate.kept_mib);
    sf_ui_tooltip(kept);
    if (p->last_generate_ms > 0) {
        sf_ui_same_line();
        sf_ui_text("(%.1f ms to the GPU's finish)", p->last_generate_ms);
    }
    if (p->reload_ms > 0) {
        sf_ui_same_line();
        sf_ui_text("| reload %.1f ms", p->reload_ms);
    }
    if (sf_ui_button("Reload (Ctrl+R)"))
        preview_reload(p, sf_seconds_now(), &err); /* it reports how it went */
    for (int i = 0; i < sf_preset_parameter_count(p->preset); i++) {
        sf_preset_parameter_info info = sf_preset_parameter_at(p->preset, i);
        float value = info.value;
        if (sf_ui_slider_float(info.name, &value, info.min, info.max, "%.3f")) {
            preview_report_failure(
                p, sf_preset_set_parameter(p->preset, info.name, value, &err), &err);
            p->preset_edited = true;
        }
    }
    if (!sf_ui_group("Nodes"))
        return;
    for (int n = 0; n < sf_preset_node_count(p->preset); n++) {
        const sf_node_type *type = sf_preset_node_type(p->preset, n);
        char label[160];
        snprintf(label, sizeof label, "%s (%s)", sf_preset_node_id(p->preset, n), type->name);
        sf_ui_push_id(n);
        if (sf_ui_group(label)) {
            for (int k = 0; k < SF_NODE_MAX_PARAMS && type->params[k].name; k++) {
                if (node_parameter(&type->params[k], sf_preset_node_values(p->preset, n, k)))
                    p->preset_edited = true;
                sf_ui_tooltip(type->params[k].description);
            }
            sf_ui_group_end();
        }
        sf_ui_pop_id();
    }
    sf_ui_group_end();
}

static void camera_section(preview *p)
{
    if (!sf_ui_section("Camera", false))
        return;
    if (sf_ui_button("Frame the model (F)"))
        preview_frame_model(p);
    sf_ui_same_line();
    if (sf_ui_button("Reset (R)"))
        preview_reset_camera(p);
    sf_ui_checkbox("turntable (T)", &p->turntable);
    preview_controls_panel(p, "camera");
}

static void lights_section(preview *p)
{
    if (!sf_ui_section("Lights", false))
        return;
    preview_controls_panel(p, "lights");
    const float degrees = 3.14159265358979f / 180.0f;
    for (int i = 0; i < p->scene.light_count; i++) {
        sf_light *light = &p->scene.lights[i];
        sf_ui_push_id(i);
        sf_ui_separator();
        sf_ui_text("light %d: %s%s", i, light->type == SF_LIGHT_POINT ? "point" : "directional",
                   i == 0 ? " (Shift + drag turns it)" : "");
        sf_ui_colour("colour", light->colour);
        sf_ui_slider_float("intensity", &light->intensity, 0, 20, "%.2f");
        /* Where the light comes from, as angles: its vector turned by the change. */
        const float *v = light->type == SF_LIGHT_DIRECTIONAL ? light->direction : light->position;
        float length = sqrtf(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
        float azimuth = atan2f(v[0], v[2]) / degrees;
        float elevation = length > 0 ? asinf(fmaxf(-1, fminf(1, v[1] / length))) / degrees : 0;
        float new_azimuth = azimuth, new_elevation = elevation;
        /* Both sliders are drawn, whichever one moved. */
        bool turned = sf_ui_slider_float("azimuth", &new_azimuth, -180, 180, "%.0f deg");
        turned = sf_ui_slider_float("elevation", &new_elevation, -89, 89, "%.0f deg") || turned;
        if (turned)
            preview_rotate_light(p, i, new_azimuth - azimuth, new_elevation - elevation);
        bool removed = sf_ui_button("Remove");
        sf_ui_pop_id();
        if (removed) {
            preview_remove_light(p, i);
            break;
        }
    }
    sf_error err = {0};
    if (sf_ui_button("Add a light"))
        preview_report_failure(p, preview_add_light(p, &err), &err);
}

/* The effects' switches, and the ambient occlusion's mode as a list (the
 * script's `ao`: its index). */
static void effects_section(preview *p)
{
    char defaults[64];
    snprintf(defaults, sizeof defaults, "default (%s)",
             sf_ao_mode_name(sf_ao_mode_resolve(SF_AO_DEFAULT, p->settings.shading)));
    const char *modes[SF_AO_COUNT] = {defaults};
    for (int i = SF_AO_THESIS; i < SF_AO_COUNT; i++)
        modes[i] = sf_ao_mode_name((sf_ao_mode)i);
    int mode = (int)p->settings.ao;
    if (sf_ui_combo("ambient occlusion", &mode, modes, SF_AO_COUNT))
        p->settings.ao = (sf_ao_mode)mode;
    sf_ui_tooltip("the thesis's SSAO, GTAO (Jimenez et al. 2016), the model's bake (before "
                  "the diffusion in skin mode), or the bake and GTAO");
    preview_controls_panel(p, "effects");
}

static void view_section(preview *p)
{
    if (!sf_ui_section("View and display", true))
        return;
    const char *views[SF_VIEW_COUNT];
    for (int i = 0; i < SF_VIEW_COUNT; i++)
        views[i] = sf_render_view_name((sf_render_view)i);
    int view = (int)p->settings.view;
    if (sf_ui_combo("buffer (V)", &view, views, SF_VIEW_COUNT))
        p->settings.view = (sf_render_view)view;
    sf_ui_tooltip("the final image or any intermediate the renderer keeps");

    const sf_colour_config *colour = p->session.colour;
    const char *display = p->options->display ? p->options->display
                                              : sf_colour_default_display(colour);
    enum { MAX_VIEWS = 32 };
    const char *names[MAX_VIEWS];
    int count = sf_colour_view_count(colour, display);
    count = count < MAX_VIEWS ? count : MAX_VIEWS;
    for (int i = 0; i < count; i++)
        names[i] = sf_colour_view_name(colour, display, i);
    int index = p->display_view;
    sf_error err = {0};
    if (sf_ui_combo("OCIO view", &index, names, count))
        preview_report_failure(p, preview_set_display_view(p, index, &err), &err);
    preview_controls_panel(p, "display");

    static const char *const sizes[] = {"512", "1024", "2048", "4096", "8192"};
    int size = 0;
    for (int i = 0; i < 5; i++)
        if (p->settings.lightmap_size == 512 << i)
            size = i;
    if (sf_ui_combo("lightmap", &size, sizes, 5))
        p->settings.lightmap_size = 512 << size;
    sf_ui_tooltip("texture-space resolution of the diffusion");
}

static void timings_section(preview *p)
{
    if (!sf_ui_section("Timings", true))
        return;
    int last = (p->history_at + PREVIEW_HISTORY - 1) % PREVIEW_HISTORY;
    float top = 0;
    for (int i = 0; i < PREVIEW_HISTORY; i++)
        top = fmaxf(top, p->frame_wall_ms[i]);
    char overlay[96];
    snprintf(overlay, sizeof overlay, "frame %.1f ms (%.0f frames/s)", p->frame_wall_ms[last],
             p->frame_wall_ms[last] > 0 ? 1e3f / p->frame_wall_ms[last] : 0.0f);
    sf_ui_graph("##wall", p->frame_wall_ms, PREVIEW_HISTORY, p->history_at, top * 1.2f, overlay);
    top = 0;
    for (int i = 0; i < PREVIEW_HISTORY; i++)
        top = fmaxf(top, p->frame_gpu_ms[i]);
    snprintf(overlay, sizeof overlay, "GPU %.3f ms (timer queries)", p->frame_gpu_ms[last]);
    sf_ui_graph("##gpu", p->frame_gpu_ms, PREVIEW_HISTORY, p->history_at, top * 1.2f, overlay);
    /* Each pass's share of the last frame's GPU time. */
    for (int i = 0; i < p->timings.pass_count; i++) {
        char label[128];
        snprintf(label, sizeof label, "%s %.3f ms", p->timings.pass_names[i],
                 p->timings.gpu_ms[i]);
        double frame_ms = p->timings.frame_gpu_ms;
        sf_ui_bar(frame_ms > 0 ? (float)(p->timings.gpu_ms[i] / frame_ms) : 0.0f, label);
    }
}

static void save_section(preview *p)
{
    if (!sf_ui_section("Save", false))
        return;
    sf_error err = {0};
    sf_ui_input_text("image", p->screenshot_path, sizeof p->screenshot_path);
    sf_ui_input_int2("size", p->screenshot_size);
    sf_ui_tooltip("0, 0 = the view's size");
    sf_ui_checkbox("the whole window", &p->screenshot_panel);
    sf_ui_tooltip("the view and the panel, as on screen");
    if (sf_ui_button("Screenshot (F12)"))
        p->screenshot_requested = true;
    sf_ui_separator();
    sf_ui_input_text("preset", p->save_path, sizeof p->save_path);
    if (sf_ui_button("Save the preset (Ctrl+S)"))
        preview_report_failure(p, preview_save_preset(p, p->save_path, &err), &err);
    sf_ui_tooltip("only the values you changed change in the file");
    sf_ui_separator();
    sf_ui_input_text("folder", p->textures_path, sizeof p->textures_path);
    sf_ui_checkbox("data maps as EXR", &p->textures_exr);
    if (sf_ui_button("Write the texture set (Ctrl+E)"))
        preview_report_failure(
            p, preview_write_textures(p, p->textures_path, p->textures_exr, &err), &err);
}

static void help_window(preview *p)
{
    if (sf_ui_begin_window("Keys and mouse", preview_panel_width(p) + 20, 20,
                           380 * p->ui_scale, 420 * p->ui_scale,
                           &p->help_open)) {
        static const char *const lines[] = {
            "left drag          orbit",
            "right/middle drag  pan",
            "wheel              zoom",
            "Shift + left drag  turn the key light",
            "F                  frame the model",
            "R                  reset the camera",
            "T                  turntable",
            "V / Shift+V        next / previous buffer",
            "F12                screenshot",
            "Ctrl+R             reload the preset",
            "Ctrl+S             save the preset",
            "Ctrl+E             write the texture set",
            "Ctrl+Q             quit",
            "Tab                hide or show the panel",
            "drop a .json file  open that preset",
            "F1 or ?            this help (Esc closes it)",
        };
        for (size_t i = 0; i < sizeof lines / sizeof lines[0]; i++)
            sf_ui_text("%s", lines[i]);
    }
    sf_ui_end_window();
}

float preview_panel_width(const preview *p)
{
    return p->panel_shown ? 400.0f * p->ui_scale : 0.0f;
}

void preview_panel(preview *p)
{
    if (!p->panel_shown) {
        if (p->help_open)
            help_window(p);
        return;
    }
    if (sf_ui_begin_sidebar("skinforge", preview_panel_width(p),
                            (float)p->height / p->framebuffer_scale)) {
        sf_ui_text("%s | %s", p->preset ? sf_preset_name(p->preset) : "no preset",
                   p->gpu_name);
        sf_ui_text("F1 or ? : keys and mouse");
        if (p->status[0])
            sf_ui_text_wrapped("%s", p->status);
        if (sf_ui_section("Physical skin", true))
            preview_controls_panel(p, "physical skin");
        if (sf_ui_section("Skin (thesis, chapter 5)", true))
            preview_controls_panel(p, "skin");
        if (sf_ui_section("Effects", true))
            effects_section(p);
        preset_section(p);
        view_section(p);
        camera_section(p);
        lights_section(p);
        if (sf_ui_section("SSAO", false))
            preview_controls_panel(p, "ssao");
        timings_section(p);
        save_section(p);
        if (sf_ui_button("Help (F1)"))
            p->help_open = !p->help_open;
        sf_ui_same_line();
        if (sf_ui_button("Hide (Tab)"))
            p->panel_shown = false;
        sf_ui_same_line();
        if (sf_ui_button("Quit (Ctrl+Q)"))
            p->quit = true;
    }
    sf_ui_end_window();
    if (p->help_open)
        help_window(p);
}
