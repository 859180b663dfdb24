/* The frame: targets, per-frame uniforms, and the passes of the shading
 * mode in order (sf_renderer.h lists them; docs/renderer.md explains each). */
#include "renderer_internal.h"
#include "sf_gpu_limits.h"
#include "sf_math.h"

#include <math.h>
#include <stddef.h>
#include <stdlib.h>
#include <string.h>

struct sf_renderer {
    sf_gpu gpu;
    sf_pass_texture_space_raster texture_space_raster;
    sf_pass_texture_space_lighting texture_space_lighting;
    sf_pass_tsd_blur tsd_blur;
    sf_pass_visibility visibility;
    sf_pass_gbuffer gbuffer;
    sf_pass_ssao ssao;
    sf_pass_gtao gtao;
    sf_pass_compose compose;
    sf_pass_present present;
    sf_pass_display display;
    sf_pass_shadow_map shadow_map;
    sf_pass_skin_irradiance skin_irradiance;
    sf_pass_skin_diffusion skin_diffusion;
    sf_pass_skin_compose skin_compose;
    sf_pass_environment_prefilter environment_prefilter;
    sf_texture_space_targets texture_space;
    sf_screen_targets screen;
    sf_shadow_targets shadows;
    sf_diffused_light diffused_light; /* skin mode: the last frame's diffusion */
    /* The light views the shadow maps hold: redrawn when these change. */
    float shadow_views[SF_MAX_LIGHTS][16];
    int shadow_view_count;
    bool shadows_stale;
    /* One presented pair per size, made with the targets of that size, so
     * switching views allocates nothing. */
    sf_present_targets presented_texture_space, presented_screen;
    sf_mesh_maps mesh_maps;  /* the caller's (size 0: none) */
    const sf_present_targets *presented; /* the last frame's */
    bool texture_space_stale;   /* mesh or lightmap size changed */
    GLuint frame_buffer;        /* uniform buffer with sf_frame_uniforms */
    GLuint vertex_array, vertex_buffer, index_buffer;
    GLuint triangle_charts;     /* each triangle's UV chart (the raster's SSBO) */
    GLsizei index_count;        /* the mesh's; the seam gutter's follow */
    GLsizei gutter_index_count;
    sf_shading raster_shading;  /* the mode the texture-space raster was made for */
    float lightmap_margin;      /* skin mode's UV margin: SF_SKIN_LIGHTMAP_MARGIN or 0 */
    sf_mesh_bounds mesh_bounds;
    float mm_per_unit;
    float mm_per_uv;            /* the mesh's mean: mm_per_uv_unit */
    GLuint environment_map;
    float irradiance_sh[9][3];
    /* Split-sum specular: the prefiltered environment (per environment) and
     * the BRDF table (once); sf_renderer_draw binds them for every pass,
     * compose reads them through shaders/environment.glsl. */
    GLuint environment_prefiltered, brdf_lut;
    sf_texture_set default_set;
    const sf_texture_set *set;
    /* GPU timestamps after each pass of the last frames, a ring, so that a
     * live loop reads a finished frame's while the GPU works on newer ones. */
    struct timed_frame {
        GLuint timestamps[SF_MAX_PASS_TIMINGS + 1];
        const char *pass[SF_MAX_PASS_TIMINGS];
        int count;
    } timed[SF_TIMED_FRAMES];
    long frames_drawn;
    GLuint blit_framebuffer;    /* reads the presented image for sf_renderer_blit */
};

static const char *const view_names[SF_VIEW_COUNT] = {
    [SF_VIEW_FINAL] = "final",
    [SF_VIEW_TEXTURE_POSITION] = "texture-position",
    [SF_VIEW_TEXTURE_NORMAL] = "texture-normal",
    [SF_VIEW_LIGHTMAP] = "lightmap",
    [SF_VIEW_LIGHTMAP_BLURRED] = "lightmap-blurred",
    [SF_VIEW_DEPTH] = "depth",
    [SF_VIEW_NORMAL] = "normal",
    [SF_VIEW_ALBEDO] = "albedo",
    [SF_VIEW_SSAO_HIGH] = "ssao-high",
    [SF_VIEW_SSAO_MEDIUM] = "ssao-medium",
    [SF_VIEW_SSAO_LOW] = "ssao-low",
    [SF_VIEW_SSAO] = "ssao",
    [SF_VIEW_GTAO] = "gtao",
    [SF_VIEW_AO] = "ao",
    [SF_VIEW_BAKE_AO] = "bake-ao",
    [SF_VIEW_BAKE_BENT_NORMAL] = "bake-bent-normal",
    [SF_VIEW_BAKE_THICKNESS] = "bake-thickness",
    [SF_VIEW_BAKE_CURVATURE] = "bake-curvature",
    [SF_VIEW_SSS] = "sss",
    [SF_VIEW_SPECULAR] = "specular",
    [SF_VIEW_REFLECTION] = "reflection",
};


const char *sf_render_view_name(sf_render_view view)
{
    return view >= 0 && view < SF_VIEW_COUNT ? view_names[view] : "?";
}

bool sf_render_view_from_name(const char *name, sf_render_view *out)
{
    for (int i = 0; i < SF_VIEW_COUNT; i++)
        if (strcmp(name, view_names[i]) == 0) {
            *out = (sf_render_view)i;
            return true;
        }
    return false;
}

const char *const sf_ao_mode_names[SF_AO_COUNT] = {"thesis", "gtao", "baked", "baked+gtao",
                                                    NULL};

const char *sf_ao_mode_name(sf_ao_mode mode)
{
    if (mode == SF_AO_DEFAULT)
        return "default";
    return mode > SF_AO_DEFAULT && mode < SF_AO_COUNT ? sf_ao_mode_names[mode - SF_AO_THESIS]
                                                      : "?";
}

bool sf_ao_mode_from_name(const char *name, sf_ao_mode *out)
{
    for (int i = 0; sf_ao_mode_names[i]; i++)
        if (strcmp(name, sf_ao_mode_names[i]) == 0) {
            *out = (sf_ao_mode)(SF_AO_THESIS + i);
            return true;
        }
    return false;
}

/* Thesis mode keeps the thesis's SSAO; skin mode takes the bake (occlusion
 * of the whole model, before diffusion) and GTAO (what the bake cannot
 * see: other objects, a changed pose). */
sf_ao_mode sf_ao_mode_resolve(sf_ao_mode mode, sf_shading shading)
{
    if (mode != SF_AO_DEFAULT)
        return mode;
    return shading == SF_SHADING_THESIS ? SF_AO_THESIS : SF_AO_BAKED_GTAO;
}

static bool ao_mode_has_gtao(sf_ao_mode mode)
{
    return mode == SF_AO_GTAO || mode == SF_AO_BAKED_GTAO;
}

