/* sf_image: pixels in memory, read and written through OpenImageIO.
 *
 * Reading keeps the file's own sample type (8-bit, 16-bit, half, float) so
 * that a round trip is bit-exact; sf_image_convert gives another type.
 * Writing picks the format from the extension (.png, .exr, ...) and is
 * atomic (sf_file.h): the pixels go to a temporary file beside the target,
 * which is renamed over it only once every byte is on disk and its header
 * reads back, so a failed write leaves no partial file and never damages an
 * existing one. */
#ifndef SF_IMAGE_H
#define SF_IMAGE_H

#include "sf_api.h"
#include "sf_error.h"

#include <stddef.h>
#include <stdint.h>

SF_API_BEGIN

typedef enum sf_pixel_type {
    SF_PIXEL_U8 = 1,
    SF_PIXEL_U16,
    SF_PIXEL_HALF, /* IEEE 754 binary16, stored as uint16_t */
    SF_PIXEL_FLOAT,
} sf_pixel_type;

typedef struct sf_image {
    int width, height, channels; /* channels 1..4, interleaved, rows top-down */
    sf_pixel_type type;
    void *pixels;                /* width * height * channels samples */
} sf_image;

size_t sf_pixel_type_size(sf_pixel_type type);
size_t sf_image_size_bytes(const sf_image *image);

/* Allocates zeroed pixels. Returns false (with err) on bad sizes or no memory. */
bool sf_image_alloc(sf_image *image, int width, int height, int channels,
                    sf_pixel_type type, sf_error *err);
void sf_image_free(sf_image *image);

/* Reads PNG, JPEG, TIFF, TGA, Radiance HDR, OpenEXR (anything OIIO reads).
 * The first subimage, mip level 0, the first 4 channels at most. Alpha comes
 * as the file stores it: never multiplied into the colour. Sample types
 * other than the four above become SF_PIXEL_FLOAT. On failure *out is
 * zeroed. */
bool sf_image_read(const char *path, sf_image *out, sf_error *err);

/* Called with the size an image's header gives, before its pixels are
 * decoded; returns false with err to refuse it (an image past the GPU's
 * texture limit), and the message is prefixed with the path. */
typedef bool (*sf_image_size_check)(void *context, int width, int height, sf_error *err);

/* sf_image_read with the header's size checked first. */
bool sf_image_read_checked(const char *path, sf_image_size_check check, void *context,
                           sf_image *out, sf_error *err);

/* sf_image_read_checked of a file's bytes in memory (the fuzzing front,
 * tests/fuzz/); name stands for the file in messages, and its extension
 * helps OIIO pick the format. check may be NULL. */
bool sf_image_read_memory(const char *name, const void *data, size_t size,
                          sf_image_size_check check, void *context, sf_image *out,
                          sf_error *err);

/* Returns a copy of src in another sample type, into a new image *out (not
 * src itself). Integer types map to [0,1]; float to integer clamps and
 * rounds to nearest. */
bool sf_image_convert(const sf_image *src, sf_pixel_type type, sf_image *out,
                      sf_error *err);

typedef struct sf_image_write_desc {
    /* Sample type in the file; 0 = the image's own type. Where the format
     * lacks that type it gets the nearest one it has: PNG U8 or U16 (else
     * U16), EXR HALF or FLOAT (else HALF), TIFF any, TGA and JPEG U8,
     * Radiance HDR FLOAT. */
    sf_pixel_type file_type;
    /* Where to write instead, left there unrenamed: a path from
     * sf_file_temp_path that the caller commits with others (a texture
     * set). The target path still decides the format and names the image
     * in messages. NULL: a temporary of its own, committed at once. */
    const char *temporary;
    /* The colour space the file is tagged with, as OIIO names it ("sRGB":
     * PNG's sRGB chunk; "Linear": a gAMA of 1, EXR's oiio:ColorSpace), so
     * that an engine or a viewer decodes it right. NULL: untagged. */
    const char *colour_space;
} sf_image_write_desc;

/* Draws text with its baseline starting at pixel (x, y), size in pixels,
 * colour in the image's own value range (0..1). */
bool sf_image_draw_text(sf_image *image, int x, int y, const char *text, int size,
                        const float colour[3], sf_error *err);

/* Reverses the row order in place: images are stored top row first, GL
 * textures bottom row first (platform/image_rows.c). */
void sf_image_flip_rows(sf_image *image);

/* Atomic write; the format comes from path's extension: .png, .exr (zip
 * compressed), .tif/.tiff, .tga, .jpg/.jpeg, .hdr. Alpha is written as given,
 * two channels as grey and alpha. desc may be NULL. */
bool sf_image_write(const char *path, const sf_image *image,
                    const sf_image_write_desc *desc, sf_error *err);

/* One layer of a multi-layer OpenEXR file: its channels are named
 * NAME.R, NAME.G, NAME.B, NAME.A (NAME.Y for one channel), as OpenEXR's
 * layers are, stored as file_type (SF_PIXEL_HALF or SF_PIXEL_FLOAT), and
 * the header says its colour space under "skinforge/NAME/colour_space". */
typedef struct sf_image_layer {
    const char *name;
    const sf_image *image;   /* every layer the same size */
    sf_pixel_type file_type; /* 0 = HALF */
    const char *colour_space;
} sf_image_layer;

/* Reads the layer `name` of a multi-layer file (its channels NAME.R, .G,
 * .B, .A or NAME.Y, in that order) as a float image. */
bool sf_image_read_layer(const char *path, const char *name, sf_image *out, sf_error *err);

/* Writes the layers as one OpenEXR file (zip compressed), atomically as
 * sf_image_write does; desc's temporary as there, its types unused. */
bool sf_image_write_layers(const char *path, const sf_image_layer *layers, int count,
                           const sf_image_write_desc *desc, sf_error *err);

/* The bytes sf_image_write would put in a file named `name` (its extension
 * picks the format; how's sample type and colour space, its temporary
 * unused; may be NULL), into *bytes (malloc'd, *size long): for files that
 * hold images inside them (a .glb's PNGs). */
bool sf_image_encode(const char *name, const sf_image *image, const sf_image_write_desc *how,
                     void **bytes, size_t *size, sf_error *err);

SF_API_END
#endif
