/* skinforge preview: a window to author skins live (docs/preview.md).
 *
 *   preview.c       the frame loop and every action (the panel, the keys
 *                   and scripts all call the same preview_* functions)
 *   controls.c      the named numbers and switches the panel shows as
 *                   sliders and scripts set by name
 *   panel.c         the Dear ImGui panel and the help window (preview/sf_ui.h)
 *   script.c        --script: timed actions, for replayed sessions and tests
 *   orbit_camera.c  orbit, pan, zoom, frame
 *
 * Private to preview/. */
#ifndef SF_PREVIEW_H
#define SF_PREVIEW_H

#include "cli.h"
#include "orbit_camera.h"
#include "render_options.h"
#include "sf_file_watch.h"
#include "sf_json.h"
#include "sf_ui.h"

#include <stddef.h>

enum { PREVIEW_HISTORY = 240 };

typedef struct preview_script preview_script;

typedef struct preview {
    render_options *options;  /* scene, settings, preset as the command line gave them */
    sf_session_desc session_desc; /* the options' and the window */
    sf_session session;       /* colour, mesh, environment, context, renderer, generator, set */
    sf_ui *ui;
    sf_scene scene;           /* live: camera, lights, environment, size */
    sf_render_settings settings;
    sf_orbit_camera orbit, orbit_at_start;
    sf_mesh_bounds bounds;
    bool turntable;
    bool windowed;
    int width, height;        /* the framebuffer, pixels */
    float ui_scale;           /* the display's content scale (HiDPI) */
    float framebuffer_scale;  /* framebuffer pixels per window unit */
    bool panel_shown;         /* Tab hides it: the view takes the window */
    int view_x, view_width;   /* the 3D view: right of the panel, the full height */
    unsigned headless_framebuffer, headless_colour; /* offscreen: what the window would be */

    /* The preset and its hot reload. */
    sf_preset *preset;        /* NULL without one */
    char preset_path[4096];
    sf_file_watch watch;
    bool preset_edited;       /* a panel or script edit waits to be generated */
    int texture_size;         /* 0 = the preset's */
    char preset_error[2048];  /* the last reload's error, shown until one succeeds */
    char status[2048];        /* the last action's outcome, shown in the panel */
    sf_generate_stats last_generate;
    double last_generate_ms;  /* wall time, glFinish included */
    double saved_at;          /* when a script saved the preset (else the watch's time) */
    double reload_started;    /* a reload in flight: its frame ends the measure */
    double reload_ms;         /* the last one, save to frame */

    /* Display: the OCIO view the renderer uses. */
    int display_view;

    /* Timings: ring buffers of the last frames. */
    float frame_gpu_ms[PREVIEW_HISTORY], frame_wall_ms[PREVIEW_HISTORY];
    int history_at;
    sf_frame_timings timings;

    /* Session statistics, printed at the end. */
    long frames;
    double started, last_frame;

    char gpu_name[128];       /* GL_RENDERER */
    bool gl_debug;            /* --gl-debug: GL errors counted, and fail the session */
    bool help_open, quit;
    /* Panel inputs. */
    char screenshot_path[4096], save_path[4096], textures_path[4096], open_path[4096];
    char dropped_path[4096];  /* a file dropped on the window, opened next frame */
    int screenshot_size[2];   /* 0 = the window's */
    bool screenshot_panel, textures_exr;
    bool screenshot_requested; /* by the panel or F12: taken once the panel is drawn */
    preview_script *script;
} preview;

/* --- Actions (preview.c) -------------------------------------------------- */
/* Prints a line about what happened and keeps it for the panel's status. */
void preview_report(preview *p, const char *format, ...) __attribute__((format(printf, 2, 3)));
/* When ok is false: the failed action's message, reported. */
void preview_report_failure(preview *p, bool ok, const sf_error *err);
/* Each returns false with err when it fails; the caller (panel, key,
 * script) decides whether that ends the session. */
bool preview_reload(preview *p, double saved_at, sf_error *err);
bool preview_replace_preset(preview *p, const char *source, sf_error *err);
/* Another preset file in place of the one shown (the panel, a file dropped
 * on the window, a script): loaded and generated first, so one that fails
 * leaves the preview as it was; then it is the file watched and saved. */
bool preview_open_preset(preview *p, const char *path, sf_error *err);
bool preview_set_view(preview *p, const char *name, sf_error *err);
bool preview_set_display_view(preview *p, int index, sf_error *err);
bool preview_screenshot(preview *p, const char *path, int width, int height, bool with_panel,
                        sf_error *err);
bool preview_save_preset(preview *p, const char *path, sf_error *err);
bool preview_write_textures(preview *p, const char *folder, bool exr, sf_error *err);
bool preview_add_light(preview *p, sf_error *err);
void preview_remove_light(preview *p, int index);
/* Turns a light's direction (or position) about the target. */
void preview_rotate_light(preview *p, int index, float yaw_degrees, float pitch_degrees);
void preview_frame_model(preview *p);
void preview_reset_camera(preview *p);
void preview_cycle_view(preview *p, int step);
/* One line on what the session holds (a script's "report", the soak's
 * measure, scripts/soak.py): the frame, resident memory, the renderer's
 * GL objects and programs made so far, the GL textures alive and the GL
 * errors counted. */
void preview_print_report(preview *p);

/* --- Controls (controls.c) ------------------------------------------------- */
typedef enum preview_control_kind {
    PREVIEW_FLOAT = 1,
    PREVIEW_INT,
    PREVIEW_BOOL,
} preview_control_kind;

typedef struct preview_control {
    const char *name;         /* as scripts name it: "translucency" */
    const char *label;        /* as the panel shows it */
    const char *section;      /* the panel section it sits in */
    preview_control_kind kind;
    float min, max;
    size_t offset;            /* of the value within struct preview */
    const char *format;       /* sliders: printf format */
    const char *help;         /* tooltip */
} preview_control;

int preview_control_count(void);
const preview_control *preview_control_at(int index);
const preview_control *preview_control_find(const char *name);
/* Sets a control from a number (range-checked); false with err. */
bool preview_control_set(preview *p, const preview_control *control, float value,
                         sf_error *err);
/* Draws every control of a section; true when one changed. */
bool preview_controls_panel(preview *p, const char *section);

/* --- Panel (panel.c) -------------------------------------------------------- */
/* The panel's width in window units and in framebuffer pixels. */
float preview_panel_width(const preview *p);
void preview_panel(preview *p);

/* --- Script (script.c) ------------------------------------------------------ */
/* Reads a script; errors name the file, line and column. */
preview_script *preview_script_load(const char *path, sf_error *err);
/* The same of a document already parsed (the fuzzing front, tests/fuzz/). */
preview_script *preview_script_from_doc(const sf_json_doc *doc, sf_error *err);
void preview_script_free(preview_script *script);
/* Runs the actions due at this frame (and time since the start); false
 * with err when one fails (the session then ends with an error). */
bool preview_script_step(preview_script *script, preview *p, sf_error *err);
/* After the frame is drawn: the screenshots the step asked for. */
bool preview_script_after_frame(preview_script *script, preview *p, sf_error *err);
bool preview_script_done(const preview_script *script);

#endif
