/* nutate — the HTML report of a compare set: DIR/index.html beside the images the run wrote into
 * DIR/img/ (pair.c), for a person looking at a failed CI run.
 *
 * One section per pair, failures first (then passes, each group by name), each with the verdict
 * and why, a table of the metrics with the threshold each one was held to (failed ones marked),
 * and three views: expected | actual | diff side by side; a slider that uncovers actual over
 * expected in place, with a blink button that swaps them twice a second; a zoom (1x to 32x,
 * nearest-neighbour, so single pixels show as squares) shared by the pair's views. Videos show
 * their lowest-PSNR frame and a strip of the per-frame PSNR with that frame marked.
 *
 * Self-contained: the style and the script are inline, the images are relative paths, nothing
 * names another host, so it works from file:// and as a CI artifact. The browser test
 * (tests/test_compare_report_browser.sh) opens one in headless Chromium. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "compare_internal.h"

static const char style[] =
    "body{font:14px/1.4 system-ui,sans-serif;margin:1em 2em;color:#222;background:#fafafa}"
    "h1{font-size:1.4em}h2{font-size:1.1em;margin:.2em 0;word-break:break-all}"
    ".pair{background:#fff;border:1px solid #ccc;border-left:6px solid #2a2;margin:1em 0;padding:.6em 1em}"
    ".pair.bad{border-left-color:#c00}.badge{display:inline-block;padding:0 .5em;border-radius:3px;"
    "color:#fff;background:#2a2;margin-right:.5em}.bad .badge{background:#c00}.why{color:#a00}"
    "table{border-collapse:collapse;margin:.4em 0}td,th{padding:.1em .8em;text-align:left;"
    "border-bottom:1px solid #eee}tr.failed td{color:#c00;font-weight:bold}"
    ".views{display:flex;gap:.8em;flex-wrap:wrap;align-items:flex-start}figure{margin:0}"
    "figcaption{font-size:.9em;color:#555}.frame{display:inline-block;overflow:auto;max-width:46vw;max-height:70vh;"
    "border:1px solid #ddd;background:repeating-conic-gradient(#eee 0 25%,#fff 0 50%) 0 0/16px 16px}"
    ".frame img{display:block;image-rendering:pixelated;image-rendering:crisp-edges}"
    ".stack{position:relative}.stack img.top{position:absolute;left:0;top:0}"
    ".controls{margin:.4em 0}.controls>*{margin-right:1em}svg.strip{background:#fff;border:1px solid #ddd}"
    "code{word-break:break-all}";

static const char script[] =
    "function zoom(sec,z){sec.querySelectorAll('.frame img').forEach(function(i){"
    "i.style.width=(i.naturalWidth*z)+'px';i.style.height=(i.naturalHeight*z)+'px';});}\n"
    "document.querySelectorAll('.pair').forEach(function(sec){"
    "var z=sec.querySelector('select.zoom');if(z)z.addEventListener('change',function(){zoom(sec,+z.value);});"
    "var top=sec.querySelector('.stack img.top'),s=sec.querySelector('input.slider'),b=sec.querySelector("
    "'button.blink'),timer=null;if(!top)return;"
    "function clip(){top.style.clipPath='inset(0 0 0 '+s.value+'%)';}"
    "s.addEventListener('input',clip);clip();"
    "b.addEventListener('click',function(){if(timer){clearInterval(timer);timer=null;top.style.visibility='';"
    "b.textContent='blink';return;}timer=setInterval(function(){top.style.visibility="
    "top.style.visibility==='hidden'?'':'hidden';},500);b.textContent='stop';});});\n";

static void esc(FILE *f, const char *s)
{
    nt_compare_xml_escape(f, s);
}

static bool bad(const nt_compare_pair *p)
{
    return p->status != NT_PAIR_PASS;
}

/* One metric's row: value, threshold (empty when not checked), and whether it failed. */
static void metric_row(FILE *f, const char *name, const char *value, const char *limit, bool checked, bool pass)
{
    fprintf(f, "<tr%s><td>%s</td><td>%s</td><td>%s</td><td>%s</td></tr>\n", checked && !pass ? " class=\"failed\"" : "",
            name, value, limit,
            !checked ? ""
            : pass   ? "pass"
                     : "FAIL");
}

/* A row held to `op limit unit` when `has`, else shown unchecked. */
static void limit_row(FILE *f, const char *name, const char *value, bool has, const char *op, double limit,
                      const char *unit, bool pass)
{
    char lim[64] = "";
    if (has)
        snprintf(lim, sizeof lim, "%s %g%s", op, limit, unit);
    metric_row(f, name, value, lim, has, pass);
}

