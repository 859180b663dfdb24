// sf_image through OpenImageIO: a thin bridge, C types in and out. Every
// entry point catches C++ exceptions, which must not unwind into C callers.
#include "sf_image.h"

#include "sf_file.h"
#include "sf_quiet.h"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/imageio.h>

#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include <algorithm>
#include <exception>
#include <functional>
#include <memory>
#include <string>
#include <vector>

static bool valid_type(sf_pixel_type type)
{
    return type >= SF_PIXEL_U8 && type <= SF_PIXEL_FLOAT;
}

static bool valid_image(const sf_image *image)
{
    return image->pixels && image->width > 0 && image->height > 0 &&
           image->channels >= 1 && image->channels <= 4 && valid_type(image->type);
}

static OIIO::TypeDesc oiio_type(sf_pixel_type type)
{
    switch (type) {
    case SF_PIXEL_U8: return OIIO::TypeDesc::UINT8;
    case SF_PIXEL_U16: return OIIO::TypeDesc::UINT16;
    case SF_PIXEL_HALF: return OIIO::TypeDesc::HALF;
    case SF_PIXEL_FLOAT: return OIIO::TypeDesc::FLOAT;
    }
    return OIIO::TypeDesc::UNKNOWN;
}

// The type a file's samples keep in memory; types sf_image lacks (32-bit
// integers, doubles) become float.
static sf_pixel_type pixel_type_of(OIIO::TypeDesc format)
{
    switch (format.basetype) {
    case OIIO::TypeDesc::UINT8: return SF_PIXEL_U8;
    case OIIO::TypeDesc::UINT16: return SF_PIXEL_U16;
    case OIIO::TypeDesc::HALF: return SF_PIXEL_HALF;
    default: return SF_PIXEL_FLOAT;
    }
}

// OIIO's messages may span lines; an sf_error is one line.
static std::string one_line(std::string message)
{
    while (!message.empty() && message.back() == '\n')
        message.pop_back();
    for (size_t at; (at = message.find('\n')) != std::string::npos;)
        message.replace(at, 1, "; ");
    return message.empty() ? "unknown error" : message;
}

extern "C" size_t sf_pixel_type_size(sf_pixel_type type)
{
    switch (type) {
    case SF_PIXEL_U8: return 1;
    case SF_PIXEL_U16: return 2;
    case SF_PIXEL_HALF: return 2;
    case SF_PIXEL_FLOAT: return 4;
    }
    return 0;
}

extern "C" size_t sf_image_size_bytes(const sf_image *image)
{
    return (size_t)image->width * (size_t)image->height *
           (size_t)image->channels * sf_pixel_type_size(image->type);
}

extern "C" bool sf_image_alloc(sf_image *image, int width, int height,
                               int channels, sf_pixel_type type, sf_error *err)
{
    *image = sf_image{};
    if (width <= 0 || height <= 0 || channels < 1 || channels > 4 ||
        !valid_type(type))
        return sf_error_set(err, "invalid image shape %dx%d, %d channel(s), type %d",
                            width, height, channels, (int)type);
    size_t sample_size = sf_pixel_type_size(type);
    if ((size_t)width * (size_t)height > SIZE_MAX / (size_t)channels / sample_size)
        return sf_error_set(err, "image of %dx%d is too large", width, height);
    void *pixels = calloc((size_t)width * (size_t)height * (size_t)channels,
                          sample_size);
    if (!pixels)
        return sf_error_set(err, "out of memory for a %dx%d image", width, height);
    *image = sf_image{width, height, channels, type, pixels};
    return true;
}

extern "C" void sf_image_free(sf_image *image)
{
    free(image->pixels);
    *image = sf_image{};
}

// A NUL-terminated name at `at` (at most 255 bytes, OpenEXR's longest),
// into out; its length, or -1 when it does not end inside the stream.
static int read_name(OIIO::Filesystem::IOProxy *stream, int64_t at, char out[256])
{
    size_t got = stream->pread(out, 256, at);
    const char *end = (const char *)memchr(out, '\0', got);
    return end ? (int)(end - out) : -1;
}

