/* nutate — reading back the sweep's own JSON (manifest, results) as flat "path = value" leaves
 * (see sweep_internal.h). A small recursive-descent reader: objects, arrays, strings with their
 * escapes, numbers, true, false, null; depth bounded. */
#include "sweep_internal.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define MAX_DEPTH 32
#define MAX_PATH 512

typedef struct reader {
    const char *s, *start, *what;
    nt_json_doc *doc;
    char path[MAX_PATH];
    nt_error *err;
} reader;

static nt_result bad(reader *r, const char *why)
{
    return nt_error_set(r->err, NT_ERR_INPUT, "%s: not valid JSON at byte %ld: %s", r->what, (long)(r->s - r->start),
                        why);
}

static void skip_ws(reader *r)
{
    while (*r->s == ' ' || *r->s == '\n' || *r->s == '\r' || *r->s == '\t')
        r->s++;
}

bool nt_sweep_text_add(nt_sweep_text *t, const char *p, size_t n)
{
    if (t->len + n + 1 > t->cap) {
        size_t cap = t->cap ? t->cap : 4096;
        while (t->len + n + 1 > cap)
            cap *= 2;
        char *s = realloc(t->s, cap);
        if (!s)
            return false;
        t->s = s;
        t->cap = cap;
    }
    memcpy(t->s + t->len, p, n);
    t->len += n;
    t->s[t->len] = 0;
    return true;
}

/* Appends n bytes and their NUL to the doc's text, the next string after the NUL; returns the
 * offset or -1. */
static long text_add(nt_json_doc *d, const char *p, size_t n)
{
    long at = (long)d->text.len;
    if (!nt_sweep_text_add(&d->text, p, n))
        return -1;
    d->text.len++; /* the NUL stays: paths and values are read as C strings */
    return at;
}

static nt_result leaf(reader *r, const char *value, size_t n, bool is_string)
{
    nt_json_doc *d = r->doc;
    if (d->count == d->cap) {
        int cap = d->cap ? 2 * d->cap : 64;
        nt_json_leaf *l = realloc(d->leaves, (size_t)cap * sizeof *l);
        if (!l)
            return nt_error_set(r->err, NT_ERR_NOMEM, "%s: out of memory", r->what);
        d->leaves = l;
        d->cap = cap;
    }
    long p = text_add(d, r->path, strlen(r->path)), v = text_add(d, value, n);
    if (p < 0 || v < 0)
        return nt_error_set(r->err, NT_ERR_NOMEM, "%s: out of memory", r->what);
    /* Offsets for now: the text may move as it grows (nt_json_doc_parse turns them into pointers). */
    d->leaves[d->count++] = (nt_json_leaf){ (const char *)(size_t)p, (const char *)(size_t)v, is_string };
    return NT_OK;
}

static void put_utf8(char *out, size_t *n, unsigned c)
{
    if (c < 0x80)
        out[(*n)++] = (char)c;
    else if (c < 0x800) {
        out[(*n)++] = (char)(0xC0 | (c >> 6));
        out[(*n)++] = (char)(0x80 | (c & 0x3F));
    } else {
        out[(*n)++] = (char)(0xE0 | (c >> 12));
        out[(*n)++] = (char)(0x80 | ((c >> 6) & 0x3F));
        out[(*n)++] = (char)(0x80 | (c & 0x3F));
    }
}

/* A string at r->s (the opening quote) decoded into a malloc'd buffer. */
static nt_result string(reader *r, char **out, size_t *len)
{
    const char *q = ++r->s;
    while (*q && *q != '"')
        q += (*q == '\\' && q[1]) ? 2 : 1;
    if (*q != '"')
        return bad(r, "unterminated string");
    char *buf = malloc((size_t)(q - r->s) + 1);
    if (!buf)
        return nt_error_set(r->err, NT_ERR_NOMEM, "%s: out of memory", r->what);
    size_t n = 0;
    while (r->s < q) {
        char c = *r->s++;
        if (c != '\\') {
            buf[n++] = c;
            continue;
        }
        c = *r->s++;
        switch (c) {
        case 'n': buf[n++] = '\n'; break;
        case 't': buf[n++] = '\t'; break;
        case 'r': buf[n++] = '\r'; break;
        case 'b': buf[n++] = '\b'; break;
        case 'f': buf[n++] = '\f'; break;
        case 'u': {
            unsigned v = 0;
            for (int k = 0; k < 4 && r->s < q; k++, r->s++) {
                char h = *r->s;
                v = v * 16 + (unsigned)(h >= 'a' ? h - 'a' + 10 : h >= 'A' ? h - 'A' + 10 : h - '0');
            }
            put_utf8(buf, &n, v); /* 3 bytes at most from the 6 of the escape */
            break;
        }
        default: buf[n++] = c; break; /* \" \\ \/ */
        }
    }
    buf[n] = 0;
    r->s = q + 1;
    *out = buf;
    *len = n;
    return NT_OK;
}

static nt_result value(reader *r, int depth);

static nt_result member_path(reader *r, size_t keep, const char *name, size_t n, nt_result *res)
{
    if (keep + (keep ? 1 : 0) + n + 1 > sizeof r->path) {
        *res = bad(r, "path too long");
        return *res;
    }
    if (keep)
        r->path[keep++] = '/';
    memcpy(r->path + keep, name, n);
    r->path[keep + n] = 0;
    *res = NT_OK;
    return NT_OK;
}

