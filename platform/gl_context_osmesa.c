/* Software contexts through OSMesa (Mesa's llvmpipe, OpenGL 4.5 core).
 * libOSMesa is opened at run time: Mesa 25.1 removed it, and a binary linked
 * against it would not even start there; the egl backend's surfaceless path
 * covers software rendering on such machines. */
#include "gl_context_backend.h"

#include <GL/osmesa.h>
#include <dlfcn.h>
#include <stdio.h>
#include <stdlib.h>

typedef OSMesaContext (*create_context_attribs_fn)(const int *, OSMesaContext);
typedef GLboolean (*make_current_fn)(OSMesaContext, void *, GLenum, GLsizei, GLsizei);
typedef void (*destroy_context_fn)(OSMesaContext);
typedef OSMESAproc (*get_proc_address_fn)(const char *);

typedef struct osmesa_state {
    void *library;
    OSMesaContext context;
    make_current_fn make_current;
    destroy_context_fn destroy_context;
    /* OSMesa needs a colour buffer to make a context current; skinforge
     * renders into framebuffer objects, so one pixel is enough. */
    unsigned char pixel[4];
} osmesa_state;

static get_proc_address_fn get_proc_address; /* valid while a context lives */

static void osmesa_destroy(void *opaque)
{
    osmesa_state *state = opaque;
    if (state->context)
        state->destroy_context(state->context);
    /* libOSMesa stays loaded: Mesa's driver keeps process-wide state (LLVM,
     * atexit handlers) that does not survive being unloaded. */
    get_proc_address = NULL;
    free(state);
}

static bool osmesa_make_current(void *opaque, sf_error *err)
{
    osmesa_state *state = opaque;
    if (!state->make_current(state->context, state->pixel, GL_UNSIGNED_BYTE, 1, 1))
        return sf_error_set(err, "OSMesaMakeCurrent failed");
    return true;
}

static void *osmesa_create(const sf_gl_context_desc *desc, char *description,
                           int description_size, sf_error *err)
{
    (void)desc;
    osmesa_state *state = calloc(1, sizeof *state);
    if (!state)
        return sf_error_set(err, "out of memory"), NULL;
    state->library = dlopen("libOSMesa.so.8", RTLD_NOW | RTLD_LOCAL);
    if (!state->library)
        state->library = dlopen("libOSMesa.so", RTLD_NOW | RTLD_LOCAL);
    if (!state->library) {
        sf_error_set(err, "libOSMesa not found (%s)", dlerror());
        osmesa_destroy(state);
        return NULL;
    }
    create_context_attribs_fn create_context_attribs =
        (create_context_attribs_fn)dlsym(state->library, "OSMesaCreateContextAttribs");
    state->make_current = (make_current_fn)dlsym(state->library, "OSMesaMakeCurrent");
    state->destroy_context = (destroy_context_fn)dlsym(state->library, "OSMesaDestroyContext");
    get_proc_address = (get_proc_address_fn)dlsym(state->library, "OSMesaGetProcAddress");
    if (!create_context_attribs || !state->make_current || !state->destroy_context ||
        !get_proc_address) {
        sf_error_set(err, "libOSMesa lacks OSMesaCreateContextAttribs (Mesa too old)");
        osmesa_destroy(state);
        return NULL;
    }
    const int attributes[] = {
        OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 0, OSMESA_PROFILE,
        OSMESA_CORE_PROFILE, OSMESA_CONTEXT_MAJOR_VERSION, 4,
        OSMESA_CONTEXT_MINOR_VERSION, 5, 0,
    };
    state->context = create_context_attribs(attributes, NULL);
    if (!state->context) {
        sf_error_set(err, "OSMesaCreateContextAttribs (OpenGL 4.5 core) failed");
        osmesa_destroy(state);
        return NULL;
    }
    if (!osmesa_make_current(state, err)) {
        osmesa_destroy(state);
        return NULL;
    }
    snprintf(description, description_size, "libOSMesa (software)");
    return state;
}

static GLADapiproc osmesa_get_proc_address(const char *name)
{
    return (GLADapiproc)get_proc_address(name);
}

const sf_gl_backend sf_gl_backend_osmesa = {
    .name = "osmesa",
    .create = osmesa_create,
    .make_current = osmesa_make_current,
    .swap = NULL,
    .destroy = osmesa_destroy,
    .get_proc_address = osmesa_get_proc_address,
    .has_default_framebuffer = false,
};
