/* The examples' PNG writer (png_write.h). */
#include "png_write.h"

#include <png.h>
#include <stdio.h>
#include <string.h>

bool png_write(const char *path, int width, int height, int channels,
               const unsigned char *pixels, bool bottom_row_first)
{
    png_image image;
    memset(&image, 0, sizeof image);
    image.version = PNG_IMAGE_VERSION;
    image.width = (png_uint_32)width;
    image.height = (png_uint_32)height;
    /* 8-bit formats are sRGB to libpng, which tags the file so (an sRGB
     * chunk): what a viewer or an engine needs to decode it right. */
    image.format = channels == 4 ? PNG_FORMAT_RGBA : PNG_FORMAT_RGB;
    /* A negative row stride tells libpng the first row in memory is the
     * image's bottom. */
    png_int_32 stride = (png_int_32)(width * channels);
    if (!png_image_write_to_file(&image, path, 0, pixels,
                                 bottom_row_first ? -stride : stride, NULL)) {
        fprintf(stderr, "%s: %s\n", path, image.message);
        return false;
    }
    return true;
}
