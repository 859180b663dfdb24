/* The exporter (sf_export.h): the padded and derived channels of a set,
 * files packed from them, and the writing of a target. */
#include "sf_clock.h"
#include "sf_export.h"
#include "sf_gl_compute.h"
#include "sf_gl_program.h"
#include "sf_gpu_limits.h"
#include "sf_mesh_bake.h"
#include "sf_renderer.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Where sf_export_pack's compute pass writes one file: a buffer in host
 * memory (GL_CLIENT_STORAGE_BIT), mapped once for good (persistent,
 * coherent), so the file's bytes go from the GPU straight to where the
 * encoder reads them: no driver staging copy, no copy into memory of our
 * own, no page faults on freshly allocated pages. Kept by the exporter and
 * grown when a file needs more, so a batch allocates (and the driver
 * pins) them once. */
typedef struct readback {
    GLuint buffer;
    size_t capacity;
    void *mapped;
} readback;

struct sf_exporter {
    const sf_colour_config *colour;
    sf_mesh_baker *baker;     /* the chart mask is the bakes' raster */
    GLuint jump_flood, pad, derive, pack;
    readback readbacks[SF_EXPORT_MAX_FILES]; /* one per file of a pack */
};

struct sf_export_context {
    sf_exporter *exporter;
    sf_export_material material;
    char name[256], preset[4096], model[4096];
    const sf_texture_set *generated;
    sf_texture_set padded;    /* owns its textures */
    GLuint derived;           /* RGBA32F: roughness, AO, thickness, 1 */
    GLuint seeds;             /* RG32I: the nearest chart texel, or -1 */
    GLuint coverage;          /* RGBA32F, a: 1 on a chart (sf_mesh_bake_coverage) */
    const sf_mesh *mesh;
    const sf_mesh_maps *bakes;
    sf_image mask;            /* 1 channel, float, rows top-down; read on first use */
    sf_export_stats stats;
};

static const char *const channel_names[SF_EXPORT_CHANNEL_COUNT] = {
    [SF_EXPORT_NONE] = "none",
    [SF_EXPORT_BASE_COLOR] = "base_color",
    [SF_EXPORT_NORMAL] = "normal",
    [SF_EXPORT_HEIGHT] = "height",
    [SF_EXPORT_REFLECTIVITY] = "reflectivity",
    [SF_EXPORT_SPECULAR] = "specular",
    [SF_EXPORT_ROUGHNESS] = "roughness",
    [SF_EXPORT_SMOOTHNESS] = "smoothness",
    [SF_EXPORT_AO] = "ambient_occlusion",
    [SF_EXPORT_METALLIC] = "metallic",
    [SF_EXPORT_THICKNESS] = "thickness",
    [SF_EXPORT_SUBSURFACE_MASK] = "subsurface_mask",
    [SF_EXPORT_DETAIL_MASK] = "detail_mask",
};

const char *sf_export_channel_name(sf_export_channel channel)
{
    return channel >= 0 && channel < SF_EXPORT_CHANNEL_COUNT ? channel_names[channel] : "?";
}

static int channel_width(sf_export_channel channel)
{
    return channel == SF_EXPORT_BASE_COLOR || channel == SF_EXPORT_NORMAL ? 3 : 1;
}

sf_exporter *sf_exporter_create(const sf_colour_config *colour, sf_error *err)
{
    sf_exporter *exporter = calloc(1, sizeof *exporter);
    if (!exporter) {
        sf_error_set(err, "out of memory");
        return NULL;
    }
    exporter->colour = colour;
    bool ok = (exporter->baker = sf_mesh_baker_create(err)) &&
              (exporter->jump_flood = sf_gl_program_compute("export_jump_flood.glsl", NULL, err)) &&
              (exporter->pad = sf_gl_program_compute("export_pad.glsl", NULL, err)) &&
              (exporter->derive = sf_gl_program_compute("export_derive.glsl", NULL, err)) &&
              (exporter->pack = sf_gl_program_compute("export_pack.glsl", NULL, err));
    if (!ok) {
        sf_exporter_destroy(exporter);
        return NULL;
    }
    return exporter;
}

