/* nutate — write-to-temporary-then-rename, so a failed run leaves nothing at the output path.
 *
 * Two kinds of target are not replaced by a rename (nutate/atomic_file.h):
 * - a device, FIFO or socket (/dev/null, a terminal, a pipe), and /dev/stdout, /dev/stderr,
 *   /dev/fd/N (links into /proc/self/fd/): written directly. Renaming a temporary over them
 *   replaced the device node itself when run as root (`simulate -o /dev/stdout` left a regular
 *   file at /dev/stdout), and failed as anyone else;
 * - a symbolic link to a file: the temporary goes beside the file it names, and replaces that
 *   file, so the link stays a link. */
#define _XOPEN_SOURCE 700 /* realpath (XSI, on top of the build's POSIX.1-2008) */
#include "nutate/atomic_file.h"

#include <errno.h>
#include <limits.h>
#include <stdatomic.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

static atomic_int temp_counter;

bool nt_atomic_is_direct(const char *path)
{
    struct stat st;
    if (stat(path, &st) == 0 && !S_ISREG(st.st_mode) && !S_ISDIR(st.st_mode))
        return true;
    char link[64];
    ssize_t n = lstat(path, &st) == 0 && S_ISLNK(st.st_mode) ? readlink(path, link, sizeof link - 1) : -1;
    if (n <= 0)
        return false;
    link[n] = 0;
    return strncmp(link, "/proc/self/fd/", 14) == 0;
}

/* The file a rename must replace: what a symbolic link names (resolved, or, for a link to a
 * file not yet there, the link's text taken from the link's directory), else the path itself.
 * buf holds PATH_MAX bytes. */
static const char *rename_target(const char *path, char *buf)
{
    struct stat st;
    if (lstat(path, &st) != 0 || !S_ISLNK(st.st_mode))
        return path;
    if (realpath(path, buf))
        return buf;
    char link[PATH_MAX];
    ssize_t n = readlink(path, link, sizeof link - 1);
    if (n <= 0)
        return path;
    link[n] = 0;
    const char *slash = strrchr(path, '/');
    int dir_len = link[0] == '/' || !slash ? 0 : (int)(slash - path + 1);
    int m = snprintf(buf, PATH_MAX, "%.*s%s", dir_len, path, link);
    return m > 0 && m < PATH_MAX ? buf : path;
}

void nt_atomic_remove_temp(const char *temp, const char *path)
{
    if (temp && temp[0] && (!path || strcmp(temp, path) != 0))
        remove(temp);
}

nt_result nt_atomic_temp_path(const char *path, char *temp, size_t size, nt_error *err)
{
    if (nt_atomic_is_direct(path)) {
        if (strlen(path) >= size)
            return nt_error_set(err, NT_ERR_INPUT, "%s: path too long", path);
        memcpy(temp, path, strlen(path) + 1);
        return NT_OK;
    }
    char resolved[PATH_MAX];
    path = rename_target(path, resolved);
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

nt_result nt_atomic_file_open(nt_atomic_file *f, const char *path, nt_error *err)
{
    memset(f, 0, sizeof *f);
    if (strlen(path) >= sizeof f->path)
        return nt_error_set(err, NT_ERR_INPUT, "%s: path too long", path);
    memcpy(f->path, path, strlen(path) + 1);
    nt_result r = nt_atomic_temp_path(path, f->temp, sizeof f->temp, err);
    if (r != NT_OK)
        return r;
    f->fp = fopen(f->temp, "wb");
    if (!f->fp)
        return nt_error_set(err, NT_ERR_INPUT, "%s: cannot write: %s", path, strerror(errno));
    return NT_OK;
}

nt_result nt_atomic_file_commit(nt_atomic_file *f, nt_error *err)
{
    if (!f->fp)
        return nt_error_set(err, NT_ERR_INTERNAL, "%s: not open", f->path);
    bool bad = ferror(f->fp) != 0;
    if (fflush(f->fp) != 0)
        bad = true;
    int saved = errno;
    if (fclose(f->fp) != 0)
        bad = true;
    f->fp = NULL;
    if (bad) {
        nt_atomic_remove_temp(f->temp, f->path);
        return nt_error_set(err, NT_ERR_IO, "%s: write failed: %s", f->path, strerror(saved ? saved : EIO));
    }
    nt_result r = nt_atomic_rename(f->temp, f->path, err);
    f->temp[0] = 0;
    return r;
}

nt_result nt_atomic_rename(const char *temp, const char *path, nt_error *err)
{
    if (strcmp(temp, path) == 0) /* written directly (nt_atomic_is_direct) */
        return NT_OK;
    char resolved[PATH_MAX];
    if (rename(temp, rename_target(path, resolved)) == 0)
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
        nt_atomic_remove_temp(f->temp, f->path);
        f->temp[0] = 0;
    }
}
