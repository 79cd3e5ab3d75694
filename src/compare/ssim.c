/* nutate — SSIM (Wang, Bovik, Sheikh, Simoncelli 2004, "Image quality assessment: from error
 * visibility to structural similarity", IEEE TIP 13(4)) on luma.
 *
 * For each position of an 11x11 Gaussian window w (sigma 1.5, normalised to sum 1):
 *   mu_a = sum w a,  sigma_a^2 = sum w a^2 - mu_a^2,  sigma_ab = sum w a b - mu_a mu_b
 *   SSIM = (2 mu_a mu_b + C1)(2 sigma_ab + C2) / ((mu_a^2 + mu_b^2 + C1)(sigma_a^2 + sigma_b^2 + C2))
 * with C1 = (0.01 L)^2, C2 = (0.03 L)^2, L = 255; the result is the mean over the window
 * positions that lie wholly inside the image ('valid', as the reference ssim_index.m, which
 * filters with filter2(window, img, 'valid')). Images smaller than 11 px on a side use the
 * largest odd window that fits, same sigma.
 *
 * The Gaussian is separable, so each of the five moments (a, b, a^2, b^2, ab) is filtered
 * horizontally once per input row into a ring of `size` rows, then vertically per output row:
 * 2 * 11 taps instead of 121, with symmetric taps folded (w[k] = w[size-1-k]). Loops run over x
 * innermost so the compiler vectorises them. Large images are cut into bands of output rows, one
 * thread each (def->threads); every row's sum is kept and the rows are added in order, so the
 * result does not depend on the number of threads. Floats: the moments of 0-255 data need ~1e-2
 * absolute accuracy against C2 = 58.5, and float gives ~1e-7 * 65025 = 7e-3 on a^2. */
#include "nutate/compare.h"

#include <math.h>
#include <pthread.h>
#include <stdbool.h>
#include <stdlib.h>
#include <string.h>

#include "compare_internal.h"

#define SSIM_MAX_SIZE 11
#define SSIM_SIGMA 1.5
#define SSIM_MAX_THREADS 64

enum { M_A, M_B, M_AA, M_BB, M_AB, M_COUNT };

/* The hot loops are compiled twice, for AVX2 and for the baseline x86-64 (SSE2), and the loader
 * picks one for the CPU (GCC/Clang function multi-versioning). Both do the same float
 * operations element by element (no FMA: AVX2 alone does not allow contraction), so the result
 * is bit-identical either way; AVX2 only does 8 at a time instead of 4. */
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang_analyzer__)
#define NT_SSIM_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define NT_SSIM_CLONES
#endif

/* Horizontal pass over one input row: dst[m][x] for x in [0, ow). */
NT_SSIM_CLONES
static void filter_row(const float *a, const float *b, int ow, const float *w, int size, float *const dst[M_COUNT],
                       float *tmp_aa, float *tmp_bb, float *tmp_ab, int width)
{
    for (int x = 0; x < width; x++) {
        tmp_aa[x] = a[x] * a[x];
        tmp_bb[x] = b[x] * b[x];
        tmp_ab[x] = a[x] * b[x];
    }
    const float *src[M_COUNT] = { a, b, tmp_aa, tmp_bb, tmp_ab };
    int half = size / 2;
    for (int m = 0; m < M_COUNT; m++) {
        float *d = dst[m];
        const float *s = src[m];
        float wc = w[half];
        for (int x = 0; x < ow; x++)
            d[x] = wc * s[x + half];
        for (int k = 0; k < half; k++) {
            float wk = w[k];
            const float *s0 = s + k, *s1 = s + size - 1 - k;
            for (int x = 0; x < ow; x++)
                d[x] += wk * (s0[x] + s1[x]);
        }
    }
}

/* Vertical pass of one moment: d[x] = sum over the window's rows, symmetric taps folded. */
NT_SSIM_CLONES
static void filter_column(float *d, float *const *ring, int top, int size, const float *w, int m, int ow)
{
    int half = size / 2;
    const float *c = ring[((top + half) % size) * M_COUNT + m];
    float wc = w[half];
    for (int x = 0; x < ow; x++)
        d[x] = wc * c[x];
    for (int k = 0; k < half; k++) {
        const float *r0 = ring[((top + k) % size) * M_COUNT + m];
        const float *r1 = ring[((top + size - 1 - k) % size) * M_COUNT + m];
        float wk = w[k];
        for (int x = 0; x < ow; x++)
            d[x] += wk * (r0[x] + r1[x]);
    }
}

