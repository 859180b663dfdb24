/* sf_gltf: a skin material, with or without its model, as glTF 2.0
 * (docs/export.md, "glTF").
 *
 * With a mesh: one binary `NAME.glb` holding the mesh (positions in metres
 * at the model's real size, normals, tangents, UVs, indices), the material
 * and its textures as PNG buffer views. Without: a material-only
 * `NAME.gltf` with its textures as PNG files beside it. The material is
 * glTF's metallic-roughness PBR with the subsurface data carried by
 * KHR_materials_diffuse_transmission, KHR_materials_volume,
 * KHR_materials_ior and KHR_materials_specular.
 *
 * The files are added to a file set (sf_file_set.h) that the caller
 * commits, so an export of several targets appears whole or not at all. */
#ifndef SF_GLTF_H
#define SF_GLTF_H

#include "sf_error.h"
#include "sf_file_set.h"
#include "sf_image.h"
#include "sf_mesh.h"

#include <jansson.h>

#ifdef __cplusplus
extern "C" {
#endif

/* The subsurface values of a skin (sf_export_material's). */
typedef struct sf_gltf_skin {
    float mean_free_path_mm[3]; /* per R, G, B, in mm of the model's real size: the
                                 * profile as Burley's normalized diffusion
                                 * (docs/export.md, "Subsurface values") */
    float ior;
    float thickness_max_mm;     /* thickness 1 in the thickness map; without a
                                 * map, the uniform thickness under the surface */
} sf_gltf_skin;

/* The maps, rows top-down as image files are, every one the same size.
 * Written as 8-bit PNG: a browser's WebGL decodes PNGs to 8 bits anyway. */
typedef struct sf_gltf_desc {
    const char *name;            /* file stem and material name ("skin") */
    const sf_mesh *mesh;         /* NULL: material only (.gltf) */
    const sf_image *base_colour; /* RGB, sRGB-encoded (0..1) */
    const sf_image *orm;         /* RGB, linear: occlusion, roughness, metallic */
    const sf_image *normal;      /* RGB, n * 0.5 + 0.5, OpenGL (+Y up), as glTF's */
    const sf_image *thickness;   /* 1 channel, linear, thickness / thickness_max_mm;
                                  * NULL: uniformly thick */
    sf_gltf_skin skin;
    json_t *extras;              /* asset.extras (borrowed, may be NULL): where the
                                  * export and its scatter came from */
} sf_gltf_desc;

/* Adds NAME.glb (a mesh given) or NAME.gltf and its PNGs to `files`.
 * Refuses maps that are missing, of different sizes or channel counts,
 * and a mesh that sf_mesh_check refuses; nothing is added then. */
bool sf_gltf_add(sf_file_set *files, const sf_gltf_desc *desc, sf_error *err);

/* The viewer page beside a .glb (docs/export.md, "glTF"): view.html, a
 * three.js page showing `glb` with MeshPhysicalMaterial's transmission and
 * thickness in the studio environment (environment.hdr, the one skinforge
 * renders in), and the three.js module files it imports, copied from
 * `three` (an npm three package's folder; NULL = sf_gltf_three_folder's),
 * so it needs no network. */
bool sf_gltf_add_viewer(sf_file_set *files, const char *glb, const char *three,
                        sf_error *err);

/* Where the viewer's three.js comes from, into out: $SKINFORGE_THREE_DIR
 * alone where it is set; else an installed tree's share/skinforge/three
 * (beside the lib/ holding the library), then the one
 * scripts/install-deps.sh installs (scripts/export/node_modules/three in
 * the source tree skinforge was built from). The first holding every file
 * the page imports; false, naming the folders tried, when none does. */
bool sf_gltf_three_folder(char *out, size_t out_size, sf_error *err);

#ifdef __cplusplus
}
#endif
#endif
