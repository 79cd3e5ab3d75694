#define _DEFAULT_SOURCE /* M_PI, mkdtemp */
/* nutate — encode-only speed: ms per 1280x720 frame through nt_video_writer (queue copy, encode
 * thread, colour conversion, muxing) for H.264 (medium and veryfast, crf 18), VP9 (crf 32,
 * good/cpu-used 5, row-mt) and GIF, and through nt_png_write for stills. The frames are made
 * beforehand, so only the output module is timed. Prints the median (and min/max) of several
 * runs.
 *
 *   bench_encode [FRAMES=60] [RUNS=3] [WIDTH=1280] [HEIGHT=720] */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "nutate/png.h"
#include "nutate/video.h"
#include "bench_util.h"

/* Something like a rendered frame: a dark vignette background, a lit (Lambert-shaded) sphere
 * moving across, a rotating bright bar (an arrow) and a few stars: smooth gradients, hard edges,
 * mostly still background. */
static void make_frame(nt_image *img, int i, int frames)
{
    int w = img->width, h = img->height;
    double t = (double)i / frames;
    double cx = w * (0.3 + 0.4 * t), cy = h * 0.5, r = h * 0.25;
    double ang = 2 * M_PI * t, ca = cos(ang), sa = sin(ang);
    for (int y = 0; y < h; y++) {
        uint8_t *row = nt_image_row(img, y);
        for (int x = 0; x < w; x++) {
            double dx = (x - w * 0.5) / w, dy = (y - h * 0.5) / h;
            double bg = 30 - 40 * (dx * dx + dy * dy);
            double R = bg * 0.6, G = bg * 0.7, B = bg;
            if (((unsigned)(x * 73856093u) ^ (unsigned)(y * 19349663u)) % 4099u == 0)
                R = G = B = 220; /* stars */
            double sx = (x - cx) / r, sy = (y - cy) / r, d2 = sx * sx + sy * sy;
            if (d2 < 1) {
                double nz = sqrt(1 - d2);
                double lam = fmax(0, -0.5 * sx - 0.5 * sy + 0.707 * nz);
                R = 40 + 200 * lam;
                G = 50 + 170 * lam;
                B = 70 + 120 * lam;
            }
            double ux = x - w * 0.5, uy = y - h * 0.5;
            double along = ux * ca + uy * sa, across = -ux * sa + uy * ca;
            if (along > 0 && along < h * 0.45 && fabs(across) < 4) {
                R = 250;
                G = 200;
                B = 40;
            }
            uint8_t *p = row + 4 * x;
            p[0] = (uint8_t)fmin(255, fmax(0, R));
            p[1] = (uint8_t)fmin(255, fmax(0, G));
            p[2] = (uint8_t)fmin(255, fmax(0, B));
            p[3] = 255;
        }
    }
}

static double file_mib(const char *path)
{
    struct stat st;
    return stat(path, &st) == 0 ? (double)st.st_size / (1024.0 * 1024.0) : 0;
}

static double run_video(const char *path, const char *preset, nt_image *frames, int n, int fps)
{
    nt_video_def def = nt_video_def_default();
    def.path = path;
    def.width = frames[0].width;
    def.height = frames[0].height;
    def.fps = fps;
    def.preset = preset;
    nt_error err;
    nt_video_writer *w = NULL;
    double t0 = nt_bench_now();
    if (nt_video_writer_create(&def, &w, &err) != NT_OK) {
        fprintf(stderr, "%s\n", err.message);
        exit(3);
    }
    for (int i = 0; i < n; i++)
        if (nt_video_writer_add(w, &frames[i], &err) != NT_OK) {
            fprintf(stderr, "%s\n", err.message);
            exit(3);
        }
    if (nt_video_writer_finish(w, &err) != NT_OK) {
        fprintf(stderr, "%s\n", err.message);
        exit(3);
    }
    double t = nt_bench_now() - t0;
    nt_video_writer_destroy(w);
    return t;
}

static void report(const char *name, double *runs, int nruns, int frames, double mib)
{
    qsort(runs, (size_t)nruns, sizeof *runs, nt_bench_cmp_double);
    printf("%-26s median %7.2f ms/frame  (min %7.2f, max %7.2f; %d runs x %d frames)  %.2f MiB\n", name,
           1e3 * runs[nruns / 2] / frames, 1e3 * runs[0] / frames, 1e3 * runs[nruns - 1] / frames, nruns, frames, mib);
    fflush(stdout);
}

int main(int argc, char **argv)
{
    int frames = argc > 1 ? atoi(argv[1]) : 60;
    int nruns = argc > 2 ? atoi(argv[2]) : 3;
    int w = argc > 3 ? atoi(argv[3]) : 1280;
    int h = argc > 4 ? atoi(argv[4]) : 720;
    if (frames < 1 || nruns < 1 || nruns > 64 || w < 16 || h < 16) {
        fprintf(stderr, "usage: bench_encode [FRAMES] [RUNS] [WIDTH] [HEIGHT]\n");
        return 2;
    }
    char dir[] = "/tmp/nutate_bench_XXXXXX";
    if (!mkdtemp(dir))
        return 3;
    nt_error err;
    nt_image *imgs = calloc((size_t)frames, sizeof *imgs);
    for (int i = 0; i < frames; i++) {
        if (nt_image_create(&imgs[i], w, h, &err) != NT_OK) {
            fprintf(stderr, "%s\n", err.message);
            return 3;
        }
        make_frame(&imgs[i], i, frames);
    }
    printf("encode-only, %dx%d, %d frames at 30 fps\n", w, h, frames);

    struct {
        const char *name, *file, *preset;
    } cases[] = {
        { "h264 medium crf 18", "b.mp4", "medium" },
        { "h264 veryfast crf 18", "b.mp4", "veryfast" },
        { "vp9 crf 32 good/cpu5", "b.webm", NULL },
        { "gif 6x7x6 ordered", "b.gif", NULL },
    };
    double runs[64];
    char path[512];
    for (size_t c = 0; c < sizeof cases / sizeof cases[0]; c++) {
        snprintf(path, sizeof path, "%s/%s", dir, cases[c].file);
        for (int r = 0; r < nruns; r++)
            runs[r] = run_video(path, cases[c].preset, imgs, frames, 30);
        report(cases[c].name, runs, nruns, frames, file_mib(path));
        remove(path);
    }

    /* PNG stills: every frame written once per run */
    snprintf(path, sizeof path, "%s/still.png", dir);
    for (int r = 0; r < nruns; r++) {
        double t0 = nt_bench_now();
        for (int i = 0; i < frames; i++)
            if (nt_png_write(path, &imgs[i], &err) != NT_OK) {
                fprintf(stderr, "%s\n", err.message);
                return 3;
            }
        runs[r] = nt_bench_now() - t0;
    }
    report("png write (level 3, sub)", runs, nruns, frames, file_mib(path));
    remove(path);
    remove(dir);
    for (int i = 0; i < frames; i++)
        nt_image_destroy(&imgs[i]);
    free(imgs);
    return 0;
}
