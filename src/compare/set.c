/* nutate — a compare set: pairing two files or two directories (by relative path, with VTK-style
 * alternate baselines NAME_N.EXT), and comparing the pairs on worker threads.
 *
 * Workers take the next pair from one atomic counter, so a slow pair (a video) does not hold a
 * fixed share back; each pair is independent (its own decoders and buffers) and writes only its
 * own slot and files, so the results are the same for any --jobs. */
#include <ctype.h>
#include <dirent.h>
#include <errno.h>
#include <pthread.h>
#include <stdarg.h>
#include <stdatomic.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "compare_internal.h"
#include "output_cancel.h"
#include "remove_tree.h"

#define WALK_MAX_DEPTH 64
#define MAX_JOBS 256

const char *nt_compare_status_name(nt_compare_status s)
{
    static const char *const names[] = { "pass", "fail", "missing", "extra", "mismatch", "unreadable" };
    return (unsigned)s < sizeof names / sizeof names[0] ? names[s] : "unknown";
}

nt_compare_set_def nt_compare_set_def_default(void)
{
    return (nt_compare_set_def){ .def = nt_compare_def_default(), .limits = nt_compare_limits_default() };
}

char *nt_compare_strdup(const char *s)
{
    if (!s)
        return NULL;
    size_t n = strlen(s) + 1;
    char *d = malloc(n);
    return d ? memcpy(d, s, n) : NULL;
}

void nt_compare_appendf(char *dest, size_t size, size_t *len, const char *fmt, ...)
{
    if (*len >= size)
        return;
    va_list ap;
    va_start(ap, fmt);
    int n = vsnprintf(dest + *len, size - *len, fmt, ap);
    va_end(ap);
    if (n > 0)
        *len = *len + (size_t)n < size ? *len + (size_t)n : size - 1;
}

/* A growing list of relative paths. */
typedef struct names {
    char **v;
    int n, cap;
} names;

static void names_free(names *l)
{
    for (int i = 0; i < l->n; i++)
        free(l->v[i]);
    free(l->v);
    memset(l, 0, sizeof *l);
}

static nt_result names_push(names *l, const char *s, nt_error *err)
{
    if (l->n == l->cap) {
        int cap = l->cap ? 2 * l->cap : 64;
        char **v = realloc(l->v, (size_t)cap * sizeof *v);
        if (!v)
            return nt_error_set(err, NT_ERR_NOMEM, "compare: out of memory listing files");
        l->v = v, l->cap = cap;
    }
    if (!(l->v[l->n] = nt_compare_strdup(s)))
        return nt_error_set(err, NT_ERR_NOMEM, "compare: out of memory listing files");
    l->n++;
    return NT_OK;
}

static int cmp_str(const void *a, const void *b)
{
    return strcmp(*(char *const *)a, *(char *const *)b);
}

static bool compared_extension(const char *name)
{
    static const char *const exts[] = { "png", "mp4", "webm", "gif", "mkv", "mov", "avi" };
    const char *dot = strrchr(name, '.');
    if (!dot || dot == name)
        return false;
    for (size_t i = 0; i < sizeof exts / sizeof exts[0]; i++) {
        const char *e = exts[i], *s = dot + 1;
        while (*e && tolower((unsigned char)*s) == *e)
            e++, s++;
        if (!*e && !*s)
            return true;
    }
    return false;
}

/* Every compared file below root/rel, as paths relative to root (not inside a nutate report). */
static nt_result walk(const char *root, const char *rel, int depth, names *out, nt_error *err)
{
    char dir[4096];
    snprintf(dir, sizeof dir, "%s%s%s", root, *rel ? "/" : "", rel);
    if (depth > WALK_MAX_DEPTH)
        return nt_error_set(err, NT_ERR_INPUT, "%s: directories nested deeper than %d (a link loop?)", dir,
                            WALK_MAX_DEPTH);
    DIR *d = opendir(dir);
    if (!d)
        return nt_error_set(err, NT_ERR_INPUT, "%s: cannot read the directory: %s", dir, strerror(errno));
    nt_result r = NT_OK;
    struct dirent *e;
    while (r == NT_OK && (e = readdir(d))) {
        if (e->d_name[0] == '.')
            continue; /* ".", "..", and hidden files (a report's staging, editors' files) */
        char sub[4096], full[8200];
        int n = snprintf(sub, sizeof sub, "%s%s%s", rel, *rel ? "/" : "", e->d_name);
        if (n < 0 || (size_t)n >= sizeof sub) {
            r = nt_error_set(err, NT_ERR_INPUT, "%s/%s: path too long", dir, e->d_name);
            break;
        }
        snprintf(full, sizeof full, "%s/%s", root, sub);
        struct stat st;
        if (stat(full, &st) != 0)
            continue; /* a dangling link: not a file of either side */
        char marker[8300];
        snprintf(marker, sizeof marker, "%s/.nutate-report", full);
        if (S_ISDIR(st.st_mode) && access(marker, F_OK) == 0)
            continue; /* a report written inside a compared directory is not a render */
        if (S_ISDIR(st.st_mode))
            r = walk(root, sub, depth + 1, out, err);
        else if (S_ISREG(st.st_mode) && compared_extension(e->d_name))
            r = names_push(out, sub, err);
    }
    closedir(d);
    return r;
}

