/* colour_ramp: a gradient map; the input's red channel picks a colour along
 * up to four stops (shaders/node_colour_ramp.glsl). The later stops default
 * to position 1, so adding one changes nothing until it is moved. */
#include "sf_node.h"

#include <stddef.h>

const sf_node_type sf_node_colour_ramp = {
    .name = "colour_ramp",
    .shader = "node_colour_ramp.glsl",
    .description = "Gradient map: the input's red channel as a position along "
                   "colour stops, linear between them",
    .inputs = {{"in", false}},
    .params = {
        {"stop_count", SF_PARAM_INTEGER, 2, 4, {2}, NULL, "How many stops are used"},
        {"position_0", SF_PARAM_NUMBER, 0, 1, {0}, NULL, "Position of stop 0"},
        {"colour_0", SF_PARAM_COLOUR, 0, 1, {0, 0, 0}, NULL, "Colour at stop 0 and below"},
        {"position_1", SF_PARAM_NUMBER, 0, 1, {1}, NULL, "Position of stop 1 (at or after stop 0)"},
        {"colour_1", SF_PARAM_COLOUR, 0, 1, {1, 1, 1}, NULL, "Colour at stop 1"},
        {"position_2", SF_PARAM_NUMBER, 0, 1, {1}, NULL, "Position of stop 2 (at or after stop 1)"},
        {"colour_2", SF_PARAM_COLOUR, 0, 1, {1, 1, 1}, NULL, "Colour at stop 2"},
        {"position_3", SF_PARAM_NUMBER, 0, 1, {1}, NULL, "Position of stop 3 (at or after stop 2)"},
        {"colour_3", SF_PARAM_COLOUR, 0, 1, {1, 1, 1}, NULL, "Colour at stop 3"},
    },
};
