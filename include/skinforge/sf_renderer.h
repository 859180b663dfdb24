/* sf_renderer: a mesh, a texture set and an environment to a frame, by the
 * pipeline of Fecko's thesis "Real-time rendering of parametric skin model"
 * (2013), chapters 1.4 to 6.1 (docs/renderer.md):
 *
 *   texture_space_raster   mesh at its UVs      -> texture-space position, normal, tangent
 *   texture_space_lighting those, height, lights -> lightmap (ambient + diffuse, 2.3.1)
 *   tsd_blur               lightmap              -> blurred lightmap (2.3.2, d'Eon et al. 2007)
 *   gbuffer                mesh, texture set     -> depth, normal, albedo, UV (2.3.3, 1.5)
 *   ssao                   depth, normal         -> high / medium / low occlusion (3.2)
 *   ssao_combine           those                 -> blurred maps and Equation 2
 *   gtao                   depth, normal         -> GTAO visibility, denoised (Jimenez et
 *                                                   al. 2016; --ao: in place of ssao)
 *   compose                all of the above, environment -> Equation 4 in scene-linear HDR
 *   display                HDR                   -> exposure and the OCIO view
 *
 * The texture-space position, normal and tangent of a mesh are rasterised
 * once per mesh and lightmap size; everything else runs every frame, the
 * full-screen and texture-space passes as compute shaders. */
#ifndef SF_RENDERER_H
#define SF_RENDERER_H

#include "sf_api.h"
#include "sf_colour.h"
#include "sf_environment.h"
#include "sf_error.h"
#include "sf_image.h"
#include "sf_mesh.h"
#include "sf_mesh_maps.h"
#include "sf_scene.h"
#include "sf_texture_set.h"

SF_API_BEGIN

typedef struct sf_renderer sf_renderer;

typedef struct sf_renderer_desc {
    const sf_colour_config *colour; /* required; must outlive the renderer */
    const char *display;            /* NULL = the config's default display */
    const char *view;               /* NULL = the display's default view */
} sf_renderer_desc;

/* The parametric skin model (chapter 5 and Equation 4), and the physical
 * values skin mode reads. */
typedef struct sf_skin_parameters {
    float bumpiness;          /* height map strength; 0 = geometric normals (5.1) */
    float reflectivity;       /* thesis: Skin_refl, environment reflection (5.2) */
    float translucency;       /* thesis: blur kernel in texels, 0 = none (5.3);
                               * skin: multiplies scatter_radius_mm, 0 = none */
    float ambient;            /* thesis: Skin_amb */
    float diffuse;            /* thesis: Skin_dif */
    float specular;           /* thesis: Skin_spec (skin mode: the specular map
                               * alone scales the lobe, which is physical) */
    float specular_exponent;  /* thesis: Phong exponent */
    float scatter_radius_mm[3]; /* skin: scales d'Eon's profile per R, G, B; 1 = his
                                 * measured skin (variances 0.0064 to 7.41 mm^2) */
    float roughness;          /* skin: perceptual GGX roughness (alpha = roughness^2) */
    float ior;                /* skin: index of refraction; F0 = ((ior-1)/(ior+1))^2 */
} sf_skin_parameters;

/* One of the three SSAO maps (3.2.4). Radii are in pixels at 1920x1080 and
 * scale with the frame's height. */
typedef struct sf_ssao_scale {
    int samples;
    float radius_pixels;
    float weight;             /* its exponent in Equation 2 */
} sf_ssao_scale;

enum { SF_SSAO_HIGH, SF_SSAO_MEDIUM, SF_SSAO_LOW, SF_SSAO_SCALES };

/* Where a mesh's seam gutter reaches past the UV square (a chart at its
 * edge: a sphere's meridian seam at u = 0 and 1), skin mode's lightmap
 * spans the UVs from -SF_SKIN_LIGHTMAP_MARGIN to 1 + SF_SKIN_LIGHTMAP_MARGIN
 * so the gutter has room; otherwise, and in thesis mode, [0, 1]. */
#define SF_SKIN_LIGHTMAP_MARGIN (1.0f / 16)

/* d'Eon's six-Gaussian fit to measured skin (GPU Gems 3, Table 14-1). */
sf_diffusion_profile sf_diffusion_profile_deon(void);

