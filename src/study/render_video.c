/* nutate — a video of a study (nutate/study.h): the writer, the frame MD5s and the renderer
 * around nt_study_render_frames, each output written whole or not at all. */
#include "nutate/framemd5.h"
#include "nutate/study.h"
#include "nutate/video.h"

nt_study_video_def nt_study_video_def_default(void)
{
    return (nt_study_video_def){ .frame = nt_frame_def_default() };
}

nt_result nt_study_render_video(const nt_study *s, const nt_study_video_def *def, long *stale_removed, nt_error *err)
{
    nt_error scratch = { 0 }; /* err may be NULL: a message for this function to read back */
    if (!err)
        err = &scratch;
    if (stale_removed)
        *stale_removed = 0;
    if (!s || !def || !def->video)
        return nt_error_set(err, NT_ERR_INPUT, "nt_study_render_video: %s is NULL",
                            !s     ? "s"
                            : !def ? "def"
                                   : "def->video");
    nt_video_def vdef = *def->video;
    vdef.first_frame = def->first;
    nt_frame_renderer *fr = NULL;
    nt_video_writer *vw = NULL;
    nt_framemd5 *md5 = NULL;
    nt_image img = { 0 };
    nt_result r = nt_video_writer_create(&vdef, &vw, err);
    if (r == NT_OK && def->framemd5 && (r = nt_framemd5_open(def->framemd5, vdef.fps, 1, &md5, err)) == NT_OK)
        r = nt_framemd5_set_first_frame(md5, def->first, err);
    if (r == NT_OK)
        r = nt_frame_renderer_create(&def->frame, &fr, err);
    nt_study_render_def rdef = { .fps = vdef.fps,
                                 .first = def->first,
                                 .last = def->last,
                                 .video = vw,
                                 .md5 = md5,
                                 .should_stop = def->should_stop,
                                 .progress = def->progress,
                                 .user = def->user };
    if (r == NT_OK)
        r = nt_study_render_frames(s, fr, &rdef, &img, err); /* on failure the temporary goes with the writer */
    if (r == NT_OK)
        r = nt_video_writer_finish(vw, err);
    if (r == NT_OK && md5) {
        nt_framemd5 *m = md5;
        md5 = NULL;
        r = nt_framemd5_close(m, err);
    }
    if (r == NT_OK && stale_removed)
        *stale_removed = nt_video_writer_stale_removed(vw);
    nt_image_destroy(&img);
    nt_framemd5_abort(md5);
    nt_frame_renderer_destroy(fr);
    nt_video_writer_destroy(vw);
    return r;
}
