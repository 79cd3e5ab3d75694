/* What an output path resolves to (nutate/atomic_file.h, docs/output.md): regular and new
 * files are replaced atomically, links are followed to their final target, FIFOs and descriptor
 * aliases are written in place, directories are refused, and two names of one file are found
 * the same (hard link, symbolic link, another spelling) while two different files are not. */
#define _XOPEN_SOURCE 700 /* realpath */
#include <limits.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "fs_fixture.h"
#include "nt_test.h"
#include "nutate/atomic_file.h"

static nt_error g_err;
static nt_error *err = &g_err;
static nt_output_target ta, tb;

static void touch(const char *path)
{
    FILE *f = fopen(path, "wb");
    if (f)
        fclose(f);
}

static void test_regular_and_new(void)
{
    touch(fs_at("r.csv"));
    ENSURE_OK(nt_output_target_resolve(fs_at("r.csv"), &ta, err), err);
    ENSURE(!ta.direct && ta.exists && ta.fd == -1);
    ENSURE(strcmp(ta.path, fs_at("r.csv")) == 0);
    ENSURE_OK(nt_output_target_resolve(fs_at("new.csv"), &tb, err), err);
    ENSURE(!tb.direct && !tb.exists);
    /* the canonical name is the real directory's + the name, whatever the spelling */
    char real[PATH_MAX], want[PATH_MAX + 16];
    ENSURE(realpath(fs_at(""), real) != NULL);
    snprintf(want, sizeof want, "%s/new.csv", real);
    ENSURE_MSG(strcmp(tb.canon, want) == 0, "%s vs %s", tb.canon, want);
}

static void test_refused(void)
{
    mkdir(fs_at("d"), 0755);
    ENSURE(nt_output_target_resolve(fs_at("d"), &ta, err) == NT_ERR_INPUT);
    ENSURE(strstr(err->message, "is a directory") != NULL);
    ENSURE(nt_output_target_resolve(fs_at("x.csv/"), &ta, err) == NT_ERR_INPUT);
    ENSURE(nt_output_target_resolve(fs_at("nodir/x.csv"), &ta, err) == NT_ERR_INPUT);
    ENSURE(nt_output_target_resolve("", &ta, err) == NT_ERR_INPUT);
    /* a loop of links is no file */
    ENSURE(symlink("loop2", fs_at("loop1")) == 0 && symlink("loop1", fs_at("loop2")) == 0);
    ENSURE(nt_output_target_resolve(fs_at("loop1"), &ta, err) == NT_ERR_INPUT);
}

static void test_links_and_fifos(void)
{
    touch(fs_at("target.png"));
    ENSURE(symlink("target.png", fs_at("l1.png")) == 0);
    ENSURE(symlink("l1.png", fs_at("l2.png")) == 0);
    ENSURE_OK(nt_output_target_resolve(fs_at("l2.png"), &ta, err), err);
    ENSURE_MSG(strcmp(ta.path, fs_at("target.png")) == 0, "%s", ta.path);
    ENSURE(!ta.direct);
    mkdir(fs_at("sub"), 0755);
    ENSURE(symlink("sub/later.png", fs_at("dangling.png")) == 0);
    ENSURE_OK(nt_output_target_resolve(fs_at("dangling.png"), &ta, err), err);
    ENSURE(strcmp(ta.path, fs_at("sub/later.png")) == 0 && !ta.exists);
    ENSURE(mkfifo(fs_at("f"), 0644) == 0);
    ENSURE_OK(nt_output_target_resolve(fs_at("f"), &ta, err), err);
    ENSURE(ta.direct && ta.fd == -1);
    ENSURE_OK(nt_output_target_resolve("/dev/stdout", &ta, err), err);
    ENSURE(ta.direct && ta.fd == 1);
    ENSURE_OK(nt_output_target_resolve("/dev/null", &ta, err), err);
    ENSURE(ta.direct);
}

static void test_same_file(void)
{
    touch(fs_at("a.mp4"));
    touch(fs_at("b.mp4"));
    ENSURE(link(fs_at("a.mp4"), fs_at("hard.md5")) == 0);
    ENSURE(symlink("a.mp4", fs_at("soft.md5")) == 0);
    ENSURE(nt_output_check_distinct("-o", fs_at("a.mp4"), "--framemd5", fs_at("hard.md5"), err) == NT_ERR_INPUT);
    ENSURE(strstr(err->message, "same file") != NULL);
    ENSURE(nt_output_check_distinct("-o", fs_at("a.mp4"), "--framemd5", fs_at("soft.md5"), err) == NT_ERR_INPUT);
    ENSURE(nt_output_check_distinct("-o", fs_at("a.mp4"), "--framemd5", fs_at("sub/../a.mp4"), err) == NT_ERR_INPUT);
    ENSURE(nt_output_check_distinct("-o", fs_at("a.mp4"), "--framemd5", fs_at("b.mp4"), err) == NT_OK);
    /* not yet existing: by canonical name */
    ENSURE(nt_output_check_distinct("-o", fs_at("n.mp4"), "--framemd5", fs_at("./n.mp4"), err) == NT_ERR_INPUT);
    ENSURE(nt_output_check_distinct("-o", fs_at("n.mp4"), "--framemd5", fs_at("n.md5"), err) == NT_OK);
    /* two descriptors onto one terminal or pipe are not one file anyone could lose */
    ENSURE(nt_output_check_distinct("-o", "/dev/stdout", "--framemd5", "/dev/stdout", err) == NT_OK);
}

/* The atomic file writes a link's target and leaves the link; into a FIFO it writes in place. */
static void test_atomic_file_through_link(void)
{
    nt_atomic_file f;
    ENSURE_OK(nt_atomic_file_open(&f, fs_at("l2.png"), err), err);
    if (!f.fp)
        return;
    fputs("new", f.fp);
    ENSURE_OK(nt_atomic_file_commit(&f, err), err);
    struct stat st;
    ENSURE(lstat(fs_at("l2.png"), &st) == 0 && S_ISLNK(st.st_mode));
    ENSURE(stat(fs_at("target.png"), &st) == 0 && st.st_size == 3);
}

int main(void)
{
    if (!fs_tempdir_create("test_output_target"))
        return 1;
    RUN(test_regular_and_new);
    RUN(test_refused);
    RUN(test_links_and_fifos);
    RUN(test_same_file);
    RUN(test_atomic_file_through_link);
    return fs_tempdir_finish(nt_test_finish());
}
