#include "sf_json.h"
#include "sf_file.h"

#include <float.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* --- Loading ---------------------------------------------------------------- */

static char *copy_string(const char *text, size_t length)
{
    char *copy = malloc(length + 1);
    if (copy) {
        memcpy(copy, text, length);
        copy[length] = '\0';
    }
    return copy;
}

/* Parses text of `size` bytes as the document `name`, taking text over (it
 * is freed on failure). The size, not the NUL, ends the text, so a stray
 * NUL byte in a file is a syntax error rather than a silent end. */
static bool parse(const char *name, char *text, size_t size, sf_json_doc *out,
                  sf_error *err)
{
    memset(out, 0, sizeof *out);
    json_error_t error;
    json_t *root = json_loadb(text, size, JSON_REJECT_DUPLICATES, &error);
    if (!root) {
        free(text);
        return sf_error_set_at(err, name, error.line, error.column, "%s", error.text);
    }
    char *path = copy_string(name, strlen(name));
    if (!path) {
        free(text);
        json_decref(root);
        return sf_error_set(err, "%s: out of memory", name);
    }
    out->path = path;
    out->text = text;
    out->root = root;
    return true;
}

bool sf_json_doc_load(const char *path, sf_json_doc *out, sf_error *err)
{
    char *text;
    size_t size;
    memset(out, 0, sizeof *out);
    if (!sf_file_read(path, &text, &size, err))
        return false;
    return parse(path, text, size, out, err);
}

bool sf_json_doc_parse(const char *name, const char *text, sf_json_doc *out,
                       sf_error *err)
{
    size_t size = strlen(text);
    char *copy = copy_string(text, size);
    if (!copy) {
        memset(out, 0, sizeof *out);
        return sf_error_set(err, "%s: out of memory", name);
    }
    return parse(name, copy, size, out, err);
}

void sf_json_doc_free(sf_json_doc *doc)
{
    free(doc->path);
    free(doc->text);
    json_decref(doc->root);
    memset(doc, 0, sizeof *doc);
}

/* --- Locating ------------------------------------------------------------------
 * A scanner over text jansson has already parsed and validated: it builds
 * nothing and checks nothing, it only knows where values start and end. On
 * text that is not valid JSON its answers mean nothing, but it still stops at
 * the terminating NUL and never loops. */

static size_t skip_whitespace(const char *text, size_t at)
{
    while (text[at] == ' ' || text[at] == '\t' || text[at] == '\n' ||
           text[at] == '\r')
        at++;
    return at;
}

/* text[at] is a string's opening quote: returns the offset past its closing
 * one. A backslash escapes the character after it, so \" and \\ do not end
 * the string; the hex digits of \uXXXX are plain characters. */
static size_t skip_string(const char *text, size_t at)
{
    at++;
    while (text[at] && text[at] != '"')
        at += text[at] == '\\' && text[at + 1] ? 2 : 1;
    return text[at] ? at + 1 : at;
}

/* text[at] starts a value: returns the offset just past it. */
static size_t skip_value(const char *text, size_t at)
{
    if (!text[at])
        return at;
    if (text[at] == '"')
        return skip_string(text, at);
    if (text[at] == '{' || text[at] == '[') {
        int depth = 0;
        while (text[at]) {
            if (text[at] == '"') {
                at = skip_string(text, at);
                continue;
            }
            if (text[at] == '{' || text[at] == '[')
                depth++;
            else if (text[at] == '}' || text[at] == ']')
                depth--;
            at++;
            if (depth == 0)
                break;
        }
        return at;
    }
    /* A number, true, false or null: runs up to the next delimiter. */
    do
        at++;
    while (text[at] && !strchr(" \t\r\n,]}", text[at]));
    return at;
}

/* After a value: past whitespace and a comma, to the next entry of the
 * container (or its closing bracket). */
static size_t next_entry(const char *text, size_t at)
{
    at = skip_whitespace(text, at);
    if (text[at] == ',')
        at = skip_whitespace(text, at + 1);
    return at;
}

/* text[key_at] is a member's key: returns where its value starts. */
static size_t value_after_key(const char *text, size_t key_at)
{
    size_t at = skip_whitespace(text, skip_string(text, key_at));
    if (text[at] == ':')
        at++;
    return skip_whitespace(text, at);
}

/* Whether a key as written (quotes included, escapes not yet decoded) is
 * `key`. jansson decodes it, so "col\u006fur" is "colour". */
static bool key_equals(const char *written, size_t length, const char *key)
{
    json_t *decoded = json_loadb(written, length, JSON_DECODE_ANY, NULL);
    bool equal = json_is_string(decoded) &&
                 strcmp(json_string_value(decoded), key) == 0;
    json_decref(decoded);
    return equal;
}