/* One row of SSIM values from the filtered moments, computed in float into `out`. */
NT_SSIM_CLONES
static void ssim_row(float *const vsum[M_COUNT], int ow, float c1, float c2, float *out)
{
    const float *ma = vsum[M_A], *mb = vsum[M_B], *maa = vsum[M_AA], *mbb = vsum[M_BB], *mab = vsum[M_AB];
    for (int x = 0; x < ow; x++) {
        float mu_a = ma[x], mu_b = mb[x];
        float mu_aa = mu_a * mu_a, mu_bb = mu_b * mu_b, mu_ab = mu_a * mu_b;
        float var_a = maa[x] - mu_aa, var_b = mbb[x] - mu_bb, cov = mab[x] - mu_ab;
        float num = (2 * mu_ab + c1) * (2 * cov + c2);
        float den = (mu_aa + mu_bb + c1) * (var_a + var_b + c2);
        out[x] = num / den;
    }
}

/* BT.601 luma of row y of img into d, the same float expression as nt_compare_luma. */
NT_SSIM_CLONES
static void luma_row(const nt_image *img, int y, float *d)
{
    const uint8_t *p = nt_image_row(img, y);
    for (int x = 0; x < img->width; x++, p += 4)
        d[x] = 0.299f * p[0] + 0.587f * p[1] + 0.114f * p[2];
}

/* A band of output rows [y0, y1), computed by one thread with its own buffers. Its input is
 * either two luma planes (a, b) or two RGBA images (ia, ib), whose luma is computed row by row
 * into the band's scratch, so no plane of the whole image is ever allocated. */
typedef struct ssim_band {
    const float *a, *b;
    const nt_image *ia, *ib;
    int width, size, y0, y1;
    const float *w;
    double *row_sums; /* one per output row, shared; the band writes only its own */
    bool failed;
} ssim_band;

static void *ssim_band_run(void *arg)
{
    ssim_band *band = arg;
    const int width = band->width, size = band->size, ow = width - size + 1;
    /* ring[r][m]: horizontally filtered moment m of input row (y mod size); then 3 scratch rows
     * of `width` for the products, M_COUNT rows for the vertical sums, one for the SSIM row. */
    size_t row_floats = (size_t)ow;
    size_t total = (size_t)size * M_COUNT * row_floats + 5 * (size_t)width + (M_COUNT + 1) * row_floats;
    float *mem = malloc(total * sizeof *mem);
    if (!mem) {
        band->failed = true;
        return NULL;
    }
    float *ring[SSIM_MAX_SIZE * M_COUNT];
    for (int r = 0; r < size; r++)
        for (int m = 0; m < M_COUNT; m++)
            ring[r * M_COUNT + m] = mem + ((size_t)r * M_COUNT + (size_t)m) * row_floats;
    float *tmp = mem + (size_t)size * M_COUNT * row_floats;
    float *vsum[M_COUNT];
    for (int m = 0; m < M_COUNT; m++)
        vsum[m] = tmp + 3 * (size_t)width + (size_t)m * row_floats;
    float *values = vsum[M_COUNT - 1] + row_floats;
    float *la = values + row_floats, *lb = la + width;
    const float c1 = (float)((0.01 * 255) * (0.01 * 255));
    const float c2 = (float)((0.03 * 255) * (0.03 * 255));
    /* Output row t uses input rows t .. t + size - 1. */
    for (int y = band->y0; y < band->y1 + size - 1; y++) {
        const float *ra = la, *rb = lb;
        if (band->ia) {
            luma_row(band->ia, y, la);
            luma_row(band->ib, y, lb);
        } else {
            ra = band->a + (size_t)y * width, rb = band->b + (size_t)y * width;
        }
        filter_row(ra, rb, ow, band->w, size, &ring[(y % size) * M_COUNT], tmp, tmp + width, tmp + 2 * width, width);
        if (y < band->y0 + size - 1)
            continue;
        int top = y - size + 1;
        for (int m = 0; m < M_COUNT; m++)
            filter_column(vsum[m], ring, top, size, band->w, m, ow);
        ssim_row(vsum, ow, c1, c2, values);
        /* Summed in double (float sums of 1000+ terms would lose 1e-4), in order. */
        double row_sum = 0;
        for (int x = 0; x < ow; x++)
            row_sum += values[x];
        band->row_sums[top] = row_sum;
    }
    free(mem);
    return NULL;
}

