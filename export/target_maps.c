/* The maps target: what `skinforge generate` writes (the set's own
 * channels, OpenGL normal, textures.json: platform/texture_set_files.c),
 * here with island padding; with --exr-layers also layers.exr, every
 * channel of the export a named layer, half floats, linear. */
#include "sf_export.h"

static bool write_layers(sf_export_context *context, sf_file_set *files, sf_error *err)
{
    const sf_texture_set *set = sf_export_padded(context);
    static const struct {
        sf_export_channel channel;
        sf_channel needs;   /* a channel of the set it needs, or SF_CHANNEL_COUNT */
    } layers[] = {
        {SF_EXPORT_BASE_COLOR, SF_CHANNEL_ALBEDO},
        {SF_EXPORT_NORMAL, SF_CHANNEL_NORMAL},
        {SF_EXPORT_HEIGHT, SF_CHANNEL_HEIGHT},
        {SF_EXPORT_REFLECTIVITY, SF_CHANNEL_REFLECTIVITY},
        {SF_EXPORT_SPECULAR, SF_CHANNEL_SPECULAR},
        {SF_EXPORT_ROUGHNESS, SF_CHANNEL_COUNT},
        {SF_EXPORT_AO, SF_CHANNEL_COUNT},
        {SF_EXPORT_THICKNESS, SF_CHANNEL_COUNT},
    };
    enum { COUNT = sizeof layers / sizeof layers[0] };
    /* Packed as an .exr file is: half floats. */
    sf_export_file packs[COUNT];
    sf_image images[COUNT];
    sf_image_layer described[COUNT];
    int count = 0;
    for (int i = 0; i < COUNT; i++)
        if (layers[i].needs == SF_CHANNEL_COUNT || set->textures[layers[i].needs])
            packs[count++] = (sf_export_file){.name = "layer.exr",
                                              .channels = {layers[i].channel}};
    if (!sf_export_pack(context, packs, count, SF_EXPORT_NORMAL_OPENGL, images, err))
        return false;
    for (int i = 0; i < count; i++) {
        sf_export_channel channel = packs[i].channels[0];
        described[i] = (sf_image_layer){
            .name = sf_export_channel_name(channel), .image = &images[i],
            .file_type = SF_PIXEL_HALF,
            .colour_space = channel == SF_EXPORT_BASE_COLOR ? "scene-linear Rec.709 (lin_rec709)"
                                                            : "raw (data)"};
    }
    return sf_file_set_add_layers(files, "layers.exr", described, count, err);
}

static bool write_maps(sf_export_context *context, const sf_export_target *target,
                       sf_file_set *files, sf_error *err)
{
    (void)target;
    const sf_export_material *m = sf_export_material_of(context);
    sf_texture_set_write_desc desc = {.folder = m->name, .preset = m->name, .seed = m->seed,
                                      .model = m->baked ? m->model : NULL};
    return sf_texture_set_add_files(sf_export_padded(context), sf_export_colour_config(context), &desc,
                                    files, err) &&
           (!m->exr_layers || write_layers(context, files, err));
}

const sf_export_target sf_export_target_maps = {
    .name = "maps",
    .summary = "the set's own maps as generate writes them, padded (+ layers.exr)",
    .write = write_maps,
};
