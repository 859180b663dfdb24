/* sf_image: bit-exact round trips per format, the readers of every format
 * skinforge takes in, sample type conversion, atomic writes and errors. */
#include "sf_file.h"
#include "sf_image.h"
#include "test_util.h"

#include <limits.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

static const char *test_dir;

static void path_in_test_dir(const char *name, char *out, size_t size)
{
    sf_file_join(test_dir, name, out, size);
}

static sf_image new_image(int width, int height, int channels, sf_pixel_type type)
{
    sf_image image;
    sf_error err;
    if (!sf_image_alloc(&image, width, height, channels, type, &err)) {
        fprintf(stderr, "sf_image_alloc: %s\n", err.message);
        exit(1);
    }
    return image;
}

static size_t sample_count(const sf_image *image)
{
    return (size_t)image->width * image->height * image->channels;
}

static bool same_pixels(const sf_image *a, const sf_image *b)
{
    return a->width == b->width && a->height == b->height &&
           a->channels == b->channels && a->type == b->type &&
           memcmp(a->pixels, b->pixels, sf_image_size_bytes(a)) == 0;
}

/* Writes image as NAME (file_type 0: the default) and reads it back. */
static sf_image write_and_read(const char *name, const sf_image *image,
                               sf_pixel_type file_type)
{
    char path[4096];
    path_in_test_dir(name, path, sizeof path);
    sf_image_write_desc desc = {.file_type = file_type};
    sf_image back = {0};
    sf_error err;
    CHECK_MSG(sf_image_write(path, image, &desc, &err), "%s", err.message);
    CHECK_MSG(sf_image_read(path, &back, &err), "%s", err.message);
    return back;
}

/* The file keeps file_type; read back it is read_type, and converted back
 * to the image's own type every sample is what was written. */
static void check_bit_exact(const char *name, const sf_image *image,
                            sf_pixel_type file_type, sf_pixel_type read_type)
{
    sf_image back = write_and_read(name, image, file_type);
    CHECK_MSG(back.type == read_type, "%s read back as type %d, not %d", name,
              (int)back.type, (int)read_type);
    if (back.pixels && back.type != image->type) {
        sf_image converted;
        sf_error err;
        CHECK_MSG(sf_image_convert(&back, image->type, &converted, &err), "%s",
                  err.message);
        sf_image_free(&back);
        back = converted;
    }
    CHECK_MSG(back.pixels && same_pixels(image, &back),
              "%s: pixels differ after a round trip", name);
    sf_image_free(&back);
}

static void test_png(void)
{
    /* Every 16-bit value once. */
    sf_image grey = new_image(256, 256, 1, SF_PIXEL_U16);
    uint16_t *grey_samples = grey.pixels;
    for (size_t i = 0; i < sample_count(&grey); i++)
        grey_samples[i] = (uint16_t)i;
    check_bit_exact("grey16.png", &grey, 0, SF_PIXEL_U16);
    sf_image_free(&grey);

    /* Every 16-bit value once, scattered over RGBA: colour above a small
     * alpha is kept as is, not multiplied by it. */
    sf_image rgba = new_image(128, 128, 4, SF_PIXEL_U16);
    uint16_t *rgba_samples = rgba.pixels;
    for (size_t i = 0; i < sample_count(&rgba); i++)
        rgba_samples[i] = (uint16_t)(i * 40503u); /* odd: a permutation */
    check_bit_exact("rgba16.png", &rgba, 0, SF_PIXEL_U16);
    check_bit_exact("rgba16.tif", &rgba, 0, SF_PIXEL_U16);
    sf_image_free(&rgba);

    sf_image rgba8 = new_image(64, 64, 4, SF_PIXEL_U8);
    uint8_t *rgba8_samples = rgba8.pixels;
    for (size_t i = 0; i < sample_count(&rgba8); i++)
        rgba8_samples[i] = (uint8_t)(i * 151u);
    check_bit_exact("rgba8.png", &rgba8, 0, SF_PIXEL_U8);
    check_bit_exact("rgba8.tga", &rgba8, 0, SF_PIXEL_U8);
    sf_image_free(&rgba8);

    /* Float into PNG: 16-bit unless 8-bit is asked for; rounded to nearest. */
    sf_image half_grey = new_image(2, 1, 1, SF_PIXEL_FLOAT);
    ((float *)half_grey.pixels)[0] = 0.5f;
    ((float *)half_grey.pixels)[1] = 2.0f;
    sf_image back16 = write_and_read("float.png", &half_grey, 0);
    CHECK(back16.type == SF_PIXEL_U16);
    CHECK(back16.pixels && ((uint16_t *)back16.pixels)[0] == 32768);
    CHECK(back16.pixels && ((uint16_t *)back16.pixels)[1] == 65535);
    sf_image back8 = write_and_read("float8.png", &half_grey, SF_PIXEL_U8);
    CHECK(back8.type == SF_PIXEL_U8);
    CHECK(back8.pixels && ((uint8_t *)back8.pixels)[0] == 128);
    sf_image_free(&back16);
    sf_image_free(&back8);
    sf_image_free(&half_grey);
}

