/* nutate — the writer's RGBA -> YUV 4:2:0 (src/output/yuv420.c) against the formula in double:
 * BT.709 to limited range, luma per pixel, each chroma sample from the mean of its 2 columns and
 * rows 2j-1 .. 2j+2 weighted 1/8, 3/8, 3/8, 1/8 (edge rows repeated), the filter libswscale's
 * bilinear 4:2:0 has (measured on impulses); odd sizes (VP9's) repeat the last column / row.
 * Random frames of several sizes (1280 wide: the vectorised loops' tails; odd ones) must give the rounded formula within one level, off by one only at
 * ties (< 0.1 % of the samples); flat colours their known codes; one bright row its filter's
 * weights. A wrong coefficient, matrix, range or tap fails. */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "nt_test.h"
#include "output/output_internal.h"

static const double KR = 0.2126, KB = 0.0722;

typedef struct yuv {
    int w, h;
    uint8_t *p[3];
    int ls[3];
} yuv;

static void yuv_alloc(yuv *f, int w, int h)
{
    f->w = w;
    f->h = h;
    /* linesizes wider than the planes, as FFmpeg's frames have */
    f->ls[0] = w + 32;
    f->ls[1] = f->ls[2] = (w + 1) / 2 + 16;
    f->p[0] = calloc((size_t)f->ls[0] * (size_t)h, 1);
    f->p[1] = calloc((size_t)f->ls[1] * (size_t)((h + 1) / 2), 1);
    f->p[2] = calloc((size_t)f->ls[2] * (size_t)((h + 1) / 2), 1);
}

static void yuv_free(yuv *f)
{
    for (int i = 0; i < 3; i++)
        free(f->p[i]);
}

static void convert(const uint8_t *rgba, size_t stride, yuv *f)
{
    int32_t *scratch = malloc((size_t)f->w * 2 * sizeof *scratch);
    nt_rgba_to_yuv420(rgba, stride, f->w, f->h, f->p, f->ls, scratch);
    free(scratch);
}

static long double_y(const uint8_t *px)
{
    double y = KR * px[0] + (1.0 - KR - KB) * px[1] + KB * px[2];
    return lround(16.0 + 219.0 / 255.0 * y);
}

/* Cb (plane 1) or Cr (plane 2) at chroma sample (i, j) by the formula. */
static long double_c(const uint8_t *rgba, size_t stride, int w, int h, int i, int j, int plane)
{
    static const int dy[4] = { -1, 0, 1, 2 };
    static const double wt[4] = { 0.125, 0.375, 0.375, 0.125 };
    double c[3] = { 0, 0, 0 };
    for (int k = 0; k < 4; k++) {
        int row = 2 * j + dy[k];
        row = row < 0 ? 0 : row > h - 1 ? h - 1 : row;
        for (int dx = 0; dx < 2; dx++) {
            int col = 2 * i + dx < w ? 2 * i + dx : w - 1; /* an odd width's last column repeated */
            for (int ch = 0; ch < 3; ch++)
                c[ch] += 0.5 * wt[k] * rgba[(size_t)row * stride + 4 * (size_t)col + (size_t)ch];
        }
    }
    double y = KR * c[0] + (1.0 - KR - KB) * c[1] + KB * c[2];
    double v = plane == 1 ? (c[2] - y) / (2.0 * (1.0 - KB)) : (c[0] - y) / (2.0 * (1.0 - KR));
    return lround(128.0 + 224.0 / 255.0 * v);
}

static void test_random_frames(void)
{
    static const int sizes[][2] = { { 2, 2 },      { 16, 8 },  { 66, 34 },  { 1280, 12 },
                                    { 1282, 720 }, { 65, 47 }, { 1281, 9 }, { 1, 1 } };
    srand(21);
    for (size_t s = 0; s < sizeof sizes / sizeof sizes[0]; s++) {
        int w = sizes[s][0], h = sizes[s][1];
        size_t stride = (size_t)w * 4 + 12; /* rows padded, as a caller's may be */
        uint8_t *rgba = malloc(stride * (size_t)h);
        for (size_t i = 0; i < stride * (size_t)h; i++)
            rgba[i] = (uint8_t)(rand() >> 7);
        yuv f;
        yuv_alloc(&f, w, h);
        convert(rgba, stride, &f);
        long worst = 0, off = 0, n = 0;
        for (int y = 0; y < h; y++)
            for (int x = 0; x < w; x++) {
                long d = labs(f.p[0][(size_t)y * (size_t)f.ls[0] + (size_t)x] -
                              double_y(rgba + (size_t)y * stride + 4 * (size_t)x));
                worst = d > worst ? d : worst;
                off += d != 0;
                n++;
            }
        for (int plane = 1; plane <= 2; plane++)
            for (int j = 0; j < (h + 1) / 2; j++)
                for (int i = 0; i < (w + 1) / 2; i++) {
                    long d = labs(f.p[plane][(size_t)j * (size_t)f.ls[plane] + (size_t)i] -
                                  double_c(rgba, stride, w, h, i, j, plane));
                    worst = d > worst ? d : worst;
                    off += d != 0;
                    n++;
                }
        printf("  %dx%d: worst %ld level(s), %ld of %ld samples off by one\n", w, h, worst, off, n);
        ENSURE_MSG(worst <= 1, "%dx%d: a sample %ld levels from the formula", w, h, worst);
        ENSURE_MSG(off * 1000 <= n || off <= 1, "%dx%d: %ld of %ld samples off (ties only, < 0.1 %%)", w, h, off, n);
        yuv_free(&f);
        free(rgba);
    }
}