static void metrics_table(FILE *f, const nt_compare_set *s, const nt_compare_pair *p)
{
    const nt_compare_limits *l = &s->limits;
    const nt_compare_metrics *m = &p->metrics;
    const nt_compare_verdict *v = &p->verdict;
    bool any = nt_compare_limits_any(l);
    char val[96], lim[64];
    fprintf(f, "<table class=\"metrics\"><tr><th>metric</th><th>value%s</th><th>threshold</th><th></th></tr>\n",
            p->video ? " (worst frame)" : "");
    snprintf(val, sizeof val, "%d", m->max_diff);
    lim[0] = 0;
    if (any && l->has_max_diff)
        snprintf(lim, sizeof lim, "&le; %d", l->max_diff);
    else if (!any)
        snprintf(lim, sizeof lim, "= 0 (identical pixels)");
    metric_row(f, "max_diff", val, lim, !any || l->has_max_diff, v->max_diff);
    snprintf(val, sizeof val, "%lld (%.4f%%) over %d", m->bad_pixels, 100 * m->bad_fraction, s->def.pixel_threshold);
    lim[0] = 0;
    if (l->has_max_bad && l->bad_is_fraction)
        snprintf(lim, sizeof lim, "&le; %g%%", 100 * l->max_bad);
    else if (l->has_max_bad)
        snprintf(lim, sizeof lim, "&le; %.0f", l->max_bad);
    metric_row(f, "bad_pixels", val, lim, l->has_max_bad, v->bad);
    snprintf(val, sizeof val, "%.4f", m->rmse);
    limit_row(f, "rmse", val, l->has_max_rmse, "&le;", l->max_rmse, "", v->rmse);
    if (isfinite(m->psnr))
        snprintf(val, sizeof val, "%.3f dB", m->psnr);
    else
        snprintf(val, sizeof val, "&infin; (identical)");
    limit_row(f, "psnr", val, l->has_min_psnr, "&ge;", l->min_psnr, " dB", v->psnr);
    snprintf(val, sizeof val, "%.6f", m->ssim);
    limit_row(f, "ssim", val, l->has_min_ssim, "&ge;", l->min_ssim, "", v->ssim);
    if (p->video) {
        const nt_compare_video_metrics *vm = &p->video_metrics;
        snprintf(val, sizeof val, "%lld vs %lld (%lld compared)", vm->frames_expected, vm->frames_actual, vm->frames);
        metric_row(f, "frames", val, "equal", true, vm->frames_expected == vm->frames_actual);
    }
    fputs("</table>\n", f);
}

/* The per-frame PSNR as a strip: one point a frame, identical frames at the top, the lowest
 * frame marked, the threshold as a dashed line. */
static void frame_strip(FILE *f, const nt_compare_set *s, const nt_compare_pair *p)
{
    long long n = p->video_metrics.frames;
    if (!p->frame_psnr || n <= 0)
        return;
    const double w = 720, h = 80, top = 100; /* px; dB at the top edge (higher is clamped) */
    double lo = top;
    for (long long i = 0; i < n; i++)
        lo = isfinite(p->frame_psnr[i]) && p->frame_psnr[i] < lo ? p->frame_psnr[i] : lo;
    if (s->limits.has_min_psnr && s->limits.min_psnr < lo)
        lo = s->limits.min_psnr;
    lo = floor(lo / 5) * 5 - 5;
    double dx = n > 1 ? w / (double)(n - 1) : 0;
#define Y(db) (h - h * ((fmin(isfinite(db) ? (db) : top, top) - lo) / (top - lo)))
    fprintf(f,
            "<figure><figcaption>PSNR per frame (%.0f to %.0f dB; frame %lld lowest)</figcaption>"
            "<svg class=\"strip\" width=\"%.0f\" height=\"%.0f\" viewBox=\"-4 -4 %.0f %.0f\">"
            "<polyline fill=\"none\" stroke=\"#36c\" stroke-width=\"1.5\" points=\"",
            lo, top, p->video_metrics.psnr_frame, w + 8, h + 8, w + 8, h + 8);
    for (long long i = 0; i < n; i++)
        fprintf(f, "%.1f,%.1f ", (double)i * dx, Y(p->frame_psnr[i]));
    fputs("\"/>", f);
    if (s->limits.has_min_psnr)
        fprintf(f, "<line x1=\"0\" x2=\"%.0f\" y1=\"%.1f\" y2=\"%.1f\" stroke=\"#c00\" stroke-dasharray=\"4 3\"/>", w,
                Y(s->limits.min_psnr), Y(s->limits.min_psnr));
    long long k = p->video_metrics.psnr_frame;
    if (k >= 0 && k < n)
        fprintf(f, "<circle cx=\"%.1f\" cy=\"%.1f\" r=\"4\" fill=\"#c00\"/>", (double)k * dx, Y(p->frame_psnr[k]));
#undef Y
    fputs("</svg></figure>\n", f);
}

static void image(FILE *f, const char *src, const char *cls, const nt_compare_pair *p, const char *alt)
{
    fprintf(f, "<img src=\"%s\"%s%s%s alt=\"%s\"", src, cls ? " class=\"" : "", cls ? cls : "", cls ? "\"" : "", alt);
    if (p->metrics.width > 0)
        fprintf(f, " width=\"%d\" height=\"%d\"", p->metrics.width, p->metrics.height);
    fputs(">", f);
}

