/* With a backend name: that backend starts and runs a compute shader, or
 * the test reports itself skipped with the reason (CMake registers one test
 * per backend). Without: the default preference list and its errors. */
#include "sf_gl.h"
#include "sf_gl_context.h"
#include "test_util.h"

#include <stdlib.h>
#include <string.h>

/* A compute shader writes each texel's coordinates; reading them back
 * shows the context runs real GL 4.5 work, not only that it was created. */
static void check_compute(const char *name)
{
    static const char *source =
        "#version 450 core\n"
        "layout(local_size_x = 8, local_size_y = 8) in;\n"
        "layout(r32f, binding = 0) writeonly uniform image2D target;\n"
        "void main() { ivec2 p = ivec2(gl_GlobalInvocationID.xy);\n"
        "  imageStore(target, p, vec4(float(p.x + 100 * p.y))); }\n";
    GLuint shader = glCreateShader(GL_COMPUTE_SHADER);
    glShaderSource(shader, 1, &source, NULL);
    glCompileShader(shader);
    GLuint program = glCreateProgram();
    glAttachShader(program, shader);
    glLinkProgram(program);
    GLint linked = 0;
    glGetProgramiv(program, GL_LINK_STATUS, &linked);
    CHECK_MSG(linked, "%s: compute program did not link", name);
    GLuint texture;
    glCreateTextures(GL_TEXTURE_2D, 1, &texture);
    glTextureStorage2D(texture, 1, GL_R32F, 16, 16);
    glUseProgram(program);
    glBindImageTexture(0, texture, 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_R32F);
    glDispatchCompute(2, 2, 1);
    glMemoryBarrier(GL_TEXTURE_UPDATE_BARRIER_BIT);
    float texels[16 * 16];
    glGetTextureImage(texture, 0, GL_RED, GL_FLOAT, sizeof texels, texels);
    int wrong = 0;
    for (int y = 0; y < 16; y++)
        for (int x = 0; x < 16; x++)
            wrong += texels[y * 16 + x] != (float)(x + 100 * y);
    CHECK_MSG(wrong == 0, "%s: %d texels wrong", name, wrong);
    CHECK(glGetError() == GL_NO_ERROR);
    glDeleteTextures(1, &texture);
    glDeleteProgram(program);
    glDeleteShader(shader);
}

int main(int argc, char **argv)
{
    if (argc > 1) {
        /* One backend: it starts and runs compute, or the test is skipped
         * saying why (CTest lists skipped tests with their output). */
        sf_error err = {0};
        sf_gl_context *context = sf_gl_context_create(
            &(sf_gl_context_desc){.preference = argv[1], .debug = 1}, &err);
        if (!context)
            sf_test_skip("backend %s cannot start here: %s", argv[1], err.message);
        printf("backend %s: %s; %s; %s\n", argv[1], sf_gl_context_description(context),
               (const char *)glGetString(GL_RENDERER), (const char *)glGetString(GL_VERSION));
        CHECK(strcmp(sf_gl_context_backend(context), argv[1]) == 0);
        CHECK(sf_gl_context_has_default_framebuffer(context) == (strcmp(argv[1], "glfw") == 0));
        CHECK((sf_gl_context_window(context) != NULL) == (strcmp(argv[1], "glfw") == 0));
        check_compute(argv[1]);
        /* A debug context counts each GL error as it happens: none above,
         * then one (a texture name never made, bound in a core context). */
        char first[512];
        CHECK(sf_gl_context_errors(context, first, sizeof first) == 0);
        glBindTexture(GL_TEXTURE_2D, 123456);
        unsigned long errors = sf_gl_context_errors(context, first, sizeof first);
        CHECK_MSG(errors == 1 && first[0], "%s: %lu GL errors counted after one", argv[1],
                  errors);
        CHECK(glGetError() == GL_INVALID_OPERATION);
        printf("backend %s: a GL error counted through KHR_debug: %s\n", argv[1], first);
        sf_gl_context_destroy(context);
        return sf_test_finish("test_gl_backends");
    }

    /* The default preference list always finds a context: OSMesa or Mesa's
     * EGL on any machine skinforge supports. */
    sf_error err = {0};
    sf_gl_context *context = sf_gl_context_create(NULL, &err);
    CHECK_MSG(context != NULL, "no backend of the default list started: %s", err.message);
    sf_gl_context_destroy(context);

    /* The preference list: unknown names are refused before anything starts,
     * repeated names are allowed. */
    CHECK(!sf_gl_preference_check("egl,vulkan", &err));
    CHECK(strcmp(err.message, "unknown GL backend 'vulkan' in 'egl,vulkan' (expected a "
                              "comma-separated list of egl, osmesa, glfw)") == 0);
    CHECK(!sf_gl_preference_check("", &err));
    CHECK(sf_gl_preference_check("osmesa,egl,osmesa", &err));
    sf_gl_context *none = sf_gl_context_create(&(sf_gl_context_desc){.preference = "gl"}, &err);
    CHECK(none == NULL);
    /* Every failure is listed: a window without a display, then OSMesa
     * pointed at a library that is not there is not testable portably, so
     * the window alone. */
    setenv("DISPLAY", "", 1);
    none = sf_gl_context_create(&(sf_gl_context_desc){.preference = "glfw"}, &err);
    CHECK(none == NULL);
    CHECK_MSG(strncmp(err.message, "no OpenGL 4.5 core context (tried glfw): glfw: no display",
                      57) == 0, "%s", err.message);
    return sf_test_finish("test_gl_backends");
}
