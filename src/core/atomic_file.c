/* nutate — output targets (what a path is before anything is written to it) and
 * write-to-temporary-then-rename, so a failed run leaves nothing at the output path. */
#define _XOPEN_SOURCE 700 /* realpath */
#include "nutate/atomic_file.h"

#include "output_cancel.h"

#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <stdatomic.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

static atomic_int temp_counter;

nt_result nt_atomic_temp_path(const char *path, char *temp, size_t size, nt_error *err)
{
    if (!path || !temp)
        return nt_error_set(err, NT_ERR_INPUT, "nt_atomic_temp_path: %s is NULL", !path ? "path" : "temp");
    const char *slash = strrchr(path, '/');
    int dir_len = slash ? (int)(slash - path + 1) : 0;
    const char *base = slash ? slash + 1 : path;
    if (!*base)
        return nt_error_set(err, NT_ERR_INPUT, "%s: not a file name", path);
    int n = snprintf(temp, size, "%.*s.%s.tmp-%ld-%d", dir_len, path, base, (long)getpid(),
                     atomic_fetch_add(&temp_counter, 1));
    if (n < 0 || (size_t)n >= size)
        return nt_error_set(err, NT_ERR_INPUT, "%s: path too long", path);
    return NT_OK;
}

nt_result nt_output_stage_path(char *temp, size_t size, nt_error *err)
{
    if (!temp || size == 0)
        return nt_error_set(err, NT_ERR_INPUT, "nt_output_stage_path: %s", !temp ? "temp is NULL" : "size is 0");
    const char *dir = getenv("TMPDIR");
    bool given = dir && *dir;
    if (!given)
        dir = "/tmp";
    int n = snprintf(temp, size, "%s/nutate-stage-%ld-%d", dir, (long)getpid(), atomic_fetch_add(&temp_counter, 1));
    if (n < 0 || (size_t)n >= size)
        return nt_error_set(err, NT_ERR_INPUT, "$TMPDIR: path too long");
    /* The output is a device or a FIFO: its fault is not the output's, so name the place. */
    struct stat st;
    int e = stat(dir, &st) != 0 ? errno : !S_ISDIR(st.st_mode) ? ENOTDIR : access(dir, W_OK | X_OK) != 0 ? errno : 0;
    if (e)
        return nt_error_set(err, NT_ERR_INPUT,
                            "%s%s: cannot make the staging file %s (an output to a device or FIFO is "
                            "made there first): %s",
                            given ? "$TMPDIR=" : "/tmp ($TMPDIR unset)", given ? dir : "", temp, strerror(e));
    return NT_OK;
}

/* The descriptor a path names when it is an alias of one (/dev/stdout, /dev/fd/3,
 * /proc/self/fd/3), else -1. Opening such a path anew would truncate what the shell opened
 * (`>> log`) or, for a regular file behind it, be replaced by a rename the shell never sees. */
static int fd_alias(const char *p)
{
    if (strcmp(p, "/dev/stdout") == 0)
        return 1;
    if (strcmp(p, "/dev/stderr") == 0)
        return 2;
    static const char *const dirs[] = { "/dev/fd/", "/proc/self/fd/", "/proc/thread-self/fd/" };
    for (size_t k = 0; k < sizeof dirs / sizeof dirs[0]; k++) {
        size_t n = strlen(dirs[k]);
        if (strncmp(p, dirs[k], n) != 0 || !p[n])
            continue;
        char *end;
        long fd = strtol(p + n, &end, 10);
        if (!*end && fd >= 0 && fd < INT_MAX)
            return (int)fd;
    }
    return -1;
}

/* dir (with its trailing slash) of p into buf: "" for a bare name. */
static void dir_of(const char *p, char *buf, size_t size)
{
    const char *slash = strrchr(p, '/');
    size_t n = slash ? (size_t)(slash - p + 1) : 0;
    if (n >= size)
        n = size - 1;
    memcpy(buf, p, n);
    buf[n] = 0;
}

