// sf_colour through OpenColorIO: a thin bridge, C types in and out. OCIO
// reports failures by throwing; every entry point that can throw turns the
// exception into an sf_error naming what it was doing.
#include "sf_colour.h"

#include "sf_embedded.h"

#include <OpenColorIO/OpenColorIO.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <exception>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

namespace OCIO = OCIO_NAMESPACE;

struct sf_colour_config {
    OCIO::ConstConfigRcPtr ocio;
    std::string source; // a path, or "built-in"
};

static const char embedded_config_name[] = "platform/colour/skinforge.ocio";

// Validates a freshly parsed config and wraps it.
static sf_colour_config *adopt_config(OCIO::ConstConfigRcPtr ocio,
                                      const char *source)
{
    ocio->validate(); // throws on a broken config: better now than mid-frame
    return new sf_colour_config{ocio, source};
}

extern "C" sf_colour_config *sf_colour_config_load_file(const char *path,
                                                        sf_error *err)
{
    try {
        // From the file itself, not a stream: OCIO then resolves the
        // config's relative LUT paths against the config's directory.
        return adopt_config(OCIO::Config::CreateFromFile(path), path);
    } catch (const std::exception &e) {
        sf_error_set(err, "%s: cannot load OCIO config: %s", path, e.what());
        return NULL;
    }
}

extern "C" sf_colour_config *sf_colour_config_load(sf_error *err)
{
    const char *path = getenv("OCIO");
    if (path && path[0])
        return sf_colour_config_load_file(path, err);
    size_t size = 0;
    const char *text = sf_embedded_file(embedded_config_name, &size);
    if (!text) {
        sf_error_set(err, "%s: not embedded in this build", embedded_config_name);
        return NULL;
    }
    try {
        std::istringstream stream(std::string(text, size));
        return adopt_config(OCIO::Config::CreateFromStream(stream), "built-in");
    } catch (const std::exception &e) {
        sf_error_set(err, "%s (built-in): cannot load OCIO config: %s",
                     embedded_config_name, e.what());
        return NULL;
    }
}

extern "C" void sf_colour_config_free(sf_colour_config *config)
{
    delete config;
}

extern "C" const char *sf_colour_config_source(const sf_colour_config *config)
{
    return config->source.c_str();
}

// The name accessors below return what OCIO has; OCIO answers "" for an
// index or name it does not know, and callers get NULL for that.
static const char *name_or_null(const char *name)
{
    return name && name[0] ? name : NULL;
}

static const char *display_or_default(const sf_colour_config *config,
                                      const char *display)
{
    return display ? display : config->ocio->getDefaultDisplay();
}

extern "C" int sf_colour_display_count(const sf_colour_config *config)
{
    return config->ocio->getNumDisplays();
}

extern "C" const char *sf_colour_display_name(const sf_colour_config *config,
                                              int index)
{
    return name_or_null(config->ocio->getDisplay(index));
}

extern "C" const char *sf_colour_default_display(const sf_colour_config *config)
{
    return name_or_null(config->ocio->getDefaultDisplay());
}

extern "C" int sf_colour_view_count(const sf_colour_config *config,
                                    const char *display)
{
    return config->ocio->getNumViews(display_or_default(config, display));
}

extern "C" const char *sf_colour_view_name(const sf_colour_config *config,
                                           const char *display, int index)
{
    return name_or_null(
        config->ocio->getView(display_or_default(config, display), index));
}

extern "C" const char *sf_colour_default_view(const sf_colour_config *config,
                                              const char *display)
{
    return name_or_null(
        config->ocio->getDefaultView(display_or_default(config, display)));
}

extern "C" int sf_colour_space_count(const sf_colour_config *config)
{
    return config->ocio->getNumColorSpaces();
}

extern "C" const char *sf_colour_space_name(const sf_colour_config *config,
                                            int index)
{
    return name_or_null(config->ocio->getColorSpaceNameByIndex(index));
}

// OCIO's CPU path takes packed RGB or RGBA; alpha passes through untouched.
static bool check_float_rgb(const sf_image *image, sf_error *err)
{
    if (image->type != SF_PIXEL_FLOAT || (image->channels != 3 && image->channels != 4) ||
        !image->pixels)
        return sf_error_set(err, "needs a float RGB or RGBA image (this one has "
                                 "%d channel(s) of type %d)",
                            image->channels, (int)image->type);
    return true;
}

