/* png_write: the examples' own PNG writer, one function on libpng's
 * simplified API (libpng 1.6). skinforge could write the file itself
 * (sf_image_write); the examples write it here to show what an application
 * gets from the library: plain pixels in memory, to do with as it likes. */
#ifndef PNG_WRITE_H
#define PNG_WRITE_H

#include <stdbool.h>

/* Writes 8-bit sRGB pixels, `channels` 3 (RGB) or 4 (RGBA) interleaved, as
 * `path`. Rows are top down as in files, or bottom up (bottom_row_first) as
 * OpenGL's glReadPixels returns them. On failure prints why and returns
 * false. */
bool png_write(const char *path, int width, int height, int channels,
               const unsigned char *pixels, bool bottom_row_first);

#endif
