/* Presets: JSON node graphs (format: docs/presets.md, schema:
 * presets/schema.json), read with located errors and put in topological
 * order. */
#include "preset_internal.h"
#include "sf_embedded.h"
#include "sf_file.h"
#include "sf_json.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static bool read_param(const sf_json_value *params, const sf_node_param *param,
                       const char *directory, sf_preset_node *node, int index, sf_error *err)
{
    float *value = node->params[index];
    memcpy(value, param->default_value, sizeof param->default_value);
    sf_json_value member = sf_json_member(params, param->name);
    if (!member.json) /* an image node without its file would sample a stale texture unit */
        return param->kind != SF_PARAM_FILE || sf_json_require(params, param->name, err);
    sf_json_range range = {param->min, param->max, false, false};
    switch (param->kind) {
    case SF_PARAM_NUMBER:
        return sf_json_get_number(params, param->name, &range, &value[0], err);
    case SF_PARAM_INTEGER: {
        int whole = (int)value[0];
        bool ok = sf_json_get_int(params, param->name, (int)param->min, (int)param->max,
                                  &whole, err);
        value[0] = (float)whole;
        return ok;
    }
    case SF_PARAM_COLOUR: {
        sf_json_range unit = {0, 1, false, false};
        return sf_json_get_vector(params, param->name, 3, &unit, value, err);
    }
    case SF_PARAM_VECTOR2:
        return sf_json_get_vector(params, param->name, 2, &range, value, err);
    case SF_PARAM_CHOICE: {
        int choice = (int)value[0];
        bool ok = sf_json_get_choice(params, param->name, param->choices, &choice, err);
        value[0] = (float)choice;
        return ok;
    }
    case SF_PARAM_FILE: {
        const char *file = NULL;
        if (!sf_json_get_string(params, param->name, &file, err))
            return false;
        sf_file_join(directory, file, node->file, sizeof node->file);
        /* Checked now, so the message points into the preset. */
        sf_error why;
        int fd = sf_file_open_input(node->file, SF_INPUT_IMAGE, NULL, &why);
        if (fd < 0)
            return sf_json_error_at(&member, err, "%s", why.message);
        close(fd);
        return true;
    }
    }
    return sf_json_error_at(&member, err, "parameter kind not handled");
}

static int find_node(const sf_preset *preset, const char *id)
{
    for (int i = 0; i < preset->node_count; i++)
        if (strcmp(preset->nodes[i].id, id) == 0)
            return i;
    return -1;
}

/* "NODE.PARAM", as drives and scripts name a node's parameter: the node's
 * index (-1: no node has that id) and the parameter's (-1: the node has no
 * parameter of that name). */
static void find_node_param(const sf_preset *preset, const char *name, int *node, int *param)
{
    const char *dot = strchr(name, '.');
    size_t id_length = dot ? (size_t)(dot - name) : strlen(name);
    char id[64] = "";
    if (id_length < sizeof id)
        snprintf(id, sizeof id, "%.*s", (int)id_length, name);
    *node = find_node(preset, id);
    *param = -1;
    for (int k = 0; *node >= 0 && dot && k < SF_NODE_MAX_PARAMS &&
                    preset->nodes[*node].type->params[k].name; k++)
        if (strcmp(preset->nodes[*node].type->params[k].name, dot + 1) == 0)
            *param = k;
}

/* Appends ", name" (just "name" first) to a list for a message. */
static void append_name(char *list, size_t size, const char *name)
{
    size_t used = strlen(list);
    snprintf(list + used, size - used, "%s%s", used ? ", " : "", name);
}

/* The key lists for sf_json_check_keys come from the descriptor. */
static bool check_param_keys(const sf_json_value *params, const sf_node_type *type,
                             sf_error *err)
{
    const char *names[SF_NODE_MAX_PARAMS + 1] = {NULL};
    for (int i = 0; i < SF_NODE_MAX_PARAMS && type->params[i].name; i++)
        names[i] = type->params[i].name;
    return sf_json_check_keys(params, names, err);
}

static bool check_input_keys(const sf_json_value *inputs, const sf_node_type *type,
                             sf_error *err)
{
    const char *names[SF_NODE_MAX_INPUTS + 1] = {NULL};
    for (int i = 0; i < SF_NODE_MAX_INPUTS && type->inputs[i].name; i++)
        names[i] = type->inputs[i].name;
    return sf_json_check_keys(inputs, names, err);
}

