/* nutate — a sweep point's picture (see nutate/sweep.h): its last frame as a PNG, or its whole
 * animation as a small MP4, beside its result. */
#include <stdio.h>

#include "nutate/frame.h"
#include "nutate/png.h"
#include "nutate/study.h"
#include "nutate/video.h"
#include "sweep_internal.h"

#define VIDEO_WIDTH 640
#define VIDEO_HEIGHT 360
#define VIDEO_FPS 30

nt_result nt_sweep_point_render(const char *dir, int index, nt_sweep_render render, nt_error *err)
{
    char scenario[NT_PATH_MAX + 64], out[NT_PATH_MAX + 64];
    nt_sweep_path(scenario, sizeof scenario, dir, "points", index, ".ini");
    nt_sweep_path(out, sizeof out, dir, "results", index, render == NT_SWEEP_RENDER_STILL ? ".png" : ".mp4");
    const char *names[] = { scenario };
    nt_study_def sdef = nt_study_def_default();
    sdef.scenarios = names;
    sdef.scenario_count = 1;
    nt_study *s = NULL;
    nt_frame_renderer *fr = NULL;
    nt_video_writer *vw = NULL;
    nt_image img = { 0 };
    bool still = render == NT_SWEEP_RENDER_STILL;
    nt_frame_def fdef = nt_frame_def_default();
    if (!still) {
        fdef.width = VIDEO_WIDTH;
        fdef.height = VIDEO_HEIGHT;
    }
    nt_result r = nt_study_create(&sdef, &s, err);
    long frames = r == NT_OK ? (long)nt_study_frame_count(s, VIDEO_FPS) : 0;
    if (r == NT_OK)
        r = nt_study_integrate(s, -1.0, 0.0, err);
    if (r == NT_OK)
        r = nt_frame_renderer_create(&fdef, &fr, err);
    if (r == NT_OK && still) {
        r = nt_frame_render(fr, nt_study_panes(s), nt_study_pane_count(s), nt_study_duration(s), &img, err);
        if (r == NT_OK)
            r = nt_png_write(out, &img, err);
    } else if (r == NT_OK) {
        nt_video_def vdef = nt_video_def_default();
        vdef.path = out;
        vdef.width = fdef.width;
        vdef.height = fdef.height;
        vdef.fps = VIDEO_FPS;
        r = nt_video_writer_create(&vdef, &vw, err);
        nt_study_render_def rdef = nt_study_render_def_default();
        rdef.fps = VIDEO_FPS;
        rdef.last = frames;
        rdef.video = vw;
        if (r == NT_OK)
            r = nt_study_render_frames(s, fr, &rdef, &img, err);
        if (r == NT_OK)
            r = nt_video_writer_finish(vw, err);
    }
    nt_image_destroy(&img);
    nt_video_writer_destroy(vw);
    nt_frame_renderer_destroy(fr);
    nt_study_destroy(s);
    return r;
}