static void test_exr(void)
{
    static const float special[] = {0.0f,  -0.0f,    1e-8f,   1e-40f /* denormal */,
                                    65504, 1e6f,     -1e6f,   -3.25f,
                                    1e30f, -1e-30f,  1.0f / 3, INFINITY};
    sf_image image = new_image(32, 16, 3, SF_PIXEL_FLOAT);
    float *samples = image.pixels;
    uint32_t state = 12345;
    for (size_t i = 0; i < sample_count(&image); i++) {
        state = state * 1664525u + 1013904223u;
        samples[i] = i < sizeof special / sizeof special[0]
                         ? special[i]
                         : ldexpf((float)(state >> 8) / (1 << 24) - 0.5f,
                                  (int)(state % 60) - 30);
    }
    check_bit_exact("float.exr", &image, 0, SF_PIXEL_FLOAT);
    check_bit_exact("float.tif", &image, 0, SF_PIXEL_FLOAT);
    sf_image_free(&image);

    /* Values half represents exactly: k/1024, the extremes, subnormals. */
    static const float half_special[] = {65504, -65504, 0x1p-24f, 0x1p-14f, -0.0f};
    sf_image halves = new_image(64, 32, 4, SF_PIXEL_FLOAT);
    float *half_samples = halves.pixels;
    for (size_t i = 0; i < sample_count(&halves); i++)
        half_samples[i] = i < sizeof half_special / sizeof half_special[0]
                              ? half_special[i]
                              : (float)((int)(i % 4096) - 2048) / 1024;
    check_bit_exact("half.exr", &halves, SF_PIXEL_HALF, SF_PIXEL_HALF);
    sf_image_free(&halves);

    /* Integer images go to EXR as half. */
    sf_image u16 = new_image(4, 4, 1, SF_PIXEL_U16);
    sf_image back = write_and_read("u16.exr", &u16, 0);
    CHECK(back.type == SF_PIXEL_HALF);
    sf_image_free(&back);
    sf_image_free(&u16);
}

/* JPEG and Radiance HDR are lossy: a smooth image comes back close. */
static void test_lossy_formats(void)
{
    sf_image gradient = new_image(64, 64, 3, SF_PIXEL_U8);
    uint8_t *pixel = gradient.pixels;
    for (int y = 0; y < 64; y++)
        for (int x = 0; x < 64; x++, pixel += 3) {
            pixel[0] = (uint8_t)(x * 4);
            pixel[1] = (uint8_t)(y * 4);
            pixel[2] = (uint8_t)((x + y) * 2);
        }
    sf_image jpeg = write_and_read("gradient.jpg", &gradient, 0);
    CHECK(jpeg.type == SF_PIXEL_U8 && jpeg.channels == 3);
    int worst = 0;
    for (size_t i = 0; jpeg.pixels && i < sample_count(&gradient); i++) {
        int difference = abs(((uint8_t *)jpeg.pixels)[i] - ((uint8_t *)gradient.pixels)[i]);
        worst = difference > worst ? difference : worst;
    }
    CHECK_MSG(worst <= 4, "JPEG differs by up to %d of 255", worst);
    sf_image_free(&jpeg);
    sf_image_free(&gradient);

    /* RGBE: an 8-bit mantissa shared by the pixel's channels. */
    sf_image light = new_image(16, 16, 3, SF_PIXEL_FLOAT);
    float *samples = light.pixels;
    for (size_t i = 0; i < sample_count(&light); i++)
        samples[i] = exp2f((float)(i % 97) / 8 - 6);
    sf_image hdr = write_and_read("light.hdr", &light, 0);
    CHECK(hdr.type == SF_PIXEL_FLOAT && hdr.channels == 3);
    for (size_t p = 0; hdr.pixels && p < sample_count(&light); p += 3) {
        float brightest = fmaxf(samples[p], fmaxf(samples[p + 1], samples[p + 2]));
        for (int c = 0; c < 3; c++)
            CHECK_NEAR(((float *)hdr.pixels)[p + c], samples[p + c], brightest / 128);
    }
    sf_image_free(&hdr);
    sf_image_free(&light);
}

