/* nutate — fuzzes the whole command line: the input is an argv and an environment, run as the real
 * `nutate` process (NT_FUZZ_NUTATE: the build's own, with its sanitizers) in a fresh directory.
 *
 * Input: one line a token. A line "@NAME=VALUE" sets NAME for the run (NUTATE_GL, TMPDIR: inside
 * the directory, "" for unset or /nonexistent; NUTATE_OSMESA_LIBRARY); every other line is the next argument, the first
 * being the verb. So that a finding is a fault of nutate's and not a request the input made, a
 * token cannot leave the directory: a '/' survives only in the few tokens listed in
 * `inside_paths`, and ".." becomes "__"; --no-limits is dropped and numbers above 512 become 512
 * (the memory of a machine shared with others); render and still get a small default frame
 * size, rate and duration before the input's own options, which win.
 *
 * Invariants (a violation aborts, so libFuzzer keeps the input):
 * - the exit status is 0, 1, 2 or 3; no signal, no sanitizer report (exitcode 86);
 * - a run still going after 3 s is sent SIGALRM (docs/signals.md) and must then exit 142 within
 *   30 s: every run is bounded and interruptible;
 * - no temporary is left (".NAME.tmp-PID-N", ".NAME.tmp-XXXXXX/", "nutate-stage-PID-N"), in the
 *   directory or in /tmp;
 * - nothing outside the directory changed: a sentinel beside it keeps its contents, and the
 *   directory above holds nothing new. */
#define _GNU_SOURCE
#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <fnmatch.h>
#include <signal.h>
#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "core/remove_tree.h"

#ifndef NT_FUZZ_NUTATE
#error "NT_FUZZ_NUTATE: the path of the nutate binary (cmake/part_fuzz.cmake)"
#endif
#ifndef NT_FUZZ_SOURCE_DIR
#error "NT_FUZZ_SOURCE_DIR: the source tree, for the fixture files"
#endif

#define MAX_ARGS 40
#define MAX_TOKEN 512

static const char *const inside_paths[] = { "/dev/null", "/dev/stdout", "/dev/full", "sub/a.mp4", "sub/f_%03d.png",
                                            "sub/",      "sub/a.csv",   "./a.ini",   NULL };

static const char scenario_text[] = "[scenario]\nduration = 0.5\n[body]\nshape = cylinder\nradius = 0.5\n"
                                    "length = 0.3\nmass = 10\n[initial]\nomega = 0.1 0 1\n";
static const char composite_text[] = "[scenario]\ntitle = two\npanes = retrograde a.ini\nduration = 0.5\n";

static char g_base[4096]; /* the fuzzer's own directory: outside/ and one run at a time */
static char g_run[4200];  /* the run's directory */
static unsigned g_runs;

static void die(const char *what, char **argv)
{
    fprintf(stderr, "fuzz_cli: %s\n  argv:", what);
    for (int i = 0; argv && argv[i]; i++)
        fprintf(stderr, " '%s'", argv[i]);
    fprintf(stderr, "\n");
    abort();
}

static void write_file(const char *dir, const char *name, const void *data, size_t size)
{
    char path[4400];
    snprintf(path, sizeof path, "%s/%s", dir, name);
    FILE *f = fopen(path, "wb");
    if (!f || fwrite(data, 1, size, f) != size || fclose(f) != 0) {
        fprintf(stderr, "fuzz_cli: cannot write %s: %s\n", path, strerror(errno));
        abort();
    }
}

static void copy_file(const char *from, const char *dir, const char *name)
{
    static char buf[1 << 16];
    FILE *f = fopen(from, "rb");
    size_t n = f ? fread(buf, 1, sizeof buf, f) : 0;
    if (f)
        fclose(f);
    write_file(dir, name, buf, n);
}

/* The first temporary under path (depth-first), or NULL. */
static const char *find_temporary(const char *path, char *found, size_t size)
{
    DIR *d = opendir(path);
    struct dirent *e;
    const char *hit = NULL;
    while (!hit && d && (e = readdir(d))) {
        if (!strcmp(e->d_name, ".") || !strcmp(e->d_name, ".."))
            continue;
        char sub[4400];
        snprintf(sub, sizeof sub, "%s/%s", path, e->d_name);
        if (fnmatch(".*.tmp-*", e->d_name, 0) == 0 || fnmatch("nutate-stage-*", e->d_name, 0) == 0) {
            snprintf(found, size, "%s", sub);
            hit = found;
        }
        struct stat st;
        if (!hit && lstat(sub, &st) == 0 && S_ISDIR(st.st_mode))
            hit = find_temporary(sub, found, size);
    }
    if (d)
        closedir(d);
    return hit;
}

