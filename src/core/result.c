/* nutate — result codes, error messages, log callback. */
#include "nutate/result.h"

#include <pthread.h>
#include <stdio.h>
#include <string.h>

int nt_utf8_sequence(const unsigned char *s, size_t avail)
{
    if (!s || avail == 0)
        return 0;
    unsigned c = s[0];
    if (c < 0x80)
        return 1;
    int n;
    unsigned min, cp;
    if (c >= 0xC2 && c <= 0xDF) {
        n = 2, min = 0x80, cp = c & 0x1F;
    } else if (c >= 0xE0 && c <= 0xEF) {
        n = 3, min = 0x800, cp = c & 0x0F;
    } else if (c >= 0xF0 && c <= 0xF4) {
        n = 4, min = 0x10000, cp = c & 0x07;
    } else {
        return 0; /* a continuation byte, C0/C1 (always overlong) or F5..FF */
    }
    if (avail < (size_t)n)
        return 0;
    for (int i = 1; i < n; i++) {
        if ((s[i] & 0xC0) != 0x80)
            return 0;
        cp = (cp << 6) | (s[i] & 0x3F);
    }
    if (cp < min || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF))
        return 0;
    return n;
}

size_t nt_text_escape(char *dest, size_t size, const char *src)
{
    static const char ellipsis[] = "\xe2\x80\xa6"; /* U+2026 HORIZONTAL ELLIPSIS */
    const size_t keep = sizeof ellipsis - 1;
    if (!dest || size == 0)
        return 0;
    if (!src) {
        dest[0] = 0;
        return 0;
    }
    const unsigned char *s = (const unsigned char *)src;
    size_t avail = strlen(src), n = 0;
    while (avail > 0) {
        int len = nt_utf8_sequence(s, avail);
        char piece[8];
        size_t plen;
        if (len == 0 || s[0] < 0x20 || s[0] == 0x7F) {
            snprintf(piece, sizeof piece, "\\x%02x", s[0]);
            plen = 4;
            len = 1;
        } else {
            memcpy(piece, s, (size_t)len);
            plen = (size_t)len;
        }
        /* Room for this piece and, unless it is the last, for the ellipsis after it. */
        size_t need = plen + ((size_t)len < avail ? keep : 0);
        if (n + need + 1 > size) {
            if (n + keep + 1 <= size) {
                memcpy(dest + n, ellipsis, keep);
                n += keep;
            }
            break;
        }
        memcpy(dest + n, piece, plen);
        n += plen;
        s += len;
        avail -= (size_t)len;
    }
    dest[n] = 0;
    return n;
}

nt_result nt_error_setv(nt_error *err, nt_result code, const char *fmt, va_list ap)
{
    if (err) {
        /* Format in full first (messages quote input, which may be long), then escape and
         * cut into the message: one place keeps every message printable. */
        char full[4 * NT_ERROR_MESSAGE_MAX] = "";
        if (fmt)
            vsnprintf(full, sizeof full, fmt, ap);
        err->code = code;
        nt_text_escape(err->message, sizeof err->message, full);
    }
    return code;
}

/* The name in parentheses: result.h's macro for the static analyzer is not expanded here. */
nt_result(nt_error_set)(nt_error *err, nt_result code, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    nt_error_setv(err, code, fmt, ap);
    va_end(ap);
    return code;
}

void nt_error_prefix(nt_error *err, const char *fmt, ...)
{
    if (!err || !fmt)
        return;
    char raw[1024], prefix[256];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(raw, sizeof raw, fmt, ap);
    va_end(ap);
    size_t lp = nt_text_escape(prefix, sizeof prefix, raw); /* prefixes quote input (paths) as messages do */
    /* Build "prefix: old" by hand: snprintf into a buffer of the same size would (rightly)
     * warn about truncation, and truncating is exactly what we want here. */
    char out[NT_ERROR_MESSAGE_MAX];
    size_t lo = strnlen(err->message, sizeof err->message);
    size_t cap = sizeof out - 1, n = 0;
    for (size_t i = 0; i < lp && n < cap; i++)
        out[n++] = prefix[i];
    for (size_t i = 0; i < 2 && n < cap; i++)
        out[n++] = ": "[i];
    for (size_t i = 0; i < lo && n < cap; i++)
        out[n++] = err->message[i];
    out[n] = 0;
    memcpy(err->message, out, n + 1);
}

const char *nt_result_string(nt_result r)
{
    switch (r) {
    case NT_OK: return "ok";
    case NT_ERR_INPUT: return "bad input";
    case NT_ERR_IO: return "i/o failure";
    case NT_ERR_GL: return "rendering failure";
    case NT_ERR_ENCODE: return "encoder failure";
    case NT_ERR_NOMEM: return "out of memory";
    case NT_ERR_NUMERIC: return "numerical failure";
    case NT_ERR_INTERNAL: return "internal error";
    case NT_ERR_INTERRUPTED: return "interrupted";
    }
    return "unknown";
}

/* The callback and its argument, set and read as a pair under one lock: any thread may log
 * while another sets them. The callback itself runs outside the lock, on the logging thread. */
static nt_log_fn g_log_fn;
static void *g_log_user;
static pthread_mutex_t g_log_lock = PTHREAD_MUTEX_INITIALIZER;

void nt_log_set_callback(nt_log_fn fn, void *user)
{
    pthread_mutex_lock(&g_log_lock);
    g_log_fn = fn;
    g_log_user = user;
    pthread_mutex_unlock(&g_log_lock);
}

void nt_log(nt_log_level level, const char *fmt, ...)
{
    pthread_mutex_lock(&g_log_lock);
    nt_log_fn fn = g_log_fn;
    void *user = g_log_user;
    pthread_mutex_unlock(&g_log_lock);
    if (!fn || !fmt)
        return;
    char buf[1024];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(buf, sizeof buf, fmt, ap);
    va_end(ap);
    fn(level, buf, user);
}
