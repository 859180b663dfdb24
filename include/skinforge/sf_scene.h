/* sf_scene: what a render shows: camera, lights, environment, model and
 * output size. Comes from defaults, a scene file (JSON, docs/scene.md) and
 * command-line flags, in that order, each overriding the last.
 *
 * Frame: glTF's, +Y up, right-handed, camera looking down -Z by default.
 * Light units: relative linear radiometric units. A directional light of
 * intensity I and colour c gives a white Lambertian surface facing it an
 * outgoing radiance of I*c (the 1/pi of the Lambertian BRDF folded into I,
 * as the thesis's Phong diffuse term does). A point light gives I*c/d^2 at
 * distance d (scene units) facing it. Environment maps are radiance, scaled
 * by `intensity`. */
#ifndef SF_SCENE_H
#define SF_SCENE_H

#include "sf_api.h"
#include "sf_error.h"

SF_API_BEGIN

#define SF_MAX_LIGHTS 8

typedef enum sf_light_type {
    SF_LIGHT_DIRECTIONAL = 1,
    SF_LIGHT_POINT,
} sf_light_type;

typedef struct sf_light {
    sf_light_type type;
    float direction[3];   /* directional: the direction light travels */
    float position[3];    /* point */
    float colour[3];      /* linear Rec.709 */
    float intensity;
} sf_light;

typedef struct sf_camera {
    float position[3];
    float target[3];
    float up[3];
    float fov_y_degrees;  /* vertical field of view */
} sf_camera;

typedef struct sf_scene {
    sf_camera camera;
    sf_light lights[SF_MAX_LIGHTS];
    int light_count;
    /* Environment: a file, or "" for the procedural studio. */
    char environment_file[4096];
    float environment_intensity;
    float environment_rotation_degrees; /* about +Y, counter-clockwise seen from above */
    /* Model: a file, or a built-in name ("creature", "sphere", "plane"). */
    char model[4096];
    int fit;              /* 1 = recentre and scale to the unit sphere */
    float unit_mm;        /* one file unit in mm; 0 = the file's (glTF: 1000) */
    int subdivide;
    int width, height;
} sf_scene;

/* The embedded defaults: the creature bust in the studio, three-point
 * lighting, 1280x720. */
void sf_scene_defaults(sf_scene *scene);

typedef struct sf_render_settings sf_render_settings; /* sf_renderer.h */
typedef struct sf_json_range sf_json_range;           /* sf_json.h */

/* The scene's bounds (docs/scene.md; docs/reliability.md says why each
 * bounded size is where it is). */
enum {
    SF_MAX_OUTPUT_SIZE = 16384,  /* output.width, height */
    SF_MIN_LIGHTMAP_SIZE = 16,   /* renderer.lightmap_size */
    SF_MAX_LIGHTMAP_SIZE = 16384,
    SF_MAX_SUBDIVIDE = 4,        /* model.subdivide */
};

/* The ranges of the scene's numbers. The command-line flags that mirror
 * the keys check against the same ranges, so that both refuse the same
 * values in the same words. */
extern const sf_json_range sf_scene_any_number;        /* positions, rotation */
extern const sf_json_range sf_scene_non_negative;      /* colours, intensities, weights */
extern const sf_json_range sf_scene_field_of_view;     /* camera.fov_degrees */
extern const sf_json_range sf_scene_unit_mm;           /* model.unit_mm */
extern const sf_json_range sf_scene_exposure;          /* renderer.exposure */
/* skin.scatter_radius_mm, roughness, ior: sf_skin_*_range (sf_texture_set.h),
 * which presets take too. */
extern const sf_json_range sf_scene_specular_exponent; /* skin.specular_exponent */
extern const sf_json_range sf_scene_ssao_samples;      /* ssao.samples */
extern const sf_json_range sf_scene_gtao_radius_mm;    /* renderer.gtao_radius_mm */
/* skin.translucency in the settings' mode: thesis mode's blur kernel in
 * texels (0 to 129), skin mode's multiplier of the scatter radius (0 to
 * 16); the widest of the two where the mode is not yet known. */
extern const sf_json_range sf_scene_translucency_any_mode;
const sf_json_range *sf_scene_translucency(const sf_render_settings *settings);

/* Checks the scene file and the command line share. Each returns NULL when
 * the value is fine, else what is wrong, for the caller to say where the
 * value came from (a file's line and column, a flag). */
/* A direction (a light's, the camera's up): not all zero. */
const char *sf_scene_direction_problem(const float direction[3]);
/* A camera needs a view direction and an up not along it. */
const char *sf_scene_camera_problem(const sf_camera *camera);

/* Applies a scene file over *scene and, where the file has the renderer's
 * sections (skin, ssao, effects, renderer: docs/scene.md), over *settings
 * (which may be NULL: the sections are still checked). Paths inside are
 * relative to the file. Errors name the file, line and column; on failure
 * *scene and *settings are left as they were. */
bool sf_scene_load_file(const char *path, sf_scene *scene, sf_render_settings *settings,
                        sf_error *err);
/* The same of a document already parsed (sf_json_doc_parse: the fuzzing
 * front, tests/fuzz/); paths are relative to its name's folder. */
typedef struct sf_json_doc sf_json_doc;
bool sf_scene_load_doc(const sf_json_doc *doc, sf_scene *scene, sf_render_settings *settings,
                       sf_error *err);

SF_API_END
#endif