void sf_exporter_destroy(sf_exporter *exporter)
{
    if (!exporter)
        return;
    sf_mesh_baker_destroy(exporter->baker);
    GLuint programs[4] = {exporter->jump_flood, exporter->pad, exporter->derive, exporter->pack};
    for (int i = 0; i < 4; i++)
        glDeleteProgram(programs[i]);
    for (int i = 0; i < SF_EXPORT_MAX_FILES; i++)
        glDeleteBuffers(1, &exporter->readbacks[i].buffer); /* unmaps it */
    free(exporter);
}

/* The exporter's textures are read texel for texel. */
static GLuint make_texture(GLenum format, int size)
{
    return sf_gl_texture_2d(format, size, size, 1, GL_NEAREST, GL_REPEAT);
}

/* The nearest chart texel of every texel within the padding (seeds); the
 * coverage stays for the mask, read back when a target asks for it. */
static bool find_seeds(sf_export_context *c, int size, sf_error *err)
{
    sf_exporter *e = c->exporter;
    GLuint coverage = sf_mesh_bake_coverage(e->baker, c->mesh, size, err);
    if (!coverage)
        return false;
    GLuint ping[2] = {make_texture(GL_RG32I, size), make_texture(GL_RG32I, size)};
    GLint step_at = glGetUniformLocation(e->jump_flood, "step_size");
    glUseProgram(e->jump_flood);
    glBindTextureUnit(8, coverage);
    int first = 1;
    while (first < c->material.padding)
        first *= 2;
    int from = 0;
    /* 0 seeds; first, first / 2, ..., 1; then 1 again (JFA+1). */
    for (int step = 0;; step = step == 0 ? first : step == 1 ? -1 : step / 2) {
        glProgramUniform1i(e->jump_flood, step_at, step < 0 ? 1 : step);
        glBindImageTexture(0, ping[from], 0, GL_FALSE, 0, GL_READ_ONLY, GL_RG32I);
        glBindImageTexture(1, ping[1 - from], 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RG32I);
        sf_gl_dispatch_2d(size, size, 0);
        from = 1 - from;
        if (step < 0)
            break;
    }
    c->seeds = ping[from];
    glDeleteTextures(1, &ping[1 - from]);
    c->coverage = coverage;
    return true;
}

static void bind_source(GLuint program, const sf_export_context *c)
{
    glUseProgram(program);
    glProgramUniform1i(program, glGetUniformLocation(program, "padding"), c->material.padding);
    glBindImageTexture(0, c->seeds, 0, GL_FALSE, 0, GL_READ_ONLY, GL_RG32I);
}

/* Every channel of the set with a texture, padded (export_pad.glsl). */
static void pad_channels(sf_export_context *c, int size)
{
    c->padded = *c->generated;
    c->padded.owns_textures = 1;
    bind_source(c->exporter->pad, c);
    for (int channel = 0; channel < SF_CHANNEL_COUNT; channel++) {
        if (!c->generated->textures[channel])
            continue;
        c->padded.textures[channel] = make_texture(GL_RGBA16F, size);
        glBindTextureUnit(8, c->generated->textures[channel]);
        glBindImageTexture(1, c->padded.textures[channel], 0, GL_FALSE, 0, GL_WRITE_ONLY,
                           GL_RGBA16F);
        sf_gl_dispatch_2d(size, size, 0);
    }
}

static void derive_channels(sf_export_context *c, int size)
{
    GLuint program = c->exporter->derive;
    const sf_texture_set *set = &c->padded;
    int from = set->textures[SF_CHANNEL_ROUGHNESS] ? 1 : set->textures[SF_CHANNEL_SPECULAR] ? 2 : 0;
    c->material.roughness_from_specular = from == 2;
    c->derived = make_texture(GL_RGBA32F, size);
    bind_source(program, c);
    glProgramUniform1f(program, glGetUniformLocation(program, "skin_roughness"),
                       c->material.roughness);
    glProgramUniform1i(program, glGetUniformLocation(program, "roughness_from"), from);
    glProgramUniform1i(program, glGetUniformLocation(program, "baked"), c->bakes != NULL);
    glProgramUniform1f(program, glGetUniformLocation(program, "thickness_max_mm"),
                       c->material.thickness_max_mm);
    glBindTextureUnit(8, set->textures[SF_CHANNEL_ROUGHNESS]);
    glBindTextureUnit(9, set->textures[SF_CHANNEL_SPECULAR]);
    glBindTextureUnit(10, c->bakes ? c->bakes->occlusion : 0);
    glBindTextureUnit(11, c->bakes ? c->bakes->surface : 0);
    glBindImageTexture(1, c->derived, 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA32F);
    sf_gl_dispatch_2d(size, size, 0);
}

