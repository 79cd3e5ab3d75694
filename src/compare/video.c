/* nutate — comparing two videos frame by frame: the image metrics per frame, summarised by the
 * worst frame of each metric and by means. */
#include "nutate/compare.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "nutate/video_reader.h"

#include "compare_internal.h"

static nt_result copy_image(const nt_image *src, nt_image *dst, nt_error *err)
{
    if (!dst->pixels || dst->width != src->width || dst->height != src->height) {
        nt_image_destroy(dst);
        nt_result r = nt_image_create(dst, src->width, src->height, err);
        if (r != NT_OK)
            return r;
    }
    for (int y = 0; y < src->height; y++)
        memcpy(nt_image_row(dst, y), nt_image_row(src, y), (size_t)src->width * 4);
    return NT_OK;
}

/* Decodes the rest of a stream only to count its frames. */
static nt_result count_rest(nt_video_reader *r, nt_image *img, long long *count, nt_error *err)
{
    for (;;) {
        bool eof = false;
        nt_result res = nt_video_reader_next(r, img, &eof, err);
        if (res != NT_OK || eof)
            return res;
        ++*count;
    }
}

/* Appends v to a growing array of per-frame values (NULL `*arr`: not wanted). */
static nt_result push_frame_value(double **arr, long long i, double v, nt_error *err)
{
    if (!arr)
        return NT_OK;
    if ((i & (i - 1)) == 0) { /* i is 0 or a power of two: grow to 2i (at least 1) */
        double *grown = realloc(*arr, (size_t)(i ? 2 * i : 1) * sizeof *grown);
        if (!grown)
            return nt_error_set(err, NT_ERR_NOMEM, "compare: out of memory for %lld frames", i);
        *arr = grown;
    }
    (*arr)[i] = v;
    return NT_OK;
}

nt_result nt_compare_videos(const char *expected, const char *actual, const nt_compare_def *def,
                            nt_compare_video_metrics *out, nt_image *worst_expected, nt_image *worst_actual,
                            nt_error *err)
{
    if (!expected || !actual || !out)
        return nt_error_set(err, NT_ERR_INPUT, "compare videos: %s is NULL",
                            !expected ? "expected"
                            : !actual ? "actual"
                                      : "out");
    return nt_compare_videos_frames(expected, actual, def, out, worst_expected, worst_actual, NULL, NULL, NULL, err);
}

nt_result nt_compare_videos_frames(const char *expected, const char *actual, const nt_compare_def *def,
                                   nt_compare_video_metrics *out, nt_image *worst_expected, nt_image *worst_actual,
                                   double **frame_psnr, double **frame_ssim, bool *mismatch, nt_error *err)
{
    *out = (nt_compare_video_metrics){ .max_diff_frame = -1, .psnr_frame = -1, .ssim_frame = -1 };
    out->worst = (nt_compare_metrics){ .psnr = INFINITY, .ssim = 1.0 };
    nt_video_reader *ra = NULL, *rb = NULL;
    nt_image fa = { 0 }, fb = { 0 };
    long long limit = def ? def->max_pixels : 0;
    nt_result r = nt_video_reader_open_limit(expected, limit, &ra, err);
    if (r == NT_OK)
        r = nt_video_reader_open_limit(actual, limit, &rb, err);
    /* And the size the stream information found (for containers whose header has none). */
    for (int k = 0; r == NT_OK && k < 2 && def && def->max_pixels > 0; k++) {
        const nt_video_info *info = nt_video_reader_info(k ? rb : ra);
        long long px = (long long)info->width * info->height;
        if (px > def->max_pixels)
            r = nt_error_set(err, NT_ERR_INPUT,
                             "%s: %dx%d frames are %lld pixels, over the limit of %lld "
                             "(--no-limits to go beyond)",
                             k ? actual : expected, info->width, info->height, px, def->max_pixels);
    }
    double mse_sum = 0, ssim_sum = 0;
    while (r == NT_OK) {
        bool ea = false, eb = false;
        r = nt_video_reader_next(ra, &fa, &ea, err);
        if (r == NT_OK)
            r = nt_video_reader_next(rb, &fb, &eb, err);
        if (r != NT_OK)
            break;
        if (ea || eb) {
            out->frames_expected = out->frames + (ea ? 0 : 1);
            out->frames_actual = out->frames + (eb ? 0 : 1);
            if (!ea)
                r = count_rest(ra, &fa, &out->frames_expected, err);
            if (!eb && r == NT_OK)
                r = count_rest(rb, &fb, &out->frames_actual, err);
            break;
        }
        if (fa.width != fb.width || fa.height != fb.height) {
            if (mismatch)
                *mismatch = true;
            r = nt_error_set(err, NT_ERR_INPUT, "frame %lld differs in size: %s is %dx%d, %s is %dx%d", out->frames,
                             expected, fa.width, fa.height, actual, fb.width, fb.height);
            break;
        }
        if (out->frames > 0 && (fa.width != out->worst.width || fa.height != out->worst.height)) {
            if (mismatch)
                *mismatch = true;
            r = nt_error_set(err, NT_ERR_INPUT, "frame %lld of %s is %dx%d, the first was %dx%d", out->frames, expected,
                             fa.width, fa.height, out->worst.width, out->worst.height);
            break;
        }
        nt_compare_metrics m;
        r = nt_compare_images(&fa, &fb, def, &m, err);
        if (r != NT_OK)
            break;
        long long i = out->frames++;
        nt_compare_metrics *w = &out->worst;
        w->width = m.width, w->height = m.height;
        if (i == 0 || m.max_diff > w->max_diff)
            w->max_diff = m.max_diff, out->max_diff_frame = i;
        if (m.bad_pixels > w->bad_pixels)
            w->bad_pixels = m.bad_pixels, w->bad_fraction = m.bad_fraction;
        if (m.aa_pixels > w->aa_pixels)
            w->aa_pixels = m.aa_pixels;
        if (m.mse > w->mse)
            w->mse = m.mse, w->rmse = sqrt(m.mse);
        if (m.psnr < w->psnr || out->psnr_frame < 0) {
            w->psnr = m.psnr;
            out->psnr_frame = i;
            if (worst_expected && worst_actual) {
                r = copy_image(&fa, worst_expected, err);
                if (r == NT_OK)
                    r = copy_image(&fb, worst_actual, err);
            }
        }
        if (m.ssim < w->ssim || out->ssim_frame < 0) {
            w->ssim = m.ssim;
            out->ssim_frame = i;
        }
        mse_sum += m.mse;
        ssim_sum += m.ssim;
        if (r == NT_OK)
            r = push_frame_value(frame_psnr, i, m.psnr, err);
        if (r == NT_OK)
            r = push_frame_value(frame_ssim, i, m.ssim, err);
    }
    if (r == NT_OK && out->frames == 0)
        r = nt_error_set(err, NT_ERR_INPUT, "%s: no video frames to compare",
                         out->frames_expected == 0 ? expected : actual);
    if (r == NT_OK) {
        out->psnr_mean = nt_compare_psnr_from_mse(mse_sum / (double)out->frames);
        out->ssim_mean = ssim_sum / (double)out->frames;
    }
    nt_image_destroy(&fa);
    nt_image_destroy(&fb);
    nt_video_reader_destroy(ra);
    nt_video_reader_destroy(rb);
    return r;
}
