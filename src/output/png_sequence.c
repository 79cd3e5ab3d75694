/* nutate — a PNG sequence that appears whole or not at all (docs/output.md).
 *
 * Frames are written into a temporary directory beside the pattern's directory
 * (".NAME_%03d.png.tmp-XXXXXX", the same file system, so each move is a rename) and moved in
 * only when the last one is complete. The moves, and the removal of frames of the same pattern
 * left by an earlier, longer run, happen under a POSIX record lock on ".NAME_%03d.png.lock", so
 * of two renders to one pattern the later commit wins whole: their frames never mix. An
 * interrupted or failed render removes its temporary directory and leaves the previous sequence
 * as it was. */
#define _XOPEN_SOURCE 700 /* realpath */
#include "output_internal.h"

#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <sys/stat.h>
#include <unistd.h>

#include "nutate/png.h"

struct nt_png_sequence {
    char pattern_text[4096];  /* as given, for messages */
    nt_frame_pattern pattern; /* the whole pattern (directory included) */
    nt_frame_pattern base;    /* the pattern of the file names alone */
    char dir[4096];           /* the pattern's directory, "." for none */
    char tmpdir[4200];        /* the temporary directory; "" once gone */
    long frames;              /* frames written into tmpdir */
    long first;               /* the file number of the first (a chunk's global frame index) */
    bool part;                /* a chunk: other frames of the pattern are other chunks', kept */
    bool committed;
};

bool nt_frame_pattern_is_png(const char *path)
{
    nt_frame_pattern p;
    if (!nt_frame_pattern_parse(path, &p))
        return false;
    size_t n = strlen(p.suffix);
    return !strchr(p.suffix, '/') && n >= 4 && strcasecmp(p.suffix + n - 4, ".png") == 0;
}

/* Parses the pattern into s (pattern, base, dir) and checks its directory takes files. */
static nt_result parse_and_check(nt_png_sequence *s, const char *pattern, nt_error *err)
{
    snprintf(s->pattern_text, sizeof s->pattern_text, "%s", pattern);
    if (!nt_frame_pattern_parse(pattern, &s->pattern) || !nt_frame_pattern_is_png(pattern))
        return nt_error_set(err, NT_ERR_INPUT,
                            "%s: a PNG sequence needs exactly one %%d or %%0Nd in the file name, and a name "
                            "ending in .png",
                            pattern);
    s->base = s->pattern;
    const char *slash = strrchr(s->pattern.prefix, '/');
    if (slash) {
        size_t n = (size_t)(slash - s->pattern.prefix);
        snprintf(s->dir, sizeof s->dir, "%.*s", (int)(n ? n : 1), s->pattern.prefix);
        memmove(s->base.prefix, slash + 1, strlen(slash + 1) + 1);
    } else {
        snprintf(s->dir, sizeof s->dir, ".");
    }
    struct stat st;
    errno = 0;
    if (stat(s->dir, &st) != 0 || !S_ISDIR(st.st_mode) || access(s->dir, W_OK | X_OK) != 0)
        return nt_error_set(err, NT_ERR_INPUT, "%s: cannot write: %s", pattern,
                            errno ? strerror(errno) : "its directory is not a directory");
    return NT_OK;
}

nt_result nt_png_sequence_check(const char *pattern, nt_error *err)
{
    nt_png_sequence *s = calloc(1, sizeof *s);
    if (!s)
        return nt_error_set(err, NT_ERR_NOMEM, "out of memory");
    nt_result r = parse_and_check(s, pattern, err);
    free(s);
    return r;
}

nt_result nt_png_sequence_open(const char *pattern, long first, bool part, nt_png_sequence **out, nt_error *err)
{
    *out = NULL;
    nt_png_sequence *s = calloc(1, sizeof *s);
    if (!s)
        return nt_error_set(err, NT_ERR_NOMEM, "out of memory");
    nt_result r = parse_and_check(s, pattern, err);
    if (r != NT_OK) {
        free(s);
        return r;
    }
    s->first = first;
    s->part = part;
    const char *name = strrchr(pattern, '/');
    name = name ? name + 1 : pattern;
    int n = snprintf(s->tmpdir, sizeof s->tmpdir, "%s/.%s.tmp-XXXXXX", s->dir, name);
    if (n < 0 || (size_t)n >= sizeof s->tmpdir || !mkdtemp(s->tmpdir)) {
        int e = errno;
        free(s);
        return nt_error_set(err, NT_ERR_INPUT, "%s: cannot write: %s", pattern, strerror(e ? e : ENAMETOOLONG));
    }
    *out = s;
    return NT_OK;
}

nt_result nt_png_sequence_write(nt_png_sequence *s, const nt_image *img, nt_error *err)
{
    char base[4096], name[8400];
    if (!nt_frame_pattern_format(&s->base, s->first + s->frames, base, sizeof base) ||
        snprintf(name, sizeof name, "%s/%s", s->tmpdir, base) >= (int)sizeof name)
        return nt_error_set(err, NT_ERR_INPUT, "%s: path too long", s->pattern_text);
    nt_result r = nt_png_write(name, img, err);
    if (r != NT_OK) {
        /* The message names the temporary: name the pattern instead. */
        nt_error e2 = { 0 };
        const char *why = err ? strstr(err->message, ": ") : NULL;
        nt_error_set(&e2, r, "%s%s", s->pattern_text, why ? why : ": cannot write");
        if (err)
            *err = e2;
        return r;
    }
    s->frames++;
    return NT_OK;
}

