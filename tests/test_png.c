#define _POSIX_C_SOURCE 200809L
/* nutate — PNG writing and reading: exact round trips, identical bytes, every PNG flavour a
 * user may hand us, and clean failures that leave nothing behind. */
#include <dirent.h>
#include <stdbool.h>
#include <png.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "fs_fixture.h"
#include "nt_test.h"
#include "nutate/png.h"

static nt_error g_err;
static nt_error *err = &g_err;

static void make_pattern(nt_image *img, int w, int h)
{
    nt_image_create(img, w, h, err);
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++) {
            uint8_t *p = nt_image_row(img, y) + 4 * x;
            p[0] = (uint8_t)(x * 7 + y);
            p[1] = (uint8_t)(y * 11);
            p[2] = (uint8_t)((x ^ y) * 3);
            p[3] = (uint8_t)(255 - x - y);
        }
}

/* Writes a PNG straight through libpng, in any layout: rows are packed as libpng expects. */
static void write_raw_png(const char *path, int w, int h, int depth, int color, int interlace, png_bytep *rows,
                          png_colorp palette, int npal, png_bytep trans, int ntrans, png_color_16p trans_color)
{
    FILE *f = fopen(path, "wb");
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, NULL, NULL, NULL);
    png_infop info = png_create_info_struct(png);
    if (setjmp(png_jmpbuf(png))) {
        fprintf(stderr, "libpng failed writing %s\n", path);
        exit(1);
    }
    png_init_io(png, f);
    png_set_IHDR(png, info, (png_uint_32)w, (png_uint_32)h, depth, color, interlace, PNG_COMPRESSION_TYPE_DEFAULT,
                 PNG_FILTER_TYPE_DEFAULT);
    if (palette)
        png_set_PLTE(png, info, palette, npal);
    if (trans || trans_color)
        png_set_tRNS(png, info, trans, ntrans, trans_color);
    png_write_info(png, info);
    png_write_image(png, rows);
    png_write_end(png, NULL);
    png_destroy_write_struct(&png, &info);
    fclose(f);
}

static void test_png_round_trip_identical_pixels(void)
{
    nt_image a, b = { 0 };
    make_pattern(&a, 37, 23);
    ENSURE_OK(nt_png_write(fs_at("rt.png"), &a, err), err);
    ENSURE_OK(nt_png_read(fs_at("rt.png"), &b, err), err);
    ENSURE(b.width == 37 && b.height == 23);
    int diff = 0;
    for (int y = 0; y < 23 && b.pixels; y++)
        diff += memcmp(nt_image_row(&a, y), nt_image_row(&b, y), 37 * 4) != 0;
    ENSURE_MSG(diff == 0, "%d rows differ", diff);
    ENSURE(fs_count_entries(fs_dir, ".tmp-") == 0);
    nt_image_destroy(&a);
    nt_image_destroy(&b);
}

static void test_png_identical_bytes_and_chunks(void)
{
    nt_image a;
    make_pattern(&a, 64, 40);
    ENSURE_OK(nt_png_write(fs_at("same1.png"), &a, err), err);
    ENSURE_OK(nt_png_write(fs_at("same2.png"), &a, err), err);
    size_t n1 = 0, n2 = 0;
    unsigned char *f1 = fs_slurp(fs_at("same1.png"), &n1), *f2 = fs_slurp(fs_at("same2.png"), &n2);
    ENSURE(f1 && f2 && n1 == n2 && n1 > 8 && memcmp(f1, f2, n1) == 0);
    /* walk the chunks: sRGB present, tIME absent, IHDR says 8-bit RGBA */
    bool srgb = false, time_chunk = false;
    for (size_t off = 8; f1 && off + 8 <= n1;) {
        uint32_t len = (uint32_t)f1[off] << 24 | (uint32_t)f1[off + 1] << 16 | (uint32_t)f1[off + 2] << 8 | f1[off + 3];
        const unsigned char *type = f1 + off + 4;
        if (!memcmp(type, "sRGB", 4))
            srgb = true;
        if (!memcmp(type, "tIME", 4))
            time_chunk = true;
        if (!memcmp(type, "IHDR", 4))
            ENSURE(type[4 + 8] == 8 && type[4 + 9] == 6);
        off += 12 + len;
    }
    ENSURE(srgb);
    ENSURE(!time_chunk);
    free(f1);
    free(f2);
    nt_image_destroy(&a);
}

static void test_png_reads_grey8(void)
{
    enum { W = 5, H = 3 };
    png_byte data[H][W];
    png_bytep rows[H];
    for (int y = 0; y < H; y++) {
        rows[y] = data[y];
        for (int x = 0; x < W; x++)
            data[y][x] = (png_byte)(x * 50 + y);
    }
    write_raw_png(fs_at("grey8.png"), W, H, 8, PNG_COLOR_TYPE_GRAY, PNG_INTERLACE_NONE, rows, NULL, 0, NULL, 0, NULL);
    nt_image img = { 0 };
    ENSURE_OK(nt_png_read(fs_at("grey8.png"), &img, err), err);
    ENSURE(img.width == W && img.height == H);
    if (img.pixels) {
        uint8_t *p = nt_image_row(&img, 2) + 4 * 3; /* grey 152 -> (152,152,152,255) */
        ENSURE(p[0] == 152 && p[1] == 152 && p[2] == 152 && p[3] == 255);
    }
    nt_image_destroy(&img);
}