// OpenEXR's header is attributes, each NAME\0 TYPE\0 SIZE VALUE, ended by an
// empty name (a multi-part file has one header per part and an empty one
// after them). OpenEXR 3.1 makes room for SIZE bytes before it reads
// them, so a 452-byte file naming a 1.9 GB attribute cost seconds and
// gigabytes before it failed (found by tests/fuzz/fuzz_image.c): each
// attribute must end inside the file.
static bool exr_header_fits(OIIO::Filesystem::IOProxy *stream, const char *name, sf_error *err)
{
    unsigned char start[8];
    if (stream->pread(start, 8, 0) != 8 || memcmp(start, "\x76\x2f\x31\x01", 4) != 0)
        return true; // not OpenEXR
    bool multipart = start[5] & 0x10; // the version's bit 12
    int64_t size = (int64_t)stream->size(), at = 8;
    for (bool part_ended = false;;) {
        char attribute[256], type[256];
        int length = read_name(stream, at, attribute);
        if (length < 0)
            return sf_error_set(err, "%s: cannot read image: its OpenEXR header ends before "
                                "its attributes do", name);
        at += length + 1;
        if (!length) { // the end of a header, or with two in a row of the list of them
            if (!multipart || part_ended)
                return true;
            part_ended = true;
            continue;
        }
        part_ended = false;
        int type_length = read_name(stream, at, type);
        uint8_t value_size[4];
        if (type_length < 0 || stream->pread(value_size, 4, at + type_length + 1) != 4)
            return sf_error_set(err, "%s: cannot read image: its OpenEXR header ends inside "
                                "attribute '%s'", name, attribute);
        at += type_length + 1 + 4;
        int64_t bytes = (int32_t)((uint32_t)value_size[0] | (uint32_t)value_size[1] << 8 |
                                  (uint32_t)value_size[2] << 16 | (uint32_t)value_size[3] << 24);
        if (bytes < 0 || bytes > size - at)
            return sf_error_set(err, "%s: cannot read image: OpenEXR attribute '%s' claims "
                                "%lld bytes, past the file's end", name, attribute,
                                (long long)bytes);
        at += bytes;
    }
}

// Reads an image from a stream OIIO is given (the checked file, or bytes
// in memory); name stands for it in messages.
static bool decode(const char *name, OIIO::Filesystem::IOProxy *stream,
                      sf_image_size_check check, void *context, sf_image *out, sf_error *err)
{
    if (!exr_header_fits(stream, name, err))
        return false;
    // Alpha as stored: by default OIIO multiplies colour by an unassociated
    // alpha (PNG, TGA, TIFF) on reading, and a round trip would lose bits.
    OIIO::ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);
    // create() opens it through the stream alone (open() first asks
    // whether a file of that name exists) and, where the name's extension
    // names no format or the wrong one, tries every format that reads
    // from a stream.
    auto input = OIIO::ImageInput::create(name, true, &config, stream);
    if (!input)
        return sf_error_set(err, "%s: cannot read image: %s", name,
                            one_line(OIIO::geterror()).c_str());
    const OIIO::ImageSpec &spec = input->spec();
    if (spec.depth > 1)
        return sf_error_set(err, "%s: cannot read image: volume images are not supported",
                            name);
    if (check && !check(context, spec.width, spec.height, err))
        return sf_error_prefix(err, "%s", name);
    int channels = std::min(spec.nchannels, 4);
    sf_pixel_type type = pixel_type_of(spec.format);
    if (!sf_image_alloc(out, spec.width, spec.height, channels, type, err))
        return sf_error_prefix(err, "%s: cannot read image", name);
    if (!input->read_image(0, 0, 0, channels, oiio_type(type), out->pixels)) {
        sf_image_free(out);
        return sf_error_set(err, "%s: cannot read image: %s", name,
                            one_line(input->geterror()).c_str());
    }
    return true;
}

// decode() with what the format libraries print kept out of stderr and
// folded into the message (sf_quiet.h).
static bool read_from(const char *name, OIIO::Filesystem::IOProxy *stream,
                      sf_image_size_check check, void *context, sf_image *out, sf_error *err)
{
    sf_quiet quiet;
    sf_quiet_begin(&quiet);
    bool ok;
    try { // caught here, so that stderr is always given back
        ok = decode(name, stream, check, context, out, err);
    } catch (const std::exception &e) {
        sf_image_free(out);
        ok = sf_error_set(err, "%s: cannot read image: %s", name, e.what());
    }
    sf_quiet_end(&quiet, !ok, err);
    return ok;
}

