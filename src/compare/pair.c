/* nutate — one pair of a compare set against its baselines: decode, measure, judge, and write
 * the difference image and the report's images.
 *
 * Every baseline is measured; the pair passes with the first one within every threshold, and
 * otherwise reports the closest (lowest MSE, videos: the worst frame's), so the report shows the
 * platform variant the actual file came nearest to. A baseline that cannot be compared at all
 * (unreadable, another size) loses to any that can; with none comparable, the first one's
 * problem is the pair's. */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "compare_internal.h"
#include "nutate/png.h"

/* The first 8 bytes are the PNG signature. 1 PNG, 0 not, -1 cannot be opened (errno). */
static int png_kind(const char *path)
{
    static const unsigned char sig[8] = { 0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n' };
    FILE *f = fopen(path, "rb");
    if (!f)
        return -1;
    unsigned char buf[8];
    size_t n = fread(buf, 1, 8, f);
    fclose(f);
    return n == 8 && memcmp(buf, sig, 8) == 0;
}

/* The outcome of one baseline. */
typedef struct candidate {
    nt_compare_status status;
    nt_compare_metrics metrics;
    nt_compare_video_metrics video;
    nt_compare_verdict verdict;
    double *frame_psnr, *frame_ssim;
    nt_image expected, actual; /* images: the baseline (actual borrowed); videos: worst frames */
    char message[NT_ERROR_MESSAGE_MAX];
} candidate;

static void candidate_free(candidate *c, const nt_image *shared_actual)
{
    free(c->frame_psnr);
    free(c->frame_ssim);
    nt_image_destroy(&c->expected);
    if (c->actual.pixels != shared_actual->pixels)
        nt_image_destroy(&c->actual);
    memset(c, 0, sizeof *c);
}

static void set_message(candidate *c, nt_compare_status s, const char *fmt, const char *a, const char *b)
{
    c->status = s;
    snprintf(c->message, sizeof c->message, fmt, a, b);
}

/* Measures one image baseline against the decoded actual image. */
static nt_result measure_image(const nt_compare_set *set, const char *baseline, const char *actual_path,
                               const nt_image *actual, candidate *c, nt_error *err)
{
    nt_error e = { 0 };
    if (nt_png_read_limit(baseline, set->def.max_pixels, &c->expected, &e) != NT_OK) {
        c->status = NT_PAIR_UNREADABLE;
        snprintf(c->message, sizeof c->message, "%s", e.message);
        return NT_OK;
    }
    c->actual = *actual; /* borrowed */
    if (c->expected.width != actual->width || c->expected.height != actual->height) {
        c->status = NT_PAIR_MISMATCH;
        snprintf(c->message, sizeof c->message, "different sizes: %s is %dx%d, %s is %dx%d", baseline,
                 c->expected.width, c->expected.height, actual_path, actual->width, actual->height);
        return NT_OK;
    }
    nt_result r = nt_compare_images(&c->expected, actual, &set->def, &c->metrics, err);
    if (r != NT_OK)
        return r;
    c->verdict = nt_compare_judge(&c->metrics, &set->limits);
    c->status = c->verdict.all ? NT_PAIR_PASS : NT_PAIR_FAIL;
    return NT_OK;
}

static nt_result measure_video(const nt_compare_set *set, const char *baseline, const char *actual_path,
                               bool want_frames, candidate *c, nt_error *err)
{
    nt_error e = { 0 };
    bool mismatch = false;
    nt_result r = nt_compare_videos_frames(baseline, actual_path, &set->def, &c->video,
                                           want_frames ? &c->expected : NULL, want_frames ? &c->actual : NULL,
                                           &c->frame_psnr, &c->frame_ssim, &mismatch, &e);
    if (r == NT_ERR_NOMEM || r == NT_ERR_INTERRUPTED)
        return nt_error_set(err, r, "%s", e.message);
    if (r != NT_OK) {
        c->status = mismatch ? NT_PAIR_MISMATCH : NT_PAIR_UNREADABLE;
        snprintf(c->message, sizeof c->message, "%s", e.message);
        return NT_OK;
    }
    c->metrics = c->video.worst;
    c->verdict = nt_compare_judge(&c->metrics, &set->limits);
    bool counts = c->video.frames_expected == c->video.frames_actual;
    c->status = c->verdict.all && counts ? NT_PAIR_PASS : NT_PAIR_FAIL;
    if (!counts)
        snprintf(c->message, sizeof c->message, "%s has %lld frames, %s has %lld (compared the first %lld)", baseline,
                 c->video.frames_expected, actual_path, c->video.frames_actual, c->video.frames);
    return NT_OK;
}

/* True when b is a better report than a: passes where a does not, or both comparable and b
 * closer. */
static bool better(const candidate *b, const candidate *a)
{
    if (a->status == NT_PAIR_PASS)
        return false;
    if (b->status == NT_PAIR_PASS)
        return true;
    if (b->status != NT_PAIR_FAIL)
        return false;
    return a->status != NT_PAIR_FAIL || b->metrics.mse < a->metrics.mse;
}

static nt_result copy_file(const char *from, const char *to, nt_error *err)
{
    FILE *in = fopen(from, "rb");
    if (!in)
        return nt_error_set(err, NT_ERR_IO, "%s: cannot read it again for the report: %s", from, strerror(errno));
    FILE *out = fopen(to, "wb");
    if (!out) {
        fclose(in);
        return nt_error_set(err, NT_ERR_IO, "%s: cannot write: %s", to, strerror(errno));
    }
    char buf[1 << 16];
    size_t n;
    bool ok = true;
    while ((n = fread(buf, 1, sizeof buf, in)) > 0)
        ok = ok && fwrite(buf, 1, n, out) == n;
    ok = ok && !ferror(in);
    fclose(in);
    if (fclose(out) != 0 || !ok) {
        remove(to);
        return nt_error_set(err, NT_ERR_IO, "%s: write failed: %s", to, strerror(errno));
    }
    return NT_OK;
}

static const char *const report_role[3] = { "expected", "actual", "diff" };

/* The report's three pictures of the pair, into set->report_stage/img/. */
static nt_result write_report_images(const nt_compare_set *set, nt_compare_pair *p, const candidate *c,
                                     const nt_image *diff, int index, nt_error *err)
{
    nt_result r = NT_OK;
    for (int k = 0; k < 3 && r == NT_OK; k++) {
        const nt_image *img = k == 0 ? &c->expected : k == 1 ? &c->actual : diff;
        if (!img->pixels)
            continue;
        char rel[64], path[4200];
        snprintf(rel, sizeof rel, "img/%04d-%s.png", index + 1, report_role[k]);
        snprintf(path, sizeof path, "%s/%s", set->report_stage, rel);
        if (!p->video && k < 2)
            r = copy_file(k == 0 ? p->expected : p->actual, path, err); /* the file as it is */
        else
            r = nt_png_write(path, img, err);
        if (r == NT_OK && !(p->report_images[k] = nt_compare_strdup(rel)))
            r = nt_error_set(err, NT_ERR_NOMEM, "compare: out of memory");
    }
    return r;
}

nt_result nt_compare_pair_run(const nt_compare_set *set, nt_compare_pair *p, char *const *baselines, int baseline_count,
                              int index, const char *diff_path, nt_error *err)
{
    nt_image actual = { 0 };
    candidate best = { 0 }, cur = { 0 };
    nt_result r = NT_OK;
    int best_index = 0;
    p->baselines = baseline_count;
    int ka = png_kind(p->actual);
    bool want_frames = diff_path || set->report_stage;
    if (ka < 0) {
        set_message(&best, NT_PAIR_UNREADABLE, "%s: cannot open: %s", p->actual, strerror(errno));
        goto report;
    }
    if (ka) {
        nt_error e = { 0 };
        if (nt_png_read_limit(p->actual, set->def.max_pixels, &actual, &e) != NT_OK) {
            set_message(&best, NT_PAIR_UNREADABLE, "%s%s", e.message, "");
            goto report;
        }
    }
    for (int b = 0; b < baseline_count && r == NT_OK; b++) {
        int kb = png_kind(baselines[b]);
        if (kb < 0)
            set_message(&cur, NT_PAIR_UNREADABLE, "%s: cannot open: %s", baselines[b], strerror(errno));
        else if (kb != ka)
            set_message(&cur, NT_PAIR_MISMATCH, "%s is a PNG image but %s is not: compare two images or two videos",
                        ka ? p->actual : baselines[b], ka ? baselines[b] : p->actual);
        else if (ka)
            r = measure_image(set, baselines[b], p->actual, &actual, &cur, err);
        else
            r = measure_video(set, baselines[b], p->actual, want_frames, &cur, err);
        if (b == 0 || better(&cur, &best)) {
            candidate_free(&best, &actual);
            best = cur, best_index = b;
            memset(&cur, 0, sizeof cur);
        } else {
            candidate_free(&cur, &actual);
        }
    }
    p->video = !ka;
report:
    p->status = best.status;
    p->baseline_index = best_index;
    snprintf(p->message, sizeof p->message, "%s", best.message);
    if (baseline_count > 0 && best_index > 0) {
        free(p->expected);
        if (!(p->expected = nt_compare_strdup(baselines[best_index])))
            r = nt_error_set(err, NT_ERR_NOMEM, "compare: out of memory");
    }
    if (r == NT_OK && (best.status == NT_PAIR_PASS || best.status == NT_PAIR_FAIL)) {
        p->metrics = best.metrics;
        p->video_metrics = best.video;
        p->verdict = best.verdict;
        p->frame_psnr = best.frame_psnr, best.frame_psnr = NULL;
        p->frame_ssim = best.frame_ssim, best.frame_ssim = NULL;
        nt_image d = { 0 };
        if (want_frames && best.expected.pixels && best.actual.pixels)
            r = nt_compare_diff_image(&best.expected, &best.actual, &set->def, &d, err);
        if (r == NT_OK && diff_path && d.pixels) {
            r = nt_png_write(diff_path, &d, err);
            if (r == NT_OK && !(p->diff = nt_compare_strdup(diff_path)))
                r = nt_error_set(err, NT_ERR_NOMEM, "compare: out of memory");
        }
        if (r == NT_OK && set->report_stage)
            r = write_report_images(set, p, &best, &d, index, err);
        nt_image_destroy(&d);
    } else if (r == NT_OK && set->report_stage && best.status != NT_PAIR_UNREADABLE) {
        nt_image none = { 0 };
        r = write_report_images(set, p, &best, &none, index, err);
    }
    candidate_free(&best, &actual);
    nt_image_destroy(&actual);
    return r;
}

nt_result nt_compare_pair_report_lone(const nt_compare_set *set, nt_compare_pair *p, int index, nt_error *err)
{
    int k = p->expected ? 0 : 1;
    const char *file = k == 0 ? p->expected : p->actual;
    if (!set->report_stage || !file || png_kind(file) != 1)
        return NT_OK;
    char rel[64], path[4200];
    snprintf(rel, sizeof rel, "img/%04d-%s.png", index + 1, report_role[k]);
    snprintf(path, sizeof path, "%s/%s", set->report_stage, rel);
    nt_result r = copy_file(file, path, err);
    if (r == NT_OK && !(p->report_images[k] = nt_compare_strdup(rel)))
        r = nt_error_set(err, NT_ERR_NOMEM, "compare: out of memory");
    return r;
}