/* The skin values a sidecar carries: the preset's, else the renderer's
 * defaults (renderer.c: d'Eon's skin, 1 mm, IOR 1.4, roughness 0.5). */
static void material_values(sf_export_context *c)
{
    sf_export_material *m = &c->material;
    const sf_texture_set *set = c->generated;
    sf_render_settings defaults = sf_render_settings_defaults();
    bool given[SF_SKIN_KEY_COUNT];
    for (int k = 0; k < SF_SKIN_KEY_COUNT; k++)
        given[k] = set->skin_set & (1u << k);
    m->roughness = given[SF_SKIN_ROUGHNESS] ? set->skin[SF_SKIN_ROUGHNESS][0]
                                            : defaults.skin.roughness;
    m->ior = given[SF_SKIN_IOR] ? set->skin[SF_SKIN_IOR][0] : defaults.skin.ior;
    m->translucency = given[SF_SKIN_TRANSLUCENCY] ? set->skin[SF_SKIN_TRANSLUCENCY][0]
                                                  : defaults.skin.translucency;
    m->scatter_derived = !given[SF_SKIN_SCATTER_RADIUS];
    /* The profile's variances are at 1 mm: E[r^2] of a 2D Gaussian of
     * variance v is 2v, so the mixture's RMS radius is sqrt(2 sum w v). */
    sf_diffusion_profile profile = set->profile;
    if (!profile.count)
        profile = sf_diffusion_profile_deon();
    for (int i = 0; i < 3; i++) {
        float radius = m->scatter_derived ? defaults.skin.scatter_radius_mm[i]
                                          : set->skin[SF_SKIN_SCATTER_RADIUS][i];
        m->scatter_radius_mm[i] = radius * m->translucency;
        double moment = 0;
        for (int g = 0; g < profile.count; g++)
            moment += profile.weight[g][i] * profile.variance_mm2[g];
        m->rms_radius_mm[i] = m->scatter_radius_mm[i] * (float)sqrt(2 * moment);
    }
    m->thickness_max_mm = c->bakes ? c->bakes->thickness_max_mm : SF_BAKE_DEFAULT_THICKNESS_MAX_MM;
}

/* The mean linear base colour: the surface albedo that Unreal's Burley
 * profile and the sidecars take, from the generated albedo's last mip
 * level (the mean over the UV square: the patterns cover it evenly, and
 * reading one texel keeps the GPU's work free of a read-back). */
static void mean_albedo(sf_export_context *c)
{
    sf_export_material *m = &c->material;
    GLuint albedo = c->generated->textures[SF_CHANNEL_ALBEDO];
    memcpy(m->surface_albedo, c->generated->constants[SF_CHANNEL_ALBEDO], sizeof(float) * 3);
    if (!albedo)
        return;
    GLint levels = 1, width = 0, height = 0;
    glGetTextureParameteriv(albedo, GL_TEXTURE_IMMUTABLE_LEVELS, &levels);
    glGetTextureLevelParameteriv(albedo, levels - 1, GL_TEXTURE_WIDTH, &width);
    glGetTextureLevelParameteriv(albedo, levels - 1, GL_TEXTURE_HEIGHT, &height);
    float texels[4 * 4];
    if (width * height > 4)
        return;
    glGetTextureImage(albedo, levels - 1, GL_RGBA, GL_FLOAT, sizeof texels, texels);
    for (int k = 0; k < 3; k++) {
        float sum = 0;
        for (int i = 0; i < width * height; i++)
            sum += texels[i * 4 + k];
        m->surface_albedo[k] = sum / (float)(width * height);
    }
}

/* Burley's parameters of the same scatter (sf_export_material). */
static void burley_values(sf_export_material *m)
{
    for (int k = 0; k < 3; k++) {
        float a = m->surface_albedo[k];
        m->scatter_distance_mm[k] = m->rms_radius_mm[k] / sqrtf(14.0f);
        m->mean_free_path_mm[k] =
            m->scatter_distance_mm[k] * (1.9f - a + 3.5f * (a - 0.8f) * (a - 0.8f));
    }
}

