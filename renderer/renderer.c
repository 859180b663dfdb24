/* The frame: targets, the per-frame uniforms, and the passes in order. */
#include "renderer_internal.h"
#include "sf_math.h"

#include <math.h>
#include <stddef.h>
#include <stdlib.h>
#include <string.h>

struct sf_renderer {
    sf_pass_forward forward;
    sf_pass_background background;
    sf_pass_display display;
    sf_frame_targets targets;
    GLuint frame_buffer;        /* uniform buffer with sf_frame_uniforms */
    GLuint vertex_array, vertex_buffer, index_buffer;
    GLsizei index_count;
    sf_mesh_bounds mesh_bounds;
    GLuint environment_map;
    float irradiance_sh[9][3];
    sf_texture_set default_set;
    const sf_texture_set *set;
};

sf_render_settings sf_render_settings_defaults(void)
{
    return (sf_render_settings){
        .exposure = 0.0f,
        .specular = 0.25f,
        .specular_exponent = 40.0f,
        .normal_strength = 1.0f,
    };
}

sf_renderer *sf_renderer_create(const sf_renderer_desc *desc, sf_error *err)
{
    sf_renderer *renderer = calloc(1, sizeof *renderer);
    if (!renderer)
        return sf_error_set(err, "out of memory"), NULL;
    if (!sf_pass_forward_create(&renderer->forward, err) ||
        !sf_pass_background_create(&renderer->background, err) ||
        !sf_pass_display_create(&renderer->display, desc->colour, desc->display,
                                desc->view, err)) {
        sf_renderer_destroy(renderer);
        return NULL;
    }
    glCreateBuffers(1, &renderer->frame_buffer);
    glNamedBufferStorage(renderer->frame_buffer, sizeof(sf_frame_uniforms), NULL,
                         GL_DYNAMIC_STORAGE_BIT);
    sf_texture_set_defaults(&renderer->default_set);
    renderer->set = &renderer->default_set;
    return renderer;
}

static void release_targets(sf_frame_targets *targets)
{
    glDeleteFramebuffers(1, &targets->framebuffer);
    GLuint textures[3] = {targets->hdr_colour, targets->depth, targets->display_colour};
    glDeleteTextures(3, textures);
    memset(targets, 0, sizeof *targets);
}

static void release_mesh(sf_renderer *renderer)
{
    glDeleteVertexArrays(1, &renderer->vertex_array);
    GLuint buffers[2] = {renderer->vertex_buffer, renderer->index_buffer};
    glDeleteBuffers(2, buffers);
    renderer->vertex_array = renderer->vertex_buffer = renderer->index_buffer = 0;
    renderer->index_count = 0;
}

void sf_renderer_destroy(sf_renderer *renderer)
{
    if (!renderer)
        return;
    sf_pass_forward_destroy(&renderer->forward);
    sf_pass_background_destroy(&renderer->background);
    sf_pass_display_destroy(&renderer->display);
    release_targets(&renderer->targets);
    release_mesh(renderer);
    glDeleteBuffers(1, &renderer->frame_buffer);
    glDeleteTextures(1, &renderer->environment_map);
    free(renderer);
}

bool sf_renderer_set_mesh(sf_renderer *renderer, const sf_mesh *mesh, sf_error *err)
{
    if (!mesh->triangle_count)
        return sf_error_set(err, "mesh has no triangles");
    release_mesh(renderer);
    glCreateBuffers(1, &renderer->vertex_buffer);
    glNamedBufferStorage(renderer->vertex_buffer,
                         (GLsizeiptr)mesh->vertex_count * sizeof(sf_vertex),
                         mesh->vertices, 0);
    glCreateBuffers(1, &renderer->index_buffer);
    glNamedBufferStorage(renderer->index_buffer,
                         (GLsizeiptr)mesh->triangle_count * 3 * sizeof(uint32_t),
                         mesh->indices, 0);
    GLuint vao;
    glCreateVertexArrays(1, &vao);
    glVertexArrayVertexBuffer(vao, 0, renderer->vertex_buffer, 0, sizeof(sf_vertex));
    glVertexArrayElementBuffer(vao, renderer->index_buffer);
    static const struct { GLint size; size_t offset; } attributes[4] = {
        {3, offsetof(sf_vertex, position)},
        {3, offsetof(sf_vertex, normal)},
        {4, offsetof(sf_vertex, tangent)},
        {2, offsetof(sf_vertex, uv)},
    };
    for (GLuint i = 0; i < 4; i++) {
        glEnableVertexArrayAttrib(vao, i);
        glVertexArrayAttribFormat(vao, i, attributes[i].size, GL_FLOAT, GL_FALSE,
                                  (GLuint)attributes[i].offset);
        glVertexArrayAttribBinding(vao, i, 0);
    }
    renderer->vertex_array = vao;
    renderer->index_count = (GLsizei)(mesh->triangle_count * 3);
    renderer->mesh_bounds = sf_mesh_compute_bounds(mesh);
    return true;
}

