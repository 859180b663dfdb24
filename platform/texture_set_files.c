/* Writing a texture set as files an engine takes (sf_texture_set.h): colour
 * maps as sRGB PNG, data maps as 16-bit PNG or float EXR, and a JSON sidecar
 * that says what each file is. Every file goes to a temporary name first and
 * they are renamed together at the end, so a failure or a signal leaves no
 * partial set (commit_files; docs/reliability.md). */
#include "sf_file.h"
#include "sf_gl.h"
#include "sf_texture_set.h"

#include <jansson.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

/* Reads a channel's texture, rows top-down, in the file's encoding. */
static bool read_channel(const sf_colour_config *colour, GLuint texture, sf_channel channel,
                         sf_image *out, sf_error *err)
{
    int size = 0;
    glGetTextureLevelParameteriv(texture, 0, GL_TEXTURE_WIDTH, &size);
    int channels = channel == SF_CHANNEL_ALBEDO || channel == SF_CHANNEL_NORMAL ? 3 : 1;
    sf_image rgba = {0};
    if (!sf_image_alloc(&rgba, size, size, 4, SF_PIXEL_FLOAT, err))
        return false;
    glGetTextureImage(texture, 0, GL_RGBA, GL_FLOAT, (GLsizei)sf_image_size_bytes(&rgba),
                      rgba.pixels);
    sf_image_flip_rows(&rgba);
    bool ok = sf_image_alloc(out, size, size, channels, SF_PIXEL_FLOAT, err);
    const float *from = rgba.pixels;
    float *to = out->pixels;
    for (size_t i = 0; ok && i < (size_t)size * size; i++)
        for (int c = 0; c < channels; c++)
            to[i * channels + c] = from[i * 4 + c];
    sf_image_free(&rgba);
    /* Albedo files are sRGB-encoded, as painted textures are. */
    if (ok && channel == SF_CHANNEL_ALBEDO)
        ok = sf_colour_from_scene_linear(colour, NULL, out, err);
    return ok;
}

/* One file of the set: written as `temporary` in the folder being filled,
 * renamed to `staged` there once every file is written; `target` is where
 * it ends up, the name messages give. */
typedef struct set_file {
    char temporary[4096], staged[4096], target[4096];
} set_file;

static const char *const meanings[SF_CHANNEL_COUNT] = {
    [SF_CHANNEL_ALBEDO] = "diffuse colour (reflectance)",
    [SF_CHANNEL_HEIGHT] = "bump height, 0..1, in units of 1/128 of the UV square",
    [SF_CHANNEL_NORMAL] = "tangent-space normal, n * 0.5 + 0.5, OpenGL (+Y up)",
    [SF_CHANNEL_REFLECTIVITY] = "scales the environment reflection (Skin_refl)",
    [SF_CHANNEL_SPECULAR] = "scales the specular highlight (Skin_spec)",
};

/* The sidecar: what each file is, and where the set came from. */
static bool write_sidecar(const sf_texture_set_write_desc *desc, int size, json_t *channels,
                          set_file *file, sf_error *err)
{
    json_t *sidecar = json_object();
    json_object_set_new(sidecar, "preset", json_string(desc->preset ? desc->preset : ""));
    json_object_set_new(sidecar, "seed", json_integer(desc->seed));
    json_object_set_new(sidecar, "size", json_integer(size));
    json_object_set_new(sidecar, "uv_origin", json_string("bottom-left (OpenGL)"));
    json_object_set_new(sidecar, "normal_convention", json_string("OpenGL, +Y up"));
    json_object_set_new(sidecar, "height_units", json_string("1/128 of the UV square"));
    json_object_set(sidecar, "channels", channels);
    char *text = json_dumps(sidecar, JSON_INDENT(2) | JSON_PRESERVE_ORDER);
    json_decref(sidecar);
    size_t length = text ? strlen(text) : 0;
    char *line = text ? realloc(text, length + 2) : NULL; /* ends with a line break */
    if (!line) {
        free(text);
        return sf_error_set(err, "%s: out of memory", file->target);
    }
    line[length++] = '\n';
    bool ok = sf_file_temp_path(file->staged, file->temporary, sizeof file->temporary, err) &&
              sf_file_write_temporary(file->temporary, file->target, line, length, err);
    free(line);
    return ok;
}

