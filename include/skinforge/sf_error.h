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

typedef struct sf_error {
    char message[1024];
} sf_error;

/* printf-style; always returns false so callers can `return sf_error_set(...)`.
 * err may be NULL (the message is dropped). */
bool sf_error_set(sf_error *err, const char *format, ...)
    __attribute__((format(printf, 2, 3)));

/* Prepends "prefix: " to an existing message (adds context on the way up). */
bool sf_error_prefix(sf_error *err, const char *format, ...)
    __attribute__((format(printf, 2, 3)));

SF_API_END
#endif
