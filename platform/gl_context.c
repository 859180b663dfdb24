/* Backend selection: an ordered preference list, the first that starts wins
 * (the MUJOCO_GL pattern), then glad loads GL 4.5 core through the winner's
 * get-proc-address. */
#include "gl_context_backend.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

struct sf_gl_context {
    const sf_gl_backend *backend;
    void *state;
    char description[256];
    unsigned long errors;       /* debug: GL errors reported */
    char first_error[512];
};

static const sf_gl_backend *const backends[] = {
    &sf_gl_backend_egl, &sf_gl_backend_osmesa, &sf_gl_backend_glfw,
};
#define BACKEND_COUNT (int)(sizeof backends / sizeof backends[0])
static const char default_preference[] = "egl,osmesa";

static const sf_gl_backend *find_backend(const char *name, size_t length)
{
    for (int i = 0; i < BACKEND_COUNT; i++)
        if (strlen(backends[i]->name) == length &&
            strncmp(backends[i]->name, name, length) == 0)
            return backends[i];
    return NULL;
}

/* Splits the list into backends; an unknown or empty name is an error. */
static int parse_preference(const char *preference,
                            const sf_gl_backend *out[BACKEND_COUNT], sf_error *err)
{
    int count = 0;
    const char *cursor = preference;
    for (;;) {
        const char *comma = strchr(cursor, ',');
        size_t length = comma ? (size_t)(comma - cursor) : strlen(cursor);
        const sf_gl_backend *backend = find_backend(cursor, length);
        if (!backend) {
            sf_error_set(err, "unknown GL backend '%.*s' in '%s' (expected a "
                         "comma-separated list of egl, osmesa, glfw)",
                         (int)length, cursor, preference);
            return -1;
        }
        bool repeated = false;
        for (int i = 0; i < count; i++)
            repeated |= out[i] == backend;
        if (!repeated)
            out[count++] = backend;
        if (!comma)
            return count;
        cursor = comma + 1;
    }
}

static const char *resolve_preference(const sf_gl_context_desc *desc)
{
    if (desc && desc->preference && desc->preference[0])
        return desc->preference;
    const char *from_environment = getenv("SKINFORGE_GL");
    if (from_environment && from_environment[0])
        return from_environment;
    return default_preference;
}

bool sf_gl_preference_check(const char *preference, sf_error *err)
{
    const sf_gl_backend *list[BACKEND_COUNT];
    return parse_preference(preference, list, err) > 0;
}

/* glad reports the version it found; skinforge needs 4.5 core (compute,
 * direct state access). */
bool sf_gl_load(sf_gl_proc_loader load, sf_error *err)
{
    int version = gladLoadGL((GLADloadfunc)load);
    if (!version)
        return sf_error_set(err, "could not load OpenGL functions");
    int major = GLAD_VERSION_MAJOR(version), minor = GLAD_VERSION_MINOR(version);
    if (major < 4 || (major == 4 && minor < 5))
        return sf_error_set(err, "OpenGL %d.%d context, 4.5 core needed", major, minor);
    return true;
}

static void GLAD_API_PTR count_error(GLenum source, GLenum type, GLuint id, GLenum severity,
                                     GLsizei length, const GLchar *message,
                                     const void *user)
{
    (void)source, (void)id, (void)severity, (void)length;
    sf_gl_context *context = (sf_gl_context *)user;
    if (type != GL_DEBUG_TYPE_ERROR)
        return;
    if (!context->errors++)
        snprintf(context->first_error, sizeof context->first_error, "%s", message);
}

/* Errors only, each reported as it happens so that a count read between
 * two calls is exact. Mesa reports them whether or not the context was
 * made as a debug one (OSMesa has no way to ask). */
static void count_errors(sf_gl_context *context)
{
    glEnable(GL_DEBUG_OUTPUT);
    glEnable(GL_DEBUG_OUTPUT_SYNCHRONOUS);
    glDebugMessageControl(GL_DONT_CARE, GL_DONT_CARE, GL_DONT_CARE, 0, NULL, GL_FALSE);
    glDebugMessageControl(GL_DONT_CARE, GL_DEBUG_TYPE_ERROR, GL_DONT_CARE, 0, NULL, GL_TRUE);
    glDebugMessageCallback(count_error, context);
}