/* A node's type and parameters; its inputs once every id is known. */
static bool read_node(const sf_json_value *node_json, const char *id, const char *directory,
                      sf_preset_node *node, sf_error *err)
{
    static const char *const keys[] = {"type", "params", "inputs", NULL};
    snprintf(node->id, sizeof node->id, "%s", id);
    if (strlen(id) >= sizeof node->id)
        return sf_json_error_at(node_json, err, "node id longer than %d characters",
                                (int)sizeof node->id - 1);
    const char *type_name = NULL;
    sf_json_value params;
    if (!(sf_json_expect_object(node_json, err) && sf_json_check_keys(node_json, keys, err) &&
          sf_json_require(node_json, "type", err) &&
          sf_json_get_string(node_json, "type", &type_name, err)))
        return false;
    node->type = sf_node_type_find(type_name);
    if (!node->type) {
        char known[1024] = "";
        for (int i = 0; i < sf_node_type_count(); i++)
            append_name(known, sizeof known, sf_node_type_at(i)->name);
        sf_json_value type = sf_json_member(node_json, "type");
        return sf_json_error_at(&type, err, "unknown node type \"%s\" (expected one of: %s)",
                                type_name, known);
    }
    if (!sf_json_get_object(node_json, "params", &params, err) ||
        !check_param_keys(&params, node->type, err))
        return false;
    for (int i = 0; i < SF_NODE_MAX_PARAMS && node->type->params[i].name; i++)
        if (!read_param(&params, &node->type->params[i], directory, node, i, err))
            return false;
    return true;
}

static bool read_inputs(const sf_json_value *node_json, sf_preset *preset, sf_preset_node *node,
                        sf_error *err)
{
    sf_json_value inputs;
    if (!sf_json_get_object(node_json, "inputs", &inputs, err) ||
        !check_input_keys(&inputs, node->type, err))
        return false;
    for (int i = 0; i < SF_NODE_MAX_INPUTS; i++) {
        node->inputs[i] = -1;
        const sf_node_input *input = &node->type->inputs[i];
        if (!input->name)
            continue;
        const char *source = NULL;
        sf_json_value member = sf_json_member(&inputs, input->name);
        if (!sf_json_get_string(&inputs, input->name, &source, err))
            return false;
        if (!source) {
            if (!input->optional)
                return sf_json_error_at(node_json, err, "node \"%s\" (%s) needs input \"%s\"",
                                        node->id, node->type->name, input->name);
            continue;
        }
        node->inputs[i] = find_node(preset, source);
        if (node->inputs[i] < 0)
            return sf_json_error_at(&member, err, "no node \"%s\" in this preset", source);
    }
    return true;
}

/* Depth-first topological order; a node met again while on the stack
 * closes a cycle. */
static bool visit(sf_preset *preset, int index, char *state, int *count,
                  const sf_json_value *nodes_json, sf_error *err)
{
    if (state[index] == 2)
        return true;
    if (state[index] == 1) {
        sf_json_value node = sf_json_member(nodes_json, preset->nodes[index].id);
        return sf_json_error_at(&node, err, "node \"%s\" is part of a cycle (a node's inputs "
                                "must not lead back to it)", preset->nodes[index].id);
    }
    state[index] = 1;
    for (int i = 0; i < SF_NODE_MAX_INPUTS; i++)
        if (preset->nodes[index].inputs[i] >= 0 &&
            !visit(preset, preset->nodes[index].inputs[i], state, count, nodes_json, err))
            return false;
    state[index] = 2;
    preset->order[(*count)++] = index;
    return true;
}

static bool read_outputs(const sf_json_value *outputs, sf_preset *preset, sf_error *err)
{
    const char *names[SF_CHANNEL_COUNT + 1] = {NULL};
    for (int c = 0; c < SF_CHANNEL_COUNT; c++) {
        names[c] = sf_channel_name((sf_channel)c);
        preset->outputs[c] = -1;
    }
    if (!sf_json_check_keys(outputs, names, err))
        return false;
    for (int c = 0; c < SF_CHANNEL_COUNT; c++) {
        const char *source = NULL;
        if (!sf_json_get_string(outputs, names[c], &source, err))
            return false;
        if (!source)
            continue;
        preset->outputs[c] = find_node(preset, source);
        if (preset->outputs[c] < 0) {
            sf_json_value member = sf_json_member(outputs, names[c]);
            return sf_json_error_at(&member, err, "no node \"%s\" in this preset", source);
        }
    }
    return true;
}

