/* nutate compare EXPECTED ACTUAL — image (PNG) or video regression comparison.
 * Exit 0 within every threshold, 1 beyond any, 2 for bad input (docs/interface.md). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli/cli.h"
#include "cli/compare_report.h"
#include "nutate/atomic_file.h"
#include "nutate/compare.h"
#include "nutate/png.h"

static const char usage[] =
    "usage: nutate compare EXPECTED ACTUAL [options]\n"
    "Compares two PNG images, or two videos frame by frame. Exit 0 when within every threshold\n"
    "(with none given: identical pixels), 1 when beyond any, 2 for bad input.\n"
    "\n"
    "thresholds:\n"
    "  --max-diff N          largest channel difference, 0-255 (R, G, B, A)\n"
    "  --max-bad-pixels N|P% pixels differing by more than --pixel-threshold (count, or percent)\n"
    "  --max-rmse X          root mean square difference over R, G, B, 0-255\n"
    "  --min-psnr DB         PSNR over R, G, B in dB (videos: the worst frame's)\n"
    "  --min-ssim S          SSIM on luma, 11x11 Gaussian window (videos: the worst frame's)\n"
    "options:\n"
    "  --pixel-threshold N   a pixel is bad when a channel differs by more than N (default 16)\n"
    "  --antialias           do not count pixels that look like antialiased edges as bad\n"
    "  --diff OUT.png        write a difference image (videos: of the worst frame); never one\n"
    "                        of the inputs\n"
    "  --no-limits           decode images and frames over 8192 x 8192 px (up to 16384 a side)\n"
    "  --json                print the metrics as one JSON object\n"
    "  --quiet               print nothing; the exit status tells\n"
    "Metrics and defaults: docs/compare.md.\n";

/* First 8 bytes are the PNG signature. Returns 1 PNG, 0 not, -1 unreadable. */
static int is_png(const char *path)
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

static int compare_pngs(const nt_cmp_options *o)
{
    nt_error err = { 0 };
    nt_image a = { 0 }, b = { 0 };
    int rc = 0;
    long long limit = o->def.max_pixels;
    if (nt_png_read_limit(o->expected, limit, &a, &err) != NT_OK ||
        nt_png_read_limit(o->actual, limit, &b, &err) != NT_OK) {
        rc = nt_cli_usage_error("compare", "%s", err.message);
        goto done;
    }
    if (a.width != b.width || a.height != b.height) {
        rc = nt_cli_usage_error("compare", "different sizes: %s is %dx%d, %s is %dx%d", o->expected,
                                a.width, a.height, o->actual, b.width, b.height);
        goto done;
    }
    nt_compare_metrics m;
    if (nt_compare_images(&a, &b, &o->def, &m, &err) != NT_OK) {
        rc = nt_cli_fail(&err);
        goto done;
    }
    nt_compare_verdict v = nt_compare_judge(&m, &o->limits);
    if (o->diff_path) {
        nt_image d = { 0 };
        nt_cli_output_begin();
        bool bad = nt_compare_diff_image(&a, &b, &o->def, &d, &err) != NT_OK ||
                   nt_png_write(o->diff_path, &d, &err) != NT_OK;
        nt_cli_output_end();
        if (bad) {
            nt_image_destroy(&d);
            rc = nt_cli_fail(&err);
            goto done;
        }
        nt_image_destroy(&d);
    }
    nt_cmp_report_image(o, &m, &v);
    rc = v.all ? 0 : 1;
done:
    nt_image_destroy(&a);
    nt_image_destroy(&b);
    return rc;
}

