/* Saving an edited preset into its file (sf_preset_save). The file's text is
 * edited value by value rather than written anew, so whatever the artist
 * wrote around the values (order, spacing, descriptions, keys left at their
 * defaults) stays theirs. An edit replaces a byte range of the old text (an
 * insertion replaces an empty one); the edits come from comparing the
 * preset with the file loaded as it is now, and the same comparison, run on
 * the saved text loaded again, must find nothing left to edit. */
#include "preset_internal.h"
#include "sf_embedded.h"
#include "sf_file.h"
#include "sf_json.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

/* --- Text ------------------------------------------------------------------- */

/* A growing string. A failed allocation is remembered and reported once,
 * when the text is used. */
typedef struct text {
    char *data;
    size_t length, capacity;
    bool failed;
} text;

static void add(text *out, const char *bytes, size_t length)
{
    if (out->failed || length == 0)
        return;
    if (out->length + length + 1 > out->capacity) {
        size_t capacity = (out->length + length + 1) * 2;
        char *grown = realloc(out->data, capacity);
        if (!grown) {
            out->failed = true;
            return;
        }
        out->data = grown;
        out->capacity = capacity;
    }
    memcpy(out->data + out->length, bytes, length);
    out->length += length;
    out->data[out->length] = '\0';
}

/* For numbers and keys: short pieces. */
static void add_format(text *out, const char *format, ...) __attribute__((format(printf, 2, 3)));
static void add_format(text *out, const char *format, ...)
{
    char piece[256];
    va_list args;
    va_start(args, format);
    vsnprintf(piece, sizeof piece, format, args);
    va_end(args);
    add(out, piece, strlen(piece));
}

/* --- Values as text ----------------------------------------------------------- */

/* The shortest decimal that reads back as the same float (9 digits always
 * do). */
static void format_number(float value, char *out, size_t size)
{
    for (int digits = 1; digits <= 9; digits++) {
        snprintf(out, size, "%.*g", digits, value);
        if (strtof(out, NULL) == value)
            return;
    }
}

/* One number, or several as a JSON array. */
static void format_numbers(const float *value, int components, char *out, size_t size)
{
    if (components == 1) {
        format_number(value[0], out, size);
        return;
    }
    size_t used = (size_t)snprintf(out, size, "[");
    for (int c = 0; c < components && used < size; c++) {
        char number[32];
        format_number(value[c], number, sizeof number);
        used += (size_t)snprintf(out + used, size - used, "%s%s", c ? ", " : "", number);
    }
    if (used < size)
        snprintf(out + used, size - used, "]");
}

/* A node parameter's value as a preset spells it. */
static void format_value(const sf_node_param *param, const float *value, char *out, size_t size)
{
    int components = sf_param_components(param);
    long whole = lroundf(value[0]);
    int choices = 0;
    while (param->kind == SF_PARAM_CHOICE && param->choices[choices])
        choices++;
    if (param->kind == SF_PARAM_INTEGER) {
        snprintf(out, size, "%ld", whole);
    } else if (param->kind == SF_PARAM_CHOICE && whole >= 0 && whole < choices) {
        snprintf(out, size, "\"%s\"", param->choices[whole]);
    } else {
        /* A choice index out of range stays a number, which the check of the
         * saved text then refuses, located. */
        format_numbers(value, components, out, size);
    }
}

static bool same_value(const sf_node_param *param, const float *a, const float *b)
{
    for (int c = 0; c < sf_param_components(param); c++)
        if (a[c] != b[c])
            return false;
    return true;
}

/* --- Edits -------------------------------------------------------------------- */

typedef struct edit {
    size_t start, end;        /* the bytes of the old text replaced */
    size_t at, length;        /* what replaces them, in the edits' bytes */
    int order;                /* keeps edits at one offset in the order made */
    sf_json_value value;      /* what is edited, for a message */
} edit;

typedef struct edits {
    const sf_json_doc *doc;   /* the text edited */
    edit *list;
    int count, capacity;
    text bytes;
    bool failed;              /* out of memory */
} edits;

/* Starts an edit of [start, end); its new bytes are what is added to
 * out->bytes until end_edit. */
static void begin_edit(edits *out, const sf_json_value *value, size_t start, size_t end)
{
    if (out->count == out->capacity) {
        int capacity = out->capacity ? out->capacity * 2 : 64;
        edit *grown = realloc(out->list, sizeof *grown * (size_t)capacity);
        if (!grown) {
            out->failed = true;
            return;
        }
        out->list = grown;
        out->capacity = capacity;
    }
    edit *e = &out->list[out->count];
    *e = (edit){start, end, out->bytes.length, 0, out->count, *value};
    out->count++;
}