bool sf_render_view_is_colour(sf_render_view view)
{
    switch (view) {
    case SF_VIEW_FINAL: case SF_VIEW_LIGHTMAP: case SF_VIEW_LIGHTMAP_BLURRED:
    case SF_VIEW_ALBEDO: case SF_VIEW_SSS: case SF_VIEW_SPECULAR: case SF_VIEW_REFLECTION:
        return true;
    default:
        return false;
    }
}

/* Translucency's default in each mode: 9 texels (thesis), x1 the scatter
 * radius (skin). */
static const float default_translucency[SF_SHADING_COUNT] = {
    [SF_SHADING_SKIN] = 1.0f,
    [SF_SHADING_THESIS] = 9.0f,
};

/* The thesis's values: SSAO 12 samples in 12 px, 16 in 60 px, 20 in 170 px
 * with a = 1, b = 2.2, c = 3.8 (3.2.4); bumpiness 1 (2.3.1); a 2048 lightmap
 * (the thesis used up to 2500). Skin mode's: d'Eon's measured skin (scatter
 * radius 1 mm, IOR 1.4), roughness 0.5 (alpha 0.25, near the Beckmann m of
 * 0.3 that d'Eon fits to skin). */
sf_render_settings sf_render_settings_defaults(void)
{
    return (sf_render_settings){
        .shading = SF_SHADING_SKIN,
        .skin = {.bumpiness = 1.0f, .reflectivity = 0.18f,
                 .translucency = default_translucency[SF_SHADING_SKIN],
                 .ambient = 1.0f, .diffuse = 1.0f, .specular = 0.3f,
                 .specular_exponent = 30.0f, .scatter_radius_mm = {1.0f, 1.0f, 1.0f},
                 .roughness = 0.5f, .ior = 1.4f},
        .ssao = {{12, 12.0f, 1.0f}, {16, 60.0f, 2.2f}, {20, 170.0f, 3.8f}},
        .effects = {.bump = true, .diffusion = true, .ssao = true, .reflections = true,
                    .specular = true, .shadows = true, .transmission = true},
        .ao = SF_AO_DEFAULT,
        .gtao_radius_mm = 40.0f,
        .lightmap_size = 2048,
        .exposure = 0.0f,
        .view = SF_VIEW_FINAL,
    };
}

sf_render_settings sf_render_settings_thesis_defaults(void)
{
    sf_render_settings settings = sf_render_settings_defaults();
    sf_render_settings_set_shading(&settings, SF_SHADING_THESIS);
    return settings;
}

void sf_render_settings_set_shading(sf_render_settings *settings, sf_shading shading)
{
    if (settings->skin.translucency == default_translucency[settings->shading])
        settings->skin.translucency = default_translucency[shading];
    settings->shading = shading;
}

float *sf_render_settings_skin_field(sf_render_settings *settings, sf_skin_key key)
{
    float *fields[SF_SKIN_KEY_COUNT] = {
        [SF_SKIN_BUMPINESS] = &settings->skin.bumpiness,
        [SF_SKIN_REFLECTIVITY] = &settings->skin.reflectivity,
        [SF_SKIN_TRANSLUCENCY] = &settings->skin.translucency,
        [SF_SKIN_AMBIENT] = &settings->skin.ambient,
        [SF_SKIN_DIFFUSE] = &settings->skin.diffuse,
        [SF_SKIN_SPECULAR] = &settings->skin.specular,
        [SF_SKIN_SPECULAR_EXPONENT] = &settings->skin.specular_exponent,
        [SF_SKIN_SCATTER_RADIUS] = settings->skin.scatter_radius_mm,
        [SF_SKIN_ROUGHNESS] = &settings->skin.roughness,
        [SF_SKIN_IOR] = &settings->skin.ior,
    };
    return fields[key];
}

void sf_render_settings_apply_texture_set(sf_render_settings *settings,
                                          const sf_texture_set *set)
{
    for (int k = 0; k < SF_SKIN_KEY_COUNT; k++)
        if (set->skin_set & (1u << k))
            memcpy(sf_render_settings_skin_field(settings, (sf_skin_key)k), set->skin[k],
                   sizeof(float) * (size_t)sf_skin_key_components((sf_skin_key)k));
    if (set->profile.count)
        settings->profile = set->profile;
    if (set->shading >= 0)
        sf_render_settings_set_shading(settings, (sf_shading)set->shading);
}

sf_renderer *sf_renderer_create(const sf_renderer_desc *desc, sf_error *err)
{
    sf_renderer *r = calloc(1, sizeof *r);
    if (!r)
        return sf_error_set(err, "out of memory"), NULL;
    sf_gpu *gpu = &r->gpu;
    if (!sf_pass_texture_space_raster_create(&r->texture_space_raster, gpu, err) ||
        !sf_pass_texture_space_lighting_create(&r->texture_space_lighting, gpu, err) ||
        !sf_pass_tsd_blur_create(&r->tsd_blur, gpu, err) ||
        !sf_pass_visibility_create(&r->visibility, gpu, err) ||
        !sf_pass_gbuffer_create(&r->gbuffer, gpu, err) ||
        !sf_pass_ssao_create(&r->ssao, gpu, err) ||
        !sf_pass_gtao_create(&r->gtao, gpu, err) ||
        !sf_pass_compose_create(&r->compose, gpu, err) ||
        !sf_pass_present_create(&r->present, gpu, err) ||
        !sf_pass_display_create(&r->display, gpu, desc->colour, desc->display, desc->view,
                                err) ||
        !sf_pass_shadow_map_create(&r->shadow_map, gpu, err) ||
        !sf_pass_skin_irradiance_create(&r->skin_irradiance, gpu, err) ||
        !sf_pass_skin_diffusion_create(&r->skin_diffusion, gpu, err) ||
        !sf_pass_skin_compose_create(&r->skin_compose, gpu, err) ||
        !sf_pass_environment_prefilter_create(&r->environment_prefilter, gpu, err) ||
        !sf_pass_brdf_lut_make(gpu, &r->brdf_lut, err)) {
        sf_renderer_destroy(r);
        return NULL;
    }
    r->frame_buffer = sf_gpu_buffer(gpu, sizeof(sf_frame_uniforms), NULL,
                                    GL_DYNAMIC_STORAGE_BIT);
    r->blit_framebuffer = sf_gpu_framebuffer(gpu);
    for (int i = 0; i < SF_TIMED_FRAMES; i++)
        glCreateQueries(GL_TIMESTAMP, SF_MAX_PASS_TIMINGS + 1, r->timed[i].timestamps);
    gpu->counters.gl_objects_created += SF_TIMED_FRAMES * (SF_MAX_PASS_TIMINGS + 1);
    sf_texture_set_defaults(&r->default_set);
    r->set = &r->default_set;
    return r;
}

/* Each group of targets as a table of its textures and their formats: what
 * makes them, deletes them and counts their bytes before they are made. */
typedef struct target_texture {
    size_t offset;            /* of the GLuint in its group's struct */
    GLenum format;
} target_texture;

