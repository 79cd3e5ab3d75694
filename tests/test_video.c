#define _DEFAULT_SOURCE /* M_PI, usleep, mkdtemp */
/* nutate — video writing, checked by the real tools: ffprobe reads back codec, pixel format,
 * size, frame count, frame rate, duration and colour tags; the file's own atoms show moov ahead
 * of mdat; our reader decodes the frames back and they must match the source within a PSNR
 * bound per codec. Failures (bad path, bad pattern, destroy without finish, an error on the
 * encode thread) must leave nothing at the path. */
#include <dirent.h>
#include <math.h>
#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "fs_fixture.h"
#include "nt_test.h"
#include "nutate/png.h"
#include "nutate/video.h"
#include "nutate/video_reader.h"

static nt_error g_err;
static nt_error *err = &g_err;

enum { FRAMES = 30, FPS = 30 };

/* Frame i of a smooth moving gradient (what rendered shading looks like to an encoder). */
static void make_frame(nt_image *img, int i)
{
    for (int y = 0; y < img->height; y++)
        for (int x = 0; x < img->width; x++) {
            uint8_t *p = nt_image_row(img, y) + 4 * x;
            double u = (double)x / img->width, v = (double)y / img->height, t = (double)i / FRAMES;
            p[0] = (uint8_t)lround(128 + 90 * sin(2 * M_PI * (u + t)));
            p[1] = (uint8_t)lround(40 + 170 * v);
            p[2] = (uint8_t)lround(128 + 80 * cos(2 * M_PI * (v - t)));
            p[3] = 255;
        }
}

/* PSNR (dB) over R, G, B of the top-left w x h of `got` against `ref`; INFINITY when equal. */
static double psnr(const nt_image *ref, const nt_image *got)
{
    double se = 0;
    long n = 0;
    for (int y = 0; y < ref->height; y++)
        for (int x = 0; x < ref->width; x++)
            for (int c = 0; c < 3; c++) {
                double d = (double)nt_image_row(ref, y)[4 * x + c] - nt_image_row(got, y)[4 * x + c];
                se += d * d;
                n++;
            }
    return se == 0 ? INFINITY : 10 * log10(255.0 * 255.0 / (se / (double)n));
}

static nt_result write_video(const char *path, int w, int h, int frames)
{
    nt_video_def def = nt_video_def_default();
    def.path = path;
    def.width = w;
    def.height = h;
    def.fps = FPS;
    def.queue_frames = 3;
    nt_video_writer *vw = NULL;
    nt_result r = nt_video_writer_create(&def, &vw, err);
    if (r != NT_OK)
        return r;
    nt_image img;
    nt_image_create(&img, w, h, err);
    for (int i = 0; i < frames && r == NT_OK; i++) {
        make_frame(&img, i);
        r = nt_video_writer_add(vw, &img, err);
    }
    if (r == NT_OK)
        r = nt_video_writer_finish(vw, err);
    nt_video_writer_destroy(vw);
    nt_image_destroy(&img);
    return r;
}

typedef struct probe {
    char codec[32], pix_fmt[32], rate[32], color_space[32], color_range[32], primaries[32], transfer[32];
    int width, height;
    long nb_frames, nb_read_frames;
    double duration;
} probe;

static bool run_ffprobe(const char *path, probe *p)
{
    memset(p, 0, sizeof *p);
    p->nb_frames = -1;
    char cmd[1024];
    snprintf(cmd, sizeof cmd,
             "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
             "stream=codec_name,pix_fmt,width,height,nb_frames,nb_read_frames,r_frame_rate,color_space,"
             "color_range,color_primaries,color_transfer -show_entries format=duration "
             "-of default=noprint_wrappers=1 '%s'",
             path);
    FILE *f = popen(cmd, "r");
    if (!f)
        return false;
    char line[256];
    while (fgets(line, sizeof line, f)) {
        line[strcspn(line, "\r\n")] = '\0';
        char *eq = strchr(line, '=');
        if (!eq)
            continue;
        *eq = '\0';
        const char *k = line, *v = eq + 1;
#define STR(name, field)                                                                                               \
    if (!strcmp(k, name))                                                                                              \
    snprintf(p->field, sizeof p->field, "%s", v)
        STR("codec_name", codec);
        STR("pix_fmt", pix_fmt);
        STR("r_frame_rate", rate);
        STR("color_space", color_space);
        STR("color_range", color_range);
        STR("color_primaries", primaries);
        STR("color_transfer", transfer);
#undef STR
        if (!strcmp(k, "width"))
            p->width = atoi(v);
        if (!strcmp(k, "height"))
            p->height = atoi(v);
        if (!strcmp(k, "nb_frames") && strcmp(v, "N/A"))
            p->nb_frames = atol(v);
        if (!strcmp(k, "nb_read_frames"))
            p->nb_read_frames = atol(v);
        if (!strcmp(k, "duration"))
            p->duration = atof(v);
    }
    return pclose(f) == 0;
}

