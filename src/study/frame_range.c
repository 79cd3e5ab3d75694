/* nutate — one render split into chunks (see nutate/study.h): the frame range of --frames A:B
 * or --chunk K/N, and the rendering of a range on the render's own clock, so that a chunk's
 * frames are those of the whole render, byte for byte. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "nutate/study.h"

#include "nutate/framemd5.h"
#include "nutate/limits.h"
#include "nutate/video.h"

/* A whole number >= 0 at *s, up to `stop`; false if there is none or it overflows. */
static bool whole(const char **s, char stop, long *dest)
{
    char *end;
    if (**s < '0' || **s > '9')
        return false;
    long long v = strtoll(*s, &end, 10);
    if (*end != stop || v > 2000000000LL)
        return false;
    *dest = (long)v;
    *s = end + (stop ? 1 : 0);
    return true;
}

nt_result nt_study_frame_range(long frames, const char *frames_spec, const char *chunk_spec, long *first, long *last,
                               nt_error *err)
{
    if (!first || !last)
        return nt_error_set(err, NT_ERR_INPUT, "nt_study_frame_range: NULL out-pointer");
    *first = 0;
    *last = frames;
    if (frames < 1)
        return nt_error_set(err, NT_ERR_INPUT, "a render of %ld frames has no range", frames);
    if (frames_spec && chunk_spec)
        return nt_error_set(err, NT_ERR_INPUT, "--frames and --chunk: give one of them");
    if (frames_spec) {
        const char *p = frames_spec;
        long a, b = frames;
        if (!whole(&p, ':', &a) || (*p && !whole(&p, 0, &b)))
            return nt_error_set(err, NT_ERR_INPUT, "--frames %s: needs A:B, whole frame numbers (or A: to the end)",
                                frames_spec);
        if (a >= b || b > frames)
            return nt_error_set(err, NT_ERR_INPUT, "--frames %s: needs 0 <= A < B <= %ld, the render's frames",
                                frames_spec, frames);
        *first = a;
        *last = b;
    } else if (chunk_spec) {
        const char *p = chunk_spec;
        long k, n;
        if (!whole(&p, '/', &k) || !whole(&p, 0, &n) || k < 1 || k > n)
            return nt_error_set(err, NT_ERR_INPUT, "--chunk %s: needs K/N with 1 <= K <= N", chunk_spec);
        if (n > frames)
            return nt_error_set(err, NT_ERR_INPUT, "--chunk %s: %ld chunks of a %ld-frame render leave some empty",
                                chunk_spec, n, frames);
        *first = (long)((long long)(k - 1) * frames / n);
        *last = (long)((long long)k * frames / n);
    }
    return NT_OK;
}

nt_result nt_study_video_frames(const nt_study *s, int fps, bool no_limits, const char *frames_spec,
                                const char *chunk_spec, long *frames, long *first, long *last, nt_error *err)
{
    if (!s || !frames || !first || !last)
        return nt_error_set(err, NT_ERR_INPUT, "nt_study_video_frames: %s is NULL", !s ? "s" : "an out-pointer");
    *frames = *first = *last = 0;
    double frames_d = nt_study_frame_count(s, fps);
    if (!no_limits && nt_limit_check("the video", (long long)fmin(frames_d, 9e18), NT_LIMIT_FRAMES, "frames",
                                     "lower --fps or --duration, or raise view.time_scale", err) != NT_OK)
        return NT_ERR_INPUT;
    if (!(frames_d < 2e9))
        return nt_error_set(err, NT_ERR_INPUT, "%.3g frames: too many even without limits", frames_d);
    *frames = (long)frames_d;
    return nt_study_frame_range(*frames, frames_spec, chunk_spec, first, last, err);
}

nt_study_render_def nt_study_render_def_default(void)
{
    return (nt_study_render_def){ .fps = 30 };
}

nt_result nt_study_render_frames(const nt_study *s, nt_frame_renderer *fr, const nt_study_render_def *def,
                                 nt_image *img, nt_error *err)
{
    if (!s || !fr || !def || !img)
        return nt_error_set(err, NT_ERR_INPUT, "nt_study_render_frames: NULL argument");
    for (long k = def->first; k < def->last; k++) {
        if (def->should_stop && def->should_stop())
            return nt_error_set(err, NT_ERR_INTERRUPTED, "interrupted");
        double t = nt_study_frame_time(s, k, def->fps);
        nt_result r = nt_frame_render(fr, nt_study_panes(s), nt_study_pane_count(s), t, img, err);
        if (r == NT_OK && def->md5)
            r = nt_framemd5_add(def->md5, img, err);
        if (r == NT_OK && def->video)
            r = nt_video_writer_add_swap(def->video, img, err);
        if (r != NT_OK)
            return r;
        if (def->progress)
            def->progress(k + 1 - def->first, def->last - def->first, def->user);
    }
    return NT_OK;
}