/* Either input: luma planes a, b or images ia, ib (the same size, width x height). */
static nt_result ssim_run(const float *a, const float *b, const nt_image *ia, const nt_image *ib, int width, int height,
                          int threads, double *ssim, nt_error *err)
{
    if (width <= 0 || height <= 0)
        return nt_error_set(err, NT_ERR_INPUT, "ssim: empty image %dx%d", width, height);
    int size = SSIM_MAX_SIZE;
    int smallest = width < height ? width : height;
    if (smallest < size)
        size = (smallest % 2) ? smallest : smallest - 1;
    int half = size / 2;
    float w[SSIM_MAX_SIZE];
    double wsum = 0;
    for (int k = 0; k < size; k++) {
        double d = k - half;
        wsum += (w[k] = (float)exp(-d * d / (2 * SSIM_SIGMA * SSIM_SIGMA)));
    }
    for (int k = 0; k < size; k++)
        w[k] = (float)(w[k] / wsum);

    int ow = width - size + 1, oh = height - size + 1;
    double *row_sums = calloc((size_t)oh, sizeof *row_sums); /* each band fills its rows */
    if (!row_sums)
        return nt_error_set(err, NT_ERR_NOMEM, "ssim: out of memory for a %dx%d image", width, height);
    /* Bands of at least 64 output rows (each recomputes size - 1 rows of its neighbour). */
    if (threads > SSIM_MAX_THREADS)
        threads = SSIM_MAX_THREADS;
    if (threads > oh / 64)
        threads = oh / 64;
    if (threads < 1)
        threads = 1;
    ssim_band bands[SSIM_MAX_THREADS];
    pthread_t tid[SSIM_MAX_THREADS];
    bool started[SSIM_MAX_THREADS] = { false };
    for (int t = 0; t < threads; t++) {
        bands[t] = (ssim_band){ .a = a,
                                .b = b,
                                .ia = ia,
                                .ib = ib,
                                .width = width,
                                .size = size,
                                .w = w,
                                .y0 = (int)((long long)oh * t / threads),
                                .y1 = (int)((long long)oh * (t + 1) / threads),
                                .row_sums = row_sums };
        if (t > 0)
            started[t] = pthread_create(&tid[t], NULL, ssim_band_run, &bands[t]) == 0;
    }
    ssim_band_run(&bands[0]);
    bool failed = bands[0].failed;
    for (int t = 1; t < threads; t++) {
        if (started[t])
            pthread_join(tid[t], NULL);
        else
            ssim_band_run(&bands[t]); /* no thread: this one does it */
        failed = failed || bands[t].failed;
    }
    double total_ssim = 0;
    for (int y = 0; y < oh; y++)
        total_ssim += row_sums[y];
    free(row_sums);
    if (failed)
        return nt_error_set(err, NT_ERR_NOMEM, "ssim: out of memory for a %dx%d image", width, height);
    *ssim = total_ssim / ((double)ow * (double)oh);
    return NT_OK;
}

nt_result nt_compare_ssim_luma_threads(const float *a, const float *b, int width, int height, int threads, double *ssim,
                                       nt_error *err)
{
    if (!a || !b || !ssim)
        return nt_error_set(err, NT_ERR_INPUT, "ssim: %s is NULL", !a ? "a" : !b ? "b" : "ssim");
    return ssim_run(a, b, NULL, NULL, width, height, threads, ssim, err);
}

nt_result nt_compare_ssim_images_threads(const nt_image *a, const nt_image *b, int threads, double *ssim, nt_error *err)
{
    if (!a || !b || !a->pixels || !b->pixels || !ssim)
        return nt_error_set(err, NT_ERR_INPUT, "ssim: an image or the result is NULL");
    if (a->width != b->width || a->height != b->height)
        return nt_error_set(err, NT_ERR_INPUT, "ssim: the images differ in size");
    return ssim_run(NULL, NULL, a, b, a->width, a->height, threads, ssim, err);
}

nt_result nt_compare_ssim_luma(const float *a, const float *b, int width, int height, double *ssim, nt_error *err)
{
    return nt_compare_ssim_luma_threads(a, b, width, height, 1, ssim, err);
}

void nt_compare_luma(const nt_image *img, float *dest)
{
    if (!img || !img->pixels || !dest)
        return;
    for (int y = 0; y < img->height; y++) {
        const uint8_t *p = nt_image_row(img, y);
        float *d = dest + (size_t)y * img->width;
        for (int x = 0; x < img->width; x++, p += 4)
            d[x] = 0.299f * p[0] + 0.587f * p[1] + 0.114f * p[2];
    }
}
