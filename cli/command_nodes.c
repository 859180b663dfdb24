/* skinforge nodes: the generator's node types, their inputs and parameters,
 * as Markdown (docs/presets.md holds this output; tests/test_cli.c checks
 * that the two agree). */
#include "cli.h"
#include "sf_node.h"

#include <stdio.h>
#include <string.h>

static const char *kind_name(sf_param_kind kind)
{
    switch (kind) {
    case SF_PARAM_NUMBER: return "number";
    case SF_PARAM_INTEGER: return "integer";
    case SF_PARAM_COLOUR: return "colour (sRGB [r, g, b])";
    case SF_PARAM_VECTOR2: return "[x, y]";
    case SF_PARAM_CHOICE: return "choice";
    case SF_PARAM_FILE: return "image file";
    }
    return "?";
}

static void print_default(const sf_node_param *param)
{
    const float *v = param->default_value;
    switch (param->kind) {
    case SF_PARAM_NUMBER: printf("%g", v[0]); break;
    case SF_PARAM_INTEGER: printf("%d", (int)v[0]); break;
    case SF_PARAM_COLOUR: printf("[%g, %g, %g]", v[0], v[1], v[2]); break;
    case SF_PARAM_VECTOR2: printf("[%g, %g]", v[0], v[1]); break;
    case SF_PARAM_CHOICE: printf("%s", param->choices[(int)v[0]]); break;
    case SF_PARAM_FILE: printf("(required)"); break;
    }
}

static void print_range(const sf_node_param *param)
{
    if (param->kind == SF_PARAM_CHOICE) {
        for (int i = 0; param->choices[i]; i++)
            printf("%s%s", i ? ", " : "", param->choices[i]);
    } else if (param->kind == SF_PARAM_NUMBER || param->kind == SF_PARAM_INTEGER ||
               param->kind == SF_PARAM_VECTOR2) {
        printf("%g to %g", param->min, param->max);
    } else if (param->kind == SF_PARAM_COLOUR) {
        printf("0 to 1");
    }
}

int sf_command_nodes(int argc, char **argv)
{
    if (argc > 0 && strcmp(argv[0], "--help") == 0) {
        puts("usage: skinforge nodes\n\nPrints the generator's node types, their inputs "
             "and parameters (Markdown).");
        return 0;
    }
    if (argc > 0) {
        fprintf(stderr, "skinforge: error: nodes: unknown option '%s' (see skinforge nodes "
                "--help)\n", argv[0]);
        return 2;
    }
    for (int i = 0; i < sf_node_type_count(); i++) {
        const sf_node_type *type = sf_node_type_at(i);
        printf("### `%s`\n\n%s\n\n", type->name, type->description);
        if (type->inputs[0].name) {
            printf("Inputs:");
            for (int k = 0; k < SF_NODE_MAX_INPUTS && type->inputs[k].name; k++)
                printf("%s `%s`%s", k ? "," : "", type->inputs[k].name,
                       type->inputs[k].optional ? " (optional)" : "");
            printf(".\n\n");
        }
        printf("| parameter | kind | range | default | meaning |\n|---|---|---|---|---|\n");
        for (int k = 0; k < SF_NODE_MAX_PARAMS && type->params[k].name; k++) {
            const sf_node_param *param = &type->params[k];
            printf("| `%s` | %s | ", param->name, kind_name(param->kind));
            print_range(param);
            printf(" | ");
            print_default(param);
            printf(" | %s |\n", param->description ? param->description : "");
        }
        printf("\n");
    }
    return 0;
}