static bool read_skin(const sf_json_value *skin, sf_preset *preset, sf_error *err)
{
    const char *names[SF_SKIN_KEY_COUNT + 1] = {NULL};
    for (int k = 0; k < SF_SKIN_KEY_COUNT; k++)
        names[k] = sf_skin_key_name((sf_skin_key)k);
    if (!sf_json_check_keys(skin, names, err))
        return false;
    /* As scene files take them (docs/scene.md); the thesis's values only
     * need to be non-negative here. */
    sf_json_range ranges[SF_SKIN_KEY_COUNT];
    for (int k = 0; k < SF_SKIN_KEY_COUNT; k++)
        ranges[k] = (sf_json_range){0, INFINITY, false, false};
    ranges[SF_SKIN_SCATTER_RADIUS] = sf_skin_scatter_radius_range;
    ranges[SF_SKIN_ROUGHNESS] = sf_skin_roughness_range;
    ranges[SF_SKIN_IOR] = sf_skin_ior_range;
    for (int k = 0; k < SF_SKIN_KEY_COUNT; k++) {
        if (!sf_json_member(skin, names[k]).json)
            continue;
        int components = sf_skin_key_components((sf_skin_key)k);
        if (!(components == 1
                  ? sf_json_get_number(skin, names[k], &ranges[k], preset->skin[k], err)
                  : sf_json_get_vector(skin, names[k], components, &ranges[k],
                                       preset->skin[k], err)))
            return false;
        preset->skin_set |= 1u << k;
    }
    return true;
}

int sf_param_components(const sf_node_param *param)
{
    return param->kind == SF_PARAM_COLOUR ? 3 : param->kind == SF_PARAM_VECTOR2 ? 2 : 1;
}

/* Writes a parameter's value into every node parameter it drives: numbers
 * take it as it is, colours as a grey. */
static void drive_targets(sf_preset *preset, const sf_preset_parameter *parameter)
{
    for (int t = 0; t < parameter->target_count; t++) {
        sf_preset_node *node = &preset->nodes[parameter->targets[t].node];
        int param = parameter->targets[t].param;
        for (int c = 0; c < sf_param_components(&node->type->params[param]); c++)
            node->params[param][c] = parameter->value;
    }
}

int sf_preset_driver(const sf_preset *preset, int node, int param)
{
    for (int i = 0; i < preset->parameter_count; i++)
        for (int t = 0; t < preset->parameters[i].target_count; t++)
            if (preset->parameters[i].targets[t].node == node &&
                preset->parameters[i].targets[t].param == param)
                return i;
    return -1;
}

/* "parameters": {"skin_tone": {"value": 0.35, "min": 0, "max": 1,
 *                              "drives": ["tone.colour"]}} */
static bool read_parameters(const sf_json_value *parameters, sf_preset *preset, sf_error *err)
{
    static const char *const keys[] = {"value", "min", "max", "drives", "description", NULL};
    static const sf_json_range any = {-INFINITY, INFINITY, false, false};
    const char *name;
    json_t *unused;
    json_object_foreach(parameters->json, name, unused) {
        (void)unused;
        sf_json_value json = sf_json_member(parameters, name);
        if (preset->parameter_count == SF_PRESET_MAX_PARAMETERS)
            return sf_json_error_at(&json, err, "more than %d parameters",
                                    SF_PRESET_MAX_PARAMETERS);
        sf_preset_parameter *parameter = &preset->parameters[preset->parameter_count++];
        snprintf(parameter->name, sizeof parameter->name, "%s", name);
        parameter->min = 0, parameter->max = 1;
        sf_json_value drives;
        const char *description = NULL;
        if (!(sf_json_expect_object(&json, err) && sf_json_check_keys(&json, keys, err) &&
              sf_json_get_number(&json, "min", &any, &parameter->min, err) &&
              sf_json_get_number(&json, "max", &any, &parameter->max, err) &&
              sf_json_get_string(&json, "description", &description, err) &&
              sf_json_require(&json, "value", err) && sf_json_require(&json, "drives", err) &&
              sf_json_get_array(&json, "drives", &drives, err)))
            return false;
        sf_json_range range = {parameter->min, parameter->max, false, false};
        if (!sf_json_get_number(&json, "value", &range, &parameter->value, err))
            return false;
        size_t count = json_array_size(drives.json);
        if (count == 0 || count > SF_PARAMETER_MAX_TARGETS)
            return sf_json_error_at(&drives, err, "expected 1 to %d \"NODE.PARAM\" names",
                                    SF_PARAMETER_MAX_TARGETS);
        for (size_t i = 0; i < count; i++) {
            sf_json_value target = sf_json_element(&drives, (int)i);
            const char *text = json_string_value(target.json);
            int node = -1, param = -1;
            if (text)
                find_node_param(preset, text, &node, &param);
            sf_param_kind kind = param >= 0 ? preset->nodes[node].type->params[param].kind : 0;
            if (param < 0 || (kind != SF_PARAM_NUMBER && kind != SF_PARAM_COLOUR))
                return sf_json_error_at(&target, err, "expected \"NODE.PARAM\" naming a number "
                                        "or colour parameter of a node of this preset");
            parameter->targets[parameter->target_count].node = node;
            parameter->targets[parameter->target_count++].param = param;
        }
        drive_targets(preset, parameter);
    }
    return true;
}

