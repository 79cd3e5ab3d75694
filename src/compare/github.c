/* nutate — a compare set as GitHub Actions workflow commands: one
 *   ::error file=PATH,title=nutate compare NAME::WHY
 * line per pair that did not pass, which the runner turns into an annotation on PATH (the actual
 * file; the baseline for a missing one). The runner's escapes: in the message %, CR and LF as
 * %25, %0D, %0A; in a property also : and , as %3A and %2C. */
#include <stdio.h>

#include "compare_internal.h"

static void escape(FILE *f, const char *s, bool property)
{
    for (const char *c = s ? s : ""; *c; c++) {
        if (*c == '%')
            fputs("%25", f);
        else if (*c == '\r')
            fputs("%0D", f);
        else if (*c == '\n')
            fputs("%0A", f);
        else if (property && *c == ':')
            fputs("%3A", f);
        else if (property && *c == ',')
            fputs("%2C", f);
        else
            fputc(*c, f);
    }
}

nt_result nt_compare_github_write(const nt_compare_set *s, FILE *f, nt_error *err)
{
    if (!s || !f)
        return nt_error_set(err, NT_ERR_INPUT, "nt_compare_github_write: %s is NULL", !s ? "set" : "f");
    char summary[1024];
    for (int i = 0; i < s->count; i++) {
        const nt_compare_pair *p = &s->pairs[i];
        if (p->status == NT_PAIR_PASS)
            continue;
        fputs("::error file=", f);
        escape(f, p->actual ? p->actual : p->expected, true);
        fputs(",title=", f);
        char title[600];
        snprintf(title, sizeof title, "nutate compare %s", p->name);
        escape(f, title, true);
        fputs("::", f);
        escape(f, nt_compare_pair_summary(s, p, summary, sizeof summary), false);
        char buf[4200];
        const char *diff = nt_compare_pair_diff(s, p, buf, sizeof buf);
        if (diff) {
            fputs(" (diff: ", f);
            escape(f, diff, false);
            fputc(')', f);
        }
        fputc('\n', f);
    }
    return ferror(f) ? nt_error_set(err, NT_ERR_IO, "compare: writing the annotations failed") : NT_OK;
}
