/* Mesh files through assimp's C API (glTF/GLB, OBJ, FBX, PLY and the rest
 * assimp reads), flattened into one sf_mesh. Every file assimp opens goes
 * through resource_io below, and the scene is checked before any
 * post-processing touches it (docs/reliability.md, "Reads"). */
#include "mesh_internal.h"
#include "sf_fd.h"
#include "sf_file.h"
#include "sf_mesh.h"
#include "sf_quiet.h"

#include <assimp/cfileio.h>
#include <assimp/cimport.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <errno.h>
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

/* Triangulate and drop points and lines; bake node transforms into the
 * vertices; normals only where the file has none; assimp's tangent space
 * for bump mapping. No vertex joining: the file's vertices are kept. Run
 * only on a scene that check_scene passed: these steps trust the file's
 * indices, and an index past the vertex array crashes them. */
static const unsigned post_processing =
    aiProcess_Triangulate | aiProcess_SortByPType | aiProcess_PreTransformVertices |
    aiProcess_GenSmoothNormals | aiProcess_CalcTangentSpace;

/* --- The files assimp opens ---------------------------------------------------
 *
 * The model and the resources it names (glTF buffers and images, OBJ .mtl
 * files) are opened here, as inputs (sf_file_open_input: regular files
 * within the size limit), and a resource must lie inside the model's
 * folder once symbolic links are resolved: a glTF whose buffer is
 * "../../../../etc/passwd" must not read it. assimp's C interface has no
 * way to report why an open failed, so the first refusal is kept here and
 * becomes the load's message. */

typedef struct resource_io {
    char folder[PATH_MAX];  /* the model's folder, resolved */
    const char *model;      /* the model's path, as given */
    bool anywhere;          /* sf_mesh_load_desc.resources_anywhere */
    bool refused;
    sf_error why;
    /* A model read from memory (sf_mesh_load_memory): its bytes, and no
     * folder, so it names no other file that can be opened. */
    const unsigned char *memory;
    size_t memory_size;
} resource_io;

/* As the model names it: assimp joins the model's folder and the URI. */
static const char *resource_name(const resource_io *io, const char *path)
{
    char folder[PATH_MAX];
    sf_file_dirname(io->model, folder, sizeof folder);
    size_t length = strlen(folder);
    if (strcmp(folder, ".") == 0 || strncmp(path, folder, length) != 0 || path[length] != '/')
        return path;
    while (path[length] == '/')
        length++;
    return path + length;
}

/* Whether a relative name stays below its folder, by its components
 * alone ("a/../b" does, "a/../../b" does not). */
static bool stays_below(const char *name)
{
    if (name[0] == '/')
        return false;
    int depth = 0;
    for (const char *at = name; *at;) {
        size_t length = strcspn(at, "/");
        if (length == 2 && strncmp(at, "..", 2) == 0)
            depth--;
        else if (length && !(length == 1 && at[0] == '.'))
            depth++;
        if (depth < 0)
            return false;
        at += length + (at[length] == '/');
    }
    return true;
}

/* By the real path where the file exists (a link out of the folder is
 * outside), else by its name: assimp would only say that a missing file
 * outside cannot be opened. */
static bool inside_folder(const resource_io *io, const char *path)
{
    char resolved[PATH_MAX];
    if (!realpath(path, resolved))
        return stays_below(resource_name(io, path));
    size_t length = strlen(io->folder);
    return strcmp(io->folder, "/") == 0 ||
           (strncmp(resolved, io->folder, length) == 0 && resolved[length] == '/');
}

static size_t stream_read(struct aiFile *file, char *buffer, size_t size, size_t count)
{
    return fread(buffer, size, count, (FILE *)file->UserData);
}

static size_t stream_write(struct aiFile *file, const char *buffer, size_t size, size_t count)
{
    (void)file, (void)buffer, (void)size, (void)count;
    return 0; /* opened for reading only */
}

static size_t stream_tell(struct aiFile *file)
{
    long at = ftell((FILE *)file->UserData);
    return at < 0 ? 0 : (size_t)at;
}

static size_t stream_size(struct aiFile *file)
{
    struct stat info;
    return fstat(fileno((FILE *)file->UserData), &info) == 0 ? (size_t)info.st_size : 0;
}

static enum aiReturn stream_seek(struct aiFile *file, size_t offset, enum aiOrigin origin)
{
    int whence = origin == aiOrigin_SET ? SEEK_SET : origin == aiOrigin_CUR ? SEEK_CUR : SEEK_END;
    if (offset > LONG_MAX)
        return aiReturn_FAILURE;
    return fseek((FILE *)file->UserData, (long)offset, whence) == 0 ? aiReturn_SUCCESS
                                                                     : aiReturn_FAILURE;
}

