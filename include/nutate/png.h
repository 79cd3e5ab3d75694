/* nutate — PNG files through libpng.
 * Owner: the output module. */
#ifndef NUTATE_PNG_H
#define NUTATE_PNG_H

#include "nutate/export.h"
#include "nutate/image.h"
#include "nutate/result.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Writes an RGBA8 PNG (sRGB chunk, no timestamps: identical bytes for identical pixels).
 * Written to a temporary name beside `path` and renamed into place when complete; on failure
 * nothing is left at `path`. An unwritable location is NT_ERR_INPUT. */
NT_API nt_result nt_png_write(const char *path, const nt_image *img, nt_error *err);

/* Reads any PNG (1-16 bits, grey, palette, RGB, with or without alpha or tRNS) into RGBA8.
 * A missing, unreadable or corrupt file is NT_ERR_INPUT naming the path and the reason. */
NT_API nt_result nt_png_read(const char *path, nt_image *img, nt_error *err);

#ifdef __cplusplus
}
#endif

#endif
