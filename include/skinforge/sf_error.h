/* sf_error: how every layer of skinforge reports a failure.
 *
 * Functions that can fail take an `sf_error *` as their last argument and
 * return false (or NULL) after filling it in. Nothing below the CLI prints:
 * the message travels up and the CLI prints it once, so a library user (the
 * preview window, a test) decides what to do with it. Messages name the file,
 * the place (line:column for JSON) and what was expected. */
#ifndef SF_ERROR_H
#define SF_ERROR_H

#include "sf_api.h"
#include <stdbool.h>

SF_API_BEGIN

/* The message, whole, and where the fault is when it is in a file a
 * place names (JSON: presets, scenes, scripts): file, line and column, from
 * 1 (0 and "" where the message has none). The message names the same
 * place ("FILE:LINE:COLUMN: ..."; callers on the way up may prefix context),
 * so printing it alone says everything. */
typedef struct sf_error {
    char message[1024];
    char file[512];
    int line, column;
} sf_error;

/* printf-style; always returns false so callers can `return sf_error_set(...)`.
 * err may be NULL (the message is dropped). Clears the location. */
bool sf_error_set(sf_error *err, const char *format, ...)
    __attribute__((format(printf, 2, 3)));

/* The same with a location: the message becomes "FILE:LINE:COLUMN: ..."
 * and the location fields are set. */
bool sf_error_set_at(sf_error *err, const char *file, int line, int column,
                     const char *format, ...) __attribute__((format(printf, 5, 6)));

/* Prepends "prefix: " to an existing message (adds context on the way up). */
bool sf_error_prefix(sf_error *err, const char *format, ...)
    __attribute__((format(printf, 2, 3)));

SF_API_END
#endif