/* Flat colours: the codes libswscale gives (black, white, the primaries, a dark grey). */
static void test_flat_colours(void)
{
    static const struct {
        uint8_t rgb[3];
        int y, cb, cr;
    } want[] = {
        { { 0, 0, 0 }, 16, 128, 128 },  { { 255, 255, 255 }, 235, 128, 128 }, { { 255, 0, 0 }, 63, 102, 240 },
        { { 0, 255, 0 }, 173, 42, 26 }, { { 0, 0, 255 }, 32, 240, 118 },      { { 20, 20, 20 }, 33, 128, 128 },
    };
    enum { W = 8, H = 6 };
    for (size_t k = 0; k < sizeof want / sizeof want[0]; k++) {
        uint8_t rgba[W * H * 4];
        for (int i = 0; i < W * H; i++) {
            memcpy(rgba + 4 * i, want[k].rgb, 3);
            rgba[4 * i + 3] = (uint8_t)(k * 40); /* alpha plays no part */
        }
        yuv f;
        yuv_alloc(&f, W, H);
        convert(rgba, W * 4, &f);
        ENSURE_MSG(f.p[0][f.ls[0] * 3 + 5] == want[k].y && f.p[1][f.ls[1] + 2] == want[k].cb &&
                       f.p[2][f.ls[2] + 2] == want[k].cr,
                   "RGB %d %d %d: YCbCr %d %d %d, want %d %d %d", want[k].rgb[0], want[k].rgb[1], want[k].rgb[2],
                   f.p[0][f.ls[0] * 3 + 5], f.p[1][f.ls[1] + 2], f.p[2][f.ls[2] + 2], want[k].y, want[k].cb,
                   want[k].cr);
        yuv_free(&f);
    }
}

/* One red row on black: its chroma lands in two chroma rows with weights 3/8 and 1/8 (row 6:
 * rows 2 and 3 of the chroma), 1/2 at the frame's edge row (repeated). */
static void test_filter_taps(void)
{
    enum { W = 16, H = 16 };
    static const struct {
        int row;
        int cr[8];
    } want[] = {
        { 6, { 128, 128, 142, 170, 128, 128, 128, 128 } },
        { 7, { 128, 128, 128, 170, 142, 128, 128, 128 } },
        { 0, { 184, 128, 128, 128, 128, 128, 128, 128 } },
        { 15, { 128, 128, 128, 128, 128, 128, 128, 184 } },
    };
    for (size_t k = 0; k < sizeof want / sizeof want[0]; k++) {
        uint8_t rgba[W * H * 4] = { 0 };
        for (int x = 0; x < W; x++)
            rgba[4 * (want[k].row * W + x)] = 255;
        yuv f;
        yuv_alloc(&f, W, H);
        convert(rgba, W * 4, &f);
        for (int j = 0; j < H / 2; j++)
            ENSURE_MSG(f.p[2][j * f.ls[2] + 4] == want[k].cr[j], "red row %d: Cr of chroma row %d is %d, want %d",
                       want[k].row, j, f.p[2][j * f.ls[2] + 4], want[k].cr[j]);
        yuv_free(&f);
    }
    /* One red column: the two columns of a chroma sample each count 1/2 (184 = 128 + 112 / 2). */
    uint8_t rgba[W * H * 4] = { 0 };
    for (int y = 0; y < H; y++)
        rgba[4 * (y * W + 7)] = 255;
    yuv f;
    yuv_alloc(&f, W, H);
    convert(rgba, W * 4, &f);
    ENSURE(f.p[2][4 * f.ls[2] + 3] == 184 && f.p[2][4 * f.ls[2] + 2] == 128 && f.p[2][4 * f.ls[2] + 4] == 128);
    yuv_free(&f);
}

int main(void)
{
    RUN(test_random_frames);
    RUN(test_flat_colours);
    RUN(test_filter_taps);
    return nt_test_finish();
}
