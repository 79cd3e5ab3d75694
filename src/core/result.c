/* nutate — result codes, error messages, log callback. */
#include "nutate/result.h"

#include <stdio.h>
#include <string.h>

nt_result nt_error_setv(nt_error *err, nt_result code, const char *fmt, va_list ap)
{
    if (err) {
        err->code = code;
        vsnprintf(err->message, sizeof err->message, fmt, ap);
    }
    return code;
}

nt_result nt_error_set(nt_error *err, nt_result code, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    nt_error_setv(err, code, fmt, ap);
    va_end(ap);
    return code;
}

void nt_error_prefix(nt_error *err, const char *fmt, ...)
{
    if (!err)
        return;
    char prefix[256];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(prefix, sizeof prefix, fmt, ap);
    va_end(ap);
    /* Build "prefix: old" by hand: snprintf into a buffer of the same size would (rightly)
     * warn about truncation, and truncating is exactly what we want here. */
    char out[NT_ERROR_MESSAGE_MAX];
    size_t lp = strlen(prefix), lo = strnlen(err->message, sizeof err->message);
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
    }
    return "unknown";
}

static nt_log_fn g_log_fn;
static void *g_log_user;

void nt_log_set_callback(nt_log_fn fn, void *user)
{
    g_log_fn = fn;
    g_log_user = user;
}

void nt_log(nt_log_level level, const char *fmt, ...)
{
    if (!g_log_fn)
        return;
    char buf[1024];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(buf, sizeof buf, fmt, ap);
    va_end(ap);
    g_log_fn(level, buf, g_log_user);
}
