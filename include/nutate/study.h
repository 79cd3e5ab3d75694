/* nutate — a study: the scenarios to show side by side, each with its model and its trajectory,
 * and the one clock their frames share. What `render` and `still` do, as library calls:
 *
 *   nt_study_def def = nt_study_def_default();
 *   def.scenarios = (const char *[]){ "direct", "retrograde" };
 *   def.scenario_count = 2;
 *   nt_study *s; nt_study_create(&def, &s, &err);        (loads; cheap)
 *   nt_study_integrate(s, -1.0, 0.0, &err);               (models and trajectories)
 *   for k in 0 .. nt_study_frame_count(s, fps) - 1:
 *       nt_frame_render(fr, nt_study_panes(s), nt_study_pane_count(s),
 *                       nt_study_frame_time(s, k, fps), &img, &err);
 *   nt_study_destroy(s);
 *
 * Scenarios are loaded, overridden (def.sets, def.duration) and validated in that order; a
 * composite scenario ([scenario] panes = ...) expands into its panes. Owner: the study module.
 * Threads: any thread, one at a time per nt_study; different ones in parallel. */
#ifndef NUTATE_STUDY_H
#define NUTATE_STUDY_H

#include <stdbool.h>
#include <stddef.h>

#include "nutate/export.h"
#include "nutate/frame.h"
#include "nutate/result.h"
#include "nutate/scenario.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Panes a study shows side by side at most. */
#define NT_STUDY_MAX_PANES 8
/* Scenarios a composite expansion yields at most (8 names of up to 8 panes each). */
#define NT_STUDY_MAX_SCENARIOS 64
/* Trajectory samples a pane keeps at most (about 0.5 KiB each): memory is flat in the length
 * of a render past about 9 minutes of video (docs/output.md). */
#define NT_STUDY_MAX_SAMPLES 32768

typedef struct nt_study_def {
    const char *const *scenarios; /* preset names or paths; none: default_scenario */
    int scenario_count;
    const char *default_scenario; /* default "direct-vs-retrograde" */
    const char *const *sets;      /* "section.key=value" overrides, applied in order */
    int set_count;
    double duration; /* s; > 0: replaces every scenario's duration */
} nt_study_def;

NT_API nt_study_def nt_study_def_default(void);

/* Loads one scenario (preset name or path), applies def's overrides and validates it: what
 * `simulate` runs. Errors name the file and key (NT_ERR_INPUT). */
NT_API nt_result nt_study_load_scenario(const nt_study_def *def, const char *name_or_path, nt_scenario *dest,
                                        nt_error *err);
/* Loads def's scenarios, a composite expanding into its panes: a pane's name is a path relative
 * to the composite's file when such a file exists, else a preset or a path; the composite's
 * duration, when given, applies to each pane. *panes is malloc'd (free() it) and holds *count
 * scenarios (at most NT_STUDY_MAX_SCENARIOS). title (may be NULL) gets the composite's title when
 * def names exactly one composite, else "". */
NT_API nt_result nt_study_load_panes(const nt_study_def *def, nt_scenario **panes, int *count, char *title,
                                     size_t title_size, nt_error *err);

/* The default output stem for a scenario argument: its file name without directory and
 * extension ("examples/dzhanibekov.ini" -> "dzhanibekov"). */
NT_API void nt_study_name_of(const char *name_or_path, char *dest, size_t size);

typedef struct nt_study nt_study;

/* Loads the panes (at most NT_STUDY_MAX_PANES, else NT_ERR_INPUT) and sets the clock; nothing
 * is integrated yet, so work limits can be checked first. */
NT_API nt_result nt_study_create(const nt_study_def *def, nt_study **out, nt_error *err);
/* Builds each pane's model and integrates it from 0 to t_end (s; < 0: the whole duration;
 * a pane whose panels or captions need the whole run integrates it all regardless) with
 * samples every dt (s; <= 0: 1/60 s of video time, fewer past NT_STUDY_MAX_SAMPLES). */
NT_API nt_result nt_study_integrate(nt_study *s, double t_end, double dt, nt_error *err);
/* destroy(NULL) does nothing. */
NT_API void nt_study_destroy(nt_study *s);

NT_API int nt_study_pane_count(const nt_study *s);
/* The panes to pass to nt_frame_render (valid after integrate). */
NT_API const nt_pane *nt_study_panes(const nt_study *s);
NT_API const nt_scenario *nt_study_scenario(const nt_study *s, int pane);
/* s of simulated time: the longest pane's. */
NT_API double nt_study_duration(const nt_study *s);
/* Simulated s per video s: the first pane's view.time_scale, or automatic (nutate/plot_video.h's
 * nt_video_time_scale). */
