/* fbm: fractal noise, the generic source for mottling, pores and height
 * variation. */
#include "sf_node.h"

#include <stddef.h>

static const char *const basis_choices[] = {"value", "perlin", NULL};

const sf_node_type sf_node_fbm = {
    .name = "fbm",
    .shader = "node_fbm.glsl",
    .description = "Tileable fractal Brownian motion of value or Perlin noise, in [0, 1].",
    .params = {
        {.name = "basis", .kind = SF_PARAM_CHOICE, .default_value = {1.0f},
         .choices = basis_choices,
         .description = "The noise summed: value (blocky) or perlin (gradient, smoother)"},
        {.name = "scale", .kind = SF_PARAM_INTEGER, .min = 1.0f, .max = 256.0f,
         .default_value = {8.0f},
         .description = "Features of the first octave per UV side (whole, so it tiles)"},
        {.name = "octaves", .kind = SF_PARAM_INTEGER, .min = 1.0f, .max = 10.0f,
         .default_value = {5.0f},
         .description = "Octaves summed, each twice the frequency of the last"},
        {.name = "gain", .kind = SF_PARAM_NUMBER, .min = 0.0f, .max = 1.0f,
         .default_value = {0.5f},
         .description = "Amplitude of each octave relative to the one before"},
    },
};
