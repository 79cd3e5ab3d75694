/* nutate — the GIF palette and quantiser.
 *
 * GIF holds at most 256 colours a frame. A fixed palette (rather than one computed per frame)
 * keeps every frame's colours identical, so the GIF encoder's "only what changed" rectangles
 * stay small and a still background never shimmers. The palette is a 6x7x6 RGB cube (252
 * entries; green gets the extra level since the eye resolves it best) whose levels are spaced
 * as (i / (n - 1))^1.6 rather than evenly: the frames are mostly dark (the background is
 * 8..40 of 255), and even steps of 51 left it a coarse two-level dither; these steps are
 * 14..19 there and widen towards white, where the eye tells less apart. Quantising with a
 * 4x4 ordered (Bayer) dither between the two levels around each channel value, in proportion
 * to where the value lies between them (so the mean colour is kept), hides the steps in smooth
 * shading; being a fixed spatial pattern, it too is identical from frame to frame (unlike error
 * diffusion, which would make unchanged regions flicker and compress worse). */
#include "output_internal.h"

enum { LR = 6, LG = 7, LB = 6 };

/* 255 (i / (n - 1))^1.6, rounded: six levels for red and blue, seven for green. */
static const int levels6[LR] = { 0, 19, 59, 113, 178, 255 };
static const int levels7[LG] = { 0, 14, 44, 84, 133, 190, 255 };

void nt_gif_palette(uint32_t pal[256])
{
    for (int i = 0; i < 256; i++)
        pal[i] = 0xff000000u;
    for (int r = 0; r < LR; r++)
        for (int g = 0; g < LG; g++)
            for (int b = 0; b < LB; b++) {
                uint32_t R = (uint32_t)levels6[r], G = (uint32_t)levels7[g], B = (uint32_t)levels6[b];
                pal[(r * LG + g) * LB + b] = 0xff000000u | R << 16 | G << 8 | B;
            }
}

/* Bayer 4x4 thresholds, (k + 0.5) / 16 - 0.5 in units of 1/16: centred on zero so the dither
 * does not shift the mean colour. */
static const int bayer4[4][4] = {
    { -15, 1, -11, 5 },
    { 9, -7, 13, -3 },
    { -9, 7, -13, 3 },
    { 15, -1, 11, -5 },
};

/* Per channel value v: the level just below (or at) it, and where v lies towards the next one
 * in 16ths, 0..16. */
typedef struct bracket {
    uint8_t lo[256];
    uint8_t frac[256];
} bracket;

static void make_bracket(const int *lv, int n, bracket *b)
{
    int i = 0; /* the bracket [lv[i], lv[i + 1]], i <= n - 2 */
    for (int v = 0; v < 256; v++) {
        while (i < n - 2 && v >= lv[i + 1])
            i++;
        int span = lv[i + 1] - lv[i];
        int f = ((v - lv[i]) * 32 + span) / (2 * span); /* round(16 (v - lo) / span) */
        b->lo[v] = (uint8_t)i;
        b->frac[v] = (uint8_t)(f > 16 ? 16 : f);
    }
}

/* The dithered level index: the upper one when v's fraction exceeds the cell's rank
 * (d + 15) / 2, 0..15: over the 16 cells of the pattern it is chosen frac / 16 of the time, so
 * the mean colour is kept. */
static inline int level(const bracket *b, int v, int d)
{
    return b->lo[v] + (b->frac[v] > (d + 15) / 2);
}

void nt_gif_quantize(const uint8_t *rgba, size_t stride, int width, int height, uint8_t *dst, size_t dst_stride)
{
    bracket b6, b7; /* 512 bytes each, built per call: cheaper than any locking */
    make_bracket(levels6, LR, &b6);
    make_bracket(levels7, LG, &b7);
    for (int y = 0; y < height; y++) {
        const uint8_t *s = rgba + (size_t)y * stride;
        uint8_t *d = dst + (size_t)y * dst_stride;
        for (int x = 0; x < width; x++, s += 4) {
            int t = bayer4[y & 3][x & 3];
            int r = level(&b6, s[0], t), g = level(&b7, s[1], t), b = level(&b6, s[2], t);
            d[x] = (uint8_t)((r * LG + g) * LB + b);
        }
    }
}
