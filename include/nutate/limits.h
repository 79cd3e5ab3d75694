/* nutate — default limits on the size of one run's work, so that a typo (--rate 1e6, a time
 * scale of 1e-4, 8192 x 8192) is a clear error at the start instead of hours of work, gigabytes
 * of memory or a full disk (docs/output.md). The command's --no-limits lifts them; the hard
 * limits of each format stay (16384 px a side, 1000 fps).
 * Owner: the core module.
 * Threads: any thread, no shared state: each call works on what it is given. */
#ifndef NUTATE_LIMITS_H
#define NUTATE_LIMITS_H

#include "nutate/export.h"
#include "nutate/result.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Pixels of one rendered frame, still or PNG figure: 4096 x 4096 (16.8 Mpx; 4K UHD is 8.3).
 * Rendering costs about 70 bytes a pixel (MSAA colour and depth, read-back, overlay, queue). */
#define NT_LIMIT_FRAME_PIXELS (4096LL * 4096LL)
/* Frames of one video: 1 000 000 (9.3 h at 30 fps). */
#define NT_LIMIT_FRAMES 1000000LL
/* Rows of one CSV: 10 000 000 (about 3 GB at 16 columns of %.17g). */
#define NT_LIMIT_CSV_ROWS 10000000LL
/* Pixels of one image (PNG or video frame) `compare` decodes: 8192 x 8192 (256 MiB as RGBA). */
#define NT_LIMIT_READ_PIXELS (8192LL * 8192LL)

/* NT_ERR_INPUT "WHAT: VALUE UNIT is over the limit of LIMIT (ADVICE, or --no-limits)" when
 * value > limit; NT_OK otherwise. what, unit and advice are text for the message only: each
 * may be NULL (left out). */
NT_API nt_result nt_limit_check(const char *what, long long value, long long limit, const char *unit,
                                const char *advice, nt_error *err);

#ifdef __cplusplus
}
#endif

#endif