// Runs a processor over a float image in place (throws OCIO::Exception).
static void apply_on_cpu(const OCIO::ConstProcessorRcPtr &processor,
                         sf_image *image)
{
    OCIO::PackedImageDesc pixels(image->pixels, image->width, image->height,
                                 image->channels);
    processor->getDefaultCPUProcessor()->apply(pixels);
}

static bool convert_colour_space(const sf_colour_config *config, const char *src,
                                 const char *dst, sf_image *image, sf_error *err)
{
    if (!check_float_rgb(image, err))
        return sf_error_prefix(err, "converting \"%s\" to \"%s\"", src, dst);
    try {
        apply_on_cpu(config->ocio->getProcessor(src, dst), image);
        return true;
    } catch (const std::exception &e) {
        return sf_error_set(err, "converting \"%s\" to \"%s\": %s", src, dst,
                            e.what());
    }
}

extern "C" bool sf_colour_to_scene_linear(const sf_colour_config *config,
                                          const char *from, sf_image *image,
                                          sf_error *err)
{
    return convert_colour_space(config, from ? from : OCIO::ROLE_TEXTURE_PAINT,
                                OCIO::ROLE_SCENE_LINEAR, image, err);
}

extern "C" bool sf_colour_from_scene_linear(const sf_colour_config *config,
                                            const char *to, sf_image *image,
                                            sf_error *err)
{
    return convert_colour_space(config, OCIO::ROLE_SCENE_LINEAR,
                                to ? to : OCIO::ROLE_TEXTURE_PAINT, image, err);
}

// A display and view with the config's defaults filled in (the names live in
// the caller's strings or in the config).
struct display_view {
    const char *display, *view;
};

static display_view resolve_display_view(const sf_colour_config *config,
                                         const char *display, const char *view)
{
    display_view chosen;
    chosen.display = display_or_default(config, display);
    chosen.view = view ? view : config->ocio->getDefaultView(chosen.display);
    return chosen;
}

// Scene-linear to display-encoded: the processor the CPU and the GPU share.
static OCIO::ConstProcessorRcPtr display_processor(const sf_colour_config *config,
                                                   display_view chosen)
{
    OCIO::DisplayViewTransformRcPtr transform = OCIO::DisplayViewTransform::Create();
    transform->setSrc(OCIO::ROLE_SCENE_LINEAR);
    transform->setDisplay(chosen.display);
    transform->setView(chosen.view);
    return config->ocio->getProcessor(transform);
}

extern "C" bool sf_colour_apply_display(const sf_colour_config *config,
                                        const char *display, const char *view,
                                        sf_image *image, sf_error *err)
{
    display_view chosen = resolve_display_view(config, display, view);
    if (!check_float_rgb(image, err))
        return sf_error_prefix(err, "display \"%s\", view \"%s\"", chosen.display,
                               chosen.view);
    try {
        apply_on_cpu(display_processor(config, chosen), image);
        return true;
    } catch (const std::exception &e) {
        return sf_error_set(err, "display \"%s\", view \"%s\": %s", chosen.display,
                            chosen.view, e.what());
    }
}

// What a display shader owns; sf_colour_display_shader points into it.
struct display_shader_storage {
    std::string glsl;
    std::vector<sf_colour_lut> luts;
    std::vector<std::vector<float>> values; // one table per lut
};

// Copies one table OCIO hands out (it lives only as long as the shader desc).
static void add_lut(display_shader_storage &storage, sf_colour_lut_kind kind,
                    const char *sampler_name, unsigned width, unsigned height,
                    unsigned depth, int channels, OCIO::Interpolation interpolation,
                    const float *values)
{
    sf_colour_lut lut = {};
    lut.kind = kind;
    snprintf(lut.sampler_name, sizeof lut.sampler_name, "%s", sampler_name);
    lut.width = (int)width;
    lut.height = (int)height;
    lut.depth = (int)depth;
    lut.channels = channels;
    // As OCIO's own GL helpers do: linear unless the table asks for nearest
    // (the tetrahedral 3D code reads texel centres, where both agree).
    lut.linear_filter = interpolation != OCIO::INTERP_NEAREST;
    storage.luts.push_back(lut);
    storage.values.emplace_back(values, values + (size_t)width * height * depth *
                                                      (size_t)channels);
}