static bool contains(const names *l, const char *s)
{
    return bsearch(&s, l->v, (size_t)l->n, sizeof *l->v, cmp_str) != NULL;
}

/* For NAME_N.EXT (N one or more digits): writes NAME.EXT to base and returns N, else -1. */
static long alternate_of(const char *rel, char *base, size_t size)
{
    const char *dot = strrchr(rel, '.'), *slash = strrchr(rel, '/');
    if (!dot || (slash && dot < slash))
        return -1;
    const char *p = dot;
    while (p > rel && isdigit((unsigned char)p[-1]))
        p--;
    if (p == dot || p - 1 <= rel || p[-1] != '_' || (size_t)(dot - rel) >= size)
        return -1;
    long n = strtol(p, NULL, 10);
    snprintf(base, size, "%.*s%s", (int)(p - 1 - rel), rel, dot);
    return n;
}

typedef struct job {
    nt_compare_set *set;
    char ***baselines; /* per pair: NT_COMPARE_MAX_BASELINES paths (NULL-terminated) */
    int *baseline_count;
    const char *diff;
    atomic_int next;
    pthread_mutex_t lock;
    nt_result result;
    nt_error error;
} job;

static void *worker(void *arg)
{
    job *j = arg;
    for (;;) {
        int i = atomic_fetch_add(&j->next, 1);
        if (i >= j->set->count)
            break;
        nt_compare_pair *p = &j->set->pairs[i];
        bool lone = p->status != NT_PAIR_PASS || !p->actual || !p->expected; /* MISSING or EXTRA */
        if (lone && !j->set->report_stage)
            continue; /* decided when pairing */
        nt_result r;
        nt_error e = { 0 };
        struct timespec t0, t1;
        clock_gettime(CLOCK_MONOTONIC, &t0);
        if (lone)
            r = nt_compare_pair_report_lone(j->set, p, i, &e);
        else if (nt_output_cancel_requested())
            r = nt_error_set(&e, NT_ERR_INTERRUPTED, "compare: interrupted");
        else
            r = nt_compare_pair_run(j->set, p, j->baselines[i], j->baseline_count[i], i, j->diff, &e);
        clock_gettime(CLOCK_MONOTONIC, &t1);
        p->seconds = (double)(t1.tv_sec - t0.tv_sec) + 1e-9 * (double)(t1.tv_nsec - t0.tv_nsec);
        if (r != NT_OK) {
            pthread_mutex_lock(&j->lock);
            if (j->result == NT_OK)
                j->result = r, j->error = e;
            pthread_mutex_unlock(&j->lock);
            atomic_store(&j->next, j->set->count); /* the others stop after their pair */
            break;
        }
    }
    return NULL;
}

static int processors(void)
{
    long n = sysconf(_SC_NPROCESSORS_ONLN);
    return n < 1 ? 1 : n > MAX_JOBS ? MAX_JOBS : (int)n;
}

