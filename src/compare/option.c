/* nutate — the threshold and counting options of `nutate compare` (docs/interface.md), parsed
 * and range-checked here so that every front end (the command, CMake's runner through it, a
 * program of one's own) applies the same rules. */
#include <math.h>
#include <string.h>

#include "compare_internal.h"
#include "nutate/format.h"

#define MAX_JOBS_OPTION 256

static nt_result number(const char *name, const char *value, double *x, nt_error *err)
{
    if (!value || !nt_parse_double(value, x))
        return nt_error_set(err, NT_ERR_INPUT, "%s needs a number, not '%s'", name, value ? value : "");
    return NT_OK;
}

nt_result nt_compare_option(nt_compare_set_def *def, const char *name, const char *value, int *consumed, nt_error *err)
{
    if (!def || !name || !consumed)
        return nt_error_set(err, NT_ERR_INPUT, "nt_compare_option: %s is NULL",
                            !def    ? "def"
                            : !name ? "name"
                                    : "consumed");
    *consumed = 1;
    nt_compare_limits *l = &def->limits;
    double x = 0;
    if (!strcmp(name, "--antialias")) {
        def->def.antialias = true;
        return NT_OK;
    }
    if (!strcmp(name, "--no-limits")) {
        def->def.max_pixels = 0;
        return NT_OK;
    }
    *consumed = 2;
    if (!strcmp(name, "--max-diff") || !strcmp(name, "--pixel-threshold")) {
        if (!value || !nt_parse_double(value, &x) || x < 0 || x > 255 || x != floor(x))
            return nt_error_set(err, NT_ERR_INPUT, "%s needs an integer 0-255, not '%s'", name, value ? value : "");
        if (name[2] == 'm')
            l->has_max_diff = true, l->max_diff = (int)x;
        else
            def->def.pixel_threshold = (int)x;
    } else if (!strcmp(name, "--max-bad-pixels")) {
        char buf[64];
        size_t n = value ? strlen(value) : 0;
        bool pct = n > 0 && n < sizeof buf && value[n - 1] == '%';
        if (pct)
            memcpy(buf, value, n - 1), buf[n - 1] = 0;
        if (!value || !nt_parse_double(pct ? buf : value, &x) || x < 0 || (pct && x > 100))
            return nt_error_set(err, NT_ERR_INPUT, "--max-bad-pixels needs a count or a percentage (0.5%%), not '%s'",
                                value ? value : "");
        l->has_max_bad = true, l->bad_is_fraction = pct, l->max_bad = pct ? x / 100.0 : x;
    } else if (!strcmp(name, "--max-rmse")) {
        if (number(name, value, &x, err) != NT_OK || x < 0)
            return nt_error_set(err, NT_ERR_INPUT, "--max-rmse must be a number >= 0, not '%s'", value ? value : "");
        l->has_max_rmse = true, l->max_rmse = x;
    } else if (!strcmp(name, "--min-psnr")) {
        if (number(name, value, &x, err) != NT_OK)
            return NT_ERR_INPUT;
        l->has_min_psnr = true, l->min_psnr = x;
    } else if (!strcmp(name, "--min-ssim")) {
        if (number(name, value, &x, err) != NT_OK || x < -1 || x > 1)
            return nt_error_set(err, NT_ERR_INPUT, "--min-ssim must be in -1..1, not '%s'", value ? value : "");
        l->has_min_ssim = true, l->min_ssim = x;
    } else if (!strcmp(name, "--jobs") || !strcmp(name, "-j")) {
        if (!value || !nt_parse_double(value, &x) || x < 1 || x > MAX_JOBS_OPTION || x != floor(x))
            return nt_error_set(err, NT_ERR_INPUT, "%s needs a whole number of threads 1-%d, not '%s'", name,
                                MAX_JOBS_OPTION, value ? value : "");
        def->jobs = (int)x;
    } else {
        *consumed = 0;
    }
    return NT_OK;
}