static void stream_flush(struct aiFile *file)
{
    (void)file;
}

/* A model in memory, read as the files above are. */
typedef struct memory_stream {
    const unsigned char *data;
    size_t size, at;
} memory_stream;

static size_t memory_read(struct aiFile *file, char *buffer, size_t size, size_t count)
{
    memory_stream *stream = (memory_stream *)file->UserData;
    size_t whole = size ? (stream->size - stream->at) / size : 0;
    if (count > whole)
        count = whole;
    if (!count)
        return 0; /* data may be NULL: an empty model */
    memcpy(buffer, stream->data + stream->at, size * count);
    stream->at += size * count;
    return count;
}

static size_t memory_tell(struct aiFile *file)
{
    return ((memory_stream *)file->UserData)->at;
}

static size_t memory_size(struct aiFile *file)
{
    return ((memory_stream *)file->UserData)->size;
}

static enum aiReturn memory_seek(struct aiFile *file, size_t offset, enum aiOrigin origin)
{
    memory_stream *stream = (memory_stream *)file->UserData;
    size_t from = origin == aiOrigin_SET ? 0 : origin == aiOrigin_CUR ? stream->at : stream->size;
    if (offset > stream->size - from)
        return aiReturn_FAILURE;
    stream->at = from + offset;
    return aiReturn_SUCCESS;
}

static struct aiFile *open_memory(const resource_io *io, const char *path)
{
    if (strcmp(path, io->model) != 0)
        return NULL;
    memory_stream *stream = malloc(sizeof *stream);
    struct aiFile *file = stream ? malloc(sizeof *file) : NULL;
    if (!file) {
        free(stream);
        return NULL;
    }
    *stream = (memory_stream){io->memory, io->memory_size, 0};
    *file = (struct aiFile){memory_read, stream_write, memory_tell, memory_size, memory_seek,
                            stream_flush, (aiUserData)stream};
    return file;
}

/* The first refusal, which becomes the load's message. */
static void keep(resource_io *io, const sf_error *why)
{
    if (!io->refused)
        io->why = *why;
    io->refused = true;
}

static struct aiFile *open_resource(struct aiFileIO *system, const char *path, const char *mode)
{
    resource_io *io = (resource_io *)system->UserData;
    if (strchr(mode, 'w') || strchr(mode, 'a'))
        return NULL;
    if (io->memory)
        return open_memory(io, path);
    sf_error why;
    if (!io->anywhere && !inside_folder(io, path)) {
        sf_error_set(&why, "%s: resource '%s' is outside the model's folder %s", io->model,
                     resource_name(io, path), io->folder);
        keep(io, &why);
        return NULL;
    }
    FILE *stream = sf_file_open_input_stream(path, SF_INPUT_MESH, &why);
    struct aiFile *file = stream ? malloc(sizeof *file) : NULL;
    if (!file) {
        /* assimp asks whether files exist by opening them, and looks for
         * a missing one under other names: that is not a refusal. */
        if (stream)
            fclose(stream);
        else if (access(path, F_OK) == 0)
            keep(io, &why);
        return NULL;
    }
    *file = (struct aiFile){stream_read, stream_write, stream_tell, stream_size,
                            stream_seek, stream_flush, (aiUserData)stream};
    return file;
}

static void close_resource(struct aiFileIO *system, struct aiFile *file)
{
    if (((resource_io *)system->UserData)->memory)
        free(file->UserData);
    else
        fclose((FILE *)file->UserData);
    free(file);
}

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

/* --- The scene as the file gave it --------------------------------------------- */

static unsigned count_not_finite(const struct aiVector3D *vectors, unsigned count,
                                 int components)
{
    unsigned bad = 0;
    for (unsigned i = 0; i < count; i++)
        bad += !isfinite(vectors[i].x) || !isfinite(vectors[i].y) ||
               (components == 3 && !isfinite(vectors[i].z));
    return bad;
}

/* An index as the file wrote it: PLY's are signed, and assimp keeps -1 as
 * 4294967295. */
static long long file_index(unsigned index)
{
    return index > INT_MAX ? (long long)(int)index : (long long)index;
}

/* What post-processing trusts and the renderer needs, checked on the scene
 * imported with no post-processing at all: every face names vertices the
 * mesh has, positions and UVs are numbers, and some face is a polygon. */
