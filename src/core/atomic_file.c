/* nutate — write-to-temporary-then-rename, so a failed run leaves nothing at the output path. */
#include "nutate/atomic_file.h"

#include <errno.h>
#include <stdatomic.h>
#include <string.h>
#include <unistd.h>

static atomic_int temp_counter;

nt_result nt_atomic_temp_path(const char *path, char *temp, size_t size, nt_error *err)
{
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
        remove(f->temp);
        return nt_error_set(err, NT_ERR_IO, "%s: write failed: %s", f->path, strerror(saved ? saved : EIO));
    }
    nt_result r = nt_atomic_rename(f->temp, f->path, err);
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