/* Effects that can be switched off (the thesis's comparison figures). */
typedef struct sf_effects {
    bool bump, diffusion, ssao, reflections, specular;
    bool shadows, transmission; /* skin mode */
} sf_effects;

/* What a frame shows: the final image or one of the intermediates (the
 * thesis's figures 10, 11, 22, 31, 32). Texture-space views are lightmap
 * sized; the others frame sized. */
typedef enum sf_render_view {
    SF_VIEW_FINAL,
    SF_VIEW_TEXTURE_POSITION,
    SF_VIEW_TEXTURE_NORMAL,
    SF_VIEW_LIGHTMAP,
    SF_VIEW_LIGHTMAP_BLURRED,
    SF_VIEW_DEPTH,
    SF_VIEW_NORMAL,
    SF_VIEW_ALBEDO,
    SF_VIEW_SSAO_HIGH,
    SF_VIEW_SSAO_MEDIUM,
    SF_VIEW_SSAO_LOW,
    SF_VIEW_SSAO,
    SF_VIEW_GTAO,
    SF_VIEW_AO,               /* the ambient occlusion the frame applies: bake x screen */
    SF_VIEW_SSS,
    SF_VIEW_SPECULAR,
    SF_VIEW_REFLECTION,
    SF_VIEW_BAKE_AO,          /* the mesh bakes (sf_renderer_set_mesh_maps), */
    SF_VIEW_BAKE_BENT_NORMAL, /* lightmap sized, over the UV square */
    SF_VIEW_BAKE_THICKNESS,
    SF_VIEW_BAKE_CURVATURE,
    SF_VIEW_COUNT
} sf_render_view;

/* "final", "texture-position", ... as the CLI and scene files name them. */
const char *sf_render_view_name(sf_render_view view);
/* Returns false if the name is unknown. */
bool sf_render_view_from_name(const char *name, sf_render_view *out);
/* True for views that hold colour (display transform applies); false for
 * data (normals, depth, occlusion), shown as they are. */
bool sf_render_view_is_colour(sf_render_view view);

/* The ambient occlusion a frame applies (docs/renderer.md): the thesis's
 * three-scale SSAO, GTAO (Jimenez et al. 2016), the model's texture-space
 * bake, or the bake and GTAO together. */
typedef enum sf_ao_mode {
    SF_AO_DEFAULT,            /* thesis in thesis mode, baked+gtao in skin mode */
    SF_AO_THESIS,
    SF_AO_GTAO,
    SF_AO_BAKED,
    SF_AO_BAKED_GTAO,
    SF_AO_COUNT
} sf_ao_mode;

/* The names --ao and renderer.ao take, NULL-terminated: entry i names
 * mode SF_AO_THESIS + i ("thesis", "gtao", "baked", "baked+gtao"). */
extern const char *const sf_ao_mode_names[SF_AO_COUNT];
/* One of those, or "default" for SF_AO_DEFAULT. */
const char *sf_ao_mode_name(sf_ao_mode mode);
/* Returns false if the name is none of sf_ao_mode_names. */
bool sf_ao_mode_from_name(const char *name, sf_ao_mode *out);
/* The mode a frame of `shading` applies: SF_AO_DEFAULT resolved. */
sf_ao_mode sf_ao_mode_resolve(sf_ao_mode mode, sf_shading shading);

/* Everything that may change from one frame to the next without compiling
 * or allocating anything (except lightmap_size, which reallocates the
 * texture-space targets). Zero is a meaningful value for most fields, so
 * start from sf_render_settings_defaults(). */
typedef struct sf_render_settings {
    sf_shading shading;
    sf_skin_parameters skin;
    sf_diffusion_profile profile; /* skin mode; count 0 = d'Eon's */
    sf_ssao_scale ssao[SF_SSAO_SCALES];
    sf_effects effects;       /* effects.ssao: the mode's ambient occlusion (SSAO, GTAO,
                               * the bake's: all of it, --no-ssao) */
    sf_ao_mode ao;
    float gtao_radius_mm;     /* how far GTAO looks for occluders, mm of the model */
    int lightmap_size;        /* texels per side */
    float exposure;           /* stops: the image is scaled by 2^exposure */
    sf_render_view view;
} sf_render_settings;

