/* nutate — the sweep's private parts: the JSON it reads back (its own manifest and results),
 * flattened to "path = value" entries, and the file names of a sweep directory. */
#ifndef NUTATE_SWEEP_INTERNAL_H
#define NUTATE_SWEEP_INTERNAL_H

#include <stdbool.h>
#include <stddef.h>

#include "nutate/result.h"
#include "nutate/sweep.h"

/* One leaf of a JSON document: its path from the root, members and array indices joined by '/'
 * ("values/wheel.1.speed_rpm", "measured/omega_amplitude/2"), and its value: a string decoded
 * (UTF-8), a number, true, false or null as written. */
typedef struct nt_json_leaf {
    const char *path;
    const char *value;
    bool is_string;
} nt_json_leaf;

/* A growing text: s malloc'd, len bytes used, cap allocated. */
typedef struct nt_sweep_text {
    char *s;
    size_t len, cap;
} nt_sweep_text;

/* Appends n bytes of p and a NUL (not counted in len); false when out of memory (t unchanged). */
bool nt_sweep_text_add(nt_sweep_text *t, const char *p, size_t n);

typedef struct nt_json_doc {
    int count;
    nt_json_leaf *leaves; /* malloc'd, document order */
    nt_sweep_text text;   /* paths and values point into it, each ending in its NUL */
    int cap;
} nt_json_doc;

/* Parses `src` (NUL-terminated) into doc. A malformed document is NT_ERR_INPUT naming `what`
 * and the byte offset. */
nt_result nt_json_doc_parse(nt_json_doc *doc, const char *src, const char *what, nt_error *err);
/* Reads and parses the file at path (NT_ERR_INPUT when it cannot be read). */
nt_result nt_json_doc_load(nt_json_doc *doc, const char *path, nt_error *err);
void nt_json_doc_destroy(nt_json_doc *doc);
/* The leaf at `path`, NULL when absent; *from (may be NULL) is where the search starts and
 * becomes the index after the hit, so that fields read in document order cost one pass. */
const nt_json_leaf *nt_json_doc_find(const nt_json_doc *doc, const char *path, int *from);

/* Reads a whole file (at most max_bytes) into *text, malloc'd and NUL-terminated. */
nt_result nt_sweep_read_file(const char *path, size_t max_bytes, char **text, nt_error *err);

/* DIR/points/NNNNN.ini, DIR/results/NNNNN.json and the like. */
void nt_sweep_path(char *dest, size_t size, const char *dir, const char *sub, int index, const char *ext);

/* The point count, tasks and batching a manifest records. */
nt_result nt_sweep_manifest_read(const char *dir, nt_sweep_info *info, nt_json_doc *doc, nt_error *err);

/* Runs point `index` (sweep_point.c) and writes its result, failed or not (not when
 * interrupted: NT_ERR_INTERRUPTED, nothing written). */
nt_result nt_sweep_point_run(const char *dir, const nt_json_doc *manifest, int index, nt_sweep_render render,
                             nt_error *err);
/* Whether point `index` has a result whose status is "ok". */
bool nt_sweep_point_done(const char *dir, int index);
/* Draws point `index` beside its result: results/NNNNN.png (its last frame) or .mp4. */
nt_result nt_sweep_point_render(const char *dir, int index, nt_sweep_render render, nt_error *err);

#endif
