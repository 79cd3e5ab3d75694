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

#define FRAC 20
#define ROUND (1 << (FRAC - 1))

/* BT.709: Y' = Kr R + Kg G + Kb B; limited range: Y 16..235 (219 steps), Cb/Cr 16..240 (224). */
#define KR 0.2126
#define KB 0.0722
#define KG (1.0 - KR - KB)
#define FIX(v) ((int32_t)lround((v) * (double)(1 << FRAC)))

typedef struct coefs {
    int32_t yr, yg, yb;          /* per 8-bit level */
    int32_t ur, ug, ub, vr, vg, vb; /* per unit of a 16-weight chroma sum (2 columns x 1,3,3,1) */
} coefs;

static coefs make_coefs(void)
{
    const double ys = 219.0 / 255.0, cs = 224.0 / 255.0;
    const double cu = cs / (2.0 * (1.0 - KB)), cv = cs / (2.0 * (1.0 - KR));
    return (coefs){
        .yr = FIX(ys * KR), .yg = FIX(ys * KG), .yb = FIX(ys * KB),
        .ur = FIX(-cu * KR / 16.0), .ug = FIX(-cu * KG / 16.0), .ub = FIX(cu * (1.0 - KB) / 16.0),
        .vr = FIX(cv * (1.0 - KR) / 16.0), .vg = FIX(-cv * KG / 16.0), .vb = FIX(-cv * KB / 16.0),
    };
}

static inline uint8_t clamp_level(int32_t v)
{
    return (uint8_t)(v < 0 ? 0 : v > 255 ? 255 : v);
}

/* One row of luma: a loop the compiler vectorises (the channels are every 4th byte). */
static void luma_row(const coefs *k, const uint8_t *restrict src, uint8_t *restrict dst, int width)
{
    for (int x = 0; x < width; x++) {
        int32_t y = k->yr * src[4 * x] + k->yg * src[4 * x + 1] + k->yb * src[4 * x + 2] + (16 << FRAC) + ROUND;
        dst[x] = (uint8_t)(y >> FRAC);  /* 16..235 by construction: no clamp needed */
    }
}

void nt_rgba_to_yuv420(const uint8_t *rgba, size_t stride, int width, int height, uint8_t *const planes[3],
                       const int linesize[3], uint16_t *scratch)
{
    const coefs k = make_coefs();
    for (int y = 0; y < height; y++)
        luma_row(&k, rgba + (size_t)y * stride, planes[0] + (size_t)y * (size_t)linesize[0], width);
    const size_t n = (size_t)width * 4;
    const int last = height - 1;
    for (int j = 0; j < (height + 1) / 2; j++) {
        /* rows 2j-1 .. 2j+2, the frame's edge rows repeated (an odd height's last chroma row too) */
        int r[4];
        for (int t = 0; t < 4; t++) {
            int row = 2 * j - 1 + t;
            r[t] = row < 0 ? 0 : row > last ? last : row;
        }
        const uint8_t *restrict a = rgba + (size_t)r[0] * stride, *restrict b = rgba + (size_t)r[1] * stride;
        const uint8_t *restrict c = rgba + (size_t)r[2] * stride, *restrict d = rgba + (size_t)r[3] * stride;
        /* The vertical 1, 3, 3, 1 sum of every byte (channel-blind, so it vectorises): <= 2040. */
        for (size_t i = 0; i < n; i++)
            scratch[i] = (uint16_t)(a[i] + 3 * (b[i] + c[i]) + d[i]);
        uint8_t *u = planes[1] + (size_t)j * (size_t)linesize[1], *v = planes[2] + (size_t)j * (size_t)linesize[2];
        for (int i = 0; i < (width + 1) / 2; i++) {
            const uint16_t *p = scratch + 8 * i;
            int e = 2 * i + 1 < width ? 4 : 0;  /* an odd width's last column pairs with itself */
            int32_t R = p[0] + p[e], G = p[1] + p[e + 1], B = p[2] + p[e + 2];
            u[i] = clamp_level((k.ur * R + k.ug * G + k.ub * B + (128 << FRAC) + ROUND) >> FRAC);
            v[i] = clamp_level((k.vr * R + k.vg * G + k.vb * B + (128 << FRAC) + ROUND) >> FRAC);
        }
    }
}
