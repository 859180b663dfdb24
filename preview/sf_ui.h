/* sf_ui: the preview's panel, through a thin C bridge to Dear ImGui (C++,
 * Debian's libimgui-dev) and its GLFW and OpenGL 3 backends
 * (preview/ui_imgui.cpp). Immediate mode, as ImGui is: between
 * sf_ui_begin_frame and sf_ui_render, each widget call draws the widget and
 * returns true in the frame the user changed its value.
 *
 * With a GLFW window the panel takes mouse and keyboard from it. Without
 * one (headless, `preview --gl egl --script ...`) it draws the same panel
 * into the bound framebuffer and takes no input, so a scripted session runs
 * the same frame loop offscreen. */
#ifndef SF_UI_H
#define SF_UI_H

#include "sf_error.h"

#include <stdbool.h>
#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef struct sf_ui sf_ui;

/* window: a GLFWwindow or NULL (headless). scale: the display's content
 * scale (HiDPI: fonts and spacing grow with it); 0 = 1. Needs a current GL
 * context. */
sf_ui *sf_ui_create(void *glfw_window, float scale, sf_error *err);
void sf_ui_destroy(sf_ui *ui);

/* Starts a frame. width, height: the framebuffer in pixels (headless; a
 * window reports its own); seconds: time since the last frame. */
void sf_ui_begin_frame(sf_ui *ui, int width, int height, float seconds);
/* Draws the frame's widgets into the bound framebuffer. */
void sf_ui_render(sf_ui *ui);
/* True while the panel uses the mouse or keyboard (the viewer leaves them). */
bool sf_ui_wants_mouse(const sf_ui *ui);
bool sf_ui_wants_keyboard(const sf_ui *ui);

/* What the mouse and keyboard did this frame that the panel did not take:
 * the viewer's share (zero while the panel is in use). */
typedef struct sf_ui_input {
    float mouse_dx, mouse_dy;  /* pixels moved */
    float wheel;               /* notches scrolled, + away from the user */
    bool left, right, middle;  /* buttons held */
    bool shift, control;
} sf_ui_input;
sf_ui_input sf_ui_get_input(const sf_ui *ui);
/* A key (GLFW_KEY_*) pressed this frame, unless the panel has the keyboard. */
bool sf_ui_key_pressed(const sf_ui *ui, int glfw_key);
/* A character typed this frame ('?'), unless the panel has the keyboard. */
bool sf_ui_typed(const sf_ui *ui, unsigned character);

/* A panel docked at the left edge, width x height pixels, that the user
 * does not move. */
bool sf_ui_begin_sidebar(const char *title, float width, float height);

/* A window of widgets at x, y (pixels) the first time it shows; the user
 * may move and resize it. *open (may be NULL) gets a close button. Returns
 * false when it is collapsed: skip its widgets, but call sf_ui_end_window. */
bool sf_ui_begin_window(const char *title, float x, float y, float width, float height,
                        bool *open);
void sf_ui_end_window(void);

/* A collapsing section; its widgets follow while it returns true. */
bool sf_ui_section(const char *label, bool open_at_start);
/* An indented, collapsible group; call sf_ui_group_end when it returned true. */
bool sf_ui_group(const char *label);
void sf_ui_group_end(void);

bool sf_ui_slider_float(const char *label, float *value, float min, float max,
                        const char *format);
bool sf_ui_slider_int(const char *label, int *value, int min, int max);
bool sf_ui_checkbox(const char *label, bool *value);
bool sf_ui_combo(const char *label, int *index, const char *const *items, int count);
/* rgb in 0..1, as the value is stored (the caller knows its encoding). */
bool sf_ui_colour(const char *label, float rgb[3]);
bool sf_ui_button(const char *label);
/* Returns true when the text changed. */
bool sf_ui_input_text(const char *label, char *buffer, size_t size);
bool sf_ui_input_int2(const char *label, int values[2]);

void sf_ui_text(const char *format, ...) __attribute__((format(printf, 1, 2)));
/* Wrapped at the window's edge. */
void sf_ui_text_wrapped(const char *format, ...) __attribute__((format(printf, 1, 2)));
/* Wrapped, in the error colour. */
void sf_ui_text_error(const char *format, ...) __attribute__((format(printf, 1, 2)));
/* A hint shown while the mouse is over the last widget. */
void sf_ui_tooltip(const char *text);
void sf_ui_same_line(void);
void sf_ui_separator(void);
/* Widgets with the same label stay apart under different ids. */
void sf_ui_push_id(int id);
void sf_ui_pop_id(void);

/* A line graph of count values, the oldest at `offset` (a ring buffer), from
 * 0 to max; overlay is drawn over it. */
void sf_ui_graph(const char *label, const float *values, int count, int offset, float max,
                 const char *overlay);

/* A horizontal bar filled to fraction (0..1), with text over it. */
void sf_ui_bar(float fraction, const char *overlay);

#ifdef __cplusplus
}
#endif
#endif
