/* sf_file: whole-file reads and atomic writes.
 *
 * Every output skinforge writes goes first to a temporary file in the same
 * directory (same file system, so the rename is atomic), named
 * ".NAME.tmp-PID-N.EXT" so that libraries choosing a format by extension
 * still see the right one; sf_file_commit renames it over the target. */
#ifndef SF_FILE_H
#define SF_FILE_H

#include "sf_error.h"

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Reads a whole file, NUL-terminated; *out is malloc'd. size may be NULL. */
bool sf_file_read(const char *path, char **out, size_t *size, sf_error *err);

/* A temporary path beside final_path, keeping its extension. */
bool sf_file_temp_path(const char *final_path, char *out, size_t out_size,
                       sf_error *err);

/* Renames temp_path over final_path; on failure removes temp_path. */
bool sf_file_commit(const char *temp_path, const char *final_path, sf_error *err);

/* Removes a temporary file after a failed write (ignores errors). */
void sf_file_discard(const char *temp_path);

/* Writes bytes atomically (temp file, fsync, rename). */
bool sf_file_write_atomic(const char *path, const void *data, size_t size,
                          sf_error *err);

/* The directory part of path ("." when none), into out. */
void sf_file_dirname(const char *path, char *out, size_t out_size);

/* Joins dir and a relative path; an absolute `relative` is returned as is. */
void sf_file_join(const char *dir, const char *relative, char *out,
                  size_t out_size);

/* path (an existing file) as a relative path from folder (an existing
 * folder), both resolved through symbolic links: what a file that moves to
 * folder writes to keep naming it. When the two share only the root, the
 * absolute path. False when either cannot be resolved. */
bool sf_file_relative(const char *path, const char *folder, char *out, size_t out_size);

/* Whether two paths name one existing file. */
bool sf_file_same(const char *a, const char *b);

/* mkdir -p of path's folder, so `--out out/x.png` works from a clean
 * checkout. */
bool sf_file_make_parent_folders(const char *path, sf_error *err);

#ifdef __cplusplus
}
#endif
#endif