static int set_size(const sf_texture_set *set)
{
    for (int channel = 0; channel < SF_CHANNEL_COUNT; channel++)
        if (set->textures[channel]) {
            int size = 0;
            glGetTextureLevelParameteriv(set->textures[channel], 0, GL_TEXTURE_WIDTH, &size);
            return size;
        }
    return 0;
}

sf_export_context *sf_export_prepare(sf_exporter *exporter, const sf_export_desc *desc,
                                     sf_error *err)
{
    int size = set_size(desc->textures);
    if (!size) {
        sf_error_set(err, "%s: the texture set has no maps to export", desc->name);
        return NULL;
    }
    /* What the export holds at once on the GPU: the seeds twice, the
     * padded copies, the derived channels (the packed files are written
     * into host memory: struct readback). */
    sf_gpu_limits limits = sf_gpu_limits_query();
    sf_gpu_need need = {"the export", size, size,
                        2 * sf_gpu_texture_bytes(GL_RGBA16F, size, size, 1) +
                            SF_CHANNEL_COUNT * sf_gpu_texture_bytes(GL_RGBA16F, size, size, 1) +
                            3 * sf_gpu_texture_bytes(GL_RGBA32F, size, size, 1),
                        0};
    if (!sf_gpu_limits_check(&limits, &need, err))
        return NULL;
    sf_export_context *c = calloc(1, sizeof *c);
    if (!c) {
        sf_error_set(err, "out of memory");
        return NULL;
    }
    c->exporter = exporter;
    c->generated = desc->textures;
    c->mesh = desc->mesh;
    c->bakes = desc->bakes;
    snprintf(c->name, sizeof c->name, "%s", desc->name ? desc->name : "skin");
    snprintf(c->preset, sizeof c->preset, "%s", desc->preset ? desc->preset : "");
    snprintf(c->model, sizeof c->model, "%s", desc->model ? desc->model : "creature");
    sf_export_material *m = &c->material;
    *m = (sf_export_material){
        .name = c->name, .preset = c->preset, .model = c->model, .seed = desc->seed,
        .size = size, .baked = desc->bakes != NULL, .mm_per_unit = sf_mesh_mm_per_unit(desc->mesh),
        .padding = desc->padding ? desc->padding : size / 256 > 2 ? size / 256 : 2,
        .exr_layers = desc->exr_layers, .no_mesh = desc->no_mesh};
    material_values(c);
    double start = 1e3 * sf_seconds_now();
    bool ok = find_seeds(c, size, err);
    if (ok)
        pad_channels(c, size);
    glFinish();
    double padded = 1e3 * sf_seconds_now();
    if (ok)
        derive_channels(c, size);
    mean_albedo(c);
    burley_values(m);
    GLenum error = glGetError();
    if (ok && error != GL_NO_ERROR)
        ok = sf_error_set(err, "OpenGL error 0x%x while preparing the export at %dx%d", error,
                          size, size);
    c->stats.pad_ms = padded - start;
    c->stats.pack_ms = 1e3 * sf_seconds_now() - padded;
    if (!ok) {
        sf_export_context_free(c);
        return NULL;
    }
    return c;
}

void sf_export_context_free(sf_export_context *context)
{
    if (!context)
        return;
    sf_texture_set_release(&context->padded);
    glDeleteTextures(1, &context->derived);
    glDeleteTextures(1, &context->seeds);
    glDeleteTextures(1, &context->coverage);
    sf_image_free(&context->mask);
    free(context);
}

const sf_export_material *sf_export_material_of(const sf_export_context *context)
{
    return &context->material;
}

const sf_texture_set *sf_export_generated(const sf_export_context *context)
{
    return context->generated;
}

const sf_texture_set *sf_export_padded(const sf_export_context *context)
{
    return &context->padded;
}

const sf_mesh *sf_export_mesh(const sf_export_context *context)
{
    return context->mesh;
}

const sf_mesh_maps *sf_export_bakes(const sf_export_context *context)
{
    return context->bakes;
}

const sf_colour_config *sf_export_colour_config(const sf_export_context *context)
{
    return context->exporter->colour;
}