/* Adds a pair; baselines[0] is expected (NULL for EXTRA). */
static nt_result add_pair(nt_compare_set *s, int *cap, char ****bl, int **bc, const char *name, const char *expected,
                          const char *actual, nt_error *err)
{
    if (s->count == *cap || !*bl || !*bc) { /* the lists grow together from none */
        int c = *cap ? 2 * *cap : 16;
        nt_compare_pair *p = realloc(s->pairs, (size_t)c * sizeof *p);
        if (p)
            s->pairs = p;
        char ***b = p ? realloc(*bl, (size_t)c * sizeof *b) : NULL;
        if (b)
            *bl = b;
        int *n = b ? realloc(*bc, (size_t)c * sizeof *n) : NULL;
        if (!n)
            return nt_error_set(err, NT_ERR_NOMEM, "compare: out of memory for %d pairs", c);
        *bc = n, *cap = c;
    }
    nt_compare_pair *p = &s->pairs[s->count];
    memset(p, 0, sizeof *p);
    (*bl)[s->count] = calloc(NT_COMPARE_MAX_BASELINES + 1, sizeof(char *));
    (*bc)[s->count] = 0;
    s->count++;
    p->name = nt_compare_strdup(name);
    p->expected = nt_compare_strdup(expected);
    p->actual = nt_compare_strdup(actual);
    if (!(*bl)[s->count - 1] || !p->name || (expected && !p->expected) || (actual && !p->actual))
        return nt_error_set(err, NT_ERR_NOMEM, "compare: out of memory");
    if (expected) {
        (*bl)[s->count - 1][0] = p->expected;
        (*bc)[s->count - 1] = 1;
    }
    if (!expected) {
        p->status = NT_PAIR_EXTRA;
        snprintf(p->message, sizeof p->message, "%s has no baseline in %s", actual, s->expected_root);
    } else if (!actual) {
        p->status = NT_PAIR_MISSING;
        snprintf(p->message, sizeof p->message, "%s has no actual file in %s (expected %s)", name, s->actual_root,
                 expected);
    }
    return NT_OK;
}

static nt_result add_baseline(char **list, int *count, const char *path, nt_error *err)
{
    if (*count >= NT_COMPARE_MAX_BASELINES)
        return nt_error_set(err, NT_ERR_INPUT, "%s: more than %d baselines for one image", path,
                            NT_COMPARE_MAX_BASELINES);
    if (!(list[*count] = nt_compare_strdup(path)))
        return nt_error_set(err, NT_ERR_NOMEM, "compare: out of memory");
    ++*count;
    return NT_OK;
}

/* Directories: both listed, merged by name, alternates attached to their first baseline. */
static nt_result pair_directories(nt_compare_set *s, int *cap, char ****bl, int **bc, nt_error *err)
{
    names ex = { 0 }, ac = { 0 };
    nt_result r = walk(s->expected_root, "", 0, &ex, err);
    if (r == NT_OK)
        r = walk(s->actual_root, "", 0, &ac, err);
    if (r == NT_OK && ex.n > 1) /* an empty list has no array to pass */
        qsort(ex.v, (size_t)ex.n, sizeof *ex.v, cmp_str);
    if (r == NT_OK && ac.n > 1)
        qsort(ac.v, (size_t)ac.n, sizeof *ac.v, cmp_str);
    char base[4096], pe[8200], pa[8200];
    /* Which expected names are alternates (their base is a baseline, they have no actual). */
    bool *alt = r == NT_OK ? calloc((size_t)ex.n + 1, sizeof *alt) : NULL;
    if (r == NT_OK && !alt)
        r = nt_error_set(err, NT_ERR_NOMEM, "compare: out of memory");
    for (int i = 0; r == NT_OK && i < ex.n; i++)
        alt[i] = alternate_of(ex.v[i], base, sizeof base) >= 0 && contains(&ex, base) && !contains(&ac, ex.v[i]);
    int i = 0, k = 0;
    while (r == NT_OK && (i < ex.n || k < ac.n)) {
        if (i < ex.n && alt[i]) {
            i++;
            continue;
        }
        int c = i >= ex.n ? 1 : k >= ac.n ? -1 : strcmp(ex.v[i], ac.v[k]);
        const char *name = c <= 0 ? ex.v[i] : ac.v[k];
        snprintf(pe, sizeof pe, "%s/%s", s->expected_root, name);
        snprintf(pa, sizeof pa, "%s/%s", s->actual_root, name);
        r = add_pair(s, cap, bl, bc, name, c <= 0 ? pe : NULL, c >= 0 ? pa : NULL, err);
        /* Its alternates: every expected NAME_N.EXT marked above whose base is this name, by N. */
        for (int j = 0; r == NT_OK && c <= 0 && j < ex.n; j++) {
            if (alt[j] && alternate_of(ex.v[j], base, sizeof base) >= 0 && !strcmp(base, name)) {
                snprintf(pe, sizeof pe, "%s/%s", s->expected_root, ex.v[j]);
                r = add_baseline((*bl)[s->count - 1], &(*bc)[s->count - 1], pe, err);
            }
        }
        if (c <= 0)
            i++;
        if (c >= 0)
            k++;
    }
    free(alt);
    names_free(&ex);
    names_free(&ac);
    return r;
}

