/* nutate — a compare set as text and as JSON (docs/interface.md, "compare --json"), and the
 * one-line summary of a pair that the CI formats share.
 *
 * One pair (two files): the block of one line per metric with its threshold and verdict, or one
 * JSON object, as `nutate compare` always printed. Directories: one line per pair, the failures'
 * reasons, and a total; JSON {"pairs": [the objects, with "name", "status" and "message"], ...}. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "compare_internal.h"
#include "nutate/json.h"

static const char *verdict(bool checked, bool pass)
{
    return !checked ? "" : pass ? "PASS" : "FAIL";
}

static bool counts_ok(const nt_compare_pair *p)
{
    return !p->video || p->video_metrics.frames_expected == p->video_metrics.frames_actual;
}

const char *nt_compare_pair_diff(const nt_compare_set *set, const nt_compare_pair *p, char *buf, size_t size)
{
    if (p->diff)
        return p->diff;
    if (!set->report_dir || !p->report_images[2])
        return NULL;
    snprintf(buf, size, "%s/%s", set->report_dir, p->report_images[2]);
    return buf;
}

char *nt_compare_pair_summary(const nt_compare_set *set, const nt_compare_pair *p, char *dest, size_t size)
{
    if (!dest || size == 0)
        return dest;
    dest[0] = 0;
    if (!set || !p)
        return dest;
    size_t n = 0;
    if (p->status != NT_PAIR_PASS && p->status != NT_PAIR_FAIL) {
        nt_compare_appendf(dest, size, &n, "%s: %s", nt_compare_status_name(p->status), p->message);
        return dest;
    }
    const nt_compare_limits *l = &set->limits;
    const nt_compare_metrics *m = &p->metrics;
    const nt_compare_verdict *v = &p->verdict;
    const char *sep = "";
    if (!v->max_diff) {
        if (nt_compare_limits_any(l))
            nt_compare_appendf(dest, size, &n, "max_diff %d > %d", m->max_diff, l->max_diff);
        else
            nt_compare_appendf(dest, size, &n, "max_diff %d > 0 (identical pixels wanted)", m->max_diff);
        sep = ", ";
    }
    if (!v->bad) {
        if (l->bad_is_fraction)
            nt_compare_appendf(dest, size, &n, "%sbad_pixels %.4f%% > %g%%", sep, 100 * m->bad_fraction,
                               100 * l->max_bad);
        else
            nt_compare_appendf(dest, size, &n, "%sbad_pixels %lld > %.0f", sep, m->bad_pixels, l->max_bad);
        sep = ", ";
    }
    if (!v->rmse)
        nt_compare_appendf(dest, size, &n, "%srmse %.4f > %g", sep, m->rmse, l->max_rmse), sep = ", ";
    if (!v->psnr)
        nt_compare_appendf(dest, size, &n, "%spsnr %.3f dB < %g dB", sep, m->psnr, l->min_psnr), sep = ", ";
    if (!v->ssim)
        nt_compare_appendf(dest, size, &n, "%sssim %.6f < %g", sep, m->ssim, l->min_ssim), sep = ", ";
    if (!counts_ok(p))
        nt_compare_appendf(dest, size, &n, "%s%s", sep, p->message), sep = ", ";
    if (!*sep)
        nt_compare_appendf(dest, size, &n, "within every threshold");
    if (p->video)
        nt_compare_appendf(dest, size, &n, " (worst frames: psnr %lld, ssim %lld)", p->video_metrics.psnr_frame,
                           p->video_metrics.ssim_frame);
    return dest;
}

static void json_str_or_null(FILE *f, const char *s)
{
    if (s)
        nt_json_write_string(f, s);
    else
        fputs("null", f);
}

static void json_image(FILE *f, const nt_compare_set *s, const nt_compare_pair *p)
{
    const nt_compare_metrics *m = &p->metrics;
    fprintf(f, ", \"width\": %d, \"height\": %d, \"max_diff\": %d, \"bad_pixels\": %lld, \"bad_fraction\": ", m->width,
            m->height, m->max_diff, m->bad_pixels);
    nt_json_write_number(f, m->bad_fraction, 10);
    fprintf(f, ", \"pixel_threshold\": %d, \"antialias\": %s, \"aa_pixels\": %lld, \"rmse\": ", s->def.pixel_threshold,
            s->def.antialias ? "true" : "false", m->aa_pixels);
    nt_json_write_number(f, m->rmse, 10);
    fprintf(f, ", \"psnr\": ");
    nt_json_write_number(f, m->psnr, 10);
    fprintf(f, ", \"ssim\": ");
    nt_json_write_number(f, m->ssim, 10);
}

static void json_video(FILE *f, const nt_compare_set *s, const nt_compare_pair *p)
{
    const nt_compare_video_metrics *v = &p->video_metrics;
    const nt_compare_metrics *w = &v->worst;
    fprintf(f,
            ", \"video\": true, \"width\": %d, \"height\": %d, \"frames\": %lld, \"frames_expected\": %lld, "
            "\"frames_actual\": %lld, \"max_diff\": %d, \"max_diff_frame\": %lld, \"bad_pixels\": %lld, "
            "\"bad_fraction\": ",
            w->width, w->height, v->frames, v->frames_expected, v->frames_actual, w->max_diff, v->max_diff_frame,
            w->bad_pixels);
    nt_json_write_number(f, w->bad_fraction, 10);
    fprintf(f, ", \"pixel_threshold\": %d, \"rmse\": ", s->def.pixel_threshold);
    nt_json_write_number(f, w->rmse, 10);
    fprintf(f, ", \"psnr\": ");
    nt_json_write_number(f, w->psnr, 10);
    fprintf(f, ", \"psnr_mean\": ");
    nt_json_write_number(f, v->psnr_mean, 10);
    fprintf(f, ", \"psnr_frame\": %lld, \"ssim\": ", v->psnr_frame);
    nt_json_write_number(f, w->ssim, 10);
    fprintf(f, ", \"ssim_mean\": ");
    nt_json_write_number(f, v->ssim_mean, 10);
    fprintf(f, ", \"ssim_frame\": %lld", v->ssim_frame);
}

static void json_pair(FILE *f, const nt_compare_set *s, const nt_compare_pair *p)
{
    fputc('{', f);
    if (s->directories) {
        fputs("\"name\": ", f);
        nt_json_write_string(f, p->name);
        fprintf(f, ", \"status\": \"%s\", ", nt_compare_status_name(p->status));
    }
    fputs("\"expected\": ", f);
    json_str_or_null(f, p->expected);
    fputs(", \"actual\": ", f);
    json_str_or_null(f, p->actual);
    bool measured = p->status == NT_PAIR_PASS || p->status == NT_PAIR_FAIL;
    if (measured && p->video)
        json_video(f, s, p);
    else if (measured)
        json_image(f, s, p);
    if (p->baselines > 1)
        fprintf(f, ", \"baselines\": %d, \"baseline_index\": %d", p->baselines, p->baseline_index);
    if (s->directories && p->message[0]) {
        fputs(", \"message\": ", f);
        nt_json_write_string(f, p->message);
    }
    if (measured) {
        char buf[4200];
        fputs(", \"diff\": ", f);
        json_str_or_null(f, nt_compare_pair_diff(s, p, buf, sizeof buf));
    }
    fprintf(f, ", \"pass\": %s}", p->status == NT_PAIR_PASS ? "true" : "false");
}

nt_result nt_compare_json_write(const nt_compare_set *s, FILE *f, nt_error *err)
{
    if (!s || !f)
        return nt_error_set(err, NT_ERR_INPUT, "nt_compare_json_write: %s is NULL", !s ? "set" : "f");
    if (!s->directories && s->count == 1) {
        json_pair(f, s, &s->pairs[0]);
        fputc('\n', f);
    } else {
        fputs("{\"expected\": ", f);
        nt_json_write_string(f, s->expected_root);
        fputs(", \"actual\": ", f);
        nt_json_write_string(f, s->actual_root);
        fprintf(f, ", \"pairs\": [");
        for (int i = 0; i < s->count; i++) {
            fputs(i ? ",\n  " : "\n  ", f);
            json_pair(f, s, &s->pairs[i]);
        }
        fprintf(f,
                "], \"count\": %d, \"passed\": %d, \"failed\": %d, \"unreadable\": %d, \"jobs\": %d, "
                "\"seconds\": ",
                s->count, s->passed, s->failed, s->unreadable, s->jobs);
        nt_json_write_number(f, s->seconds, 6);
        fprintf(f, ", \"pass\": %s}\n", s->passed == s->count ? "true" : "false");
    }
    return ferror(f) ? nt_error_set(err, NT_ERR_IO, "compare: writing the JSON failed") : NT_OK;
}

static void text_image(FILE *f, const nt_compare_set *s, const nt_compare_pair *p)
{
    const nt_compare_limits *l = &s->limits;
    const nt_compare_metrics *m = &p->metrics;
    const nt_compare_verdict *v = &p->verdict;
    bool any = nt_compare_limits_any(l);
    fprintf(f, "%s vs %s (%dx%d)\n", p->expected, p->actual, m->width, m->height);
    char lim[64], val[64];
    if (any && l->has_max_diff)
        snprintf(lim, sizeof lim, "<= %d", l->max_diff);
    else if (!any)
        snprintf(lim, sizeof lim, "= 0 (identical)");
    else
        lim[0] = 0;
    fprintf(f, "  max_diff      %-14d %-16s %s\n", m->max_diff, lim, verdict(!any || l->has_max_diff, v->max_diff));
    snprintf(val, sizeof val, "%lld (%.4f%%)", m->bad_pixels, 100.0 * m->bad_fraction);
    lim[0] = 0;
    if (l->has_max_bad && l->bad_is_fraction)
        snprintf(lim, sizeof lim, "<= %g%%", 100.0 * l->max_bad);
    else if (l->has_max_bad)
        snprintf(lim, sizeof lim, "<= %.15g", l->max_bad);
    fprintf(f, "  bad_pixels    %-14s %-16s %s   (> %d%s)\n", val, lim, verdict(l->has_max_bad, v->bad),
            s->def.pixel_threshold, s->def.antialias ? ", antialiasing excused" : "");
    lim[0] = 0;
    if (l->has_max_rmse)
        snprintf(lim, sizeof lim, "<= %g", l->max_rmse);
    fprintf(f, "  rmse          %-14.4f %-16s %s\n", m->rmse, lim, verdict(l->has_max_rmse, v->rmse));
    lim[0] = 0;
    if (l->has_min_psnr)
        snprintf(lim, sizeof lim, ">= %g dB", l->min_psnr);
    if (isfinite(m->psnr))
        snprintf(val, sizeof val, "%.3f dB", m->psnr);
    else
        snprintf(val, sizeof val, "inf");
    fprintf(f, "  psnr          %-14s %-16s %s\n", val, lim, verdict(l->has_min_psnr, v->psnr));
    lim[0] = 0;
    if (l->has_min_ssim)
        snprintf(lim, sizeof lim, ">= %g", l->min_ssim);
    fprintf(f, "  ssim          %-14.6f %-16s %s\n", m->ssim, lim, verdict(l->has_min_ssim, v->ssim));
    if (p->diff)
        fprintf(f, "  diff image    %s\n", p->diff);
    fprintf(f, "%s\n", v->all ? "PASS" : "FAIL: the images differ beyond the thresholds");
}

static void text_video(FILE *f, const nt_compare_set *s, const nt_compare_pair *p)
{
    const nt_compare_video_metrics *v = &p->video_metrics;
    const nt_compare_metrics *w = &v->worst;
    const nt_compare_limits *l = &s->limits;
    const nt_compare_verdict *vd = &p->verdict;
    bool any = nt_compare_limits_any(l), counts = counts_ok(p);
    fprintf(f, "%s vs %s (%dx%d, %lld frames compared)\n", p->expected, p->actual, w->width, w->height, v->frames);
    fprintf(f, "  frames        %lld vs %lld%s\n", v->frames_expected, v->frames_actual,
            counts ? "" : "   FAIL: different frame counts");
    fprintf(f, "  max_diff      %-8d (frame %lld)   %s\n", w->max_diff, v->max_diff_frame,
            verdict(!any || l->has_max_diff, vd->max_diff));
    fprintf(f, "  bad_pixels    %lld (%.4f%%) worst frame   %s\n", w->bad_pixels, 100 * w->bad_fraction,
            verdict(l->has_max_bad, vd->bad));
    fprintf(f, "  rmse          %.4f worst frame   %s\n", w->rmse, verdict(l->has_max_rmse, vd->rmse));
    if (isfinite(w->psnr))
        fprintf(f, "  psnr          min %.3f dB (frame %lld), mean %.3f dB   %s\n", w->psnr, v->psnr_frame,
                v->psnr_mean, verdict(l->has_min_psnr, vd->psnr));
    else
        fprintf(f, "  psnr          inf (identical RGB)   %s\n", l->has_min_psnr ? "PASS" : "");
    fprintf(f, "  ssim          min %.6f (frame %lld), mean %.6f   %s\n", w->ssim, v->ssim_frame, v->ssim_mean,
            verdict(l->has_min_ssim, vd->ssim));
    if (p->diff)
        fprintf(f, "  diff image    %s (frame %lld)\n", p->diff, v->psnr_frame);
    fprintf(f, "%s\n", p->status == NT_PAIR_PASS ? "PASS" : "FAIL: the videos differ beyond the thresholds");
}

nt_result nt_compare_text_write(const nt_compare_set *s, FILE *f, nt_error *err)
{
    if (!s || !f)
        return nt_error_set(err, NT_ERR_INPUT, "nt_compare_text_write: %s is NULL", !s ? "set" : "f");
    char line[1024];
    for (int i = 0; i < s->count; i++) {
        const nt_compare_pair *p = &s->pairs[i];
        bool measured = p->status == NT_PAIR_PASS || p->status == NT_PAIR_FAIL;
        if (!s->directories && measured) {
            if (p->baselines > 1)
                fprintf(f, "baseline %d of %d%s\n", p->baseline_index + 1, p->baselines,
                        p->status == NT_PAIR_PASS ? " matches" : " is the closest");
            (p->video ? text_video : text_image)(f, s, p);
        } else if (s->directories) {
            fprintf(f, "%-4s %s", p->status == NT_PAIR_PASS ? "PASS" : "FAIL", p->name);
            if (p->status != NT_PAIR_PASS)
                fprintf(f, ": %s", nt_compare_pair_summary(s, p, line, sizeof line));
            if (p->baselines > 1)
                fprintf(f, " [baseline %d of %d]", p->baseline_index + 1, p->baselines);
            fputc('\n', f);
        }
    }
    if (s->directories)
        fprintf(f, "%d pairs: %d passed, %d failed, %d unreadable (%.2f s, %d jobs)\n%s\n", s->count, s->passed,
                s->failed, s->unreadable, s->seconds, s->jobs,
                s->passed == s->count ? "PASS" : "FAIL: pairs differ or are missing");
    return ferror(f) ? nt_error_set(err, NT_ERR_IO, "compare: writing the report failed") : NT_OK;
}