const sf_image *sf_export_chart_mask(sf_export_context *context, sf_error *err)
{
    sf_export_context *c = context;
    if (c->mask.pixels)
        return &c->mask;
    sf_image rgba = {0};
    int size = c->material.size;
    bool ok = sf_texture_read_image(c->coverage, &rgba, err) &&
              sf_image_alloc(&c->mask, size, size, 1, SF_PIXEL_FLOAT, err);
    for (size_t i = 0; ok && i < (size_t)size * size; i++)
        ((float *)c->mask.pixels)[i] = ((const float *)rgba.pixels)[i * 4 + 3] >= 0.5f;
    sf_image_free(&rgba);
    return ok ? &c->mask : NULL;
}

sf_export_stats sf_export_stats_of(const sf_export_context *context)
{
    return context->stats;
}

/* Where a file's channel comes from: a texture's component, scaled and
 * offset (export_pack.glsl). */
typedef struct pack_source {
    GLuint texture;
    int component;
    float scale, offset;
} pack_source;

static pack_source source_of(const sf_export_context *c, sf_export_channel channel,
                             int component, sf_export_normal normal)
{
    static const sf_channel set_channel[SF_EXPORT_CHANNEL_COUNT] = {
        [SF_EXPORT_BASE_COLOR] = SF_CHANNEL_ALBEDO,
        [SF_EXPORT_NORMAL] = SF_CHANNEL_NORMAL,
        [SF_EXPORT_HEIGHT] = SF_CHANNEL_HEIGHT,
        [SF_EXPORT_REFLECTIVITY] = SF_CHANNEL_REFLECTIVITY,
        [SF_EXPORT_SPECULAR] = SF_CHANNEL_SPECULAR,
    };
    switch (channel) {
    case SF_EXPORT_ROUGHNESS:
        return (pack_source){c->derived, 0, 1, 0};
    case SF_EXPORT_SMOOTHNESS:
        return (pack_source){c->derived, 0, -1, 1};
    case SF_EXPORT_AO:
        return (pack_source){c->derived, 1, 1, 0};
    case SF_EXPORT_THICKNESS:
        return (pack_source){c->derived, 2, 1, 0};
    case SF_EXPORT_METALLIC:
        return (pack_source){0, 0, 0, 0};
    case SF_EXPORT_SUBSURFACE_MASK:
    case SF_EXPORT_DETAIL_MASK:
        return (pack_source){0, 0, 0, 1};
    default: {
        sf_channel from = set_channel[channel];
        GLuint texture = c->padded.textures[from];
        bool flip = channel == SF_EXPORT_NORMAL && component == 1 &&
                    normal == SF_EXPORT_NORMAL_DIRECTX;
        if (!texture)
            return (pack_source){0, 0, 0, flip ? 1 - c->padded.constants[from][component]
                                               : c->padded.constants[from][component]};
        return (pack_source){texture, component, flip ? -1 : 1, flip ? 1 : 0};
    }
    }
}

static int file_channels(const sf_export_file *file)
{
    int count = 0;
    for (int i = 0; i < SF_EXPORT_MAX_FILE_CHANNELS && file->channels[i]; i++)
        count += channel_width(file->channels[i]);
    return count;
}

/* A read-back buffer of at least `bytes`, mapped; false with err. */
static bool readback_reserve(readback *r, size_t bytes, const char *name, sf_error *err)
{
    if (r->capacity >= bytes)
        return true;
    glDeleteBuffers(1, &r->buffer);
    *r = (readback){0};
    GLbitfield flags = GL_MAP_READ_BIT | GL_MAP_PERSISTENT_BIT | GL_MAP_COHERENT_BIT;
    glCreateBuffers(1, &r->buffer);
    glNamedBufferStorage(r->buffer, (GLsizeiptr)bytes, NULL, flags | GL_CLIENT_STORAGE_BIT);
    r->mapped = glMapNamedBufferRange(r->buffer, 0, (GLsizeiptr)bytes, flags);
    if (!r->mapped) {
        glDeleteBuffers(1, &r->buffer);
        *r = (readback){0};
        return sf_error_set(err, "%s: cannot map a read-back buffer of %zu MB (OpenGL error 0x%x)",
                            name, bytes >> 20, glGetError());
    }
    r->capacity = bytes;
    return true;
}

