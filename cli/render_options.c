/* Parsing the options `render` and `figures` share (cli/render_options.h). */
#include "render_options.h"
#include "sf_gl_context.h"

#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <string.h>

/* The bake flags' help, in render's and in bake's. */
#define BAKE_FLAGS_USAGE                                                                   \
    "  --ao-distance MM          how far ambient occlusion looks, mm (default 100)\n"      \
    "  --ao-rays N               AO rays per texel, 1-4096 (default 64; the error is\n"    \
    "                            at most 0.5 / sqrt(N))\n"                                 \
    "  --thickness-max MM        what thickness reads where a ray leaves (default 200)\n"
const char sf_bake_flags_usage[] = BAKE_FLAGS_USAGE;

const char sf_render_options_usage[] =
    "scene:\n"
    "  --scene FILE              a scene file (JSON)\n"
    "  --model M                 mesh file (glTF/GLB, OBJ, FBX, PLY) or creature,\n"
    "                            sphere, plane\n"
    "  --subdivide N             rounds of 1-to-4 subdivision (0-4)\n"
    "  --no-fit                  keep the file's coordinates and units\n"
    "  --env FILE                equirectangular .hdr or .exr (default: studio)\n"
    "  --env-intensity X         scales the environment (default 1)\n"
    "  --env-rotation DEGREES    turns it about +Y\n"
    "  --camera-position X,Y,Z   --camera-target X,Y,Z   --camera-up X,Y,Z\n"
    "  --fov DEGREES             vertical field of view (default 30)\n"
    "  --light TYPE:X,Y,Z[:R,G,B[:INTENSITY]]\n"
    "                            directional (X,Y,Z: the direction light travels)\n"
    "                            or point (X,Y,Z: position); repeat for more; the\n"
    "                            first --light replaces the scene's lights\n"
    "  --no-lights               remove all lights (environment only)\n"
    "  --size WxH                output size in pixels\n"
    "maps:\n"
    "  --preset FILE             generate the texture set from a skin preset on the\n"
    "                            GPU (presets/*.json); its skin parameters apply\n"
    "  --preset-parameter NAME=X set one of the preset's parameters (after --preset),\n"
    "                            e.g. skin_tone=0.8 for presets/human.json\n"
    "  --texture-size N          the generated maps' size, 16-16384 (default: the\n"
    "                            preset's; refused when nothing is generated)\n"
    "  --albedo-map FILE         colour map, decoded from sRGB to linear\n"
    "  --height-map FILE         bump map (grey, tangent space)\n"
    "  --normal-map FILE         tangent-space normal map (used without a height map)\n"
    "  --reflectivity-map FILE   scales the reflection per texel\n"
    "  --specular-map FILE       scales the highlight per texel\n"
    "  --albedo R,G,B            constant linear albedo (default 0.65,0.65,0.65)\n"
    "skin (thesis chapter 5, Equation 4):\n"
    "  --bumpiness X             height map strength, 0 = smooth (default 1)\n"
    "  --reflectivity X          Skin_refl (default 0.18)\n"
    "  --translucency N          thesis: diffusion kernel in texels, 0 = off, at\n"
    "                            most 129 (default 9)\n"
    "  --skin-ambient X          Skin_amb (default 1)\n"
    "  --skin-diffuse X          Skin_dif (default 1)\n"
    "  --skin-specular X         Skin_spec (default 0.3)\n"
    "  --specular-exponent X     Phong exponent (default 30)\n"
    "physical skin (skin mode; lengths in mm):\n"
    "  --shading skin|thesis     physically based skin (default) or the thesis's\n"
    "                            model exactly\n"
    "  --scatter-radius R,G,B    scales d'Eon's skin profile per channel, mm\n"
    "                            (default 1,1,1: his measured skin)\n"
    "  --translucency X          skin mode: multiplies the scatter radius, 0-16\n"
    "                            (default 1)\n"
    "  --roughness X             GGX roughness, perceptual 0-1 (default 0.5)\n"
    "  --ior X                   index of refraction, 1-3 (default 1.4: F0 0.028)\n"
    "  --unit-mm N               one model file unit in mm (glTF: 1000)\n"
    "  --no-shadows --no-transmission\n"
    "model bakes (for presets that read them, mesh_* nodes: docs/presets.md):\n"
    "  --bake-size N             texels per side, 16-8192 (default: a quarter of\n"
    "                            the texture size, at most 1024)\n"
    BAKE_FLAGS_USAGE
    "renderer:\n"
    "  --ssao-samples H,M,L      samples of the three SSAO maps (default 12,16,20)\n"
    "  --ssao-radii H,M,L        their radii in pixels at 1080p (default 12,60,170)\n"
    "  --ssao-weights A,B,C      Equation 2's exponents (default 1,2.2,3.8)\n"
    "  --ao thesis|gtao|baked|baked+gtao\n"
    "                            ambient occlusion: the thesis's SSAO, GTAO (ground-\n"
    "                            truth AO, Jimenez et al. 2016), the model's bake, or\n"
    "                            both (default: thesis in thesis mode, baked+gtao in\n"
    "                            skin mode)\n"
    "  --gtao-radius MM          how far GTAO looks for occluders (default 40 mm)\n"
    "  --no-bump --no-diffusion --no-ssao --no-reflections --no-specular\n"
    "                            switch an effect off (--no-ssao: the screen-space\n"
    "                            AO, SSAO or GTAO)\n"
    "  --lightmap-size N         texture-space resolution (default 2048)\n"
    "  --view NAME               write an intermediate instead of the final image:\n"
    "                            final, texture-position, texture-normal, lightmap,\n"
    "                            lightmap-blurred, depth, normal, albedo, ssao-high,\n"
    "                            ssao-medium, ssao-low, ssao, gtao, sss, specular,\n"
    "                            reflection\n"
    "  --timings                 print each pass's GPU time (GL timer queries)\n"
    "output:\n"
    "  --out FILE                .png (display-referred) or .exr (scene-linear);\n"
    "                            default render.png; folders are created\n"
    "  --exposure STOPS          exposure before the display transform\n"
    "  --display NAME            OCIO display (default: the config's)\n"
    "  --display-view NAME       OCIO view, e.g. \"ACES 1.0 - SDR Video\"\n"
    "  --gl LIST                 GL backend preference (default egl,osmesa)\n";