bool sf_preset_set_parameter(sf_preset *preset, const char *name, float value, sf_error *err)
{
    for (int i = 0; i < preset->parameter_count; i++) {
        sf_preset_parameter *parameter = &preset->parameters[i];
        if (strcmp(parameter->name, name) != 0)
            continue;
        if (!(value >= parameter->min && value <= parameter->max))
            return sf_error_set(err, "%s: parameter %s: expected a number in [%g, %g], got %g",
                                preset->path, name, parameter->min, parameter->max, value);
        parameter->value = value;
        drive_targets(preset, parameter);
        return true;
    }
    char names[512] = "";
    for (int i = 0; i < preset->parameter_count; i++)
        append_name(names, sizeof names, preset->parameters[i].name);
    return sf_error_set(err, "%s: no parameter '%s' (the preset has: %s)", preset->path, name,
                        preset->parameter_count ? names : "none");
}

bool sf_preset_set_node_parameter(sf_preset *preset, const char *node_dot_param,
                                  const float *values, int count, sf_error *err)
{
    int node, param;
    find_node_param(preset, node_dot_param, &node, &param);
    char names[1024] = "";
    if (node < 0) {
        for (int i = 0; i < preset->node_count; i++)
            append_name(names, sizeof names, preset->nodes[i].id);
        return sf_error_set(err, "%s: no node '%.*s' (the preset has: %s)", preset->path,
                            (int)strcspn(node_dot_param, "."), node_dot_param, names);
    }
    const sf_node_type *type = preset->nodes[node].type;
    if (param < 0) {
        const char *dot = strchr(node_dot_param, '.');
        for (int k = 0; k < SF_NODE_MAX_PARAMS && type->params[k].name; k++)
            append_name(names, sizeof names, type->params[k].name);
        return sf_error_set(err, "%s: node '%s' (%s) has no parameter '%s' (it has: %s)",
                            preset->path, preset->nodes[node].id, type->name,
                            dot ? dot + 1 : "", names);
    }
    /* The driving parameter would overwrite it, and saving skips it. */
    int driver = sf_preset_driver(preset, node, param);
    if (driver >= 0)
        return sf_error_set(err, "%s: %s is driven by parameter '%s' (set that instead)",
                            preset->path, node_dot_param, preset->parameters[driver].name);
    const sf_node_param *info = &type->params[param];
    int components = sf_param_components(info);
    if (info->kind == SF_PARAM_FILE)
        return sf_error_set(err, "%s: %s is an image file, not a number", preset->path,
                            node_dot_param);
    if (count != components)
        return sf_error_set(err, "%s: %s: expected %d number%s, got %d", preset->path,
                            node_dot_param, components, components == 1 ? "" : "s", count);
    /* The ranges the loader checks (read_param). */
    float min = info->min, max = info->max;
    const char *what = info->kind == SF_PARAM_INTEGER ? "an integer" : "a number";
    if (info->kind == SF_PARAM_COLOUR)
        min = 0, max = 1;
    if (info->kind == SF_PARAM_CHOICE) {
        int choices = 0;
        for (; info->choices[choices]; choices++)
            append_name(names, sizeof names, info->choices[choices]);
        min = 0, max = (float)(choices - 1), what = "a choice index";
    }
    float checked[4];
    for (int c = 0; c < count; c++) {
        bool whole = info->kind == SF_PARAM_INTEGER || info->kind == SF_PARAM_CHOICE;
        checked[c] = whole ? roundf(values[c]) : values[c];
        if (!(checked[c] >= min && checked[c] <= max))
            return sf_error_set(err, "%s: %s: expected %s in [%g, %g]%s%s%s, got %g",
                                preset->path, node_dot_param, what, min, max,
                                names[0] ? " (" : "", names, names[0] ? ")" : "", values[c]);
    }
    memcpy(preset->nodes[node].params[param], checked, sizeof checked[0] * (size_t)count);
    return true;
}