NT_API double nt_study_time_scale(const nt_study *s);
/* The first scenario argument's stem (nt_study_name_of). */
NT_API const char *nt_study_name(const nt_study *s);
/* Frames of a video at fps frames per second: round(duration / time_scale * fps), at least 1;
 * a double so that callers can check limits before converting. */
NT_API double nt_study_frame_count(const nt_study *s, int fps);
/* Simulated time of frame k (s): k * time_scale / fps, never past the duration. */
NT_API double nt_study_frame_time(const nt_study *s, long k, int fps);

/* ---- Frame ranges: one render split into chunks (frame_range.c) ---------------------------- */

/* Frames [first, last) of a render of `frames` frames (>= 1): `frames_spec` "A:B" (0 <= A < B
 * <= frames; "A:" runs to the end), or `chunk_spec` "K/N", the K-th (from 1) of N near-equal
 * chunks: [floor((K-1) frames / N), floor(K frames / N)). Neither given: [0, frames). Both, or
 * a range outside the render, is NT_ERR_INPUT naming the option. */
NT_API nt_result nt_study_frame_range(long frames, const char *frames_spec, const char *chunk_spec, long *first,
                                      long *last, nt_error *err);
/* The frames of a video of s at fps (nt_study_frame_count), refused past the work limit
 * NT_LIMIT_FRAMES unless no_limits (nutate/limits.h) and at 2e9 regardless, and the range
 * [*first, *last) of frames_spec or chunk_spec (nt_study_frame_range): `render`'s checks before
 * any integration. NT_ERR_INPUT says what to change. */
NT_API nt_result nt_study_video_frames(const nt_study *s, int fps, bool no_limits, const char *frames_spec,
                                       const char *chunk_spec, long *frames, long *first, long *last, nt_error *err);

/* Renders frames [def->first, def->last) of s (integrated) with fr into img, in order, each
 * hashed into def->md5 and queued on def->video (either may be NULL); stops at the first error,
 * or with NT_ERR_INTERRUPTED when def->should_stop returns nonzero before a frame. */
typedef struct nt_study_render_def {
    int fps;                                             /* frames per second of the video clock */
    long first, last;                                    /* the frames to render */
    struct nt_video_writer *video;                       /* nutate/video.h */
    struct nt_framemd5 *md5;                             /* nutate/framemd5.h */
    int (*should_stop)(void);                            /* NULL: never */
    void (*progress)(long done, long total, void *user); /* NULL: none; after every frame */
    void *user;
} nt_study_render_def;

/* 30 fps, no frames, no outputs. */
NT_API nt_study_render_def nt_study_render_def_default(void);

NT_API nt_result nt_study_render_frames(const nt_study *s, nt_frame_renderer *fr, const nt_study_render_def *def,
                                        nt_image *img, nt_error *err);

/* ---- A video of a study: `nutate render`'s work (render_video.c) --------------------------- */

typedef struct nt_study_video_def {
    nt_frame_def frame;                                  /* the renderer (nutate/frame.h) */
    struct nt_video_def *video;                          /* the output (nutate/video.h): path, size, fps, codec options;
                                 * its first_frame is set to `first` */
    const char *framemd5;                                /* also the MD5 of every frame at video->fps, one line each
                                 * (nutate/framemd5.h); NULL: none */
    long first, last;                                    /* frames [first, last) on the study's clock at video->fps */
    int (*should_stop)(void);                            /* NULL: never; nonzero before a frame: NT_ERR_INTERRUPTED */
    void (*progress)(long done, long total, void *user); /* NULL: none; after every frame */
    void *user;
} nt_study_video_def;

/* nt_frame_def_default(), no video (NT_ERR_INPUT until one is given), no MD5s, no frames. */
NT_API nt_study_video_def nt_study_video_def_default(void);
/* Renders frames [def->first, def->last) of s (integrated) into def->video and def->framemd5,
 * each written whole or not at all. stale_removed (may be NULL) gets the frames of a longer
 * earlier PNG sequence removed (nt_video_writer_stale_removed). */
NT_API nt_result nt_study_render_video(const nt_study *s, const nt_study_video_def *def, long *stale_removed,
                                       nt_error *err);

#ifdef __cplusplus
}
#endif

#endif