/* Flags that set one number: where it goes in render_options, and the
 * range of the scene key it mirrors (docs/scene.md), checked the same way. */
typedef struct number_flag {
    const char *flag;
    size_t offset;
    const sf_json_range *range;
} number_flag;

#define AT(member) offsetof(render_options, member)
static const number_flag number_flags[] = {
    {"--env-intensity", AT(scene.environment_intensity), &sf_scene_non_negative},
    {"--env-rotation", AT(scene.environment_rotation_degrees), &sf_scene_any_number},
    {"--fov", AT(scene.camera.fov_y_degrees), &sf_scene_field_of_view},
    {"--bumpiness", AT(settings.skin.bumpiness), &sf_scene_non_negative},
    {"--reflectivity", AT(settings.skin.reflectivity), &sf_scene_non_negative},
    /* The mode may come later: its own bound is checked once all are read. */
    {"--translucency", AT(settings.skin.translucency), &sf_scene_translucency_any_mode},
    {"--skin-ambient", AT(settings.skin.ambient), &sf_scene_non_negative},
    {"--skin-diffuse", AT(settings.skin.diffuse), &sf_scene_non_negative},
    {"--skin-specular", AT(settings.skin.specular), &sf_scene_non_negative},
    {"--specular-exponent", AT(settings.skin.specular_exponent), &sf_scene_specular_exponent},
    {"--roughness", AT(settings.skin.roughness), &sf_skin_roughness_range},
    {"--ior", AT(settings.skin.ior), &sf_skin_ior_range},
    {"--unit-mm", AT(scene.unit_mm), &sf_scene_unit_mm},
    {"--gtao-radius", AT(settings.gtao_radius_mm), &sf_scene_gtao_radius_mm},
    {"--exposure", AT(settings.exposure), &sf_scene_exposure},
};

