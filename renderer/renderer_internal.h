/* State shared by the renderer's passes (renderer/pass_*.c). Private to
 * renderer/. Each pass is one file: create, run (its inputs and outputs
 * named in its comment and arguments), destroy. */
#ifndef SF_RENDERER_INTERNAL_H
#define SF_RENDERER_INTERNAL_H

#include "sf_gl.h"
#include "sf_renderer.h"

/* Mirrors shaders/frame_uniforms.glsl (std140): every pass reads it from
 * uniform buffer binding 0. */
typedef struct sf_frame_uniforms {
    float view_projection[16];
    float view[16];             /* world to view (camera) space */
    float camera_position[4];
    float camera_right[4];      /* w: tan(fov_y / 2) * aspect */
    float camera_up[4];         /* w: tan(fov_y / 2) */
    float camera_forward[4];
    float depth_range[4];       /* near, far, frame width, frame height */
    float light_vector[SF_MAX_LIGHTS][4];   /* xyz: direction toward the light (w 0) or position (w 1) */
    float light_radiance[SF_MAX_LIGHTS][4]; /* rgb: colour * intensity */
    float irradiance_sh[9][4];  /* rgb, already times the environment intensity */
    float environment[4];       /* x intensity, y cos(rotation), z sin(rotation) */
    float skin_lighting[4];     /* Skin_amb, Skin_dif, Skin_spec, specular exponent */
    float skin_surface[4];      /* bumpiness, reflectivity, translucency */
    int effects[4];             /* bump, screen-space occlusion (renderer.c's
                                 * OCCLUSION_*), reflections, specular */
    int light_count;
    int padding[3];
    /* Skin mode (docs/renderer.md). */
    float light_view_projection[SF_MAX_LIGHTS][16]; /* world to the light's shadow map */
    float light_shadow[SF_MAX_LIGHTS][4]; /* x: 1 = has a shadow map, y: 1 = perspective,
                                           * z, w: its near and far planes (scene units) */
    float skin_specular[4];     /* roughness, F0, specular scale, mm per scene unit */
    float scatter_radius[4];    /* mm per R, G, B, times translucency */
    int skin_effects[4];        /* shadows, transmission, skin mode, baked occlusion */
    float lightmap_uv[4];       /* x: the UV at the lightmap's left and bottom
                                 * edge, y: the UV span it covers (thesis 0, 1;
                                 * skin -margin, 1 + 2 margin) */
} sf_frame_uniforms;

/* Every GL object the renderer makes goes through these, so tests can see
 * that a parameter change creates nothing. */
typedef struct sf_gpu {
    sf_renderer_counters counters;
} sf_gpu;
GLuint sf_gpu_texture(sf_gpu *gpu, GLenum internal_format, int width, int height,
                      int levels);
GLuint sf_gpu_framebuffer(sf_gpu *gpu);
GLuint sf_gpu_buffer(sf_gpu *gpu, GLsizeiptr size, const void *data, GLbitfield flags);
/* A vertex array of sf_vertex (shaders/mesh_attributes.glsl: locations 0
 * to 3) from binding 0, indexed by index_buffer. */
GLuint sf_gpu_mesh_vertex_array(sf_gpu *gpu, GLuint vertex_buffer, GLuint index_buffer);
GLuint sf_gpu_compute_program(sf_gpu *gpu, const char *name, const char *prelude,
                              sf_error *err);
GLuint sf_gpu_graphics_program(sf_gpu *gpu, const char *vertex, const char *fragment,
                               sf_error *err);
/* A 2D array of size x size layers, one level, filtered linearly: the
 * shadow maps' depth (their samplers set the filter), skin mode's Gaussians. */
GLuint sf_gpu_texture_array(sf_gpu *gpu, GLenum internal_format, int size, int layers);
/* A linear sampler object for depth: compare = depth comparison (hardware
 * PCF), else filtered depth values. */