static const target_texture texture_space_textures[] = {
    {offsetof(sf_texture_space_targets, position), GL_RGBA32F},
    {offsetof(sf_texture_space_targets, normal), GL_RGBA16F},
    {offsetof(sf_texture_space_targets, tangent), GL_RGBA16F},
    {offsetof(sf_texture_space_targets, bumped_normal), GL_RGBA16F},
    {offsetof(sf_texture_space_targets, lightmap), GL_RGBA16F},
    {offsetof(sf_texture_space_targets, blur_temporary), GL_RGBA16F},
    {offsetof(sf_texture_space_targets, lightmap_blurred), GL_RGBA16F},
    {offsetof(sf_texture_space_targets, stretch), GL_RG16F},
};

static const target_texture screen_textures[] = {
    {offsetof(sf_screen_targets, depth), GL_R32F},
    {offsetof(sf_screen_targets, visibility), GL_R32UI},
    {offsetof(sf_screen_targets, normal), GL_RGBA16F},
    {offsetof(sf_screen_targets, albedo), GL_RGBA16F},
    {offsetof(sf_screen_targets, uv), GL_RG32F},
    {offsetof(sf_screen_targets, ssao_raw), GL_RGBA16F},
    {offsetof(sf_screen_targets, ssao), GL_RGBA16F},
    {offsetof(sf_screen_targets, gtao_raw), GL_R16F},
    {offsetof(sf_screen_targets, gtao_temporary), GL_R16F},
    {offsetof(sf_screen_targets, gtao), GL_R16F},
    {offsetof(sf_screen_targets, hdr_colour), GL_RGBA16F},
};

static const target_texture presented_textures[] = {
    {offsetof(sf_present_targets, linear), GL_RGBA32F},
    {offsetof(sf_present_targets, display), GL_RGBA8},
};

#define COUNT(array) (sizeof array / sizeof array[0])

static GLuint *target_at(void *group, const target_texture *texture)
{
    return (GLuint *)((char *)group + texture->offset);
}

static void make_textures(sf_gpu *gpu, void *group, const target_texture *textures,
                          size_t count, int width, int height)
{
    for (size_t i = 0; i < count; i++)
        *target_at(group, &textures[i]) =
            sf_gpu_texture(gpu, textures[i].format, width, height, 1);
}

static void delete_textures(void *group, const target_texture *textures, size_t count)
{
    for (size_t i = 0; i < count; i++)
        sf_gpu_delete_texture(target_at(group, &textures[i]));
}

/* A group's bytes at a size, with the presented pair made beside it. */
static double group_bytes(const target_texture *textures, size_t count, int width, int height)
{
    double bytes = 0;
    for (size_t i = 0; i < count; i++)
        bytes += sf_gpu_texture_bytes(textures[i].format, width, height, 1);
    for (size_t i = 0; i < COUNT(presented_textures); i++)
        bytes += sf_gpu_texture_bytes(presented_textures[i].format, width, height, 1);
    return bytes;
}

/* Skin mode's Gaussians at both sizes and the half size's u pass and sum
 * (ensure_gaussians makes them). */
static void release_gaussians(sf_texture_space_targets *t)
{
    sf_gpu_delete_texture(&t->gaussians);
    sf_gpu_delete_texture(&t->gaussians_half);
    sf_gpu_delete_texture(&t->blur_temporary_half);
    sf_gpu_delete_texture(&t->half_sum);
    t->gaussian_layers = 0;
}

static void release_texture_space(sf_texture_space_targets *t)
{
    glDeleteFramebuffers(1, &t->framebuffer);
    delete_textures(t, texture_space_textures, COUNT(texture_space_textures));
    release_gaussians(t);
    memset(t, 0, sizeof *t);
}

static void release_screen(sf_screen_targets *t)
{
    glDeleteFramebuffers(1, &t->framebuffer);
    glDeleteTextures(1, &t->depth_bits);
    delete_textures(t, screen_textures, COUNT(screen_textures));
    memset(t, 0, sizeof *t);
}

static void release_presented(sf_present_targets *t)
{
    delete_textures(t, presented_textures, COUNT(presented_textures));
    memset(t, 0, sizeof *t);
}

static void release_shadows(sf_shadow_targets *t)
{
    glDeleteFramebuffers(1, &t->framebuffer);
    sf_gpu_delete_texture(&t->depth);
    GLuint samplers[2] = {t->compare_sampler, t->depth_sampler};
    glDeleteSamplers(2, samplers);
    memset(t, 0, sizeof *t);
}

static void release_mesh(sf_renderer *r)
{
    glDeleteVertexArrays(1, &r->vertex_array);
    GLuint buffers[3] = {r->vertex_buffer, r->index_buffer, r->triangle_charts};
    glDeleteBuffers(3, buffers);
    r->vertex_array = r->vertex_buffer = r->index_buffer = r->triangle_charts = 0;
    r->index_count = r->gutter_index_count = 0;
}

void sf_renderer_destroy(sf_renderer *r)
{
    if (!r)
        return;
    sf_pass_texture_space_raster_destroy(&r->texture_space_raster);
    sf_pass_texture_space_lighting_destroy(&r->texture_space_lighting);
    sf_pass_tsd_blur_destroy(&r->tsd_blur);
    sf_pass_visibility_destroy(&r->visibility);
    sf_pass_gbuffer_destroy(&r->gbuffer);
    sf_pass_ssao_destroy(&r->ssao);
    sf_pass_gtao_destroy(&r->gtao);
    sf_pass_compose_destroy(&r->compose);
    sf_pass_present_destroy(&r->present);
    sf_pass_display_destroy(&r->display);
    sf_pass_shadow_map_destroy(&r->shadow_map);
    sf_pass_skin_irradiance_destroy(&r->skin_irradiance);
    sf_pass_skin_diffusion_destroy(&r->skin_diffusion);
    sf_pass_skin_compose_destroy(&r->skin_compose);
    release_shadows(&r->shadows);
    sf_pass_environment_prefilter_destroy(&r->environment_prefilter);
    release_texture_space(&r->texture_space);
    release_screen(&r->screen);
    release_presented(&r->presented_texture_space);
    release_presented(&r->presented_screen);
    release_mesh(r);
    glDeleteBuffers(1, &r->frame_buffer);
    glDeleteFramebuffers(1, &r->blit_framebuffer);
    for (int i = 0; i < SF_TIMED_FRAMES; i++)
        glDeleteQueries(SF_MAX_PASS_TIMINGS + 1, r->timed[i].timestamps);
    sf_gpu_delete_texture(&r->environment_map);
    sf_gpu_delete_texture(&r->environment_prefiltered);
    sf_gpu_delete_texture(&r->brdf_lut);
    free(r);
}

/* How far the seam gutter reaches past a seam: three standard deviations
 * of d'Eon's widest Gaussian (7.41 mm^2) at a scatter radius of 3 mm, the
 * widest a shipped preset uses. */
static const float gutter_width_mm = 24.0f;

