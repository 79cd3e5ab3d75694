/* nutate — RGBA image buffers. */
#include "nutate/image.h"

#include <stdlib.h>

nt_result nt_image_create(nt_image *img, int width, int height, nt_error *err)
{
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