GLuint sf_gpu_sampler(sf_gpu *gpu, bool compare);
void sf_gpu_delete_texture(GLuint *texture);
/* Dispatches a compute program over width x height in 8x8 groups. */
void sf_gpu_dispatch_2d(int width, int height);

/* Texture-space targets: lightmap sized, remade when the size or mesh
 * changes (the thesis's first phase, 2.3.1). Alpha of position is coverage:
 * 0 where no triangle was rasterised, 1 where one was. */
typedef struct sf_texture_space_targets {
    int size;
    GLuint position;          /* RGBA32F world position, a = coverage */
    GLuint normal;            /* RGBA16F world geometric normal, a = UV chart + 1 */
    GLuint tangent;           /* RGBA16F world tangent, w = handedness */
    GLuint bumped_normal;     /* RGBA16F world normal after bump mapping (a view) */
    GLuint lightmap;          /* RGBA16F ambient + diffuse, a = coverage */
    GLuint blur_temporary;    /* RGBA16F after the u pass */
    GLuint lightmap_blurred;  /* RGBA16F after the v pass */
    GLuint stretch;           /* RG16F skin mode: scene units per UV unit along u
                               * and v */
    GLuint framebuffer;       /* position, normal, tangent, stretch */
    GLuint gaussians;         /* RGBA16F 2D array, skin mode: the irradiance blurred by
                               * the profile's first g + 1 Gaussians in layer g,
                               * a = chart + 1 (made by the first skin frame) */
    GLuint gaussians_half;    /* the same at half the size, for the wide Gaussians */
    GLuint blur_temporary_half; /* RGBA16F, half the size: their u pass */
    GLuint half_sum;          /* RGBA32F, half the size: the wide ones summed */
    int gaussian_layers;
} sf_texture_space_targets;

/* One depth layer per light, seen from the light (skin mode). */
typedef struct sf_shadow_targets {
    int size, layers;
    GLuint depth;             /* DEPTH32F 2D array */
    GLuint framebuffer;
    GLuint compare_sampler;   /* depth comparison, linear: 2x2 PCF per tap */
    GLuint depth_sampler;     /* the raw depth: thickness for transmission */
} sf_shadow_targets;

/* Screen-space targets: frame sized (2.3.3, 3.2). */
typedef struct sf_screen_targets {
    int width, height;
    GLuint depth;             /* R32F window depth; 1 = background */
    GLuint depth_bits;        /* R32UI view of depth, for the visibility pass's atomics */
    GLuint visibility;        /* R32UI: the mesh's triangle + 1 under each pixel */
    GLuint normal;            /* RGBA16F view-space bumped normal, a = specular map */
    GLuint albedo;            /* RGBA16F linear albedo, a = reflectivity map */
    GLuint uv;                /* RG32F surface UV (the lightmap lookup) */
    GLuint ssao_raw;          /* RGBA16F high, medium, low before the 3x3 blur */
    GLuint ssao;              /* RGBA16F high, medium, low blurred; a = Equation 2 */
    GLuint gtao_raw;          /* R16F GTAO visibility, noisy (a few slices a pixel) */
    GLuint gtao_temporary;    /* R16F after the first denoise pass */
    GLuint gtao;              /* R16F GTAO visibility, denoised; 1 = unoccluded */
    GLuint hdr_colour;        /* RGBA16F scene-linear: the final image or a chosen term */
    GLuint framebuffer;       /* no attachments: the visibility pass's rasteriser */
} sf_screen_targets;

/* The presented view (any size) and its display encoding. */
typedef struct sf_present_targets {
    int width, height;
    GLuint linear;            /* RGBA32F */
    GLuint display;           /* RGBA8 */
} sf_present_targets;