static void test_png_reads_grey1_and_grey_alpha16(void)
{
    /* 1-bit grey: 0 -> 0, 1 -> 255 */
    png_byte bits[2][1] = { { 0xA0 }, { 0x50 } }; /* 1010.., 0101.. */
    png_bytep rows1[2] = { bits[0], bits[1] };
    write_raw_png(fs_at("grey1.png"), 4, 2, 1, PNG_COLOR_TYPE_GRAY, PNG_INTERLACE_NONE, rows1, NULL, 0, NULL, 0, NULL);
    nt_image img = { 0 };
    ENSURE_OK(nt_png_read(fs_at("grey1.png"), &img, err), err);
    if (img.pixels) {
        ENSURE(nt_image_row(&img, 0)[0] == 255 && nt_image_row(&img, 0)[4] == 0);
        ENSURE(nt_image_row(&img, 1)[0] == 0 && nt_image_row(&img, 1)[4] == 255);
    }
    nt_image_destroy(&img);

    /* 16-bit grey+alpha, big-endian samples: grey 0x8080 -> 128, alpha 0x4000 -> 64 (scaled) */
    png_byte ga[1][2 * 4] = { { 0x80, 0x80, 0x40, 0x00, 0xff, 0xff, 0xff, 0xff } };
    png_bytep rows2[1] = { ga[0] };
    write_raw_png(fs_at("ga16.png"), 2, 1, 16, PNG_COLOR_TYPE_GRAY_ALPHA, PNG_INTERLACE_NONE, rows2, NULL, 0, NULL, 0,
                  NULL);
    ENSURE_OK(nt_png_read(fs_at("ga16.png"), &img, err), err);
    if (img.pixels) {
        uint8_t *p = img.pixels;
        ENSURE_MSG(p[0] == 128 && p[1] == 128 && p[2] == 128 && p[3] == 64, "%d %d %d %d", p[0], p[1], p[2], p[3]);
        ENSURE(p[4] == 255 && p[7] == 255);
    }
    nt_image_destroy(&img);
}

static void test_png_reads_rgba16(void)
{
    enum { W = 3, H = 2 };
    png_byte data[H][W * 8];
    png_bytep rows[H];
    for (int y = 0; y < H; y++) {
        rows[y] = data[y];
        for (int x = 0; x < W; x++)
            for (int c = 0; c < 4; c++) {
                unsigned v = (unsigned)((x + 1) * (c + 1) * 4000 + y * 100); /* 16-bit sample */
                data[y][x * 8 + c * 2] = (png_byte)(v >> 8);
                data[y][x * 8 + c * 2 + 1] = (png_byte)(v & 0xff);
            }
    }
    write_raw_png(fs_at("rgba16.png"), W, H, 16, PNG_COLOR_TYPE_RGB_ALPHA, PNG_INTERLACE_NONE, rows, NULL, 0, NULL, 0,
                  NULL);
    nt_image img = { 0 };
    ENSURE_OK(nt_png_read(fs_at("rgba16.png"), &img, err), err);
    ENSURE(img.width == W && img.height == H);
    int worst = 0;
    for (int y = 0; y < H && img.pixels; y++)
        for (int x = 0; x < W; x++)
            for (int c = 0; c < 4; c++) {
                double v = (x + 1) * (c + 1) * 4000 + y * 100;
                int expect = (int)(v * 255.0 / 65535.0 + 0.5); /* png_set_scale_16 rounds */
                int d = abs(nt_image_row(&img, y)[4 * x + c] - expect);
                worst = d > worst ? d : worst;
            }
    ENSURE_MSG(worst <= 1, "worst 16->8 bit error %d (tolerance 1: rounding)", worst);
    nt_image_destroy(&img);
}

static void test_png_reads_palette_with_trns(void)
{
    png_color pal[3] = { { 255, 0, 0 }, { 0, 255, 0 }, { 0, 0, 255 } };
    png_byte trans[2] = { 0, 128 };           /* entry 0 transparent, 1 half, 2 opaque (no entry) */
    png_byte data[1][2] = { { 0x12, 0x00 } }; /* 4-bit indices: 1, 2, 0 */
    png_bytep rows[1] = { data[0] };
    write_raw_png(fs_at("pal.png"), 3, 1, 4, PNG_COLOR_TYPE_PALETTE, PNG_INTERLACE_NONE, rows, pal, 3, trans, 2, NULL);
    nt_image img = { 0 };
    ENSURE_OK(nt_png_read(fs_at("pal.png"), &img, err), err);
    if (img.pixels) {
        uint8_t *p = img.pixels;
        ENSURE(p[0] == 0 && p[1] == 255 && p[2] == 0 && p[3] == 128);
        ENSURE(p[4] == 0 && p[5] == 0 && p[6] == 255 && p[7] == 255);
        ENSURE(p[8] == 255 && p[9] == 0 && p[10] == 0 && p[11] == 0);
    }
    nt_image_destroy(&img);
}

