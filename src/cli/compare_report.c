/* nutate compare — the report: one line per metric with its threshold and verdict, or one JSON
 * object (docs/interface.md: max_diff, bad_pixels, bad_fraction, rmse, psnr, ssim, pass at least). */
#include "cli/compare_report.h"

#include <math.h>
#include <stdio.h>

#include "nutate/json.h"

static const char *verdict(bool checked, bool pass)
{
    return !checked ? "" : pass ? "PASS" : "FAIL";
}

void nt_cmp_report_image(const nt_cmp_options *o, const nt_compare_metrics *m, const nt_compare_verdict *v)
{
    if (o->quiet)
        return;
    const nt_compare_limits *l = &o->limits;
    bool any = nt_compare_limits_any(l);
    if (o->json) {
        printf("{\"expected\": ");
        nt_json_write_string(stdout, o->expected);
        printf(", \"actual\": ");
        nt_json_write_string(stdout, o->actual);
        printf(", \"width\": %d, \"height\": %d, \"max_diff\": %d, \"bad_pixels\": %lld, \"bad_fraction\": ",
               m->width, m->height, m->max_diff, m->bad_pixels);
        nt_json_write_number(stdout, m->bad_fraction, 10);
        printf(", \"pixel_threshold\": %d, \"antialias\": %s, \"aa_pixels\": %lld, \"rmse\": ",
               o->def.pixel_threshold, o->def.antialias ? "true" : "false", m->aa_pixels);
        nt_json_write_number(stdout, m->rmse, 10);
        printf(", \"psnr\": ");
        nt_json_write_number(stdout, m->psnr, 10);
        printf(", \"ssim\": ");
        nt_json_write_number(stdout, m->ssim, 10);
        printf(", \"diff\": ");
        if (o->diff_path)
            nt_json_write_string(stdout, o->diff_path);
        else
            fputs("null", stdout);
        printf(", \"pass\": %s}\n", v->all ? "true" : "false");
        return;
    }
    printf("%s vs %s (%dx%d)\n", o->expected, o->actual, m->width, m->height);
    char lim[64];
    if (any && l->has_max_diff)
        snprintf(lim, sizeof lim, "<= %d", l->max_diff);
    else if (!any)
        snprintf(lim, sizeof lim, "= 0 (identical)");
    else
        lim[0] = 0;
    printf("  max_diff      %-14d %-16s %s\n", m->max_diff, lim, verdict(!any || l->has_max_diff, v->max_diff));
    char val[64];
    snprintf(val, sizeof val, "%lld (%.4f%%)", m->bad_pixels, 100.0 * m->bad_fraction);
    lim[0] = 0;
    if (l->has_max_bad) {
        if (l->bad_is_fraction)
            snprintf(lim, sizeof lim, "<= %g%%", 100.0 * l->max_bad);
        else
            snprintf(lim, sizeof lim, "<= %.15g", l->max_bad);
    }
    printf("  bad_pixels    %-14s %-16s %s   (> %d%s)\n", val, lim, verdict(l->has_max_bad, v->bad),
           o->def.pixel_threshold, o->def.antialias ? ", antialiasing excused" : "");
    lim[0] = 0;
    if (l->has_max_rmse)
        snprintf(lim, sizeof lim, "<= %g", l->max_rmse);
    printf("  rmse          %-14.4f %-16s %s\n", m->rmse, lim, verdict(l->has_max_rmse, v->rmse));
    lim[0] = 0;
    if (l->has_min_psnr)
        snprintf(lim, sizeof lim, ">= %g dB", l->min_psnr);
    if (isfinite(m->psnr))
        snprintf(val, sizeof val, "%.3f dB", m->psnr);
    else
        snprintf(val, sizeof val, "inf");
    printf("  psnr          %-14s %-16s %s\n", val, lim, verdict(l->has_min_psnr, v->psnr));
    lim[0] = 0;
    if (l->has_min_ssim)
        snprintf(lim, sizeof lim, ">= %g", l->min_ssim);
    printf("  ssim          %-14.6f %-16s %s\n", m->ssim, lim, verdict(l->has_min_ssim, v->ssim));
    if (o->diff_path)
        printf("  diff image    %s\n", o->diff_path);
    printf("%s\n", v->all ? "PASS" : "FAIL: the images differ beyond the thresholds");
}