/* Texture units the passes agree on. */
enum {
    SF_UNIT_ENVIRONMENT = 0,
    SF_UNIT_CHANNELS = 1,     /* + sf_channel: the texture set's maps */
    SF_UNIT_INPUTS = 8,       /* + n: a pass's own inputs */
    SF_UNIT_DISPLAY_LUTS = 16,/* OCIO's lookup tables from here */
    SF_UNIT_SHADOW_COMPARE = 26, /* the shadow maps (shaders/shadow.glsl) */
    SF_UNIT_SHADOW_DEPTH = 27,
    SF_UNIT_ENVIRONMENT_PREFILTERED = 24, /* shaders/environment.glsl's split-sum */
    SF_UNIT_BRDF_LUT = 25,    /* tables, bound by sf_renderer_draw for every pass */
    SF_UNIT_MESH_OCCLUSION = 28, /* the mesh bakes (shaders/mesh_maps.glsl), bound */
    SF_UNIT_MESH_SURFACE = 29,   /* by sf_renderer_draw for every pass */
};

/* Binds the texture set's channels (maps, or their constants as uniforms
 * named CHANNEL_constant and the has_map bit vector) for `program`. */
void sf_bind_texture_set(GLuint program, const sf_texture_set *set);

typedef struct sf_pass_texture_space_raster { GLuint program; } sf_pass_texture_space_raster;
bool sf_pass_texture_space_raster_create(sf_pass_texture_space_raster *pass, sf_gpu *gpu,
                                         sf_error *err);
/* Reads: the mesh, then (skin mode) its seam gutter, whose indices follow
 * the mesh's in the same buffer, and the chart of each triangle (a uint
 * buffer in the same order). Writes: targets->position, normal, tangent,
 * stretch. The gutter goes first, so the mesh's own texels win. */
void sf_pass_texture_space_raster_run(const sf_pass_texture_space_raster *pass,
                                      const sf_texture_space_targets *targets,
                                      GLuint vertex_array, GLsizei index_count,
                                      GLsizei gutter_index_count, GLuint triangle_charts);
void sf_pass_texture_space_raster_destroy(sf_pass_texture_space_raster *pass);

typedef struct sf_pass_texture_space_lighting { GLuint program; } sf_pass_texture_space_lighting;
bool sf_pass_texture_space_lighting_create(sf_pass_texture_space_lighting *pass,
                                           sf_gpu *gpu, sf_error *err);
/* Reads: targets->position, normal, tangent, the height map, frame
 * uniforms. Writes: targets->lightmap, and targets->bumped_normal where
 * keep_bumped_normal (its view is shown). */
void sf_pass_texture_space_lighting_run(const sf_pass_texture_space_lighting *pass,
                                        const sf_texture_space_targets *targets,
                                        const sf_texture_set *set, bool keep_bumped_normal);
void sf_pass_texture_space_lighting_destroy(sf_pass_texture_space_lighting *pass);
/* Uses `program` with what both modes' texture-space lighting reads
 * (shaders/texture_space_surface.glsl: position, normal, tangent, stretch,
 * the texture set) and writes (images 0 and 1: lightmap, bumped normal). */
void sf_bind_texture_space_surface(GLuint program, const sf_texture_space_targets *targets,
                                   const sf_texture_set *set, bool keep_bumped_normal);

typedef struct sf_pass_tsd_blur { GLuint program; } sf_pass_tsd_blur;
bool sf_pass_tsd_blur_create(sf_pass_tsd_blur *pass, sf_gpu *gpu, sf_error *err);
/* Reads: targets->lightmap. Writes: targets->blur_temporary, then
 * targets->lightmap_blurred (a copy when kernel_size < 2). */
void sf_pass_tsd_blur_run(const sf_pass_tsd_blur *pass, const sf_texture_space_targets *targets,
                          int kernel_size);
void sf_pass_tsd_blur_destroy(sf_pass_tsd_blur *pass);

