/* nutate — a compare set as JUnit XML, the format CI test reporters read (Jenkins' JUnit
 * plugin, GitLab's unit test reports, GitHub's test-reporter actions; the schema they share is
 * tests/junit.xsd):
 *
 *   <testsuites name="nutate compare" tests="N" failures="F" errors="E" time="S">
 *     <testsuite name="nutate compare" tests= failures= errors= skipped="0" time= timestamp=>
 *       <testcase classname="EXPECTED-ROOT" name="PAIR" time="S"/>        passed
 *       <testcase ...><failure message="rmse 3.2 > 0.25, ..." type="...">  beyond a threshold,
 *         the metrics, the baseline, the diff's path</failure></testcase>  missing, extra, sizes
 *       <testcase ...><error message="..." type="unreadable">...</error></testcase>
 *
 * Written to a temporary beside the path and renamed into place (nutate/atomic_file.h). */
#include <stdio.h>
#include <string.h>
#include <time.h>

#include "compare_internal.h"
#include "nutate/atomic_file.h"

void nt_compare_xml_escape(FILE *f, const char *s)
{
    const unsigned char *c = (const unsigned char *)(s ? s : "");
    size_t left = strlen((const char *)c);
    while (*c) {
        int n = 1;
        switch (*c) {
        case '<': fputs("&lt;", f); break;
        case '>': fputs("&gt;", f); break;
        case '&': fputs("&amp;", f); break;
        case '"': fputs("&quot;", f); break;
        case '\'': fputs("&apos;", f); break;
        default:
            if (*c < 0x80) {
                if (*c < 0x20 && *c != '\t' && *c != '\n')
                    fputs("\xEF\xBF\xBD", f); /* U+FFFD: XML 1.0 has no other control characters */
                else
                    fputc(*c, f);
            } else if ((n = nt_utf8_sequence(c, left)) > 0) {
                fwrite(c, 1, (size_t)n, f);
            } else {
                fputs("\xEF\xBF\xBD", f); /* a byte of a file name that is not UTF-8 */
                n = 1;
            }
        }
        c += n, left -= (size_t)n;
    }
}

static void attr(FILE *f, const char *name, const char *value)
{
    fprintf(f, " %s=\"", name);
    nt_compare_xml_escape(f, value);
    fputc('"', f);
}

static void write_case(FILE *f, const nt_compare_set *s, const nt_compare_pair *p)
{
    fputs("    <testcase", f);
    attr(f, "classname", s->directories ? s->expected_root : "nutate compare");
    attr(f, "name", p->name);
    fprintf(f, " time=\"%.6f\"", p->seconds);
    if (p->status == NT_PAIR_PASS) {
        fputs("/>\n", f);
        return;
    }
    char summary[1024];
    nt_compare_pair_summary(s, p, summary, sizeof summary);
    const char *tag = p->status == NT_PAIR_UNREADABLE ? "error" : "failure";
    fprintf(f, ">\n      <%s", tag);
    char message[5400], buf[4200];
    const char *diff = nt_compare_pair_diff(s, p, buf, sizeof buf);
    snprintf(message, sizeof message, "%s%s%s", summary, diff ? "; diff: " : "", diff ? diff : "");
    attr(f, "message", message);
    attr(f, "type", nt_compare_status_name(p->status));
    fputs(">", f);
    fputs("expected: ", f);
    nt_compare_xml_escape(f, p->expected ? p->expected : "(none)");
    if (p->baselines > 1)
        fprintf(f, " (baseline %d of %d)", p->baseline_index + 1, p->baselines);
    fputs("\nactual: ", f);
    nt_compare_xml_escape(f, p->actual ? p->actual : "(none)");
    if (p->status == NT_PAIR_FAIL) {
        const nt_compare_metrics *m = &p->metrics;
        fprintf(f, "\nmax_diff %d, bad_pixels %lld (%.4f%%), rmse %.4f, psnr %.3f dB, ssim %.6f", m->max_diff,
                m->bad_pixels, 100 * m->bad_fraction, m->rmse, m->psnr, m->ssim);
        if (p->video)
            fprintf(f, " (worst frames; %lld compared)", p->video_metrics.frames);
    }
    fputs("\n", f);
    nt_compare_xml_escape(f, summary);
    if (diff) {
        fputs("\ndiff: ", f);
        nt_compare_xml_escape(f, diff);
    }
    fprintf(f, "\n</%s>\n    </testcase>\n", tag);
}

nt_result nt_compare_junit_write(const nt_compare_set *s, const char *path, nt_error *err)
{
    if (!s || !path)
        return nt_error_set(err, NT_ERR_INPUT, "nt_compare_junit_write: %s is NULL", !s ? "set" : "path");
    nt_atomic_file af = { 0 };
    nt_result r = nt_atomic_file_open(&af, path, err);
    if (r != NT_OK)
        return r;
    FILE *f = af.fp;
    int failures = s->failed, errors = s->unreadable;
    char stamp[32] = "1970-01-01T00:00:00";
    time_t now = time(NULL);
    struct tm tm;
    if (gmtime_r(&now, &tm))
        strftime(stamp, sizeof stamp, "%Y-%m-%dT%H:%M:%S", &tm);
    fprintf(f, "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    fprintf(f, "<testsuites name=\"nutate compare\" tests=\"%d\" failures=\"%d\" errors=\"%d\" time=\"%.6f\">\n",
            s->count, failures, errors, s->seconds);
    fprintf(f,
            "  <testsuite name=\"nutate compare\" tests=\"%d\" failures=\"%d\" errors=\"%d\" skipped=\"0\" "
            "time=\"%.6f\" timestamp=\"%s\"",
            s->count, failures, errors, s->seconds, stamp);
    attr(f, "hostname", "localhost");
    fputs(">\n    <properties>\n      <property name=\"expected\"", f);
    attr(f, "value", s->expected_root);
    fputs("/>\n      <property name=\"actual\"", f);
    attr(f, "value", s->actual_root);
    fputs("/>\n    </properties>\n", f);
    for (int i = 0; i < s->count; i++)
        write_case(f, s, &s->pairs[i]);
    fputs("  </testsuite>\n</testsuites>\n", f);
    if (ferror(f)) {
        nt_atomic_file_abort(&af);
        return nt_error_set(err, NT_ERR_IO, "%s: write failed", path);
    }
    return nt_atomic_file_commit(&af, err);
}
