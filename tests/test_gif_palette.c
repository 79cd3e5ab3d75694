/* nutate — the GIF palette on the animation's dark background: a gradient over 8..40 of 255
 * (the renderer's background, top to bottom) quantised with the ordered dither keeps its mean
 * colour and comes back at 26 dB PSNR, where the cube's even steps of 51 gave 21 dB: more
 * than 25 dB fails the old palette by 4 dB. */
#include <math.h>
#include <string.h>

#include "nt_test.h"
#include "output/output_internal.h"

#define W 256
#define H 64

static void test_dark_gradient(void)
{
    static uint8_t rgba[W * H * 4], idx[W * H];
    uint32_t pal[256];
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++) {
            uint8_t *p = rgba + 4 * (y * W + x);
            p[0] = (uint8_t)(8 + 24 * x / (W - 1));  /* R 8..32 */
            p[1] = (uint8_t)(10 + 28 * x / (W - 1)); /* G 10..38 */
            p[2] = (uint8_t)(14 + 26 * x / (W - 1)); /* B 14..40 */
            p[3] = 255;
        }
    nt_gif_quantize(rgba, W * 4, W, H, idx, W);
    nt_gif_palette(pal);
    double se = 0.0, sum_in[3] = { 0 }, sum_out[3] = { 0 };
    for (int i = 0; i < W * H; i++) {
        uint32_t c = pal[idx[i]];
        int out[3] = { (int)(c >> 16 & 255), (int)(c >> 8 & 255), (int)(c & 255) };
        for (int k = 0; k < 3; k++) {
            double d = out[k] - rgba[4 * i + k];
            se += d * d;
            sum_in[k] += rgba[4 * i + k];
            sum_out[k] += out[k];
        }
    }
    double psnr = 10.0 * log10(255.0 * 255.0 / (se / (3.0 * W * H)));
    printf("  dark gradient: PSNR %.2f dB\n", psnr);
    ENSURE(psnr > 25.0);
    /* The dither keeps the mean: within a quarter level over 16 384 pixels. */
    for (int k = 0; k < 3; k++)
        ENSURE_NEAR(sum_out[k] / (W * H), sum_in[k] / (W * H), 0.25);
}

int main(void)
{
    RUN(test_dark_gradient);
    return nt_test_finish();
}