typedef struct sf_pass_visibility {
    GLuint clear_program, triangle_program, large_program;
    GLuint vertex_buffer, index_buffer;  /* the mesh's (the renderer owns them) */
    GLuint large_ids, large_indices, large_draw, large_vertex_array;
    GLsizei triangle_count;
} sf_pass_visibility;
bool sf_pass_visibility_create(sf_pass_visibility *pass, sf_gpu *gpu, sf_error *err);
/* The mesh's buffers, and room for the large triangles' list. */
void sf_pass_visibility_set_mesh(sf_pass_visibility *pass, sf_gpu *gpu, GLuint vertex_buffer,
                                 GLuint index_buffer, GLsizei triangle_count);
/* Reads: the mesh, frame uniforms. Writes: depth (through depth_bits),
 * visibility. */
void sf_pass_visibility_run(const sf_pass_visibility *pass, const sf_screen_targets *targets);
void sf_pass_visibility_destroy(sf_pass_visibility *pass);

typedef struct sf_pass_gbuffer { GLuint program; } sf_pass_gbuffer;
bool sf_pass_gbuffer_create(sf_pass_gbuffer *pass, sf_gpu *gpu, sf_error *err);
/* Reads: depth, visibility, the mesh's vertex and index buffers, the
 * texture set, frame uniforms. Writes: normal, albedo, uv. */
void sf_pass_gbuffer_run(const sf_pass_gbuffer *pass, const sf_screen_targets *targets,
                         GLuint vertex_buffer, GLuint index_buffer, const sf_texture_set *set);
void sf_pass_gbuffer_destroy(sf_pass_gbuffer *pass);

typedef struct sf_pass_ssao { GLuint sample_program, combine_program; } sf_pass_ssao;
bool sf_pass_ssao_create(sf_pass_ssao *pass, sf_gpu *gpu, sf_error *err);
/* Reads: depth, normal, frame uniforms. Writes: ssao_raw, then ssao. */
void sf_pass_ssao_run(const sf_pass_ssao *pass, const sf_screen_targets *targets,
                      const sf_ssao_scale scales[SF_SSAO_SCALES]);
void sf_pass_ssao_destroy(sf_pass_ssao *pass);

typedef struct sf_pass_gtao { GLuint horizon_program, denoise_program; } sf_pass_gtao;
bool sf_pass_gtao_create(sf_pass_gtao *pass, sf_gpu *gpu, sf_error *err);
/* Ground-truth ambient occlusion (Jimenez et al. 2016). Reads: depth,
 * normal, frame uniforms (skin_specular.w, mm per scene unit, turns
 * radius_mm into scene units). Writes: gtao_raw (the cosine-weighted
 * visibility of a few slices a pixel), then gtao_temporary and gtao (two
 * depth- and normal-aware denoise passes). */
void sf_pass_gtao_run(const sf_pass_gtao *pass, const sf_screen_targets *targets,
                      float radius_mm);
void sf_pass_gtao_destroy(sf_pass_gtao *pass);

typedef struct sf_pass_compose { GLuint program; } sf_pass_compose;
bool sf_pass_compose_create(sf_pass_compose *pass, sf_gpu *gpu, sf_error *err);
/* Reads: depth, normal, albedo, uv, ssao or gtao (frame uniforms'
 * effects.y says which), the blurred lightmap, the environment, frame
 * uniforms. Writes: hdr_colour, the term `view` asks for (final, sss,
 * specular or reflection). */
void sf_pass_compose_run(const sf_pass_compose *pass, const sf_screen_targets *targets,
                         GLuint lightmap_blurred, GLuint environment, sf_render_view view);
void sf_pass_compose_destroy(sf_pass_compose *pass);
/* Binds what both modes' compositions read (shaders/compose_inputs.glsl)
 * and the term `view` asks for. lightmap: the blurred lightmap (thesis) or
 * the profile's Gaussians (skin). */
void sf_compose_bind(GLuint program, const sf_screen_targets *targets, GLuint lightmap,
                     GLuint environment, sf_render_view view);

/* Split-sum image-based specular (Karis 2013): the environment prefiltered
 * by GGX roughness, level k holding roughness k / (levels - 1), and GGX's
 * BRDF table (shaders/environment.glsl reads both). */
