/* nutate — reading video files back (any container/codec libavformat understands), one frame
 * at a time as RGBA8 images: for comparing videos and for the project's own tests.
 * YUV input is converted as FFmpeg's own decode (`ffmpeg -i X -pix_fmt rgba`) converts it, to
 * within a level or two and bit-exactly for 4:2:0 / 4:2:2 of even height: the matrix the stream
 * is tagged with (BT.709 for what nutate writes), BT.601 when untagged; the range from its tag
 * (limited when untagged; full for the yuvj formats); each chroma sample replicated over its
 * 2x2 block (no chroma interpolation).
 * Owner: the output module.
 * Threads: any thread, one at a time per nt_video_reader; different ones in parallel. */
#ifndef NUTATE_VIDEO_READER_H
#define NUTATE_VIDEO_READER_H

#include <stdbool.h>

#include "nutate/export.h"
#include "nutate/image.h"
#include "nutate/result.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct nt_video_info {
    int width, height;     /* px, of the decoded frames */
    int fps_num, fps_den;  /* frame rate as a fraction (frames per second = num / den); 0/1 when unknown */
    double duration;       /* s; 0 when unknown */
    long long frame_count; /* frames the container declares; 0 when unknown (count by decoding) */
    char codec[32];        /* the decoder's short name: "h264", "vp9", "gif", "png", ... */
} nt_video_info;

typedef struct nt_video_reader nt_video_reader;

/* Opens `path` and its first video stream. A missing file, a file that is not a video, or no
 * decoder is NT_ERR_INPUT naming the path and the reason. */
NT_API nt_result nt_video_reader_open(const char *path, nt_video_reader **out, nt_error *err);
/* The same, refusing (NT_ERR_INPUT) frames larger than max_pixels (width x height) as the
 * container's header gives them, before anything is decoded; <= 0: no limit. */
NT_API nt_result nt_video_reader_open_limit(const char *path, long long max_pixels, nt_video_reader **out,
                                            nt_error *err);
/* What the container and stream header say (valid until close). */
NT_API const nt_video_info *nt_video_reader_info(const nt_video_reader *r);
/* Decodes the next frame into `img` (allocated or reallocated here to the frame's size:
 * pass a zeroed nt_image the first time, free it with nt_image_destroy). At the end of the
 * stream returns NT_OK with *eof = true and leaves img untouched. A decoding error is
 * NT_ERR_INPUT. */
NT_API nt_result nt_video_reader_next(nt_video_reader *r, nt_image *img, bool *eof, nt_error *err);
/* Frees everything; close(NULL) does nothing. */
NT_API void nt_video_reader_destroy(nt_video_reader *r);

#ifdef __cplusplus
}
#endif

#endif