int nt_cli_compare(int argc, char **argv)
{
    nt_cmp_options o = { .def = nt_compare_def_default(), .limits = nt_compare_limits_default() };
    const char *pos[2];
    int npos = 0;
    bool operands_only = false; /* after "--" */
    for (int i = 1; i < argc; i++) {
        char a[64];
        const char *eq = operands_only ? NULL : nt_cli_option_split(argv[i], a, sizeof a);
        const char *val = eq ? eq : i + 1 < argc ? argv[i + 1] : NULL;
        int next = eq ? 0 : 1; /* argv entries a value takes */
        double x;
        if (operands_only || (argv[i][0] != '-' || !argv[i][1])) {
            if (npos == 2)
                return nt_cli_usage_error("compare", "takes two files, EXPECTED and ACTUAL; '%s' is a third", argv[i]);
            pos[npos++] = argv[i];
        } else if (eq && (!strcmp(a, "--json") || !strcmp(a, "--quiet") || !strcmp(a, "--antialias") ||
                          !strcmp(a, "--no-limits") || !strcmp(a, "--help"))) {
            return nt_cli_usage_error("compare", "%s takes no value", a);
        } else if (!strcmp(a, "--")) {
            operands_only = true;
        } else if (!strcmp(a, "--help") || !strcmp(a, "-h")) {
            fputs(usage, stdout);
            return 0;
        } else if (!strcmp(a, "--json")) {
            o.json = true;
        } else if (!strcmp(a, "--quiet") || !strcmp(a, "-q")) {
            o.quiet = true;
        } else if (!strcmp(a, "--antialias")) {
            o.def.antialias = true;
        } else if (!strcmp(a, "--no-limits")) {
            o.def.max_pixels = 0;
        } else if (!strcmp(a, "--diff")) {
            if (!val)
                return nt_cli_usage_error("compare", "--diff needs a file name");
            o.diff_path = val;
            i += next;
        } else if (!strcmp(a, "--max-diff") || !strcmp(a, "--pixel-threshold")) {
            if (!nt_parse_double(val, &x) || x < 0 || x > 255 || x != floor(x))
                return nt_cli_usage_error("compare", "%s needs an integer 0-255, not '%s'", a, val ? val : "");
            if (a[2] == 'm')
                o.limits.has_max_diff = true, o.limits.max_diff = (int)x;
            else
                o.def.pixel_threshold = (int)x;
            i += next;
        } else if (!strcmp(a, "--max-bad-pixels")) {
            char buf[64];
            size_t n = val ? strlen(val) : 0;
            bool pct = n > 0 && n < sizeof buf && val[n - 1] == '%';
            if (pct) {
                memcpy(buf, val, n - 1);
                buf[n - 1] = 0;
            }
            if (!nt_parse_double(pct ? buf : val, &x) || x < 0 || (pct && x > 100))
                return nt_cli_usage_error("compare", "--max-bad-pixels needs a count or a percentage (0.5%%), not '%s'",
                                          val ? val : "");
            o.limits.has_max_bad = true;
            o.limits.bad_is_fraction = pct;
            o.limits.max_bad = pct ? x / 100.0 : x;
            i += next;
        } else if (!strcmp(a, "--max-rmse") || !strcmp(a, "--min-psnr") || !strcmp(a, "--min-ssim")) {
            if (!nt_parse_double(val, &x))
                return nt_cli_usage_error("compare", "%s needs a number, not '%s'", a, val ? val : "");
            if (a[2] == 'm' && a[3] == 'a') {
                if (x < 0)
                    return nt_cli_usage_error("compare", "--max-rmse must be >= 0");
                o.limits.has_max_rmse = true, o.limits.max_rmse = x;
            } else if (!strcmp(a, "--min-psnr")) {
                o.limits.has_min_psnr = true, o.limits.min_psnr = x;
            } else {
                if (x < -1 || x > 1)
                    return nt_cli_usage_error("compare", "--min-ssim must be in -1..1");
                o.limits.has_min_ssim = true, o.limits.min_ssim = x;
            }
            i += next;
        } else {
            return nt_cli_usage_error("compare", "unknown option '%s'", argv[i]);
        }
    }
    if (npos != 2)
        return nt_cli_usage_error("compare", "needs two files, EXPECTED and ACTUAL");
    o.expected = pos[0];
    o.actual = pos[1];
    if (o.diff_path) {
        /* Checked before anything is decoded; and never over an input. */
        nt_error err = { 0 };
        int rc = nt_cli_check_output(o.diff_path);
        if (rc)
            return rc;
        if (nt_output_check_distinct("--diff", o.diff_path, "EXPECTED", o.expected, &err) != NT_OK ||
            nt_output_check_distinct("--diff", o.diff_path, "ACTUAL", o.actual, &err) != NT_OK)
            return nt_cli_usage_error("compare", "%s", err.message);
    }
    int ka = is_png(o.expected), kb = is_png(o.actual);
    if (ka < 0 || kb < 0)
        return nt_cli_usage_error("compare", "%s: cannot open", ka < 0 ? o.expected : o.actual);
    if (ka && kb)
        return compare_pngs(&o);
    if (ka != kb)
        return nt_cli_usage_error("compare", "%s is a PNG image but %s is not: compare two images or two videos",
                                  ka ? o.expected : o.actual, ka ? o.actual : o.expected);
    return nt_cmp_videos(&o);
}
