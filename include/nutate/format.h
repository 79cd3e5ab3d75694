/* nutate — numbers as text: written for the files the library and the command write (CSV), and
 * read, by one parser, from scenario files, --set values and the command's options.
 * Owner: the core module. Threads: any (no shared state). */
#ifndef NUTATE_FORMAT_H
#define NUTATE_FORMAT_H

#include <stdbool.h>
#include <stddef.h>

#include "nutate/export.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The room nt_format_double needs at most: sign, 17 digits, point, "e-308", NUL. */
#define NT_FORMAT_DOUBLE_MAX 32

/* Writes v in the fewest significant digits that strtod reads back to exactly v, the nearest
 * such decimal when several are as short (0.1 is "0.1", not "0.10000000000000001"; at most 17),
 * laid out as printf's %.15g would write those digits (%.16g, %.17g for 16, 17 digits), in the
 * C locale's notation ("1e-05", "-0", "5e-324", "inf", "nan"). No printf, no strtod, no locale:
 * safe and fast from any thread. Returns the
 * length, as snprintf does (the text is truncated, NUL-terminated, when size is too small;
 * NT_FORMAT_DOUBLE_MAX is always enough). */
NT_API int nt_format_double(char *buf, size_t size, double v);

/* How reading a number went. */
typedef enum nt_parse_status {
    NT_PARSE_OK,
    NT_PARSE_NOT_A_NUMBER, /* nothing a number starts with, or text right after it */
    NT_PARSE_NOT_FINITE    /* inf, nan, or out of a double's range (over- or underflow) */
} nt_parse_status;

/* Reads one number at s (strtod's syntax, C locale) and sets *end past it. The number must end
 * at the string's end, at white space or at one of the characters in `stops` (NULL: none). */
NT_API nt_parse_status nt_parse_double_at(const char *s, const char *stops, const char **end, double *out);
/* A whole string as one finite number; false (out untouched) when it is not one. */
NT_API bool nt_parse_double(const char *s, double *out);
/* A whole string as a decimal int; false when it is not one or out of int's range. */
NT_API bool nt_parse_int(const char *s, int *out);

#ifdef __cplusplus
}
#endif

#endif
