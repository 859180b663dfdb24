/* The interface each context backend implements (platform/gl_context_*.c).
 * Private to platform/: users go through sf_gl_context.h. */
#ifndef SF_GL_CONTEXT_BACKEND_H
#define SF_GL_CONTEXT_BACKEND_H

#include "sf_gl_context.h"

#include <glad/gl.h>

typedef struct sf_gl_backend {
    const char *name;
    /* Starts a context and makes it current; returns its state or NULL. */
    void *(*create)(const sf_gl_context_desc *desc, char *description,
                    int description_size, sf_error *err);
    bool (*make_current)(void *state, sf_error *err);
    void (*swap)(void *state);
    void (*destroy)(void *state);
    sf_gl_proc_loader get_proc_address;
    bool has_default_framebuffer;
} sf_gl_backend;

extern const sf_gl_backend sf_gl_backend_egl;
extern const sf_gl_backend sf_gl_backend_osmesa;
extern const sf_gl_backend sf_gl_backend_glfw;

/* The GLFWwindow of a glfw backend state (gl_context_glfw.c). */
void *sf_gl_backend_glfw_window(void *state);

#endif