/* Queues the compute pass that writes one file's bytes into `into`, and
 * makes *out an image of them (not readable before the fence). */
static bool pack_file(sf_export_context *c, const sf_export_file *file, sf_export_normal normal,
                      readback *into, sf_image *out, sf_error *err)
{
    int count = file_channels(file);
    if (count < 1 || count > 4)
        return sf_error_set(err, "%s: %d channels: a file holds 1 to 4", file->name, count);
    pack_source sources[4] = {{0}};
    GLint component[4], srgb[4] = {0};
    float scale[4], offset[4];
    int at = 0;
    for (int i = 0; i < SF_EXPORT_MAX_FILE_CHANNELS && file->channels[i]; i++)
        for (int k = 0; k < channel_width(file->channels[i]); k++, at++) {
            sources[at] = source_of(c, file->channels[i], k, normal);
            srgb[at] = file->colour == SF_EXPORT_SRGB && file->channels[i] == SF_EXPORT_BASE_COLOR;
        }
    int size = c->material.size;
    sf_pixel_type type = sf_export_file_pixel_type(file);
    *out = (sf_image){size, size, count, type, NULL};
    /* The file's bytes, rounded up to whole words. */
    GLuint words = (GLuint)((sf_image_size_bytes(out) + 3) / 4);
    if (!readback_reserve(into, (size_t)words * 4, file->name, err))
        return false;
    out->pixels = into->mapped;
    GLuint program = c->exporter->pack;
    for (int i = 0; i < 4; i++) {
        component[i] = sources[i].component;
        scale[i] = sources[i].scale;
        offset[i] = sources[i].offset;
        glBindTextureUnit(8 + (GLuint)i, sources[i].texture);
    }
    glProgramUniform4iv(program, glGetUniformLocation(program, "component"), 1, component);
    glProgramUniform4fv(program, glGetUniformLocation(program, "scale"), 1, scale);
    glProgramUniform4fv(program, glGetUniformLocation(program, "offset"), 1, offset);
    glProgramUniform4iv(program, glGetUniformLocation(program, "srgb"), 1, srgb);
    glProgramUniform1i(program, glGetUniformLocation(program, "size"), size);
    glProgramUniform1i(program, glGetUniformLocation(program, "channels"), count);
    glProgramUniform1i(program, glGetUniformLocation(program, "sample_bytes"),
                       (GLint)sf_pixel_type_size(type));
    glProgramUniform1i(program, glGetUniformLocation(program, "half_float"),
                       type == SF_PIXEL_HALF);
    glUseProgram(program);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 1, into->buffer);
    /* Rows of groups: GL promises 65535 groups a dimension. */
    GLuint groups = (words + 63) / 64, row = groups < 32768 ? groups : 32768;
    glDispatchCompute(row, (groups + row - 1) / row, 1);
    return true;
}

/* Waits until the GPU has done everything queued; false with err if the
 * wait fails (a lost context). */
static bool finish_gpu(const char *name, sf_error *err)
{
    GLsync fence = glFenceSync(GL_SYNC_GPU_COMMANDS_COMPLETE, 0);
    GLenum state = GL_TIMEOUT_EXPIRED;
    /* The first wait flushes the commands; a second a time (in ns). */
    for (GLbitfield flags = GL_SYNC_FLUSH_COMMANDS_BIT; state == GL_TIMEOUT_EXPIRED; flags = 0)
        state = glClientWaitSync(fence, flags, 1000000000u);
    glDeleteSync(fence);
    return state != GL_WAIT_FAILED ||
           sf_error_set(err, "%s: waiting for the GPU failed (OpenGL error 0x%x)", name,
                        glGetError());
}