static void views(FILE *f, const nt_compare_pair *p)
{
    static const char *const caption[3] = { "expected", "actual", "diff" };
    fputs("<div class=\"views\">\n", f);
    for (int k = 0; k < 3; k++) {
        if (!p->report_images[k])
            continue;
        fprintf(f, "<figure><figcaption>%s%s</figcaption><div class=\"frame\">", caption[k],
                p->video ? " (lowest-PSNR frame)" : "");
        image(f, p->report_images[k], NULL, p, caption[k]);
        fputs("</div></figure>\n", f);
    }
    fputs("</div>\n", f);
    if (p->report_images[0] && p->report_images[1]) {
        fputs("<div class=\"controls\"><label>expected &#8596; actual <input class=\"slider\" type=\"range\" "
              "min=\"0\" max=\"100\" value=\"50\"></label><button class=\"blink\" type=\"button\">blink</button>"
              "</div>\n<figure><figcaption>actual over expected: left of the slider expected, right actual"
              "</figcaption><div class=\"frame stack\">",
              f);
        image(f, p->report_images[0], NULL, p, "expected");
        image(f, p->report_images[1], "top", p, "actual");
        fputs("</div></figure>\n", f);
    }
}

static void section(FILE *f, const nt_compare_set *s, const nt_compare_pair *p, int id)
{
    char why[1024];
    fprintf(f, "<section class=\"pair%s\" id=\"pair-%d\" data-status=\"%s\">\n<h2><span class=\"badge\">%s</span>",
            bad(p) ? " bad" : "", id, nt_compare_status_name(p->status), bad(p) ? "FAIL" : "PASS");
    esc(f, p->name);
    fputs("</h2>\n", f);
    if (bad(p)) {
        fputs("<p class=\"why\">", f);
        esc(f, nt_compare_pair_summary(s, p, why, sizeof why));
        fputs("</p>\n", f);
    }
    fputs("<p>expected <code>", f);
    esc(f, p->expected ? p->expected : "(none)");
    fputs("</code>", f);
    if (p->baselines > 1)
        fprintf(f, " (baseline %d of %d, the %s)", p->baseline_index + 1, p->baselines,
                p->status == NT_PAIR_PASS ? "one that matches" : "closest");
    fputs("<br>actual <code>", f);
    esc(f, p->actual ? p->actual : "(none)");
    fputs("</code></p>\n", f);
    if (p->status == NT_PAIR_PASS || p->status == NT_PAIR_FAIL)
        metrics_table(f, s, p);
    if (p->report_images[0] || p->report_images[1]) {
        fputs("<div class=\"controls\"><label>zoom <select class=\"zoom\">", f);
        for (int z = 1; z <= 32; z *= 2)
            fprintf(f, "<option value=\"%d\"%s>%d&times;</option>", z, z == 1 ? " selected" : "", z);
        fputs("</select></label> (nearest pixel: single pixels show as squares)</div>\n", f);
        views(f, p);
    }
    if (p->video)
        frame_strip(f, s, p);
    fputs("</section>\n", f);
}

nt_result nt_compare_report_write(nt_compare_set *s, nt_error *err)
{
    if (!s)
        return nt_error_set(err, NT_ERR_INPUT, "nt_compare_report_write: set is NULL");
    if (!s->report_stage || !s->report_dir)
        return nt_error_set(err, NT_ERR_INPUT, "nt_compare_report_write: the set was run without a report_dir");
    char path[4300];
    snprintf(path, sizeof path, "%s/.nutate-report", s->report_stage);
    FILE *f = fopen(path, "wb");
    if (!f || fputs("a report of nutate compare: nutate replaces this directory when it writes one again\n", f) < 0 ||
        fclose(f) != 0)
        return nt_error_set(err, NT_ERR_IO, "%s: cannot write", path);
    snprintf(path, sizeof path, "%s/index.html", s->report_stage);
    f = fopen(path, "wb");
    if (!f)
        return nt_error_set(err, NT_ERR_IO, "%s: cannot write", path);
    fprintf(f,
            "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">"
            "<meta name=\"generator\" content=\"nutate %s\"><title>nutate compare: %d of %d failed</title>\n"
            "<style>%s</style></head><body>\n<h1>nutate compare</h1>\n<p class=\"summary\"><code>",
            NUTATE_VERSION, s->count - s->passed, s->count, style);
    esc(f, s->expected_root);
    fputs("</code> (expected) against <code>", f);
    esc(f, s->actual_root);
    fprintf(f, "</code> (actual): %d pairs, %d passed, %d failed, %d unreadable; %.2f s on %d threads</p>\n", s->count,
            s->passed, s->failed, s->unreadable, s->seconds, s->jobs);
    int id = 0;
    for (int pass = 0; pass < 2; pass++)
        for (int i = 0; i < s->count; i++)
            if (bad(&s->pairs[i]) == (pass == 0))
                section(f, s, &s->pairs[i], ++id);
    fprintf(f, "<script>\n%s</script>\n</body></html>\n", script);
    if (ferror(f) | (fclose(f) != 0))
        return nt_error_set(err, NT_ERR_IO, "%s: write failed", path);
    return nt_compare_report_commit(s, err);
}