/* Flags that set three numbers. */
static const number_flag vector_flags[] = {
    {"--camera-position", AT(scene.camera.position), &sf_scene_any_number},
    {"--camera-target", AT(scene.camera.target), &sf_scene_any_number},
    {"--scatter-radius", AT(settings.skin.scatter_radius_mm), &sf_skin_scatter_radius_range},
};

/* Flags that switch an effect off. */
static const struct { const char *flag; size_t offset; } off_flags[] = {
    {"--no-bump", AT(settings.effects.bump)},
    {"--no-diffusion", AT(settings.effects.diffusion)},
    {"--no-ssao", AT(settings.effects.ssao)},
    {"--no-reflections", AT(settings.effects.reflections)},
    {"--no-specular", AT(settings.effects.specular)},
    {"--no-shadows", AT(settings.effects.shadows)},
    {"--no-transmission", AT(settings.effects.transmission)},
};

/* Flags that name a map of the texture set. */
static const struct { const char *flag; sf_channel channel; } map_flags[] = {
    {"--albedo-map", SF_CHANNEL_ALBEDO},
    {"--height-map", SF_CHANNEL_HEIGHT},
    {"--normal-map", SF_CHANNEL_NORMAL},
    {"--reflectivity-map", SF_CHANNEL_REFLECTIVITY},
    {"--specular-map", SF_CHANNEL_SPECULAR},
};
#define COUNT(array) (sizeof array / sizeof array[0])

/* A direction flag (--camera-up): three numbers, not all zero, as the
 * scene's directions. */
static bool parse_direction(const char *flag, const char *text, float out[3], sf_error *err)
{
    float v[3];
    if (!sf_parse_vector3(flag, text, &sf_scene_any_number, v, err))
        return false;
    const char *problem = sf_scene_direction_problem(v);
    if (problem)
        return sf_error_set(err, "%s: %s, got '%s'", flag, problem, text);
    memcpy(out, v, sizeof v);
    return true;
}

/* "directional:0,-1,0:1,1,1:2": a scene light's keys in one argument, each
 * part checked as its key is; the messages name the part as the key. */
static bool parse_light(const char *text, sf_scene *scene, sf_error *err)
{
    if (scene->light_count == SF_MAX_LIGHTS)
        return sf_error_set(err, "--light: at most %d lights", SF_MAX_LIGHTS);
    char copy[256];
    int count = 1;
    for (const char *c = text; *c; c++)
        count += *c == ':';
    if (count < 2 || count > 4 || strlen(text) >= sizeof copy)
        return sf_error_set(err, "--light: expected TYPE:X,Y,Z[:R,G,B[:INTENSITY]], got '%s'",
                            text);
    memcpy(copy, text, strlen(text) + 1);
    char *parts[4] = {0}, *cursor = copy;
    for (int i = 0; i < count; i++)
        parts[i] = strsep(&cursor, ":");
    sf_light light = {.colour = {1, 1, 1}, .intensity = 1};
    if (strcmp(parts[0], "directional") == 0)
        light.type = SF_LIGHT_DIRECTIONAL;
    else if (strcmp(parts[0], "point") == 0)
        light.type = SF_LIGHT_POINT;
    else
        return sf_error_set(err, "--light: unknown type '%s' (expected directional or point)",
                            parts[0]);
    bool placed = light.type == SF_LIGHT_DIRECTIONAL
                      ? parse_direction("--light direction", parts[1], light.direction, err)
                      : sf_parse_vector3("--light position", parts[1], &sf_scene_any_number,
                                         light.position, err);
    if (!placed ||
        (parts[2] && !sf_parse_vector3("--light colour", parts[2], &sf_scene_non_negative,
                                       light.colour, err)) ||
        (parts[3] && !sf_parse_float("--light intensity", parts[3], &sf_scene_non_negative,
                                     &light.intensity, err)))
        return false;
    scene->lights[scene->light_count++] = light;
    return true;
}

