/* Every GL backend that can start on this machine is started and made to
 * run a compute shader; the ones that cannot start are reported as skipped,
 * with why. Arguments: backend names to try (default: all). A backend named
 * on the command line must start. */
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
    const char *all[] = {"egl", "osmesa", "glfw"};
    int count = argc > 1 ? argc - 1 : 3;
    const char **names = argc > 1 ? (const char **)argv + 1 : all;
    int started = 0;
    for (int i = 0; i < count; i++) {
        sf_error err = {{0}};
        sf_gl_context *context =
            sf_gl_context_create(&(sf_gl_context_desc){.preference = names[i]}, &err);
        if (!context) {
            CHECK_MSG(argc == 1, "%s was asked for and did not start: %s", names[i],
                      err.message);
            printf("skipped backend %s: %s\n", names[i], err.message);
            continue;
        }
        started++;
        printf("backend %s: %s; %s; %s\n", names[i], sf_gl_context_description(context),
               (const char *)glGetString(GL_RENDERER), (const char *)glGetString(GL_VERSION));
        CHECK(strcmp(sf_gl_context_backend(context), names[i]) == 0);
        check_compute(names[i]);
        sf_gl_context_destroy(context);
    }
    CHECK_MSG(started > 0, "no backend started at all");

    /* The preference list: unknown names are refused before anything starts,
     * repeated names are allowed. */
    sf_error err = {{0}};
    CHECK(!sf_gl_preference_check("egl,vulkan", &err));
    CHECK(strcmp(err.message, "unknown GL backend 'vulkan' in 'egl,vulkan' (expected a "
                              "comma-separated list of egl, osmesa, glfw)") == 0);
    CHECK(!sf_gl_preference_check("", &err));
    CHECK(sf_gl_preference_check("osmesa,egl,osmesa", &err));
    sf_gl_context *none = sf_gl_context_create(&(sf_gl_context_desc){.preference = "gl"}, &err);
    CHECK(none == NULL);
    return sf_test_finish("test_gl_backends");
}
