/* nutate — RGBA image buffers. */
#include "nutate/image.h"

#include <stdlib.h>
#include <string.h>

nt_result nt_image_create(nt_image *img, int width, int height, nt_error *err)
{
    if (!img)
        return nt_error_set(err, NT_ERR_INPUT, "nt_image_create: %s is NULL", "img");
    *img = (nt_image){ 0 };
    if (width <= 0 || height <= 0 || width > 16384 || height > 16384)
        return nt_error_set(err, NT_ERR_INPUT, "image size %dx%d: must be 1..16384 on each side", width, height);
    img->pixels = calloc((size_t)width * (size_t)height, 4);
    if (!img->pixels)
        return nt_error_set(err, NT_ERR_NOMEM, "out of memory for a %dx%d image", width, height);
    img->width = width;
    img->height = height;
    img->stride = (size_t)width * 4;
    return NT_OK;
}

void nt_image_destroy(nt_image *img)
{
    if (!img)
        return;
    free(img->pixels);
    *img = (nt_image){ 0 };
}

nt_result nt_bgra_to_image(const uint8_t *bgra, size_t stride, int width, int height, nt_image *dest, nt_error *err)
{
    if (!bgra || !dest)
        return nt_error_set(err, NT_ERR_INPUT, "nt_bgra_to_image: %s is NULL", !bgra ? "bgra" : "dest");
    if (!dest->pixels) {
        nt_result res = nt_image_create(dest, width, height, err);
        if (res != NT_OK)
            return res;
    } else if (dest->width != width || dest->height != height) {
        return nt_error_set(err, NT_ERR_INTERNAL, "image is %dx%d, frame is %dx%d", dest->width, dest->height, width,
                            height);
    }
    /* Whole pixels as little-endian words: B G R A -> R G B 255 swaps the low and third bytes
     * (the compiler vectorises this; byte by byte it was ~1 ms a 1280 x 720 frame). */
    for (int y = 0; y < height; y++) {
        const uint8_t *s = bgra + (size_t)y * stride;
        uint8_t *d = nt_image_row(dest, y);
        for (int x = 0; x < width; x++) {
            uint32_t v;
            memcpy(&v, s + 4 * x, 4);
            v = (v & 0x0000FF00u) | ((v >> 16) & 0xFFu) | ((v & 0xFFu) << 16) | 0xFF000000u;
            memcpy(d + 4 * x, &v, 4);
        }
    }
    return NT_OK;
}