static void end_edit(edits *out)
{
    if (out->count > 0 && !out->failed) {
        edit *e = &out->list[out->count - 1];
        e->length = out->bytes.length - e->at;
    }
}

/* One value to write into an object: its key and its new text. */
typedef struct member {
    const char *key;
    const char *value;
} member;

enum { MAX_MEMBERS = 16 };
_Static_assert((int)SF_NODE_MAX_PARAMS <= MAX_MEMBERS && (int)SF_SKIN_KEY_COUNT <= MAX_MEMBERS,
               "a node's parameters and the skin keys fit one object's members");

/* Inserts members after the last member of `object`, joined on as its
 * members are: with the text between its last two (", " on one line, or a
 * line break and the indentation), or for a lone member with ", " or, when
 * it is on a line of its own, the line break and indentation before it; key
 * and value are separated as in its last member. An empty object gets them
 * right after its '{'. */
static void insert_members(edits *out, const sf_json_value *object, const member *members,
                           int count)
{
    if (count == 0)
        return;
    const char *source = out->doc->text;
    sf_json_span span;
    sf_json_find_span(source, &object->path, &span);
    const char *last_key = NULL, *previous_key = NULL, *key;
    json_t *unused;
    json_object_foreach(object->json, key, unused) {
        (void)unused;
        previous_key = last_key;
        last_key = key;
    }
    size_t at = span.start + 1;
    const char *comma = "", *spacing = ", ", *colon = ": ";
    size_t spacing_length = 2, colon_length = 2;
    if (last_key) {
        sf_json_value last = sf_json_member(object, last_key);
        sf_json_span value;
        sf_json_find_span(source, &last.path, &value);
        at = value.end;
        size_t key_end = value.start;
        while (strchr(" \t\r\n:", source[key_end - 1]))
            key_end--;
        colon = source + key_end;
        colon_length = value.start - key_end;
        size_t after = span.start + 1;
        if (previous_key) {
            sf_json_value previous = sf_json_member(object, previous_key);
            sf_json_span previous_span;
            sf_json_find_span(source, &previous.path, &previous_span);
            after = previous_span.end;
        }
        spacing = source + after;
        spacing_length = strspn(spacing, " \t\r\n,");
        if (!previous_key) {
            comma = ",";
            if (!memchr(spacing, '\n', spacing_length))
                spacing = " ", spacing_length = 1;
        }
    }
    begin_edit(out, object, at, at);
    for (int i = 0; i < count; i++) {
        if (last_key || i > 0) {
            add(&out->bytes, comma, strlen(comma));
            add(&out->bytes, spacing, spacing_length);
        }
        add_format(&out->bytes, "\"%s\"", members[i].key);
        add(&out->bytes, colon, colon_length);
        add(&out->bytes, members[i].value, strlen(members[i].value));
    }
    end_edit(out);
}

/* Writes members into the object parent[key]: replaces the values it has,
 * inserts the others; creates the object when parent lacks it. */
static void write_object(edits *out, const sf_json_value *parent, const char *key,
                         const member *members, int count)
{
    if (count == 0)
        return;
    sf_json_value object = sf_json_member(parent, key);
    if (!object.json) {
        text created = {0};
        add(&created, "{", 1);
        for (int i = 0; i < count; i++)
            add_format(&created, "%s\"%s\": %s", i ? ", " : "", members[i].key,
                       members[i].value);
        add(&created, "}", 1);
        member whole = {key, created.data};
        if (!created.failed)
            insert_members(out, parent, &whole, 1);
        out->failed |= created.failed;
        free(created.data);
        return;
    }
    member missing[MAX_MEMBERS];
    int missing_count = 0;
    for (int i = 0; i < count; i++) {
        sf_json_value value = sf_json_member(&object, members[i].key);
        sf_json_span span;
        if (!value.json) {
            missing[missing_count++] = members[i];
            continue;
        }
        sf_json_find_span(out->doc->text, &value.path, &span);
        begin_edit(out, &value, span.start, span.end);
        add(&out->bytes, members[i].value, strlen(members[i].value));
        end_edit(out);
    }
    insert_members(out, &object, missing, missing_count);
}

/* An image file parameter, when the text saved into `folder` must name the
 * preset's file anew (a save into another folder, where the written
 * relative path would miss it): the path from there as a JSON string,
 * malloc'd; NULL when the written path still names the same file. */