sf_gl_context *sf_gl_context_create(const sf_gl_context_desc *desc, sf_error *err)
{
    sf_gl_context_desc defaults = {0};
    if (!desc)
        desc = &defaults;
    const char *preference = resolve_preference(desc);
    const sf_gl_backend *list[BACKEND_COUNT];
    int count = parse_preference(preference, list, err);
    if (count < 0)
        return NULL;

    char reasons[sizeof err->message] = "";
    for (int i = 0; i < count; i++) {
        sf_error attempt = {0};
        sf_gl_context *context = calloc(1, sizeof *context);
        if (!context)
            return sf_error_set(err, "out of memory"), NULL;
        context->backend = list[i];
        context->state = list[i]->create(desc, context->description,
                                         sizeof context->description, &attempt);
        if (context->state && sf_gl_load(list[i]->get_proc_address, &attempt)) {
            if (desc->debug)
                count_errors(context);
            return context;
        }
        if (context->state)
            list[i]->destroy(context->state);
        free(context);
        size_t used = strlen(reasons);
        snprintf(reasons + used, sizeof reasons - used, "%s%s: %.300s",
                 used ? "; " : "", list[i]->name, attempt.message);
    }
    sf_error_set(err, "no OpenGL 4.5 core context (tried %s): %s", preference,
                 reasons);
    return NULL;
}

bool sf_gl_context_make_current(sf_gl_context *context, sf_error *err)
{
    return context->backend->make_current(context->state, err);
}

bool sf_gl_context_has_default_framebuffer(const sf_gl_context *context)
{
    return context->backend->has_default_framebuffer;
}

void sf_gl_context_swap(sf_gl_context *context)
{
    if (context->backend->swap)
        context->backend->swap(context->state);
}

void sf_gl_context_destroy(sf_gl_context *context)
{
    if (!context)
        return;
    context->backend->destroy(context->state);
    free(context);
}

unsigned long sf_gl_context_errors(const sf_gl_context *context, char *first,
                                   size_t first_size)
{
    if (first && first_size)
        snprintf(first, first_size, "%s", context->first_error);
    return context->errors;
}

const char *sf_gl_context_backend(const sf_gl_context *context)
{
    return context->backend->name;
}

const char *sf_gl_context_description(const sf_gl_context *context)
{
    return context->description;
}

void *sf_gl_context_window(const sf_gl_context *context)
{
    return context->backend == &sf_gl_backend_glfw
               ? sf_gl_backend_glfw_window(context->state)
               : NULL;
}

sf_gl_proc_loader sf_gl_context_loader(const sf_gl_context *context)
{
    return context->backend->get_proc_address;
}

void sf_gl_finish(void)
{
    glFinish();
}

sf_gl_info sf_gl_info_query(void)
{
    static const struct { GLenum name; const char *label; int indexed; } asked[] = {
        {GL_MAX_TEXTURE_SIZE, "max texture size", 0},
        {GL_MAX_ARRAY_TEXTURE_LAYERS, "max array texture layers", 0},
        {GL_MAX_COLOR_ATTACHMENTS, "max colour attachments", 0},
        {GL_MAX_COMPUTE_WORK_GROUP_COUNT, "max compute group count", 1},
        {GL_MAX_COMPUTE_WORK_GROUP_SIZE, "max compute group size", 1},
        {GL_MAX_COMPUTE_WORK_GROUP_INVOCATIONS, "max compute invocations", 0},
        {GL_MAX_COMPUTE_SHARED_MEMORY_SIZE, "max compute shared bytes", 0},
        {GL_MAX_IMAGE_UNITS, "max image units", 0},
        {GL_MAX_SHADER_STORAGE_BLOCK_SIZE, "max storage block bytes", 0},
    };
    _Static_assert(sizeof asked / sizeof asked[0] < SF_GL_INFO_LIMITS, "room for the timer");
    sf_gl_info info = {
        .vendor = (const char *)glGetString(GL_VENDOR),
        .renderer = (const char *)glGetString(GL_RENDERER),
        .version = (const char *)glGetString(GL_VERSION),
        .glsl = (const char *)glGetString(GL_SHADING_LANGUAGE_VERSION),
    };
    for (size_t i = 0; i < sizeof asked / sizeof asked[0]; i++) {
        sf_gl_limit *limit = &info.limits[info.limit_count++];
        limit->label = asked[i].label;
        limit->count = asked[i].indexed ? 3 : 1;
        if (asked[i].indexed)
            for (GLuint axis = 0; axis < 3; axis++)
                glGetIntegeri_v(asked[i].name, axis, &limit->value[axis]);
        else
            glGetIntegerv(asked[i].name, &limit->value[0]);
    }
    sf_gl_limit *timer = &info.limits[info.limit_count++];
    *timer = (sf_gl_limit){.label = "timer query bits", .count = 1};
    glGetQueryiv(GL_TIME_ELAPSED, GL_QUERY_COUNTER_BITS, &timer->value[0]);
    return info;
}
