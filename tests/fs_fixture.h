/* nutate — a temporary directory and file helpers for the tests that write outputs (PNG, video).
 *
 *   int main(void) {
 *       if (!fs_tempdir_create("test_png")) return 1;   // $TMPDIR (or /tmp)/test_png_XXXXXX
 *       RUN(...);                                       // fs_at("x.png") names a file in it
 *       return fs_tempdir_finish(nt_test_finish());      // removed, failed checks or not
 *   }
 *
 * The directory lives under $TMPDIR or /tmp, not the working directory (a run by hand from the
 * repository root must leave nothing there), and it is removed whether the checks passed or not:
 * by fs_tempdir_finish at the end of main and, for a test that exit()s on the way, by an atexit
 * handler. NUTATE_TEST_KEEP=1 keeps it (its path is printed) for looking at what was written.
 * Include after the feature-test macro of the test (mkdtemp, lstat need POSIX 2008). */
#ifndef NT_FS_FIXTURE_H
#define NT_FS_FIXTURE_H

#include <dirent.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

static char fs_dir[512];

/* "<fs_dir>/<name>"; four buffers in turn, so up to four results can be used at once. */
static inline const char *fs_at(const char *name)
{
    static char buf[4][1024];
    static int k;
    k = (k + 1) % 4;
    snprintf(buf[k], sizeof buf[k], "%s/%s", fs_dir, name);
    return buf[k];
}

static inline bool fs_exists(const char *path)
{
    struct stat st;
    return stat(path, &st) == 0;
}

/* Number of entries in d other than . and .. whose name contains `part`; -1 when d cannot be
 * opened. */
static inline int fs_count_entries(const char *d, const char *part)
{
    DIR *dp = opendir(d);
    if (!dp)
        return -1;
    int n = 0;
    struct dirent *e;
    while ((e = readdir(dp)))
        if (strcmp(e->d_name, ".") && strcmp(e->d_name, "..") && strstr(e->d_name, part))
            n++;
    closedir(dp);
    return n;
}

/* The whole file, NUL-terminated (one byte more than *len); NULL when it cannot be read. */
static inline unsigned char *fs_slurp(const char *path, size_t *len)
{
    FILE *f = fopen(path, "rb");
    if (!f)
        return NULL;
    fseek(f, 0, SEEK_END);
    long n = ftell(f);
    fseek(f, 0, SEEK_SET);
    unsigned char *b = n >= 0 ? malloc((size_t)n + 1) : NULL;
    if (!b) {
        fclose(f);
        return NULL;
    }
    *len = fread(b, 1, (size_t)n, f);
    b[*len] = 0;
    fclose(f);
    return b;
}

/* Removes path and, for a directory, everything below it (links are removed, not followed).
 * 0 on success. */
static inline int fs_remove_tree(const char *path)
{
    struct stat st;
    if (lstat(path, &st) != 0)
        return -1;
    if (!S_ISDIR(st.st_mode))
        return unlink(path);
    DIR *dp = opendir(path);
    if (!dp)
        return -1;
    int rc = 0;
    struct dirent *e;
    while ((e = readdir(dp))) {
        if (!strcmp(e->d_name, ".") || !strcmp(e->d_name, ".."))
            continue;
        char sub[1024];
        int n = snprintf(sub, sizeof sub, "%s/%s", path, e->d_name);
        if (n < 0 || (size_t)n >= sizeof sub || fs_remove_tree(sub) != 0)
            rc = -1;
    }
    closedir(dp);
    return rmdir(path) == 0 ? rc : -1;
}

static inline bool fs_keep(void)
{
    const char *k = getenv("NUTATE_TEST_KEEP");
    return k && k[0] && strcmp(k, "0") != 0;
}

/* Removes fs_dir (once); 0 on success or when there is nothing (left) to remove. */
static inline int fs_tempdir_remove(void)
{
    if (!fs_dir[0])
        return 0;
    int rc = 0;
    if (fs_keep())
        fprintf(stderr, "kept %s (NUTATE_TEST_KEEP)\n", fs_dir);
    else
        rc = fs_remove_tree(fs_dir);
    fs_dir[0] = 0;
    return rc;
}

static inline void fs_tempdir_atexit(void)
{
    fs_tempdir_remove();
}

/* Makes fs_dir = $TMPDIR/<prefix>_XXXXXX (or /tmp/...) and arranges its removal at exit; NULL
 * (with a message) on failure. */
static inline const char *fs_tempdir_create(const char *prefix)
{
    const char *tmp = getenv("TMPDIR");
    if (!tmp || !tmp[0])
        tmp = "/tmp";
    snprintf(fs_dir, sizeof fs_dir, "%s/%s_XXXXXX", tmp, prefix);
    if (!mkdtemp(fs_dir)) {
        perror(fs_dir);
        fs_dir[0] = 0;
        return NULL;
    }
    atexit(fs_tempdir_atexit);
    return fs_dir;
}

/* The end of main: removes fs_dir and returns rc, or 1 if the directory could not be removed. */
static inline int fs_tempdir_finish(int rc)
{
    return fs_tempdir_remove() == 0 ? rc : 1;
}

#endif