/* Converts {0, 1, 0.5, -1, 2} from float to `from`, on to `to`, and back to
 * float: integer types clamp to [0,1] and quantise, half keeps everything. */
static void check_conversion(sf_pixel_type from, sf_pixel_type to)
{
    static const float values[] = {0, 1, 0.5f, -1, 2};
    sf_image source = new_image(5, 1, 1, SF_PIXEL_FLOAT);
    memcpy(source.pixels, values, sizeof values);
    sf_image a, b, result;
    sf_error err;
    CHECK_MSG(sf_image_convert(&source, from, &a, &err), "%s", err.message);
    CHECK_MSG(sf_image_convert(&a, to, &b, &err), "%s", err.message);
    CHECK_MSG(sf_image_convert(&b, SF_PIXEL_FLOAT, &result, &err), "%s", err.message);
    bool clamps = from <= SF_PIXEL_U16 || to <= SF_PIXEL_U16;
    for (int i = 0; i < 5; i++) {
        float expected = clamps ? fminf(fmaxf(values[i], 0), 1) : values[i];
        CHECK_NEAR(((float *)result.pixels)[i], expected, clamps ? 0.5 / 255 + 1e-6 : 0);
    }
    sf_image_free(&source);
    sf_image_free(&a);
    sf_image_free(&b);
    sf_image_free(&result);
}

static void test_convert(void)
{
    for (int from = SF_PIXEL_U8; from <= SF_PIXEL_FLOAT; from++)
        for (int to = SF_PIXEL_U8; to <= SF_PIXEL_FLOAT; to++)
            check_conversion((sf_pixel_type)from, (sf_pixel_type)to);

    /* Exact values: rounding to nearest, and IEEE half bit patterns. */
    sf_image u16 = new_image(4, 1, 1, SF_PIXEL_U16);
    uint16_t *u16_samples = u16.pixels;
    u16_samples[0] = 32767; /* 127.498 of 255 */
    u16_samples[1] = 32768; /* 127.502 of 255 */
    u16_samples[2] = 257;
    u16_samples[3] = 65535;
    sf_image u8, back16;
    sf_error err;
    CHECK(sf_image_convert(&u16, SF_PIXEL_U8, &u8, &err));
    CHECK(memcmp(u8.pixels, (uint8_t[]){127, 128, 1, 255}, 4) == 0);
    CHECK(sf_image_convert(&u8, SF_PIXEL_U16, &back16, &err));
    CHECK(memcmp(back16.pixels, (uint16_t[]){32639, 32896, 257, 65535}, 8) == 0);

    sf_image floats = new_image(4, 1, 1, SF_PIXEL_FLOAT);
    memcpy(floats.pixels, (float[]){1, -2, 65504, 0x1p-24f}, 16);
    sf_image halves;
    CHECK(sf_image_convert(&floats, SF_PIXEL_HALF, &halves, &err));
    CHECK(memcmp(halves.pixels, (uint16_t[]){0x3C00, 0xC000, 0x7BFF, 0x0001}, 8) == 0);

    sf_image_free(&u16);
    sf_image_free(&u8);
    sf_image_free(&back16);
    sf_image_free(&floats);
    sf_image_free(&halves);

    sf_image bad;
    CHECK(!sf_image_alloc(&bad, 0, 4, 3, SF_PIXEL_U8, &err));
    CHECK(!sf_image_alloc(&bad, 4, 4, 5, SF_PIXEL_U8, &err));
    CHECK(!sf_image_alloc(&bad, 4, 4, 3, (sf_pixel_type)0, &err));
    CHECK(!sf_image_alloc(&bad, INT_MAX, INT_MAX, 4, SF_PIXEL_FLOAT, &err));
    CHECK(bad.pixels == NULL);
}

static bool same_file_bytes(const char *path, const char *bytes, size_t size)
{
    char *now;
    size_t now_size;
    sf_error err;
    if (!sf_file_read(path, &now, &now_size, &err))
        return false;
    bool same = now_size == size && memcmp(now, bytes, size) == 0;
    free(now);
    return same;
}

/* A write that fails leaves the target as it was and nothing beside it. */
static void check_failed_write_keeps(const char *name, const sf_image *image,
                                     const char *expect_in_message)
{
    char path[4096];
    path_in_test_dir(name, path, sizeof path);
    char *before;
    size_t before_size;
    sf_error err;
    CHECK_MSG(sf_file_read(path, &before, &before_size, &err), "%s", err.message);
    CHECK_MSG(!sf_image_write(path, image, NULL, &err), "writing %s succeeded", name);
    CHECK_MSG(strstr(err.message, path), "no file name in: %s", err.message);
    CHECK_MSG(strstr(err.message, expect_in_message), "no \"%s\" in: %s",
              expect_in_message, err.message);
    CHECK_MSG(same_file_bytes(path, before, before_size), "%s changed", name);
    CHECK(sf_test_count_temporaries(test_dir, false) == 0);
    free(before);
}