static int init(void)
{
    const char *tmp = getenv("TMPDIR");
    snprintf(g_base, sizeof g_base, "%s/nutate-fuzz-cli-%ld", tmp && *tmp ? tmp : "/tmp", (long)getpid());
    nt_remove_tree(g_base);
    char outside[4400];
    snprintf(outside, sizeof outside, "%s/outside", g_base);
    if (mkdir(g_base, 0700) != 0 || mkdir(outside, 0700) != 0) {
        fprintf(stderr, "fuzz_cli: cannot make %s: %s\n", outside, strerror(errno));
        abort();
    }
    write_file(outside, "sentinel.ini", scenario_text, sizeof scenario_text - 1);
    return 0;
}

static void make_run_dir(void)
{
    snprintf(g_run, sizeof g_run, "%s/run-%u", g_base, g_runs++);
    char sub[4400];
    snprintf(sub, sizeof sub, "%s/sub", g_run);
    if (mkdir(g_run, 0700) != 0 || mkdir(sub, 0700) != 0) {
        fprintf(stderr, "fuzz_cli: cannot make %s: %s\n", g_run, strerror(errno));
        abort();
    }
    snprintf(sub, sizeof sub, "%s/tmp", g_run);
    mkdir(sub, 0700);
    write_file(g_run, "a.ini", scenario_text, sizeof scenario_text - 1);
    write_file(g_run, "comp.ini", composite_text, sizeof composite_text - 1);
    copy_file(NT_FUZZ_SOURCE_DIR "/fuzz/seeds/png/rgb.png", g_run, "a.png");
    copy_file(NT_FUZZ_SOURCE_DIR "/fuzz/seeds/png/rgba.png", g_run, "b.png");
    copy_file(NT_FUZZ_SOURCE_DIR "/fuzz/seeds/video/tiny.mp4", g_run, "a.mp4");
    copy_file(NT_FUZZ_SOURCE_DIR "/fuzz/seeds/video/tiny.webm", g_run, "b.webm");
    char link[4400];
    snprintf(link, sizeof link, "%s/devnull.mp4", g_run);
    if (symlink("/dev/null", link) != 0)
        abort();
}

/* What is outside the run's directory, as one string: the base's names and the sentinel's. */
static void outside_state(char *dest, size_t size)
{
    size_t used = 0;
    dest[0] = 0;
    DIR *d = opendir(g_base);
    struct dirent *e;
    while (d && (e = readdir(d)))
        if (strncmp(e->d_name, "run-", 4) != 0 && used < size)
            used += (size_t)snprintf(dest + used, size - used, "%s ", e->d_name);
    if (d)
        closedir(d);
    char path[4400];
    snprintf(path, sizeof path, "%s/outside", g_base);
    d = opendir(path);
    while (d && (e = readdir(d))) {
        struct stat st;
        char f[4800];
        snprintf(f, sizeof f, "%s/%s", path, e->d_name);
        if (used < size && lstat(f, &st) == 0)
            used += (size_t)snprintf(dest + used, size - used, "%s:%lld:%lld ", e->d_name, (long long)st.st_size,
                                     (long long)st.st_mtime);
    }
    if (d)
        closedir(d);
}

/* A token that cannot leave the run's directory (see the top). */
static void confine(char *t)
{
    const char *eq = strchr(t, '=');
    for (int i = 0; inside_paths[i]; i++)
        if (!strcmp(t, inside_paths[i]) || (eq && !strcmp(eq + 1, inside_paths[i])))
            return;
    for (char *p = t; *p; p++)
        if (*p == '/')
            *p = '_';
    for (char *p = strstr(t, ".."); p; p = strstr(p, ".."))
        p[0] = p[1] = '_';
    char *end;
    long v = strtol(t, &end, 10);
    if (end != t && !*end && v > 512)
        snprintf(t, MAX_TOKEN, "512");
}

static bool allowed_env(const char *name)
{
    return !strcmp(name, "NUTATE_GL") || !strcmp(name, "TMPDIR") || !strcmp(name, "NUTATE_OSMESA_LIBRARY");
}