static bool parse_size(const char *text, sf_scene *scene, sf_error *err)
{
    int width, height;
    char tail;
    if (sscanf(text, "%dx%d%c", &width, &height, &tail) != 2 || width < 1 ||
        height < 1 || width > SF_MAX_OUTPUT_SIZE || height > SF_MAX_OUTPUT_SIZE)
        return sf_error_set(err, "--size: expected WIDTHxHEIGHT, each 1 to %d, got '%s'",
                            SF_MAX_OUTPUT_SIZE, text);
    scene->width = width;
    scene->height = height;
    return true;
}

static bool copy_path(const char *flag, const char *value, char *out, size_t size,
                      sf_error *err)
{
    if (strlen(value) >= size)
        return sf_error_set(err, "%s: path too long", flag);
    memcpy(out, value, strlen(value) + 1);
    return true;
}

/* "12,16,20" into the three SSAO scales' sample counts, radii or weights,
 * in the ranges of the scene's ssao keys. */
static bool parse_ssao(const char *flag, const char *value, sf_ssao_scale scales[3],
                       sf_error *err)
{
    bool samples = strcmp(flag, "--ssao-samples") == 0;
    float v[3];
    if (!sf_parse_vector3(flag, value, samples ? &sf_scene_ssao_samples : &sf_scene_non_negative,
                          v, err))
        return false;
    for (int i = 0; i < 3; i++) {
        if (samples && v[i] != floorf(v[i]))
            return sf_error_set(err, "%s: expected whole numbers of samples, got '%s'", flag,
                                value);
        if (samples)
            scales[i].samples = (int)v[i];
        else if (strcmp(flag, "--ssao-radii") == 0)
            scales[i].radius_pixels = v[i];
        else
            scales[i].weight = v[i];
    }
    return true;
}

/* (0, SF_BAKE_MAX_AO_DISTANCE_MM], as sf_mesh_bake_desc_resolve checks. */
static const sf_json_range bake_distance_range = {0, SF_BAKE_MAX_AO_DISTANCE_MM, true, false};

bool sf_bake_flag(sf_args *args, const char *size_flag, sf_mesh_bake_desc *bake, bool *ok,
                  sf_error *err)
{
    const char *value = NULL;
    if (sf_args_flag(args, size_flag, &value, ok, err)) {
        *ok = *ok && sf_parse_int(size_flag, value, SF_BAKE_MIN_SIZE, SF_BAKE_MAX_SIZE,
                                  &bake->size, err);
        return true;
    }
    if (sf_args_flag(args, "--ao-distance", &value, ok, err)) {
        *ok = *ok && sf_parse_float("--ao-distance", value, &bake_distance_range,
                                    &bake->ao_distance_mm, err);
        return true;
    }
    if (sf_args_flag(args, "--ao-rays", &value, ok, err)) {
        *ok = *ok && sf_parse_int("--ao-rays", value, 1, SF_BAKE_MAX_AO_RAYS,
                                  &bake->ao_rays, err);
        return true;
    }
    if (sf_args_flag(args, "--thickness-max", &value, ok, err)) {
        *ok = *ok && sf_parse_float("--thickness-max", value, &bake_distance_range,
                                    &bake->thickness_max_mm, err);
        return true;
    }
    return false;
}

bool sf_model_flag(sf_args *args, sf_mesh_load_desc *model, bool *ok, sf_error *err)
{
    const char *value = NULL;
    if (sf_args_flag(args, "--model", &model->path, ok, err))
        return true;
    if (sf_args_flag(args, "--no-fit", NULL, ok, err))
        return model->no_fit = 1, true;
    if (sf_args_flag(args, "--unit-mm", &value, ok, err)) {
        *ok = *ok && sf_parse_float("--unit-mm", value, &sf_scene_unit_mm,
                                    &model->unit_mm, err);
        return true;
    }
    if (sf_args_flag(args, "--subdivide", &value, ok, err)) {
        *ok = *ok && sf_parse_int("--subdivide", value, 0, SF_MAX_SUBDIVIDE,
                                  &model->subdivide, err);
        return true;
    }
    return false;
}

