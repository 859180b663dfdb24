#include "cli.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

double sf_cli_seconds_now(void)
{
    struct timespec now;
    clock_gettime(CLOCK_MONOTONIC, &now);
    return (double)now.tv_sec + 1e-9 * (double)now.tv_nsec;
}

int sf_cli_fail(const sf_error *err)
{
    fprintf(stderr, "skinforge: error: %s\n", err->message);
    return 1;
}

bool sf_args_flag(sf_args *args, const char *flag, const char **value,
                  bool *ok, sf_error *err)
{
    if (args->next >= args->argc || strcmp(args->argv[args->next], flag) != 0)
        return false;
    args->next++;
    if (!value)
        return true;
    if (args->next >= args->argc) {
        *ok = sf_error_set(err, "%s %s: missing value (see skinforge %s --help)",
                           args->command, flag, args->command);
        return true;
    }
    *value = args->argv[args->next++];
    return true;
}

bool sf_parse_float(const char *flag, const char *text, float min, float max,
                    float *out, sf_error *err)
{
    char *end;
    errno = 0;
    double value = strtod(text, &end);
    if (end == text || *end || errno || !isfinite(value) || value < min || value > max)
        return sf_error_set(err, "%s: expected a number in [%g, %g], got '%s'", flag,
                            min, max, text);
    *out = (float)value;
    return true;
}

bool sf_parse_int(const char *flag, const char *text, int min, int max,
                  int *out, sf_error *err)
{
    char *end;
    errno = 0;
    long value = strtol(text, &end, 10);
    if (end == text || *end || errno || value < min || value > max)
        return sf_error_set(err, "%s: expected a whole number in [%d, %d], got '%s'",
                            flag, min, max, text);
    *out = (int)value;
    return true;
}

bool sf_parse_vector3(const char *flag, const char *text, float out[3],
                      sf_error *err)
{
    const char *cursor = text;
    for (int i = 0; i < 3; i++) {
        char *end;
        errno = 0;
        double value = strtod(cursor, &end);
        bool separator_ok = i < 2 ? *end == ',' : *end == '\0';
        if (end == cursor || errno || !isfinite(value) || !separator_ok)
            return sf_error_set(err, "%s: expected three numbers 'x,y,z', got '%s'",
                                flag, text);
        out[i] = (float)value;
        cursor = end + 1;
    }
    return true;
}
