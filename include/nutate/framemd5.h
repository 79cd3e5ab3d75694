/* nutate — framemd5 files (`render --framemd5 FILE`): the MD5 of every rendered RGBA frame,
 * one line a frame, in the format of FFmpeg's framemd5 muxer (what FATE's regression tests diff):
 *
 *   #format: frame checksums
 *   #version: 2
 *   #hash: MD5
 *   #tb 0: 1/30
 *   #media_type 0: video
 *   #codec_id 0: rawvideo
 *   #dimensions 0: 320x180
 *   #sar 0: 1/1
 *   #stream#, dts,        pts, duration,     size, hash
 *   0,          0,          0,        1,   230400, 0f343b0931126a20f133d67c2b018a3b
 *
 * The hashed bytes are the frame's pixels, R G B A, rows top to bottom, width * 4 bytes a row
 * (no padding): the same bytes as `ffmpeg -i X -f framemd5 -pix_fmt rgba -` hashes for a video
 * decoded losslessly. Written to a temporary name and renamed into place by close.
 *
 *   nt_framemd5 *f; nt_framemd5_open(path, fps, 1, &f, &err);
 *   for each frame: nt_framemd5_add(f, &img, &err);
 *   nt_framemd5_close(f, &err);      (or nt_framemd5_abort(f) on failure: nothing is left)
 * Owner: the output module. */
#ifndef NUTATE_FRAMEMD5_H
#define NUTATE_FRAMEMD5_H

#include "nutate/export.h"
#include "nutate/image.h"
#include "nutate/result.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct nt_framemd5 nt_framemd5;

/* Starts a checksum file at `path` for frames at fps_num/fps_den frames per second (the time
 * base is its inverse, one tick a frame). An unwritable location is NT_ERR_INPUT. */
NT_API nt_result nt_framemd5_open(const char *path, int fps_num, int fps_den, nt_framemd5 **out, nt_error *err);
/* Hashes one frame and writes its line (the header comes with the first frame, which fixes the
 * dimensions; a frame of another size is NT_ERR_INPUT). */
NT_API nt_result nt_framemd5_add(nt_framemd5 *f, const nt_image *frame, nt_error *err);
/* Numbers the lines from frame `first` (>= 0; before the first add): a chunk's lines are then
 * those of the whole render (render --frames A:B writes lines A+1 ... B of the whole one's). */
NT_API nt_result nt_framemd5_set_first_frame(nt_framemd5 *f, long first, nt_error *err);
/* Writes out, renames into place and frees. On failure nothing is left at the path; f is freed
 * either way. */
NT_API nt_result nt_framemd5_close(nt_framemd5 *f, nt_error *err);
/* Removes the temporary and frees; abort(NULL) does nothing. */
NT_API void nt_framemd5_abort(nt_framemd5 *f);

/* The MD5 of one RGBA frame as 32 lowercase hex digits and a NUL. */
NT_API void nt_framemd5_hash(const nt_image *frame, char hex[33]);

#ifdef __cplusplus
}
#endif

#endif