/* Top-level MP4 atoms in order: index of "moov" and of "mdat" (-1 when absent). */
static void mp4_atoms(const char *path, int *moov, int *mdat)
{
    *moov = *mdat = -1;
    FILE *f = fopen(path, "rb");
    if (!f)
        return;
    unsigned char h[16];
    for (int i = 0; fread(h, 1, 8, f) == 8; i++) {
        uint64_t size = (uint64_t)h[0] << 24 | (uint64_t)h[1] << 16 | (uint64_t)h[2] << 8 | h[3];
        uint64_t header = 8;
        if (size == 1) {
            if (fread(h + 8, 1, 8, f) != 8)
                break;
            size = 0;
            for (int b = 0; b < 8; b++)
                size = size << 8 | h[8 + b];
            header = 16;
        }
        if (!memcmp(h + 4, "moov", 4))
            *moov = i;
        if (!memcmp(h + 4, "mdat", 4))
            *mdat = i;
        if (size == 0 || size < header)
            break;
        if (fseek(f, (long)(size - header), SEEK_CUR) != 0)
            break;
    }
    fclose(f);
}

/* Decodes the whole file back; returns the frame count and the worst per-frame PSNR against
 * the source frames (frame i of make_frame, over the requested w x h). */
static long decode_back(const char *path, int w, int h, double *worst_psnr, nt_video_info *info)
{
    nt_video_reader *r = NULL;
    *worst_psnr = INFINITY;
    if (nt_video_reader_open(path, &r, err) != NT_OK)
        return -1;
    *info = *nt_video_reader_info(r);
    nt_image got = { 0 }, ref;
    nt_image_create(&ref, w, h, err);
    long n = 0;
    for (;;) {
        bool eof = false;
        if (nt_video_reader_next(r, &got, &eof, err) != NT_OK) {
            n = -2;
            break;
        }
        if (eof)
            break;
        if (got.width >= w && got.height >= h) {
            make_frame(&ref, (int)n);
            double p = psnr(&ref, &got);
            if (p < *worst_psnr)
                *worst_psnr = p;
        } else {
            *worst_psnr = 0;
        }
        n++;
    }
    nt_image_destroy(&got);
    nt_image_destroy(&ref);
    nt_video_reader_destroy(r);
    return n;
}

