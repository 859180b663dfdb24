/* egl_turntable: a turntable of the creature, headless, on the host's own
 * EGL context.
 *
 *   egl_turntable OUTDIR [--frames N] [--size WxH]
 *
 * A server or a batch job has no window: it makes an OpenGL 4.5 core
 * context through EGL with no surface at all, and skinforge draws on it
 * (renderers draw into their own framebuffers anyway). The camera orbits
 * the model once in N frames (default 12), and each frame is read into
 * memory (sf_renderer_read_display) and written as OUTDIR/frame_0000.png,
 * frame_0001.png, ... with the example's own PNG code (png_write.c). */
#include <skinforge.h>

#include "png_write.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

/* An EGL display that needs no window system (EGL 1.5's
 * eglGetPlatformDisplay names the platform instead of guessing one from
 * the environment): Mesa's surfaceless platform where the client
 * extensions offer it, else the first GPU of EGL_EXT_platform_device (how
 * NVIDIA's driver renders headless). */
static EGLDisplay headless_display(void)
{
    const char *extensions = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    if (!extensions)
        return EGL_NO_DISPLAY;
    if (strstr(extensions, "EGL_MESA_platform_surfaceless"))
        return eglGetPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, NULL);
    PFNEGLQUERYDEVICESEXTPROC query_devices =
        (PFNEGLQUERYDEVICESEXTPROC)eglGetProcAddress("eglQueryDevicesEXT");
    EGLDeviceEXT device;
    EGLint count = 0;
    if (strstr(extensions, "EGL_EXT_platform_device") && query_devices &&
        query_devices(1, &device, &count) && count > 0)
        return eglGetPlatformDisplay(EGL_PLATFORM_DEVICE_EXT, device, NULL);
    return EGL_NO_DISPLAY;
}

/* Desktop OpenGL (not GLES), 4.5 core, current without a surface
 * (EGL_KHR_surfaceless_context): all drawing goes to framebuffer objects. */
static bool make_context(EGLDisplay display, EGLContext *context)
{
    const EGLint config_attributes[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT,
                                        EGL_SURFACE_TYPE, EGL_DONT_CARE, EGL_NONE};
    const EGLint context_attributes[] = {
        EGL_CONTEXT_MAJOR_VERSION, 4, EGL_CONTEXT_MINOR_VERSION, 5,
        EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
    EGLConfig config;
    EGLint configs = 0;
    *context = EGL_NO_CONTEXT;
    return eglInitialize(display, NULL, NULL) && eglBindAPI(EGL_OPENGL_API) &&
           eglChooseConfig(display, config_attributes, &config, 1, &configs) && configs > 0 &&
           (*context = eglCreateContext(display, config, EGL_NO_CONTEXT,
                                        context_attributes)) != EGL_NO_CONTEXT &&
           eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, *context);
}

/* The camera `degrees` further round the vertical axis through its target,
 * at the same distance and height: the start's offset from the target as
 * yaw, pitch and distance (preview/orbit_camera.c keeps its camera so), the
 * yaw advanced, back to a position. */
static sf_camera orbit(const sf_camera *start, float degrees)
{
    sf_camera camera = *start;
    const float *p = start->position, *t = start->target;
    float offset[3] = {p[0] - t[0], p[1] - t[1], p[2] - t[2]};
    float distance = sqrtf(offset[0] * offset[0] + offset[1] * offset[1] + offset[2] * offset[2]);
    float pitch = asinf(offset[1] / distance);
    float yaw = atan2f(offset[0], offset[2]) + degrees * 3.14159265f / 180;
    camera.position[0] = t[0] + distance * cosf(pitch) * sinf(yaw);
    camera.position[1] = t[1] + distance * sinf(pitch);
    camera.position[2] = t[2] + distance * cosf(pitch) * cosf(yaw);
    camera.up[0] = camera.up[2] = 0;
    camera.up[1] = 1;
    return camera;
}