/* The report's staging directory beside report_dir, with img/ in it. An existing report_dir
 * must be a directory that is empty or holds an earlier report (nt_compare_report_write). */
static nt_result stage_report(nt_compare_set *s, const char *dir, nt_error *err)
{
    struct stat st;
    if (stat(dir, &st) == 0) {
        if (!S_ISDIR(st.st_mode))
            return nt_error_set(err, NT_ERR_INPUT, "--report %s: exists and is not a directory", dir);
        char marker[4200];
        snprintf(marker, sizeof marker, "%s/.nutate-report", dir);
        DIR *d = opendir(dir);
        int entries = 0;
        struct dirent *e;
        while (d && (e = readdir(d)))
            entries += strcmp(e->d_name, ".") != 0 && strcmp(e->d_name, "..") != 0;
        if (d)
            closedir(d);
        if (entries > 0 && access(marker, F_OK) != 0)
            return nt_error_set(err, NT_ERR_INPUT,
                                "--report %s: a directory that is not a nutate report "
                                "(no .nutate-report in it): refusing to replace it",
                                dir);
    }
    size_t n = strlen(dir);
    while (n > 1 && dir[n - 1] == '/')
        n--;
    const char *slash = NULL;
    for (size_t i = 0; i < n; i++)
        if (dir[i] == '/')
            slash = dir + i;
    static atomic_int serial;
    char stage[4200], img[4300];
    int len = slash ? (int)(slash - dir + 1) : 0;
    snprintf(stage, sizeof stage, "%.*s.%.*s.tmp-%ld-%d", len, dir, (int)(n - (size_t)len), dir + len, (long)getpid(),
             atomic_fetch_add(&serial, 1));
    if (mkdir(stage, 0777) != 0)
        return nt_error_set(err, NT_ERR_INPUT, "--report %s: cannot create %s: %s", dir, stage, strerror(errno));
    snprintf(img, sizeof img, "%s/img", stage);
    s->report_stage = nt_compare_strdup(stage);
    if (mkdir(img, 0777) != 0) {
        nt_remove_tree(stage);
        return nt_error_set(err, NT_ERR_IO, "%s: cannot create: %s", img, strerror(errno));
    }
    s->report_dir = nt_compare_strdup(dir);
    if (!s->report_stage || !s->report_dir)
        return nt_error_set(err, NT_ERR_NOMEM, "compare: out of memory");
    return NT_OK;
}

nt_result nt_compare_report_commit(nt_compare_set *s, nt_error *err)
{
    char old[4300];
    snprintf(old, sizeof old, "%s.old", s->report_stage);
    bool moved = rename(s->report_dir, old) == 0;
    if (!moved && errno != ENOENT)
        return nt_error_set(err, NT_ERR_IO, "--report %s: cannot replace it: %s", s->report_dir, strerror(errno));
    if (rename(s->report_stage, s->report_dir) != 0) {
        int e = errno;
        if (moved)
            rename(old, s->report_dir);
        return nt_error_set(err, NT_ERR_IO, "--report %s: cannot move the report into place: %s", s->report_dir,
                            strerror(e));
    }
    if (moved)
        nt_remove_tree(old);
    free(s->report_stage);
    s->report_stage = NULL;
    return NT_OK;
}

