/* nutate compare — private to the verb: its options and its report (text or JSON). */
#ifndef NT_CLI_COMPARE_REPORT_H
#define NT_CLI_COMPARE_REPORT_H

#include <stdbool.h>

#include "nutate/compare.h"

typedef struct nt_cmp_options {
    const char *expected, *actual;
    const char *diff_path;   /* --diff, or NULL */
    bool json, quiet;
    nt_compare_def def;
    nt_compare_limits limits;
} nt_cmp_options;

/* Prints the report of an image comparison on stdout (nothing with --quiet). */
void nt_cmp_report_image(const nt_cmp_options *o, const nt_compare_metrics *m, const nt_compare_verdict *v);

/* Compares two videos and prints the report; returns the exit code (compare_video.c). */
int nt_cmp_videos(const nt_cmp_options *o);

#endif