static bool read_image(const char *path, sf_image_size_check check, void *context,
                       sf_image *out, sf_error *err)
{
    // Opened and checked here (a regular file, within the limit), and read
    // by OIIO through that stream: OIIO's own open would block on a FIFO in
    // its format probe, and call a directory "Not a PNG file".
    std::unique_ptr<FILE, int (*)(FILE *)> file(
        sf_file_open_input_stream(path, SF_INPUT_IMAGE, err), fclose);
    if (!file)
        return false;
    OIIO::Filesystem::IOFile stream(file.get(), OIIO::Filesystem::IOProxy::Read);
    return read_from(path, &stream, check, context, out, err);
}

extern "C" bool sf_image_read_checked(const char *path, sf_image_size_check check,
                                      void *context, sf_image *out, sf_error *err)
{
    *out = sf_image{};
    try {
        return read_image(path, check, context, out, err);
    } catch (const std::exception &e) {
        sf_image_free(out);
        return sf_error_set(err, "%s: cannot read image: %s", path, e.what());
    }
}

extern "C" bool sf_image_read(const char *path, sf_image *out, sf_error *err)
{
    return sf_image_read_checked(path, NULL, NULL, out, err);
}

extern "C" bool sf_image_read_memory(const char *name, const void *data, size_t size,
                                     sf_image_size_check check, void *context,
                                     sf_image *out, sf_error *err)
{
    *out = sf_image{};
    try {
        OIIO::Filesystem::IOMemReader stream(data, size);
        return read_from(name, &stream, check, context, out, err);
    } catch (const std::exception &e) {
        sf_image_free(out);
        return sf_error_set(err, "%s: cannot read image: %s", name, e.what());
    }
}

extern "C" bool sf_image_convert(const sf_image *src, sf_pixel_type type,
                                 sf_image *out, sf_error *err)
{
    if (!valid_image(src))
        return sf_error_set(err, "cannot convert pixels: the image is empty or invalid");
    if (!sf_image_alloc(out, src->width, src->height, src->channels, type, err))
        return false;
    try {
        // OIIO's normalised conversion: integers span [0,1]; to an integer
        // type it scales, rounds to nearest and clamps.
        if (OIIO::convert_image(src->channels, src->width, src->height, 1,
                                src->pixels, oiio_type(src->type), OIIO::AutoStride,
                                OIIO::AutoStride, OIIO::AutoStride, out->pixels,
                                oiio_type(type), OIIO::AutoStride, OIIO::AutoStride,
                                OIIO::AutoStride))
            return true;
        sf_error_set(err, "cannot convert pixels of type %d to type %d",
                     (int)src->type, (int)type);
    } catch (const std::exception &e) {
        sf_error_set(err, "cannot convert pixels: %s", e.what());
    }
    sf_image_free(out);
    return false;
}

static constexpr unsigned type_bit(sf_pixel_type type)
{
    return 1u << type;
}

// The formats sf_image_write knows, by OIIO's name for them: the sample
// types each stores, and the one any other type becomes there.
struct file_format {
    const char *oiio_name;
    unsigned types; // type_bit() of each sf_pixel_type it stores
    sf_pixel_type fallback;
    const char *compression; // NULL: OIIO's default for the format
};

// PNG: zlib's run-length strategy (Z_RLE) with libpng's adaptive row
// filters. OIIO's default (deflate level 6) spent 5.7 s on a 2048² 16-bit
// normal map whose low bytes are noise, where matches are rare; RLE took
// 0.8 s and wrote 2% less, and for the smooth maps (occlusion, thickness,
// base colour) 2.5 to 4 times faster for 8 to 45% more (level 1: 1.3 s
// and 11% more on the normal map). An export's encoding waits for its
// largest file, a file's zlib stream being one thread's work
// (docs/export.md, "Timings").
static const file_format file_formats[] = {
    {"png", type_bit(SF_PIXEL_U8) | type_bit(SF_PIXEL_U16), SF_PIXEL_U16, "rle"},
    {"openexr", type_bit(SF_PIXEL_HALF) | type_bit(SF_PIXEL_FLOAT), SF_PIXEL_HALF,
     "zip"}, // lossless
    {"tiff",
     type_bit(SF_PIXEL_U8) | type_bit(SF_PIXEL_U16) | type_bit(SF_PIXEL_HALF) |
         type_bit(SF_PIXEL_FLOAT),
     SF_PIXEL_FLOAT /* never needed */, NULL},
    {"targa", type_bit(SF_PIXEL_U8), SF_PIXEL_U8, NULL},
    {"jpeg", type_bit(SF_PIXEL_U8), SF_PIXEL_U8, NULL},
    {"hdr", type_bit(SF_PIXEL_FLOAT), SF_PIXEL_FLOAT, NULL},
};

