/* Scenes: the defaults, a full scene file read into exact values, paths
 * resolved against the scene file, and each validation's located message. */
#include "sf_renderer.h"
#include "sf_scene.h"
#include "test_util.h"

#include <math.h>
#include <string.h>
#include <sys/stat.h>

static char tmp[4096]; /* this test's directory */

static double length(const float v[3])
{
    return sqrt((double)v[0] * v[0] + (double)v[1] * v[1] + (double)v[2] * v[2]);
}

static void check_vector(const float v[3], float x, float y, float z)
{
    CHECK_NEAR(v[0], x, 1e-6);
    CHECK_NEAR(v[1], y, 1e-6);
    CHECK_NEAR(v[2], z, 1e-6);
}

static void check_string(const char *got, const char *expected)
{
    CHECK_MSG(got && strcmp(got, expected) == 0, "\n  got      '%s'\n  expected '%s'",
              got ? got : "(null)", expected);
}

/* Writes text to NAME (relative to the test's directory); returns its path. */
static const char *write_scene(const char *name, const char *text)
{
    static char path[4200];
    snprintf(path, sizeof path, "%s/%s", tmp, name);
    CHECK(sf_test_write_file(path, text));
    return path;
}

/* Loads text over the defaults; it must fail with "PATH:" + `message`. */
static void check_error(const char *text, const char *message)
{
    const char *path = write_scene("bad.json", text);
    char expected[4400];
    sf_scene scene;
    sf_error err = {0};
    sf_scene_defaults(&scene);
    snprintf(expected, sizeof expected, "%s:%s", path, message);
    CHECK_MSG(!sf_scene_load_file(path, &scene, NULL, &err), "accepted: %s", text);
    check_string(err.message, expected);
}

/* A scene of `count` directional lights, one a line from line 2. */
static void lights_text(int count, char *out, size_t size)
{
    snprintf(out, size, "{\"lights\": [\n");
    for (int i = 0; i < count; i++)
        snprintf(out + strlen(out), size - strlen(out),
                 "  {\"type\": \"directional\", \"direction\": [0, -1, 0]}%s\n",
                 i + 1 < count ? "," : "");
    snprintf(out + strlen(out), size - strlen(out), "]}\n");
}

static void test_defaults(void)
{
    sf_scene scene;
    sf_scene_defaults(&scene);
    check_string(scene.model, "creature");
    CHECK(scene.fit == 1 && scene.subdivide == 0);
    check_string(scene.environment_file, "");
    CHECK(scene.environment_intensity == 1 && scene.environment_rotation_degrees == 0);
    check_vector(scene.camera.position, 0, 0.15f, 3.9f);
    check_vector(scene.camera.target, 0, 0, 0);
    check_vector(scene.camera.up, 0, 1, 0);
    CHECK(scene.camera.fov_y_degrees == 30);
    CHECK(scene.width == 1280 && scene.height == 720);
    CHECK(scene.light_count == 3);
    for (int i = 0; i < scene.light_count; i++) {
        CHECK(scene.lights[i].type == SF_LIGHT_DIRECTIONAL);
        CHECK_NEAR(length(scene.lights[i].direction), 1, 1e-6);
    }
    /* Directions are the way the light travels: the key comes from the
     * upper right front, the fill from the left, the rim from behind and
     * above; the key is the brightest, the fill the dimmest. */
    const float *key = scene.lights[0].direction;
    const float *fill = scene.lights[1].direction;
    const float *rim = scene.lights[2].direction;
    CHECK(key[0] < 0 && key[1] < 0 && key[2] < 0);
    CHECK(fill[0] > 0);
    CHECK(rim[1] < 0 && rim[2] > 0);
    CHECK(scene.lights[0].intensity > scene.lights[2].intensity &&
          scene.lights[2].intensity > scene.lights[1].intensity);
    CHECK(scene.lights[0].colour[0] > scene.lights[0].colour[2]); /* warm */
    CHECK(scene.lights[1].colour[2] > scene.lights[1].colour[0]); /* cool */
}