/* Draws frame `index` of `frames` and writes it into the folder. */
static bool write_frame(sf_session *session, const sf_scene *scene,
                        const sf_render_settings *settings, const char *folder, int index,
                        int frames, sf_error *err)
{
    sf_scene turned = *scene;
    turned.camera = orbit(&scene->camera, 360.0f * index / frames);
    /* Display-encoded RGBA8, rows top down: the OCIO view applied (sRGB). */
    sf_image frame = {0};
    if (!sf_session_draw(session, &turned, settings, err) ||
        !sf_renderer_read_display(session->renderer, &frame, err))
        return false;
    char path[4096];
    snprintf(path, sizeof path, "%s/frame_%04d.png", folder, index);
    bool ok = png_write(path, frame.width, frame.height, frame.channels, frame.pixels, false);
    sf_image_free(&frame);
    return ok || sf_error_set(err, "could not write %s", path);
}

int main(int argc, char **argv)
{
    const char *folder = NULL;
    int frames = 12, width = 320, height = 240;
    for (int i = 1; i < argc; i++) {
        if (strcmp(argv[i], "--frames") == 0 && i + 1 < argc)
            frames = atoi(argv[++i]);
        else if (strcmp(argv[i], "--size") == 0 && i + 1 < argc &&
                 sscanf(argv[i + 1], "%dx%d", &width, &height) == 2)
            i++;
        else if (!folder && argv[i][0] != '-')
            folder = argv[i];
        else {
            folder = NULL; /* anything else: the usage */
            break;
        }
    }
    if (!folder || frames < 1 || width < 1 || height < 1) {
        fprintf(stderr, "usage: egl_turntable OUTDIR [--frames N] [--size WxH]\n");
        return 2;
    }
    if (mkdir(folder, 0777) != 0 && errno != EEXIST) {
        fprintf(stderr, "egl_turntable: %s: %s\n", folder, strerror(errno));
        return 1;
    }

    EGLDisplay display = headless_display();
    EGLContext context;
    if (display == EGL_NO_DISPLAY || !make_context(display, &context)) {
        fprintf(stderr, "egl_turntable: no headless OpenGL 4.5 core context through EGL "
                        "(error 0x%x)\n", (unsigned)eglGetError());
        return 1;
    }

    /* skinforge on the current context, through EGL's loader. The scene is
     * the default one (the creature in the studio) at the frame size; the
     * creature's built-in skin is generated at 256 texels, and the lightmap
     * is 512 rather than 2048, so a CPU renderer (llvmpipe) keeps up. */
    sf_scene scene;
    sf_scene_defaults(&scene);
    scene.width = width;
    scene.height = height;
    sf_render_settings settings = sf_render_settings_defaults();
    settings.lightmap_size = 512;
    sf_error err = {0};
    sf_session session = {0};
    sf_preset *skin = sf_preset_load_builtin("octopus", &err);
    bool ok = skin && sf_session_open(&session,
                                      &(sf_session_desc){.scene = &scene,
                                                         .settings = &settings,
                                                         .current_context = eglGetProcAddress,
                                                         .preset = skin, .texture_size = 256},
                                      &err);
    if (ok)
        sf_render_settings_apply_texture_set(&settings, &session.set); /* the skin's values */
    for (int i = 0; ok && i < frames; i++)
        ok = write_frame(&session, &scene, &settings, folder, i, frames, &err);
    if (ok)
        printf("wrote %d frames of %dx%d into %s\n", frames, width, height, folder);
    else
        fprintf(stderr, "egl_turntable: %s\n", err.message);

    /* skinforge's GL objects go first, while the context is current. */
    sf_session_close(&session);
    sf_preset_free(skin);
    /* No eglTerminate: the display is the process's, and Mesa would unload
     * its driver there, after which leak checkers (the Sanitize build's
     * tests) could no longer name the driver's own small leaks. */
    eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(display, context);
    return ok ? 0 : 1;
}