bool sf_generate_flag(sf_args *args, sf_generate_flags *flags, bool *ok, sf_error *err)
{
    const char *value = NULL;
    if (sf_args_flag(args, "--preset-parameter", &value, ok, err)) {
        if (*ok && flags->parameter_count == SF_CLI_MAX_PRESET_PARAMETERS)
            *ok = sf_error_set(err, "--preset-parameter: at most %d",
                               SF_CLI_MAX_PRESET_PARAMETERS);
        else if (*ok)
            flags->parameters[flags->parameter_count++] = value;
        return true;
    }
    if (sf_args_flag(args, "--size", &value, ok, err)) {
        *ok = *ok && sf_parse_int("--size", value, SF_MIN_TEXTURE_SIZE, SF_MAX_TEXTURE_SIZE,
                                  &flags->size, err);
        return true;
    }
    if (sf_args_flag(args, "--seed", &value, ok, err)) {
        *ok = *ok && sf_parse_int("--seed", value, 1, 2147483647, &flags->seed, err);
        return true;
    }
    return sf_model_flag(args, &flags->model, ok, err) ||
           sf_bake_flag(args, "--bake-size", &flags->bake, ok, err);
}

bool sf_generate_flags_check(const char *command, const sf_generate_flags *flags, sf_error *err)
{
    sf_mesh_load_desc no_model = {0};
    sf_mesh_bake_desc no_bake = {0};
    if (!flags->model.path && (memcmp(&flags->model, &no_model, sizeof no_model) != 0 ||
                               memcmp(&flags->bake, &no_bake, sizeof no_bake) != 0))
        return sf_error_set(err, "%s: the model and bake flags (--subdivide, --no-fit, "
                            "--unit-mm, --bake-size, --ao-*, --thickness-max) need --model M",
                            command);
    return true;
}