static nt_result container(reader *r, int depth, char close)
{
    size_t keep = strlen(r->path);
    r->s++;
    skip_ws(r);
    if (*r->s == close) {
        r->s++;
        return NT_OK;
    }
    for (int index = 0;; index++) {
        nt_result res;
        skip_ws(r);
        if (close == '}') {
            if (*r->s != '"')
                return bad(r, "a member name expected");
            char *name;
            size_t n;
            if ((res = string(r, &name, &n)) != NT_OK)
                return res;
            member_path(r, keep, name, n, &res);
            free(name);
            if (res != NT_OK)
                return res;
            skip_ws(r);
            if (*r->s++ != ':')
                return bad(r, "':' expected");
        } else {
            char num[16];
            int n = snprintf(num, sizeof num, "%d", index);
            if (member_path(r, keep, num, (size_t)n, &res) != NT_OK)
                return res;
        }
        if ((res = value(r, depth + 1)) != NT_OK)
            return res;
        r->path[keep] = 0;
        skip_ws(r);
        if (*r->s == ',') {
            r->s++;
            continue;
        }
        if (*r->s++ == close)
            return NT_OK;
        return bad(r, close == '}' ? "',' or '}' expected" : "',' or ']' expected");
    }
}

static nt_result value(reader *r, int depth)
{
    if (depth > MAX_DEPTH)
        return bad(r, "nested too deep");
    skip_ws(r);
    char c = *r->s;
    if (c == '{' || c == '[')
        return container(r, depth, c == '{' ? '}' : ']');
    if (c == '"') {
        char *s;
        size_t n;
        nt_result res = string(r, &s, &n);
        if (res != NT_OK)
            return res;
        res = leaf(r, s, n, true);
        free(s);
        return res;
    }
    const char *v = r->s;
    while (*r->s && strchr("+-0123456789.eEtruefalsn", *r->s))
        r->s++;
    if (r->s == v)
        return bad(r, "a value expected");
    return leaf(r, v, (size_t)(r->s - v), false);
}

nt_result nt_json_doc_parse(nt_json_doc *doc, const char *src, const char *what, nt_error *err)
{
    if (!doc || !src)
        return nt_error_set(err, NT_ERR_INPUT, "nt_json_doc_parse: NULL argument");
    memset(doc, 0, sizeof *doc);
    reader r = { .s = src, .start = src, .what = what ? what : "JSON", .doc = doc, .err = err };
    nt_result res = value(&r, 0);
    if (res == NT_OK) {
        skip_ws(&r);
        if (*r.s)
            res = bad(&r, "text after the document");
    }
    if (res != NT_OK) {
        nt_json_doc_destroy(doc);
        return res;
    }
    for (int i = 0; i < doc->count; i++) {
        doc->leaves[i].path = doc->text.s + (size_t)doc->leaves[i].path;
        doc->leaves[i].value = doc->text.s + (size_t)doc->leaves[i].value;
    }
    return NT_OK;
}

nt_result nt_sweep_read_file(const char *path, size_t max_bytes, char **text, nt_error *err)
{
    *text = NULL;
    FILE *f = fopen(path, "rb");
    if (!f)
        return nt_error_set(err, NT_ERR_INPUT, "%s: cannot read: %s", path, strerror(errno));
    char *buf = NULL;
    size_t n = 0, cap = 0;
    for (;;) {
        if (n + 4096 + 1 > cap) {
            cap = cap ? 2 * cap : 16384;
            char *b = realloc(buf, cap);
            if (!b) {
                free(buf);
                fclose(f);
                return nt_error_set(err, NT_ERR_NOMEM, "%s: out of memory", path);
            }
            buf = b;
        }
        size_t got = fread(buf + n, 1, cap - n - 1, f);
        n += got;
        if (got == 0 || n > max_bytes)
            break;
    }
    bool failed = ferror(f) != 0;
    fclose(f);
    buf[n] = 0;
    if (failed || n > max_bytes) {
        free(buf);
        return nt_error_set(err, NT_ERR_INPUT, "%s: %s", path, failed ? "cannot read" : "too large");
    }
    *text = buf;
    return NT_OK;
}

nt_result nt_json_doc_load(nt_json_doc *doc, const char *path, nt_error *err)
{
    memset(doc, 0, sizeof *doc);
    char *buf;
    nt_result r = nt_sweep_read_file(path, 64u << 20, &buf, err);
    if (r != NT_OK)
        return r;
    r = nt_json_doc_parse(doc, buf, path, err);
    free(buf);
    return r;
}

void nt_json_doc_destroy(nt_json_doc *doc)
{
    if (!doc)
        return;
    free(doc->leaves);
    free(doc->text.s);
    memset(doc, 0, sizeof *doc);
}

const nt_json_leaf *nt_json_doc_find(const nt_json_doc *doc, const char *path, int *from)
{
    int start = from && *from < doc->count ? *from : 0;
    for (int pass = 0; pass < 2; pass++)
        for (int i = pass ? 0 : start; i < (pass ? start : doc->count); i++)
            if (strcmp(doc->leaves[i].path, path) == 0) {
                if (from)
                    *from = i + 1;
                return &doc->leaves[i];
            }
    return NULL;
}