static void check_video(const char *name, int w, int h, const char *codec, const char *pix_fmt, int ew, int eh,
                        double min_psnr)
{
    const char *path = fs_at(name);
    ENSURE_OK(write_video(path, w, h, FRAMES), err);
    ENSURE_MSG(fs_exists(path), "%s", path);
    ENSURE(fs_count_entries(fs_dir, ".tmp-") == 0);
    probe p;
    ENSURE_MSG(run_ffprobe(path, &p), "ffprobe failed on %s", path);
    ENSURE_MSG(!strcmp(p.codec, codec), "%s: codec %s, expected %s", name, p.codec, codec);
    if (pix_fmt)
        ENSURE_MSG(!strcmp(p.pix_fmt, pix_fmt), "%s: pix_fmt %s", name, p.pix_fmt);
    ENSURE_MSG(p.width == ew && p.height == eh, "%s: %dx%d, expected %dx%d", name, p.width, p.height, ew, eh);
    ENSURE_MSG(p.nb_read_frames == FRAMES, "%s: %ld frames decoded", name, p.nb_read_frames);
    if (p.nb_frames >= 0)
        ENSURE_MSG(p.nb_frames == FRAMES, "%s: nb_frames %ld", name, p.nb_frames);
    /* 30 frames at 30 fps: 1 s, within one frame (containers round to their own time base;
     * GIF's is 1/100 s) */
    ENSURE_NEAR(p.duration, 1.0, 1.0 / FPS);
    if (strcmp(codec, "gif") != 0) {
        ENSURE_MSG(!strcmp(p.rate, "30/1"), "%s: r_frame_rate %s", name, p.rate);
        ENSURE_MSG(!strcmp(p.color_space, "bt709") && !strcmp(p.primaries, "bt709") && !strcmp(p.transfer, "bt709") &&
                       !strcmp(p.color_range, "tv"),
                   "%s: colour tags %s/%s/%s/%s", name, p.color_space, p.primaries, p.transfer, p.color_range);
    }
    double worst = 0;
    nt_video_info info;
    long n = decode_back(path, w, h, &worst, &info);
    ENSURE_MSG(n == FRAMES, "%s: reader decoded %ld frames", name, n);
    ENSURE_MSG(worst > min_psnr, "%s: worst frame PSNR %.2f dB <= %.1f dB", name, worst, min_psnr);
    ENSURE_MSG(info.width == ew && info.height == eh, "%s: reader info %dx%d", name, info.width, info.height);
    /* GIF delays are whole centiseconds (3, 3, 4, ...): its mean rate is 29.75-30.3 fps */
    double fps = info.fps_den > 0 ? (double)info.fps_num / info.fps_den : 0;
    ENSURE_NEAR(fps, FPS, strcmp(codec, "gif") ? 0.0 : 0.5);
    ENSURE_MSG(!strcmp(info.codec, codec), "%s: reader codec %s", name, info.codec);
    printf("     %s: %dx%d, %ld frames, %.3f s, worst PSNR %.1f dB\n", name, p.width, p.height, p.nb_read_frames,
           p.duration, worst);
}

/* H.264 at crf 18: > 30 dB is the brief's bar (visually lossless is ~40+ on smooth content). */
static void test_mp4_h264_even_and_odd(void)
{
    check_video("even.mp4", 64, 48, "h264", "yuv420p", 64, 48, 30.0);
    check_video("odd.mp4", 65, 47, "h264", "yuv420p", 66, 48, 30.0); /* padded to even */
    int moov, mdat;
    mp4_atoms(fs_at("even.mp4"), &moov, &mdat);
    ENSURE_MSG(moov >= 0 && mdat >= 0 && moov < mdat, "moov atom #%d, mdat atom #%d (faststart)", moov, mdat);
}

/* VP9 at crf 32 (a smaller file, softer): 30 dB still holds on smooth content. */
static void test_webm_vp9_even_and_odd(void)
{
    check_video("even.webm", 64, 48, "vp9", "yuv420p", 64, 48, 30.0);
    check_video("odd.webm", 65, 47, "vp9", "yuv420p", 65, 47, 30.0); /* VP9 codes odd sizes */
}

/* GIF: a 6x7x6 cube with ordered dither, its levels fine in the darks and up to 77 apart in
 * the brights (src/output/gif_palette.c): on this mid-to-bright gradient 20.3 dB (22.4 dB
 * with even steps; the dark frames of the animation gain 3 to 5 dB, tests/test_gif_palette.c). */
static void test_gif_even_and_odd(void)
{
    check_video("even.gif", 64, 48, "gif", NULL, 64, 48, 19.5);
    check_video("odd.gif", 65, 47, "gif", NULL, 65, 47, 19.5);
}

/* Dithering must not shift the mean colour: averaged over a frame, within 2 levels of the source. */
static void test_gif_mean_colour(void)
{
    nt_video_reader *r = NULL;
    ENSURE_OK(nt_video_reader_open(fs_at("even.gif"), &r, err), err);
    if (!r)
        return;
    nt_image got = { 0 }, ref;
    nt_image_create(&ref, 64, 48, err);
    make_frame(&ref, 0);
    bool eof = true;
    ENSURE_OK(nt_video_reader_next(r, &got, &eof, err), err);
    ENSURE(!eof && got.width == 64);
    for (int c = 0; c < 3 && !eof; c++) {
        double a = 0, b = 0;
        for (int y = 0; y < 48; y++)
            for (int x = 0; x < 64; x++) {
                a += nt_image_row(&ref, y)[4 * x + c];
                b += nt_image_row(&got, y)[4 * x + c];
            }
        ENSURE_NEAR(b / (64 * 48), a / (64 * 48), 2.0);
    }
    nt_image_destroy(&got);
    nt_image_destroy(&ref);
    nt_video_reader_destroy(r);
}