sf_render_settings sf_render_settings_defaults(void);
/* Thesis mode with the thesis's values (translucency 9 texels). */
sf_render_settings sf_render_settings_thesis_defaults(void);
/* Switches the mode; a translucency still at the old mode's default takes
 * the new mode's (9 texels in thesis mode, x1 in skin mode). */
void sf_render_settings_set_shading(sf_render_settings *settings, sf_shading shading);

/* The field of settings->skin a skin key names (as presets and scene files
 * name them). */
float *sf_render_settings_skin_field(sf_render_settings *settings, sf_skin_key key);

/* Takes the skin parameters a texture set gives (a preset's) into settings. */
void sf_render_settings_apply_texture_set(sf_render_settings *settings,
                                          const sf_texture_set *set);

/* Needs a current GL 4.5 context. */
sf_renderer *sf_renderer_create(const sf_renderer_desc *desc, sf_error *err);
void sf_renderer_destroy(sf_renderer *renderer);

/* Uploads the mesh (replacing the last one). */
bool sf_renderer_set_mesh(sf_renderer *renderer, const sf_mesh *mesh, sf_error *err);
/* Uploads the environment radiance map and its irradiance. */
bool sf_renderer_set_environment(sf_renderer *renderer,
                                 const sf_environment *environment, sf_error *err);
/* The renderer samples the set's textures; it does not take ownership. */
void sf_renderer_set_texture_set(sf_renderer *renderer, const sf_texture_set *set);

/* The model's bakes (sf_mesh_bake.h), or NULL for none. The renderer
 * samples the maps' textures; it does not take ownership. Skin mode scales
 * the environment's light by the baked ambient occlusion in texture space,
 * before the diffusion profile spreads it (occlusion in a crease reddens and
 * softens as the light in it does), takes it along the bent normal, and
 * occludes the environment's reflection by it. */
void sf_renderer_set_mesh_maps(sf_renderer *renderer, const sf_mesh_maps *maps);

/* Renders the scene at scene->width x scene->height (targets are resized
 * when the size changes) and presents settings->view. */
bool sf_renderer_draw(sf_renderer *renderer, const sf_scene *scene,
                      const sf_render_settings *settings, sf_error *err);

/* The presented view of the last frame, rows top-down: display-encoded
 * RGBA8 (colour views through the OCIO view, data views as they are), or
 * scene-linear / raw RGBA float. */
bool sf_renderer_read_display(sf_renderer *renderer, sf_image *out, sf_error *err);
bool sf_renderer_read_linear(sf_renderer *renderer, sf_image *out, sf_error *err);

/* Changes the OCIO display and view (compiles the display transform); on
 * failure the current one stays. */
bool sf_renderer_set_display(sf_renderer *renderer, const sf_colour_config *colour,
                             const char *display, const char *view, sf_error *err);

/* Copies the presented view of the last frame into the rectangle x, y,
 * width, height (pixels from the bottom left) of a framebuffer (0 = the
 * window), letterboxed where the aspects differ. */
void sf_renderer_blit(sf_renderer *renderer, unsigned framebuffer, int x, int y, int width,
                      int height);

/* GPU time of each pass of a frame, from GL timer queries. On llvmpipe,
 * compute passes read 0: see `wall_ms`. */
enum { SF_MAX_PASS_TIMINGS = 16, SF_TIMED_FRAMES = 3 };
typedef struct sf_frame_timings {
    int pass_count;
    const char *pass_names[SF_MAX_PASS_TIMINGS];
    double gpu_ms[SF_MAX_PASS_TIMINGS];
    double frame_gpu_ms;      /* first pass start to last pass end */
} sf_frame_timings;
/* The last frame's, waiting for the GPU to finish it. */
bool sf_renderer_timings(sf_renderer *renderer, sf_frame_timings *out, sf_error *err);
/* The newest of the last SF_TIMED_FRAMES frames the GPU has finished,
 * without waiting, for a loop that keeps the GPU busy: the frame's number
 * (the count of frames drawn when it was), or 0 when none has finished. */
long sf_renderer_finished_timings(sf_renderer *renderer, sf_frame_timings *out);

/* GL objects and programs the renderer has created since it started: a
 * frame that only changes parameters must not change these. */
typedef struct sf_renderer_counters {
    unsigned long gl_objects_created;
    unsigned long programs_linked;
} sf_renderer_counters;
sf_renderer_counters sf_renderer_get_counters(const sf_renderer *renderer);

SF_API_END
#endif