static char *rebased_file(const sf_json_value *params, const sf_node_param *param,
                          const sf_preset_node *node, const char *folder)
{
    sf_json_value value = sf_json_member(params, param->name);
    const char *written = json_string_value(value.json);
    char resolved[4096], relative[4096];
    if (written) {
        sf_file_join(folder, written, resolved, sizeof resolved);
        if (sf_file_same(resolved, node->file))
            return NULL;
    }
    /* Unresolvable: the path as loaded, which the check of the saved text
     * then refuses, located. */
    if (!sf_file_relative(node->file, folder, relative, sizeof relative))
        snprintf(relative, sizeof relative, "%s", node->file);
    json_t *string = json_string(relative);
    char *encoded = string ? json_dumps(string, JSON_ENCODE_ANY) : NULL;
    json_decref(string);
    return encoded;
}

/* The edits that make out->doc (loaded as `file`) hold the preset's
 * values, as a file in `folder`. A node parameter a named parameter drives
 * comes from that parameter, so only the parameter's "value" is written
 * for it. */
static void collect_edits(edits *out, const sf_preset *file, const sf_preset *preset,
                          const char *folder)
{
    sf_json_value root = sf_json_root(out->doc);
    sf_json_value nodes = sf_json_member(&root, "nodes");
    for (int n = 0; n < preset->node_count; n++) {
        const sf_preset_node *node = &preset->nodes[n];
        sf_json_value node_json = sf_json_member(&nodes, node->id);
        sf_json_value params = sf_json_member(&node_json, "params");
        member members[MAX_MEMBERS];
        char values[MAX_MEMBERS][64];
        char *files[MAX_MEMBERS] = {0};
        int count = 0;
        for (int p = 0; p < SF_NODE_MAX_PARAMS && node->type->params[p].name; p++) {
            const sf_node_param *param = &node->type->params[p];
            if (param->kind == SF_PARAM_FILE) {
                files[count] = rebased_file(&params, param, node, folder);
                if (files[count])
                    members[count] = (member){param->name, files[count]}, count++;
                continue;
            }
            if (sf_preset_driver(file, n, p) >= 0 ||
                same_value(param, node->params[p], file->nodes[n].params[p]))
                continue;
            format_value(param, node->params[p], values[count], sizeof values[count]);
            members[count] = (member){param->name, values[count]};
            count++;
        }
        write_object(out, &node_json, "params", members, count);
        for (int i = 0; i < count; i++)
            free(files[i]);
    }

    sf_json_value parameters = sf_json_member(&root, "parameters");
    for (int i = 0; i < preset->parameter_count; i++) {
        if (preset->parameters[i].value == file->parameters[i].value)
            continue;
        char value[32];
        format_number(preset->parameters[i].value, value, sizeof value);
        member written = {"value", value};
        write_object(out, &parameters, preset->parameters[i].name, &written, 1);
    }

    member members[MAX_MEMBERS];
    char values[MAX_MEMBERS][100];
    int count = 0;
    for (int k = 0; k < SF_SKIN_KEY_COUNT; k++) {
        bool in_file = file->skin_set >> k & 1;
        int components = sf_skin_key_components((sf_skin_key)k);
        if (!(preset->skin_set >> k & 1) ||
            (in_file && memcmp(file->skin[k], preset->skin[k],
                               sizeof(float) * (size_t)components) == 0))
            continue;
        format_numbers(preset->skin[k], components, values[count], sizeof values[count]);
        members[count] = (member){sf_skin_key_name((sf_skin_key)k), values[count]};
        count++;
    }
    write_object(out, &root, "skin", members, count);
}

static int compare_edits(const void *a, const void *b)
{
    const edit *x = a, *y = b;
    if (x->start != y->start)
        return x->start < y->start ? -1 : 1;
    return x->order - y->order;
}

/* The old text with the edits made. */
static void apply_edits(edits *in, text *out)
{
    const char *source = in->doc->text;
    if (in->count > 1) /* a copy saved unedited has no list */
        qsort(in->list, (size_t)in->count, sizeof *in->list, compare_edits);
    size_t at = 0;
    for (int i = 0; i < in->count; i++) {
        const edit *e = &in->list[i];
        add(out, source + at, e->start - at);
        add(out, in->bytes.data + e->at, e->length);
        at = e->end;
    }
    add(out, source + at, strlen(source + at));
}

static void free_edits(edits *edits)
{
    free(edits->list);
    free(edits->bytes.data);
}

/* --- Saving ------------------------------------------------------------------- */

/* Edits are found node by node and parameter by parameter, so the file must
 * still have the preset's nodes and parameters. */