static void run(char **argv, char **envp_set, int env_count)
{
    char before[8192], after[8192];
    outside_state(before, sizeof before);
    pid_t pid = fork();
    if (pid < 0)
        abort();
    if (pid == 0) {
        if (chdir(g_run) != 0)
            _exit(99);
        char tmpdir[4400];
        snprintf(tmpdir, sizeof tmpdir, "%s/tmp", g_run);
        setenv("TMPDIR", tmpdir, 1);
        setenv("ASAN_OPTIONS", "exitcode=86:detect_leaks=0:abort_on_error=0", 1);
        setenv("UBSAN_OPTIONS", "exitcode=86:halt_on_error=1:print_stacktrace=1", 1);
        unsetenv("NUTATE_GL");
        for (int i = 0; i < env_count; i++) {
            char *eq = strchr(envp_set[i], '=');
            *eq = 0;
            const char *v = eq + 1;
            char abs[4600];
            if (!strcmp(envp_set[i], "TMPDIR") && *v && strcmp(v, "/nonexistent") != 0) {
                snprintf(abs, sizeof abs, "%s/%s", g_run, v); /* inside, whatever it names */
                v = abs;
            }
            if (!strcmp(envp_set[i], "TMPDIR") && !*v)
                unsetenv("TMPDIR");
            else
                setenv(envp_set[i], v, 1);
        }
        int null = open("/dev/null", O_RDWR);
        dup2(null, 0);
        dup2(null, 1);
        if (!getenv("NUTATE_FUZZ_VERBOSE"))
            dup2(null, 2);
        execv(NT_FUZZ_NUTATE, argv);
        _exit(98);
    }
    int status = 0;
    bool alarmed = false;
    struct timespec start, now;
    clock_gettime(CLOCK_MONOTONIC, &start);
    for (;;) {
        pid_t w = waitpid(pid, &status, WNOHANG);
        if (w == pid)
            break;
        clock_gettime(CLOCK_MONOTONIC, &now);
        double s = (double)(now.tv_sec - start.tv_sec) + 1e-9 * (double)(now.tv_nsec - start.tv_nsec);
        if (!alarmed && s > 3.0) {
            kill(pid, SIGALRM);
            alarmed = true;
        }
        if (s > 33.0) {
            kill(pid, SIGKILL);
            waitpid(pid, &status, 0);
            die("still running 30 s after SIGALRM: not interruptible", argv);
        }
        struct timespec ts = { 0, 5 * 1000 * 1000 };
        nanosleep(&ts, NULL);
    }
    char msg[5000];
    if (WIFSIGNALED(status)) {
        snprintf(msg, sizeof msg, "killed by signal %d", WTERMSIG(status));
        die(msg, argv);
    }
    int rc = WEXITSTATUS(status);
    if (rc == 98 || rc == 99) {
        fprintf(stderr, "fuzz_cli: cannot run %s\n", NT_FUZZ_NUTATE);
        abort();
    }
    if (!(rc >= 0 && rc <= 3) && !(alarmed && rc == 128 + SIGALRM)) {
        snprintf(msg, sizeof msg, "exit status %d (want 0..3%s)", rc, alarmed ? ", or 142 after SIGALRM" : "");
        die(msg, argv);
    }
    char found[4600];
    if (find_temporary(g_run, found, sizeof found)) {
        snprintf(msg, sizeof msg, "a temporary was left: %s (exit %d)", found, rc);
        die(msg, argv);
    }
    char stage[64];
    snprintf(stage, sizeof stage, "nutate-stage-%ld-", (long)pid);
    DIR *d = opendir("/tmp");
    struct dirent *e;
    while (d && (e = readdir(d)))
        if (strncmp(e->d_name, stage, strlen(stage)) == 0) {
            snprintf(msg, sizeof msg, "a staging file was left: /tmp/%s", e->d_name);
            die(msg, argv);
        }
    if (d)
        closedir(d);
    outside_state(after, sizeof after);
    if (strcmp(before, after) != 0) {
        snprintf(msg, sizeof msg, "outside the directory changed: before '%.200s', after '%.200s'", before, after);
        die(msg, argv);
    }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static int ready = -1;
    if (ready < 0)
        ready = init();
    static char tokens[MAX_ARGS + 12][MAX_TOKEN];
    char *argv[MAX_ARGS + 16];
    char *env[8];
    int argc = 0, envc = 0, count = 0;
    argv[argc++] = (char *)"nutate";
    size_t i = 0;
    while (i < size && count < MAX_ARGS) {
        size_t j = i;
        while (j < size && data[j] != '\n')
            j++;
        size_t n = j - i < MAX_TOKEN - 1 ? j - i : MAX_TOKEN - 1;
        char *t = tokens[count++];
        memcpy(t, data + i, n);
        t[n] = 0;
        i = j + 1;
        if (strlen(t) != n) /* a NUL byte: no argv can hold one */
            continue;
        if (t[0] == '@') {
            char *eq = strchr(t, '=');
            if (eq && envc < 8) {
                *eq = 0;
                bool ok = allowed_env(t + 1);
                *eq = '=';
                if (ok && (!strchr(eq + 1, '/') || !strcmp(eq + 1, "/nonexistent")))
                    env[envc++] = t + 1;
            }
            continue;
        }
        if (!strcmp(t, "--no-limits"))
            continue;
        confine(t);
        argv[argc++] = t;
        /* render and still: a small frame unless the input says otherwise */
        if (argc == 2 && (!strcmp(t, "render") || !strcmp(t, "still"))) {
            static char small[][12] = {
                "--width", "32", "--height", "18", "--fps", "4", "--duration", "0.5", "--quiet"
            };
            for (size_t k = 0; k < sizeof small / sizeof small[0]; k++)
                argv[argc++] = small[k];
        }
    }
    argv[argc] = NULL;
    if (argc < 2)
        return 0;
    make_run_dir();
    run(argv, env, envc);
    nt_remove_tree(g_run);
    return 0;
}
