/* nutate — comparing two images (or two videos, frame by frame) for regression tests.
 *
 * Metrics (docs/compare.md has the definitions, the defaults and the evidence for them):
 *   max_diff      largest |expected - actual| over every pixel and every channel R, G, B, A (0-255)
 *   bad_pixels    pixels whose largest channel difference exceeds `pixel_threshold`; with
 *                 `antialias`, pixels that look like an antialiased edge in either image are
 *                 not counted (pixelmatch's test, see src/compare/antialias.c)
 *   rmse          root of the mean squared difference over the R, G, B samples (0-255), as
 *                 Matplotlib's compare_images
 *   psnr          10 log10(255^2 / MSE) over R, G, B, as FFmpeg's psnr filter; +INFINITY when
 *                 the RGB values are identical
 *   ssim          Wang et al. 2004 on BT.601 luma of the sRGB-encoded values: 11x11 Gaussian
 *                 window (sigma 1.5), K1 = 0.01, K2 = 0.03, L = 255, mean over the 'valid'
 *                 window positions, no downsampling
 * Owner: the compare module.
 * Threads: any thread, no shared state: each call works on what it is given. */
#ifndef NUTATE_COMPARE_H
#define NUTATE_COMPARE_H

#include <stdbool.h>
#include <stdint.h>

#include "nutate/export.h"
#include "nutate/image.h"
#include "nutate/result.h"

#ifdef __cplusplus
extern "C" {
#endif

/* How differences are counted. Zero-initialised fields mean the defaults below; use
 * nt_compare_def_default() to start from them explicitly. */
typedef struct nt_compare_def {
    int pixel_threshold;  /* 0-255: a pixel is "bad" when its largest channel difference exceeds
                             this; < 0 means the default (NT_COMPARE_PIXEL_THRESHOLD) */
    bool antialias;       /* true: do not count antialiased-edge pixels as bad */
    bool skip_ssim;       /* true: leave ssim at 1 (saves most of the time) */
    long long max_pixels; /* videos: frames larger than this (width x height) are refused before
                             decoding (default NT_LIMIT_READ_PIXELS; <= 0: no limit) */
    int threads;          /* SSIM of one pair on up to this many threads (bands of rows; the
                             same value for any count); <= 0: one */
} nt_compare_def;

#define NT_COMPARE_PIXEL_THRESHOLD 16 /* 0-255, see docs/compare.md */

NT_API nt_compare_def nt_compare_def_default(void);

typedef struct nt_compare_metrics {
    int width, height;    /* px */
    int max_diff;         /* 0-255, R G B A */
    long long bad_pixels; /* pixels */
    double bad_fraction;  /* bad_pixels / (width * height), 0-1 */
    long long aa_pixels;  /* pixels over the threshold excused as antialiasing (antialias only) */
    double mse;           /* (0-255)^2, over R G B samples */
    double rmse;          /* 0-255 */
    double psnr;          /* dB; +INFINITY when mse == 0 */
    double ssim;          /* -1..1, 1 when identical */
} nt_compare_metrics;

/* Compares two images of the same size. Different sizes are NT_ERR_INPUT naming both. */
NT_API nt_result nt_compare_images(const nt_image *expected, const nt_image *actual, const nt_compare_def *def,
                                   nt_compare_metrics *out, nt_error *err);

/* The difference image: a faded grey copy of `expected` with every differing pixel painted by a
 * heat map of its largest channel difference (pale yellow for 1, orange, red at 64 and above,
 * dark red at 255); pixels excused as antialiasing (with def->antialias) are painted cyan.
 * `dest` is allocated here (free it with nt_image_destroy). */
NT_API nt_result nt_compare_diff_image(const nt_image *expected, const nt_image *actual, const nt_compare_def *def,
                                       nt_image *dest, nt_error *err);

/* PSNR in dB for a mean squared error on 0-255 samples; +INFINITY for mse <= 0. */
NT_API double nt_compare_psnr_from_mse(double mse);

/* Thresholds. A field that is not enabled is not checked. With none enabled the images must be
 * identical (max_diff 0): nt_compare_limits_default(). */
typedef struct nt_compare_limits {
    bool has_max_diff;
    int max_diff; /* 0-255 */
    bool has_max_bad;
    double max_bad; /* pixels, or a fraction 0-1 when bad_is_fraction */
    bool bad_is_fraction;
    bool has_max_rmse;
    double max_rmse; /* 0-255 */
    bool has_min_psnr;
    double min_psnr; /* dB */
    bool has_min_ssim;
    double min_ssim; /* -1..1 */
} nt_compare_limits;

NT_API nt_compare_limits nt_compare_limits_default(void);
/* True when any threshold is enabled. */
NT_API bool nt_compare_limits_any(const nt_compare_limits *lim);

/* Which checks pass; `all` is the verdict. With no threshold enabled (or lim NULL), max_diff must
 * be 0; m NULL passes nothing. */
typedef struct nt_compare_verdict {
    bool max_diff, bad, rmse, psnr, ssim;
    bool all;
} nt_compare_verdict;

NT_API nt_compare_verdict nt_compare_judge(const nt_compare_metrics *m, const nt_compare_limits *lim);

/* SSIM alone on two luma planes (row-major, `width` floats a row, values 0-255): exposed for the
 * tests and for callers that already have luma. */
NT_API nt_result nt_compare_ssim_luma(const float *a, const float *b, int width, int height, double *ssim,
                                      nt_error *err);

/* BT.601 luma (0.299 R + 0.587 G + 0.114 B) of every pixel of `img` into `dest` (width*height
 * floats), on the sRGB-encoded values as MATLAB's rgb2gray. */
NT_API void nt_compare_luma(const nt_image *img, float *dest);

/* Two videos, frame by frame (decoded by nt_video_reader to RGBA). The per-frame metrics are
 * summarised by the worst frame of each, so the image thresholds apply unchanged through
 * nt_compare_judge(&v.worst, ...): worst.max_diff, bad_pixels, bad_fraction and rmse are the
 * largest over the frames, worst.psnr and worst.ssim the smallest. */
typedef struct nt_compare_video_metrics {
    nt_compare_metrics worst;  /* see above */
    long long frames_expected; /* frames decoded from each file */
    long long frames_actual;
    long long frames;         /* compared: the common prefix */
    double psnr_mean;         /* dB: from the MSE averaged over the frames (as FFmpeg's
                                      psnr "average"), +INFINITY when every frame is identical */
    double ssim_mean;         /* mean of the per-frame SSIM */
    long long max_diff_frame; /* 0-based index of the frame of worst.max_diff, -1 if none */
    long long psnr_frame;     /* frame of the lowest PSNR (the worst one) */
    long long ssim_frame;     /* frame of the lowest SSIM */
} nt_compare_video_metrics;

/* Reads both videos to the end. Frames of different sizes (either between the files or within
 * one) are NT_ERR_INPUT naming the file and the sizes; different frame counts are not an error
 * here (the common prefix is compared; the caller decides). When worst_expected/worst_actual
 * are not NULL they receive copies of the frame pair with the lowest PSNR (for a diff image;
 * free them with nt_image_destroy). */
NT_API nt_result nt_compare_videos(const char *expected, const char *actual, const nt_compare_def *def,
                                   nt_compare_video_metrics *out, nt_image *worst_expected, nt_image *worst_actual,
                                   nt_error *err);

#ifdef __cplusplus
}
#endif

#endif
