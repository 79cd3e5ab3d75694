#define _DEFAULT_SOURCE /* mkdtemp, popen */
/* nutate — colour through video, both directions, against FFmpeg itself:
 * - reader (YUV -> RGB): nutate's reader and `ffmpeg -i X -pix_fmt rgba` decode the same clip
 *   to the same RGB (nutate's H.264, an untagged BT.601 4:4:4 clip, a full-range yuvj420p clip);
 * - writer (RGB -> YUV): the YUV planes nutate's writer encodes (losslessly, crf 0) equal FFmpeg's
 *   own BT.709 limited-range conversion of the same RGB frame.
 * The frame is colour bars (red, green, blue, white, black, cyan, magenta, yellow) over red,
 * green, blue and grey ramps: saturated flat patches show a wrong matrix or range, the bar
 * edges show chroma up-sampling, the ramps every level. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fs_fixture.h"
#include "nt_test.h"
#include "nutate/png.h"
#include "nutate/video.h"
#include "nutate/video_reader.h"

static nt_error g_err;
static nt_error *err = &g_err;

enum { W = 256, H = 128, BAR = 32 };

static const uint8_t bars[8][3] = { { 255, 0, 0 }, { 0, 255, 0 },   { 0, 0, 255 },   { 255, 255, 255 },
                                    { 0, 0, 0 },   { 0, 255, 255 }, { 255, 0, 255 }, { 255, 255, 0 } };

/* Rows 0-63: the 8 bars, 32 px each; rows 64-127: red, green, blue, grey ramps, 16 rows each,
 * level = x. */
static void make_bars(nt_image *img)
{
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++) {
            uint8_t *p = nt_image_row(img, y) + 4 * x;
            if (y < H / 2) {
                memcpy(p, bars[x / BAR], 3);
            } else {
                int ramp = (y - H / 2) / 16;
                for (int c = 0; c < 3; c++)
                    p[c] = (ramp == 3 || ramp == c) ? (uint8_t)x : 0;
            }
            p[3] = 255;
        }
}

/* Reads exactly n bytes of a command's stdout. */
static bool read_command(const char *cmd, uint8_t *buf, size_t n)
{
    FILE *f = popen(cmd, "r");
    if (!f)
        return false;
    size_t got = fread(buf, 1, n, f);
    int rc = pclose(f);
    return got == n && rc == 0;
}

static bool shell(const char *cmd)
{
    return system(cmd) == 0;
}

static nt_result write_clip(const char *path, int crf, const nt_image *img)
{
    nt_video_def def = nt_video_def_default();
    def.path = path;
    def.width = img->width;
    def.height = img->height;
    def.crf = crf;
    def.lossless = crf == 0; /* crf 0 alone is the default: lossless is asked for (video.h) */
    nt_video_writer *vw = NULL;
    nt_result r = nt_video_writer_create(&def, &vw, err);
    for (int i = 0; i < 3 && r == NT_OK; i++)
        r = nt_video_writer_add(vw, img, err);
    if (r == NT_OK)
        r = nt_video_writer_finish(vw, err);
    nt_video_writer_destroy(vw);
    return r;
}

typedef struct agreement {
    int flat_max;  /* largest R/G/B difference inside the bars (4 px in from every edge), levels */
    int frame_max; /* over the whole frame, levels */
    double psnr;   /* dB over R, G, B of the whole frame; INFINITY when identical */
} agreement;

/* Frame 0 of `path` (w x h) through nutate's reader and through the ffmpeg command line. */
static bool reader_vs_ffmpeg(const char *path, int w, int h, agreement *a)
{
    static uint8_t ff[W * H * 4];
    char cmd[1024];
    snprintf(cmd, sizeof cmd, "ffmpeg -v error -i '%s' -frames:v 1 -f rawvideo -pix_fmt rgba -", path);
    ENSURE_MSG(read_command(cmd, ff, (size_t)w * (size_t)h * 4), "%s: no %d bytes from ffmpeg", path, w * h * 4);
    nt_video_reader *r = NULL;
    nt_image img = { 0 };
    bool eof = true;
    ENSURE_OK(nt_video_reader_open(path, &r, err), err);
    if (r)
        ENSURE_OK(nt_video_reader_next(r, &img, &eof, err), err);
    nt_video_reader_destroy(r);
    bool ok = !eof && img.width == w && img.height == h;
    ENSURE_MSG(ok, "%s: the reader gave %dx%d (eof %d)", path, img.width, img.height, eof);
    if (!ok) {
        nt_image_destroy(&img);
        return false;
    }
    double se = 0;
    a->flat_max = a->frame_max = 0;
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++)
            for (int c = 0; c < 3; c++) {
                int d = abs(nt_image_row(&img, y)[4 * x + c] - ff[(y * w + x) * 4 + c]);
                se += d * d;
                a->frame_max = d > a->frame_max ? d : a->frame_max;
                bool flat = y >= 4 && y < H / 2 - 4 && y < h - 4 && x % BAR >= 4 && x % BAR < BAR - 4 && x < w - 4;
                if (flat && d > a->flat_max)
                    a->flat_max = d;
            }
    a->psnr = se > 0 ? 10 * log10(255.0 * 255.0 / (se / (w * h * 3))) : INFINITY;
    nt_image_destroy(&img);
    return true;
}

