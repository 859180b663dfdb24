/* glfw_host: skinforge inside an application's own window.
 *
 *   glfw_host [--frames N --screenshot OUT.png]
 *
 * The application owns the window and its OpenGL 4.5 core context (GLFW
 * here); skinforge makes no context of its own but draws on the host's,
 * loading its GL functions through the host's loader (glfwGetProcAddress).
 * Each frame skinforge renders the creature into its own framebuffers, the
 * host copies that frame into the window below its toolbar
 * (sf_renderer_blit) and then draws its own UI over the window with its
 * own GL calls: a toolbar strip along the top with one button on it. The
 * camera turns a little every frame.
 *
 * With --frames N it stops after N frames; --screenshot writes the window
 * as it was before the last swap (the host's own glReadPixels). The window
 * is WIDTH x HEIGHT, the toolbar its top TOOLBAR rows in TOOLBAR_COLOUR,
 * the button BUTTON_WIDTH x BUTTON_HEIGHT at BUTTON_LEFT, BUTTON_TOP (from
 * the top left) in BUTTON_COLOUR (tests/test_examples.c checks these).
 * Without a display GLFW cannot start, and the program says so. */
#include <skinforge.h>

#include "png_write.h"

/* GLFW's header brings OpenGL's core types and constants (glcorearb.h);
 * the functions themselves the host loads from the context. */
#define GLFW_INCLUDE_GLCOREARB
#include <GLFW/glfw3.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum { WIDTH = 480, HEIGHT = 300, TOOLBAR = 36 };
enum { BUTTON_LEFT = 8, BUTTON_TOP = 6, BUTTON_WIDTH = 80, BUTTON_HEIGHT = 24 };
static const unsigned char TOOLBAR_COLOUR[3] = {40, 44, 52}, BUTTON_COLOUR[3] = {64, 156, 255};

/* The host's own GL functions: the few its UI and screenshot need, loaded
 * through GLFW like any GL program without a loader library. skinforge's
 * GL functions are the library's own and hidden: the two never mix. */
static struct {
    PFNGLBINDFRAMEBUFFERPROC BindFramebuffer;
    PFNGLENABLEPROC Enable;
    PFNGLDISABLEPROC Disable;
    PFNGLSCISSORPROC Scissor;
    PFNGLCLEARCOLORPROC ClearColor;
    PFNGLCLEARPROC Clear;
    PFNGLREADBUFFERPROC ReadBuffer;
    PFNGLPIXELSTOREIPROC PixelStorei;
    PFNGLREADPIXELSPROC ReadPixels;
} gl;

static bool load_host_gl(void)
{
    gl.BindFramebuffer = (PFNGLBINDFRAMEBUFFERPROC)glfwGetProcAddress("glBindFramebuffer");
    gl.Enable = (PFNGLENABLEPROC)glfwGetProcAddress("glEnable");
    gl.Disable = (PFNGLDISABLEPROC)glfwGetProcAddress("glDisable");
    gl.Scissor = (PFNGLSCISSORPROC)glfwGetProcAddress("glScissor");
    gl.ClearColor = (PFNGLCLEARCOLORPROC)glfwGetProcAddress("glClearColor");
    gl.Clear = (PFNGLCLEARPROC)glfwGetProcAddress("glClear");
    gl.ReadBuffer = (PFNGLREADBUFFERPROC)glfwGetProcAddress("glReadBuffer");
    gl.PixelStorei = (PFNGLPIXELSTOREIPROC)glfwGetProcAddress("glPixelStorei");
    gl.ReadPixels = (PFNGLREADPIXELSPROC)glfwGetProcAddress("glReadPixels");
    return gl.BindFramebuffer && gl.Enable && gl.Disable && gl.Scissor && gl.ClearColor &&
           gl.Clear && gl.ReadBuffer && gl.PixelStorei && gl.ReadPixels;
}

/* One flat rectangle, in pixels from the bottom left as GL counts them: a
 * scissored clear. */
static void fill(int x, int y, int width, int height, const unsigned char colour[3])
{
    gl.Scissor(x, y, width, height);
    gl.ClearColor(colour[0] / 255.0f, colour[1] / 255.0f, colour[2] / 255.0f, 1);
    gl.Clear(GL_COLOR_BUFFER_BIT);
}

/* The host's UI over the window. skinforge leaves GL state as its passes
 * need it (framebuffers, programs, textures), so the host sets whatever
 * its own calls depend on, every time. */
static void draw_toolbar(int width, int height)
{
    gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
    gl.Enable(GL_SCISSOR_TEST);
    fill(0, height - TOOLBAR, width, TOOLBAR, TOOLBAR_COLOUR);
    fill(BUTTON_LEFT, height - BUTTON_TOP - BUTTON_HEIGHT, BUTTON_WIDTH, BUTTON_HEIGHT,
         BUTTON_COLOUR);
    gl.Disable(GL_SCISSOR_TEST);
}