bool sf_export_pack(sf_export_context *context, const sf_export_file *files, int count,
                    sf_export_normal normal, sf_image *out, sf_error *err)
{
    sf_export_context *c = context;
    if (count < 1 || count > SF_EXPORT_MAX_FILES)
        return sf_error_set(err, "%d files packed at once: 1 to %d", count, SF_EXPORT_MAX_FILES);
    double start = 1e3 * sf_seconds_now();
    /* Every file's pass queued, then one fence for all: the GPU's part is
     * milliseconds a file and the encoding seconds, so waiting once costs
     * little, and the encoding stays on sf_file_set_add_images's threads
     * (which could not wait on a fence of this thread's context). */
    bool ok = true;
    for (int i = 0; ok && i < count; i++)
        ok = pack_file(c, &files[i], normal, &c->exporter->readbacks[i], &out[i], err);
    /* The shader's writes made visible through the coherent mapping. */
    glMemoryBarrier(GL_CLIENT_MAPPED_BUFFER_BARRIER_BIT);
    ok = ok && finish_gpu(files[0].name, err);
    GLenum error = glGetError();
    if (ok && error != GL_NO_ERROR)
        ok = sf_error_set(err, "%s: OpenGL error 0x%x while packing it", files[0].name, error);
    if (!ok)
        memset(out, 0, sizeof *out * (size_t)count);
    /* "pack" ends when the bytes are readable on the CPU. */
    c->stats.pack_ms += 1e3 * sf_seconds_now() - start;
    return ok;
}

void sf_export_file_name(const sf_export_context *context, const sf_export_file *file,
                         char *out, size_t size)
{
    /* The descriptors' names hold one %s at most (the material's name). */
    const char *mark = strstr(file->name, "%s");
    if (mark)
        snprintf(out, size, "%.*s%s%s", (int)(mark - file->name), file->name,
                 context->material.name, mark + 2);
    else
        snprintf(out, size, "%s", file->name);
}

static bool is_exr(const char *name)
{
    size_t length = strlen(name);
    return length > 4 && strcmp(name + length - 4, ".exr") == 0;
}

sf_pixel_type sf_export_file_pixel_type(const sf_export_file *file)
{
    if (is_exr(file->name))
        return file->bit_depth == 32 ? SF_PIXEL_FLOAT : SF_PIXEL_HALF;
    int depth = file->bit_depth ? file->bit_depth : file->colour == SF_EXPORT_SRGB ? 8 : 16;
    return depth == 8 ? SF_PIXEL_U8 : SF_PIXEL_U16;
}

bool sf_export_write_target(sf_export_context *context, const sf_export_target *target,
                            sf_file_set *files, sf_error *err)
{
    /* Every file packed at once (the GPU's work), then encoded together,
     * a thread each, straight from the read-back buffers. */
    sf_image images[SF_EXPORT_MAX_FILES];
    sf_file_set_image written[SF_EXPORT_MAX_FILES];
    char names[SF_EXPORT_MAX_FILES][512];
    int count = sf_export_file_count(target->files);
    bool ok = count == 0 || sf_export_pack(context, target->files, count, target->normal,
                                           images, err);
    for (int i = 0; ok && i < count; i++) {
        const sf_export_file *file = &target->files[i];
        sf_export_file_name(context, file, names[i], sizeof names[i]);
        written[i] = (sf_file_set_image){
            .name = names[i], .image = &images[i],
            .how = {.file_type = sf_export_file_pixel_type(file),
                    .colour_space = file->colour == SF_EXPORT_SRGB ? "sRGB" : "Linear"}};
    }
    /* A target's writer may pack too (glTF): that counts as packing, not
     * as encoding. */
    double start = 1e3 * sf_seconds_now(), packed = context->stats.pack_ms;
    ok = ok && (count == 0 || sf_file_set_add_images(files, written, count, err)) &&
         (!target->write || target->write(context, target, files, err));
    context->stats.encode_ms +=
        1e3 * sf_seconds_now() - start - (context->stats.pack_ms - packed);
    return ok;
}

int sf_export_file_count(const sf_export_file *files)
{
    int count = 0;
    while (files && count < SF_EXPORT_MAX_FILES && files[count].name)
        count++;
    return count;
}

/* FOLDER/TARGET, or false with err when it does not fit. */
static bool target_folder(const char *folder, const sf_export_target *target, char *out,
                          size_t size, sf_error *err)
{
    return snprintf(out, size, "%s/%s", folder, target->name) < (int)size ||
           sf_error_set(err, "%s: path too long", folder);
}

bool sf_export_check_folders(const sf_export_target *const *targets, int count,
                             const char *folder, sf_error *err)
{
    bool ok = true;
    for (int t = 0; ok && t < count; t++) {
        char path[4096];
        sf_file_set *trial = NULL;
        ok = target_folder(folder, targets[t], path, sizeof path, err) &&
             (trial = sf_file_set_begin(path, err)) != NULL;
        sf_file_set_discard(trial);
    }
    return ok;
}