/* text[at] is '{': finds the member `key`; *key_at is its key's opening
 * quote. */
static bool find_member(const char *text, size_t at, const char *key,
                        size_t *key_at)
{
    at = skip_whitespace(text, at + 1);
    while (text[at] == '"') {
        if (key_equals(text + at, skip_string(text, at) - at, key)) {
            *key_at = at;
            return true;
        }
        at = next_entry(text, skip_value(text, value_after_key(text, at)));
    }
    return false;
}

/* text[at] is '[': finds element `index`. */
static bool find_element(const char *text, size_t at, int index,
                         size_t *element_at)
{
    at = skip_whitespace(text, at + 1);
    for (int i = 0; text[at] && text[at] != ']'; i++) {
        if (i == index) {
            *element_at = at;
            return true;
        }
        at = next_entry(text, skip_value(text, at));
    }
    return false;
}

/* Walks path through text. *value_at is where the value starts; *entry_at
 * where its entry in the parent does: the key for an object member (errors
 * about the key itself point there), the value for anything else. A missing
 * step stops both at the container that lacks it. Returns how many steps
 * were found, or -1 for blank text. */
static int find(const char *text, const sf_json_path *path, size_t *value_at,
                size_t *entry_at)
{
    size_t at = skip_whitespace(text, 0);
    if (!text[at])
        return -1;
    size_t entry = at;
    int depth = 0;
    for (; depth < path->depth; depth++) {
        const char *key = path->steps[depth].key;
        bool found;
        if (key)
            found = text[at] == '{' && find_member(text, at, key, &entry);
        else
            found = text[at] == '[' &&
                    find_element(text, at, path->steps[depth].index, &entry);
        if (!found) {
            entry = at;
            break;
        }
        at = key ? value_after_key(text, entry) : entry;
    }
    *value_at = at;
    *entry_at = entry;
    return depth;
}

/* Line and column of text[offset], counted as jansson counts them: only
 * "\n" starts a line, and UTF-8 continuation bytes add no column. */
static void position_of(const char *text, size_t offset, int *line,
                        int *column)
{
    *line = 1;
    *column = 1;
    for (size_t i = 0; i < offset; i++) {
        if (text[i] == '\n') {
            ++*line;
            *column = 1;
        } else if (((unsigned char)text[i] & 0xC0) != 0x80) {
            ++*column;
        }
    }
}

bool sf_json_locate(const char *text, const sf_json_path *path, int *line,
                    int *column)
{
    size_t value_at, entry_at;
    if (find(text, path, &value_at, &entry_at) < 0)
        return false;
    position_of(text, value_at, line, column);
    return true;
}

bool sf_json_find_span(const char *text, const sf_json_path *path,
                       sf_json_span *out)
{
    size_t value_at, entry_at;
    int depth = find(text, path, &value_at, &entry_at);
    if (depth < 0)
        return false;
    out->start = value_at;
    out->end = skip_value(text, value_at);
    out->depth = depth;
    return true;
}

/* --- Paths and values -------------------------------------------------------- */

static sf_json_path add_step(const sf_json_path *base, const char *key,
                             int index)
{
    sf_json_path path = *base;
    int capacity = (int)(sizeof path.steps / sizeof path.steps[0]);
    if (path.depth < capacity) {
        path.steps[path.depth].key = key;
        path.steps[path.depth].index = index;
        path.depth++;
    }
    return path;
}

sf_json_path sf_json_path_key(const sf_json_path *base, const char *key)
{
    return add_step(base, key, 0);
}

sf_json_path sf_json_path_index(const sf_json_path *base, int index)
{
    return add_step(base, NULL, index);
}

sf_json_value sf_json_root(const sf_json_doc *doc)
{
    sf_json_value root = {.doc = doc, .json = doc->root};
    return root;
}

sf_json_value sf_json_member(const sf_json_value *object, const char *key)
{
    sf_json_value member = {object->doc, json_object_get(object->json, key),
                            sf_json_path_key(&object->path, key)};
    return member;
}

sf_json_value sf_json_element(const sf_json_value *array, int index)
{
    json_t *element = index < 0 ? NULL : json_array_get(array->json, (size_t)index);
    sf_json_value value = {array->doc, element,
                           sf_json_path_index(&array->path, index)};
    return value;
}

/* --- Messages ------------------------------------------------------------------ */

/* "lights[1].intensity"; empty for the root. */
static void dotted_path(const sf_json_path *path, char *out, size_t size)
{
    size_t used = 0;
    out[0] = '\0';
    for (int i = 0; i < path->depth && used < size; i++) {
        const char *key = path->steps[i].key;
        int wrote = key ? snprintf(out + used, size - used, "%s%s",
                                   i ? "." : "", key)
                        : snprintf(out + used, size - used, "[%d]",
                                   path->steps[i].index);
        if (wrote < 0)
            break;
        used += (size_t)wrote;
    }
}

