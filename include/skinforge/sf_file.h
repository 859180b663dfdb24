/* sf_file: whole-file reads and writes that cannot lose data.
 *
 * Every output skinforge writes goes first to a temporary file in the same
 * directory (same file system, so the rename is atomic), named
 * ".NAME.tmp-PID-N.EXT" so that libraries choosing a format by extension
 * still see the right one. It is checked (every byte written, then fsync)
 * before sf_file_commit renames it over the target; on any failure it is
 * removed and the target is as it was. Messages name the target and the
 * system's reason ("No space left on device").
 *
 * Temporaries are tracked from sf_file_temp_path (or sf_file_temp_folder)
 * until sf_file_commit or sf_file_discard, so that the handlers of
 * sf_file_install_cleanup_handlers remove those of a write that a signal
 * cuts short (docs/reliability.md). */
#ifndef SF_FILE_H
#define SF_FILE_H

#include "sf_api.h"
#include "sf_error.h"

#include <stddef.h>
#include <stdio.h>

SF_API_BEGIN

/* What an input file is, which decides its size limit and how a message
 * says it cannot be opened (docs/reliability.md, "Reads"). */
typedef enum sf_input_kind {
    SF_INPUT_TEXT,  /* presets, scenes, scripts: 16 MiB */
    SF_INPUT_IMAGE, /* 2 GiB */
    SF_INPUT_MESH,  /* a model and the files it names: 2 GiB */
} sf_input_kind;

/* Opens an input for reading, only when it is a regular file within its
 * kind's size limit: a directory, FIFO, device or socket is refused before
 * anything reads it ("PATH: not a regular file (a FIFO)"), and never
 * blocks (the open is non-blocking and checked again with fstat on the
 * descriptor, so a file swapped in between is caught too). Returns the
 * descriptor, blocking again, with the file's size in *size (may be
 * NULL), or -1 with err. */
int sf_file_open_input(const char *path, sf_input_kind kind, long long *size,
                       sf_error *err);

/* sf_file_open_input as a FILE * ("rb"). */
FILE *sf_file_open_input_stream(const char *path, sf_input_kind kind, sf_error *err);

/* Reads a whole text input (SF_INPUT_TEXT), NUL-terminated; *out is
 * malloc'd. size may be NULL. */
bool sf_file_read(const char *path, char **out, size_t *size, sf_error *err);

/* A temporary path beside final_path, keeping its extension, tracked as in
 * flight. Fails when the path is too long or too many writes are in flight. */
bool sf_file_temp_path(const char *final_path, char *out, size_t out_size,
                       sf_error *err);

/* A new, empty temporary folder beside final_folder (whose parent must
 * exist), tracked as in flight: for writing several files that appear
 * together when it is committed (renamed to final_folder). */
bool sf_file_temp_folder(const char *final_folder, char *out, size_t out_size,
                         sf_error *err);

/* Writes bytes into temp_path (from sf_file_temp_path), all of them and on
 * disk (fsync); on failure removes it. Messages name final_path. */
bool sf_file_write_temporary(const char *temp_path, const char *final_path, const void *data,
                             size_t size, sf_error *err);

/* Renames temp_path (a file, or an empty or committed folder) over
 * final_path; on failure removes temp_path. */
bool sf_file_commit(const char *temp_path, const char *final_path, sf_error *err);

/* Removes a temporary file or empty folder after a failed write (ignores
 * errors). */
void sf_file_discard(const char *temp_path);

/* Writes bytes atomically: sf_file_temp_path, sf_file_write_temporary,
 * sf_file_commit. */
bool sf_file_write_atomic(const char *path, const void *data, size_t size,
                          sf_error *err);

/* SIGINT, SIGTERM and SIGHUP remove every temporary in flight, then end
 * the program as the signal would have (exit status 128 + N). A signal that
 * was ignored stays ignored. For programs (cli/main.c), not the library. */
void sf_file_install_cleanup_handlers(void);

/* Between these two, a signal waits: for renames that must all happen or
 * none (a texture set's files). Not nested. */
void sf_file_hold_signals(void);
void sf_file_release_signals(void);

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

SF_API_END
#endif
