/* The glTF target (export/target_gltf.c, export/sf_gltf.h) through
 * `skinforge export --target gltf`, against the Khronos glTF Validator:
 * every shipped preset (each presets/NAME.json at 256 texels, on the
 * creature with its thickness baked) as a .glb, and one as a
 * material-only .gltf (--no-mesh) with its PNGs, each with 0 errors and 0
 * warnings (scripts/export/validate_gltf.mjs: npm gltf-validator on
 * Debian's nodejs; skipped, saying so, where scripts/install-deps.sh has
 * not installed it). Also what the files hold (the extensions, the
 * volume's attenuation from the mean free path, the scatter radius, and a
 * preset without one getting it derived, saying so; the IOR, one ORM image
 * for occlusion and metallic-roughness, positions in metres), and bad input:
 * --no-mesh without the gltf target, three.js missing, maps the writer
 * cannot take; each refused in one line with nothing written; a model's
 * name the page holds only percent-encoded.
 *
 * With --view, the browser (test_export_gltf_view): the octopus's
 * view.html in Debian's headless chromium. */
#include "sf_file.h"
#include "sf_gltf.h"
#include "test_util.h"

#include <dirent.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

/* The export's flags shared by every run: small maps, the creature's
 * thickness baked small (the writer, not the bake, is under test). */
#define EXPORT_FLAGS "--target gltf --size 256 --model creature --bake-size 64 --ao-rays 4"

/* Runs skinforge export with arguments; true when it exits 0. */
static bool export_cli(const char *arguments)
{
    char command[8192], out[8192];
    snprintf(command, sizeof command, "export %s", arguments);
    int status = sf_test_run_cli(command, out, sizeof out);
    CHECK_MSG(status == 0, "skinforge %s: exit %d: %s", command, status, out);
    return status == 0;
}

/* The octopus preset exported with more flags into tmp/out. */
static bool export_octopus(const char *tmp, const char *flags, const char *out)
{
    char arguments[8192];
    snprintf(arguments, sizeof arguments,
             "'%s/presets/octopus.json' " EXPORT_FLAGS " %s --out '%s/%s'", SKINFORGE_SOURCE_DIR,
             flags, tmp, out);
    return export_cli(arguments);
}

static double number_at(json_t *array, size_t i)
{
    return json_number_value(json_array_get(array, i));
}

/* The .glb's JSON chunk, parsed. */
static json_t *glb_json(const char *path)
{
    FILE *file = fopen(path, "rb");
    uint32_t header[5] = {0};
    char *text = NULL;
    json_t *root = NULL;
    if (file && fread(header, sizeof header, 1, file) == 1 && header[0] == 0x46546C67 &&
        header[4] == 0x4E4F534A && (text = calloc(1, header[3] + 1)) &&
        fread(text, header[3], 1, file) == 1)
        root = json_loads(text, 0, NULL);
    if (file)
        fclose(file);
    free(text);
    CHECK_MSG(root, "%s: no GLB JSON chunk", path);
    return root;
}

