/* nutate compare A.mp4 B.mp4 — per-frame PSNR and SSIM of two videos: minimum, mean and the worst
 * frame's index; the image thresholds apply to the worst frame. Different frame sizes are bad
 * input (exit 2); different frame counts fail (exit 1) after comparing the common prefix. */
#include <math.h>
#include <stdio.h>

#include "cli/cli.h"
#include "cli/compare_report.h"
#include "nutate/json.h"
#include "nutate/compare.h"
#include "nutate/png.h"

static void report_text(const nt_cmp_options *o, const nt_compare_video_metrics *v,
                        const nt_compare_verdict *vd, bool counts_ok)
{
    const nt_compare_metrics *w = &v->worst;
    const nt_compare_limits *l = &o->limits;
    bool any = nt_compare_limits_any(l);
    printf("%s vs %s (%dx%d, %lld frames compared)\n", o->expected, o->actual, w->width, w->height, v->frames);
    printf("  frames        %lld vs %lld%s\n", v->frames_expected, v->frames_actual,
           counts_ok ? "" : "   FAIL: different frame counts");
    printf("  max_diff      %-8d (frame %lld)   %s\n", w->max_diff, v->max_diff_frame,
           (!any || l->has_max_diff) ? (vd->max_diff ? "PASS" : "FAIL") : "");
    printf("  bad_pixels    %lld (%.4f%%) worst frame   %s\n", w->bad_pixels, 100 * w->bad_fraction,
           l->has_max_bad ? (vd->bad ? "PASS" : "FAIL") : "");
    printf("  rmse          %.4f worst frame   %s\n", w->rmse, l->has_max_rmse ? (vd->rmse ? "PASS" : "FAIL") : "");
    if (isfinite(w->psnr))
        printf("  psnr          min %.3f dB (frame %lld), mean %.3f dB   %s\n", w->psnr, v->psnr_frame,
               v->psnr_mean, l->has_min_psnr ? (vd->psnr ? "PASS" : "FAIL") : "");
    else
        printf("  psnr          inf (identical RGB)   %s\n", l->has_min_psnr ? "PASS" : "");
    printf("  ssim          min %.6f (frame %lld), mean %.6f   %s\n", w->ssim, v->ssim_frame, v->ssim_mean,
           l->has_min_ssim ? (vd->ssim ? "PASS" : "FAIL") : "");
    if (o->diff_path)
        printf("  diff image    %s (frame %lld)\n", o->diff_path, v->psnr_frame);
    printf("%s\n", vd->all && counts_ok ? "PASS" : "FAIL: the videos differ beyond the thresholds");
}

static void report_json(const nt_cmp_options *o, const nt_compare_video_metrics *v, bool pass)
{
    const nt_compare_metrics *w = &v->worst;
    printf("{\"expected\": ");
    nt_json_write_string(stdout, o->expected);
    printf(", \"actual\": ");
    nt_json_write_string(stdout, o->actual);
    printf(", \"video\": true, \"width\": %d, \"height\": %d, \"frames\": %lld, \"frames_expected\": %lld, "
           "\"frames_actual\": %lld, \"max_diff\": %d, \"max_diff_frame\": %lld, \"bad_pixels\": %lld, "
           "\"bad_fraction\": ",
           w->width, w->height, v->frames, v->frames_expected, v->frames_actual, w->max_diff,
           v->max_diff_frame, w->bad_pixels);
    nt_json_write_number(stdout, w->bad_fraction, 10);
    printf(", \"pixel_threshold\": %d, \"rmse\": ", o->def.pixel_threshold);
    nt_json_write_number(stdout, w->rmse, 10);
    printf(", \"psnr\": ");
    nt_json_write_number(stdout, w->psnr, 10);
    printf(", \"psnr_mean\": ");
    nt_json_write_number(stdout, v->psnr_mean, 10);
    printf(", \"psnr_frame\": %lld, \"ssim\": ", v->psnr_frame);
    nt_json_write_number(stdout, w->ssim, 10);
    printf(", \"ssim_mean\": ");
    nt_json_write_number(stdout, v->ssim_mean, 10);
    printf(", \"ssim_frame\": %lld, \"diff\": ", v->ssim_frame);
    if (o->diff_path)
        nt_json_write_string(stdout, o->diff_path);
    else
        fputs("null", stdout);
    printf(", \"pass\": %s}\n", pass ? "true" : "false");
}

int nt_cmp_videos(const nt_cmp_options *o)
{
    nt_error err = { 0 };
    nt_compare_video_metrics v;
    nt_image wa = { 0 }, wb = { 0 };
    nt_result r = nt_compare_videos(o->expected, o->actual, &o->def, &v, o->diff_path ? &wa : NULL,
                                    o->diff_path ? &wb : NULL, &err);
    if (r != NT_OK) {
        nt_image_destroy(&wa);
        nt_image_destroy(&wb);
        return r == NT_ERR_INPUT ? nt_cli_usage_error("compare", "%s", err.message) : nt_cli_fail(&err);
    }
    if (o->diff_path) {
        nt_image d = { 0 };
        r = nt_compare_diff_image(&wa, &wb, &o->def, &d, &err);
        if (r == NT_OK) {
            nt_cli_output_begin();
            r = nt_png_write(o->diff_path, &d, &err);
            nt_cli_output_end();
        }
        nt_image_destroy(&d);
        nt_image_destroy(&wa);
        nt_image_destroy(&wb);
        if (r != NT_OK)
            return nt_cli_fail(&err);
    }
    nt_compare_verdict vd = nt_compare_judge(&v.worst, &o->limits);
    bool counts_ok = v.frames_expected == v.frames_actual;
    bool pass = vd.all && counts_ok;
    if (!counts_ok)
        fprintf(stderr, "nutate compare: %s has %lld frames, %s has %lld (compared the first %lld)\n",
                o->expected, v.frames_expected, o->actual, v.frames_actual, v.frames);
    if (!o->quiet) {
        if (o->json)
            report_json(o, &v, pass);
        else
            report_text(o, &v, &vd, counts_ok);
    }
    return pass ? 0 : 1;
}