enum { SF_PREFILTER_LEVELS = 5, SF_BRDF_LUT_SIZE = 64 };

typedef struct sf_pass_environment_prefilter { GLuint program; } sf_pass_environment_prefilter;
bool sf_pass_environment_prefilter_create(sf_pass_environment_prefilter *pass, sf_gpu *gpu,
                                          sf_error *err);
/* Reads: environment (equirect, `width` wide, with its mip chain). Returns
 * the prefiltered map, made here: RGBA16F, at most 512 wide, up to
 * SF_PREFILTER_LEVELS levels. */
GLuint sf_pass_environment_prefilter_run(const sf_pass_environment_prefilter *pass,
                                         sf_gpu *gpu, GLuint environment, int width);
void sf_pass_environment_prefilter_destroy(sf_pass_environment_prefilter *pass);

/* Makes the BRDF table (RG16F, SF_BRDF_LUT_SIZE a side: x = n.v, y =
 * roughness; r = A, g = B). */
bool sf_pass_brdf_lut_make(sf_gpu *gpu, GLuint *lut, sf_error *err);

typedef struct sf_pass_present { GLuint program; } sf_pass_present;
bool sf_pass_present_create(sf_pass_present *pass, sf_gpu *gpu, sf_error *err);
/* How an intermediate is shown (shaders/present_view.glsl). */
typedef struct sf_present_mapping {
    int mode;              /* 0 colour, 1 normal, 2 position, 3 depth, 4 + c: channel c,
                            * 8: channel [3] * [0] + [1], 9: normal; 8 and 9 sample
                            * the source over the UV square (a mesh bake) */
    int mask;              /* 0 none, 1 source alpha, 2 depth (background), 3 a mesh
                            * bake's coverage */
    float scale_offset[4]; /* position: (value - [1..3]) * [0] + 0.5 */
} sf_present_mapping;
/* Reads: one intermediate (and depth, to mask). Writes: present->linear. */
void sf_pass_present_run(const sf_pass_present *pass, const sf_present_targets *present,
                         GLuint source, GLuint depth, const sf_present_mapping *mapping);
void sf_pass_present_destroy(sf_pass_present *pass);

typedef struct sf_pass_display {
    GLuint program;
    GLint exposure_location;
    int lut_count;
    GLuint luts[8];
    GLenum lut_targets[8];
} sf_pass_display;
bool sf_pass_display_create(sf_pass_display *pass, sf_gpu *gpu,
                            const sf_colour_config *colour, const char *display,
                            const char *view, sf_error *err);
/* Reads: present->linear. Writes: present->display: colour through
 * exposure and the OCIO view, data as it is. */
void sf_pass_display_run(const sf_pass_display *pass, const sf_present_targets *present,
                         float exposure, bool is_colour);
void sf_pass_display_destroy(sf_pass_display *pass);

/* --- Skin mode ---------------------------------------------------------- */

typedef struct sf_pass_shadow_map { GLuint program; } sf_pass_shadow_map;
bool sf_pass_shadow_map_create(sf_pass_shadow_map *pass, sf_gpu *gpu, sf_error *err);
/* Reads: the mesh, frame uniforms (light_view_projection). Writes: one
 * depth layer per light of targets. */
void sf_pass_shadow_map_run(const sf_pass_shadow_map *pass, const sf_shadow_targets *targets,
                            GLuint vertex_array, GLsizei index_count, int light_count);
void sf_pass_shadow_map_destroy(sf_pass_shadow_map *pass);
/* Each light's view of the mesh's bounding sphere into
 * u->light_view_projection and light_shadow. */
void sf_shadow_light_views(const sf_scene *scene, const sf_mesh_bounds *bounds,
                           sf_frame_uniforms *u);
/* Binds the shadow maps for shaders/shadow.glsl. */
void sf_bind_shadow_maps(const sf_shadow_targets *targets);