/* Tolerances for reader vs ffmpeg: both run the same libswscale on this machine, so the RGB is
 * expected identical (measured: max 0 on every clip here); 4 levels on flat patches and 45 dB
 * over the frame leave room for another swscale build's SIMD rounding while failing what this
 * test exists for: the reader's old setup (SWS_ACCURATE_RND + full chroma interpolation) was
 * 29.4 dB / 106 levels off on this frame, and BT.709 read as BT.601 is ~30 levels off on the
 * saturated bars. */
static void check_reader(const char *name, const char *path, int w, int h)
{
    agreement a;
    if (!reader_vs_ffmpeg(path, w, h, &a))
        return;
    printf("  %s: reader vs ffmpeg: flat max %d, frame max %d, PSNR %.2f dB\n", name, a.flat_max, a.frame_max, a.psnr);
    ENSURE_MSG(a.flat_max <= 4, "%s: flat patches differ by %d levels", name, a.flat_max);
    ENSURE_MSG(a.psnr > 45, "%s: PSNR %.2f dB against ffmpeg's decode (max %d)", name, a.psnr, a.frame_max);
}

/* nutate's own H.264 (BT.709, limited range, tagged), at the default crf 18. */
static void test_reader_matches_ffmpeg_on_nutate_h264(void)
{
    nt_image src;
    ENSURE_OK(nt_image_create(&src, W, H, err), err);
    make_bars(&src);
    ENSURE_OK(write_clip(fs_at("bars.mp4"), -1, &src), err);
    check_reader("nutate h264 crf 18", fs_at("bars.mp4"), W, H);
    nt_image_destroy(&src);
}

/* An odd size: 65x47 is padded to a 66x48 H.264, whose 66 px rows are not a multiple of the
 * 8 pixels swscale's SIMD yuv2rgb writes at a time (that once came back 21 dB off). */
static void test_reader_matches_ffmpeg_on_odd_size(void)
{
    nt_image src, crop;
    ENSURE_OK(nt_image_create(&src, W, H, err), err);
    ENSURE_OK(nt_image_create(&crop, 65, 47, err), err);
    make_bars(&src);
    for (int y = 0; y < crop.height; y++) /* bars 0-1 and the top of the ramps */
        memcpy(nt_image_row(&crop, y), nt_image_row(&src, y + H / 2 - 24), (size_t)crop.width * 4);
    ENSURE_OK(write_clip(fs_at("odd.mp4"), -1, &crop), err);
    check_reader("nutate h264 65x47 -> 66x48", fs_at("odd.mp4"), 66, 48);
    nt_image_destroy(&crop);
    nt_image_destroy(&src);
}

/* Clips FFmpeg writes from the same RGB frame: untagged 4:4:4 (FFmpeg converts with BT.601 and
 * tags nothing, so an untagged stream must be read as BT.601) and yuvj420p (full range). */
static void test_reader_matches_ffmpeg_on_ffmpeg_clips(void)
{
    nt_image src;
    ENSURE_OK(nt_image_create(&src, W, H, err), err);
    make_bars(&src);
    ENSURE_OK(nt_png_write(fs_at("src.png"), &src, err), err);
    char cmd[2048];
    snprintf(cmd, sizeof cmd, "ffmpeg -v error -y -i '%s' -c:v libx264 -crf 10 -pix_fmt yuv444p '%s'", fs_at("src.png"),
             fs_at("untagged444.mp4"));
    ENSURE(shell(cmd));
    check_reader("ffmpeg untagged yuv444p", fs_at("untagged444.mp4"), W, H);
    snprintf(cmd, sizeof cmd, "ffmpeg -v error -y -i '%s' -c:v libx264 -crf 10 -pix_fmt yuvj420p '%s'",
             fs_at("src.png"), fs_at("full420.mp4"));
    ENSURE(shell(cmd));
    check_reader("ffmpeg yuvj420p", fs_at("full420.mp4"), W, H);
    nt_image_destroy(&src);
}

/* Largest |a - b| over n bytes; optionally only where mask is set. */
static int max_abs_diff(const uint8_t *a, const uint8_t *b, size_t n, const bool *mask)
{
    int m = 0;
    for (size_t i = 0; i < n; i++)
        if (!mask || mask[i]) {
            int d = abs(a[i] - b[i]);
            m = d > m ? d : m;
        }
    return m;
}