static bool check_scene(const char *path, const struct aiScene *scene, sf_error *err)
{
    bool polygons = false;
    for (unsigned m = 0; m < scene->mNumMeshes; m++) {
        const struct aiMesh *mesh = scene->mMeshes[m];
        char name[64 + sizeof mesh->mName.data];
        if (mesh->mName.length)
            snprintf(name, sizeof name, "mesh '%s'", mesh->mName.data);
        else /* PLY meshes have no name */
            snprintf(name, sizeof name, "mesh %u", m);
        for (unsigned f = 0; f < mesh->mNumFaces; f++) {
            const struct aiFace *face = &mesh->mFaces[f];
            if (!face->mNumIndices || !face->mIndices)
                return sf_error_set(err, "%s: %s: face %u has no indices", path, name, f);
            for (unsigned k = 0; k < face->mNumIndices; k++)
                if (face->mIndices[k] >= mesh->mNumVertices)
                    return sf_error_set(err, "%s: %s: face %u indexes vertex %lld of %u", path,
                                        name, f, file_index(face->mIndices[k]),
                                        mesh->mNumVertices);
            polygons = polygons || face->mNumIndices >= 3;
        }
        if (mesh->mNumVertices && !mesh->mVertices)
            return sf_error_set(err, "%s: %s: no vertex positions", path, name);
        unsigned bad = count_not_finite(mesh->mVertices, mesh->mNumVertices, 3);
        if (bad)
            return sf_error_set(err, "%s: %s: %u vertices are NaN or infinite", path,
                                name, bad);
        bad = mesh->mTextureCoords[0]
                  ? count_not_finite(mesh->mTextureCoords[0], mesh->mNumVertices, 2)
                  : 0;
        if (bad)
            return sf_error_set(err, "%s: %s: %u UVs are NaN or infinite", path, name,
                                bad);
    }
    if (!scene->mNumMeshes)
        return sf_error_set(err, "%s: no triangles in the file", path);
    if (!polygons)
        return sf_error_set(err, "%s: only points and lines, no triangles", path);
    return true;
}

/* PLY and OFF models checked against their headers (mesh_ply.c,
 * mesh_off.c) before assimp reads them: PLY by its first bytes, OFF as
 * assimp picks its OFF reader, by the name's extension or a first word
 * "off" in any case. */
static bool check_header(const char *path, const resource_io *io, sf_error *err)
{
    FILE *model;
    long long size;
    if (io->memory) {
        size = (long long)io->memory_size;
        model = size >= 3 ? fmemopen((void *)io->memory, io->memory_size, "rb") : NULL;
        if (!model)
            return true; /* too short for either: assimp says what it is not */
    } else {
        if (!(model = sf_file_open_input_stream(path, SF_INPUT_MESH, err)))
            return false;
        struct stat info;
        size = fstat(fileno(model), &info) == 0 ? (long long)info.st_size : 0;
    }
    char magic[4] = "";
    size_t got = fread(magic, 1, 3, model);
    const char *extension = strrchr(path, '.');
    bool ply = got == 3 && memcmp(magic, "ply", 3) == 0;
    bool off = (extension && strcasecmp(extension, ".off") == 0) ||
               (got == 3 && strncasecmp(magic, "off", 3) == 0);
    rewind(model);
    bool ok = ply ? sf_ply_check(model, size, path, err)
                  : !off || sf_off_check(model, size, path, err);
    fclose(model);
    return ok;
}

/* The scene assimp reads through io, checked and post-processed, or NULL
 * with err. */
static const struct aiScene *read_scene(const char *path, resource_io *io, sf_error *err)
{
    struct aiFileIO system = {open_resource, close_resource, (aiUserData)io};
    const struct aiScene *scene = aiImportFileEx(path, 0, &system);
    if (io->refused) {
        *err = io->why;
        aiReleaseImport(scene);
        return NULL;
    }
    if (!scene) {
        sf_error_set(err, "%s: cannot load mesh: %s", path, aiGetErrorString());
        return NULL;
    }
    if (!check_scene(path, scene, err)) {
        aiReleaseImport(scene);
        return NULL;
    }
    /* On failure assimp has released the scene. */
    const struct aiScene *processed = aiApplyPostProcessing(scene, post_processing);
    if (!processed)
        sf_error_set(err, "%s: cannot load mesh: %s", path, aiGetErrorString());
    return processed;
}