/* Millimetres per UV unit over the whole mesh: the square root of its
 * surface area over its UV area. */
static float mm_per_uv_unit(const sf_mesh *mesh)
{
    double area = 0, uv_area = 0;
    for (uint32_t t = 0; t < mesh->triangle_count; t++) {
        const sf_vertex *v[3];
        for (int k = 0; k < 3; k++)
            v[k] = &mesh->vertices[mesh->indices[3 * t + k]];
        sf_vec3 e1 = sf_vec3_sub(sf_vec3_from(v[1]->position), sf_vec3_from(v[0]->position));
        sf_vec3 e2 = sf_vec3_sub(sf_vec3_from(v[2]->position), sf_vec3_from(v[0]->position));
        area += 0.5 * sf_vec3_length(sf_vec3_cross(e1, e2));
        uv_area += 0.5 * fabs((v[1]->uv[0] - v[0]->uv[0]) * (v[2]->uv[1] - v[0]->uv[1]) -
                              (v[2]->uv[0] - v[0]->uv[0]) * (v[1]->uv[1] - v[0]->uv[1]));
    }
    return uv_area > 0 ? (float)(sqrt(area / uv_area) * sf_mesh_mm_per_unit(mesh)) : 0;
}

/* The mesh's triangles, then its seam gutter's, in one vertex and one
 * index buffer, and every triangle's UV chart (a gutter triangle's: the
 * chart it extends). per_uv: mm_per_uv_unit(mesh). */
static bool upload_geometry(sf_renderer *r, const sf_mesh *mesh, float per_uv, sf_error *err)
{
    float width_uv = per_uv > 0 ? fminf(fmaxf(gutter_width_mm / per_uv, 1.0f / 1024), 1.0f / 16)
                                : 1.0f / 128;
    sf_mesh gutter;
    uint32_t *hosts = NULL;
    if (!sf_mesh_make_seam_gutter(mesh, &(sf_seam_gutter_desc){.width_uv = width_uv}, &gutter,
                                  &hosts, err))
        return false;
    uint32_t triangles = mesh->triangle_count + gutter.triangle_count;
    uint32_t vertices = mesh->vertex_count + gutter.vertex_count;
    uint32_t *charts = malloc(triangles * sizeof *charts);
    uint32_t *indices = malloc(3 * (size_t)triangles * sizeof *indices);
    bool ok = charts && indices && sf_mesh_uv_chart_ids(mesh, charts);
    if (ok) {
        memcpy(indices, mesh->indices, 3 * (size_t)mesh->triangle_count * sizeof *indices);
        for (uint32_t t = 0; t < gutter.triangle_count; t++) {
            charts[mesh->triangle_count + t] = charts[hosts[t]];
            for (int k = 0; k < 3; k++)
                indices[3 * (mesh->triangle_count + t) + k] =
                    mesh->vertex_count + gutter.indices[3 * t + k];
        }
        r->triangle_charts = sf_gpu_buffer(&r->gpu, (GLsizeiptr)triangles * sizeof *charts,
                                           charts, 0);
        r->index_buffer = sf_gpu_buffer(&r->gpu, 3 * (GLsizeiptr)triangles * sizeof *indices,
                                        indices, 0);
        r->vertex_buffer = sf_gpu_buffer(&r->gpu, (GLsizeiptr)vertices * sizeof(sf_vertex), NULL,
                                         GL_DYNAMIC_STORAGE_BIT);
        glNamedBufferSubData(r->vertex_buffer, 0, mesh->vertex_count * sizeof(sf_vertex),
                             mesh->vertices);
        glNamedBufferSubData(r->vertex_buffer, mesh->vertex_count * sizeof(sf_vertex),
                             gutter.vertex_count * sizeof(sf_vertex), gutter.vertices);
        r->index_count = (GLsizei)(mesh->triangle_count * 3);
        r->gutter_index_count = (GLsizei)(gutter.triangle_count * 3);
        bool overhangs = false;
        for (uint32_t i = 0; i < gutter.vertex_count; i++)
            for (int k = 0; k < 2; k++)
                overhangs |= gutter.vertices[i].uv[k] < 0 || gutter.vertices[i].uv[k] > 1;
        r->lightmap_margin = overhangs ? SF_SKIN_LIGHTMAP_MARGIN : 0.0f;
    }
    free(charts);
    free(indices);
    free(hosts);
    sf_mesh_free(&gutter);
    return ok || sf_error_set(err, "out of memory uploading the mesh (%u triangles)", triangles);
}

bool sf_renderer_set_mesh(sf_renderer *r, const sf_mesh *mesh, sf_error *err)
{
    /* Whatever made it (a file, code, a test): the GPU reads what the
     * indices name, and NaN positions would spread through every pass. */
    if (!sf_mesh_check(mesh, err))
        return sf_error_prefix(err, "mesh");
    release_mesh(r);
    float per_uv = mm_per_uv_unit(mesh);
    if (!upload_geometry(r, mesh, per_uv, err)) {
        release_mesh(r);
        return false;
    }
    r->vertex_array = sf_gpu_mesh_vertex_array(&r->gpu, r->vertex_buffer, r->index_buffer);
    sf_pass_visibility_set_mesh(&r->visibility, &r->gpu, r->vertex_buffer, r->index_buffer,
                                (GLsizei)mesh->triangle_count);
    r->mesh_bounds = sf_mesh_compute_bounds(mesh);
    r->mm_per_unit = sf_mesh_mm_per_unit(mesh);
    r->mm_per_uv = per_uv;
    r->texture_space_stale = true;
    r->shadows_stale = true;
    return true;
}

void sf_renderer_set_mesh_maps(sf_renderer *r, const sf_mesh_maps *maps)
{
    r->mesh_maps = maps ? *maps : (sf_mesh_maps){0};
}

bool sf_renderer_set_environment(sf_renderer *r, const sf_environment *environment,
                                 sf_error *err)
{
    const sf_image *image = &environment->radiance;
    if (image->type != SF_PIXEL_FLOAT || image->channels != 3)
        return sf_error_set(err, "environment: expected float RGB radiance");
    /* The radiance map with its mips; the prefiltered copy beside it is at
     * most 512x256. */
    int levels = sf_gpu_mip_levels(image->width, image->height);
    sf_gpu_limits limits = sf_gpu_limits_query();
    sf_gpu_need need = {"the environment", image->width, image->height,
                        sf_gpu_texture_bytes(GL_RGBA16F, image->width, image->height, levels),
                        0};
    if (!sf_gpu_limits_check(&limits, &need, err))
        return false;
    sf_gpu_delete_texture(&r->environment_map);
    /* RGBA16F: half floats hold a sun's radiance (up to 65504) and the
     * darkest floor alike. */
    GLuint texture = sf_gpu_texture(&r->gpu, GL_RGBA16F, image->width, image->height, levels);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTextureSubImage2D(texture, 0, 0, 0, image->width, image->height, GL_RGB, GL_FLOAT,
                        image->pixels);
    glGenerateTextureMipmap(texture);
    glTextureParameteri(texture, GL_TEXTURE_WRAP_S, GL_REPEAT); /* around the horizon */
    r->environment_map = texture;
    sf_gpu_delete_texture(&r->environment_prefiltered);
    r->environment_prefiltered = sf_pass_environment_prefilter_run(
        &r->environment_prefilter, &r->gpu, texture, image->width);
    memcpy(r->irradiance_sh, environment->irradiance_sh, sizeof r->irradiance_sh);
    return true;
}

