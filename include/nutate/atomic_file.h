/* nutate — where an output goes, and files that appear whole or not at all (docs/output.md).
 *
 * Every output path is resolved before any work starts (nt_output_target_resolve):
 * - a regular file or a new name: written under a temporary name beside it (same directory, so
 *   rename() is atomic) and renamed into place by commit;
 * - a symbolic link: followed to its final target, which is replaced the same way; the link
 *   stays a link (as GNU tools write through a link);
 * - a character device (/dev/null, a terminal), a FIFO, or an open descriptor (/dev/stdout,
 *   /dev/stderr, /dev/fd/N, /proc/self/fd/N): "direct", written in place, since atomicity cannot
 *   apply there (and replacing /dev/null with a file would be a disaster);
 * - a directory, a block device, a socket, a name in a missing or unwritable directory:
 *   NT_ERR_INPUT, before anything is computed.
 * Owner: the core module.
 * Threads: any thread, one at a time per nt_atomic_file; scratch buffers are thread-local. */
#ifndef NUTATE_ATOMIC_FILE_H
#define NUTATE_ATOMIC_FILE_H

#include <stdbool.h>
#include <stdio.h>

#include "nutate/export.h"
#include "nutate/result.h"

#ifdef __cplusplus
extern "C" {
#endif

#define NT_OUTPUT_PATH_MAX 4096

typedef struct nt_output_target {
    char path[NT_OUTPUT_PATH_MAX];  /* where the bytes go: the path given, or a link's final target */
    char canon[NT_OUTPUT_PATH_MAX]; /* realpath of its directory + its name (for comparisons) */
    bool direct;                    /* written in place (device, FIFO, descriptor): no temporary */
    bool fifo;                      /* a FIFO: opening it waits for a reader */
    int fd;                         /* the descriptor an fd alias names (/dev/stdout: 1), else -1 */
    bool exists;                    /* dev and ino are valid */
    unsigned long long dev, ino;
} nt_output_target;

/* Resolves `path` as described above; NT_ERR_INPUT naming the path and why it cannot be one. */
NT_API nt_result nt_output_target_resolve(const char *path, nt_output_target *t, nt_error *err);
/* True when both name the same file: the same device and inode where both exist, else the same
 * canonical name (so a hard link, "./x" and "x", and a link and its target all match). */
NT_API bool nt_output_target_same(const nt_output_target *a, const nt_output_target *b);
/* NT_ERR_INPUT "what_a A and what_b B are the same file" when a and b name one file; NT_OK when
 * not (or when either cannot be resolved: that error belongs to its own check). A NULL a or b
 * is no output (NT_OK); a NULL what_a or what_b reads "output". */
NT_API nt_result nt_output_check_distinct(const char *what_a, const char *a, const char *what_b, const char *b,
                                          nt_error *err);
/* Opens a direct target for writing ("wb"; a descriptor alias is dup'ed, so `>>` appends). A
 * FIFO waits for its reader, polling the cancel hook every 20 ms (NULL, errno EINTR, when it
 * says stop). */
NT_API FILE *nt_output_target_fopen(const nt_output_target *t);
/* The application's "stop now" (a Ctrl-C the command line recorded): true abandons a wait for
 * a FIFO's reader. NULL (the default): wait as long as it takes. */
typedef bool (*nt_output_cancel_fn)(void);
NT_API void nt_output_set_cancel(nt_output_cancel_fn fn);
/* Copies the complete file `staged` to a direct target and removes `staged` (either way).
 * For outputs that must be finished before they can be streamed (an MP4 moves its index to
 * the front when complete). A write error is NT_ERR_IO. */
NT_API nt_result nt_output_copy_to(const char *staged, const nt_output_target *t, const char *what, nt_error *err);
/* A fresh name for a staging file in $TMPDIR (or /tmp): "nutate-stage-PID-N"; NT_ERR_INPUT
 * naming $TMPDIR and the staging path when that directory is missing or cannot take files. */
NT_API nt_result nt_output_stage_path(char *temp, size_t size, nt_error *err);

typedef struct nt_atomic_file {
    FILE *fp;        /* open for writing ("wb") after nt_atomic_file_open */
    char path[1024]; /* the target as given (for messages) */
    char temp[1100]; /* the temporary beside it; "" when direct */
    char dest[1024]; /* where commit renames the temporary (a link's target) */
    bool direct;     /* fp writes the target itself (device, FIFO, descriptor) */
} nt_atomic_file;

/* Makes a temporary path beside `path` (".NAME.tmp-PID-N") into temp (size >= 1100). */
NT_API nt_result nt_atomic_temp_path(const char *path, char *temp, size_t size, nt_error *err);
/* Renames a complete temporary into place, removing it on failure: a target that cannot be a
 * file (a directory, no permission, a read-only file system) is NT_ERR_INPUT "cannot write",
 * anything else NT_ERR_IO. */
NT_API nt_result nt_atomic_rename(const char *temp, const char *path, nt_error *err);
/* Resolves path, then opens the temporary (or a direct target) for writing; an unwritable or
 * unsuitable location is NT_ERR_INPUT naming the path. */
NT_API nt_result nt_atomic_file_open(nt_atomic_file *f, const char *path, nt_error *err);
/* Flushes, closes and renames into place; on failure removes the temporary (NT_ERR_IO). */
NT_API nt_result nt_atomic_file_commit(nt_atomic_file *f, nt_error *err);
/* Closes and removes the temporary; safe to call after commit or on a zeroed struct. */
NT_API void nt_atomic_file_abort(nt_atomic_file *f);

#ifdef __cplusplus
}
#endif

#endif
