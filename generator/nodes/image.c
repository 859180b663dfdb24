/* image: an image file (a scanned albedo, a hand-painted mask) brought into
 * the graph. The framework decodes the file to scene-linear and binds it as
 * input_image (unit 8), so it is not one of the inputs. */
#include "sf_node.h"

#include <stddef.h>

static const char *const tiling_choices[] = {"repeat", "mirror", "clamp", NULL};

const sf_node_type sf_node_image = {
    .name = "image",
    .shader = "node_image.glsl",
    .description = "An image file, scaled, offset and rotated about the UV centre.",
    .params = {
        {.name = "file", .kind = SF_PARAM_FILE,
         .description = "The image, relative to the preset; 8- and 16-bit colour is "
                        "decoded from sRGB, float files (EXR, HDR) are scene-linear"},
        {.name = "scale", .kind = SF_PARAM_NUMBER, .min = 0.01f, .max = 100.0f,
         .default_value = {1.0f},
         .description = "Repeats of the image across the UV square (whole numbers tile)"},
        {.name = "offset", .kind = SF_PARAM_VECTOR2, .min = -1.0f, .max = 1.0f,
         .default_value = {0.0f, 0.0f},
         .description = "Moves the image by this much, in UV units"},
        {.name = "rotation", .kind = SF_PARAM_NUMBER, .min = -360.0f, .max = 360.0f,
         .default_value = {0.0f},
         .description = "Turns the image counter-clockwise about the UV centre, degrees"},
        {.name = "tiling", .kind = SF_PARAM_CHOICE, .default_value = {0.0f},
         .choices = tiling_choices,
         .description = "Outside the image: repeat it, mirror it, or clamp to its edge"},
    },
};
