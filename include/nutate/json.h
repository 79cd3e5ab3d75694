/* nutate — JSON out: what `info --json` and `compare --json` write (docs/interface.md).
 * Owner: the output module.
 *
 * Strings are always valid UTF-8, whatever bytes they were given: '"', '\' and control bytes are
 * escaped, well-formed UTF-8 sequences pass through, and every byte that is not part of one (a
 * Latin-1 title, a truncated sequence, an overlong form, a surrogate) becomes U+FFFD, escaped.
 * Numbers that are not finite are null (JSON has no inf or NaN); -0 is written as 0.
 *
 * The structured writer pretty-prints objects, one member a line indented by two spaces a level:
 *
 *   nt_json j = nt_json_def_default(stdout);
 *   nt_json_open(&j, NULL, '{'); nt_json_num(&j, "mass", 12.5); nt_json_close(&j, '}');
 * Threads: any thread, one at a time per nt_json (and its FILE). */
#ifndef NUTATE_JSON_H
#define NUTATE_JSON_H

#include <stdbool.h>
#include <stdio.h>

#include "nutate/export.h"
#include "nutate/vecmath.h"

#ifdef __cplusplus
extern "C" {
#endif

#define NT_JSON_MAX_DEPTH 15

typedef struct nt_json {
    FILE *f;
    int depth;                         /* open objects and arrays */
    bool first[NT_JSON_MAX_DEPTH + 1]; /* no comma before the next member at this depth */
} nt_json;

/* A writer to f at depth 0. */
NT_API nt_json nt_json_def_default(FILE *f);

/* Primitives: a string (quoted, escaped, valid UTF-8) and a number (%.*g with `digits`
 * significant digits, 17 reads back exactly; null when not finite). */
NT_API void nt_json_write_string(FILE *f, const char *s);
NT_API void nt_json_write_number(FILE *f, double v, int digits);

/* Opens an object ('{') or array ('[') as member `key` of the enclosing object, or as the next
 * element (key NULL); close with the matching bracket. */
NT_API void nt_json_open(nt_json *j, const char *key, char bracket);
NT_API void nt_json_close(nt_json *j, char bracket);
/* Members (key NULL: the next array element): numbers at 17 significant digits. */
NT_API void nt_json_num(nt_json *j, const char *key, double v);
NT_API void nt_json_int(nt_json *j, const char *key, int v);
NT_API void nt_json_bool(nt_json *j, const char *key, bool v);
NT_API void nt_json_str(nt_json *j, const char *key, const char *s);
NT_API void nt_json_vec(nt_json *j, const char *key, nt_vec3 v); /* [x, y, z] */
NT_API void nt_json_mat(nt_json *j, const char *key, nt_mat3 m); /* rows: [[..], [..], [..]] */

#ifdef __cplusplus
}
#endif

#endif