/* What the .glb says, against the preset it came from and the model. */
static void check_document(const char *path, const char *preset_path, const sf_mesh *mesh)
{
    json_t *root = glb_json(path);
    json_t *preset = json_load_file(preset_path, 0, NULL);
    if (!root || !preset) {
        CHECK_MSG(false, "%s or %s does not read", path, preset_path);
        json_decref(root);
        json_decref(preset);
        return;
    }
    json_t *used = json_object_get(root, "extensionsUsed");
    const char *wanted[] = {"KHR_materials_diffuse_transmission", "KHR_materials_volume",
                            "KHR_materials_ior", "KHR_materials_specular"};
    for (int i = 0; i < 4; i++) {
        bool found = false;
        for (size_t j = 0; j < json_array_size(used); j++)
            found |= strcmp(json_string_value(json_array_get(used, j)), wanted[i]) == 0;
        CHECK_MSG(found, "%s: %s not in extensionsUsed", path, wanted[i]);
    }
    json_t *material = json_array_get(json_object_get(root, "materials"), 0);
    json_t *extensions = json_object_get(material, "extensions");
    json_t *volume = json_object_get(extensions, "KHR_materials_volume");
    json_t *extras = json_object_get(json_object_get(root, "asset"), "extras");
    json_t *radius = json_object_get(extras, "scatter_radius_mm");
    /* The preset's radius times its translucency (1 unless it says). */
    json_t *skin = json_object_get(preset, "skin");
    json_t *translucency = json_object_get(skin, "translucency");
    for (int c = 0; c < 3; c++)
        CHECK_NEAR(number_at(radius, c),
                   number_at(json_object_get(skin, "scatter_radius_mm"), c) *
                       (translucency ? json_number_value(translucency) : 1),
                   1e-5);
    /* Burley's mean free path, made from the radius by sf_export_prepare
     * (docs/export.md, "Subsurface values"). */
    json_t *mfp = json_object_get(extras, "mean_free_path_mm");
    for (int c = 0; c < 3; c++)
        CHECK(number_at(mfp, c) > 0);
    double longest = fmax(number_at(mfp, 0), fmax(number_at(mfp, 1), number_at(mfp, 2)));
    double distance = json_number_value(json_object_get(volume, "attenuationDistance"));
    CHECK_NEAR(distance, longest / 1000, 1e-7);
    /* The extinction per channel is 1 / path: -ln(colour) / distance. */
    for (int c = 0; c < 3; c++)
        CHECK_NEAR(-log(number_at(json_object_get(volume, "attenuationColor"), c)) / distance,
                   1000 / number_at(mfp, c), 1e-2);
    CHECK_NEAR(json_number_value(json_object_get(volume, "thicknessFactor")), 0.2, 1e-7);
    CHECK(json_object_get(volume, "thicknessTexture"));
    json_t *ior = json_object_get(skin, "ior");
    CHECK_NEAR(json_number_value(json_object_get(json_object_get(extensions, "KHR_materials_ior"),
                                                 "ior")),
               ior ? json_number_value(ior) : 1.4, 1e-6);
    /* Occlusion and metallic-roughness read one ORM image. */
    CHECK(json_integer_value(json_object_get(json_object_get(material, "occlusionTexture"),
                                             "index")) ==
          json_integer_value(json_object_get(
              json_object_get(json_object_get(material, "pbrMetallicRoughness"),
                              "metallicRoughnessTexture"),
              "index")));
    /* Positions in metres: the model's real height. */
    json_t *position = json_array_get(json_object_get(root, "accessors"), 0);
    sf_mesh_bounds bounds = sf_mesh_compute_bounds(mesh);
    CHECK_NEAR(number_at(json_object_get(position, "max"), 1) -
                   number_at(json_object_get(position, "min"), 1),
               (bounds.max[1] - bounds.min[1]) * sf_mesh_mm_per_unit(mesh) / 1000, 1e-5);
    json_decref(preset);
    json_decref(root);
}

/* Runs the validator on the files (a shell-quoted list); 0 when every one
 * has no error and no warning. Skips the test where it is not installed. */
