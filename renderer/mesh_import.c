/* Mesh files through assimp's C API (glTF/GLB, OBJ, FBX, PLY and the rest
 * assimp reads), flattened into one sf_mesh. */
#include "sf_mesh.h"

#include <assimp/cimport.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

/* Triangulate and drop points and lines; bake node transforms into the
 * vertices; normals only where the file has none; assimp's tangent space
 * for bump mapping. No vertex joining: the file's vertices are kept. */
static const unsigned import_flags =
    aiProcess_Triangulate | aiProcess_SortByPType | aiProcess_PreTransformVertices |
    aiProcess_GenSmoothNormals | aiProcess_CalcTangentSpace;

static bool extension_is(const char *path, const char *extension)
{
    const char *dot = strrchr(path, '.');
    return dot && strcasecmp(dot + 1, extension) == 0;
}

/* glTF is metres by specification; FBX records its unit as centimetres per
 * unit ("UnitScaleFactor"); OBJ and PLY carry no unit: metres assumed
 * (docs/models.md). */
static float file_metres_per_unit(const char *path, const struct aiScene *scene)
{
    if (extension_is(path, "fbx") && scene->mMetaData) {
        const struct aiMetadata *meta = scene->mMetaData;
        for (unsigned i = 0; i < meta->mNumProperties; i++) {
            if (strcmp(meta->mKeys[i].data, "UnitScaleFactor") != 0)
                continue;
            if (meta->mValues[i].mType == AI_DOUBLE)
                return (float)(*(double *)meta->mValues[i].mData * 0.01);
            if (meta->mValues[i].mType == AI_FLOAT)
                return *(float *)meta->mValues[i].mData * 0.01f;
        }
    }
    return 1.0f;
}

/* assimp's tangent can be missing or NaN on degenerate UV triangles; keep
 * the frame orthonormal whatever it gives. */
static void set_tangent(sf_vertex *vertex, const struct aiVector3D *tangent,
                        const struct aiVector3D *bitangent)
{
    const float *n = vertex->normal;
    float t[3] = {tangent ? tangent->x : 0, tangent ? tangent->y : 0,
                  tangent ? tangent->z : 0};
    if (!isfinite(t[0]) || !isfinite(t[1]) || !isfinite(t[2]))
        t[0] = t[1] = t[2] = 0;
    float along = t[0] * n[0] + t[1] * n[1] + t[2] * n[2];
    for (int i = 0; i < 3; i++)
        t[i] -= along * n[i];
    float length = sqrtf(t[0] * t[0] + t[1] * t[1] + t[2] * t[2]);
    if (length < 1e-8f) { /* any unit vector orthogonal to n */
        float a[3] = {fabsf(n[0]) < 0.9f ? 1.0f : 0.0f, fabsf(n[0]) < 0.9f ? 0.0f : 1.0f, 0};
        t[0] = a[1] * n[2] - a[2] * n[1];
        t[1] = a[2] * n[0] - a[0] * n[2];
        t[2] = a[0] * n[1] - a[1] * n[0];
        length = sqrtf(t[0] * t[0] + t[1] * t[1] + t[2] * t[2]);
    }
    float cross[3] = {n[1] * t[2] - n[2] * t[1], n[2] * t[0] - n[0] * t[2],
                      n[0] * t[1] - n[1] * t[0]};
    float handedness = 1.0f;
    if (bitangent && cross[0] * bitangent->x + cross[1] * bitangent->y +
                             cross[2] * bitangent->z < 0)
        handedness = -1.0f;
    for (int i = 0; i < 3; i++)
        vertex->tangent[i] = t[i] / length;
    vertex->tangent[3] = handedness;
}