static const char known_extensions[] = ".png, .exr, .tif, .tga, .jpg or .hdr";

static const file_format *find_format(const char *oiio_name)
{
    for (const file_format &format : file_formats)
        if (strcmp(format.oiio_name, oiio_name) == 0)
            return &format;
    return NULL;
}

// OIIO's messages name the file it was given, the temporary: a message
// names the target.
static std::string named_as(std::string message, const char *temp, const char *path)
{
    for (size_t at; (at = message.find(temp)) != std::string::npos;)
        message.replace(at, strlen(temp), path);
    return message;
}

// The written file's header, opened again from the disk, is the image's.
static bool reads_back(const char *temp, const char *path, const OIIO::ImageSpec &spec,
                       sf_error *err)
{
    auto input = OIIO::ImageInput::open(temp);
    if (!input)
        return sf_error_set(err, "%s: cannot write image: the file written does not read back: %s",
                            path, named_as(one_line(OIIO::geterror()), temp, path).c_str());
    const OIIO::ImageSpec &back = input->spec();
    if (back.width != spec.width || back.height != spec.height ||
        back.nchannels != spec.nchannels)
        return sf_error_set(err, "%s: cannot write image: the file written reads back as "
                            "%dx%d, %d channel(s), not %dx%d, %d", path, back.width,
                            back.height, back.nchannels, spec.width, spec.height,
                            spec.nchannels);
    return true;
}

static bool encode(OIIO::ImageOutput &output, const OIIO::ImageSpec &spec, const char *path,
                   const sf_image_write_desc *desc,
                   const std::function<bool(OIIO::ImageOutput &)> &pixels, sf_error *err);

// The writer and spec for an image bound for a file named path: the
// format its extension names, desc's sample type (or the format's
// nearest) and colour space.
static bool image_output(const char *path, const sf_image *image,
                         const sf_image_write_desc *desc,
                         std::unique_ptr<OIIO::ImageOutput> *out, OIIO::ImageSpec *out_spec,
                         sf_error *err)
{
    sf_pixel_type wanted = desc && desc->file_type ? desc->file_type : image->type;
    if (!valid_type(wanted))
        return sf_error_set(err, "%s: cannot write image: invalid sample type %d",
                            path, (int)wanted);
    // The final path, not the temporary one, decides the format.
    auto output = OIIO::ImageOutput::create(path);
    const file_format *format = output ? find_format(output->format_name()) : NULL;
    if (!format) {
        OIIO::geterror(); // OIIO's "no writer" message: ours below says more
        const char *dot = strrchr(path, '.');
        return sf_error_set(err, "%s: cannot write image: unknown extension \"%s\" (expected %s)",
                            path, dot && !strchr(dot, '/') ? dot : "",
                            known_extensions);
    }
    sf_pixel_type file_type =
        format->types & type_bit(wanted) ? wanted : format->fallback;

    OIIO::ImageSpec spec(image->width, image->height, image->channels,
                         oiio_type(file_type));
    spec.attribute("oiio:UnassociatedAlpha", 1); // alpha as given, as on reading
    if (image->channels == 2) { // grey and alpha, as PNG and TIFF have it
        spec.channelnames = {"Y", "A"};
        spec.alpha_channel = 1;
    }
    if (format->compression)
        spec.attribute("compression", format->compression);
    if (desc && desc->colour_space)
        spec.attribute("oiio:ColorSpace", desc->colour_space);
    *out = std::move(output);
    *out_spec = spec;
    return true;
}

static bool write_image(const char *path, const sf_image *image,
                        const sf_image_write_desc *desc, sf_error *err)
{
    std::unique_ptr<OIIO::ImageOutput> output;
    OIIO::ImageSpec spec;
    return image_output(path, image, desc, &output, &spec, err) &&
           encode(*output, spec, path, desc, [&](OIIO::ImageOutput &out) {
               return out.write_image(oiio_type(image->type), image->pixels);
           }, err);
}

// The file's bytes in memory; `temp` is the name OIIO's messages give,
// replaced by path in ours.
static bool encode_to_memory(OIIO::ImageOutput &output, const OIIO::ImageSpec &spec,
                             const char *temp, const char *path,
                             const std::function<bool(OIIO::ImageOutput &)> &pixels,
                             std::vector<unsigned char> *bytes, sf_error *err)
{
    OIIO::Filesystem::IOVecOutput encoded(*bytes);
    bool written = false;
    std::string message;
    try {
        written = output.set_ioproxy(&encoded) && output.open(temp, spec) && pixels(output) &&
                  output.close();
        if (!written)
            message = one_line(output.geterror());
    } catch (const std::exception &e) {
        message = e.what();
    }
    if (!written)
        return sf_error_set(err, "%s: cannot write image: %s", path,
                            named_as(message, temp, path).c_str());
    return true;
}