/* The scene's triangle meshes as one sf_mesh; releases the scene. */
static bool flatten(const char *path, const struct aiScene *scene, sf_mesh *out, sf_error *err)
{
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

/* --- Reading in a child process ------------------------------------------------
 *
 * assimp's readers trust their files further than the checks above reach:
 * the fuzzers (tests/fuzz/fuzz_mesh.c) crashed its OFF reader inside
 * aiImportFileEx, before any check could see the scene. So assimp reads a
 * model in a child process, whose crash is one line here, and the mesh
 * comes back through a pipe. */

typedef struct mesh_reply {
    bool ok;
    uint32_t vertex_count, triangle_count;
    float metres_per_unit;
    sf_error err;
} mesh_reply;

static bool read_all(int fd, void *data, size_t size)
{
    for (char *at = data; size;) {
        ssize_t got = read(fd, at, size);
        if (got < 0 && errno == EINTR)
            continue;
        if (got <= 0)
            return false;
        at += got, size -= (size_t)got;
    }
    return true;
}

/* The child: reads, flattens and sends the mesh (or the message), with
 * what assimp prints kept out of stderr and folded into the message. */
static _Noreturn void read_in_child(int to_parent, const char *path, resource_io *io)
{
    mesh_reply reply = {0};
    sf_mesh mesh = {0};
    sf_quiet quiet;
    sf_quiet_begin(&quiet);
    const struct aiScene *scene = read_scene(path, io, &reply.err);
    reply.ok = scene && flatten(path, scene, &mesh, &reply.err);
    sf_quiet_end(&quiet, !reply.ok, &reply.err);
    reply.vertex_count = mesh.vertex_count;
    reply.triangle_count = mesh.triangle_count;
    reply.metres_per_unit = mesh.metres_per_unit;
    bool sent = !sf_fd_write_all(to_parent, &reply, sizeof reply) &&
                (!reply.ok ||
                 (!sf_fd_write_all(to_parent, mesh.vertices,
                                   mesh.vertex_count * sizeof *mesh.vertices) &&
                  !sf_fd_write_all(to_parent, mesh.indices,
                                   3 * (size_t)mesh.triangle_count * sizeof *mesh.indices)));
    _exit(sent ? 0 : 1);
}

static bool read_contained(const char *path, resource_io *io, sf_mesh *out, sf_error *err)
{
    if (!check_header(path, io, err))
        return false;
    int ends[2];
    pid_t child = pipe(ends) == 0 ? fork() : -1;
    if (child < 0)
        return sf_error_set(err, "%s: cannot load mesh: %s", path, strerror(errno));
    if (child == 0) {
        close(ends[0]);
        read_in_child(ends[1], path, io);
    }
    close(ends[1]);
    mesh_reply reply;
    bool got = read_all(ends[0], &reply, sizeof reply);
    if (got && reply.ok) {
        out->vertices = calloc(reply.vertex_count ? reply.vertex_count : 1, sizeof *out->vertices);
        out->indices = malloc(3 * (size_t)reply.triangle_count * sizeof *out->indices);
        got = out->vertices && out->indices &&
              read_all(ends[0], out->vertices, reply.vertex_count * sizeof *out->vertices) &&
              read_all(ends[0], out->indices,
                       3 * (size_t)reply.triangle_count * sizeof *out->indices);
    }
    close(ends[0]);
    int status = 0;
    while (waitpid(child, &status, 0) < 0 && errno == EINTR)
        continue;
    if (!got) {
        sf_mesh_free(out);
        /* Under ASan the crash is its report and exit status 1. */
        if (WIFSIGNALED(status))
            return sf_error_set(err, "%s: cannot load mesh: assimp's reader crashed on it (%s)",
                                path, strsignal(WTERMSIG(status)));
        if (WEXITSTATUS(status))
            return sf_error_set(err, "%s: cannot load mesh: assimp's reader crashed on it "
                                "(exit status %d)", path, WEXITSTATUS(status));
        return sf_error_set(err, "%s: cannot load mesh: out of memory", path);
    }
    if (!reply.ok) {
        *err = reply.err;
        return false;
    }
    out->vertex_count = reply.vertex_count;
    out->triangle_count = reply.triangle_count;
    out->fit_scale = 1.0f;
    out->metres_per_unit = reply.metres_per_unit;
    return true;
}

/* The model's file: checked as an input, and its folder, which holds what
 * it may name. */
static bool read_file(const sf_mesh_load_desc *desc, sf_mesh *out, sf_error *err)
{
    const char *path = desc->path;
    /* The model itself first, so that its own refusal ("not a regular
     * file") is the message rather than assimp's guess at a format. */
    int fd = sf_file_open_input(path, SF_INPUT_MESH, NULL, err);
    if (fd < 0)
        return false;
    close(fd);
    resource_io io = {.model = path, .anywhere = desc->resources_anywhere};
    char folder[PATH_MAX];
    sf_file_dirname(path, folder, sizeof folder);
    if (!realpath(folder, io.folder)) {
        return sf_error_set(err, "%s: cannot load mesh: %s", path, strerror(errno));
    }
    return read_contained(path, &io, out, err);
}

bool sf_mesh_load(const sf_mesh_load_desc *desc, sf_mesh *out, sf_error *err)
{
    memset(out, 0, sizeof *out);
    return read_file(desc, out, err);
}

bool sf_mesh_load_memory(const char *name, const void *data, size_t size, sf_mesh *out,
                         sf_error *err)
{
    memset(out, 0, sizeof *out);
    resource_io io = {.model = name, .memory = data, .memory_size = size};
    return read_contained(name, &io, out, err);
}
