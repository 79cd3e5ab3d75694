/* nutate — an 8-bit RGBA image in memory, rows top to bottom, the currency between render,
 * overlay, output and compare. Colours are sRGB-encoded, alpha straight (not premultiplied).
 * Owner: the core module. Threads: any thread, one at a time per nt_image. */
#ifndef NUTATE_IMAGE_H
#define NUTATE_IMAGE_H

#include <stddef.h>
#include <stdint.h>

#include "nutate/export.h"
#include "nutate/result.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct nt_image {
    int width;       /* px */
    int height;      /* px */
    size_t stride;   /* bytes per row, >= 4 * width */
    uint8_t *pixels; /* RGBA8, row 0 is the top */
} nt_image;

/* Allocates a zeroed (transparent black) image, stride = 4 * width. */
NT_API nt_result nt_image_create(nt_image *img, int width, int height, nt_error *err);
/* Frees the pixels; safe on a zeroed image and twice. */
NT_API void nt_image_destroy(nt_image *img);
static inline uint8_t *nt_image_row(const nt_image *img, int y)
{
    return img->pixels + (size_t)y * img->stride;
}

/* Converts a top-down BGRA buffer (B, G, R, A bytes: cairo's ARGB32 on a little-endian
 * machine, as the renderer reads frames back) into an RGBA nt_image of the same size (created
 * when dest->pixels is NULL), alpha forced to 255. */
NT_API nt_result nt_bgra_to_image(const uint8_t *bgra, size_t stride, int width, int height, nt_image *dest,
                                  nt_error *err);

/* The one default frame size (px) and the one rule for sizes, for the renderer, the frame
 * renderer, the video writer and the command: a side of 0 (or both) takes its default, a side
 * that is negative or over NT_FRAME_MAX_SIDE is NT_ERR_INPUT naming the size. */
#define NT_FRAME_DEFAULT_WIDTH 1280
#define NT_FRAME_DEFAULT_HEIGHT 720
#define NT_FRAME_MAX_SIDE 16384
NT_API nt_result nt_frame_size_resolve(int *width, int *height, nt_error *err);

#ifdef __cplusplus
}
#endif

#endif