static void test_full_scene(void)
{
    const char *path = write_scene(
        "full.json",
        "{\n"
        "  \"camera\": {\"position\": [1, 2, 3], \"target\": [0, 0.5, 0], \"up\": [0, 2, 0],\n"
        "             \"fov_degrees\": 45},\n"
        "  \"lights\": [\n"
        "    {\"type\": \"directional\", \"direction\": [0, 0, -2], \"colour\": [1, 0.5, 0.25],\n"
        "     \"intensity\": 2.5},\n"
        "    {\"type\": \"point\", \"position\": [2, 1, 2], \"intensity\": 8}\n"
        "  ],\n"
        "  \"environment\": {\"file\": \"maps/studio.hdr\", \"intensity\": 0.5,\n"
        "                  \"rotation_degrees\": -90},\n"
        "  \"model\": {\"file\": \"head.glb\", \"fit\": false, \"subdivide\": 2},\n"
        "  \"output\": {\"width\": 640, \"height\": 480}\n"
        "}\n");
    char expected[4400];
    sf_scene scene;
    sf_error err = {0};
    sf_scene_defaults(&scene);
    CHECK_MSG(sf_scene_load_file(path, &scene, NULL, &err), "%s", err.message);
    check_vector(scene.camera.position, 1, 2, 3);
    check_vector(scene.camera.target, 0, 0.5f, 0);
    check_vector(scene.camera.up, 0, 1, 0); /* normalised */
    CHECK(scene.camera.fov_y_degrees == 45);
    CHECK(scene.light_count == 2);
    CHECK(scene.lights[0].type == SF_LIGHT_DIRECTIONAL);
    check_vector(scene.lights[0].direction, 0, 0, -1); /* normalised */
    check_vector(scene.lights[0].colour, 1, 0.5f, 0.25f);
    CHECK(scene.lights[0].intensity == 2.5f);
    CHECK(scene.lights[1].type == SF_LIGHT_POINT);
    check_vector(scene.lights[1].position, 2, 1, 2);
    check_vector(scene.lights[1].colour, 1, 1, 1); /* the default */
    CHECK(scene.lights[1].intensity == 8);
    CHECK(scene.environment_intensity == 0.5f);
    CHECK(scene.environment_rotation_degrees == -90);
    CHECK(scene.fit == 0 && scene.subdivide == 2);
    CHECK(scene.width == 640 && scene.height == 480);
    /* Paths are relative to the scene file. */
    snprintf(expected, sizeof expected, "%s/maps/studio.hdr", tmp);
    check_string(scene.environment_file, expected);
    snprintf(expected, sizeof expected, "%s/head.glb", tmp);
    check_string(scene.model, expected);

    /* A second file overrides only what it names; the first one's paths
     * stay. */
    path = write_scene("partial.json", "{\"camera\": {\"fov_degrees\": 50}}");
    CHECK_MSG(sf_scene_load_file(path, &scene, NULL, &err), "%s", err.message);
    CHECK(scene.camera.fov_y_degrees == 50);
    check_vector(scene.camera.position, 1, 2, 3);
    CHECK(scene.light_count == 2);
    check_string(scene.model, expected);

    /* A failed load leaves the scene as it was. */
    sf_scene before = scene;
    path = write_scene("half.json", "{\"output\": {\"width\": 320, \"height\": 0}}");
    CHECK(!sf_scene_load_file(path, &scene, NULL, &err));
    CHECK(memcmp(&before, &scene, sizeof scene) == 0);
}