// Collects the shader text and copies of every table from a filled desc.
static void extract_shader(const OCIO::GpuShaderDescRcPtr &desc,
                           display_shader_storage &storage)
{
    storage.glsl = desc->getShaderText();
    for (unsigned i = 0; i < desc->getNumTextures(); i++) {
        const char *texture_name, *sampler_name;
        unsigned width, height;
        OCIO::GpuShaderDesc::TextureType channel;
        OCIO::Interpolation interpolation;
        desc->getTexture(i, texture_name, sampler_name, width, height, channel,
                         interpolation);
        const float *values;
        desc->getTextureValues(i, values);
        // height > 1: a long 1D table OCIO folded into rows of a 2D texture.
        add_lut(storage, height > 1 ? SF_COLOUR_LUT_2D : SF_COLOUR_LUT_1D,
                sampler_name, width, height, 1,
                channel == OCIO::GpuShaderDesc::TEXTURE_RED_CHANNEL ? 1 : 3,
                interpolation, values);
    }
    for (unsigned i = 0; i < desc->getNum3DTextures(); i++) {
        const char *texture_name, *sampler_name;
        unsigned edge;
        OCIO::Interpolation interpolation;
        desc->get3DTexture(i, texture_name, sampler_name, edge, interpolation);
        const float *values;
        desc->get3DTextureValues(i, values);
        add_lut(storage, SF_COLOUR_LUT_3D, sampler_name, edge, edge, edge, 3,
                interpolation, values);
    }
    for (size_t i = 0; i < storage.luts.size(); i++)
        storage.luts[i].values = storage.values[i].data();
}

extern "C" bool sf_colour_display_shader_create(const sf_colour_config *config,
                                                const char *display,
                                                const char *view,
                                                const char *function_name,
                                                sf_colour_display_shader *out,
                                                sf_error *err)
{
    *out = sf_colour_display_shader{};
    display_view chosen = resolve_display_view(config, display, view);
    // OCIO names samplers PREFIX_lut1d_N... with the function name as prefix:
    // a name that fits function_name keeps them well inside sampler_name.
    if (!function_name || !function_name[0] ||
        strlen(function_name) >= sizeof out->function_name)
        return sf_error_set(err, "display \"%s\", view \"%s\": the shader "
                                 "function needs a name of 1 to %zu characters",
                            chosen.display, chosen.view,
                            sizeof out->function_name - 1);
    try {
        auto desc = OCIO::GpuShaderDesc::CreateShaderDesc();
        desc->setLanguage(OCIO::GPU_LANGUAGE_GLSL_4_0);
        desc->setFunctionName(function_name);
        // Named after the function, so two display shaders can share a program.
        desc->setResourcePrefix(function_name);
        OCIO::ConstGPUProcessorRcPtr gpu =
            display_processor(config, chosen)->getDefaultGPUProcessor();
        gpu->extractGpuShaderInfo(desc);
        if (desc->getNumUniforms() > 0)
            return sf_error_set(err, "display \"%s\", view \"%s\": the GPU shader "
                                     "needs %u dynamic uniform(s), which skinforge "
                                     "does not drive",
                                chosen.display, chosen.view, desc->getNumUniforms());
        auto storage = std::make_unique<display_shader_storage>();
        extract_shader(desc, *storage);
        snprintf(out->function_name, sizeof out->function_name, "%s", function_name);
        out->glsl = storage->glsl.data();
        out->lut_count = (int)storage->luts.size();
        out->luts = storage->luts.data();
        out->internal = storage.release();
        return true;
    } catch (const std::exception &e) {
        return sf_error_set(err, "display \"%s\", view \"%s\": cannot build the "
                                 "GPU shader: %s",
                            chosen.display, chosen.view, e.what());
    }
}

extern "C" void sf_colour_display_shader_free(sf_colour_display_shader *shader)
{
    delete static_cast<display_shader_storage *>(shader->internal);
    *shader = sf_colour_display_shader{};
}