/* "FILE:LINE:COLUMN: PATH: message" for the character at offset. */
static bool report(const sf_json_doc *doc, const sf_json_path *path,
                   size_t offset, const char *message, sf_error *err)
{
    int line, column;
    char name[256];
    position_of(doc->text, offset, &line, &column);
    dotted_path(path, name, sizeof name);
    return sf_error_set_at(err, doc->path, line, column, "%s%s%s", name, name[0] ? ": " : "",
                           message);
}

bool sf_json_error_at(const sf_json_value *value, sf_error *err,
                      const char *format, ...)
{
    char message[768];
    va_list args;
    va_start(args, format);
    vsnprintf(message, sizeof message, format, args);
    va_end(args);
    size_t value_at = 0, entry_at = 0;
    find(value->doc->text, &value->path, &value_at, &entry_at);
    return report(value->doc, &value->path, value_at, message, err);
}

/* What a value is, for "got ...": a container by its kind (and size), any
 * other value as the source spells it, so the artist sees what they wrote. */
static void describe_value(const sf_json_value *value, char *out, size_t size)
{
    enum { longest_shown = 40 };
    if (!value->json) {
        snprintf(out, size, "nothing");
    } else if (json_is_object(value->json)) {
        snprintf(out, size, "an object");
    } else if (json_is_array(value->json)) {
        size_t count = json_array_size(value->json);
        snprintf(out, size, "an array of %zu value%s", count,
                 count == 1 ? "" : "s");
    } else {
        const char *text = value->doc->text;
        size_t start = 0, entry = 0;
        find(text, &value->path, &start, &entry);
        size_t length = skip_value(text, start) - start;
        if (length <= longest_shown) {
            snprintf(out, size, "%.*s", (int)length, text + start);
            return;
        }
        /* Cut at a character boundary, not inside a UTF-8 sequence. */
        size_t cut = longest_shown - 3;
        while (cut > 0 && ((unsigned char)text[start + cut] & 0xC0) == 0x80)
            cut--;
        snprintf(out, size, "%.*s...", (int)cut, text + start);
    }
}

/* "expected WHAT, got ...". */
static bool expected(const sf_json_value *value, const char *what,
                     sf_error *err)
{
    char got[64];
    describe_value(value, got, sizeof got);
    return sf_json_error_at(value, err, "expected %s, got %s", what, got);
}

void sf_json_range_describe(const char *kind, const sf_json_range *range, char *out,
                            size_t size)
{
    bool has_min = range->min != -INFINITY, has_max = range->max != INFINITY;
    if (has_min && has_max)
        snprintf(out, size, "%s in %c%g, %g%c", kind,
                 range->min_open ? '(' : '[', range->min, range->max,
                 range->max_open ? ')' : ']');
    else if (has_min)
        snprintf(out, size, "%s %s %g", kind, range->min_open ? ">" : ">=",
                 range->min);
    else if (has_max)
        snprintf(out, size, "%s %s %g", kind, range->max_open ? "<" : "<=",
                 range->max);
    else
        snprintf(out, size, "%s", kind);
}

bool sf_json_range_contains(const sf_json_range *range, double number)
{
    return (range->min_open ? number > range->min : number >= range->min) &&
           (range->max_open ? number < range->max : number <= range->max);
}

/* Index of name in the NULL-terminated list, or -1. */
static int index_of(const char *const *names, const char *name)
{
    for (int i = 0; names[i]; i++)
        if (strcmp(names[i], name) == 0)
            return i;
    return -1;
}

/* "type, direction, colour". */
static void join_names(const char *const *names, char *out, size_t size)
{
    size_t used = 0;
    out[0] = '\0';
    for (int i = 0; names[i] && used < size; i++) {
        int wrote = snprintf(out + used, size - used, "%s%s", i ? ", " : "",
                             names[i]);
        if (wrote < 0)
            break;
        used += (size_t)wrote;
    }
}

void sf_json_choices_describe(const char *const *choices, char *out, size_t size)
{
    char names[480];
    join_names(choices, names, sizeof names);
    snprintf(out, size, "one of: %s", names);
}

/* --- Readers ------------------------------------------------------------------- */

bool sf_json_expect_object(const sf_json_value *value, sf_error *err)
{
    return json_is_object(value->json) || expected(value, "an object", err);
}

