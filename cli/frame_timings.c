/* Timing repeated frames (cli/frame_timings.h). */
#include "frame_timings.h"
#include "cli.h"
#include "sf_gl_context.h"

#include <stdlib.h>
#include <string.h>

static int compare_doubles(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

sf_ms_spread sf_ms_spread_of(double *values, int count)
{
    qsort(values, (size_t)count, sizeof values[0], compare_doubles);
    /* An even count takes the mean of the middle two, so that two frames'
     * median is not their slower one. */
    double median = count % 2 ? values[count / 2]
                              : 0.5 * (values[count / 2 - 1] + values[count / 2]);
    return (sf_ms_spread){median, values[0], values[count - 1]};
}

bool sf_time_frames(sf_renderer *renderer, const sf_scene *scene,
                    const sf_render_settings *settings, int count, sf_timed_frames *out,
                    sf_error *err)
{
    memset(out, 0, sizeof *out);
    if (!sf_renderer_timings(renderer, &out->first, err))
        return false;
    out->frames = calloc((size_t)count, sizeof out->frames[0]);
    out->wall_ms = calloc((size_t)count, sizeof out->wall_ms[0]);
    if (!out->frames || !out->wall_ms)
        return sf_error_set(err, "timings: out of memory for %d frames", count);
    for (int f = 0; f < count; f++) {
        double start = sf_seconds_now();
        if (!sf_renderer_draw(renderer, scene, settings, err))
            return false;
        sf_gl_finish();
        out->wall_ms[f] = (sf_seconds_now() - start) * 1e3;
        if (!sf_renderer_timings(renderer, &out->frames[f], err))
            return false;
        out->count = f + 1;
    }
    return true;
}

void sf_timed_frames_free(sf_timed_frames *timed)
{
    free(timed->frames);
    free(timed->wall_ms);
    memset(timed, 0, sizeof *timed);
}

double sf_timed_frames_value(const sf_timed_frames *timed, int which, int frame)
{
    if (which == SF_TIMED_FRAME_WALL)
        return timed->wall_ms[frame];
    if (which == SF_TIMED_FRAME_GPU)
        return timed->frames[frame].frame_gpu_ms;
    return timed->frames[frame].gpu_ms[which];
}

sf_ms_spread sf_timed_frames_spread(const sf_timed_frames *timed, int which)
{
    double *column = malloc((size_t)timed->count * sizeof column[0]);
    if (!column || !timed->count) {
        free(column);
        return (sf_ms_spread){0, 0, 0};
    }
    for (int f = 0; f < timed->count; f++)
        column[f] = sf_timed_frames_value(timed, which, f);
    sf_ms_spread spread = sf_ms_spread_of(column, timed->count);
    free(column);
    return spread;
}

bool sf_timed_frames_every_frame(const sf_timed_frames *timed, int first_pass)
{
    const sf_frame_timings *steady = &timed->frames[0];
    for (int k = 0; k < steady->pass_count; k++)
        if (strcmp(timed->first.pass_names[first_pass], steady->pass_names[k]) == 0)
            return true;
    return false;
}
