/* nutate render --framemd5: the library's checksum writer (src/output/framemd5.c) against
 * FFmpeg's own framemd5 muxer on the same pixels. */
#define _POSIX_C_SOURCE 200809L
#include <stdio.h>
#include <string.h>
#include <unistd.h>

#include "nutate/framemd5.h"
#include "nt_test.h"
#include "nutate/png.h"

static nt_image pattern(int w, int h, int seed)
{
    nt_image img;
    nt_error e;
    if (nt_image_create(&img, w, h, &e) != NT_OK)
        abort();
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++) {
            uint8_t *p = nt_image_row(&img, y) + 4 * x;
            p[0] = (uint8_t)(x * 7 + seed), p[1] = (uint8_t)(y * 13), p[2] = (uint8_t)(x ^ y), p[3] = 255;
        }
    return img;
}

/* MD5("") and the MD5 of a known 1x1 RGBA pixel, from Python's hashlib:
 * hashlib.md5(bytes([1, 2, 3, 4])).hexdigest(). */
static void test_hash_known_values(void)
{
    nt_image img;
    nt_error e;
    ENSURE(nt_image_create(&img, 1, 1, &e) == NT_OK);
    uint8_t *p = img.pixels;
    p[0] = 1, p[1] = 2, p[2] = 3, p[3] = 4;
    char hex[33];
    nt_framemd5_hash(&img, hex);
    ENSURE_MSG(strcmp(hex, "08d6c05a21512a79a1dfeb9d2a8f262f") == 0, "%s", hex);
    nt_image_destroy(&img);
}

/* The padding bytes of a strided image are not hashed. */
static void test_hash_ignores_stride_padding(void)
{
    nt_image a = pattern(5, 3, 0), b = a;
    uint8_t buf[3 * 32];
    memset(buf, 0xAB, sizeof buf);
    b.stride = 32;
    b.pixels = buf;
    for (int y = 0; y < 3; y++)
        memcpy(buf + 32 * y, nt_image_row(&a, y), 20);
    char h1[33], h2[33];
    nt_framemd5_hash(&a, h1);
    nt_framemd5_hash(&b, h2);
    ENSURE(strcmp(h1, h2) == 0);
    nt_image_destroy(&a);
}

/* Three frames written by nt_framemd5 have the hashes ffmpeg's framemd5 muxer computes from the
 * same pixels decoded from PNG as rgba, and the file has one line a frame after the header. */
static void test_matches_ffmpeg_framemd5(void)
{
    char dir[] = "/tmp/nt_framemd5_XXXXXX";
    ENSURE(mkdtemp(dir) != NULL);
    char path[256], png[256], cmd[1024];
    snprintf(path, sizeof path, "%s/frames.md5", dir);
    nt_framemd5 *f = NULL;
    nt_error e_ = { 0 }, *e = &e_;
    ENSURE_OK(nt_framemd5_open(path, 30, 1, &f, e), e);
    if (!f)
        return;
    char ours[3][33];
    for (int i = 0; i < 3; i++) {
        nt_image img = pattern(64, 36, 40 * i);
        snprintf(png, sizeof png, "%s/f%d.png", dir, i);
        ENSURE_OK(nt_png_write(png, &img, e), e);
        ENSURE_OK(nt_framemd5_add(f, &img, e), e);
        nt_framemd5_hash(&img, ours[i]);
        nt_image_destroy(&img);
    }
    ENSURE(access(path, F_OK) != 0); /* not in place before close */
    ENSURE_OK(nt_framemd5_close(f, e), e);

    FILE *fp = fopen(path, "r");
    ENSURE(fp != NULL);
    char line[256];
    int frames = 0, headers = 0;
    while (fp && fgets(line, sizeof line, fp)) {
        if (line[0] == '#') {
            headers++;
            continue;
        }
        ENSURE_MSG(frames < 3 && strstr(line, ours[frames]) && strstr(line, "   9216, "), "%s", line);
        frames++;
    }
    if (fp)
        fclose(fp);
    ENSURE(frames == 3 && headers == 9);

    snprintf(cmd, sizeof cmd, "ffmpeg -loglevel error -framerate 30 -i %s/f%%d.png -pix_fmt rgba -f framemd5 - 2>&1",
             dir);
    FILE *ff = popen(cmd, "r");
    ENSURE(ff != NULL);
    int matched = 0;
    while (ff && fgets(line, sizeof line, ff))
        if (line[0] != '#' && matched < 3 && strstr(line, ours[matched]))
            matched++;
    if (ff)
        pclose(ff);
    ENSURE_MSG(matched == 3, "ffmpeg's framemd5 matched %d of 3 frames", matched);

    snprintf(cmd, sizeof cmd, "rm -rf %s", dir);
    ENSURE(system(cmd) == 0);
}

/* abort leaves nothing; a frame of another size is refused. */
static void test_abort_and_size_change(void)
{
    char path[] = "/tmp/nt_framemd5_abort.md5";
    nt_framemd5 *f = NULL;
    nt_error e_ = { 0 }, *e = &e_;
    ENSURE_OK(nt_framemd5_open(path, 25, 1, &f, e), e);
    nt_image a = pattern(8, 8, 0), b = pattern(8, 9, 0);
    ENSURE_OK(nt_framemd5_add(f, &a, e), e);
    ENSURE(nt_framemd5_add(f, &b, e) == NT_ERR_INPUT);
    nt_framemd5_abort(f);
    ENSURE(access(path, F_OK) != 0);
    nt_framemd5_abort(NULL);
    ENSURE(nt_framemd5_open("/nonexistent-dir/x.md5", 25, 1, &f, e) == NT_ERR_INPUT && f == NULL);
    nt_image_destroy(&a);
    nt_image_destroy(&b);
}

int main(void)
{
    RUN(test_hash_known_values);
    RUN(test_hash_ignores_stride_padding);
    RUN(test_matches_ffmpeg_framemd5);
    RUN(test_abort_and_size_change);
    return nt_test_finish();
}