static void test_png_sequence(void)
{
    ENSURE_OK(write_video(fs_at("seq_%03d.png"), 65, 47, FRAMES), err);
    ENSURE(fs_exists(fs_at("seq_000.png")) && fs_exists(fs_at("seq_029.png")) && !fs_exists(fs_at("seq_030.png")));
    ENSURE(fs_count_entries(fs_dir, "seq_") == FRAMES);
    nt_image got = { 0 }, ref;
    nt_image_create(&ref, 65, 47, err);
    make_frame(&ref, 17);
    ENSURE_OK(nt_png_read(fs_at("seq_017.png"), &got, err), err);
    ENSURE(got.pixels && isinf(psnr(&ref, &got))); /* lossless */
    nt_image_destroy(&got);
    nt_image_destroy(&ref);
    /* the reader opens a numbered sequence too (image2 demuxer) */
    double worst;
    nt_video_info info;
    ENSURE(decode_back(fs_at("seq_%03d.png"), 65, 47, &worst, &info) == FRAMES && isinf(worst));
}

static void test_format_from_path(void)
{
    ENSURE(nt_video_format_from_path("a/b.mp4") == NT_VIDEO_MP4);
    ENSURE(nt_video_format_from_path("B.MP4") == NT_VIDEO_MP4);
    ENSURE(nt_video_format_from_path("x.WebM") == NT_VIDEO_WEBM);
    ENSURE(nt_video_format_from_path("x.gif") == NT_VIDEO_GIF);
    ENSURE(nt_video_format_from_path("f%d.png") == NT_VIDEO_PNG_SEQUENCE);
    ENSURE(nt_video_format_from_path("out/f_%05d.png") == NT_VIDEO_PNG_SEQUENCE);
    ENSURE(nt_video_format_from_path("100%%_%d.png") == NT_VIDEO_PNG_SEQUENCE);
    ENSURE(nt_video_format_from_path("f%d%d.png") == NT_VIDEO_AUTO);
    ENSURE(nt_video_format_from_path("f%s.png") == NT_VIDEO_AUTO);
    ENSURE(nt_video_format_from_path("f%5d.png") == NT_VIDEO_AUTO);
    ENSURE(nt_video_format_from_path("f.png") == NT_VIDEO_AUTO);
    ENSURE(nt_video_format_from_path("x.mp4.d/movie") == NT_VIDEO_AUTO);
    ENSURE(nt_video_format_from_path("noext") == NT_VIDEO_AUTO);
}

static void test_bad_outputs_are_input_errors(void)
{
    ENSURE(write_video(fs_at("no/such/dir/x.mp4"), 64, 48, 2) == NT_ERR_INPUT);
    ENSURE(strstr(err->message, "no/such/dir/x.mp4") != NULL);
    ENSURE(write_video(fs_at("no/such/dir/x.webm"), 64, 48, 2) == NT_ERR_INPUT);
    ENSURE(write_video(fs_at("no/such/dir/x.gif"), 64, 48, 2) == NT_ERR_INPUT);
    ENSURE(write_video(fs_at("no/such/dir/f%d.png"), 64, 48, 2) == NT_ERR_INPUT);
    ENSURE(write_video(fs_at("f%d%d.png"), 64, 48, 2) == NT_ERR_INPUT);
    ENSURE(write_video(fs_at("movie.avi"), 64, 48, 2) == NT_ERR_INPUT);
    ENSURE(strstr(err->message, "unknown output format") != NULL);
    ENSURE(fs_count_entries(fs_dir, "movie") == 0 && fs_count_entries(fs_dir, ".tmp-") == 0);
    nt_video_def def = nt_video_def_default();
    def.path = fs_at("preset.mp4");
    def.preset = "warpspeed";
    nt_video_writer *vw = NULL;
    ENSURE(nt_video_writer_create(&def, &vw, err) == NT_ERR_INPUT && vw == NULL);
    ENSURE(strstr(err->message, "warpspeed") != NULL);
    def.preset = NULL;
    def.width = 0;
    ENSURE(nt_video_writer_create(&def, &vw, err) == NT_ERR_INPUT && vw == NULL);
    def.width = 64;
    def.fps = 0;
    ENSURE(nt_video_writer_create(&def, &vw, err) == NT_ERR_INPUT && vw == NULL);
    def.fps = 30;
    def.crf = 52;
    ENSURE(nt_video_writer_create(&def, &vw, err) == NT_ERR_INPUT && vw == NULL);
    ENSURE(fs_count_entries(fs_dir, "preset") == 0 && fs_count_entries(fs_dir, ".tmp-") == 0);
}

