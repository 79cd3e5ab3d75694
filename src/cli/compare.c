/* nutate compare EXPECTED ACTUAL — two images, two videos, or two directories of them: the
 * arguments, then nt_compare_set_run and its writers (nutate/compare_set.h). Exit 0 within every
 * threshold, 1 beyond any (or a file missing), 2 bad input, 3 a file of a directory unreadable. */
#include <stdio.h>
#include <string.h>
#ifdef __GLIBC__
#include <malloc.h>
#endif

#include "cli/cli.h"
#include "nutate/atomic_file.h"
#include "nutate/compare_set.h"

static const char usage[] =
    "usage: nutate compare EXPECTED ACTUAL [options]\n"
    "Compares two PNG images, two videos frame by frame, or two directories of them (paired by\n"
    "relative path). Exit 0 when within every threshold (with none given: identical pixels), 1 when\n"
    "beyond any or a file is missing or extra, 2 for bad usage, 3 when a file of a directory cannot\n"
    "be read.\n\nthresholds:\n"
    "  --max-diff N          largest channel difference, 0-255 (R, G, B, A)\n"
    "  --max-bad-pixels N|P% pixels differing by more than --pixel-threshold (count, or percent)\n"
    "  --max-rmse X          root mean square difference over R, G, B, 0-255\n"
    "  --min-psnr DB         PSNR over R, G, B in dB (videos: the worst frame's)\n"
    "  --min-ssim S          SSIM on luma, 11x11 Gaussian window (videos: the worst frame's)\n"
    "options:\n"
    "  --pixel-threshold N   a pixel is bad when a channel differs by more than N (default 16)\n"
    "  --antialias           do not count pixels that look like antialiased edges as bad\n"
    "  --baseline FILE       another valid baseline for EXPECTED (repeatable): any one may match\n"
    "  --diff OUT.png        write a difference image (videos: of the worst frame); two files only\n"
    "  --report DIR          write DIR/index.html: expected | actual | diff, slider, zoom, metrics\n"
    "  --junit FILE          write JUnit XML for CI test reporters (one testcase per pair)\n"
    "  --github              print GitHub Actions ::error annotations for the pairs that fail\n"
    "  --jobs N, -j N        compare N pairs at once (default: the processors)\n"
    "  --no-limits           decode images and frames over 8192 x 8192 px (up to 16384 a side)\n"
    "  --json                print the metrics as JSON\n"
    "  --quiet               print nothing; the exit status tells\n"
    "Metrics, defaults, the report: docs/compare.md.\n";

typedef struct outputs {
    const char *junit, *baselines[NT_COMPARE_MAX_BASELINES];
    int nbase;
    bool json, quiet, github;
} outputs;

static int parse(int argc, char **argv, nt_compare_set_def *d, outputs *o, const char **pos)
{
    int npos = 0;
    bool operands_only = false; /* after "--" */
    for (int i = 1; i < argc; i++) {
        char a[64];
        const char *eq = operands_only ? NULL : nt_cli_option_split(argv[i], a, sizeof a);
        const char *val = eq ? eq : i + 1 < argc ? argv[i + 1] : NULL;
        int next = eq ? 0 : 1; /* argv entries a value takes */
        nt_error err = { 0 };
        int used = 0;
        if (operands_only || argv[i][0] != '-' || !argv[i][1]) {
            if (npos == 2)
                return nt_cli_usage_error("compare",
                                          "takes two files or directories, EXPECTED and ACTUAL; '%s' is "
                                          "a third",
                                          argv[i]);
            pos[npos++] = argv[i];
        } else if (!strcmp(a, "--")) {
            operands_only = true;
        } else if (eq && (!strcmp(a, "--json") || !strcmp(a, "--quiet") || !strcmp(a, "--github") ||
                          !strcmp(a, "--antialias") || !strcmp(a, "--no-limits") || !strcmp(a, "--help"))) {
            return nt_cli_usage_error("compare", "%s takes no value", a);
        } else if (!strcmp(a, "--help") || !strcmp(a, "-h")) {
            fputs(usage, stdout);
            return -1;
        } else if (!strcmp(a, "--json") || !strcmp(a, "--quiet") || !strcmp(a, "-q") || !strcmp(a, "--github")) {
            *(a[2] == 'j' ? &o->json : a[2] == 'g' ? &o->github : &o->quiet) = true;
        } else if (!strcmp(a, "--diff") || !strcmp(a, "--report") || !strcmp(a, "--junit") ||
                   !strcmp(a, "--baseline")) {
            if (!val)
                return nt_cli_usage_error("compare", "%s needs a %s", a, a[2] == 'r' ? "directory" : "file name");
            if (a[2] == 'b' && o->nbase == NT_COMPARE_MAX_BASELINES - 1)
                return nt_cli_usage_error("compare", "at most %d --baseline", NT_COMPARE_MAX_BASELINES - 1);
            *(a[2] == 'd'   ? &d->diff
              : a[2] == 'r' ? &d->report_dir
              : a[2] == 'j' ? &o->junit
                            : &o->baselines[o->nbase++]) = val;
            i += next;
        } else if (nt_compare_option(d, a, val, &used, &err) != NT_OK) {
            return nt_cli_usage_error("compare", "%s", err.message);
        } else if (used == 0) {
            return nt_cli_usage_error("compare", "unknown option '%s'", argv[i]);
        } else {
            i += used == 2 ? next : 0;
        }
    }
    if (npos != 2)
        return nt_cli_usage_error("compare", "needs two files or directories, EXPECTED and ACTUAL");
    d->expected = pos[0], d->actual = pos[1];
    d->alternates = o->baselines, d->alternate_count = o->nbase;
    nt_error err = { 0 };
    const char *outs[2] = { d->diff, o->junit }, *names[2] = { "--diff", "--junit" };
    for (int k = 0; k < 2; k++) { /* checked before anything is decoded; and never over an input */
        int rc = outs[k] ? nt_cli_check_output(outs[k]) : 0;
        if (rc)
            return rc;
        if (outs[k] && (nt_output_check_distinct(names[k], outs[k], "EXPECTED", d->expected, &err) != NT_OK ||
                        nt_output_check_distinct(names[k], outs[k], "ACTUAL", d->actual, &err) != NT_OK))
            return nt_cli_usage_error("compare", "%s", err.message);
    }
    return 0;
}

