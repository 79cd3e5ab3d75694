/* nutate — all-or-nothing outputs (src/core/atomic_file.c) and the targets that must not be
 * replaced by a rename: a FIFO is written through (a reader thread gets every byte) and is still
 * a FIFO after commit and after abort; a symbolic link, to an existing file or to one not yet
 * there, stays a link while the file it names gets the output; a regular file is replaced
 * whole, with no temporary left beside it. */
#include <fcntl.h>
#include <poll.h>
#include <pthread.h>
#include <sys/stat.h>

#include "fs_fixture.h"
#include "nt_test.h"
#include "nutate/atomic_file.h"

static bool is_fifo(const char *p)
{
    struct stat st;
    return lstat(p, &st) == 0 && S_ISFIFO(st.st_mode);
}

static bool is_link(const char *p)
{
    struct stat st;
    return lstat(p, &st) == 0 && S_ISLNK(st.st_mode);
}

static void write_text(const char *path, const char *text, bool commit)
{
    nt_error err = { 0 };
    nt_atomic_file f;
    ENSURE_MSG(nt_atomic_file_open(&f, path, &err) == NT_OK, "%s", err.message);
    if (!f.fp)
        return;
    fputs(text, f.fp);
    if (commit)
        ENSURE_MSG(nt_atomic_file_commit(&f, &err) == NT_OK, "%s", err.message);
    else
        nt_atomic_file_abort(&f);
}

static void test_regular_file_replaced_whole(void)
{
    const char *p = fs_at("plain.txt");
    write_text(p, "old\n", true);
    write_text(p, "new\n", true);
    size_t n = 0;
    unsigned char *got = fs_slurp(p, &n);
    ENSURE(got && n == 4 && memcmp(got, "new\n", 4) == 0);
    free(got);
    write_text(p, "aborted\n", false); /* abort: the old file stays, no temporary */
    got = fs_slurp(p, &n);
    ENSURE(got && n == 4 && memcmp(got, "new\n", 4) == 0);
    free(got);
    ENSURE(fs_count_entries(fs_dir, ".tmp-") == 0);
    ENSURE(!nt_atomic_is_direct(p));
}

static void test_symlink_stays_a_link(void)
{
    const char *target = fs_at("target.txt"), *link = fs_at("link.txt"), *dangling = fs_at("dangling.txt");
    write_text(target, "one\n", true);
    ENSURE(symlink("target.txt", link) == 0);
    write_text(link, "two\n", true);
    ENSURE_MSG(is_link(link), "the link was replaced by a file");
    size_t n = 0;
    unsigned char *got = fs_slurp(target, &n);
    ENSURE(got && n == 4 && memcmp(got, "two\n", 4) == 0);
    free(got);
    /* a link to a file not yet there (relative to the link's directory) */
    ENSURE(symlink("later.txt", dangling) == 0);
    write_text(dangling, "three\n", true);
    ENSURE_MSG(is_link(dangling), "the dangling link was replaced by a file");
    got = fs_slurp(fs_at("later.txt"), &n);
    ENSURE(got && n == 6 && memcmp(got, "three\n", 6) == 0);
    free(got);
    ENSURE(fs_count_entries(fs_dir, ".tmp-") == 0);
}

typedef struct reader { const char *path; char got[64]; size_t n; } reader;

/* Reads what comes through the FIFO until its writer closes it. Opened non-blocking and polled
 * with a timeout, so a regression that never opens the FIFO fails the checks instead of hanging
 * the test (Linux reports no POLLHUP on a FIFO until a first writer has come and gone). */
static void *read_fifo(void *arg)
{
    reader *r = arg;
    int fd = open(r->path, O_RDONLY | O_NONBLOCK);
    if (fd < 0)
        return NULL;
    for (;;) {
        struct pollfd pfd = { .fd = fd, .events = POLLIN };
        if (poll(&pfd, 1, 10000) <= 0)
            break; /* 10 s without the writer: it never came */
        ssize_t k = read(fd, r->got + r->n, sizeof r->got - 1 - r->n);
        if (k <= 0)
            break; /* the writer closed */
        r->n += (size_t)k;
    }
    close(fd);
    return NULL;
}

static void test_fifo_written_through_and_kept(void)
{
    const char *p = fs_at("pipe");
    ENSURE(mkfifo(p, 0600) == 0);
    ENSURE(nt_atomic_is_direct(p));
    char temp[1100];
    nt_error err = { 0 };
    ENSURE(nt_atomic_temp_path(p, temp, sizeof temp, &err) == NT_OK && strcmp(temp, p) == 0);
    for (int commit = 1; commit >= 0; commit--) {
        reader r = { .path = p };
        pthread_t t;
        ENSURE(pthread_create(&t, NULL, read_fifo, &r) == 0);
        write_text(p, "through the pipe\n", commit);
        pthread_join(t, NULL);
        ENSURE_MSG(r.n == 17 && memcmp(r.got, "through the pipe\n", 17) == 0, "reader got %zu bytes", r.n);
        ENSURE_MSG(is_fifo(p), "the FIFO is gone after %s", commit ? "commit" : "abort");
    }
    nt_atomic_remove_temp(p, p); /* a direct target is never removed */
    ENSURE(is_fifo(p));
    ENSURE(nt_atomic_is_direct("/dev/null")); /* stat only: nothing is written to /dev */
}

int main(void)
{
    if (!fs_tempdir_create("test_atomic_file"))
        return 1;
    RUN(test_regular_file_replaced_whole);
    RUN(test_symlink_stays_a_link);
    RUN(test_fifo_written_through_and_kept);
    return fs_tempdir_finish(nt_test_finish());
}