/* One number, for sf_json_get_number and each element of a vector. */
static bool read_number(const sf_json_value *value, const sf_json_range *range,
                        float *out, sf_error *err)
{
    double number = json_number_value(value->json);
    /* The value must also fit a float, whatever the range allows. */
    if (!json_is_number(value->json) || !sf_json_range_contains(range, number) ||
        fabs(number) > FLT_MAX) {
        char what[128];
        sf_json_range_describe("a number", range, what, sizeof what);
        return expected(value, what, err);
    }
    *out = (float)number;
    return true;
}

bool sf_json_get_number(const sf_json_value *object, const char *key,
                        const sf_json_range *range, float *out, sf_error *err)
{
    sf_json_value member = sf_json_member(object, key);
    return !member.json || read_number(&member, range, out, err);
}

bool sf_json_get_int(const sf_json_value *object, const char *key, int min,
                     int max, int *out, sf_error *err)
{
    sf_json_value member = sf_json_member(object, key);
    if (!member.json)
        return true;
    json_int_t number = json_integer_value(member.json);
    if (!json_is_integer(member.json) || number < min || number > max) {
        char what[128];
        sf_json_range range = {min, max, false, false};
        sf_json_range_describe("an integer", &range, what, sizeof what);
        return expected(&member, what, err);
    }
    *out = (int)number;
    return true;
}

bool sf_json_get_bool(const sf_json_value *object, const char *key, bool *out,
                      sf_error *err)
{
    sf_json_value member = sf_json_member(object, key);
    if (!member.json)
        return true;
    if (!json_is_boolean(member.json))
        return expected(&member, "true or false", err);
    *out = json_is_true(member.json);
    return true;
}

bool sf_json_get_string(const sf_json_value *object, const char *key,
                        const char **out, sf_error *err)
{
    sf_json_value member = sf_json_member(object, key);
    if (!member.json)
        return true;
    if (!json_is_string(member.json))
        return expected(&member, "a string", err);
    *out = json_string_value(member.json);
    return true;
}

bool sf_json_get_choice(const sf_json_value *object, const char *key,
                        const char *const *choices, int *out, sf_error *err)
{
    const char *name = NULL;
    if (!sf_json_get_string(object, key, &name, err))
        return false;
    if (!name)
        return true;
    int index = index_of(choices, name);
    if (index < 0) {
        char what[512], got[64];
        sf_json_value member = sf_json_member(object, key);
        sf_json_choices_describe(choices, what, sizeof what);
        describe_value(&member, got, sizeof got);
        return sf_json_error_at(&member, err, "expected %s; got %s", what, got);
    }
    *out = index;
    return true;
}

bool sf_json_get_vector(const sf_json_value *object, const char *key, int n,
                        const sf_json_range *range, float *out, sf_error *err)
{
    sf_json_value member = sf_json_member(object, key);
    if (!member.json)
        return true;
    if (!json_is_array(member.json) || json_array_size(member.json) != (size_t)n) {
        char what[64];
        snprintf(what, sizeof what, "an array of %d numbers", n);
        return expected(&member, what, err);
    }
    for (int i = 0; i < n; i++) {
        sf_json_value element = sf_json_element(&member, i);
        if (!read_number(&element, range, &out[i], err))
            return false;
    }
    return true;
}

/* A member that must be an object or an array when present. */
static bool get_container(const sf_json_value *object, const char *key,
                          json_type type, sf_json_value *out, sf_error *err)
{
    *out = sf_json_member(object, key);
    if (out->json && json_typeof(out->json) != type)
        return expected(out, type == JSON_OBJECT ? "an object" : "an array",
                        err);
    return true;
}

bool sf_json_get_object(const sf_json_value *object, const char *key,
                        sf_json_value *out, sf_error *err)
{
    return get_container(object, key, JSON_OBJECT, out, err);
}

bool sf_json_get_array(const sf_json_value *object, const char *key,
                       sf_json_value *out, sf_error *err)
{
    return get_container(object, key, JSON_ARRAY, out, err);
}

bool sf_json_require(const sf_json_value *object, const char *key,
                     sf_error *err)
{
    return json_object_get(object->json, key) ||
           sf_json_error_at(object, err, "missing key '%s'", key);
}

bool sf_json_check_keys(const sf_json_value *object,
                        const char *const *allowed, sf_error *err)
{
    const char *key;
    json_t *member;
    json_object_foreach(object->json, key, member) {
        if (index_of(allowed, key) >= 0)
            continue;
        char names[512], message[768];
        join_names(allowed, names, sizeof names);
        snprintf(message, sizeof message,
                 "unknown key '%s' (expected one of: %s)", key, names);
        sf_json_path path = sf_json_path_key(&object->path, key);
        size_t value_at = 0, key_at = 0;
        find(object->doc->text, &path, &value_at, &key_at);
        return report(object->doc, &object->path, key_at, message, err);
    }
    return true;
}
