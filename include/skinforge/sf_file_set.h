/* sf_file_set: several files written into one folder that appear together
 * or not at all (docs/reliability.md, "Writes"): a texture set and its
 * sidecar, a model's bakes, an engine's export.
 *
 * Into a new folder, the files are written into a temporary folder beside
 * it (`.DIR.tmp-PID-N`), renamed there to their names at the commit, and
 * the folder is renamed into place last, so it appears whole or not at
 * all. Into a folder that exists (its other files stay), each file is
 * written as a temporary inside it, and the temporaries are renamed over
 * the old files only at the commit, one after another with signals held
 * (sf_file_hold_signals). Every temporary is tracked (sf_file.h), so a
 * signal before the commit leaves none. */
#ifndef SF_FILE_SET_H
#define SF_FILE_SET_H

#include "sf_api.h"
#include "sf_error.h"
#include "sf_image.h"

#include <jansson.h>

SF_API_BEGIN

/* The glTF export's folder alone, with its viewer page, is ten files. */
enum { SF_FILE_SET_MAX_FILES = 32 };

typedef struct sf_file_set sf_file_set;

/* Starts a set in `folder`; a new folder's parents are created (and stay,
 * as for any --out). NULL with err. */
sf_file_set *sf_file_set_begin(const char *folder, sf_error *err);

/* Writes `image` as the set's file `name` (a plain name: albedo.png), in
 * the format its extension names, with how's sample type and colour space
 * (sf_image_write_desc; its temporary is the set's own; NULL = the
 * image's type, untagged). Seen under its name only after the commit;
 * messages name the final path. */
bool sf_file_set_add_image(sf_file_set *set, const char *name, const sf_image *image,
                           const sf_image_write_desc *how, sf_error *err);

/* Several images at once, each encoded on a thread of its own (PNG and
 * EXR encoding is one core's work per file): as sf_file_set_add_image for
 * each. On an error (the first image's that failed) the set holds them
 * all, so the caller discards it. */
typedef struct sf_file_set_image {
    const char *name;
    const sf_image *image;
    sf_image_write_desc how;
} sf_file_set_image;
bool sf_file_set_add_images(sf_file_set *set, const sf_file_set_image *images, int count,
                            sf_error *err);

/* Writes the layers as one multi-layer OpenEXR file `name`
 * (sf_image_write_layers). */
bool sf_file_set_add_layers(sf_file_set *set, const char *name, const sf_image_layer *layers,
                            int count, sf_error *err);

/* Writes `size` bytes as the file `name` (a script, a material file, a
 * binary model). */
bool sf_file_set_add_bytes(sf_file_set *set, const char *name, const void *bytes, size_t size,
                           sf_error *err);

/* Writes `json` as the file `name`: indented by two, keys in their order,
 * ending in a line break (a sidecar). */
bool sf_file_set_add_json(sf_file_set *set, const char *name, const json_t *json,
                          sf_error *err);

/* The files added so far. */
int sf_file_set_count(const sf_file_set *set);

/* Puts every file in place and frees the set. A rename that fails leaves
 * a new folder absent; in an existing folder it fails part-way only when a
 * name is taken by a folder, and the message says how many files were
 * replaced. */
bool sf_file_set_commit(sf_file_set *set, sf_error *err);

/* Removes every temporary (and a new folder) and frees the set; for a
 * write that failed before its commit. NULL is allowed. */
void sf_file_set_discard(sf_file_set *set);

SF_API_END
#endif