static void test_atomic_writes(void)
{
    sf_image rgb = new_image(8, 8, 3, SF_PIXEL_FLOAT);
    sf_image rgba = new_image(8, 8, 4, SF_PIXEL_FLOAT);
    char path[4096];
    sf_error err;

    path_in_test_dir("missing/out.png", path, sizeof path);
    CHECK(!sf_image_write(path, &rgb, NULL, &err));
    CHECK_MSG(strstr(err.message, path), "no file name in: %s", err.message);
    path_in_test_dir("missing", path, sizeof path);
    CHECK(!sf_test_file_exists(path));

    /* Radiance HDR refuses four channels, after the format is known. */
    path_in_test_dir("keep.hdr", path, sizeof path);
    CHECK(sf_image_write(path, &rgb, NULL, &err));
    check_failed_write_keeps("keep.hdr", &rgba, "3-channel");

    path_in_test_dir("keep.xyz", path, sizeof path);
    CHECK(sf_test_write_file(path, "not written by skinforge\n"));
    check_failed_write_keeps("keep.xyz", &rgb, ".png, .exr");

    /* Written in full, then the rename fails: a directory holds the name. */
    path_in_test_dir("taken.png", path, sizeof path);
    CHECK(mkdir(path, 0755) == 0);
    CHECK(!sf_image_write(path, &rgb, NULL, &err));
    CHECK_MSG(strstr(err.message, path), "no file name in: %s", err.message);
    CHECK(sf_test_count_temporaries(test_dir, false) == 0);

    sf_image_free(&rgb);
    sf_image_free(&rgba);
}

static void check_read_fails(const char *name)
{
    char path[4096];
    path_in_test_dir(name, path, sizeof path);
    sf_image image;
    sf_error err;
    CHECK_MSG(!sf_image_read(path, &image, &err), "reading %s succeeded", name);
    CHECK_MSG(strstr(err.message, path) && strstr(err.message, "cannot read image"),
              "unclear error: %s", err.message);
    CHECK_MSG(!strchr(err.message, '\n'), "not one line: %s", err.message);
    CHECK(image.pixels == NULL);
}

static void test_bad_files(void)
{
    char path[4096];
    path_in_test_dir("garbage.png", path, sizeof path);
    CHECK(sf_test_write_file(path, "this is not a PNG file\n"));
    check_read_fails("garbage.png");
    check_read_fails("absent.exr");

    /* An EXR cut in half. (Not a PNG: OIIO 2.4's PNG reader leaks a string
     * when libpng gives up on a truncated file, and prints to stderr.) */
    char *bytes;
    size_t size;
    sf_error err;
    path_in_test_dir("float.exr", path, sizeof path);
    CHECK_MSG(sf_file_read(path, &bytes, &size, &err), "%s", err.message);
    path_in_test_dir("truncated.exr", path, sizeof path);
    CHECK(sf_file_write_atomic(path, bytes, size / 2, &err));
    free(bytes);
    check_read_fails("truncated.exr");
}

static void test_radiance_asset(void)
{
    const char *path = sf_test_shared_asset("env/royal_esplanade_1k.hdr");
    sf_image image;
    sf_error err;
    CHECK_MSG(sf_image_read(path, &image, &err), "%s", err.message);
    CHECK(image.width == 1024 && image.height == 512);
    CHECK(image.channels == 3 && image.type == SF_PIXEL_FLOAT);
    size_t bad = 0;
    for (size_t i = 0; image.pixels && i < sample_count(&image); i++) {
        float value = ((float *)image.pixels)[i];
        bad += !isfinite(value) || value < 0;
    }
    CHECK_MSG(bad == 0, "%zu samples not finite or negative", bad);
    sf_image_free(&image);
}

int main(void)
{
    test_dir = sf_test_tmpdir("test_image");
    test_png();
    test_exr();
    test_lossy_formats();
    test_convert();
    CHECK(sf_test_count_temporaries(test_dir, false) == 0);
    test_atomic_writes();
    test_bad_files();
    /* The shared asset comes last: without it the test reports a skip, which
     * must not hide a failure above. */
    if (sf_test_failures)
        return sf_test_finish("test_image");
    test_radiance_asset();
    return sf_test_finish("test_image");
}