static void test_paths(void)
{
    char directory[4200], path[4300], expected[4400];
    sf_scene scene;
    sf_error err = {0};
    snprintf(directory, sizeof directory, "%s/scenes", tmp);
    CHECK(mkdir(directory, 0755) == 0);

    /* A built-in model's name is no path; an absolute path stays. */
    snprintf(path, sizeof path, "%s/builtin.json", directory);
    CHECK(sf_test_write_file(path, "{\"model\": {\"file\": \"sphere\"},\n"
                                   " \"environment\": {\"file\": \"/maps/sky.exr\"}}"));
    sf_scene_defaults(&scene);
    CHECK_MSG(sf_scene_load_file(path, &scene, NULL, &err), "%s", err.message);
    check_string(scene.model, "sphere");
    check_string(scene.environment_file, "/maps/sky.exr");

    /* Relative to the scene file's directory, wherever the program runs;
     * null brings back the procedural studio. */
    snprintf(path, sizeof path, "%s/relative.json", directory);
    CHECK(sf_test_write_file(path, "{\"model\": {\"file\": \"../models/head.obj\"},\n"
                                   " \"environment\": {\"file\": null}}"));
    CHECK_MSG(sf_scene_load_file(path, &scene, NULL, &err), "%s", err.message);
    snprintf(expected, sizeof expected, "%s/../models/head.obj", directory);
    check_string(scene.model, expected);
    check_string(scene.environment_file, "");
}

static void test_lights_replaced(void)
{
    sf_scene scene;
    sf_error err = {0};
    const char *path = write_scene(
        "one_light.json", "{\"lights\": [{\"type\": \"point\", \"position\": [0, 2, 0]}]}");
    sf_scene_defaults(&scene);
    CHECK_MSG(sf_scene_load_file(path, &scene, NULL, &err), "%s", err.message);
    CHECK(scene.light_count == 1);
    CHECK(scene.lights[0].type == SF_LIGHT_POINT);
    check_vector(scene.lights[0].position, 0, 2, 0);
    check_vector(scene.lights[0].colour, 1, 1, 1);
    CHECK(scene.lights[0].intensity == 1);

    path = write_scene("no_lights.json", "{\"lights\": []}");
    CHECK_MSG(sf_scene_load_file(path, &scene, NULL, &err), "%s", err.message);
    CHECK(scene.light_count == 0);

    /* Eight lights are the most; a ninth is reported where it starts. */
    char text[2048];
    lights_text(8, text, sizeof text);
    path = write_scene("eight.json", text);
    CHECK_MSG(sf_scene_load_file(path, &scene, NULL, &err), "%s", err.message);
    CHECK(scene.light_count == 8);
    lights_text(9, text, sizeof text);
    check_error(text, "10:3: lights[8]: too many lights (at most 8)");
}