/* "profile": [{"variance_mm2": 0.0064, "weight": [0.233, 0.455, 0.649]},
 * ...]: skin mode's diffusion profile, Gaussians of increasing variance at
 * scatter radius 1 mm whose weights sum to 1 in each channel (so the skin
 * neither gains nor loses light). */
static bool read_profile(const sf_json_value *profile, sf_preset *preset, sf_error *err)
{
    if (!profile->json)
        return true;
    int count = (int)json_array_size(profile->json);
    if (count < 1 || count > SF_PROFILE_MAX_GAUSSIANS)
        return sf_json_error_at(profile, err, "expected 1 to %d Gaussians, got %d",
                                SF_PROFILE_MAX_GAUSSIANS, count);
    static const char *const keys[] = {"variance_mm2", "weight", NULL};
    static const sf_json_range variance = {0, 1e4, true, false};
    static const sf_json_range weight = {0, 1, false, false};
    sf_diffusion_profile *out = &preset->profile;
    for (int g = 0; g < count; g++) {
        sf_json_value gaussian = sf_json_element(profile, g);
        if (!(sf_json_expect_object(&gaussian, err) && sf_json_check_keys(&gaussian, keys, err) &&
              sf_json_require(&gaussian, "variance_mm2", err) &&
              sf_json_get_number(&gaussian, "variance_mm2", &variance, &out->variance_mm2[g],
                                 err) &&
              sf_json_require(&gaussian, "weight", err) &&
              sf_json_get_vector(&gaussian, "weight", 3, &weight, out->weight[g], err)))
            return false;
        if (g > 0 && out->variance_mm2[g] <= out->variance_mm2[g - 1]) {
            sf_json_value value = sf_json_member(&gaussian, "variance_mm2");
            return sf_json_error_at(&value, err, "expected a variance above the previous "
                                    "Gaussian's (%g mm^2): each is the last one blurred further",
                                    out->variance_mm2[g - 1]);
        }
    }
    for (int c = 0; c < 3; c++) {
        double sum = 0;
        for (int g = 0; g < count; g++)
            sum += out->weight[g][c];
        if (fabs(sum - 1) > 1e-3)
            return sf_json_error_at(profile, err, "the %c weights sum to %g, expected 1",
                                    "RGB"[c], sum);
    }
    out->count = count;
    return true;
}

static bool read_preset(const sf_json_doc *doc, sf_preset *preset, sf_error *err)
{
    static const char *const keys[] = {"name", "description", "resolution", "seed", "shading",
                                       "skin", "profile", "parameters", "nodes", "outputs",
                                       NULL};
    const char *shadings[SF_SHADING_COUNT + 1] = {NULL};
    for (int i = 0; i < SF_SHADING_COUNT; i++)
        shadings[i] = sf_shading_name((sf_shading)i);
    sf_json_value root = sf_json_root(doc), nodes, outputs, skin, profile;
    const char *name = NULL, *description = NULL;
    int seed = 1;
    preset->resolution = 2048;
    if (!(sf_json_expect_object(&root, err) && sf_json_check_keys(&root, keys, err) &&
          sf_json_require(&root, "name", err) && sf_json_get_string(&root, "name", &name, err) &&
          sf_json_get_string(&root, "description", &description, err) &&
          sf_json_get_int(&root, "resolution", 16, 16384, &preset->resolution, err) &&
          sf_json_get_int(&root, "seed", 0, 2147483647, &seed, err) &&
          sf_json_get_choice(&root, "shading", shadings, &preset->shading, err) &&
          sf_json_get_object(&root, "skin", &skin, err) && read_skin(&skin, preset, err) &&
          sf_json_get_array(&root, "profile", &profile, err) &&
          read_profile(&profile, preset, err) &&
          sf_json_require(&root, "nodes", err) &&
          sf_json_get_object(&root, "nodes", &nodes, err) &&
          sf_json_require(&root, "outputs", err) &&
          sf_json_get_object(&root, "outputs", &outputs, err)))
        return false;
    snprintf(preset->name, sizeof preset->name, "%s", name);
    preset->seed = (uint32_t)seed;

    char directory[4096];
    sf_file_dirname(preset->path, directory, sizeof directory);
    const char *id;
    json_t *value;
    json_object_foreach(nodes.json, id, value) {
        if (preset->node_count == SF_PRESET_MAX_NODES)
            return sf_json_error_at(&nodes, err, "more than %d nodes", SF_PRESET_MAX_NODES);
        sf_json_value node_json = sf_json_member(&nodes, id);
        if (!read_node(&node_json, id, directory, &preset->nodes[preset->node_count++], err))
            return false;
    }
    for (int i = 0; i < preset->node_count; i++) {
        sf_json_value node_json = sf_json_member(&nodes, preset->nodes[i].id);
        if (!read_inputs(&node_json, preset, &preset->nodes[i], err))
            return false;
    }
    char state[SF_PRESET_MAX_NODES] = {0};
    int count = 0;
    for (int i = 0; i < preset->node_count; i++)
        if (!visit(preset, i, state, &count, &nodes, err))
            return false;
    sf_json_value parameters;
    return read_outputs(&outputs, preset, err) &&
           sf_json_get_object(&root, "parameters", &parameters, err) &&
           read_parameters(&parameters, preset, err);
}