/* Writer direction. crf 0 is lossless in 8-bit x264, so the decoded yuv420p planes are the
 * writer's own RGB->YUV output (no conversion: ffmpeg copies yuv420p to yuv420p). They must equal
 * FFmpeg's conversion of the same RGB with BT.709 / limited range and the writer's swscale flags
 * (bilinear + accurate rounding) within 1 level (rounding; measured 0), and with FFmpeg's default
 * flags (bicubic chroma filter): luma within 1 everywhere, chroma within 1 inside the bars (the
 * filters differ only across edges, by up to 7 there). A BT.601 writer would be ~20 levels off in
 * the chroma of the saturated bars, a full-range one 16 levels off in the luma of white. */
static void test_writer_matches_ffmpeg_conversion(void)
{
    nt_image src;
    ENSURE_OK(nt_image_create(&src, W, H, err), err);
    make_bars(&src);
    ENSURE_OK(nt_png_write(fs_at("src.png"), &src, err), err);
    ENSURE_OK(write_clip(fs_at("lossless.mp4"), 0, &src), err);
    enum { NY = W * H, NC = (W / 2) * (H / 2), NYUV = NY + 2 * NC };
    static uint8_t nut[NYUV], ff_exact[NYUV], ff_default[NYUV];
    static bool flat[NYUV];
    char cmd[2048];
    snprintf(cmd, sizeof cmd, "ffmpeg -v error -i '%s' -frames:v 1 -f rawvideo -pix_fmt yuv420p -",
             fs_at("lossless.mp4"));
    ENSURE_MSG(read_command(cmd, nut, sizeof nut), "no yuv420p frame from %s", fs_at("lossless.mp4"));
    snprintf(cmd, sizeof cmd,
             "ffmpeg -v error -i '%s' -vf scale=out_color_matrix=bt709:out_range=tv:flags=bilinear+accurate_rnd "
             "-pix_fmt yuv420p -f rawvideo -",
             fs_at("src.png"));
    ENSURE(read_command(cmd, ff_exact, sizeof ff_exact));
    snprintf(cmd, sizeof cmd,
             "ffmpeg -v error -i '%s' -vf scale=out_color_matrix=bt709:out_range=tv -pix_fmt yuv420p -f rawvideo -",
             fs_at("src.png"));
    ENSURE(read_command(cmd, ff_default, sizeof ff_default));
    /* Chroma samples (2x2 px each) inside the bars, 4 px in from every edge. */
    for (int plane = 0; plane < 2; plane++)
        for (int cy = 0; cy < H / 2; cy++)
            for (int cx = 0; cx < W / 2; cx++) {
                int x = 2 * cx, y = 2 * cy;
                flat[NY + plane * NC + cy * (W / 2) + cx] = y >= 4 && y < H / 2 - 4 && x % BAR >= 4 &&
                                                            x % BAR < BAR - 4;
            }
    int exact_y = max_abs_diff(nut, ff_exact, NY, NULL);
    int exact_c = max_abs_diff(nut + NY, ff_exact + NY, 2 * NC, NULL);
    int def_y = max_abs_diff(nut, ff_default, NY, NULL);
    int def_c_flat = max_abs_diff(nut + NY, ff_default + NY, 2 * NC, flat + NY);
    int def_c = max_abs_diff(nut + NY, ff_default + NY, 2 * NC, NULL);
    printf("  writer vs ffmpeg (same flags): Y max %d, CbCr max %d; (ffmpeg's default flags): Y max %d, "
           "CbCr max %d in the bars, %d anywhere\n",
           exact_y, exact_c, def_y, def_c_flat, def_c);
    ENSURE_MSG(exact_y <= 1 && exact_c <= 1, "writer vs ffmpeg, same flags: Y %d, CbCr %d levels", exact_y, exact_c);
    ENSURE_MSG(def_y <= 1 && def_c_flat <= 1, "writer vs ffmpeg, default flags: Y %d, CbCr in the bars %d levels",
               def_y, def_c_flat);
    /* And white / black land on the limited-range extremes 235 / 16. */
    int white = (H / 4) * W + 3 * BAR + BAR / 2, black = (H / 4) * W + 4 * BAR + BAR / 2;
    ENSURE_MSG(nut[white] == 235 && nut[black] == 16, "white Y %d, black Y %d", nut[white], nut[black]);
    nt_image_destroy(&src);
}

int main(void)
{
    if (!fs_tempdir_create("test_video_colour"))
        return 1;
    RUN(test_reader_matches_ffmpeg_on_nutate_h264);
    RUN(test_reader_matches_ffmpeg_on_odd_size);
    RUN(test_reader_matches_ffmpeg_on_ffmpeg_clips);
    RUN(test_writer_matches_ffmpeg_conversion);
    return fs_tempdir_finish(nt_test_finish());
}
