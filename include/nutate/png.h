/* nutate — PNG files through libpng.
 * Owner: the output module. Threads: any thread; a file is written whole or not at all. */
#ifndef NUTATE_PNG_H
#define NUTATE_PNG_H

#include "nutate/export.h"
#include "nutate/image.h"
#include "nutate/limits.h"
#include "nutate/result.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Writes an RGBA8 PNG (sRGB chunk, no timestamps: identical bytes for identical pixels).
 * Written to a temporary name beside `path` (a link's target) and renamed into place when
 * complete; on failure nothing is left at `path`. A device, FIFO or descriptor is written in
 * place (nutate/atomic_file.h). An unwritable location is NT_ERR_INPUT. */
NT_API nt_result nt_png_write(const char *path, const nt_image *img, nt_error *err);

/* The largest image nt_png_read decodes: 8192 x 8192 (256 MiB as RGBA8). The size is checked
 * in the header, before anything is inflated. */
#define NT_PNG_READ_MAX_PIXELS NT_LIMIT_READ_PIXELS

/* Reads any PNG (1-16 bits, grey, palette, RGB, with or without alpha or tRNS) into RGBA8.
 * A missing, unreadable or corrupt file is NT_ERR_INPUT naming the path and the reason. */
NT_API nt_result nt_png_read(const char *path, nt_image *img, nt_error *err);
/* The same with a limit of max_pixels (width x height; <= 0: only the 16384 px a side every
 * read has); an image over it is NT_ERR_INPUT saying so. */
NT_API nt_result nt_png_read_limit(const char *path, long long max_pixels, nt_image *img, nt_error *err);

#ifdef __cplusplus
}
#endif

#endif
