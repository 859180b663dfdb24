/* sf_json: reading JSON documents (scenes, presets) through jansson, with
 * errors that point at the offending value.
 *
 * jansson reports line and column for syntax errors but keeps no positions
 * for the values it parses; sf_json_locate finds a value's line and column
 * in the source text from its path (object keys and array indices), so a
 * value of the wrong type or out of range is reported as
 * "FILE:LINE:COLUMN: DOTTED.PATH: expected ..., got ...".
 *
 * Lines and columns count from 1 as jansson's do: a column is a character,
 * so a tab is one column and so is a multi-byte UTF-8 character; only "\n"
 * ends a line (a "\r" before it is the last column of its line). Our
 * positions are a value's first character; jansson's syntax errors point at
 * the last character of the offending token (the same for one-character
 * tokens such as a stray ',').
 *
 * Reading goes through sf_json_value, a value together with its document
 * and path: the readers take an object and a key, leave the caller's
 * default alone when the key is absent, and otherwise check type and range
 * and fail with a located message. */
#ifndef SF_JSON_H
#define SF_JSON_H

#include "sf_api.h"
#include "sf_error.h"

#include <jansson.h>

SF_API_BEGIN

/* A path into a document: up to 16 steps, each an object key or, when key
 * is NULL, an array index. Steps past 16 are dropped (the path then names
 * its deepest ancestor). */
typedef struct sf_json_path {
    struct { const char *key; int index; } steps[16];
    int depth;
} sf_json_path;

typedef struct sf_json_doc {
    char *path;      /* file name used in messages */
    char *text;      /* the source, kept for locating values */
    json_t *root;
} sf_json_doc;

/* A value in a document and where it is. json is NULL when the value is
 * absent (a missing key or index); reading members of an absent object
 * finds them all absent, so defaults stand. */
typedef struct sf_json_value {
    const sf_json_doc *doc;
    json_t *json;
    sf_json_path path;
} sf_json_value;

/* The numbers a reader accepts: min to max, each end included unless marked
 * open; -INFINITY or INFINITY leaves that end unbounded. */
typedef struct sf_json_range {
    double min, max;
    bool min_open, max_open;
} sf_json_range;

/* Whether number lies in range. */
bool sf_json_range_contains(const sf_json_range *range, double number);
/* KIND and the range in words, as the readers' messages say it: "a number
 * in [0, 180]", "an integer in [1, 16384]", "a number >= 0", "a number".
 * The command line's flags use it too, so a flag and the scene key it
 * mirrors are refused in the same words. */
void sf_json_range_describe(const char *kind, const sf_json_range *range, char *out,
                            size_t size);

/* The NULL-terminated `choices` in words, as the readers' messages say
 * them: "one of: skin, thesis". Flags that mirror a key use it too. */
void sf_json_choices_describe(const char *const *choices, char *out, size_t size);

/* Reads and parses a file (duplicate keys are errors). Syntax errors:
 * "FILE:LINE:COLUMN: jansson's message". */
bool sf_json_doc_load(const char *path, sf_json_doc *out, sf_error *err);
/* Parses text held in memory; `name` stands for the file in messages. */
bool sf_json_doc_parse(const char *name, const char *text, sf_json_doc *out,
                       sf_error *err);
/* Safe on a document whose load failed. */
void sf_json_doc_free(sf_json_doc *doc);

/* Line and column where the value at `path` starts in text (a document
 * jansson accepted); where a step is missing (no such key or index, or not
 * a container), the position of the container it is missing from. Returns
 * false when not even the root can be found (blank text). */
bool sf_json_locate(const char *text, const sf_json_path *path, int *line,
                    int *column);

/* Where the value at `path` is in text (a document jansson accepted), as
 * byte offsets: [start, end). depth is how many steps of path were found;
 * when depth < path->depth the span is the deepest value found (the
 * container the next step is missing from, or a value that is no
 * container). Returns false for blank text. An editor replaces a value's
 * bytes through it and leaves the rest of the text alone. */
typedef struct sf_json_span { size_t start, end; int depth; } sf_json_span;
bool sf_json_find_span(const char *text, const sf_json_path *path,
                       sf_json_span *out);

/* Path building: returns a copy of `base` extended by one step. */
sf_json_path sf_json_path_key(const sf_json_path *base, const char *key);
sf_json_path sf_json_path_index(const sf_json_path *base, int index);

/* The root; a member of an object; an element of an array (absent when
 * missing or when the container is of another type). */
sf_json_value sf_json_root(const sf_json_doc *doc);
sf_json_value sf_json_member(const sf_json_value *object, const char *key);
sf_json_value sf_json_element(const sf_json_value *array, int index);

/* Fills err with "FILE:LINE:COLUMN: DOTTED.PATH: message" located at value
 * (for the root, "FILE:LINE:COLUMN: message") and returns false. */
bool sf_json_error_at(const sf_json_value *value, sf_error *err,
                      const char *format, ...)
    __attribute__((format(printf, 3, 4)));

/* "expected an object, got ..." unless value is an object. */
bool sf_json_expect_object(const sf_json_value *value, sf_error *err);

/* Readers of the member `key` of object. Each leaves *out unchanged and
 * returns true when the key is absent; returns false with a located error
 * ("expected a number in [0, 180], got \"abc\"") on a wrong type or an
 * out-of-range value. */
bool sf_json_get_number(const sf_json_value *object, const char *key,
                        const sf_json_range *range, float *out, sf_error *err);
/* Integers only (2.0 is refused), min to max inclusive. */
bool sf_json_get_int(const sf_json_value *object, const char *key, int min,
                     int max, int *out, sf_error *err);
bool sf_json_get_bool(const sf_json_value *object, const char *key, bool *out,
                      sf_error *err);
/* *out points into the document (valid until sf_json_doc_free). */
bool sf_json_get_string(const sf_json_value *object, const char *key,
                        const char **out, sf_error *err);
/* A string that must be one of the NULL-terminated `choices`; *out is its
 * index. */
bool sf_json_get_choice(const sf_json_value *object, const char *key,
                        const char *const *choices, int *out, sf_error *err);
/* An array of exactly n numbers, each in range (on failure *out may be
 * partly written). */
bool sf_json_get_vector(const sf_json_value *object, const char *key, int n,
                        const sf_json_range *range, float *out, sf_error *err);
/* A nested object or array; out->json stays NULL when absent. */
bool sf_json_get_object(const sf_json_value *object, const char *key,
                        sf_json_value *out, sf_error *err);
bool sf_json_get_array(const sf_json_value *object, const char *key,
                       sf_json_value *out, sf_error *err);

/* "missing key 'type'" (at the object) unless object has the key. */
bool sf_json_require(const sf_json_value *object, const char *key,
                     sf_error *err);
/* Rejects keys not in the NULL-terminated list (catches typos), located at
 * the key: "unknown key 'colr' (expected one of: type, colour)". */
bool sf_json_check_keys(const sf_json_value *object,
                        const char *const *allowed, sf_error *err);

SF_API_END
#endif