static void copy_mesh(const struct aiMesh *source, sf_vertex *vertices,
                      uint32_t *indices, uint32_t base)
{
    for (unsigned i = 0; i < source->mNumVertices; i++) {
        sf_vertex *vertex = &vertices[i];
        vertex->position[0] = source->mVertices[i].x;
        vertex->position[1] = source->mVertices[i].y;
        vertex->position[2] = source->mVertices[i].z;
        float n[3] = {source->mNormals[i].x, source->mNormals[i].y, source->mNormals[i].z};
        float length = sqrtf(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
        if (!(length > 1e-12f)) { /* NaN or zero: some exporters write these */
            n[0] = n[2] = 0, n[1] = 1;
            length = 1;
        }
        for (int k = 0; k < 3; k++)
            vertex->normal[k] = n[k] / length;
        vertex->uv[0] = source->mTextureCoords[0][i].x;
        vertex->uv[1] = source->mTextureCoords[0][i].y;
        set_tangent(vertex, source->mTangents ? &source->mTangents[i] : NULL,
                    source->mBitangents ? &source->mBitangents[i] : NULL);
    }
    uint32_t written = 0;
    for (unsigned f = 0; f < source->mNumFaces; f++) {
        if (source->mFaces[f].mNumIndices != 3)
            continue;
        for (int k = 0; k < 3; k++)
            indices[written++] = base + source->mFaces[f].mIndices[k];
    }
}

bool sf_mesh_load(const sf_mesh_load_desc *desc, sf_mesh *out, sf_error *err)
{
    memset(out, 0, sizeof *out);
    const char *path = desc->path;
    const struct aiScene *scene = aiImportFile(path, import_flags);
    if (!scene)
        return sf_error_set(err, "%s: cannot load mesh: %s", path, aiGetErrorString());
    uint64_t vertex_count = 0, triangle_count = 0;
    for (unsigned m = 0; m < scene->mNumMeshes; m++) {
        const struct aiMesh *mesh = scene->mMeshes[m];
        if (!(mesh->mPrimitiveTypes & aiPrimitiveType_TRIANGLE))
            continue;
        if (!mesh->mTextureCoords[0]) {
            /* The message uses the mesh's name: write it before releasing. */
            sf_error_set(err, "%s: mesh '%s' has no UV set 0 (texture-space "
                         "rendering needs UVs: unwrap it first)",
                         path, mesh->mName.data);
            aiReleaseImport(scene);
            return false;
        }
        vertex_count += mesh->mNumVertices;
        for (unsigned f = 0; f < mesh->mNumFaces; f++)
            triangle_count += mesh->mFaces[f].mNumIndices == 3;
    }
    if (!triangle_count) {
        aiReleaseImport(scene);
        return sf_error_set(err, "%s: no triangles in the file", path);
    }
    if (vertex_count > UINT32_MAX || triangle_count * 3 > UINT32_MAX) {
        aiReleaseImport(scene);
        return sf_error_set(err, "%s: too large (over 2^32 indices)", path);
    }
    out->vertices = calloc(vertex_count, sizeof *out->vertices);
    out->indices = malloc(triangle_count * 3 * sizeof *out->indices);
    if (!out->vertices || !out->indices) {
        aiReleaseImport(scene);
        sf_mesh_free(out);
        return sf_error_set(err, "%s: out of memory", path);
    }
    uint32_t base = 0, index_base = 0;
    for (unsigned m = 0; m < scene->mNumMeshes; m++) {
        const struct aiMesh *mesh = scene->mMeshes[m];
        if (!(mesh->mPrimitiveTypes & aiPrimitiveType_TRIANGLE))
            continue;
        copy_mesh(mesh, out->vertices + base, out->indices + index_base, base);
        base += mesh->mNumVertices;
        for (unsigned f = 0; f < mesh->mNumFaces; f++)
            index_base += 3 * (mesh->mFaces[f].mNumIndices == 3);
    }
    out->vertex_count = (uint32_t)vertex_count;
    out->triangle_count = (uint32_t)triangle_count;
    out->fit_scale = 1.0f;
    out->metres_per_unit = file_metres_per_unit(path, scene);
    aiReleaseImport(scene);
    return true;
}