static bool check_same_graph(const sf_preset *file, const sf_preset *preset, sf_error *err)
{
    char change[512] = "";
    for (int n = 0; n < preset->node_count && n < file->node_count && !change[0]; n++) {
        const sf_preset_node *mine = &preset->nodes[n], *theirs = &file->nodes[n];
        if (strcmp(mine->id, theirs->id) != 0 || mine->type != theirs->type)
            snprintf(change, sizeof change, "node %d is \"%s\" (%s), was \"%s\" (%s)", n + 1,
                     theirs->id, theirs->type->name, mine->id, mine->type->name);
    }
    for (int i = 0; i < preset->parameter_count && i < file->parameter_count && !change[0]; i++)
        if (strcmp(preset->parameters[i].name, file->parameters[i].name) != 0)
            snprintf(change, sizeof change, "parameter %d is \"%s\", was \"%s\"", i + 1,
                     file->parameters[i].name, preset->parameters[i].name);
    if (!change[0] && (file->node_count != preset->node_count ||
                       file->parameter_count != preset->parameter_count))
        snprintf(change, sizeof change, "%d nodes and %d parameters, were %d and %d",
                 file->node_count, file->parameter_count, preset->node_count,
                 preset->parameter_count);
    return !change[0] ||
           sf_error_set(err, "%s: not saved: the file changed since the preset was loaded "
                        "(%s); load it again", file->path, change);
}

/* Loads the saved text again, under the target's name (so image files
 * resolve beside it and messages name it): it must load and hold every
 * value of the preset. */
static bool check_saved(const char *temp, const char *target, const sf_preset *preset,
                        sf_error *err)
{
    char *saved;
    if (!sf_file_read(temp, &saved, NULL, err))
        return false;
    sf_json_doc doc;
    bool parsed = sf_json_doc_parse(target, saved, &doc, err);
    free(saved);
    sf_preset *reloaded = parsed ? sf_preset_from_doc(&doc, err) : NULL;
    edits left = {.doc = &doc};
    bool ok = reloaded && check_same_graph(reloaded, preset, err);
    char folder[4096];
    sf_file_dirname(target, folder, sizeof folder);
    if (ok)
        collect_edits(&left, reloaded, preset, folder);
    if (!reloaded)
        sf_error_prefix(err, "not saved (the edited text would not load)");
    else if (left.failed)
        ok = sf_error_set(err, "%s: out of memory", target);
    else if (left.count > 0)
        ok = sf_json_error_at(&left.list[0].value, err, "does not read back as the "
                              "preset's value (not saved)");
    free_edits(&left);
    sf_preset_free(reloaded);
    sf_json_doc_free(&doc);
    return ok;
}

/* Beside the target, checked, then renamed over it. */
static bool write_checked(const char *target, const text *saved, const sf_preset *preset,
                          sf_error *err)
{
    char temp[4096];
    if (!sf_file_temp_path(target, temp, sizeof temp, err) ||
        !sf_file_write_temporary(temp, target, saved->data, saved->length, err))
        return false;
    if (!check_saved(temp, target, preset, err)) {
        sf_file_discard(temp);
        return false;
    }
    return sf_file_commit(temp, target, err);
}

/* A built-in preset saved under a name starts from its embedded text
 * (its path is "presets/NAME.json (built in)"). */
static bool load_builtin_text(const sf_preset *preset, sf_json_doc *doc, sf_error *err)
{
    char file[128];
    if (sscanf(preset->path, "%127s", file) != 1)
        return sf_error_set(err, "%s: no embedded text", preset->path);
    const char *text = sf_embedded_file(file, NULL);
    return text ? sf_json_doc_parse(preset->path, text, doc, err)
                : sf_error_set(err, "%s: no embedded text", preset->path);
}

bool sf_preset_save(const sf_preset *preset, const char *path, sf_error *err)
{
    if (!path && preset->builtin)
        return sf_error_set(err, "%s: a built-in preset has no file; save it under a name",
                            preset->path);
    const char *target = path ? path : preset->path;
    /* Saving as a new file starts from the preset's own. */
    bool new_file = access(target, F_OK) != 0;
    sf_json_doc doc;
    if (!(new_file && preset->builtin ? load_builtin_text(preset, &doc, err)
                                      : sf_json_doc_load(new_file ? preset->path : target, &doc,
                                                         err)))
        return false;
    sf_preset *file = sf_preset_from_doc(&doc, err);
    edits edits = {.doc = &doc};
    text saved = {0};
    bool ok = file && check_same_graph(file, preset, err);
    char folder[4096];
    sf_file_dirname(target, folder, sizeof folder);
    if (ok)
        collect_edits(&edits, file, preset, folder);
    /* Nothing differs: the file already holds the preset. */
    if (ok && (edits.count > 0 || new_file)) {
        apply_edits(&edits, &saved);
        ok = !(edits.failed || edits.bytes.failed || saved.failed)
                 ? write_checked(target, &saved, preset, err)
                 : sf_error_set(err, "%s: out of memory", target);
    }
    free(saved.data);
    free_edits(&edits);
    sf_preset_free(file);
    sf_json_doc_free(&doc);
    return ok;
}
