/* Shadow maps (skin mode). Reads: the mesh, frame uniforms. Writes: one
 * depth layer per light, seen from the light: an orthographic view of the
 * mesh's bounding sphere along a directional light, a perspective one from a
 * point light toward it. Drawn only when the lights or the mesh change (the
 * renderer compares the light views), so a turning camera costs no shadow
 * pass. The texture-space irradiance and the composition read them through
 * shaders/shadow.glsl. */
#include "renderer_internal.h"
#include "sf_math.h"

#include <string.h>

bool sf_pass_shadow_map_create(sf_pass_shadow_map *pass, sf_gpu *gpu, sf_error *err)
{
    pass->program = sf_gpu_graphics_program(gpu, "shadow_map_vertex.glsl",
                                            "shadow_map_fragment.glsl", err);
    return pass->program != 0;
}

void sf_shadow_light_views(const sf_scene *scene, const sf_mesh_bounds *bounds,
                           sf_frame_uniforms *u)
{
    sf_vec3 centre = sf_vec3_from(bounds->centre);
    float radius = bounds->radius > 0 ? bounds->radius : 1.0f;
    for (int i = 0; i < scene->light_count; i++) {
        const sf_light *light = &scene->lights[i];
        sf_vec3 toward; /* the way light travels, into the model */
        sf_mat4 projection;
        float near_plane, far_plane, eye_distance;
        bool perspective = light->type == SF_LIGHT_POINT;
        if (perspective) {
            sf_vec3 position = sf_vec3_from(light->position);
            eye_distance = sf_vec3_length(sf_vec3_sub(centre, position));
            /* A point light inside the bounding sphere would need a cube map:
             * it lights unshadowed (docs/renderer.md). */
            if (eye_distance < 1.05f * radius) {
                memset(u->light_shadow[i], 0, sizeof u->light_shadow[i]);
                continue;
            }
            toward = sf_vec3_scale(sf_vec3_sub(centre, position), 1.0f / eye_distance);
            near_plane = eye_distance - radius;
            far_plane = eye_distance + radius;
            projection = sf_mat4_perspective(2.0f * asinf(radius / eye_distance), 1.0f,
                                             near_plane, far_plane);
        } else {
            toward = sf_vec3_normalise(sf_vec3_from(light->direction));
            eye_distance = 2.0f * radius;
            near_plane = radius;
            far_plane = 3.0f * radius;
            projection = sf_mat4_orthographic(radius, near_plane, far_plane);
        }
        sf_vec3 eye = sf_vec3_sub(centre, sf_vec3_scale(toward, eye_distance));
        sf_vec3 up = fabsf(toward.y) < 0.9f ? (sf_vec3){0, 1, 0} : (sf_vec3){1, 0, 0};
        sf_mat4 view_projection = sf_mat4_multiply(projection, sf_mat4_look_at(eye, centre, up));
        memcpy(u->light_view_projection[i], view_projection.m, sizeof view_projection.m);
        const float shadow[4] = {1, perspective, near_plane, far_plane};
        memcpy(u->light_shadow[i], shadow, sizeof shadow);
    }
}

void sf_pass_shadow_map_run(const sf_pass_shadow_map *pass, const sf_shadow_targets *targets,
                            GLuint vertex_array, GLsizei index_count, int light_count)
{
    glUseProgram(pass->program);
    glBindFramebuffer(GL_FRAMEBUFFER, targets->framebuffer);
    glViewport(0, 0, targets->size, targets->size);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    glDisable(GL_CULL_FACE); /* open scans: both sides cast */
    /* Slope-scaled offset against shadow acne on surfaces that face the
     * light at grazing angles. */
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(1.5f, 2.0f);
    glBindVertexArray(vertex_array);
    const float far_depth = 1.0f;
    for (int i = 0; i < light_count && i < targets->layers; i++) {
        glNamedFramebufferTextureLayer(targets->framebuffer, GL_DEPTH_ATTACHMENT,
                                       targets->depth, 0, i);
        glClearNamedFramebufferfv(targets->framebuffer, GL_DEPTH, 0, &far_depth);
        glProgramUniform1i(pass->program, glGetUniformLocation(pass->program, "light_index"), i);
        glDrawElements(GL_TRIANGLES, index_count, GL_UNSIGNED_INT, NULL);
    }
    glBindVertexArray(0);
    glDisable(GL_POLYGON_OFFSET_FILL);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

void sf_bind_shadow_maps(const sf_shadow_targets *targets)
{
    glBindTextureUnit(SF_UNIT_SHADOW_COMPARE, targets->depth);
    glBindSampler(SF_UNIT_SHADOW_COMPARE, targets->compare_sampler);
    glBindTextureUnit(SF_UNIT_SHADOW_DEPTH, targets->depth);
    glBindSampler(SF_UNIT_SHADOW_DEPTH, targets->depth_sampler);
}

void sf_pass_shadow_map_destroy(sf_pass_shadow_map *pass)
{
    glDeleteProgram(pass->program);
    pass->program = 0;
}