/* The canonical name: realpath of the directory, then the base name. */
static void canonical(const char *p, char *buf, size_t size)
{
    char dir[NT_OUTPUT_PATH_MAX], real[PATH_MAX];
    dir_of(p, dir, sizeof dir);
    const char *base = p + strlen(dir);
    int n = -1;
    if (realpath(*dir ? dir : ".", real))
        n = snprintf(buf, size, "%s/%s", strcmp(real, "/") == 0 ? "" : real, base);
    if (n < 0 || (size_t)n >= size)
        snprintf(buf, size, "%s", p);
}

static nt_result classify(const char *given, const struct stat *st, nt_output_target *t, nt_error *err)
{
    t->exists = true;
    t->dev = (unsigned long long)st->st_dev;
    t->ino = (unsigned long long)st->st_ino;
    if (S_ISREG(st->st_mode))
        return NT_OK;
    if (S_ISCHR(st->st_mode) || S_ISFIFO(st->st_mode)) {
        t->direct = true;
        t->fifo = S_ISFIFO(st->st_mode);
        return NT_OK;
    }
    const char *what = S_ISDIR(st->st_mode)    ? "a directory"
                       : S_ISBLK(st->st_mode)  ? "a block device"
                       : S_ISSOCK(st->st_mode) ? "a socket"
                                               : "not a regular file";
    return nt_error_set(err, NT_ERR_INPUT, "%s: cannot write: is %s (give a file name)", given, what);
}

nt_result nt_output_target_resolve(const char *path, nt_output_target *t, nt_error *err)
{
    if (!t)
        return nt_error_set(err, NT_ERR_INPUT, "nt_output_target_resolve: %s is NULL", "t");
    memset(t, 0, sizeof *t);
    t->fd = -1;
    if (!path || !*path)
        return nt_error_set(err, NT_ERR_INPUT, "output: empty path");
    if (strlen(path) >= sizeof t->path)
        return nt_error_set(err, NT_ERR_INPUT, "%s: path too long", path);
    char cur[NT_OUTPUT_PATH_MAX];
    snprintf(cur, sizeof cur, "%s", path);
    /* Follow links one at a time (as the kernel would, up to its 40), stopping at an fd alias. */
    for (int hops = 0; hops <= 40; hops++) {
        struct stat st;
        int fd = fd_alias(cur);
        if (fd >= 0) {
            snprintf(t->path, sizeof t->path, "%s", cur);
            snprintf(t->canon, sizeof t->canon, "%s", cur);
            if (fstat(fd, &st) != 0)
                return nt_error_set(err, NT_ERR_INPUT, "%s: cannot write: descriptor %d is not open", path, fd);
            if (S_ISDIR(st.st_mode))
                return nt_error_set(err, NT_ERR_INPUT, "%s: cannot write: is a directory", path);
            t->direct = true;
            t->fd = fd;
            t->exists = true;
            t->dev = (unsigned long long)st.st_dev;
            t->ino = (unsigned long long)st.st_ino;
            return NT_OK;
        }
        size_t len = strlen(cur);
        if (len > 0 && cur[len - 1] == '/')
            return nt_error_set(err, NT_ERR_INPUT, "%s: cannot write: names a directory (give a file name)", path);
        if (lstat(cur, &st) == 0 && S_ISLNK(st.st_mode)) {
            char link[NT_OUTPUT_PATH_MAX], next[2 * NT_OUTPUT_PATH_MAX];
            ssize_t n = readlink(cur, link, sizeof link - 1);
            if (n < 0)
                return nt_error_set(err, NT_ERR_INPUT, "%s: cannot follow the link: %s", path, strerror(errno));
            link[n] = 0;
            char dir[NT_OUTPUT_PATH_MAX];
            dir_of(cur, dir, sizeof dir);
            snprintf(next, sizeof next, "%s%s", link[0] == '/' ? "" : dir, link);
            if (strlen(next) >= sizeof cur)
                return nt_error_set(err, NT_ERR_INPUT, "%s: the link's target is too long a path", path);
            memcpy(cur, next, strlen(next) + 1);
            continue;
        }
        snprintf(t->path, sizeof t->path, "%s", cur);
        canonical(cur, t->canon, sizeof t->canon);
        int e = 0;
        if (stat(cur, &st) == 0) {
            nt_result r = classify(path, &st, t, err);
            if (r != NT_OK || t->direct)
                return r;
        } else if ((e = errno) != ENOENT) {
            return nt_error_set(err, NT_ERR_INPUT, "%s: cannot write: %s", path, strerror(e));
        }
        /* A regular file or a new one: the temporary is made beside it, so its directory must
         * exist and take new files. */
        char dir[NT_OUTPUT_PATH_MAX];
        dir_of(cur, dir, sizeof dir);
        const char *d = *dir ? dir : ".";
        if (stat(d, &st) != 0)
            return nt_error_set(err, NT_ERR_INPUT, "%s: cannot write: %s", path, strerror(errno));
        if (!S_ISDIR(st.st_mode))
            return nt_error_set(err, NT_ERR_INPUT, "%s: cannot write: %s is not a directory", path, d);
        if (access(d, W_OK | X_OK) != 0)
            return nt_error_set(err, NT_ERR_INPUT, "%s: cannot write: %s", path, strerror(errno));
        return NT_OK;
    }
    return nt_error_set(err, NT_ERR_INPUT, "%s: cannot write: %s", path, strerror(ELOOP));
}

