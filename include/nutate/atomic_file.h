/* nutate — files that appear whole or not at all: written under a temporary name beside the
 * target (same directory, so rename() is atomic) and renamed into place by commit.
 * A target that is a device, a FIFO or a socket (/dev/null, a pipe), or /dev/stdout and its
 * kin, is written directly and never replaced: its "temporary" is the target itself, renaming
 * is a no-op and removing it does nothing. A symbolic link stays a link: the file it names is
 * replaced. */
#ifndef NUTATE_ATOMIC_FILE_H
#define NUTATE_ATOMIC_FILE_H

#include <stdbool.h>
#include <stdio.h>

#include "nutate/export.h"
#include "nutate/result.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct nt_atomic_file {
    FILE *fp;            /* open for writing ("wb") after nt_atomic_file_open */
    char path[1024];     /* the target */
    char temp[1100];     /* the temporary beside it */
} nt_atomic_file;

/* True when `path` is written directly (see above). */
NT_API bool nt_atomic_is_direct(const char *path);
/* Makes a temporary path beside `path` (".NAME.tmp-PID-N") into temp (size >= 1100); for a
 * direct target, `path` itself. */
NT_API nt_result nt_atomic_temp_path(const char *path, char *temp, size_t size, nt_error *err);
/* Renames a complete temporary into place, removing it on failure: a target that cannot be a
 * file (a directory, no permission, a read-only file system) is NT_ERR_INPUT "cannot write",
 * anything else NT_ERR_IO. */
NT_API nt_result nt_atomic_rename(const char *temp, const char *path, nt_error *err);
/* Removes a temporary made by nt_atomic_temp_path for `path`, unless it is the target itself. */
NT_API void nt_atomic_remove_temp(const char *temp, const char *path);
/* Opens the temporary for writing; an unwritable location is NT_ERR_INPUT naming the path. */
NT_API nt_result nt_atomic_file_open(nt_atomic_file *f, const char *path, nt_error *err);
/* Flushes, closes and renames into place; on failure removes the temporary (NT_ERR_IO). */
NT_API nt_result nt_atomic_file_commit(nt_atomic_file *f, nt_error *err);
/* Closes and removes the temporary; safe to call after commit or on a zeroed struct. */
NT_API void nt_atomic_file_abort(nt_atomic_file *f);

#ifdef __cplusplus
}
#endif

#endif