static int validate(const char *files)
{
    const char *script = SKINFORGE_SOURCE_DIR "/scripts/export/validate_gltf.mjs";
    if (system("node --version >/dev/null 2>&1") != 0)
        sf_test_skip("no nodejs (scripts/install-deps.sh installs it)");
    if (!sf_test_file_exists(SKINFORGE_SOURCE_DIR
                             "/scripts/export/node_modules/gltf-validator/package.json"))
        sf_test_skip("no gltf-validator in scripts/export/node_modules "
                     "(scripts/install-deps.sh installs it)");
    char command[20000];
    snprintf(command, sizeof command, "node %s %s", script, files);
    int status = system(command);
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

/* Bad input: one line, exit 1, nothing written. Through the command:
 * --no-mesh without the gltf target, three.js's files missing. To the
 * writer itself: maps missing or of the wrong kind, values out of range;
 * nothing is added to the set. */
static void test_refusals(const char *tmp, const sf_mesh *mesh)
{
    char command[8192], out[8192], folder[4096];
    snprintf(folder, sizeof folder, "%s/refused", tmp);
    struct {
        const char *environment, *flags, *words;
    } runs[] = {
        {"", "--target unreal --no-mesh", "--no-mesh is for --target gltf"},
        {"SKINFORGE_THREE_DIR=/nonexistent ", "--target gltf --size 64",
         "view.html: three.js's files are needed"},
    };
    for (int i = 0; i < 2; i++) {
        snprintf(command, sizeof command,
                 "%s'%s' export '%s/presets/octopus.json' %s --out '%s' 2>&1",
                 runs[i].environment, SKINFORGE_EXE, SKINFORGE_SOURCE_DIR, runs[i].flags, folder);
        FILE *pipe = popen(command, "r");
        size_t got = pipe ? fread(out, 1, sizeof out - 1, pipe) : 0;
        out[got] = '\0';
        int status = pipe ? pclose(pipe) : -1;
        CHECK_MSG(WIFEXITED(status) && WEXITSTATUS(status) == 1 &&
                      strstr(out, runs[i].words) && strchr(out, '\n') == out + got - 1,
                  "%s: %s", command, out);
        /* The folder --out names may be made (docs/reliability.md), the
         * target's never. */
        char target[4200];
        snprintf(target, sizeof target, "%s/gltf", folder);
        CHECK_MSG(!sf_test_file_exists(target), "%s: %s written", command, target);
    }
    snprintf(folder, sizeof folder, "%s/refused/writer", tmp);

    sf_image rgb = {0}, two = {0}, grey = {0};
    sf_error err = {0};
    CHECK(sf_image_alloc(&rgb, 4, 4, 3, SF_PIXEL_FLOAT, &err) &&
          sf_image_alloc(&two, 4, 4, 2, SF_PIXEL_FLOAT, &err) &&
          sf_image_alloc(&grey, 4, 4, 1, SF_PIXEL_FLOAT, &err));
    const sf_gltf_desc good = {.name = "skin", .mesh = mesh, .base_colour = &rgb, .orm = &rgb,
                               .normal = &rgb, .thickness = &grey,
                               .skin = {{1, 1, 1}, 1.4f, 200}};
    struct {
        sf_gltf_desc desc;
        const char *words;
    } cases[] = {
        {good, "the orm map is missing"},
        {good, "the normal map has 2 channel(s), expected 3"},
        {good, "mean free path 0 mm"},
        {good, "IOR 0.5, expected >= 1"},
        {good, "thickness 0 mm"},
    };
    cases[0].desc.orm = NULL;
    cases[1].desc.normal = &two;
    cases[2].desc.skin.mean_free_path_mm[1] = 0;
    cases[3].desc.skin.ior = 0.5f;
    cases[4].desc.skin.thickness_max_mm = 0;
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        sf_file_set *files = sf_file_set_begin(folder, &err);
        CHECK_MSG(files && !sf_gltf_add(files, &cases[i].desc, &err) &&
                      strstr(err.message, cases[i].words) && sf_file_set_count(files) == 0,
                  "case %zu: %s", i, err.message);
        sf_file_set_discard(files);
    }
    CHECK(!sf_test_file_exists(folder));
    sf_image_free(&rgb);
    sf_image_free(&two);
    sf_image_free(&grey);
}

/* A model's name the page holds only encoded (a quote, a space, angle
 * brackets): percent-encoded wherever it goes, never as it is. */
static void test_viewer_name(const char *tmp)
{
    char three[4096], folder[4096], path[4200];
    sf_error err = {0};
    if (!sf_gltf_three_folder(three, sizeof three, &err)) {
        printf("note: %s: the page's name not checked\n", err.message);
        return;
    }
    snprintf(folder, sizeof folder, "%s/encoded", tmp);
    sf_file_set *files = sf_file_set_begin(folder, &err);
    bool ok = files && sf_gltf_add_viewer(files, "a'b <c>.glb", NULL, &err);
    if (!ok)
        sf_file_set_discard(files);
    ok = ok && sf_file_set_commit(files, &err);
    CHECK_MSG(ok, "%s", err.message);
    snprintf(path, sizeof path, "%s/view.html", folder);
    char *html = NULL;
    CHECK_MSG(ok && sf_file_read(path, &html, NULL, &err), "%s", err.message);
    CHECK(html && strstr(html, "loadAsync('a%27b%20%3Cc%3E.glb')") && !strstr(html, "a'b"));
    free(html);
}

/* Every shipped preset as a .glb in one run, the octopus also as a .gltf:
 * validated and read. */