bool nt_output_target_same(const nt_output_target *a, const nt_output_target *b)
{
    if (!a || !b)
        return false;
    if (a->exists && b->exists)
        return a->dev == b->dev && a->ino == b->ino;
    return strcmp(a->canon, b->canon) == 0;
}

nt_result nt_output_check_distinct(const char *what_a, const char *a, const char *what_b, const char *b, nt_error *err)
{
    static _Thread_local nt_output_target ta, tb; /* 8 KiB each: not on the stack */
    if (!a || !b)
        return NT_OK;
    what_a = what_a ? what_a : "output";
    what_b = what_b ? what_b : "output";
    if (nt_output_target_resolve(a, &ta, NULL) != NT_OK || nt_output_target_resolve(b, &tb, NULL) != NT_OK)
        return NT_OK;
    /* Two descriptors onto one terminal or pipe are not one file anyone could lose. */
    if (ta.direct && tb.direct)
        return NT_OK;
    if (!nt_output_target_same(&ta, &tb))
        return NT_OK;
    return nt_error_set(err, NT_ERR_INPUT, "%s %s and %s %s are the same file", what_a, a, what_b, b);
}

static _Atomic(nt_output_cancel_fn) cancel_hook;

void nt_output_set_cancel(nt_output_cancel_fn fn)
{
    atomic_store(&cancel_hook, fn);
}

bool nt_output_cancel_requested(void)
{
    nt_output_cancel_fn cancel = atomic_load(&cancel_hook);
    return cancel && cancel();
}

static FILE *fdopen_or_close(int fd)
{
    FILE *f = fd >= 0 ? fdopen(fd, "wb") : NULL;
    if (!f && fd >= 0) {
        int e = errno;
        close(fd);
        errno = e;
    }
    return f;
}

FILE *nt_output_target_fopen(const nt_output_target *t)
{
    if (!t)
        return NULL;
    if (t->fd >= 0)
        return fdopen_or_close(dup(t->fd));
    if (!t->fifo)
        return fopen(t->path, "wb");
    /* A blocking open of a FIFO with no reader would outlast any Ctrl-C (the signal handler
     * returns into a restarted open): poll a non-blocking one instead. */
    for (;;) {
        int fd = open(t->path, O_WRONLY | O_NONBLOCK);
        if (fd >= 0) {
            int flags = fcntl(fd, F_GETFL);
            if (flags >= 0)
                fcntl(fd, F_SETFL, flags & ~O_NONBLOCK);
            return fdopen_or_close(fd);
        }
        if (errno != ENXIO)
            return NULL;
        nt_output_cancel_fn cancel = atomic_load(&cancel_hook);
        if (cancel && cancel()) {
            errno = EINTR;
            return NULL;
        }
        struct timespec ts = { 0, 20 * 1000 * 1000 };
        nanosleep(&ts, NULL);
    }
}

