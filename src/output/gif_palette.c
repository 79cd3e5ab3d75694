/* nutate — the GIF palette and quantiser.
 *
 * GIF holds at most 256 colours a frame. A fixed palette (rather than one computed per frame)
 * keeps every frame's colours identical, so the GIF encoder's "only what changed" rectangles
 * stay small and a still background never shimmers. The palette is a 6x7x6 RGB cube (252
 * entries, evenly spaced levels; green gets the extra level since the eye resolves it best).
 * Quantising with a 4x4 ordered (Bayer) dither hides the cube's coarse steps in smooth shading;
 * being a fixed spatial pattern, it too is identical from frame to frame (unlike error
 * diffusion, which would make unchanged regions flicker and compress worse). */
#include "output_internal.h"

enum { LR = 6, LG = 7, LB = 6 };

void nt_gif_palette(uint32_t pal[256])
{
    for (int i = 0; i < 256; i++)
        pal[i] = 0xff000000u;
    for (int r = 0; r < LR; r++)
        for (int g = 0; g < LG; g++)
            for (int b = 0; b < LB; b++) {
                uint32_t R = (uint32_t)(r * 255 / (LR - 1));
                uint32_t G = (uint32_t)(g * 255 / (LG - 1));
                uint32_t B = (uint32_t)(b * 255 / (LB - 1));
                pal[(r * LG + g) * LB + b] = 0xff000000u | R << 16 | G << 8 | B;
            }
}

/* Bayer 4x4 thresholds, (k + 0.5) / 16 - 0.5 in units of 1/16: centred on zero so the dither
 * does not shift the mean colour. */
static const int bayer4[4][4] = {
    { -15, 1, -11, 5 }, { 9, -7, 13, -3 }, { -9, 7, -13, 3 }, { 15, -1, 11, -5 },
};

/* Level index of channel value v (0-255) on a cube axis of n levels, dithered by d
 * (-15..15, units of 1/32 of a step): round(v * (n-1) / 255 + d / 32). */
static inline int level(int v, int n, int d)
{
    int l = (v * (n - 1) * 32 + d * 255 + 255 * 16) / (255 * 32);
    return l < 0 ? 0 : (l >= n ? n - 1 : l);
}

void nt_gif_quantize(const uint8_t *rgba, size_t stride, int width, int height,
                     uint8_t *dst, size_t dst_stride)
{
    for (int y = 0; y < height; y++) {
        const uint8_t *s = rgba + (size_t)y * stride;
        uint8_t *d = dst + (size_t)y * dst_stride;
        for (int x = 0; x < width; x++, s += 4) {
            int t = bayer4[y & 3][x & 3];
            int r = level(s[0], LR, t), g = level(s[1], LG, t), b = level(s[2], LB, t);
            d[x] = (uint8_t)((r * LG + g) * LB + b);
        }
    }
}