// Encodes the image into memory, then writes it with every byte checked
// (OIIO 2.4's PNG writer ignores a short write: a full disk gave a cut file
// and success; its EXR writer names the file but not the reason), checks
// that the header reads back, and commits it unless desc names a temporary
// the caller commits.
static bool encode(OIIO::ImageOutput &output, const OIIO::ImageSpec &spec, const char *path,
                   const sf_image_write_desc *desc,
                   const std::function<bool(OIIO::ImageOutput &)> &pixels, sf_error *err)
{
    char own_temp[4096];
    const char *temp = desc && desc->temporary ? desc->temporary : own_temp;
    if (temp == own_temp && !sf_file_temp_path(path, own_temp, sizeof own_temp, err))
        return false;
    std::vector<unsigned char> bytes;
    if (!encode_to_memory(output, spec, temp, path, pixels, &bytes, err) ||
        !sf_file_write_temporary(temp, path, bytes.data(), bytes.size(), err) ||
        !reads_back(temp, path, spec, err)) {
        sf_file_discard(temp);
        return false;
    }
    return temp != own_temp || sf_file_commit(temp, path, err);
}

extern "C" bool sf_image_write(const char *path, const sf_image *image,
                               const sf_image_write_desc *desc, sf_error *err)
{
    if (!valid_image(image))
        return sf_error_set(err, "%s: cannot write image: the image is empty or invalid",
                            path);
    try {
        return write_image(path, image, desc, err);
    } catch (const std::exception &e) {
        return sf_error_set(err, "%s: cannot write image: %s", path, e.what());
    }
}

extern "C" bool sf_image_encode(const char *name, const sf_image *image,
                                const sf_image_write_desc *how, void **bytes, size_t *size,
                                sf_error *err)
{
    *bytes = NULL;
    *size = 0;
    if (!valid_image(image))
        return sf_error_set(err, "%s: cannot encode image: the image is empty or invalid",
                            name);
    try {
        std::unique_ptr<OIIO::ImageOutput> output;
        OIIO::ImageSpec spec;
        std::vector<unsigned char> encoded;
        if (!image_output(name, image, how, &output, &spec, err) ||
            !encode_to_memory(*output, spec, name, name, [&](OIIO::ImageOutput &out) {
                return out.write_image(oiio_type(image->type), image->pixels);
            }, &encoded, err))
            return false;
        *bytes = malloc(encoded.size());
        if (!*bytes)
            return sf_error_set(err, "%s: out of memory", name);
        memcpy(*bytes, encoded.data(), encoded.size());
        *size = encoded.size();
        return true;
    } catch (const std::exception &e) {
        return sf_error_set(err, "%s: cannot encode image: %s", name, e.what());
    }
}

/* Labels on contact sheets: OIIO draws the text with FreeType in the
 * DejaVu Sans face (Debian's fonts-dejavu-core), straight into the pixels. */
extern "C" bool sf_image_draw_text(sf_image *image, int x, int y, const char *text,
                                   int size, const float colour[3], sf_error *err)
{
    if (!valid_image(image))
        return sf_error_set(err, "cannot draw text: the image is empty or invalid");
    try {
        OIIO::ImageBuf buffer(OIIO::ImageSpec(image->width, image->height, image->channels,
                                              oiio_type(image->type)),
                              image->pixels);
        float rgba[4] = {colour[0], colour[1], colour[2], 1.0f};
        if (OIIO::ImageBufAlgo::render_text(buffer, x, y, text, size, "DejaVuSans",
                                            OIIO::cspan<float>(rgba, image->channels)))
            return true;
        return sf_error_set(err, "cannot draw text '%s': %s (is fonts-dejavu-core installed?)",
                            text, buffer.geterror().c_str());
    } catch (const std::exception &e) {
        return sf_error_set(err, "cannot draw text '%s': %s", text, e.what());
    }
}