/* The back buffer, what the next swap shows, bottom row first as GL reads. */
static bool screenshot(const char *path, int width, int height)
{
    unsigned char *pixels = malloc((size_t)width * height * 3);
    if (!pixels)
        return false;
    gl.BindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    gl.ReadBuffer(GL_BACK);
    gl.PixelStorei(GL_PACK_ALIGNMENT, 1); /* rows of width * 3 bytes, unpadded */
    gl.ReadPixels(0, 0, width, height, GL_RGB, GL_UNSIGNED_BYTE, pixels);
    bool ok = png_write(path, width, height, 3, pixels, true);
    free(pixels);
    return ok;
}

/* Turns the camera about the vertical axis through what it looks at. */
static void turn_camera(sf_camera *camera, float degrees)
{
    float angle = degrees * 3.14159265f / 180, c = cosf(angle), s = sinf(angle);
    float x = camera->position[0] - camera->target[0];
    float z = camera->position[2] - camera->target[2];
    camera->position[0] = camera->target[0] + c * x + s * z;
    camera->position[2] = camera->target[2] - s * x + c * z;
}

static void glfw_error(int code, const char *description)
{
    fprintf(stderr, "glfw_host: GLFW error 0x%x: %s\n", code, description);
}

int main(int argc, char **argv)
{
    int frames = 0; /* 0: until the window is closed */
    const char *screenshot_path = NULL;
    for (int i = 1; i < argc; i++) {
        if (strcmp(argv[i], "--frames") == 0 && i + 1 < argc) {
            frames = atoi(argv[++i]);
        } else if (strcmp(argv[i], "--screenshot") == 0 && i + 1 < argc) {
            screenshot_path = argv[++i];
        } else {
            fprintf(stderr, "usage: glfw_host [--frames N --screenshot OUT.png]\n");
            return 2;
        }
    }
    if (screenshot_path && frames < 1) {
        fprintf(stderr, "glfw_host: --screenshot needs --frames N (N >= 1)\n");
        return 2;
    }

    /* The host's window and context: OpenGL 4.5 core, what skinforge needs. */
    glfwSetErrorCallback(glfw_error);
    if (!glfwInit()) {
        fprintf(stderr, "glfw_host: glfwInit failed: no display to open a window on "
                        "(run it under X or Wayland, or xvfb-run)\n");
        return 1;
    }
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 4);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 5);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    glfwWindowHint(GLFW_RESIZABLE, GLFW_FALSE);
    GLFWwindow *window = glfwCreateWindow(WIDTH, HEIGHT, "skinforge in a GLFW host", NULL, NULL);
    if (!window) {
        glfwTerminate();
        return 1; /* glfw_error said why */
    }
    glfwMakeContextCurrent(window);
    glfwSwapInterval(1);

    /* The session on the host's context: the default scene (the creature
     * in the studio) at the size of the view below the toolbar, with the
     * creature's built-in skin generated at 256 texels. Lightmap 512: a
     * smaller texture-space target than the default 2048, quick on a CPU
     * renderer (llvmpipe). */
    int width, height;
    glfwGetFramebufferSize(window, &width, &height); /* pixels, on HiDPI too */
    sf_scene scene;
    sf_scene_defaults(&scene);
    scene.width = width;
    scene.height = height - TOOLBAR;
    sf_render_settings settings = sf_render_settings_defaults();
    settings.lightmap_size = 512;
    sf_error err = {0};
    sf_session session = {0}; /* closing a zeroed session is fine */
    sf_preset *skin = sf_preset_load_builtin("octopus", &err);
    sf_session_desc desc = {.scene = &scene, .settings = &settings,
                            .current_context = glfwGetProcAddress, .preset = skin,
                            .texture_size = 256};
    bool ok = skin && load_host_gl() && sf_session_open(&session, &desc, &err);
    if (!ok) {
        fprintf(stderr, "glfw_host: %s\n", err.message[0] ? err.message : "no GL functions");
    } else {
        /* The skin's own values (roughness, scattering radius, ...) from the
         * preset, over the defaults. */
        sf_render_settings_apply_texture_set(&settings, &session.set);
    }

    for (int frame = 0; ok && !glfwWindowShouldClose(window) && (!frames || frame < frames);
         frame++) {
        glfwPollEvents();
        turn_camera(&scene.camera, 2);
        ok = sf_session_draw(&session, &scene, &settings, &err);
        if (!ok) {
            fprintf(stderr, "glfw_host: %s\n", err.message);
            break;
        }
        /* skinforge's frame into framebuffer 0 (the window), below the toolbar. */
        sf_renderer_blit(session.renderer, 0, 0, 0, scene.width, scene.height);
        draw_toolbar(width, height);
        if (screenshot_path && frame == frames - 1 &&
            (ok = screenshot(screenshot_path, width, height)))
            printf("wrote %s (%dx%d, %d frames)\n", screenshot_path, width, height, frames);
        glfwSwapBuffers(window);
    }

    /* skinforge's GL objects go while the host's context is still current. */
    sf_session_close(&session);
    sf_preset_free(skin);
    glfwDestroyWindow(window);
    glfwTerminate();
    return ok ? 0 : 1;
}