sf_preset *sf_preset_from_doc(const sf_json_doc *doc, sf_error *err)
{
    sf_preset *preset = calloc(1, sizeof *preset);
    if (!preset)
        return sf_error_set(err, "out of memory"), NULL;
    snprintf(preset->path, sizeof preset->path, "%s", doc->path);
    preset->shading = -1;
    if (!read_preset(doc, preset, err)) {
        free(preset);
        return NULL;
    }
    return preset;
}

sf_preset *sf_preset_load(const char *path, sf_error *err)
{
    sf_json_doc doc;
    if (!sf_json_doc_load(path, &doc, err))
        return NULL;
    sf_preset *preset = sf_preset_from_doc(&doc, err);
    sf_json_doc_free(&doc);
    return preset;
}

sf_preset *sf_preset_load_builtin(const char *name, sf_error *err)
{
    char file[128], label[160];
    snprintf(file, sizeof file, "presets/%s.json", name);
    snprintf(label, sizeof label, "%s (built in)", file);
    const char *text = sf_embedded_file(file, NULL);
    if (!text)
        return sf_error_set(err, "no built-in preset '%s'", name), NULL;
    sf_json_doc doc;
    if (!sf_json_doc_parse(label, text, &doc, err))
        return NULL;
    sf_preset *preset = sf_preset_from_doc(&doc, err);
    sf_json_doc_free(&doc);
    if (preset)
        preset->builtin = true; /* path is the label for messages, not a file */
    return preset;
}

void sf_preset_free(sf_preset *preset)
{
    free(preset);
}

const char *sf_preset_name(const sf_preset *preset)
{
    return preset->name;
}

int sf_preset_resolution(const sf_preset *preset)
{
    return preset->resolution;
}

uint32_t sf_preset_seed(const sf_preset *preset)
{
    return preset->seed;
}

void sf_preset_skin(const sf_preset *preset, sf_texture_set *set)
{
    memcpy(set->skin, preset->skin, sizeof set->skin);
    set->skin_set = preset->skin_set;
    set->profile = preset->profile;
    set->shading = preset->shading;
}

int sf_preset_parameter_count(const sf_preset *preset)
{
    return preset->parameter_count;
}

sf_preset_parameter_info sf_preset_parameter_at(const sf_preset *preset, int index)
{
    const sf_preset_parameter *parameter = &preset->parameters[index];
    sf_preset_parameter_info info = {parameter->name, parameter->value, parameter->min,
                                     parameter->max};
    return info;
}

int sf_preset_node_count(const sf_preset *preset)
{
    return preset->node_count;
}

const char *sf_preset_node_id(const sf_preset *preset, int node)
{
    return preset->nodes[node].id;
}

const sf_node_type *sf_preset_node_type(const sf_preset *preset, int node)
{
    return preset->nodes[node].type;
}

float *sf_preset_node_values(sf_preset *preset, int node, int param)
{
    return preset->nodes[node].params[param];
}

void sf_preset_set_skin(sf_preset *preset, sf_skin_key key, const float *value)
{
    memcpy(preset->skin[key], value, sizeof(float) * (size_t)sf_skin_key_components(key));
    preset->skin_set |= 1u << key;
}

const char *sf_preset_path(const sf_preset *preset)
{
    return preset->builtin ? NULL : preset->path;
}