/* Renames every file into place, or removes every temporary: a new folder,
 * filled beside the target as a temporary folder, is renamed last, so it
 * appears whole or not at all. In a folder that was there, the renames are
 * one after another; a signal waits until all are done. */
static bool commit_files(const sf_texture_set_write_desc *desc, const char *filled, bool fresh,
                         set_file *files, int count, bool ok, sf_error *err)
{
    sf_file_hold_signals();
    int committed = 0;
    for (int i = 0; i < count; i++)
        if (ok && (ok = sf_file_commit(files[i].temporary, files[i].staged, err)))
            committed++;
        else
            sf_file_discard(files[i].temporary);
    if (fresh && ok)
        ok = sf_file_commit(filled, desc->folder, err);
    if (fresh && !ok) {
        for (int i = 0; i < committed; i++)
            remove(files[i].staged);
        sf_file_discard(filled);
    }
    /* Only a rename that fails part-way (rare: the name was taken by a
     * folder) leaves an existing set mixed; the message says so. */
    if (!fresh && !ok && committed > 0)
        sf_error_prefix(err, "%s: only %d of the set's %d files were replaced", desc->folder,
                        committed, count);
    sf_file_release_signals();
    return ok;
}

bool sf_texture_set_write(const sf_texture_set *set, const sf_colour_config *colour,
                          const sf_texture_set_write_desc *desc, sf_error *err)
{
    /* The folder the files are written in: the target when it exists
     * (other files in it stay), else a new temporary folder beside it. */
    char filled[4096];
    bool fresh = access(desc->folder, F_OK) != 0;
    if (!fresh)
        snprintf(filled, sizeof filled, "%s", desc->folder);
    else if (!sf_file_make_parent_folders(desc->folder, err) ||
             !sf_file_temp_folder(desc->folder, filled, sizeof filled, err))
        return false;
    set_file files[SF_CHANNEL_COUNT + 1];
    int file_count = 0, size = 0;
    json_t *channels = json_object();
    bool ok = true;
    for (int c = 0; ok && c < SF_CHANNEL_COUNT; c++) {
        if (!set->textures[c])
            continue;
        bool data_exr = desc->exr && c != SF_CHANNEL_ALBEDO;
        char name[64];
        snprintf(name, sizeof name, "%s.%s", sf_channel_name(c), data_exr ? "exr" : "png");
        set_file *file = &files[file_count];
        sf_file_join(filled, name, file->staged, sizeof file->staged);
        sf_file_join(desc->folder, name, file->target, sizeof file->target);
        sf_image image = {0};
        sf_image_write_desc write = {
            .file_type = c == SF_CHANNEL_ALBEDO ? SF_PIXEL_U8
                         : data_exr             ? SF_PIXEL_FLOAT
                                                : SF_PIXEL_U16,
            .temporary = file->temporary};
        ok = read_channel(colour, set->textures[c], c, &image, err) &&
             sf_file_temp_path(file->staged, file->temporary, sizeof file->temporary, err) &&
             sf_image_write(file->target, &image, &write, err);
        size = image.width;
        sf_image_free(&image);
        if (!ok)
            break;
        file_count++;
        json_object_set_new(channels, sf_channel_name(c),
                            json_pack("{s:s, s:s, s:s}", "file", name, "meaning", meanings[c],
                                      "colour_space",
                                      c == SF_CHANNEL_ALBEDO ? "sRGB - Texture" : "Raw (data)"));
    }
    if (ok && !file_count)
        ok = sf_error_set(err, "%s: the texture set has no maps to write", desc->folder);
    if (ok) {
        set_file *sidecar = &files[file_count];
        sf_file_join(filled, "textures.json", sidecar->staged, sizeof sidecar->staged);
        sf_file_join(desc->folder, "textures.json", sidecar->target, sizeof sidecar->target);
        if ((ok = write_sidecar(desc, size, channels, sidecar, err)))
            file_count++;
    }
    json_decref(channels);
    return commit_files(desc, filled, fresh, files, file_count, ok, err);
}
