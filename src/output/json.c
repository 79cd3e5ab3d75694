/* nutate — JSON out (see nutate/json.h). */
#include "nutate/json.h"

#include <math.h>
#include <stdint.h>

nt_json nt_json_def_default(FILE *f)
{
    nt_json j = { .f = f };
    j.first[0] = true;
    return j;
}

/* The length of the well-formed UTF-8 sequence at p (RFC 3629, Table 3-7 of Unicode: no
 * overlong forms, no surrogates, nothing past U+10FFFF), or 0 when the byte at p starts none. */
static int utf8_length(const unsigned char *p)
{
    unsigned char c = p[0];
    if (c < 0x80)
        return 1;
    int n;
    unsigned char lo = 0x80, hi = 0xBF; /* the allowed range of the second byte */
    if (c >= 0xC2 && c <= 0xDF)
        n = 2;
    else if (c >= 0xE0 && c <= 0xEF) {
        n = 3;
        if (c == 0xE0)
            lo = 0xA0; /* overlong below */
        else if (c == 0xED)
            hi = 0x9F; /* surrogates above */
    } else if (c >= 0xF0 && c <= 0xF4) {
        n = 4;
        if (c == 0xF0)
            lo = 0x90;
        else if (c == 0xF4)
            hi = 0x8F; /* past U+10FFFF above */
    } else
        return 0;
    if (p[1] < lo || p[1] > hi)
        return 0; /* also stops at the terminating NUL */
    for (int k = 2; k < n; k++)
        if (p[k] < 0x80 || p[k] > 0xBF)
            return 0;
    return n;
}

void nt_json_write_string(FILE *f, const char *s)
{
    if (!f || !s)
        return;
    fputc('"', f);
    for (const unsigned char *p = (const unsigned char *)s; *p;) {
        if (*p == '"' || *p == '\\') {
            fprintf(f, "\\%c", *p);
            p++;
        } else if (*p < 0x20) {
            fprintf(f, "\\u%04x", *p);
            p++;
        } else {
            int n = utf8_length(p);
            if (n == 0) {
                fputs("\\ufffd", f); /* one replacement per byte that starts no sequence */
                p++;
            } else {
                fwrite(p, 1, (size_t)n, f);
                p += n;
            }
        }
    }
    fputc('"', f);
}

void nt_json_write_number(FILE *f, double v, int digits)
{
    if (!f)
        return;
    if (v == 0.0)
        v = 0.0; /* -0 (e.g. a negated zero product of inertia) prints as 0 */
    if (isfinite(v))
        fprintf(f, "%.*g", digits, v);
    else
        fputs("null", f);
}

static void sep(nt_json *j)
{
    if (j->depth > 0 && !j->first[j->depth])
        fputc(',', j->f);
    if (j->depth > 0)
        j->first[j->depth] = false;
}

/* A member's key on a line of its own, or (key NULL) the separator before an element. */
static void key(nt_json *j, const char *k)
{
    sep(j);
    if (!k)
        return;
    fprintf(j->f, "\n%*s", 2 * j->depth, "");
    nt_json_write_string(j->f, k);
    fputs(": ", j->f);
}

void nt_json_open(nt_json *j, const char *k, char bracket)
{
    if (!j || !j->f)
        return;
    key(j, k);
    fputc(bracket, j->f);
    if (j->depth < NT_JSON_MAX_DEPTH)
        j->depth++;
    j->first[j->depth] = true;
}

void nt_json_close(nt_json *j, char bracket)
{
    if (!j || !j->f)
        return;
    bool empty = j->first[j->depth];
    if (j->depth > 0)
        j->depth--;
    if (bracket == '}' && !empty)
        fprintf(j->f, "\n%*s", 2 * j->depth, "");
    fputc(bracket, j->f);
}

void nt_json_num(nt_json *j, const char *k, double v)
{
    if (!j || !j->f)
        return;
    key(j, k);
    nt_json_write_number(j->f, v, 17);
}

void nt_json_int(nt_json *j, const char *k, int v)
{
    if (!j || !j->f)
        return;
    key(j, k);
    fprintf(j->f, "%d", v);
}

void nt_json_bool(nt_json *j, const char *k, bool v)
{
    if (!j || !j->f)
        return;
    key(j, k);
    fputs(v ? "true" : "false", j->f);
}

void nt_json_str(nt_json *j, const char *k, const char *s)
{
    if (!j || !s)
        return;
    key(j, k);
    nt_json_write_string(j->f, s);
}

static void vec_raw(FILE *f, nt_vec3 v)
{
    fputc('[', f);
    nt_json_write_number(f, v.x, 17);
    fputs(", ", f);
    nt_json_write_number(f, v.y, 17);
    fputs(", ", f);
    nt_json_write_number(f, v.z, 17);
    fputc(']', f);
}

void nt_json_vec(nt_json *j, const char *k, nt_vec3 v)
{
    if (!j || !j->f)
        return;
    key(j, k);
    vec_raw(j->f, v);
}

void nt_json_mat(nt_json *j, const char *k, nt_mat3 m)
{
    if (!j || !j->f)
        return;
    key(j, k);
    fputc('[', j->f);
    for (int i = 0; i < 3; i++) {
        if (i)
            fputs(", ", j->f);
        vec_raw(j->f, nt_mat3_row(m, i));
    }
    fputc(']', j->f);
}