static void test_png_reads_interlaced_rgb(void)
{
    enum { W = 19, H = 13 };
    png_byte data[H][W * 3];
    png_bytep rows[H];
    for (int y = 0; y < H; y++) {
        rows[y] = data[y];
        for (int x = 0; x < W; x++) {
            data[y][3 * x] = (png_byte)(x * 13);
            data[y][3 * x + 1] = (png_byte)(y * 19);
            data[y][3 * x + 2] = (png_byte)(x * y);
        }
    }
    write_raw_png(fs_at("adam7.png"), W, H, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_ADAM7, rows, NULL, 0, NULL, 0, NULL);
    nt_image img = { 0 };
    ENSURE_OK(nt_png_read(fs_at("adam7.png"), &img, err), err);
    int bad = 0;
    for (int y = 0; y < H && img.pixels; y++)
        for (int x = 0; x < W; x++) {
            uint8_t *p = nt_image_row(&img, y) + 4 * x;
            bad += p[0] != data[y][3 * x] || p[1] != data[y][3 * x + 1] || p[2] != data[y][3 * x + 2] || p[3] != 255;
        }
    ENSURE_MSG(img.pixels && bad == 0, "%d pixels differ", bad);
    nt_image_destroy(&img);
}

static void test_png_bad_files_are_input_errors(void)
{
    nt_image img = { 0 };
    /* missing */
    ENSURE(nt_png_read(fs_at("missing.png"), &img, err) == NT_ERR_INPUT);
    ENSURE(strstr(err->message, "missing.png") && strstr(err->message, "No such file"));
    ENSURE(img.pixels == NULL);
    /* not a PNG */
    FILE *f = fopen(fs_at("text.png"), "wb");
    fputs("this is not a png file at all\n", f);
    fclose(f);
    ENSURE(nt_png_read(fs_at("text.png"), &img, err) == NT_ERR_INPUT);
    ENSURE(strstr(err->message, "text.png") && strstr(err->message, "not a PNG"));
    /* truncated: the first half of a valid file */
    nt_image a;
    make_pattern(&a, 64, 64);
    ENSURE_OK(nt_png_write(fs_at("full.png"), &a, err), err);
    size_t n = 0;
    unsigned char *bytes = fs_slurp(fs_at("full.png"), &n);
    f = fopen(fs_at("half.png"), "wb");
    fwrite(bytes, 1, n / 2, f);
    fclose(f);
    ENSURE(nt_png_read(fs_at("half.png"), &img, err) == NT_ERR_INPUT);
    ENSURE(strstr(err->message, "half.png") != NULL);
    ENSURE(img.pixels == NULL);
    /* corrupt: flip bytes in the middle of the IDAT (CRC / zlib error) */
    for (size_t i = n / 2; i < n / 2 + 16; i++)
        bytes[i] ^= 0x5a;
    f = fopen(fs_at("corrupt.png"), "wb");
    fwrite(bytes, 1, n, f);
    fclose(f);
    ENSURE(nt_png_read(fs_at("corrupt.png"), &img, err) == NT_ERR_INPUT);
    ENSURE(strstr(err->message, "corrupt.png") != NULL);
    free(bytes);
    nt_image_destroy(&a);
}

static void test_png_unwritable_leaves_nothing(void)
{
    nt_image a;
    make_pattern(&a, 8, 8);
    ENSURE(nt_png_write(fs_at("no/such/dir/x.png"), &a, err) == NT_ERR_INPUT);
    ENSURE(strstr(err->message, "no/such/dir/x.png") && strstr(err->message, "cannot write"));
    ENSURE(!fs_exists(fs_at("no/such/dir/x.png")));
    /* the target is a directory: the rename fails; no temp file stays behind */
    mkdir(fs_at("adir"), 0755);
    ENSURE(nt_png_write(fs_at("adir"), &a, err) == NT_ERR_INPUT);
    ENSURE(fs_count_entries(fs_dir, ".tmp-") == 0);
    nt_image_destroy(&a);
}

int main(void)
{
    if (!fs_tempdir_create("test_png"))
        return 1;
    RUN(test_png_round_trip_identical_pixels);
    RUN(test_png_identical_bytes_and_chunks);
    RUN(test_png_reads_grey8);
    RUN(test_png_reads_grey1_and_grey_alpha16);
    RUN(test_png_reads_rgba16);
    RUN(test_png_reads_palette_with_trns);
    RUN(test_png_reads_interlaced_rgb);
    RUN(test_png_bad_files_are_input_errors);
    RUN(test_png_unwritable_leaves_nothing);
    return fs_tempdir_finish(nt_test_finish());
}