bool sf_render_options_parse(sf_args *args, render_options *o, sf_error *err)
{
    sf_scene *scene = &o->scene;
    const char *value = NULL;
    bool ok = true;
    for (size_t i = 0; i < COUNT(number_flags); i++)
        if (sf_args_flag(args, number_flags[i].flag, &value, &ok, err))
            return ok && sf_parse_float(number_flags[i].flag, value, number_flags[i].range,
                                        (float *)((char *)o + number_flags[i].offset), err);
    for (size_t i = 0; i < COUNT(vector_flags); i++)
        if (sf_args_flag(args, vector_flags[i].flag, &value, &ok, err))
            return ok && sf_parse_vector3(vector_flags[i].flag, value, vector_flags[i].range,
                                          (float *)((char *)o + vector_flags[i].offset), err);
    for (size_t i = 0; i < COUNT(off_flags); i++)
        if (sf_args_flag(args, off_flags[i].flag, NULL, &ok, err))
            return *(bool *)((char *)o + off_flags[i].offset) = false, true;
    for (size_t i = 0; i < COUNT(map_flags); i++)
        if (sf_args_flag(args, map_flags[i].flag, &value, &ok, err))
            return o->maps[map_flags[i].channel] = value, ok;
    static const char *const ssao_flags[] = {"--ssao-samples", "--ssao-radii", "--ssao-weights"};
    for (size_t i = 0; i < COUNT(ssao_flags); i++)
        if (sf_args_flag(args, ssao_flags[i], &value, &ok, err))
            return ok && parse_ssao(ssao_flags[i], value, o->settings.ssao, err);

    if (sf_bake_flag(args, "--bake-size", &o->bake, &ok, err))
        return ok;
    if (sf_args_flag(args, "--preset", &value, &ok, err)) {
        /* Loaded now so that its skin parameters land where the flag
         * stands: flags after it override them, as after --scene. */
        sf_preset *preset = ok ? sf_preset_load(value, err) : NULL;
        if (!preset)
            return false;
        sf_render_options_take_preset(o, preset);
        return true;
    }
    if (sf_args_flag(args, "--preset-parameter", &value, &ok, err)) {
        char name[64];
        float number;
        char tail;
        if (ok && (!value || sscanf(value, "%63[^=]=%f%c", name, &number, &tail) != 2))
            return sf_error_set(err, "--preset-parameter: expected NAME=NUMBER, got '%s'", value);
        if (ok && !o->preset)
            return sf_error_set(err, "--preset-parameter %s: give --preset FILE first", value);
        return ok && sf_preset_set_parameter(o->preset, name, number, err);
    }
    if (sf_args_flag(args, "--texture-size", &value, &ok, err))
        return ok && sf_parse_int("--texture-size", value, SF_MIN_TEXTURE_SIZE,
                                  SF_MAX_TEXTURE_SIZE, &o->texture_size, err);
    if (sf_args_flag(args, "--scene", &value, &ok, err))
        return ok && sf_scene_load_file(value, scene, &o->settings, err);
    if (sf_args_flag(args, "--model", &value, &ok, err))
        return ok && copy_path("--model", value, scene->model, sizeof scene->model, err);
    if (sf_args_flag(args, "--env", &value, &ok, err))
        return ok && copy_path("--env", value, scene->environment_file,
                               sizeof scene->environment_file, err);
    if (sf_args_flag(args, "--subdivide", &value, &ok, err))
        return ok && sf_parse_int("--subdivide", value, 0, SF_MAX_SUBDIVIDE, &scene->subdivide,
                                  err);
    if (sf_args_flag(args, "--no-fit", NULL, &ok, err))
        return scene->fit = 0, true;
    if (sf_args_flag(args, "--camera-up", &value, &ok, err))
        return ok && parse_direction("--camera-up", value, scene->camera.up, err);
    if (sf_args_flag(args, "--light", &value, &ok, err)) {
        if (ok && !o->lights_from_flags)
            scene->light_count = 0;
        o->lights_from_flags = true;
        return ok && parse_light(value, scene, err);
    }
    if (sf_args_flag(args, "--no-lights", NULL, &ok, err))
        return scene->light_count = 0, true;
    if (sf_args_flag(args, "--size", &value, &ok, err))
        return ok && parse_size(value, scene, err);
    if (sf_args_flag(args, "--albedo", &value, &ok, err))
        return o->has_albedo = true,
               ok && sf_parse_vector3("--albedo", value, &sf_scene_non_negative, o->albedo, err);
    if (sf_args_flag(args, "--lightmap-size", &value, &ok, err))
        return ok && sf_parse_int("--lightmap-size", value, SF_MIN_LIGHTMAP_SIZE,
                                  SF_MAX_LIGHTMAP_SIZE, &o->settings.lightmap_size, err);
    if (sf_args_flag(args, "--view", &value, &ok, err)) {
        if (ok && !sf_render_view_from_name(value, &o->settings.view))
            return sf_error_set(err, "--view '%s': expected one of final, texture-position, "
                                "texture-normal, lightmap, lightmap-blurred, depth, normal, "
                                "albedo, ssao-high, ssao-medium, ssao-low, ssao, gtao, sss, "
                                "specular, reflection", value);
        return ok;
    }
    if (sf_args_flag(args, "--shading", &value, &ok, err)) {
        sf_shading shading;
        if (ok && !sf_shading_from_name(value, &shading))
            return sf_error_set(err, "--shading '%s': expected skin or thesis", value);
        if (ok)
            sf_render_settings_set_shading(&o->settings, shading);
        return ok;
    }
    if (sf_args_flag(args, "--ao", &value, &ok, err)) {
        /* renderer.ao's choices, refused in the scene reader's words. */
        if (ok && !sf_ao_mode_from_name(value, &o->settings.ao)) {
            char what[256];
            sf_json_choices_describe(sf_ao_mode_names, what, sizeof what);
            return sf_error_set(err, "--ao: expected %s; got '%s'", what, value);
        }
        return ok;
    }
    if (sf_args_flag(args, "--timings", NULL, &ok, err))
        return o->timings = true, true;
    if (sf_args_flag(args, "--out", &value, &ok, err))
        return o->out = value, ok;
    if (sf_args_flag(args, "--display", &value, &ok, err))
        return o->display = value, ok;
    if (sf_args_flag(args, "--display-view", &value, &ok, err))
        return o->display_view = value, ok;
    if (sf_args_flag(args, "--gl", &value, &ok, err))
        return o->gl = value, ok && sf_gl_preference_check(value, err);
    return sf_error_set(err, "%s: unknown option '%s' (see skinforge %s --help)", args->command,
                        args->argv[args->next], args->command);
}

