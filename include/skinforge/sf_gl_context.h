/* sf_gl_context: one OpenGL 4.5 core context on any machine, behind one small
 * interface, with the backend chosen at run time as MuJoCo's MUJOCO_GL does.
 *
 * Backends:
 *   glfw    a window (the preview); needs a display.
 *   egl     headless. A hardware EGL device first (EGL_EXT_platform_device:
 *           how the lent NVIDIA H100 renders), else Mesa's surfaceless
 *           platform (llvmpipe). SKINFORGE_EGL_DEVICE=N picks device N.
 *   osmesa  software (Mesa llvmpipe) through libOSMesa, loaded at run time,
 *           so that the binary still runs where Mesa 25.1+ dropped it.
 *
 * The preference is an ordered, comma-separated list ("egl,osmesa"); the first
 * backend that starts wins. It comes from the desc, else $SKINFORGE_GL, else
 * the default "egl,osmesa". An unknown name is an error before anything is
 * tried. Once a context is current, GL functions are loaded through glad.
 *
 * An application with a GL 4.5 context of its own (a GLFW or EGL window)
 * makes none: it gives skinforge its context's loader once (sf_gl_load) and
 * then creates the renderer and generator on it. skinforge's GL functions
 * are its own, hidden in the library; a client calling GL itself loads its
 * own (glad's gladLoadGL, libepoxy, ...), through sf_gl_context_loader on a
 * context skinforge made. */
#ifndef SF_GL_CONTEXT_H
#define SF_GL_CONTEXT_H

#include "sf_api.h"
#include "sf_error.h"

#include <stddef.h>

SF_API_BEGIN

typedef struct sf_gl_context sf_gl_context;

/* A GL function and how a context finds one by name: glfwGetProcAddress,
 * eglGetProcAddress, glad's GLADloadfunc. */
typedef void (*sf_gl_proc)(void);
typedef sf_gl_proc (*sf_gl_proc_loader)(const char *name);

typedef struct sf_gl_context_desc {
    const char *preference;   /* NULL = $SKINFORGE_GL, else "egl,osmesa" */
    int width, height;        /* glfw window size; 0 = 1280x720 */
    const char *title;        /* glfw window title; NULL = "skinforge" */
    int visible;              /* glfw: show the window (0 = hidden) */
    int debug;                /* a debug context where the backend has one (egl,
                               * glfw), with every GL error counted through
                               * KHR_debug's output (osmesa too): sf_gl_context_errors */
} sf_gl_context_desc;

/* Creates the first backend of the preference list that starts, makes it
 * current and loads GL. On failure the message lists why each one failed. */
sf_gl_context *sf_gl_context_create(const sf_gl_context_desc *desc, sf_error *err);
bool sf_gl_context_make_current(sf_gl_context *context, sf_error *err);
/* False for headless backends: everything renders into framebuffer objects. */
bool sf_gl_context_has_default_framebuffer(const sf_gl_context *context);
void sf_gl_context_swap(sf_gl_context *context);
void sf_gl_context_destroy(sf_gl_context *context);
/* "egl", "osmesa" or "glfw". */
const char *sf_gl_context_backend(const sf_gl_context *context);
/* One line on how it started, e.g. "egl: device 0 of 2 (hardware)". */
const char *sf_gl_context_description(const sf_gl_context *context);
/* The GLFWwindow of a glfw context, NULL otherwise. */
void *sf_gl_context_window(const sf_gl_context *context);

/* The GL errors the driver has reported since a debug context (desc.debug)
 * started, each as it happened (synchronous output), and the first one's
 * message into first (may be NULL). 0 for a context without debug. */
unsigned long sf_gl_context_errors(const sf_gl_context *context, char *first,
                                   size_t first_size);

/* The loader of a context skinforge made, for the client's own GL calls. */
sf_gl_proc_loader sf_gl_context_loader(const sf_gl_context *context);

/* Loads skinforge's GL functions for the caller's current context through
 * its loader; needed once before sf_renderer_create or
 * sf_generator_create on a context skinforge did not make. Fails when the
 * context is not OpenGL 4.5 core or newer. */
bool sf_gl_load(sf_gl_proc_loader load, sf_error *err);

/* Waits until the GPU has done everything asked of it (glFinish), for
 * wall times that include the GPU's work. Needs a current context. */
void sf_gl_finish(void);

/* What the current context is: its strings and the limits that matter to
 * skinforge, as `skinforge info` prints them. */
enum { SF_GL_INFO_LIMITS = 12 };
typedef struct sf_gl_limit {
    const char *label;        /* "max texture size" */
    int value[3];             /* count of them used */
    int count;
} sf_gl_limit;
typedef struct sf_gl_info {
    const char *vendor, *renderer, *version, *glsl;
    sf_gl_limit limits[SF_GL_INFO_LIMITS];
    int limit_count;
} sf_gl_info;
sf_gl_info sf_gl_info_query(void);

/* Validates a preference list without starting anything. */
bool sf_gl_preference_check(const char *preference, sf_error *err);

SF_API_END
#endif
