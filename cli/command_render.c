/* skinforge render: one frame of a model in an environment, headless, to
 * PNG (display-referred, through the OCIO view) or EXR (scene-linear). */
#include "frame_timings.h"
#include "render_options.h"

#include <stdio.h>
#include <string.h>

static const char usage_intro[] =
    "usage: skinforge render [options]\n"
    "\n"
    "Renders the model in the environment through the thesis pipeline\n"
    "(texture-space diffusion, multi-scale SSAO, environment reflections,\n"
    "Equation 4) and writes one image. Defaults: the creature bust in the\n"
    "procedural studio, three lights, 1280x720. A scene file sets camera,\n"
    "lights, environment, model, size and every parameter below\n"
    "(docs/scene.md); flags given after it override it.\n"
    "\n";

/* --timings: the median over repeated frames of each pass's GPU time (GL
 * timer queries) and of the frame's wall time (draw to glFinish). The
 * first frame, already drawn, paid for the texture-space raster, the shadow
 * maps and shader warm-up; later frames show the steady state, and the
 * passes only the first ran are printed with their one cost. llvmpipe's
 * timer queries read 0 for compute passes: there the wall time is the
 * measure. */
static bool print_timings(sf_renderer *renderer, const sf_scene *scene,
                          const sf_render_settings *settings, sf_error *err)
{
    enum { FRAMES = 9 };
    sf_timed_frames timed;
    if (!sf_time_frames(renderer, scene, settings, FRAMES, &timed, err)) {
        sf_timed_frames_free(&timed);
        return false;
    }
    printf("timings: %dx%d, lightmap %d, %s mode, ao %s, translucency %g, median of %d "
           "frames\n", scene->width, scene->height, settings->lightmap_size,
           sf_shading_name(settings->shading),
           sf_ao_mode_name(sf_ao_mode_resolve(settings->ao, settings->shading)),
           settings->skin.translucency, FRAMES);
    const sf_frame_timings *first = &timed.first;
    for (int i = 0; i < first->pass_count; i++)
        if (!sf_timed_frames_every_frame(&timed, i))
            printf("  %-24s %8.3f ms GPU (first frame: %s)\n", first->pass_names[i],
                   first->gpu_ms[i],
                   strcmp(first->pass_names[i], "shadow_maps") == 0
                       ? "again when the lights or the mesh change"
                       : "again when the mesh, lightmap size or mode change");
    for (int i = 0; i < timed.frames[0].pass_count; i++)
        printf("  %-24s %8.3f ms GPU\n", timed.frames[0].pass_names[i],
               sf_timed_frames_spread(&timed, i).median_ms);
    printf("  %-24s %8.3f ms GPU, %.3f ms wall\n", "frame",
           sf_timed_frames_spread(&timed, SF_TIMED_FRAME_GPU).median_ms,
           sf_timed_frames_spread(&timed, SF_TIMED_FRAME_WALL).median_ms);
    sf_timed_frames_free(&timed);
    return true;
}

static bool render(render_options *o, sf_error *err)
{
    const char *out = o->out ? o->out : "render.png";
    bool exr;
    if (!sf_output_kind(out, &exr, err))
        return false;
    sf_session session;
    sf_session_desc desc = sf_render_options_session(o);
    if (!sf_session_open(&session, &desc, err))
        return false;
    char note[8192];
    if (sf_session_size_note(&session, &desc, note, sizeof note))
        fprintf(stderr, "note: %s\n", note);
    bool ok = sf_session_draw(&session, &o->scene, &o->settings, err) &&
              (!o->timings || print_timings(session.renderer, &o->scene, &o->settings, err)) &&
              sf_session_write(&session, out, err);
    if (ok)
        printf("wrote %s (%dx%d, %s, %s, %s)\n", out, o->scene.width, o->scene.height,
               sf_render_view_name(o->settings.view), sf_gl_context_backend(session.context),
               exr ? "scene-linear" : "display-referred");
    sf_session_close(&session);
    return ok;
}

int sf_command_render(int argc, char **argv)
{
    render_options options;
    sf_render_options_defaults(&options);
    sf_error err = {0};
    int parsed = sf_render_options_parse_all(argc, argv, "render", usage_intro, &options, &err);
    if (parsed <= 0) {
        sf_render_options_free(&options);
        return parsed < 0 ? sf_cli_fail(&err) : 0;
    }
    bool ok = render(&options, &err);
    sf_render_options_free(&options);
    return ok ? 0 : sf_cli_fail(&err);
}
