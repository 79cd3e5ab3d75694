/* nutate — regression comparison of a set of pairs: two files, or two directories paired by
 * relative path (recursively), each pair against one or several baselines, compared on worker
 * threads; and what the result is written as: text and JSON, the HTML report,
 * JUnit XML and GitHub annotations (docs/compare.md).
 * Thread rule: an nt_compare_set belongs to one thread at a time; nt_compare_set_run starts and
 * joins its own workers (def.jobs) and may be called from several threads on distinct sets.
 * Owner: the compare module. */
#ifndef NUTATE_COMPARE_SET_H
#define NUTATE_COMPARE_SET_H

#include <stdbool.h>
#include <stdio.h>

#include "nutate/compare.h"
#include "nutate/export.h"
#include "nutate/result.h"

#ifdef __cplusplus
extern "C" {
#endif

/* What became of one pair. */
typedef enum nt_compare_status {
    NT_PAIR_PASS = 0,
    NT_PAIR_FAIL,      /* beyond a threshold, or videos of different frame counts */
    NT_PAIR_MISSING,   /* a baseline with no actual file (the renderer did not produce it) */
    NT_PAIR_EXTRA,     /* an actual file with no baseline */
    NT_PAIR_MISMATCH,  /* different sizes, or an image against a video */
    NT_PAIR_UNREADABLE /* a file cannot be opened or decoded */
} nt_compare_status;

/* "pass", "fail", "missing", "extra", "mismatch", "unreadable". */
NT_API const char *nt_compare_status_name(nt_compare_status s);

#define NT_COMPARE_MAX_BASELINES 16 /* baselines of one pair: the first and its alternates */

/* One pair and its outcome. Strings are owned by the set. */
typedef struct nt_compare_pair {
    char *name;         /* the relative path (directories), else ACTUAL as given */
    char *expected;     /* the baseline reported: the first that passed, else the closest
                               (lowest MSE; videos: of the worst frame); NULL when EXTRA */
    char *actual;       /* NULL when MISSING */
    int baselines;      /* baselines tried (0 when EXTRA) */
    int baseline_index; /* 0-based: which of them `expected` is */
    bool video;
    nt_compare_status status;
    char message[NT_ERROR_MESSAGE_MAX];     /* why, for every status but PASS and FAIL; "" else */
    nt_compare_metrics metrics;             /* images; videos: the worst frame's (as nt_compare_videos) */
    nt_compare_video_metrics video_metrics; /* videos only */
    nt_compare_verdict verdict;             /* of `metrics` against the set's limits */
    double *frame_psnr;                     /* videos: dB of each compared frame (video_metrics.frames), else NULL */
    double *frame_ssim;                     /* videos: SSIM of each compared frame, else NULL */
    char *diff;                             /* the difference image written for this pair, or NULL */
    char *report_images[3];                 /* with a report: expected, actual, diff PNGs, relative to its
                               directory (videos: the lowest-PSNR frame); NULL where none */
    double seconds;                         /* s of wall time spent on this pair */
} nt_compare_pair;

/* What to compare. EXPECTED and ACTUAL are both files (one pair) or both directories. */
typedef struct nt_compare_set_def {
    const char *expected;          /* a file or a directory of baselines */
    const char *actual;            /* a file or a directory */
    const char *const *alternates; /* files: more baselines for the one pair (VTK's name_1.png,
                                      name_2.png); directories: ignored (see below) */
    int alternate_count;
    nt_compare_def def;       /* how pixels are counted */
    nt_compare_limits limits; /* thresholds */
    int jobs;                 /* worker threads; <= 0: the processors online */
    const char *diff;         /* files: the difference image to write, or NULL */
    const char *report_dir;   /* the HTML report's directory (nt_compare_report_write): the
                                     images are written into its staging area during the run;
                                     NULL for none */
} nt_compare_set_def;

NT_API nt_compare_set_def nt_compare_set_def_default(void);

/* Applies one command-line option of `nutate compare` that sets thresholds or counting to def:
 * --max-diff N, --max-bad-pixels N|P%, --max-rmse X, --min-psnr DB, --min-ssim S,
 * --pixel-threshold N, --antialias, --no-limits, --jobs N. *consumed: 0 when `name` is none of
 * these (NT_OK), 1 for a flag, 2 when `value` (may be NULL) was taken too. A missing or bad
 * value is NT_ERR_INPUT naming the option and what it needs. */
NT_API nt_result nt_compare_option(nt_compare_set_def *def, const char *name, const char *value, int *consumed,
                                   nt_error *err);

/* The outcome: pairs sorted by name (the report puts failures first itself). */
typedef struct nt_compare_set {
    nt_compare_pair *pairs;
    int count;
    bool directories; /* EXPECTED and ACTUAL were directories */
    int passed;       /* PASS */
    int failed;       /* FAIL, MISSING, EXTRA, MISMATCH */
    int unreadable;   /* UNREADABLE */
    double seconds;   /* s of wall time for the whole run */
    int jobs;         /* the worker threads used */
    nt_compare_def def;
    nt_compare_limits limits;
    char *expected_root, *actual_root; /* as given */
    char *report_stage;                /* private: the report's staging directory, or NULL */
    char *report_dir;                  /* private: where the report goes */
} nt_compare_set;

/* Pairs and compares. Directories: every file with an image or video extension (.png, .mp4,
 * .webm, .gif, .mkv, .mov, .avi; any case) below each, hidden names skipped, paired by relative
 * path; a baseline NAME_N.EXT (N digits) whose NAME.EXT is a baseline too and which has no
 * actual file of its own is an alternate of NAME.EXT, not a pair. A pair passes when any of its
 * baselines is within every threshold. Per-pair problems (a missing file, different sizes, a
 * corrupt PNG) are the pair's status and message, not an error; the result is an error only
 * when the inputs cannot be paired at all (NT_ERR_INPUT: a missing root, a file against a
 * directory, an unusable report directory), on NT_ERR_NOMEM, NT_ERR_IO writing the diff or
 * the report's images, or NT_ERR_INTERRUPTED when the cancel hook (nt_output_set_cancel) says
 * stop. *out is allocated here (free it with nt_compare_set_destroy), also on error. */
NT_API nt_result nt_compare_set_run(const nt_compare_set_def *def, nt_compare_set **out, nt_error *err);
NT_API void nt_compare_set_destroy(nt_compare_set *set);

/* Writes the HTML report, DIR/index.html beside the images the run put there (failed pairs
 * first; expected | actual | diff, a slider and a blink between expected and actual, zoom to
 * single pixels, each metric with the threshold it failed; videos: the worst frame and a strip
 * of the per-frame PSNR). Self-contained: no script, style or image from anywhere else. The
 * directory appears whole: it is staged beside DIR and renamed into place; an existing DIR is
 * replaced only when it is empty or an earlier nutate report. NT_ERR_INPUT when the set was
 * run without a report_dir. */
NT_API nt_result nt_compare_report_write(nt_compare_set *set, nt_error *err);

/* Writes JUnit XML (the Jenkins / GitLab / GitHub test reporters' shape, tests/junit.xsd): one
 * <testsuite name="nutate compare">, one <testcase> per pair (classname: the expected root,
 * name: the pair's name); a failed pair has a <failure> whose message holds the failing
 * metrics and the diff's path, an unreadable one an <error>. Written atomically. */
NT_API nt_result nt_compare_junit_write(const nt_compare_set *set, const char *path, nt_error *err);

/* Writes one GitHub Actions workflow command per pair that did not pass to f:
 * "::error file=ACTUAL,title=nutate compare NAME::metrics", escaped as the runner expects. */
NT_API nt_result nt_compare_github_write(const nt_compare_set *set, FILE *f, nt_error *err);

/* The pair's metrics that are beyond their thresholds, as "rmse 3.2 > 0.25, ssim 0.97 < 0.9999"
 * (or its status's message) into dest; returns dest. */
NT_API char *nt_compare_pair_summary(const nt_compare_set *set, const nt_compare_pair *p, char *dest, size_t size);

/* Writes the set as text (one block per pair, as `nutate compare` prints) or as JSON (one
 * pair: the object of docs/interface.md; directories: {"pairs": [...], "passed": n, ...}). */
NT_API nt_result nt_compare_text_write(const nt_compare_set *set, FILE *f, nt_error *err);
NT_API nt_result nt_compare_json_write(const nt_compare_set *set, FILE *f, nt_error *err);

#ifdef __cplusplus
}
#endif

#endif
