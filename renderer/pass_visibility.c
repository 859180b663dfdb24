/* The visibility buffer, the G-buffer's first step (thesis 2.3.3, 1.5).
 * Reads: the mesh, frame uniforms. Writes: depth (R32F, written through
 * its R32UI view) and visibility (the nearest triangle under each pixel).
 * Not through the ROPs and depth test: the H100's graphics front end is
 * its narrowest path (fragment shaders on 4 of 132 SMs, ROPs at 56 GB/s,
 * ../shared/notes/gpu-facts.md), and a dense mesh's triangles cover a
 * pixel or two each, so a compute pass rasterises the small ones and lists
 * the rest, which the rasteriser then draws into the same buffers
 * (shaders/visibility_triangles.glsl, visibility_fragment.glsl). Only
 * depth is cleared (in compute): every pass after this one reads the
 * other targets where depth says a surface is. */
#include "renderer_internal.h"

#include <stddef.h>

/* glDrawElementsIndirect's command; the compute pass counts the indices. */
typedef struct draw_command {
    GLuint count, instance_count, first_index, base_vertex, base_instance;
} draw_command;

bool sf_pass_visibility_create(sf_pass_visibility *pass, sf_gpu *gpu, sf_error *err)
{
    *pass = (sf_pass_visibility){0};
    pass->clear_program = sf_gpu_compute_program(gpu, "visibility_clear.glsl", NULL, err);
    pass->triangle_program =
        pass->clear_program ? sf_gpu_compute_program(gpu, "visibility_triangles.glsl", NULL, err)
                            : 0;
    pass->large_program = pass->triangle_program
                              ? sf_gpu_graphics_program(gpu, "visibility_vertex.glsl",
                                                        "visibility_fragment.glsl", err)
                              : 0;
    return pass->large_program != 0;
}

static void release_mesh(sf_pass_visibility *pass)
{
    glDeleteVertexArrays(1, &pass->large_vertex_array);
    GLuint buffers[3] = {pass->large_ids, pass->large_indices, pass->large_draw};
    glDeleteBuffers(3, buffers);
    pass->large_vertex_array = pass->large_ids = pass->large_indices = pass->large_draw = 0;
    pass->triangle_count = 0;
}

void sf_pass_visibility_set_mesh(sf_pass_visibility *pass, sf_gpu *gpu, GLuint vertex_buffer,
                                 GLuint index_buffer, GLsizei triangle_count)
{
    release_mesh(pass);
    /* Room for every triangle to be large (a plane seen close). */
    pass->large_ids = sf_gpu_buffer(gpu, triangle_count * (GLsizeiptr)sizeof(GLuint), NULL, 0);
    pass->large_indices =
        sf_gpu_buffer(gpu, 3 * triangle_count * (GLsizeiptr)sizeof(GLuint), NULL, 0);
    pass->large_draw =
        sf_gpu_buffer(gpu, sizeof(draw_command), NULL, GL_DYNAMIC_STORAGE_BIT);
    pass->large_vertex_array = sf_gpu_mesh_vertex_array(gpu, vertex_buffer, pass->large_indices);
    pass->vertex_buffer = vertex_buffer;
    pass->index_buffer = index_buffer;
    pass->triangle_count = triangle_count;
}

static void run_stage(const sf_pass_visibility *pass, const sf_screen_targets *targets, int stage)
{
    glUseProgram(pass->triangle_program);
    glProgramUniform1i(pass->triangle_program,
                       glGetUniformLocation(pass->triangle_program, "stage"), stage);
    glDispatchCompute(((GLuint)pass->triangle_count + 63) / 64, 1, 1);
    glMemoryBarrier(GL_SHADER_IMAGE_ACCESS_BARRIER_BIT | GL_SHADER_STORAGE_BARRIER_BIT |
                    GL_COMMAND_BARRIER_BIT | GL_ELEMENT_ARRAY_BARRIER_BIT);
    glUseProgram(pass->large_program);
    glProgramUniform1i(pass->large_program, glGetUniformLocation(pass->large_program, "stage"),
                       stage);
    glBindFramebuffer(GL_FRAMEBUFFER, targets->framebuffer);
    glViewport(0, 0, targets->width, targets->height);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE); /* scans and tentacle tips can be open */
    glBindVertexArray(pass->large_vertex_array);
    glBindBuffer(GL_DRAW_INDIRECT_BUFFER, pass->large_draw);
    glDrawElementsIndirect(GL_TRIANGLES, GL_UNSIGNED_INT, NULL);
    glBindBuffer(GL_DRAW_INDIRECT_BUFFER, 0);
    glBindVertexArray(0);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glMemoryBarrier(GL_SHADER_IMAGE_ACCESS_BARRIER_BIT | GL_TEXTURE_FETCH_BARRIER_BIT);
}

void sf_pass_visibility_run(const sf_pass_visibility *pass, const sf_screen_targets *targets)
{
    glBindImageTexture(0, targets->depth_bits, 0, GL_FALSE, 0, GL_READ_WRITE, GL_R32UI);
    glBindImageTexture(1, targets->visibility, 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_R32UI);
    glUseProgram(pass->clear_program);
    sf_gpu_dispatch_2d(targets->width, targets->height);

    const draw_command none = {.instance_count = 1};
    glNamedBufferSubData(pass->large_draw, 0, sizeof none, &none);
    glProgramUniform1ui(pass->triangle_program,
                        glGetUniformLocation(pass->triangle_program, "triangle_count"),
                        (GLuint)pass->triangle_count);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 1, pass->vertex_buffer);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 2, pass->index_buffer);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 3, pass->large_ids);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 4, pass->large_indices);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 5, pass->large_draw);
    run_stage(pass, targets, 0);
    run_stage(pass, targets, 1);
}

void sf_pass_visibility_destroy(sf_pass_visibility *pass)
{
    release_mesh(pass);
    glDeleteProgram(pass->clear_program);
    glDeleteProgram(pass->triangle_program);
    glDeleteProgram(pass->large_program);
    *pass = (sf_pass_visibility){0};
}