void sf_renderer_set_texture_set(sf_renderer *r, const sf_texture_set *set)
{
    r->set = set ? set : &r->default_set;
}

static void make_presented(sf_renderer *r, sf_present_targets *t, int width, int height)
{
    release_presented(t);
    t->width = width;
    t->height = height;
    make_textures(&r->gpu, t, presented_textures, COUNT(presented_textures), width, height);
}

static void ensure_texture_space(sf_renderer *r, int size)
{
    sf_texture_space_targets *t = &r->texture_space;
    if (t->size == size)
        return;
    release_texture_space(t);
    t->size = size;
    make_textures(&r->gpu, t, texture_space_textures, COUNT(texture_space_textures), size, size);
    t->framebuffer = sf_gpu_framebuffer(&r->gpu);
    const GLuint attachments[4] = {t->position, t->normal, t->tangent, t->stretch};
    const GLenum buffers[4] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1, GL_COLOR_ATTACHMENT2,
                               GL_COLOR_ATTACHMENT3};
    for (int i = 0; i < 4; i++)
        glNamedFramebufferTexture(t->framebuffer, buffers[i], attachments[i], 0);
    glNamedFramebufferDrawBuffers(t->framebuffer, 4, buffers);
    make_presented(r, &r->presented_texture_space, size, size);
    r->texture_space_stale = true;
}

static void ensure_screen(sf_renderer *r, int width, int height)
{
    sf_screen_targets *t = &r->screen;
    if (t->width == width && t->height == height)
        return;
    release_screen(t);
    t->width = width;
    t->height = height;
    make_textures(&r->gpu, t, screen_textures, COUNT(screen_textures), width, height);
    t->framebuffer = sf_gpu_framebuffer(&r->gpu);
    glNamedFramebufferParameteri(t->framebuffer, GL_FRAMEBUFFER_DEFAULT_WIDTH, width);
    glNamedFramebufferParameteri(t->framebuffer, GL_FRAMEBUFFER_DEFAULT_HEIGHT, height);
    glGenTextures(1, &t->depth_bits);
    glTextureView(t->depth_bits, GL_TEXTURE_2D, t->depth, GL_R32UI, 0, 1, 0, 1);
    make_presented(r, &r->presented_screen, width, height);
}

/* The lightmap's and the frame's targets, checked against the GPU before
 * they are made again at a new size (the ones they replace go first). */
static bool check_targets(const sf_renderer *r, const sf_scene *scene, int lightmap_size,
                          sf_error *err)
{
    const sf_texture_space_targets *ts = &r->texture_space;
    const sf_screen_targets *screen = &r->screen;
    bool lightmap_changes = ts->size != lightmap_size;
    bool frame_changes = screen->width != scene->width || screen->height != scene->height;
    if (!lightmap_changes && !frame_changes)
        return true;
    sf_gpu_limits limits = sf_gpu_limits_query();
    size_t texture_space_count = COUNT(texture_space_textures);
    sf_gpu_need lightmap = {
        "the lightmap", lightmap_size, lightmap_size,
        group_bytes(texture_space_textures, texture_space_count, lightmap_size, lightmap_size),
        ts->size ? group_bytes(texture_space_textures, texture_space_count, ts->size, ts->size)
                 : 0};
    sf_gpu_need frame = {
        "the frame", scene->width, scene->height,
        group_bytes(screen_textures, COUNT(screen_textures), scene->width, scene->height),
        screen->width ? group_bytes(screen_textures, COUNT(screen_textures), screen->width,
                                    screen->height)
                      : 0};
    return (!lightmap_changes || sf_gpu_limits_check(&limits, &lightmap, err)) &&
           (!frame_changes || sf_gpu_limits_check(&limits, &frame, err));
}

/* Shadow maps: one layer per light, made when more lights need them. */
enum { SHADOW_MAP_SIZE = 2048 };

static void ensure_shadows(sf_renderer *r, int light_count)
{
    sf_shadow_targets *t = &r->shadows;
    int layers = light_count > 1 ? light_count : 1;
    if (t->layers >= layers)
        return;
    release_shadows(t);
    t->size = SHADOW_MAP_SIZE;
    t->layers = layers;
    t->depth = sf_gpu_texture_array(&r->gpu, GL_DEPTH_COMPONENT32F, t->size, layers);
    t->framebuffer = sf_gpu_framebuffer(&r->gpu);
    glNamedFramebufferDrawBuffer(t->framebuffer, GL_NONE);
    t->compare_sampler = sf_gpu_sampler(&r->gpu, true);
    t->depth_sampler = sf_gpu_sampler(&r->gpu, false);
    r->shadows_stale = true;
}

/* Skin mode's Gaussians: a layer each, lightmap sized and half that
 * (pass_skin_diffusion.c: which go where is decided each frame), made when
 * the profile has more than they hold. Checked against the GPU's memory as
 * the lightmap is (check_targets). */
static bool ensure_gaussians(sf_renderer *r, int layers, sf_error *err)
{
    sf_texture_space_targets *t = &r->texture_space;
    if (t->gaussian_layers >= layers)
        return true;
    sf_gpu_limits limits = sf_gpu_limits_query();
    int half = (t->size + 1) / 2;
    /* A layer at each size, and at half size the u pass and the sum (in
     * full floats: an impulse's far tail, summed with the weights, is under
     * half's smallest normal, 6e-5, and lost 0.5% of its energy there). */
    double full_bytes = sf_gpu_texture_bytes(GL_RGBA16F, t->size, t->size, 1),
           half_bytes = sf_gpu_texture_bytes(GL_RGBA16F, half, half, 1),
           once_bytes = half_bytes + sf_gpu_texture_bytes(GL_RGBA32F, half, half, 1);
    double held =
        t->gaussian_layers ? t->gaussian_layers * (full_bytes + half_bytes) + once_bytes : 0;
    sf_gpu_need need = {"the diffusion profile's Gaussians", t->size, t->size,
                        layers * (full_bytes + half_bytes) + once_bytes, held};
    if (!sf_gpu_limits_check(&limits, &need, err))
        return false;
    release_gaussians(t);
    t->gaussians = sf_gpu_texture_array(&r->gpu, GL_RGBA16F, t->size, layers);
    t->gaussians_half = sf_gpu_texture_array(&r->gpu, GL_RGBA16F, half, layers);
    t->blur_temporary_half = sf_gpu_texture(&r->gpu, GL_RGBA16F, half, half, 1);
    t->half_sum = sf_gpu_texture(&r->gpu, GL_RGBA32F, half, half, 1);
    t->gaussian_layers = layers;
    return true;
}

