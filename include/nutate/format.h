/* nutate — numbers as text for the files the library and the command write (CSV).
 * Owner: core. */
#ifndef NUTATE_FORMAT_H
#define NUTATE_FORMAT_H

#include <stddef.h>

#include "nutate/export.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The room nt_format_double needs at most: sign, 17 digits, point, "e-308", NUL. */
#define NT_FORMAT_DOUBLE_MAX 32

/* Writes v as the first of %.15g, %.16g and %.17g that strtod reads back to exactly v: the
 * fewest significant digits (0.1 is "0.1", not "0.10000000000000001"; 17 significant digits always suffice for a double),
 * in the C locale's notation as printf writes it ("1e-05", "-0", "inf", "nan"). Returns the
 * length, as snprintf does (the text is truncated, NUL-terminated, when size is too small;
 * NT_FORMAT_DOUBLE_MAX is always enough). */
NT_API int nt_format_double(char *buf, size_t size, double v);

#ifdef __cplusplus
}
#endif

#endif