nt_result nt_output_copy_to(const char *staged, const nt_output_target *t, const char *what, nt_error *err)
{
    FILE *in = fopen(staged, "rb");
    if (!in) {
        int e = errno;
        remove(staged);
        return nt_error_set(err, NT_ERR_IO, "%s: cannot read back the finished output: %s", what, strerror(e));
    }
    FILE *out = nt_output_target_fopen(t);
    if (!out) {
        int e = errno;
        fclose(in);
        remove(staged);
        return nt_error_set(err, NT_ERR_INPUT, "%s: cannot write: %s", what, strerror(e));
    }
    static _Thread_local char buf[1 << 16];
    bool bad = false;
    size_t n;
    while (!bad && (n = fread(buf, 1, sizeof buf, in)) > 0)
        bad = fwrite(buf, 1, n, out) != n;
    int e = errno;
    bad = bad || ferror(in);
    fclose(in);
    remove(staged);
    if (fclose(out) != 0 && !bad) {
        bad = true;
        e = errno;
    }
    if (bad)
        return nt_error_set(err, NT_ERR_IO, "%s: write failed: %s", what, strerror(e ? e : EIO));
    return NT_OK;
}

nt_result nt_atomic_file_open(nt_atomic_file *f, const char *path, nt_error *err)
{
    if (!f || !path)
        return nt_error_set(err, NT_ERR_INPUT, "nt_atomic_file_open: %s is NULL", !f ? "f" : "path");
    memset(f, 0, sizeof *f);
    if (strlen(path) >= sizeof f->path)
        return nt_error_set(err, NT_ERR_INPUT, "%s: path too long", path);
    memcpy(f->path, path, strlen(path) + 1);
    static _Thread_local nt_output_target t;
    nt_result r = nt_output_target_resolve(path, &t, err);
    if (r != NT_OK)
        return r;
    if (strlen(t.path) >= sizeof f->dest)
        return nt_error_set(err, NT_ERR_INPUT, "%s: path too long", path);
    memcpy(f->dest, t.path, strlen(t.path) + 1);
    if (t.direct) {
        f->direct = true;
        f->fp = nt_output_target_fopen(&t);
        if (!f->fp)
            return nt_error_set(err, NT_ERR_INPUT, "%s: cannot write: %s", path, strerror(errno));
        return NT_OK;
    }
    r = nt_atomic_temp_path(f->dest, f->temp, sizeof f->temp, err);
    if (r != NT_OK)
        return r;
    f->fp = fopen(f->temp, "wb");
    if (!f->fp) {
        f->temp[0] = 0;
        return nt_error_set(err, NT_ERR_INPUT, "%s: cannot write: %s", path, strerror(errno));
    }
    return NT_OK;
}

nt_result nt_atomic_file_commit(nt_atomic_file *f, nt_error *err)
{
    if (!f)
        return nt_error_set(err, NT_ERR_INPUT, "nt_atomic_file_commit: %s is NULL", "f");
    if (!f->fp)
        return nt_error_set(err, NT_ERR_INTERNAL, "%s: not open", f->path);
    errno = 0;
    bool bad = ferror(f->fp) != 0;
    int saved = errno;
    if (fflush(f->fp) != 0) {
        bad = true;
        saved = errno;
    }
    if (fclose(f->fp) != 0) {
        bad = true;
        saved = saved ? saved : errno;
    }
    f->fp = NULL;
    if (bad) {
        if (f->temp[0])
            remove(f->temp);
        f->temp[0] = 0;
        return nt_error_set(err, NT_ERR_IO, "%s: write failed: %s", f->path, strerror(saved ? saved : EIO));
    }
    if (f->direct)
        return NT_OK;
    nt_result r = nt_atomic_rename(f->temp, f->dest, err);
    f->temp[0] = 0;
    return r;
}

nt_result nt_atomic_rename(const char *temp, const char *path, nt_error *err)
{
    if (rename(temp, path) == 0)
        return NT_OK;
    int e = errno;
    remove(temp);
    bool input = e == EISDIR || e == ENOTDIR || e == EACCES || e == EPERM || e == EROFS || e == ENOENT;
    return nt_error_set(err, input ? NT_ERR_INPUT : NT_ERR_IO, "%s: cannot write: %s", path, strerror(e));
}

void nt_atomic_file_abort(nt_atomic_file *f)
{
    if (!f)
        return;
    if (f->fp) {
        fclose(f->fp);
        f->fp = NULL;
    }
    if (f->temp[0]) {
        remove(f->temp);
        f->temp[0] = 0;
    }
}