bool sf_renderer_set_environment(sf_renderer *renderer,
                                 const sf_environment *environment, sf_error *err)
{
    const sf_image *image = &environment->radiance;
    if (image->type != SF_PIXEL_FLOAT || image->channels != 3)
        return sf_error_set(err, "environment: expected float RGB radiance");
    glDeleteTextures(1, &renderer->environment_map);
    GLuint texture;
    glCreateTextures(GL_TEXTURE_2D, 1, &texture);
    int levels = 1;
    for (int size = image->width; size > 1; size /= 2)
        levels++;
    /* RGBA16F: half floats hold the sun's radiance (up to 65504) and the
     * darkest floor alike. */
    glTextureStorage2D(texture, levels, GL_RGBA16F, image->width, image->height);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTextureSubImage2D(texture, 0, 0, 0, image->width, image->height, GL_RGB, GL_FLOAT,
                        image->pixels);
    glGenerateTextureMipmap(texture);
    glTextureParameteri(texture, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTextureParameteri(texture, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTextureParameteri(texture, GL_TEXTURE_WRAP_S, GL_REPEAT);      /* around */
    glTextureParameteri(texture, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE); /* poles */
    renderer->environment_map = texture;
    memcpy(renderer->irradiance_sh, environment->irradiance_sh,
           sizeof renderer->irradiance_sh);
    return true;
}

void sf_renderer_set_texture_set(sf_renderer *renderer, const sf_texture_set *set)
{
    renderer->set = set ? set : &renderer->default_set;
}

static void ensure_targets(sf_frame_targets *targets, int width, int height)
{
    if (targets->width == width && targets->height == height)
        return;
    release_targets(targets);
    targets->width = width;
    targets->height = height;
    GLuint *textures[3] = {&targets->hdr_colour, &targets->depth, &targets->display_colour};
    const GLenum formats[3] = {GL_RGBA16F, GL_DEPTH_COMPONENT32F, GL_RGBA8};
    for (int i = 0; i < 3; i++) {
        glCreateTextures(GL_TEXTURE_2D, 1, textures[i]);
        glTextureStorage2D(*textures[i], 1, formats[i], width, height);
        glTextureParameteri(*textures[i], GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTextureParameteri(*textures[i], GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    }
    glCreateFramebuffers(1, &targets->framebuffer);
    glNamedFramebufferTexture(targets->framebuffer, GL_COLOR_ATTACHMENT0,
                              targets->hdr_colour, 0);
    glNamedFramebufferTexture(targets->framebuffer, GL_DEPTH_ATTACHMENT, targets->depth, 0);
}

/* Near and far planes that hold the whole mesh, whatever its units. */
static void depth_range(const sf_mesh_bounds *bounds, sf_vec3 eye, float *near_plane,
                        float *far_plane)
{
    float distance = sf_vec3_length(sf_vec3_sub(sf_vec3_from(bounds->centre), eye));
    float radius = bounds->radius > 0 ? bounds->radius : 1.0f;
    *far_plane = distance + 2.0f * radius;
    *near_plane = fmaxf(distance - 2.0f * radius, *far_plane * 1e-4f);
}

static void fill_uniforms(const sf_renderer *renderer, const sf_scene *scene,
                          const sf_render_settings *settings, sf_frame_uniforms *u)
{
    memset(u, 0, sizeof *u);
    const sf_camera *camera = &scene->camera;
    sf_vec3 eye = sf_vec3_from(camera->position), target = sf_vec3_from(camera->target);
    sf_vec3 forward = sf_vec3_normalise(sf_vec3_sub(target, eye));
    sf_vec3 right = sf_vec3_normalise(sf_vec3_cross(forward, sf_vec3_from(camera->up)));
    sf_vec3 up = sf_vec3_cross(right, forward);
    float aspect = (float)scene->width / (float)scene->height;
    float fov = camera->fov_y_degrees * 3.14159265f / 180.0f;
    float near_plane, far_plane;
    depth_range(&renderer->mesh_bounds, eye, &near_plane, &far_plane);
    sf_mat4 view_projection = sf_mat4_multiply(
        sf_mat4_perspective(fov, aspect, near_plane, far_plane),
        sf_mat4_look_at(eye, target, sf_vec3_from(camera->up)));
    memcpy(u->view_projection, view_projection.m, sizeof u->view_projection);
    float tan_half = tanf(0.5f * fov);
    const sf_vec3 basis[4] = {eye, right, up, forward};
    float *rows[4] = {u->camera_position, u->camera_right, u->camera_up, u->camera_forward};
    for (int i = 0; i < 4; i++) {
        rows[i][0] = basis[i].x, rows[i][1] = basis[i].y, rows[i][2] = basis[i].z;
    }
    u->camera_right[3] = tan_half * aspect;
    u->camera_up[3] = tan_half;

    u->light_count = scene->light_count;
    for (int i = 0; i < scene->light_count; i++) {
        const sf_light *light = &scene->lights[i];
        if (light->type == SF_LIGHT_DIRECTIONAL) {
            sf_vec3 toward = sf_vec3_normalise(sf_vec3_scale(sf_vec3_from(light->direction), -1));
            u->light_vector[i][0] = toward.x, u->light_vector[i][1] = toward.y;
            u->light_vector[i][2] = toward.z, u->light_vector[i][3] = 0;
        } else {
            for (int k = 0; k < 3; k++)
                u->light_vector[i][k] = light->position[k];
            u->light_vector[i][3] = 1;
        }
        for (int k = 0; k < 3; k++)
            u->light_radiance[i][k] = light->colour[k] * light->intensity;
    }
    for (int k = 0; k < 9; k++)
        for (int c = 0; c < 3; c++)
            u->irradiance_sh[k][c] = renderer->irradiance_sh[k][c] * scene->environment_intensity;
    float rotation = scene->environment_rotation_degrees * 3.14159265f / 180.0f;
    u->environment[0] = scene->environment_intensity;
    u->environment[1] = cosf(rotation);
    u->environment[2] = sinf(rotation);
    u->material[0] = settings->specular;
    u->material[1] = settings->specular_exponent;
    u->material[2] = settings->normal_strength;
}

bool sf_renderer_draw(sf_renderer *renderer, const sf_scene *scene,
                      const sf_render_settings *settings, sf_error *err)
{
    if (!renderer->vertex_array || !renderer->environment_map)
        return sf_error_set(err, "renderer: set a mesh and an environment before drawing");
    ensure_targets(&renderer->targets, scene->width, scene->height);
    sf_frame_uniforms uniforms;
    fill_uniforms(renderer, scene, settings, &uniforms);
    glNamedBufferSubData(renderer->frame_buffer, 0, sizeof uniforms, &uniforms);
    glBindBufferBase(GL_UNIFORM_BUFFER, 0, renderer->frame_buffer);

    sf_pass_forward_run(&renderer->forward, &renderer->targets, renderer->vertex_array,
                        renderer->index_count, renderer->set);
    sf_pass_background_run(&renderer->background, &renderer->targets,
                           renderer->environment_map);
    sf_pass_display_run(&renderer->display, &renderer->targets, settings->exposure);
    GLenum error = glGetError();
    if (error != GL_NO_ERROR)
        return sf_error_set(err, "OpenGL error 0x%x while drawing", error);
    return true;
}

/* Reads a target into an image, rows top-down. */
static bool read_target(GLuint texture, int width, int height, sf_pixel_type type,
                        sf_image *out, sf_error *err)
{
    if (!texture)
        return sf_error_set(err, "renderer: nothing drawn yet");
    if (!sf_image_alloc(out, width, height, 4, type, err))
        return false;
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glGetTextureImage(texture, 0, GL_RGBA, type == SF_PIXEL_FLOAT ? GL_FLOAT : GL_UNSIGNED_BYTE,
                      (GLsizei)sf_image_size_bytes(out), out->pixels);
    sf_image_flip_rows(out);
    return true;
}

bool sf_renderer_read_display(sf_renderer *renderer, sf_image *out, sf_error *err)
{
    const sf_frame_targets *t = &renderer->targets;
    return read_target(t->display_colour, t->width, t->height, SF_PIXEL_U8, out, err);
}

bool sf_renderer_read_linear(sf_renderer *renderer, sf_image *out, sf_error *err)
{
    const sf_frame_targets *t = &renderer->targets;
    return read_target(t->hdr_colour, t->width, t->height, SF_PIXEL_FLOAT, out, err);
}
