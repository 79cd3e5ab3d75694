/* nutate — result codes and error messages.
 *
 * Every library function that can fail returns an nt_result and, when given
 * an nt_error, fills it with a one-line message. The library never prints and
 * never exits: the caller decides what to show and what to do; the command's
 * exit codes are the command's (src/cli/common.c, nt_cli_exit_code).
 * Owner: the core module.
 * Threads: any thread; the log callback and its argument are set and read under one lock, and
 * the callback runs on the logging thread. */
#ifndef NUTATE_RESULT_H
#define NUTATE_RESULT_H

#include <stdarg.h>
#include <stddef.h>

#include "nutate/export.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef enum nt_result {
    NT_OK = 0,
    NT_ERR_INPUT,      /* bad input: scenario, argument, unreadable input file, unwritable output path (exit 2) */
    NT_ERR_IO,         /* disk failure while running (exit 3) */
    NT_ERR_GL,         /* rendering context or GL failure (exit 3) */
    NT_ERR_ENCODE,     /* encoder or muxer failure (exit 3) */
    NT_ERR_NOMEM,      /* out of memory (exit 3) */
    NT_ERR_NUMERIC,    /* integrator failure: step size underflow, non-finite state (exit 3) */
    NT_ERR_INTERNAL,   /* a bug: should never happen (exit 3) */
    NT_ERR_INTERRUPTED /* stopped on request (nt_sim_set_cancel: a signal), nothing finished
                        * (exit 130; the command uses 128 + the signal's number) */
} nt_result;

/* Descriptors (nt_*_def) follow one zero-initialisation policy: a field left 0, false or NULL
 * takes its documented default, never an extreme (a zeroed nt_video_def is not lossless, a
 * zeroed size is the default size). Start from nt_*_def_default() and set what differs with
 * designated initialisers; a field whose 0 is a real value says so in its comment. */

#define NT_ERROR_MESSAGE_MAX 768

typedef struct nt_error {
    nt_result code;
    char message[NT_ERROR_MESSAGE_MAX];
} nt_error;

/* Fills err (may be NULL) with code and a printf-style message (fmt NULL: an empty one);
 * returns code. The message is kept printable and one line whatever the input it quotes:
 * control characters (newlines, ESC, ...) and bytes that are not UTF-8 are written as \xNN
 * (nt_text_escape), and a message longer than NT_ERROR_MESSAGE_MAX is cut visibly, ending in
 * "…". */
NT_API nt_result nt_error_set(nt_error *err, nt_result code, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;
NT_API nt_result nt_error_setv(nt_error *err, nt_result code, const char *fmt, va_list ap);
#ifdef __clang_analyzer__
/* For the static analyzer (scripts/check-tidy), which does not see into result.c: the call
 * returns its code, so `r = nt_error_set(err, NT_ERR_NOMEM, ...)` leaves r an error. */
#define nt_error_set(err, code, ...) (nt_error_set((err), (code), __VA_ARGS__), (code))
#endif

/* Copies `src` to `dest` (size > 0, always terminated) with every control character (below
 * 0x20, and 0x7f) and every byte that is not part of valid UTF-8 written as \xNN; cut at a
 * character boundary with "…" when it does not fit. Returns the length written. */
NT_API size_t nt_text_escape(char *dest, size_t size, const char *src);
/* Length of the valid UTF-8 sequence at s (1-4), 0 when s does not start one (overlong forms,
 * surrogates and code points above U+10FFFF are invalid). `avail`: bytes readable at s. */
NT_API int nt_utf8_sequence(const unsigned char *s, size_t avail);

/* Prepends "prefix: " to an existing message (for adding context upwards). */
NT_API void nt_error_prefix(nt_error *err, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;

/* Short name of a result code, e.g. "bad input". */
NT_API const char *nt_result_string(nt_result r);

/* Logging: the library reports progress and warnings through a callback the application sets. */
typedef enum nt_log_level { NT_LOG_DEBUG, NT_LOG_INFO, NT_LOG_WARN } nt_log_level;
typedef void (*nt_log_fn)(nt_log_level level, const char *message, void *user);
NT_API void nt_log_set_callback(nt_log_fn fn, void *user);
NT_API void nt_log(nt_log_level level, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;

#ifdef __cplusplus
}
#endif
#endif
