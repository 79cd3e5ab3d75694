/* nutate — output helpers: loading FFmpeg and its log bridge, PNG-sequence patterns. */
#include "output_internal.h"

#include <ctype.h>
#include <pthread.h>
#include <stdio.h>
#include <string.h>

#include "av_api.h"

/* FFmpeg's default callback prints to stderr; this one hands the line to nt_log instead. */
static void av_log_bridge(void *avcl, int level, const char *fmt, va_list vl)
{
    if (level > AV_LOG_ERROR)
        return;
    char line[1024];
    int print_prefix = 1;
    nt_av.av_log_format_line2(avcl, level, fmt, vl, line, (int)sizeof line, &print_prefix);
    size_t len = strlen(line);
    while (len > 0 && (line[len - 1] == '\n' || line[len - 1] == '\r'))
        line[--len] = '\0';
    if (len > 0)
        nt_log(NT_LOG_WARN, "ffmpeg: %s", line);
}

static void av_log_install_once(void)
{
    nt_av.av_log_set_callback(av_log_bridge);
}

nt_result nt_output_av_init(nt_error *err)
{
    nt_result r = nt_av_load(err);
    if (r != NT_OK)
        return r;
    static pthread_once_t once = PTHREAD_ONCE_INIT;
    pthread_once(&once, av_log_install_once);
    return NT_OK;
}

const char *nt_output_av_err(int code, char *buf, size_t n)
{
    if (nt_av.av_strerror(code, buf, n) < 0)
        snprintf(buf, n, "error %d", code);
    return buf;
}

bool nt_frame_pattern_parse(const char *path, nt_frame_pattern *p)
{
    memset(p, 0, sizeof *p);
    int conversions = 0;
    size_t plen = 0, slen = 0;
    for (const char *s = path; *s; s++) {
        char c = *s;
        if (c == '%') {
            if (s[1] == '%') {
                s++;
            } else {
                /* %d or %0Nd (N: 1-2 digits) */
                const char *q = s + 1;
                int width = 0;
                if (*q == '0') {
                    q++;
                    int digits = 0;
                    while (isdigit((unsigned char)*q) && digits < 3) {
                        width = width * 10 + (*q - '0');
                        q++;
                        digits++;
                    }
                    if (digits == 0 || digits > 2 || width == 0)
                        return false;
                }
                if (*q != 'd' || ++conversions > 1)
                    return false;
                p->width = width;
                s = q;
                continue;
            }
        }
        if (conversions == 0) {
            if (plen + 1 >= sizeof p->prefix)
                return false;
            p->prefix[plen++] = c;
        } else {
            if (slen + 1 >= sizeof p->suffix)
                return false;
            p->suffix[slen++] = c;
        }
    }
    return conversions == 1;
}

bool nt_frame_pattern_format(const nt_frame_pattern *p, long index, char *buf, size_t n)
{
    int len = snprintf(buf, n, "%s%0*ld%s", p->prefix, p->width, index, p->suffix);
    return len > 0 && (size_t)len < n;
}