/* Draws the shadow maps when the lights' views differ from the ones they
 * hold (or the mesh changed). */
static bool update_shadows(sf_renderer *r, const sf_frame_uniforms *u, int light_count)
{
    size_t size = (size_t)light_count * sizeof u->light_view_projection[0];
    if (!r->shadows_stale && light_count == r->shadow_view_count &&
        memcmp(r->shadow_views, u->light_view_projection, size) == 0)
        return false;
    sf_pass_shadow_map_run(&r->shadow_map, &r->shadows, r->vertex_array, r->index_count,
                           light_count);
    memcpy(r->shadow_views, u->light_view_projection, size);
    r->shadow_view_count = light_count;
    r->shadows_stale = false;
    return true;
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

static void set_vec4(float out[4], sf_vec3 v, float w)
{
    out[0] = v.x, out[1] = v.y, out[2] = v.z, out[3] = w;
}

/* The screen-space occlusion the compositions apply, as frame uniforms'
 * effects.y holds it (shaders/compose_inputs.glsl: OCCLUSION_*). The
 * bake's share of a mode multiplies in the compositions themselves
 * (baked_occlusion there). */
enum { OCCLUSION_NONE, OCCLUSION_SSAO, OCCLUSION_GTAO };

static int screen_occlusion(const sf_render_settings *settings)
{
    sf_ao_mode mode = sf_ao_mode_resolve(settings->ao, settings->shading);
    if (!settings->effects.ssao)
        return OCCLUSION_NONE;
    if (mode == SF_AO_THESIS)
        return OCCLUSION_SSAO;
    return ao_mode_has_gtao(mode) ? OCCLUSION_GTAO : OCCLUSION_NONE;
}

static void fill_uniforms(const sf_renderer *r, const sf_scene *scene,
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
    depth_range(&r->mesh_bounds, eye, &near_plane, &far_plane);
    sf_mat4 view = sf_mat4_look_at(eye, target, sf_vec3_from(camera->up));
    sf_mat4 view_projection =
        sf_mat4_multiply(sf_mat4_perspective(fov, aspect, near_plane, far_plane), view);
    memcpy(u->view_projection, view_projection.m, sizeof u->view_projection);
    memcpy(u->view, view.m, sizeof u->view);
    float tan_half = tanf(0.5f * fov);
    set_vec4(u->camera_position, eye, 1);
    set_vec4(u->camera_right, right, tan_half * aspect);
    set_vec4(u->camera_up, up, tan_half);
    set_vec4(u->camera_forward, forward, 0);
    u->depth_range[0] = near_plane;
    u->depth_range[1] = far_plane;
    u->depth_range[2] = (float)scene->width;
    u->depth_range[3] = (float)scene->height;

    u->light_count = scene->light_count;
    for (int i = 0; i < scene->light_count; i++) {
        const sf_light *light = &scene->lights[i];
        if (light->type == SF_LIGHT_DIRECTIONAL)
            set_vec4(u->light_vector[i],
                     sf_vec3_normalise(sf_vec3_scale(sf_vec3_from(light->direction), -1)), 0);
        else
            set_vec4(u->light_vector[i], sf_vec3_from(light->position), 1);
        set_vec4(u->light_radiance[i], sf_vec3_scale(sf_vec3_from(light->colour), light->intensity),
                 0);
    }
    for (int k = 0; k < 9; k++)
        for (int c = 0; c < 3; c++)
            u->irradiance_sh[k][c] = r->irradiance_sh[k][c] * scene->environment_intensity;
    float rotation = scene->environment_rotation_degrees * 3.14159265f / 180.0f;
    u->environment[0] = scene->environment_intensity;
    u->environment[1] = cosf(rotation);
    u->environment[2] = sinf(rotation);
    const sf_skin_parameters *skin = &settings->skin;
    const float lighting[4] = {skin->ambient, skin->diffuse, skin->specular,
                               skin->specular_exponent};
    const float surface[4] = {skin->bumpiness, skin->reflectivity, skin->translucency, 0};
    memcpy(u->skin_lighting, lighting, sizeof lighting);
    memcpy(u->skin_surface, surface, sizeof surface);
    const sf_effects *effects = &settings->effects;
    const int flags[4] = {effects->bump, screen_occlusion(settings), effects->reflections,
                          effects->specular};
    memcpy(u->effects, flags, sizeof flags);

    bool skin_mode = settings->shading == SF_SHADING_SKIN;
    if (skin_mode && (effects->shadows || effects->transmission))
        sf_shadow_light_views(scene, &r->mesh_bounds, u);
    float f0 = (skin->ior - 1.0f) / (skin->ior + 1.0f);
    /* Skin_spec is the thesis's: skin mode's lobe is scaled by the specular
     * map alone. */
    const float specular[4] = {skin->roughness, f0 * f0, 1.0f, r->mm_per_unit};
    memcpy(u->skin_specular, specular, sizeof specular);
    for (int c = 0; c < 3; c++)
        u->scatter_radius[c] = skin->scatter_radius_mm[c] * skin->translucency;
    sf_ao_mode ao = sf_ao_mode_resolve(settings->ao, settings->shading);
    bool baked = effects->ssao && r->mesh_maps.size > 0 &&
                 (ao == SF_AO_BAKED || ao == SF_AO_BAKED_GTAO);
    const int skin_flags[4] = {effects->shadows, effects->transmission, skin_mode, baked};
    memcpy(u->skin_effects, skin_flags, sizeof skin_flags);
    float margin = skin_mode ? r->lightmap_margin : 0.0f;
    u->lightmap_uv[0] = -margin;
    u->lightmap_uv[1] = 1.0f + 2.0f * margin;
}

/* The frame drawn `age` frames before the last (0: the last). */
static struct timed_frame *timed_frame(sf_renderer *r, long age)
{
    return &r->timed[(r->frames_drawn - 1 - age) % SF_TIMED_FRAMES];
}

/* A GPU timestamp after each pass of the frame being drawn; the timings
 * functions turn them into durations. */
static void mark_time(sf_renderer *r, const char *pass)
{
    struct timed_frame *frame = timed_frame(r, 0);
    if (frame->count >= SF_MAX_PASS_TIMINGS)
        return;
    if (pass)
        frame->pass[frame->count++] = pass;
    glQueryCounter(frame->timestamps[frame->count], GL_TIMESTAMP);
}

/* Which buffer a view shows and how (shaders/present_view.glsl). */
static GLuint view_source(const sf_renderer *r, sf_render_view view,
                          sf_present_mapping *mapping, bool *texture_space_view)
{
    const sf_texture_space_targets *ts = &r->texture_space;
    const sf_screen_targets *screen = &r->screen;
    memset(mapping, 0, sizeof *mapping);
    *texture_space_view = true;
    switch (view) {
    case SF_VIEW_TEXTURE_POSITION: {
        float scale = 0.5f / (r->mesh_bounds.radius > 0 ? r->mesh_bounds.radius : 1.0f);
        *mapping = (sf_present_mapping){2, 1, {scale, r->mesh_bounds.centre[0],
                                               r->mesh_bounds.centre[1], r->mesh_bounds.centre[2]}};
        return ts->position;
    }
    case SF_VIEW_TEXTURE_NORMAL: mapping->mode = 1, mapping->mask = 1; return ts->bumped_normal;
    case SF_VIEW_LIGHTMAP: return ts->lightmap;
    case SF_VIEW_LIGHTMAP_BLURRED: return ts->lightmap_blurred;
    /* Bakes: sampled over the UV square, masked outside the model. AO as
     * it is; thickness as grey over 0 to 50 mm; curvature 0.5 flat, 0 and 1
     * at radii of 10 mm (concave, convex). */
    case SF_VIEW_BAKE_AO: *mapping = (sf_present_mapping){8, 3, {1, 0, 0, 3}}; return r->mesh_maps.occlusion;
    case SF_VIEW_BAKE_BENT_NORMAL: *mapping = (sf_present_mapping){9, 3, {0}}; return r->mesh_maps.occlusion;
    case SF_VIEW_BAKE_THICKNESS: *mapping = (sf_present_mapping){8, 3, {1 / 50.0f, 0, 0, 0}}; return r->mesh_maps.surface;
    case SF_VIEW_BAKE_CURVATURE: *mapping = (sf_present_mapping){8, 3, {5.0f, 0.5f, 0, 1}}; return r->mesh_maps.surface;
    default: break;
    }
    *texture_space_view = false;
    switch (view) {
    case SF_VIEW_DEPTH: mapping->mode = 3; return screen->depth;
    case SF_VIEW_NORMAL: mapping->mode = 1, mapping->mask = 2; return screen->normal;
    case SF_VIEW_ALBEDO: mapping->mask = 2; return screen->albedo;
    case SF_VIEW_SSAO_HIGH: mapping->mode = 4; return screen->ssao;
    case SF_VIEW_SSAO_MEDIUM: mapping->mode = 5; return screen->ssao;
    case SF_VIEW_SSAO_LOW: mapping->mode = 6; return screen->ssao;
    case SF_VIEW_SSAO: mapping->mode = 7; return screen->ssao;
    case SF_VIEW_GTAO: mapping->mode = 4; return screen->gtao;
    default: return screen->hdr_colour; /* final, sss, specular, reflection */
    }
}

/* The thesis's texture-space work: the lightmap (2.3.1) and its blur
 * (2.3.2), translucency texels wide. */
static void draw_thesis_lighting(sf_renderer *r, const sf_render_settings *settings)
{
    sf_pass_texture_space_lighting_run(&r->texture_space_lighting, &r->texture_space, r->set,
                                       settings->view == SF_VIEW_TEXTURE_NORMAL);
    mark_time(r, "texture_space_lighting");
    int kernel = settings->effects.diffusion ? (int)lrintf(settings->skin.translucency) : 0;
    sf_pass_tsd_blur_run(&r->tsd_blur, &r->texture_space, kernel);
    mark_time(r, "tsd_blur");
}

/* Skin mode's: shadow maps (when the lights moved), the irradiance that
 * enters the skin, and the diffusion profile over it. */
static bool draw_skin_lighting(sf_renderer *r, const sf_scene *scene,
                               const sf_render_settings *settings, const sf_frame_uniforms *u,
                               sf_error *err)
{
    const sf_effects *effects = &settings->effects;
    ensure_shadows(r, scene->light_count);
    if ((effects->shadows || effects->transmission) && scene->light_count &&
        update_shadows(r, u, scene->light_count))
        mark_time(r, "shadow_maps");
    sf_diffusion_profile profile =
        settings->profile.count ? settings->profile : sf_diffusion_profile_deon();
    if (!ensure_gaussians(r, profile.count, err))
        return false;
    sf_pass_skin_irradiance_run(&r->skin_irradiance, &r->texture_space, &r->shadows, &profile,
                                r->set, settings->view == SF_VIEW_TEXTURE_NORMAL);
    mark_time(r, "skin_irradiance");
    float scale_mm[3] = {0, 0, 0};
    for (int c = 0; c < 3 && effects->diffusion; c++)
        scale_mm[c] = u->scatter_radius[c];
    float texel_mm = r->mm_per_uv * u->lightmap_uv[1] / (float)r->texture_space.size;
    sf_pass_skin_diffusion_run(&r->skin_diffusion, &r->texture_space, &profile, scale_mm,
                               r->mm_per_unit, texel_mm, &r->diffused_light);
    mark_time(r, "skin_diffusion");
    if (settings->view == SF_VIEW_LIGHTMAP_BLURRED) {
        sf_pass_skin_diffusion_sum(&r->skin_diffusion, &r->texture_space, &r->diffused_light);
        mark_time(r, "skin_diffusion_sum");
    }
    return true;
}

bool sf_renderer_draw(sf_renderer *r, const sf_scene *scene, const sf_render_settings *settings,
                      sf_error *err)
{
    if (!r->vertex_array || !r->environment_map)
        return sf_error_set(err, "renderer: set a mesh and an environment before drawing");
    if (settings->lightmap_size < 16 || settings->lightmap_size > 16384)
        return sf_error_set(err, "lightmap size %d: expected 16 to 16384",
                            settings->lightmap_size);
    if (!check_targets(r, scene, settings->lightmap_size, err))
        return false;
    ensure_texture_space(r, settings->lightmap_size);
    ensure_screen(r, scene->width, scene->height);
    sf_frame_uniforms uniforms;
    fill_uniforms(r, scene, settings, &uniforms);
    glNamedBufferSubData(r->frame_buffer, 0, sizeof uniforms, &uniforms);
    glBindBufferBase(GL_UNIFORM_BUFFER, 0, r->frame_buffer);
    glBindTextureUnit(SF_UNIT_ENVIRONMENT_PREFILTERED, r->environment_prefiltered);
    glBindTextureUnit(SF_UNIT_BRDF_LUT, r->brdf_lut);
    glBindTextureUnit(SF_UNIT_MESH_OCCLUSION, r->mesh_maps.occlusion);
    glBindTextureUnit(SF_UNIT_MESH_SURFACE, r->mesh_maps.surface);

    r->frames_drawn++;
    timed_frame(r, 0)->count = 0;
    mark_time(r, NULL);
    /* The thesis's lightmap covers the charts alone; skin mode's reaches
     * across seams through the gutter. */
    if (r->texture_space_stale || r->raster_shading != settings->shading) {
        bool gutter = settings->shading == SF_SHADING_SKIN;
        sf_pass_texture_space_raster_run(&r->texture_space_raster, &r->texture_space,
                                         r->vertex_array, r->index_count,
                                         gutter ? r->gutter_index_count : 0, r->triangle_charts);
        r->texture_space_stale = false;
        r->raster_shading = settings->shading;
        mark_time(r, "texture_space_raster");
    }
    if (settings->shading == SF_SHADING_THESIS)
        draw_thesis_lighting(r, settings);
    else if (!draw_skin_lighting(r, scene, settings, &uniforms, err))
        return false;
    sf_pass_visibility_run(&r->visibility, &r->screen);
    mark_time(r, "visibility");
    sf_pass_gbuffer_run(&r->gbuffer, &r->screen, r->vertex_buffer, r->index_buffer, r->set);
    mark_time(r, "gbuffer");
    /* Each screen-space occlusion runs where the mode applies it or the
     * view shows it. */
    sf_ao_mode ao = sf_ao_mode_resolve(settings->ao, settings->shading);
    if (ao == SF_AO_THESIS ||
        (settings->view >= SF_VIEW_SSAO_HIGH && settings->view <= SF_VIEW_SSAO)) {
        sf_pass_ssao_run(&r->ssao, &r->screen, settings->ssao);
        mark_time(r, "ssao");
    }
    if (ao_mode_has_gtao(ao) || settings->view == SF_VIEW_GTAO) {
        sf_pass_gtao_run(&r->gtao, &r->screen, settings->gtao_radius_mm);
        mark_time(r, "gtao");
    }
    if (settings->shading == SF_SHADING_THESIS)
        sf_pass_compose_run(&r->compose, &r->screen, r->texture_space.lightmap_blurred,
                            r->environment_map, settings->view);
    else
        sf_pass_skin_compose_run(&r->skin_compose, &r->screen, &r->diffused_light,
                                 r->environment_map, &r->shadows, settings->view);
    mark_time(r, "compose");

    sf_present_mapping mapping;
    bool texture_space_view;
    GLuint source = view_source(r, settings->view, &mapping, &texture_space_view);
    r->presented = texture_space_view ? &r->presented_texture_space : &r->presented_screen;
    sf_pass_present_run(&r->present, r->presented, source, r->screen.depth, &mapping);
    sf_pass_display_run(&r->display, r->presented, settings->exposure,
                        sf_render_view_is_colour(settings->view));
    mark_time(r, "present_and_display");
    GLenum error = glGetError();
    if (error != GL_NO_ERROR)
        return sf_error_set(err, "OpenGL error 0x%x while drawing", error);
    return true;
}

static void read_timings(const struct timed_frame *frame, sf_frame_timings *out)
{
    GLuint64 times[SF_MAX_PASS_TIMINGS + 1];
    for (int i = 0; i <= frame->count; i++)
        glGetQueryObjectui64v(frame->timestamps[i], GL_QUERY_RESULT, &times[i]);
    out->pass_count = frame->count;
    for (int i = 0; i < frame->count; i++) {
        out->pass_names[i] = frame->pass[i];
        out->gpu_ms[i] = (double)(times[i + 1] - times[i]) * 1e-6;
    }
    out->frame_gpu_ms = (double)(times[frame->count] - times[0]) * 1e-6;
}

bool sf_renderer_timings(sf_renderer *r, sf_frame_timings *out, sf_error *err)
{
    memset(out, 0, sizeof *out);
    if (!r->frames_drawn)
        return sf_error_set(err, "renderer: nothing drawn yet");
    read_timings(timed_frame(r, 0), out);
    return true;
}

long sf_renderer_finished_timings(sf_renderer *r, sf_frame_timings *out)
{
    for (long age = 0; age < SF_TIMED_FRAMES && age < r->frames_drawn; age++) {
        const struct timed_frame *frame = timed_frame(r, age);
        GLuint available = 0;
        glGetQueryObjectuiv(frame->timestamps[frame->count], GL_QUERY_RESULT_AVAILABLE,
                            &available);
        if (available) {
            memset(out, 0, sizeof *out);
            read_timings(frame, out);
            return r->frames_drawn - age;
        }
    }
    return 0;
}

sf_renderer_counters sf_renderer_get_counters(const sf_renderer *r)
{
    return r->gpu.counters;
}

/* Reads a target into an image, rows top-down. */
static bool read_target(GLuint texture, int width, int height, sf_pixel_type type,
                        sf_image *out, sf_error *err)
{
    if (!sf_image_alloc(out, width, height, 4, type, err))
        return false;
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glGetTextureImage(texture, 0, GL_RGBA, type == SF_PIXEL_FLOAT ? GL_FLOAT : GL_UNSIGNED_BYTE,
                      (GLsizei)sf_image_size_bytes(out), out->pixels);
    sf_image_flip_rows(out);
    return true;
}

bool sf_renderer_read_display(sf_renderer *r, sf_image *out, sf_error *err)
{
    const sf_present_targets *t = r->presented;
    if (!t)
        return sf_error_set(err, "renderer: nothing drawn yet");
    return read_target(t->display, t->width, t->height, SF_PIXEL_U8, out, err);
}

bool sf_renderer_read_linear(sf_renderer *r, sf_image *out, sf_error *err)
{
    const sf_present_targets *t = r->presented;
    if (!t)
        return sf_error_set(err, "renderer: nothing drawn yet");
    return read_target(t->linear, t->width, t->height, SF_PIXEL_FLOAT, out, err);
}

bool sf_renderer_set_display(sf_renderer *r, const sf_colour_config *colour,
                             const char *display, const char *view, sf_error *err)
{
    sf_pass_display replacement;
    if (!sf_pass_display_create(&replacement, &r->gpu, colour, display, view, err))
        return false;
    sf_pass_display_destroy(&r->display);
    r->display = replacement;
    return true;
}

void sf_renderer_blit(sf_renderer *r, unsigned framebuffer, int x, int y, int width, int height)
{
    const sf_present_targets *t = r->presented;
    if (!t)
        return;
    /* Letterboxed: texture-space views are square, the window need not be. */
    float scale = fminf((float)width / t->width, (float)height / t->height);
    int shown_width = (int)lrintf(t->width * scale), shown_height = (int)lrintf(t->height * scale);
    int left = x + (width - shown_width) / 2, bottom = y + (height - shown_height) / 2;
    if (shown_width != width || shown_height != height) {
        static const float black[4] = {0, 0, 0, 1};
        glEnable(GL_SCISSOR_TEST);
        glScissor(x, y, width, height);
        glClearNamedFramebufferfv(framebuffer, GL_COLOR, 0, black);
        glDisable(GL_SCISSOR_TEST);
    }
    glNamedFramebufferTexture(r->blit_framebuffer, GL_COLOR_ATTACHMENT0, t->display, 0);
    glBlitNamedFramebuffer(r->blit_framebuffer, framebuffer, 0, 0, t->width, t->height, left,
                           bottom, left + shown_width, bottom + shown_height, GL_COLOR_BUFFER_BIT,
                           scale == 1.0f ? GL_NEAREST : GL_LINEAR);
}