/* Index of a file name the pattern would give, or -1. */
static long index_of(const nt_frame_pattern *p, const char *name)
{
    size_t pl = strlen(p->prefix), sl = strlen(p->suffix), nl = strlen(name);
    if (nl <= pl + sl || strncmp(name, p->prefix, pl) != 0 || strcmp(name + nl - sl, p->suffix) != 0)
        return -1;
    size_t digits = nl - pl - sl;
    if (digits > 18)
        return -1;
    long v = 0;
    for (size_t i = 0; i < digits; i++) {
        char c = name[pl + i];
        if (c < '0' || c > '9')
            return -1;
        v = v * 10 + (c - '0');
    }
    char again[4096];
    if (!nt_frame_pattern_format(p, v, again, sizeof again) || strcmp(again, name) != 0)
        return -1; /* "seq_7.png" is not a frame of seq_%03d.png */
    return v;
}

bool nt_png_sequence_would_write(const char *pattern, const char *path)
{
    nt_png_sequence *s = calloc(1, sizeof *s);
    nt_output_target *t = malloc(sizeof *t);
    bool hit = false;
    if (s && t && parse_and_check(s, pattern, NULL) == NT_OK && nt_output_target_resolve(path, t, NULL) == NT_OK) {
        /* the same directory (by its real path) and a name the pattern gives */
        char real_dir[PATH_MAX];
        const char *slash = strrchr(t->canon, '/');
        if (slash && realpath(s->dir, real_dir)) {
            size_t n = (size_t)(slash - t->canon);
            bool root = strcmp(real_dir, "/") == 0;
            hit = (root ? n == 0 : strlen(real_dir) == n && strncmp(real_dir, t->canon, n) == 0) &&
                  index_of(&s->base, slash + 1) >= 0;
        }
    }
    free(t);
    free(s);
    return hit;
}

/* Takes the lock file's write lock (waiting for another commit to finish); -1 on failure. */
static int lock_pattern(const nt_png_sequence *s, char *path, size_t size)
{
    const char *name = strrchr(s->pattern_text, '/');
    name = name ? name + 1 : s->pattern_text;
    if (snprintf(path, size, "%s/.%s.lock", s->dir, name) >= (int)size)
        return -1;
    for (int tries = 0; tries < 100; tries++) {
        int fd = open(path, O_RDWR | O_CREAT, 0644);
        if (fd < 0)
            return -1;
        struct flock fl = { .l_type = F_WRLCK, .l_whence = SEEK_SET, .l_start = 0, .l_len = 0 };
        int rc;
        while ((rc = fcntl(fd, F_SETLKW, &fl)) != 0 && errno == EINTR) {
        }
        if (rc != 0) {
            close(fd);
            return -1;
        }
        /* The holder before us removes the file when done: a lock on a removed file is no
         * lock against the next process, which makes a new one. Take the lock of the file
         * that is there. */
        struct stat a, b;
        if (fstat(fd, &a) == 0 && stat(path, &b) == 0 && a.st_dev == b.st_dev && a.st_ino == b.st_ino)
            return fd;
        close(fd);
    }
    return -1;
}

nt_result nt_png_sequence_commit(nt_png_sequence *s, long *stale_removed, nt_error *err)
{
    *stale_removed = 0;
    char lock[4200];
    int fd = lock_pattern(s, lock, sizeof lock);
    if (fd < 0)
        return nt_error_set(err, NT_ERR_IO, "%s: cannot lock the sequence: %s", s->pattern_text, strerror(errno));
    nt_result r = NT_OK;
    for (long i = 0; r == NT_OK && i < s->frames; i++) {
        char base[4096], from[8400], to[8400];
        nt_frame_pattern_format(&s->base, s->first + i, base, sizeof base);
        snprintf(from, sizeof from, "%s/%s", s->tmpdir, base);
        snprintf(to, sizeof to, "%s/%s", s->dir, base);
        if (rename(from, to) != 0)
            r = nt_error_set(err, NT_ERR_IO, "%s: cannot move frame %ld into place: %s", s->pattern_text, i,
                             strerror(errno));
    }
    if (r == NT_OK) {
        s->committed = true;
        /* Frames of the same pattern past this run's last: an earlier, longer run's. */
        DIR *d = s->part ? NULL : opendir(s->dir);
        struct dirent *e;
        while (d && (e = readdir(d)) != NULL) {
            long k = index_of(&s->base, e->d_name);
            char path[8400];
            if (k < s->frames)
                continue;
            snprintf(path, sizeof path, "%s/%s", s->dir, e->d_name);
            if (unlink(path) == 0)
                ++*stale_removed;
        }
        if (d)
            closedir(d);
    }
    unlink(lock);
    close(fd);
    return r;
}

void nt_png_sequence_destroy(nt_png_sequence *s)
{
    if (!s)
        return;
    if (s->tmpdir[0]) {
        /* Whatever is still here was not moved in (everything, unless committed). */
        char base[4096], name[8400];
        for (long i = 0; i < s->frames; i++)
            if (nt_frame_pattern_format(&s->base, s->first + i, base, sizeof base) &&
                snprintf(name, sizeof name, "%s/%s", s->tmpdir, base) < (int)sizeof name)
                remove(name);
        DIR *d = opendir(s->tmpdir);
        struct dirent *e;
        while (d && (e = readdir(d)) != NULL) {
            if (strcmp(e->d_name, ".") == 0 || strcmp(e->d_name, "..") == 0)
                continue;
            /* nt_png_write's own temporaries, should a write have died half way */
            snprintf(name, sizeof name, "%s/%s", s->tmpdir, e->d_name);
            remove(name);
        }
        if (d)
            closedir(d);
        rmdir(s->tmpdir);
    }
    free(s);
}