static void test_validator(const char *tmp, const sf_mesh *mesh)
{
    char arguments[8192] = "", files[16384] = "", path[8800], preset_path[4400];
    DIR *presets = opendir(SKINFORGE_SOURCE_DIR "/presets");
    struct dirent *entry;
    char names[16][256];
    int count = 0;
    while (presets && (entry = readdir(presets)) && count < 16) {
        const char *dot = strrchr(entry->d_name, '.');
        if (!dot || strcmp(dot, ".json") != 0 || strcmp(entry->d_name, "schema.json") == 0)
            continue;
        snprintf(names[count], sizeof names[count], "%.*s", (int)(dot - entry->d_name),
                 entry->d_name);
        snprintf(arguments + strlen(arguments), sizeof arguments - strlen(arguments),
                 "'%s/presets/%s' ", SKINFORGE_SOURCE_DIR, entry->d_name);
        count++;
    }
    if (presets)
        closedir(presets);
    CHECK_MSG(count >= 7, "%d shipped presets, expected 7 or more", count);
    /* One batch, every preset at its own seed (--seeds 1: DIR/NAME/seed-1). */
    snprintf(arguments + strlen(arguments), sizeof arguments - strlen(arguments),
             EXPORT_FLAGS " --seeds 1 --out '%s/all'", tmp);
    if (!export_cli(arguments))
        return;
    for (int i = 0; i < count; i++) {
        snprintf(path, sizeof path, "%s/all/%s/seed-1/gltf/%s.glb", tmp, names[i], names[i]);
        snprintf(preset_path, sizeof preset_path, "%s/presets/%s.json", SKINFORGE_SOURCE_DIR,
                 names[i]);
        check_document(path, preset_path, mesh);
        snprintf(files + strlen(files), sizeof files - strlen(files), " '%s'", path);
    }
    if (!export_octopus(tmp, "--no-mesh", "material"))
        return;
    snprintf(path, sizeof path, "%s/material/gltf/octopus.gltf", tmp);
    snprintf(files + strlen(files), sizeof files - strlen(files), " '%s'", path);
    snprintf(path, sizeof path, "%s/material/gltf/view.html", tmp);
    CHECK_MSG(!sf_test_file_exists(path), "--no-mesh wrote %s", path);
    CHECK_MSG(validate(files) == 0, "the glTF Validator found errors or warnings");
}

/* A preset without a physical scatter radius: the octopus without its
 * scatter_radius_mm, translucency 2. The radius is derived, skinforge's
 * 1 mm times 2, and the asset's extras say so. */
static void test_derived_radius(const char *tmp)
{
    char path[4400], arguments[8192];
    json_t *preset = json_load_file(SKINFORGE_SOURCE_DIR "/presets/octopus.json", 0, NULL);
    json_t *skin = json_object_get(preset, "skin");
    json_object_del(skin, "scatter_radius_mm");
    json_object_set_new(skin, "translucency", json_real(2));
    snprintf(path, sizeof path, "%s/derived.json", tmp);
    bool ok = json_dump_file(preset, path, JSON_INDENT(2)) == 0;
    json_decref(preset);
    CHECK_MSG(ok, "%s: cannot write", path);
    snprintf(arguments, sizeof arguments, "'%s' " EXPORT_FLAGS " --out '%s/derived'", path, tmp);
    if (!ok || !export_cli(arguments))
        return;
    snprintf(path, sizeof path, "%s/derived/gltf/octopus.glb", tmp);
    json_t *root = glb_json(path);
    json_t *extras = json_object_get(json_object_get(root, "asset"), "extras");
    const char *source = json_string_value(json_object_get(extras, "scatter_source"));
    CHECK_MSG(source && strstr(source, "derived"), "%s: scatter_source %s", path,
              source ? source : "missing");
    for (int c = 0; c < 3; c++)
        CHECK_NEAR(number_at(json_object_get(extras, "scatter_radius_mm"), c), 2.0, 1e-6);
    json_decref(root);
}

/* An image file as RGB float, 0..1 (display-encoded, as written). */
static bool read_rgb(const char *path, sf_image *out)
{
    sf_error err = {0};
    sf_image file = {0};
    bool ok = sf_image_read(path, &file, &err) && file.channels >= 3 &&
              sf_image_convert(&file, SF_PIXEL_FLOAT, out, &err);
    sf_image_free(&file);
    CHECK_MSG(ok, "%s: %s", path, err.message);
    return ok;
}

/* The hue of an RGB colour, in degrees. */
static double hue(const double rgb[3])
{
    return atan2(sqrt(3.0) * (rgb[1] - rgb[2]), 2 * rgb[0] - rgb[1] - rgb[2]) * 180 / M_PI;
}

/* The browser: the octopus's .glb with its view.html, opened in headless
 * chromium twice (scripts/export/screenshot_view.mjs): the model's white
 * silhouette on black (?mask), and the page as it draws the skin on a flat
 * blue background. Inside the silhouette nearly every pixel is not the
 * background, outside nearly none, and the skin's mean hue is near the
 * base colour map's. */
