/* nutate — video files through libavformat/libavcodec/libswscale: H.264 MP4 (yuv420p,
 * +faststart), VP9 WebM, GIF, or a numbered PNG sequence. Frames are encoded on a thread of
 * their own behind a bounded queue, so rendering and encoding overlap.
 * Owner: the output module.
 * Threads: any thread, one at a time per nt_video_writer (each encodes on a thread of its own);
 * different ones in parallel. */
#ifndef NUTATE_VIDEO_H
#define NUTATE_VIDEO_H

#include <stdbool.h>

#include "nutate/export.h"
#include "nutate/image.h"
#include "nutate/result.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef enum nt_video_format {
    NT_VIDEO_AUTO = 0, /* from the path's extension */
    NT_VIDEO_MP4,
    NT_VIDEO_WEBM,
    NT_VIDEO_GIF,
    NT_VIDEO_PNG_SEQUENCE /* path holds %d or %0Nd */
} nt_video_format;

typedef struct nt_video_def {
    const char *path;       /* output path (or pattern for a PNG sequence) */
    nt_video_format format; /* 0: from the extension */
    int width, height;      /* px, 1..16384; any size: MP4 (yuv420p needs even sizes) pads an odd
                                width/height to even by repeating the last column/row, so a 65x47
                                MP4 is 66x48; WebM, GIF and PNG keep the exact size */
    int fps;                /* frames per second, 1..1000 */
    int crf;                /* quality: H.264 1-51, VP9 1-63; 0 (or -1) = the codec's default here
                              * (18 / 32): a zeroed descriptor is never lossless by accident */
    const char *preset;     /* x264 preset (ultrafast ... placebo); NULL = "veryfast"; MP4 only */
    int queue_frames;       /* bounded queue length, frames; 0 = 8 */
    long first_frame;       /* the global index of the first frame (render --frames A:B): pts
                                and PNG numbers start there; 0 for a whole render */
    bool part;              /* one chunk of a longer render, to be joined by nt_video_concat:
                                H.264 without B-frames (decode order is display order, so the
                                parts' timestamps run on monotonically when joined), and a PNG
                                sequence leaves the other chunks' frames alone */
    bool lossless;          /* MP4, WebM: crf 0, the codec's lossless mode (`render --crf 0`) */
} nt_video_def;

NT_API nt_video_def nt_video_def_default(void);
/* The format a path's extension names, NT_VIDEO_AUTO when none fits (a pattern must end in
 * .png: "%d.mp4" and "x_%04d.jpg" are no format). */
NT_API nt_video_format nt_video_format_from_path(const char *path);
/* The frame size (px) a file of `format` has for frames of width x height: MP4 pads an odd
 * side to even (yuv420p; H.264 crops in steps of 2 px), the other formats keep the size. */
NT_API void nt_video_encoded_size(nt_video_format format, int width, int height, int *enc_width, int *enc_height);
/* What create would refuse about `path` itself, without writing anything: an unknown type, a
 * pattern that is no PNG pattern, a directory or other unsuitable target, an unwritable
 * place (NT_ERR_INPUT). For checking before any work starts. */
NT_API nt_result nt_video_output_check(const char *path, nt_error *err);
/* NT_ERR_INPUT when `other` (another output of the same command, named `what` in the message)
 * is the video file itself or, for a PNG sequence, one of the frames it would write or remove.
 * A NULL path or other is no output (NT_OK); a NULL what reads "output". */
NT_API nt_result nt_video_output_check_distinct(const char *path, const char *what, const char *other, nt_error *err);

/* The frame size and rate a format is made at when the user gives none: 1280 x 720 at 30 fps,
 * but a GIF (for a slide or a web page, where its 256-colour frames cost by the pixel) 640 x 360
 * at 15 fps. Fills the entries that are 0 (a lone --width keeps the default height). */
#define NT_VIDEO_GIF_WIDTH 640
#define NT_VIDEO_GIF_HEIGHT 360
#define NT_VIDEO_GIF_FPS 15
#define NT_VIDEO_GIF_MAX_FPS 50 /* frames/s: a delay of 2/100 s, the shortest browsers honour */
NT_API void nt_video_default_size(nt_video_format format, int *width, int *height, int *fps);
/* A preview (render --preview): half the width and height (even, at least 16 px each), no
 * multisampling (*msaa = 1) and, where no x264 preset was chosen (*preset NULL), "ultrafast",
 * to check a scenario quickly before the real render. NULLs are skipped. */
NT_API void nt_video_preview(int *width, int *height, int *msaa, const char **preset);

/* A PNG sequence numbers its frames from 0: "f_%03d.png" gives f_000.png, f_001.png, ...
 * ("%%" is a literal percent); the conversion is in the file name, which ends in .png. The
 * frames are written into a temporary directory beside them and moved into place by finish,
 * which also removes frames of the same pattern past the new last one (an earlier, longer
 * run's); two writers to one pattern never mix (docs/output.md). A single-file output that is a
 * device, FIFO or descriptor (/dev/stdout) is made in $TMPDIR and copied there when complete. GIF uses a fixed 6x7x6 colour cube with ordered dithering and
 * loops forever. Colours: BT.709, limited range, tagged in the stream (MP4, WebM).
 * The writer is for one thread at a time (the caller's); it runs its own encode thread. */
typedef struct nt_video_writer nt_video_writer;

/* Opens the encoder and a temporary output beside def->path. An unknown extension, a bad
 * pattern, a bad size/fps/crf/preset or an unwritable location is NT_ERR_INPUT. */
NT_API nt_result nt_video_writer_create(const nt_video_def *def, nt_video_writer **out, nt_error *err);
/* Queues one frame (copied; its size must match); blocks while the queue is full. An error
 * on the encode thread (encoder, disk) is returned by the next add, or by finish. */
NT_API nt_result nt_video_writer_add(nt_video_writer *w, const nt_image *frame, nt_error *err);
/* The same without the copy: frame's buffer goes into the queue and frame gets a free queue
 * buffer of the same size in exchange, whose contents are undefined (the caller draws the next
 * frame over all of it: nt_frame_render does). Copies instead when frame's rows are padded. */
NT_API nt_result nt_video_writer_add_swap(nt_video_writer *w, nt_image *frame, nt_error *err);
/* Flushes the encoder, writes the trailer, renames the output into place. */
NT_API nt_result nt_video_writer_finish(nt_video_writer *w, nt_error *err);
/* After finish of a PNG sequence: how many stale frames of an earlier run it removed. */
NT_API long nt_video_writer_stale_removed(const nt_video_writer *w);
/* Frees everything; when finish was not called (or failed), removes the temporary output. */
NT_API void nt_video_writer_destroy(nt_video_writer *w);

/* Joins the MP4 or WebM parts of one render (nt_video_def.part), in order, into out without
 * re-encoding (libavformat stream copy), written atomically. Each part must begin with a
 * keyframe and have the first part's codec parameters (codec, size, pixel format, colour tags,
 * frame rate, codec configuration), and each must start where the one before ends: the first
 * at 0, no gap, no overlap, none out of order. NT_ERR_INPUT names the part at fault and why. */
NT_API nt_result nt_video_concat(const char *const *parts, int count, const char *out, nt_error *err);

#ifdef __cplusplus
}
#endif

#endif