static void test_destroy_without_finish_leaves_nothing(void)
{
    const char *names[] = { "abandoned.mp4", "abandoned.webm", "abandoned.gif", "abandoned_%d.png" };
    for (int k = 0; k < 4; k++) {
        nt_video_def def = nt_video_def_default();
        def.path = fs_at(names[k]);
        def.width = 32;
        def.height = 32;
        def.queue_frames = 2;
        nt_video_writer *vw = NULL;
        ENSURE_OK(nt_video_writer_create(&def, &vw, err), err);
        nt_image img;
        nt_image_create(&img, 32, 32, err);
        for (int i = 0; i < 6 && vw; i++) {
            make_frame(&img, i);
            ENSURE_OK(nt_video_writer_add(vw, &img, err), err);
        }
        nt_video_writer_destroy(vw);
        nt_image_destroy(&img);
    }
    ENSURE_MSG(fs_count_entries(fs_dir, "abandoned") == 0, "%d files left", fs_count_entries(fs_dir, "abandoned"));
    ENSURE(fs_count_entries(fs_dir, ".tmp-") == 0);
}

/* The temporary directory a PNG sequence is written into (".f%02d.png.tmp-XXXXXX" beside the
 * pattern), into buf; false when there is none. */
static bool find_seq_tmpdir(const char *dir, char *buf, size_t size)
{
    DIR *d = opendir(dir);
    struct dirent *e;
    bool found = false;
    while (d && !found && (e = readdir(d)) != NULL)
        if (strstr(e->d_name, ".tmp-") && e->d_name[0] == '.') {
            snprintf(buf, size, "%s/%s", dir, e->d_name);
            found = true;
        }
    if (d)
        closedir(d);
    return found;
}

/* An error on the encode thread (the sequence's temporary directory vanishes after create) is
 * reported by a later add or by finish, and what was written is removed: the pattern's
 * directory holds nothing afterwards. */
static void test_thread_error_is_reported_and_cleaned(void)
{
    mkdir(fs_at("vanish"), 0755);
    nt_video_def def = nt_video_def_default();
    def.path = fs_at("vanish/f%02d.png");
    def.width = 16;
    def.height = 16;
    def.queue_frames = 2;
    nt_video_writer *vw = NULL;
    ENSURE_OK(nt_video_writer_create(&def, &vw, err), err);
    if (!vw)
        return;
    nt_image img;
    nt_image_create(&img, 16, 16, err);
    ENSURE_OK(nt_video_writer_add(vw, &img, err), err);
    /* wait (bounded) for the first frame to land, then pull the directory from under it */
    char tmpdir[2048] = "", first[2100];
    ENSURE(find_seq_tmpdir(fs_at("vanish"), tmpdir, sizeof tmpdir));
    snprintf(first, sizeof first, "%s/f00.png", tmpdir);
    for (int i = 0; i < 500 && !fs_exists(first); i++)
        usleep(2000);
    remove(first);
    ENSURE(rmdir(tmpdir) == 0);
    nt_result r = NT_OK;
    for (int i = 0; i < 10 && r == NT_OK; i++)
        r = nt_video_writer_add(vw, &img, err);
    if (r == NT_OK)
        r = nt_video_writer_finish(vw, err);
    ENSURE_MSG(r == NT_ERR_INPUT || r == NT_ERR_IO, "result %d", (int)r);
    ENSURE_MSG(strstr(err->message, "vanish/f") != NULL, "%s", err->message);
    nt_video_writer_destroy(vw);
    nt_image_destroy(&img);
    ENSURE(rmdir(fs_at("vanish")) == 0); /* empty: no frame, no temporary, no lock left */
}