static void test_errors(void)
{
    static const struct {
        const char *text;
        const char *message; /* after "PATH:" */
    } cases[] = {
        /* the document */
        {"{\"camera\": {\"fov_degrees\": 30,}}",
         "1:31: string or '}' expected near '}'"},
        {"{\"camera\": {}, \"camera\": {}}",
         "1:23: duplicate object key near '\"camera\"'"},
        {"[1]", "1:1: expected an object, got an array of 1 value"},
        {"{\"camra\": {}}",
         "1:2: unknown key 'camra' (expected one of: camera, lights, environment, "
         "model, output, skin, ssao, effects, renderer)"},
        /* camera */
        {"{\"camera\": 5}", "1:12: camera: expected an object, got 5"},
        {"{\"camera\": {\"fov\": 30}}",
         "1:13: camera: unknown key 'fov' (expected one of: position, target, up, "
         "fov_degrees)"},
        {"{\"camera\": {\"fov_degrees\": 0}}",
         "1:28: camera.fov_degrees: expected a number in (0, 180), got 0"},
        {"{\"camera\": {\"fov_degrees\": 180}}",
         "1:28: camera.fov_degrees: expected a number in (0, 180), got 180"},
        {"{\"camera\": {\"fov_degrees\": \"wide\"}}",
         "1:28: camera.fov_degrees: expected a number in (0, 180), got \"wide\""},
        {"{\"camera\": {\"position\": [0, 0]}}",
         "1:25: camera.position: expected an array of 3 numbers, got an array of 2 values"},
        {"{\"camera\": {\"position\": [0, 0, 0, 1]}}",
         "1:25: camera.position: expected an array of 3 numbers, got an array of 4 values"},
        {"{\"camera\": {\"target\": [0, \"x\", 0]}}",
         "1:27: camera.target[1]: expected a number, got \"x\""},
        {"{\"camera\": {\"up\": [0, 0, 0]}}",
         "1:19: camera.up: expected a non-zero vector"},
        {"{\"camera\": {\"position\": [1, 2, 3], \"target\": [1, 2, 3]}}",
         "1:12: camera: position and target are the same point"},
        {"{\"camera\": {\"position\": [0, 5, 0]}}",
         "1:12: camera: up is parallel to the view direction"},
        /* lights */
        {"{\"lights\": {}}", "1:12: lights: expected an array, got an object"},
        {"{\"lights\": [5]}", "1:13: lights[0]: expected an object, got 5"},
        {"{\"lights\": [\n"
         "  {\"type\": \"directional\", \"direction\": [0, -1, 0]},\n"
         "  {\"type\": \"point\", \"position\": [1, 1, 1], \"colr\": [1, 1, 1]}\n"
         "]}",
         "3:44: lights[1]: unknown key 'colr' (expected one of: type, direction, "
         "position, colour, intensity, irradiance)"},
        {"{\"lights\": [{\"direction\": [0, -1, 0]}]}",
         "1:13: lights[0]: missing key 'type'"},
        {"{\"lights\": [{\"type\": \"spot\"}]}",
         "1:22: lights[0].type: expected one of: directional, point; got \"spot\""},
        {"{\"lights\": [{\"type\": 1}]}",
         "1:22: lights[0].type: expected a string, got 1"},
        {"{\"lights\": [{\"type\": \"directional\"}]}",
         "1:13: lights[0]: missing key 'direction'"},
        {"{\"lights\": [{\"type\": \"point\"}]}",
         "1:13: lights[0]: missing key 'position'"},
        {"{\"lights\": [{\"type\": \"point\", \"direction\": [0, -1, 0]}]}",
         "1:44: lights[0].direction: a point light has no direction"},
        {"{\"lights\": [{\"type\": \"directional\", \"direction\": [0, 0, 0]}]}",
         "1:50: lights[0].direction: expected a non-zero vector"},
        {"{\"lights\": [\n"
         "  {\"type\": \"point\", \"position\": [0, 1, 0], \"intensity\": -1}\n"
         "]}",
         "2:57: lights[0].intensity: expected a number >= 0, got -1"},
        {"{\"lights\": [\n"
         "  {\"type\": \"point\", \"position\": [0, 1, 0], \"colour\": [1, -0.5, 1]}\n"
         "]}",
         "2:58: lights[0].colour[1]: expected a number >= 0, got -0.5"},
        /* environment */
        {"{\"environment\": {\"intensity\": -1}}",
         "1:31: environment.intensity: expected a number >= 0, got -1"},
        {"{\"environment\": {\"file\": 5}}",
         "1:26: environment.file: expected a string, got 5"},
        {"{\"environment\": {\"rotation\": 90}}",
         "1:18: environment: unknown key 'rotation' (expected one of: file, "
         "intensity, rotation_degrees)"},
        /* model */
        {"{\"model\": {\"subdivide\": 5}}",
         "1:25: model.subdivide: expected an integer in [0, 4], got 5"},
        {"{\"model\": {\"fit\": \"yes\"}}",
         "1:19: model.fit: expected true or false, got \"yes\""},
        {"{\"model\": {\"file\": [\"head.glb\"]}}",
         "1:20: model.file: expected a string, got an array of 1 value"},
        /* output */
        {"{\"output\": {\"width\": 0}}",
         "1:22: output.width: expected an integer in [1, 16384], got 0"},
        {"{\"output\": {\"height\": 20000}}",
         "1:23: output.height: expected an integer in [1, 16384], got 20000"},
        {"{\"output\": {\"width\": 12.5}}",
         "1:22: output.width: expected an integer in [1, 16384], got 12.5"},
        {"{\"output\": {\"size\": [1, 2]}}",
         "1:13: output: unknown key 'size' (expected one of: width, height)"},
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++)
        check_error(cases[i].text, cases[i].message);
}