static void test_view(const char *tmp)
{
    const char *screenshot = SKINFORGE_SOURCE_DIR "/scripts/export/screenshot_view.mjs";
    if (access("/usr/bin/chromium", X_OK) != 0)
        sf_test_skip("no /usr/bin/chromium (scripts/install-deps.sh installs it)");
    if (!sf_test_file_exists(SKINFORGE_SOURCE_DIR
                             "/scripts/export/node_modules/puppeteer-core/package.json"))
        sf_test_skip("no puppeteer-core in scripts/export/node_modules "
                     "(scripts/install-deps.sh installs it)");
    char folder[4096], command[16384], path[4400];
    if (!export_octopus(tmp, "", "octopus") || !export_octopus(tmp, "--no-mesh", "material"))
        return;
    snprintf(folder, sizeof folder, "%s/octopus/gltf", tmp);
    snprintf(command, sizeof command,
             "node '%s' '%s/view.html' 320x240 '%s/mask.png?mask&background=000000' "
             "'%s/skin.png?background=0000ff'",
             screenshot, folder, tmp, tmp);
    CHECK_MSG(system(command) == 0, "%s failed", command);
    sf_image mask = {0}, shot = {0}, base = {0};
    snprintf(path, sizeof path, "%s/mask.png", tmp);
    bool ok = read_rgb(path, &mask);
    snprintf(path, sizeof path, "%s/skin.png", tmp);
    ok = ok && read_rgb(path, &shot);
    snprintf(path, sizeof path, "%s/material/gltf/octopus_base_color.png", tmp);
    ok = ok && read_rgb(path, &base);
    size_t pixels = ok ? (size_t)mask.width * mask.height : 0;
    size_t inside = 0, inside_drawn = 0, outside_drawn = 0;
    double skin_sum[3] = {0}, base_sum[3] = {0};
    for (size_t i = 0; i < pixels; i++) {
        const float *m = (float *)mask.pixels + i * mask.channels;
        const float *s = (float *)shot.pixels + i * shot.channels;
        bool model = m[0] > 0.5f;
        /* Not the background: away from pure blue. */
        bool drawn = fabsf(s[0]) + fabsf(s[1]) + fabsf(s[2] - 1) > 0.1f;
        inside += model;
        inside_drawn += model && drawn;
        outside_drawn += !model && drawn;
        for (int c = 0; model && c < 3; c++)
            skin_sum[c] += s[c];
    }
    for (size_t i = 0; ok && i < (size_t)base.width * base.height; i++)
        for (int c = 0; c < 3; c++)
            base_sum[c] += ((float *)base.pixels)[i * base.channels + c];
    CHECK_MSG(inside > pixels / 20, "the silhouette covers %zu of %zu pixels", inside, pixels);
    /* Antialiased edges differ between the two views by a pixel. */
    CHECK_MSG(inside_drawn >= inside * 97 / 100, "%zu of the silhouette's %zu pixels drawn",
              inside_drawn, inside);
    CHECK_MSG(outside_drawn <= (pixels - inside) / 100, "%zu pixels drawn outside it",
              outside_drawn);
    double difference = fabs(hue(skin_sum) - hue(base_sum));
    difference = fmin(difference, 360 - difference);
    CHECK_MSG(difference < 25, "the skin's hue %.0f, the base colour's %.0f", hue(skin_sum),
              hue(base_sum));
    printf("browser: %zu of %zu silhouette pixels drawn, %zu outside; hue %.0f against the "
           "base colour's %.0f\n",
           inside_drawn, inside, outside_drawn, hue(skin_sum), hue(base_sum));
    sf_image_free(&mask);
    sf_image_free(&shot);
    sf_image_free(&base);
}

int main(int argc, char **argv)
{
    bool view = argc > 1 && strcmp(argv[1], "--view") == 0;
    const char *tmp = sf_test_tmpdir(view ? "export_gltf_view" : "export_gltf");
    if (view) {
        test_view(tmp);
        return sf_test_finish("test_export_gltf --view");
    }
    sf_mesh mesh = {0};
    sf_error err = {0};
    bool ok = sf_mesh_open(&(sf_mesh_load_desc){.path = "creature"}, &mesh, &err);
    CHECK_MSG(ok, "%s", err.message);
    if (ok) {
        test_refusals(tmp, &mesh);
        test_validator(tmp, &mesh);
        test_derived_radius(tmp);
        test_viewer_name(tmp);
    }
    sf_mesh_free(&mesh);
    return sf_test_finish("test_export_gltf");
}
