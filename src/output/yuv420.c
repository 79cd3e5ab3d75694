/* nutate — RGBA8 (sRGB, full range) to YUV 4:2:0 (BT.709, limited range) for the H.264 and VP9
 * encoders, in one pass over the frame (output_internal.h).
 *
 * It gives what libswscale gave the writer before (SWS_BILINEAR | SWS_ACCURATE_RND, the same
 * matrix and ranges), at a quarter of its CPU: swscale's RGBA input goes through its generic
 * scaler (a 15-bit intermediate per pixel, a horizontal and a vertical filter), ~4 ms a
 * 1280 x 720 frame here, ~7 % of a render's CPU. The filter, measured on impulses through
 * swscale: luma unfiltered; each chroma sample the mean of its two columns horizontally and
 * 1/8, 3/8, 3/8, 1/8 over rows 2j-1 .. 2j+2 vertically (edge rows repeated). Fixed point with
 * 20 fraction bits, rounded to nearest: chroma equals swscale's, luma is within one level of it
 * (swscale rounds its own luma coefficients), the exact value of the BT.709 formula rounded.
 * tests/test_yuv420.c checks it against that formula in double; tests/test_video_colour.c
 * against FFmpeg's conversion. */
#include "output_internal.h"

#include <math.h>

/* The row loops also in an AVX2 build, chosen at load time (glibc's ifunc) where the CPU has it:
 * 2-3x faster than SSE2's, which lacks 32-bit multiplies and byte shuffles. */
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__linux__)
#define ROW_LOOP __attribute__((target_clones("avx2", "default")))
#else
#define ROW_LOOP
#endif

#define FRAC 20
#define ROUND (1 << (FRAC - 1))

/* BT.709: Y' = Kr R + Kg G + Kb B; limited range: Y 16..235 (219 steps), Cb/Cr 16..240 (224). */
#define KR 0.2126
#define KB 0.0722
#define KG (1.0 - KR - KB)
#define FIX(v) ((int32_t)lround((v) * (double)(1 << FRAC)))

typedef struct coefs {
    int32_t yr, yg, yb;             /* per 8-bit level */
    int32_t ur, ug, ub, vr, vg, vb; /* per unit of a 16-weight chroma sum (2 columns x 1,3,3,1) */
} coefs;

static coefs make_coefs(void)
{
    const double ys = 219.0 / 255.0, cs = 224.0 / 255.0;
    const double cu = cs / (2.0 * (1.0 - KB)), cv = cs / (2.0 * (1.0 - KR));
    return (coefs){
        .yr = FIX(ys * KR),
        .yg = FIX(ys * KG),
        .yb = FIX(ys * KB),
        .ur = FIX(-cu * KR / 16.0),
        .ug = FIX(-cu * KG / 16.0),
        .ub = FIX(cu * (1.0 - KB) / 16.0),
        .vr = FIX(cv * (1.0 - KR) / 16.0),
        .vg = FIX(-cv * KG / 16.0),
        .vb = FIX(-cv * KB / 16.0),
    };
}

/* One row of luma: a loop the compiler vectorises (the channels are every 4th byte). */
ROW_LOOP static void luma_row(const coefs *k, const uint8_t *restrict src, uint8_t *restrict dst, int width)
{
    for (int x = 0; x < width; x++) {
        int32_t y = k->yr * src[4 * x] + k->yg * src[4 * x + 1] + k->yb * src[4 * x + 2] + (16 << FRAC) + ROUND;
        dst[x] = (uint8_t)(y >> FRAC); /* 16..235 by construction: no clamp needed */
    }
}

/* Chroma row j's Cb and Cr before the horizontal pair: per pixel column, the 1, 3, 3, 1 sum of
 * rows a..d through the chroma coefficients (linear, so summing two columns after is the same
 * as before): one vectorisable loop. |value| < 2^27. */
ROW_LOOP static void chroma_columns(const coefs *k, const uint8_t *restrict a, const uint8_t *restrict b,
                                    const uint8_t *restrict c, const uint8_t *restrict d, int32_t *restrict cu,
                                    int32_t *restrict cv, int width)
{
    for (int x = 0; x < width; x++) {
        int32_t R = a[4 * x] + 3 * (b[4 * x] + c[4 * x]) + d[4 * x];
        int32_t G = a[4 * x + 1] + 3 * (b[4 * x + 1] + c[4 * x + 1]) + d[4 * x + 1];
        int32_t B = a[4 * x + 2] + 3 * (b[4 * x + 2] + c[4 * x + 2]) + d[4 * x + 2];
        cu[x] = k->ur * R + k->ug * G + k->ub * B;
        cv[x] = k->vr * R + k->vg * G + k->vb * B;
    }
}

/* Cb or Cr of a chroma row: the mean of column pairs, offset and rounded; 16..240 by
 * construction (the formula maps every RGB there), so no clamp. */
ROW_LOOP static void chroma_pairs(const int32_t *restrict c, uint8_t *restrict dst, int width)
{
    for (int i = 0; i < width / 2; i++)
        dst[i] = (uint8_t)((c[2 * i] + c[2 * i + 1] + (128 << FRAC) + ROUND) >> FRAC);
    if (width & 1) /* an odd width's last column pairs with itself */
        dst[width / 2] = (uint8_t)((2 * c[width - 1] + (128 << FRAC) + ROUND) >> FRAC);
}

void nt_rgba_to_yuv420(const uint8_t *rgba, size_t stride, int width, int height, uint8_t *const planes[3],
                       const int linesize[3], int32_t *scratch)
{
    const coefs k = make_coefs();
    const int last = height - 1;
    /* Chroma row by chroma row, with its two luma rows, so the rows read stay in cache. */
    for (int j = 0; j < (height + 1) / 2; j++) {
        for (int y = 2 * j; y <= 2 * j + 1 && y <= last; y++)
            luma_row(&k, rgba + (size_t)y * stride, planes[0] + (size_t)y * (size_t)linesize[0], width);
        /* rows 2j-1 .. 2j+2, the frame's edge rows repeated (an odd height's last chroma row too) */
        const uint8_t *r[4];
        for (int t = 0; t < 4; t++) {
            int row = 2 * j - 1 + t;
            r[t] = rgba + (size_t)(row < 0 ? 0 : row > last ? last : row) * stride;
        }
        chroma_columns(&k, r[0], r[1], r[2], r[3], scratch, scratch + width, width);
        chroma_pairs(scratch, planes[1] + (size_t)j * (size_t)linesize[1], width);
        chroma_pairs(scratch + width, planes[2] + (size_t)j * (size_t)linesize[2], width);
    }
}