static void test_missing_file(void)
{
    char path[4200], expected[4400];
    sf_scene scene;
    sf_error err = {0};
    snprintf(path, sizeof path, "%s/nowhere.json", tmp);
    snprintf(expected, sizeof expected, "%s: cannot open: No such file or directory", path);
    sf_scene_defaults(&scene);
    CHECK(!sf_scene_load_file(path, &scene, NULL, &err));
    check_string(err.message, expected);
}

/* The renderer's sections: every parameter is a key of the scene file. */
static void test_render_settings(void)
{
    const char *path = write_scene(
        "skin.json",
        "{\"skin\": {\"bumpiness\": 0.75, \"reflectivity\": 0.35, \"translucency\": 13,\n"
        "          \"ambient\": 0.5, \"diffuse\": 0.9, \"specular\": 0.2,\n"
        "          \"specular_exponent\": 60},\n"
        " \"ssao\": {\"samples\": [4, 16, 64], \"radii\": [12, 60, 200], \"weights\": [1, 2, 3]},\n"
        " \"effects\": {\"ssao\": false, \"specular\": false},\n"
        " \"renderer\": {\"lightmap_size\": 1024, \"exposure\": -0.5, \"view\": \"lightmap-blurred\"}}");
    sf_scene scene;
    sf_scene_defaults(&scene);
    sf_render_settings settings = sf_render_settings_defaults();
    sf_error err = {0};
    CHECK_MSG(sf_scene_load_file(path, &scene, &settings, &err), "%s", err.message);
    CHECK(settings.skin.bumpiness == 0.75f && settings.skin.reflectivity == 0.35f);
    CHECK(settings.skin.translucency == 13 && settings.skin.ambient == 0.5f);
    CHECK(settings.skin.diffuse == 0.9f && settings.skin.specular == 0.2f);
    CHECK(settings.skin.specular_exponent == 60);
    CHECK(settings.ssao[0].samples == 4 && settings.ssao[2].samples == 64);
    CHECK(settings.ssao[2].radius_pixels == 200 && settings.ssao[1].weight == 2);
    CHECK(!settings.effects.ssao && !settings.effects.specular && settings.effects.bump);
    CHECK(settings.lightmap_size == 1024 && settings.exposure == -0.5f);
    CHECK(settings.view == SF_VIEW_LIGHTMAP_BLURRED);

    path = write_scene("bad_skin.json", "{\"skin\": {\"translucency\": 300}}");
    sf_render_settings before = settings;
    CHECK(!sf_scene_load_file(path, &scene, &settings, &err));
    char expected[4400];
    snprintf(expected, sizeof expected,
             "%s:1:27: skin.translucency: expected a number in [0, 16], got 300", path);
    check_string(err.message, expected);
    CHECK(memcmp(&before, &settings, sizeof settings) == 0);
    /* The bound is the mode's, whichever key the file writes first. */
    path = write_scene("bad_thesis.json",
                       "{\"renderer\": {\"shading\": \"thesis\"}, \"skin\": {\"translucency\": 300}}");
    CHECK(!sf_scene_load_file(path, &scene, &settings, &err));
    snprintf(expected, sizeof expected,
             "%s:1:62: skin.translucency: expected a number in [0, 129], got 300", path);
    check_string(err.message, expected);
    path = write_scene("thesis.json",
                       "{\"skin\": {\"translucency\": 100}, \"renderer\": {\"shading\": \"thesis\"}}");
    CHECK_MSG(sf_scene_load_file(path, &scene, &settings, &err), "%s", err.message);
    CHECK(settings.skin.translucency == 100);
    path = write_scene("bad_view.json", "{\"renderer\": {\"view\": \"lightmap-sharp\"}}");
    CHECK(!sf_scene_load_file(path, &scene, &settings, &err));
    CHECK_MSG(strstr(err.message, ":1:23: renderer.view: expected one of: final, "), "%s",
              err.message);
}

int main(void)
{
    snprintf(tmp, sizeof tmp, "%s", sf_test_tmpdir("scene"));
    test_defaults();
    test_full_scene();
    test_paths();
    test_lights_replaced();
    test_errors();
    test_missing_file();
    test_render_settings();
    return sf_test_finish("test_scene");
}