typedef struct sf_pass_skin_irradiance { GLuint program; } sf_pass_skin_irradiance;
bool sf_pass_skin_irradiance_create(sf_pass_skin_irradiance *pass, sf_gpu *gpu,
                                    sf_error *err);
/* Reads: targets->position, normal, tangent, stretch, the height and
 * roughness maps, the shadow maps, frame uniforms. Writes: targets->lightmap
 * (irradiance / pi that enters the skin, a = UV chart + 1) and, where
 * keep_bumped_normal, targets->bumped_normal. */
void sf_pass_skin_irradiance_run(const sf_pass_skin_irradiance *pass,
                                 const sf_texture_space_targets *targets,
                                 const sf_shadow_targets *shadows,
                                 const sf_diffusion_profile *profile,
                                 const sf_texture_set *set, bool keep_bumped_normal);
void sf_pass_skin_irradiance_destroy(sf_pass_skin_irradiance *pass);

/* What skin diffusion leaves for the passes after it: the diffused light is
 * the sum of the Gaussians' layers with these weights, summed where it is
 * read (shaders/profile_gaussians.glsl). */
typedef struct sf_diffused_light {
    GLuint gaussians;         /* targets->gaussians */
    GLuint half_sum;          /* targets->half_sum: the layers from first_half on */
    int count;                /* layers written */
    int first_half;           /* the first half-size layer (count: none) */
    float weight[SF_PROFILE_MAX_GAUSSIANS][3];
} sf_diffused_light;
/* Binds the layers and their weights for a program that includes
 * shaders/profile_gaussians.glsl. */
void sf_diffused_light_bind(GLuint program, const sf_diffused_light *light);

typedef struct sf_pass_skin_diffusion {
    GLuint program, downsample_program, half_sum_program, sum_program;
} sf_pass_skin_diffusion;
bool sf_pass_skin_diffusion_create(sf_pass_skin_diffusion *pass, sf_gpu *gpu, sf_error *err);
/* Reads: targets->lightmap, stretch. Writes: targets->blur_temporary and
 * one layer of targets->gaussians per Gaussian (the wide ones:
 * blur_temporary_half, gaussians_half, then half_sum), and *out, how to sum
 * them.
 * scale_mm: the profile's width per channel (scatter radius times
 * translucency); 0 copies the lightmap into one layer of weight 1.
 * texel_mm: a lightmap texel's mean size on the model (0: unknown, every
 * Gaussian at full size). */
void sf_pass_skin_diffusion_run(const sf_pass_skin_diffusion *pass,
                                const sf_texture_space_targets *targets,
                                const sf_diffusion_profile *profile, const float scale_mm[3],
                                float mm_per_unit, float texel_mm, sf_diffused_light *out);
/* Reads: the diffused light. Writes: targets->lightmap_blurred, its sum (for
 * the lightmap-blurred view; nothing else needs it summed over the map). */
void sf_pass_skin_diffusion_sum(const sf_pass_skin_diffusion *pass,
                                const sf_texture_space_targets *targets,
                                const sf_diffused_light *light);
void sf_pass_skin_diffusion_destroy(sf_pass_skin_diffusion *pass);

typedef struct sf_pass_skin_compose { GLuint program; } sf_pass_skin_compose;
bool sf_pass_skin_compose_create(sf_pass_skin_compose *pass, sf_gpu *gpu, sf_error *err);
/* Reads: depth, normal, albedo (a = roughness map), uv, ssao or gtao, the diffused
 * irradiance, the shadow maps, the environment, frame uniforms. Writes:
 * hdr_colour: the final image or the term `view` asks for (sss: diffuse,
 * specular: the lights' lobe, reflection: the environment's). */
void sf_pass_skin_compose_run(const sf_pass_skin_compose *pass,
                              const sf_screen_targets *targets,
                              const sf_diffused_light *diffused, GLuint environment,
                              const sf_shadow_targets *shadows, sf_render_view view);
void sf_pass_skin_compose_destroy(sf_pass_skin_compose *pass);

#endif
