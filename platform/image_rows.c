#include "sf_image.h"

#include <stdlib.h>
#include <string.h>

void sf_image_flip_rows(sf_image *image)
{
    size_t row = (size_t)image->width * image->channels * sf_pixel_type_size(image->type);
    unsigned char *pixels = image->pixels, *swap = malloc(row);
    if (!swap) /* out of memory: leave the image as it is */
        return;
    for (int top = 0, bottom = image->height - 1; top < bottom; top++, bottom--) {
        memcpy(swap, pixels + top * row, row);
        memcpy(pixels + top * row, pixels + bottom * row, row);
        memcpy(pixels + bottom * row, swap, row);
    }
    free(swap);
}
