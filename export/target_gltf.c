/* glTF 2.0 (docs/export.md, "glTF"): NAME.glb with the model, its material
 * and textures inside, and view.html to see it in a browser; with
 * --no-mesh the material alone, NAME.gltf with its PNGs beside it. The
 * maps are packed here and handed to the glTF writer (sf_gltf.h), which
 * embeds or writes them itself, so the descriptor lists them as embedded,
 * not as files. */
#include "sf_export.h"
#include "sf_export_sidecar.h"
#include "sf_gltf.h"

#include <stdio.h>

/* What glTF's material reads (glTF, "Materials"): base colour (sRGB), ORM (R
 * occlusion, G roughness, B metallic: occlusionTexture and
 * metallicRoughnessTexture share it), the normal (OpenGL, glTF's), the
 * thickness (KHR_materials_volume's G, a grey image). */
enum { BASE_COLOR, ORM, NORMAL, THICKNESS, MAP_COUNT };
static const sf_export_file maps[MAP_COUNT + 1] = { /* and the descriptor's end */
    [BASE_COLOR] = {"base_color", {SF_EXPORT_BASE_COLOR}, SF_EXPORT_SRGB, 8, NULL},
    [ORM] = {"orm", {SF_EXPORT_AO, SF_EXPORT_ROUGHNESS, SF_EXPORT_METALLIC}, SF_EXPORT_DATA, 8,
             NULL},
    [NORMAL] = {"normal", {SF_EXPORT_NORMAL}, SF_EXPORT_DATA, 8, NULL},
    [THICKNESS] = {"thickness", {SF_EXPORT_THICKNESS}, SF_EXPORT_DATA, 8, NULL},
};

static bool write_gltf(sf_export_context *context, const sf_export_target *target,
                       sf_file_set *files, sf_error *err)
{
    const sf_export_material *m = sf_export_material_of(context);
    /* Without a model's bake the thickness map is 1 everywhere: the
     * volume's factor says as much alone. */
    int count = sf_export_bakes(context) ? MAP_COUNT : THICKNESS;
    sf_image images[MAP_COUNT] = {{0}};
    bool ok = sf_export_pack(context, maps, count, SF_EXPORT_NORMAL_OPENGL, images, err);
    /* The asset's extras: what sf_export_describe says of every target
     * (its file list is the glTF's own here), the scatter's source and the
     * mean free path the volume's attenuation comes from. */
    json_t *extras = sf_export_describe(context, target);
    json_object_del(extras, "files");
    json_object_set_new(extras, "uv_origin",
                        json_string("top-left, glTF's: v = 1 - skinforge's v (the images are "
                                    "stored top row first either way)"));
    sf_export_add_scatter_source(extras, m);
    json_object_set_new(extras, "mean_free_path_mm", sf_export_json_rgb(m->mean_free_path_mm));
    json_object_set_new(extras, "surface_albedo", sf_export_json_rgb(m->surface_albedo));
    sf_gltf_desc desc = {
        .name = m->name, .mesh = m->no_mesh ? NULL : sf_export_mesh(context),
        .base_colour = &images[BASE_COLOR], .orm = &images[ORM], .normal = &images[NORMAL],
        .thickness = count > THICKNESS ? &images[THICKNESS] : NULL,
        .skin = {.mean_free_path_mm = {m->mean_free_path_mm[0], m->mean_free_path_mm[1],
                                       m->mean_free_path_mm[2]},
                 .ior = m->ior, .thickness_max_mm = m->thickness_max_mm},
        .extras = extras};
    ok = ok && sf_gltf_add(files, &desc, err);
    char glb[300];
    snprintf(glb, sizeof glb, "%s.glb", m->name);
    ok = ok && (m->no_mesh || sf_gltf_add_viewer(files, glb, NULL, err));
    json_decref(extras);
    return ok;
}

const sf_export_target sf_export_target_gltf = {
    .name = "gltf",
    .summary = "glTF 2.0: a .glb (model, material, skin extensions), view.html",
    .write = write_gltf,
    .embedded = maps,
};