/* Colours survive a third-party decoder: ffmpeg reads the stream's BT.709 / limited-range tags
 * and converts back to RGB. Flat patches of saturated colour are where a BT.601/709 mix-up
 * shows most (encoding with BT.601 instead comes back 28 levels off here, measured), so +-4 levels
 * (yuv420p rounding, the encoder's error on a flat patch) separates right from wrong. */
static void test_mp4_colours_survive_ffmpeg(void)
{
    static const uint8_t colours[4][3] = { { 200, 30, 30 }, { 30, 200, 30 }, { 30, 30, 200 }, { 220, 200, 60 } };
    enum { W = 64, H = 64 };
    nt_video_def def = nt_video_def_default();
    def.path = fs_at("colours.mp4");
    def.width = W;
    def.height = H;
    nt_video_writer *vw = NULL;
    ENSURE_OK(nt_video_writer_create(&def, &vw, err), err);
    if (!vw)
        return;
    nt_image img;
    nt_image_create(&img, W, H, err);
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++) {
            uint8_t *p = nt_image_row(&img, y) + 4 * x;
            const uint8_t *c = colours[(y >= H / 2) * 2 + (x >= W / 2)];
            p[0] = c[0], p[1] = c[1], p[2] = c[2], p[3] = 255;
        }
    for (int i = 0; i < 5; i++)
        ENSURE_OK(nt_video_writer_add(vw, &img, err), err);
    ENSURE_OK(nt_video_writer_finish(vw, err), err);
    nt_video_writer_destroy(vw);
    char cmd[1024];
    snprintf(cmd, sizeof cmd, "ffmpeg -v error -i '%s' -frames:v 1 -f rawvideo -pix_fmt rgb24 -", fs_at("colours.mp4"));
    FILE *f = popen(cmd, "r");
    static uint8_t rgb[W * H * 3];
    size_t got = f ? fread(rgb, 1, sizeof rgb, f) : 0;
    if (f)
        pclose(f);
    ENSURE_MSG(got == sizeof rgb, "ffmpeg gave %zu bytes", got);
    int worst = 0;
    for (int q = 0; q < 4 && got == sizeof rgb; q++) {
        int x = (q & 1) ? 3 * W / 4 : W / 4, y = (q & 2) ? 3 * H / 4 : H / 4; /* patch centres */
        for (int c = 0; c < 3; c++) {
            int d = abs(rgb[(y * W + x) * 3 + c] - colours[q][c]);
            worst = d > worst ? d : worst;
        }
    }
    ENSURE_MSG(worst <= 4, "worst channel error %d levels after ffmpeg's decode", worst);
    nt_image_destroy(&img);
}

static void test_reader_rejects_non_video(void)
{
    nt_video_reader *r = NULL;
    ENSURE(nt_video_reader_open(fs_at("missing.mp4"), &r, err) == NT_ERR_INPUT && r == NULL);
    ENSURE(strstr(err->message, "missing.mp4") != NULL);
    FILE *f = fopen(fs_at("junk.mp4"), "wb");
    for (int i = 0; i < 4096; i++)
        fputc((i * 7919) & 0xff, f);
    fclose(f);
    ENSURE(nt_video_reader_open(fs_at("junk.mp4"), &r, err) == NT_ERR_INPUT && r == NULL);
    nt_video_reader_destroy(NULL);
    nt_video_writer_destroy(NULL);
}

int main(void)
{
    if (!fs_tempdir_create("test_video"))
        return 1;
    RUN(test_format_from_path);
    RUN(test_mp4_h264_even_and_odd);
    RUN(test_webm_vp9_even_and_odd);
    RUN(test_gif_even_and_odd);
    RUN(test_gif_mean_colour);
    RUN(test_png_sequence);
    RUN(test_bad_outputs_are_input_errors);
    RUN(test_destroy_without_finish_leaves_nothing);
    RUN(test_thread_error_is_reported_and_cleaned);
    RUN(test_mp4_colours_survive_ffmpeg);
    RUN(test_reader_rejects_non_video);
    return fs_tempdir_finish(nt_test_finish());
}
