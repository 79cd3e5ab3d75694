/* nutate — output module, private: temporary names, the FFmpeg log bridge, the PNG-sequence
 * pattern, and the encoder back ends the video writer's thread drives. */
#ifndef NUTATE_OUTPUT_INTERNAL_H
#define NUTATE_OUTPUT_INTERNAL_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

#include "nutate/atomic_file.h"
#include "nutate/image.h"
#include "nutate/result.h"
#include "nutate/video.h"

/* Loads FFmpeg (nt_av_load: the first thing every entry point that uses it does) and routes
 * libav* log messages to nt_log (once per process; idempotent, thread-safe). Only messages at
 * AV_LOG_ERROR or more severe pass, as NT_LOG_WARN: the library never prints. */
nt_result nt_output_av_init(nt_error *err);
/* FFmpeg's error code as text (FFmpeg loaded). */
const char *nt_output_av_err(int code, char *buf, size_t n);

/* A PNG-sequence pattern: prefix, one %d or %0Nd, suffix ("%%" is a literal percent). */
typedef struct nt_frame_pattern {
    char prefix[1024];
    char suffix[256];
    int width; /* zero-padding width; 0 = none */
} nt_frame_pattern;
/* True when `path` holds exactly one integer conversion and no other conversion. */
bool nt_frame_pattern_parse(const char *path, nt_frame_pattern *p);
/* The name of frame `index`; false when it does not fit. */
bool nt_frame_pattern_format(const nt_frame_pattern *p, long index, char *buf, size_t n);

/* True when `path` is a frame pattern (one %d or %0Nd) in the file name, ending in .png. */
bool nt_frame_pattern_is_png(const char *path);

/* A PNG sequence written into a temporary directory and moved into place whole by commit
 * (png_sequence.c). */
typedef struct nt_png_sequence nt_png_sequence;
/* NT_ERR_INPUT for a bad pattern or an unwritable directory; check writes nothing. */
nt_result nt_png_sequence_check(const char *pattern, nt_error *err);
/* True when `path` names a file the sequence would write (same directory, a name the pattern
 * gives) or would remove as stale. */
bool nt_png_sequence_would_write(const char *pattern, const char *path);
nt_result nt_png_sequence_open(const char *pattern, long first, bool part, nt_png_sequence **out, nt_error *err);
/* Writes the next frame (numbered from 0) into the temporary directory. */
nt_result nt_png_sequence_write(nt_png_sequence *s, const nt_image *img, nt_error *err);
/* Moves every frame into place and removes frames of the same pattern numbered past this
 * run's last (counted in *stale_removed), under the pattern's lock. */
nt_result nt_png_sequence_commit(nt_png_sequence *s, long *stale_removed, nt_error *err);
/* Removes the temporary directory and whatever is left in it; frees. destroy(NULL): nothing. */
void nt_png_sequence_destroy(nt_png_sequence *s);

/* An encoder back end: opened on the caller's thread (so an unwritable path is reported by
 * create), fed and finished on the encode thread or the caller's, never both at once. */
typedef struct nt_encoder nt_encoder;
/* `target` is the final path (for messages and the PNG pattern), `tmp` where a single-file
 * output is written until finish. def->width/height/fps are already validated. */
nt_result nt_encoder_open(const nt_video_def *def, nt_video_format format, const char *target, const char *tmp,
                          nt_encoder **out, nt_error *err);
/* Encodes one RGBA8 frame of def->width x def->height, rows `stride` bytes apart. */
nt_result nt_encoder_write(nt_encoder *e, const uint8_t *rgba, size_t stride, nt_error *err);
/* Flushes, writes the trailer and closes the file (the caller renames it); a PNG sequence is
 * moved into place here. */
nt_result nt_encoder_finish(nt_encoder *e, nt_error *err);
/* Frames of an earlier, longer PNG sequence that finish removed (0 for other formats). */
long nt_encoder_stale_removed(const nt_encoder *e);
/* Frees; when not finished successfully, removes what it wrote (the temp file, or the PNG
 * sequence's frames). destroy(NULL) does nothing. */
void nt_encoder_destroy(nt_encoder *e);

/* RGBA8 (full range; alpha ignored) width x height to the Y, Cb, Cr planes of YUV 4:2:0 (chroma
 * planes (width + 1) / 2 x (height + 1) / 2: an odd side's last column / row is repeated), BT.709
 * limited range, chroma filtered as libswscale's bilinear (yuv420.c). `scratch` holds
 * 2 * width values. */
void nt_rgba_to_yuv420(const uint8_t *rgba, size_t stride, int width, int height, uint8_t *const planes[3],
                       const int linesize[3], int32_t *scratch);

/* The GIF palette: a fixed 6x7x6 colour cube (252 entries; 7 levels of green, to which the eye
 * is most sensitive), as 0xAARRGGBB words for AV_PIX_FMT_PAL8. */
void nt_gif_palette(uint32_t pal[256]);
/* RGBA8 -> palette indices with 4x4 ordered (Bayer) dithering. */
void nt_gif_quantize(const uint8_t *rgba, size_t stride, int width, int height, uint8_t *dst, size_t dst_stride);

/* gltf.c: `n` bytes as base64 (RFC 4648, padded) to f; `size` bytes to path, atomically. */
void nt_output_base64(FILE *f, const unsigned char *p, size_t n);
nt_result nt_output_write_bytes(const char *path, const void *bytes, size_t size, nt_error *err);

#endif