static double now_s(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

nt_result nt_compare_set_run(const nt_compare_set_def *def, nt_compare_set **out, nt_error *err)
{
    if (!out)
        return nt_error_set(err, NT_ERR_INPUT, "nt_compare_set_run: out is NULL");
    *out = NULL;
    if (!def || !def->expected || !def->actual)
        return nt_error_set(err, NT_ERR_INPUT, "nt_compare_set_run: %s is NULL",
                            !def             ? "def"
                            : !def->expected ? "expected"
                                             : "actual");
    if (def->alternate_count < 0 || (def->alternate_count > 0 && !def->alternates))
        return nt_error_set(err, NT_ERR_INPUT, "nt_compare_set_run: %d alternates and no list", def->alternate_count);
    double t0 = now_s();
    nt_compare_set *s = calloc(1, sizeof *s);
    if (!s)
        return nt_error_set(err, NT_ERR_NOMEM, "compare: out of memory");
    *out = s;
    s->def = def->def;
    s->limits = def->limits;
    s->expected_root = nt_compare_strdup(def->expected);
    s->actual_root = nt_compare_strdup(def->actual);
    if (!s->expected_root || !s->actual_root)
        return nt_error_set(err, NT_ERR_NOMEM, "compare: out of memory");
    struct stat se, sa;
    bool de = stat(def->expected, &se) == 0 && S_ISDIR(se.st_mode);
    bool da = stat(def->actual, &sa) == 0 && S_ISDIR(sa.st_mode);
    if (de != da)
        return nt_error_set(err, NT_ERR_INPUT,
                            "%s is a directory but %s is not: compare two files or two "
                            "directories",
                            de ? def->expected : def->actual, de ? def->actual : def->expected);
    s->directories = de;
    if (s->directories && def->diff)
        return nt_error_set(err, NT_ERR_INPUT, "--diff is for two files; with directories use --report DIR");
    nt_result r = NT_OK;
    if (def->report_dir)
        r = stage_report(s, def->report_dir, err);
    int cap = 0;
    char ***bl = NULL;
    int *bc = NULL;
    if (r == NT_OK && s->directories) {
        r = pair_directories(s, &cap, &bl, &bc, err);
    } else if (r == NT_OK) {
        r = add_pair(s, &cap, &bl, &bc, def->actual, def->expected, def->actual, err);
        for (int i = 0; r == NT_OK && i < def->alternate_count; i++)
            r = add_baseline(bl[0], &bc[0], def->alternates[i] ? def->alternates[i] : "", err);
    }
    if (r == NT_OK && s->count > 0) {
        job j = { .set = s, .baselines = bl, .baseline_count = bc, .diff = def->diff, .result = NT_OK };
        atomic_init(&j.next, 0);
        pthread_mutex_init(&j.lock, NULL);
        int jobs = def->jobs > 0 ? (def->jobs > MAX_JOBS ? MAX_JOBS : def->jobs) : processors();
        /* Fewer pairs than threads: the spare ones go to each pair's SSIM. */
        if (s->def.threads <= 0)
            s->def.threads = jobs > s->count ? jobs / s->count : 1;
        jobs = jobs > s->count ? s->count : jobs;
        s->jobs = jobs;
        pthread_t threads[MAX_JOBS];
        int started = 0;
        for (int t = 1; t < jobs; t++, started++)
            if (pthread_create(&threads[started], NULL, worker, &j) != 0)
                break;
        worker(&j); /* this thread is one of the workers */
        for (int t = 0; t < started; t++)
            pthread_join(threads[t], NULL);
        pthread_mutex_destroy(&j.lock);
        if (j.result != NT_OK) {
            r = j.result;
            if (err)
                *err = j.error;
        }
    }
    for (int i = 0; i < s->count; i++) {
        nt_compare_status st = s->pairs[i].status;
        s->passed += st == NT_PAIR_PASS;
        s->unreadable += st == NT_PAIR_UNREADABLE;
        s->failed += st != NT_PAIR_PASS && st != NT_PAIR_UNREADABLE;
        /* The first baseline is the pair's own string; the others were copies. */
        for (int b = 1; bl && b < bc[i]; b++)
            free(bl[i][b]);
        if (bl)
            free(bl[i]);
    }
    free(bl);
    free(bc);
    s->seconds = now_s() - t0;
    return r;
}

void nt_compare_set_destroy(nt_compare_set *s)
{
    if (!s)
        return;
    for (int i = 0; i < s->count; i++) {
        nt_compare_pair *p = &s->pairs[i];
        free(p->name);
        free(p->expected);
        free(p->actual);
        free(p->frame_psnr);
        free(p->frame_ssim);
        free(p->diff);
        for (int k = 0; k < 3; k++)
            free(p->report_images[k]);
    }
    free(s->pairs);
    if (s->report_stage)
        nt_remove_tree(s->report_stage);
    free(s->report_stage);
    free(s->report_dir);
    free(s->expected_root);
    free(s->actual_root);
    free(s);
}