// Layers side by side in one float buffer (OIIO converts each channel to
// its own format), channels named as OpenEXR's layers are.
static bool write_layers(const char *path, const sf_image_layer *layers, int count,
                         const sf_image_write_desc *desc, sf_error *err)
{
    static const char *const rgba[4] = {"R", "G", "B", "A"};
    OIIO::ImageSpec spec(layers[0].image->width, layers[0].image->height, 0,
                         OIIO::TypeDesc::HALF);
    for (int l = 0; l < count; l++) {
        const sf_image *image = layers[l].image;
        if (!valid_image(image) || image->width != spec.width || image->height != spec.height)
            return sf_error_set(err, "%s: cannot write layer '%s': empty, or not %dx%d", path,
                                layers[l].name, spec.width, spec.height);
        for (int c = 0; c < image->channels; c++) {
            spec.channelnames.push_back(std::string(layers[l].name) + "." +
                                        (image->channels == 1 ? "Y" : rgba[c]));
            spec.channelformats.push_back(
                oiio_type(layers[l].file_type == SF_PIXEL_FLOAT ? SF_PIXEL_FLOAT
                                                                : SF_PIXEL_HALF));
        }
        if (layers[l].colour_space)
            spec.attribute(std::string("skinforge/") + layers[l].name + "/colour_space",
                           layers[l].colour_space);
    }
    spec.nchannels = (int)spec.channelnames.size();
    spec.attribute("compression", "zip");
    size_t texels = (size_t)spec.width * spec.height;
    std::vector<float> pixels(texels * spec.nchannels);
    int first = 0;
    for (int l = 0; l < count; l++) {
        sf_image as_float = {};
        if (!sf_image_convert(layers[l].image, SF_PIXEL_FLOAT, &as_float, err))
            return false;
        const float *from = (const float *)as_float.pixels;
        for (size_t i = 0; i < texels; i++)
            for (int c = 0; c < as_float.channels; c++)
                pixels[i * spec.nchannels + first + c] = from[i * as_float.channels + c];
        first += as_float.channels;
        sf_image_free(&as_float);
    }
    auto output = OIIO::ImageOutput::create(path);
    if (!output || strcmp(output->format_name(), "openexr") != 0) {
        OIIO::geterror();
        return sf_error_set(err, "%s: cannot write layers: expected a .exr file", path);
    }
    return encode(*output, spec, path, desc, [&](OIIO::ImageOutput &out) {
        return out.write_image(OIIO::TypeDesc::FLOAT, pixels.data());
    }, err);
}

extern "C" bool sf_image_write_layers(const char *path, const sf_image_layer *layers, int count,
                                      const sf_image_write_desc *desc, sf_error *err)
{
    if (count < 1)
        return sf_error_set(err, "%s: cannot write image: no layers", path);
    try {
        return write_layers(path, layers, count, desc, err);
    } catch (const std::exception &e) {
        return sf_error_set(err, "%s: cannot write image: %s", path, e.what());
    }
}

extern "C" bool sf_image_read_layer(const char *path, const char *name, sf_image *out,
                                    sf_error *err)
{
    *out = sf_image{};
    try {
        auto input = OIIO::ImageInput::open(path);
        if (!input)
            return sf_error_set(err, "%s: cannot read image: %s", path,
                                one_line(OIIO::geterror()).c_str());
        const OIIO::ImageSpec &spec = input->spec();
        std::vector<int> channels;
        for (const char *suffix : {"R", "G", "B", "A", "Y"}) {
            auto at = std::find(spec.channelnames.begin(), spec.channelnames.end(),
                                std::string(name) + "." + suffix);
            if (at != spec.channelnames.end())
                channels.push_back((int)(at - spec.channelnames.begin()));
        }
        if (channels.empty() || channels.size() > 4)
            return sf_error_set(err, "%s: no layer '%s'", path, name);
        std::vector<float> all((size_t)spec.width * spec.height * spec.nchannels);
        if (!input->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, all.data()))
            return sf_error_set(err, "%s: cannot read image: %s", path,
                                one_line(input->geterror()).c_str());
        int count = (int)channels.size();
        if (!sf_image_alloc(out, spec.width, spec.height, count, SF_PIXEL_FLOAT, err))
            return false;
        float *to = (float *)out->pixels;
        for (size_t i = 0; i < (size_t)spec.width * spec.height; i++)
            for (int c = 0; c < count; c++)
                to[i * count + c] = all[i * spec.nchannels + channels[c]];
        return true;
    } catch (const std::exception &e) {
        sf_image_free(out);
        return sf_error_set(err, "%s: cannot read image: %s", path, e.what());
    }
}