bool sf_export_write(sf_exporter *exporter, const sf_export_desc *desc,
                     const sf_export_target *const *targets, int count, const char *folder,
                     sf_export_stats *stats, sf_error *err)
{
    if (count < 1)
        return sf_error_set(err, "%s: no target to export", folder);
    sf_file_set **sets = calloc((size_t)count, sizeof *sets);
    bool ok = sets || sf_error_set(err, "%s: out of memory", folder);
    /* Every folder started before the GPU's work, so an unwritable one
     * fails at once. */
    for (int t = 0; ok && t < count; t++) {
        char path[4096];
        ok = target_folder(folder, targets[t], path, sizeof path, err) &&
             (sets[t] = sf_file_set_begin(path, err)) != NULL;
    }
    sf_export_context *context = ok ? sf_export_prepare(exporter, desc, err) : NULL;
    ok = context != NULL;
    for (int t = 0; ok && t < count; t++)
        ok = sf_export_write_target(context, targets[t], sets[t], err);
    double commit = 1e3 * sf_seconds_now();
    /* Once a commit fails the later sets are discarded; the earlier stay
     * (only a rename fails here: sf_file_set_commit). */
    for (int t = 0; sets && t < count; t++) {
        if (ok)
            ok = sf_file_set_commit(sets[t], err);
        else
            sf_file_set_discard(sets[t]);
    }
    if (ok && stats) {
        *stats = context->stats;
        stats->encode_ms += 1e3 * sf_seconds_now() - commit;
    }
    sf_export_context_free(context);
    free(sets);
    return ok;
}

json_t *sf_export_describe(const sf_export_context *context, const sf_export_target *target)
{
    const sf_export_material *m = &context->material;
    json_t *files = json_array();
    for (int i = 0, count = sf_export_file_count(target->files); i < count; i++) {
        const sf_export_file *file = &target->files[i];
        char name[512];
        sf_export_file_name(context, file, name, sizeof name);
        json_t *channels = json_array();
        static const char *const rgba[4] = {"R", "G", "B", "A"};
        int at = 0;
        for (int k = 0; k < SF_EXPORT_MAX_FILE_CHANNELS && file->channels[k]; k++) {
            int width = channel_width(file->channels[k]);
            char into[8];
            snprintf(into, sizeof into, width == 3 ? "%s%s%s" : "%s", rgba[at],
                     width == 3 ? rgba[at + 1] : "", width == 3 ? rgba[at + 2] : "");
            json_array_append_new(channels,
                                  json_pack("{s:s, s:s}", "channels", into, "holds",
                                            sf_export_channel_name(file->channels[k])));
            at += width;
        }
        sf_pixel_type type = sf_export_file_pixel_type(file);
        json_array_append_new(
            files, json_pack("{s:s, s:s, s:o, s:s, s:i}", "file", name, "meaning",
                             file->meaning ? file->meaning : "", "channels", channels,
                             "colour_space",
                             file->colour == SF_EXPORT_SRGB ? "sRGB" : "linear (data)",
                             "bit_depth",
                             type == SF_PIXEL_U8 ? 8 : type == SF_PIXEL_FLOAT ? 32 : 16));
    }
    json_t *description = json_pack(
        "{s:s, s:s, s:s, s:i, s:i, s:s, s:s, s:i, s:s, s:o}", "target", target->name,
        "material", m->name, "preset", m->preset, "seed", (int)m->seed, "size", m->size,
        "uv_origin", "bottom-left (OpenGL); files top row first",
        "normal_convention",
        target->normal == SF_EXPORT_NORMAL_DIRECTX ? "DirectX (+Y down, green flipped)"
                                                   : "OpenGL (+Y up)",
        "padding_texels", m->padding, "charts_from", m->model, "files", files);
    json_object_set_new(description, "roughness",
                        json_string(m->roughness_from_specular
                                        ? "derived from the specular map: clamp(r * s^-1/4, 0, 1)"
                                        : "the skin roughness (times a roughness map where the "
                                          "preset has one)"));
    json_object_set_new(description, "ambient_occlusion_and_thickness",
                        json_string(m->baked ? "baked from the model"
                                             : "none (no --model): AO 1, thickness 1"));
    return description;
}
