#include "sf_error.h"

#include <stdarg.h>
#include <stdio.h>
#include <string.h>

bool sf_error_set(sf_error *err, const char *format, ...)
{
    if (!err)
        return false;
    va_list args;
    va_start(args, format);
    vsnprintf(err->message, sizeof err->message, format, args);
    va_end(args);
    err->file[0] = '\0';
    err->line = err->column = 0;
    return false;
}

bool sf_error_set_at(sf_error *err, const char *file, int line, int column,
                     const char *format, ...)
{
    if (!err)
        return false;
    int used = snprintf(err->message, sizeof err->message, "%s:%d:%d: ", file, line, column);
    if (used >= 0 && (size_t)used < sizeof err->message) {
        va_list args;
        va_start(args, format);
        vsnprintf(err->message + used, sizeof err->message - (size_t)used, format, args);
        va_end(args);
    }
    snprintf(err->file, sizeof err->file, "%s", file);
    err->line = line;
    err->column = column;
    return false;
}

bool sf_error_prefix(sf_error *err, const char *format, ...)
{
    if (!err)
        return false;
    char prefix[512];
    va_list args;
    va_start(args, format);
    vsnprintf(prefix, sizeof prefix, format, args);
    va_end(args);
    /* Messages are bounded: a long prefix keeps its start, the message its
     * start after it. */
    char joined[sizeof err->message];
    size_t used = strlen(prefix) < sizeof joined - 3 ? strlen(prefix) : sizeof joined - 3;
    memcpy(joined, prefix, used);
    memcpy(joined + used, ": ", 2);
    used += 2;
    size_t rest = strlen(err->message);
    if (rest > sizeof joined - 1 - used)
        rest = sizeof joined - 1 - used;
    memcpy(joined + used, err->message, rest);
    joined[used + rest] = '\0';
    memcpy(err->message, joined, sizeof joined);
    return false;
}