sf_session_desc sf_render_options_session(const render_options *o)
{
    sf_session_desc desc = {
        .scene = &o->scene, .settings = &o->settings,
        .context = {.preference = o->gl},
        .display = o->display, .view = o->display_view,
        .albedo = o->has_albedo ? o->albedo : NULL,
        .preset = o->preset, .texture_size = o->texture_size, .bake = o->bake,
    };
    memcpy(desc.maps, o->maps, sizeof desc.maps);
    return desc;
}

void sf_render_options_defaults(render_options *o)
{
    memset(o, 0, sizeof *o);
    sf_scene_defaults(&o->scene);
    o->settings = sf_render_settings_defaults();
}

void sf_render_options_take_preset(render_options *o, sf_preset *preset)
{
    sf_preset_free(o->preset);
    o->preset = preset;
    sf_texture_set skin;
    sf_texture_set_defaults(&skin);
    sf_preset_skin(preset, &skin);
    sf_render_settings_apply_texture_set(&o->settings, &skin);
}

void sf_render_options_free(render_options *o)
{
    sf_preset_free(o->preset);
    o->preset = NULL;
}

bool sf_render_options_take_default_skin(render_options *o, int argc, char **argv,
                                         sf_error *err)
{
    const char *model = "creature";
    for (int i = 0; i < argc; i++) {
        bool gives_skin = strcmp(argv[i], "--preset") == 0 || strcmp(argv[i], "--albedo") == 0;
        for (size_t m = 0; m < COUNT(map_flags); m++)
            gives_skin |= strcmp(argv[i], map_flags[m].flag) == 0;
        if (gives_skin)
            return true;
        if (strcmp(argv[i], "--model") == 0 && i + 1 < argc)
            model = argv[i + 1];
    }
    sf_preset *skin = sf_preset_load_builtin(sf_mesh_is_builtin_name(model) ? "octopus" : "human",
                                             err);
    if (!skin)
        return false;
    sf_render_options_take_preset(o, skin);
    o->texture_size = DEFAULT_SKIN_TEXTURE_SIZE;
    return true;
}

bool sf_render_options_check(const render_options *o, const char *command, sf_error *err)
{
    const char *problem = sf_scene_camera_problem(&o->scene.camera);
    if (problem)
        return sf_error_set(err, "%s: camera: %s", command, problem);
    float translucency = o->settings.skin.translucency;
    const sf_json_range *range = sf_scene_translucency(&o->settings);
    if (!sf_json_range_contains(range, translucency)) {
        char what[128];
        sf_json_range_describe("a number", range, what, sizeof what);
        return sf_error_set(err, "%s: translucency: expected %s in %s mode, got %g", command,
                            what, sf_shading_name(o->settings.shading), translucency);
    }
    /* texture_size is only set by the flag where no default skin is made. */
    if (o->texture_size && !o->preset && !o->own_presets)
        return sf_error_set(err, "%s: --texture-size: nothing is generated (the maps and "
                            "--albedo given replace the default skin; give --preset FILE)",
                            command);
    return true;
}

int sf_render_options_parse_all(int argc, char **argv, const char *command,
                                const char *usage_intro, render_options *o, sf_error *err)
{
    if (!sf_render_options_take_default_skin(o, argc, argv, err))
        return -1;
    sf_args args = {argc, argv, 0, command};
    while (args.next < argc) {
        bool ok = true;
        if (sf_args_flag(&args, "--help", NULL, &ok, err)) {
            fputs(usage_intro, stdout);
            fputs(sf_render_options_usage, stdout);
            return 0;
        }
        if (!sf_render_options_parse(&args, o, err))
            return -1;
    }
    return sf_render_options_check(o, command, err) ? 1 : -1;
}