int nt_cli_compare(int argc, char **argv)
{
    nt_compare_set_def d = nt_compare_set_def_default();
    outputs o = { 0 };
    const char *pos[2] = { 0 };
    int rc = parse(argc, argv, &d, &o, pos);
    if (rc)
        return rc < 0 ? 0 : rc;
#ifdef __GLIBC__
    /* Pair after pair needs the same large buffers (images, luma): keep freed ones for reuse
     * instead of giving them back to the kernel and faulting fresh zeroed pages in again (on a
     * VM that was a third of the time of a directory of 1280x720 pairs; bench/compare_dirs.sh). */
    mallopt(M_MMAP_THRESHOLD, 256 << 20);
    mallopt(M_TRIM_THRESHOLD, 512 << 20);
#endif
    nt_error err = { 0 };
    nt_compare_set *set = NULL;
    nt_cli_output_begin(); /* a Ctrl-C stops the workers after their pair; nothing is left half-written */
    nt_result r = nt_compare_set_run(&d, &set, &err);
    const nt_compare_pair *one = set && !set->directories && set->count == 1 ? &set->pairs[0] : NULL;
    if (r == NT_OK && one && one->status != NT_PAIR_PASS && one->status != NT_PAIR_FAIL)
        r = nt_error_set(&err, NT_ERR_INPUT, "%s", one->message); /* two files: bad input, as ever */
    if (r == NT_OK && d.report_dir)
        r = nt_compare_report_write(set, &err);
    if (r == NT_OK && o.junit)
        r = nt_compare_junit_write(set, o.junit, &err);
    nt_cli_output_end();
    if (r == NT_OK && one && one->message[0])
        fprintf(stderr, "nutate compare: %s\n", one->message); /* different frame counts */
    for (int i = 0; r == NT_OK && set && set->directories && i < set->count; i++)
        if (set->pairs[i].status == NT_PAIR_UNREADABLE)
            fprintf(stderr, "nutate compare: %s: %s\n", set->pairs[i].name, set->pairs[i].message);
    if (r == NT_OK && !o.quiet)
        r = o.json ? nt_compare_json_write(set, stdout, &err) : nt_compare_text_write(set, stdout, &err);
    if (r == NT_OK && o.github)
        r = nt_compare_github_write(set, stdout, &err);
    rc = r == NT_ERR_INTERRUPTED   ? nt_cli_interrupt_fail(d.report_dir ? d.report_dir : o.junit)
         : r == NT_ERR_INPUT       ? nt_cli_usage_error("compare", "%s", err.message)
         : r != NT_OK              ? nt_cli_fail(&err)
         : !set || set->unreadable ? 3
                                   : set->failed > 0;
    nt_compare_set_destroy(set);
    return rc;
}
