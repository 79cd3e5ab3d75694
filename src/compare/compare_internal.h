/* nutate — private to the compare module: what its files share. */
#ifndef NT_COMPARE_INTERNAL_H
#define NT_COMPARE_INTERNAL_H

#include <stdbool.h>
#include <stddef.h>

#include "nutate/compare.h"
#include "nutate/compare_set.h"

/* nt_compare_ssim_luma on up to `threads` threads (bands of rows; the same result for any count). */
nt_result nt_compare_ssim_luma_threads(const float *a, const float *b, int width, int height, int threads, double *ssim,
                                       nt_error *err);

/* SSIM of two RGBA images' luma (as nt_compare_luma) without a luma plane: each band computes
 * its rows' luma as it goes. The same value as nt_compare_ssim_luma on nt_compare_luma's planes. */
nt_result nt_compare_ssim_images_threads(const nt_image *a, const nt_image *b, int threads, double *ssim,
                                         nt_error *err);

/* nt_compare_videos, and the per-frame PSNR (dB) and SSIM when frame_psnr / frame_ssim are not
 * NULL (malloc'd arrays of out->frames values, freed by the caller also on error); *mismatch
 * (may be NULL) is set when the error is frames of different sizes. */
nt_result nt_compare_videos_frames(const char *expected, const char *actual, const nt_compare_def *def,
                                   nt_compare_video_metrics *out, nt_image *worst_expected, nt_image *worst_actual,
                                   double **frame_psnr, double **frame_ssim, bool *mismatch, nt_error *err);

/* Compares one pair against its baselines (pair->expected is replaced by the one reported) and
 * fills the pair's status, metrics and verdict; writes `diff` (may be NULL) and, when report_stage
 * is not NULL, the report's images as report_stage/img/INDEX-{expected,actual,diff}.png. Per-pair
 * problems go to the pair; the result is an error only for NT_ERR_NOMEM or a failed write. */
nt_result nt_compare_pair_run(const nt_compare_set *set, nt_compare_pair *pair, char *const *baselines,
                              int baseline_count, int index, const char *diff, nt_error *err);

/* A MISSING or EXTRA pair's one file, when it is a PNG image, copied into the report as
 * report_stage/img/INDEX-expected.png or INDEX-actual.png, so the report shows what is there.
 * A video or an unreadable file gets no picture (the row says why). */
nt_result nt_compare_pair_report_lone(const nt_compare_set *set, nt_compare_pair *pair, int index, nt_error *err);

/* The report writer's last step: replaces set->report_dir by the finished staging directory. */
nt_result nt_compare_report_commit(nt_compare_set *set, nt_error *err);

/* The difference image of the pair a reader can open: the --diff written, else the report's
 * (DIR/img/N-diff.png), else NULL; `buf` holds the composed path. */
const char *nt_compare_pair_diff(const nt_compare_set *set, const nt_compare_pair *p, char *buf, size_t size);

/* strdup that is NULL-safe (NULL in, NULL out). */
char *nt_compare_strdup(const char *s);

/* Appends printf-style text to dest[size] at *len (truncating, always terminated). */
void nt_compare_appendf(char *dest, size_t size, size_t *len, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 4, 5)))
#endif
    ;

/* Writes s to f with XML's five special characters escaped, and control characters other than
 * tab and newline (not allowed in XML 1.0) and bytes that are not UTF-8 as U+FFFD. */
void nt_compare_xml_escape(FILE *f, const char *s);

#endif
