/* nutate — an 8-bit RGBA image in memory, rows top to bottom, the currency between render,
 * overlay, output and compare. Colours are sRGB-encoded, alpha straight (not premultiplied). */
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
    int width;        /* px */
    int height;       /* px */
    size_t stride;    /* bytes per row, >= 4 * width */
    uint8_t *pixels;  /* RGBA8, row 0 is the top */
} nt_image;

/* Allocates a zeroed (transparent black) image, stride = 4 * width. */
NT_API nt_result nt_image_create(nt_image *img, int width, int height, nt_error *err);
/* Frees the pixels; safe on a zeroed image and twice. */
NT_API void nt_image_destroy(nt_image *img);
static inline uint8_t *nt_image_row(const nt_image *img, int y) { return img->pixels + (size_t)y * img->stride; }

#ifdef __cplusplus
}
#endif

#endif
