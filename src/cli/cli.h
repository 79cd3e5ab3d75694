/* nutate — the command-line front end: one file per verb, shared helpers here. Verbs return
 * the process exit code (docs/interface.md): 0 done, 1 compare differs, 2 bad input, 3 failure. */
#ifndef NUTATE_CLI_H
#define NUTATE_CLI_H

#include <stdbool.h>
#include <stdio.h>

#include "nutate/format.h"
#include "nutate/render.h"
#include "nutate/result.h"
#include "nutate/scenario.h"
#include "nutate/study.h"

#define NT_CLI_MAX_SCENARIOS 8
#define NT_CLI_MAX_SETS 128

/* Options every verb that runs scenarios accepts. Zero / negative means "not given". */
typedef struct nt_cli_common {
    const char *scenarios[NT_CLI_MAX_SCENARIOS];
    int scenario_count;
    const char *sets[NT_CLI_MAX_SETS]; /* "section.key=value" */
    int set_count;
    const char *output; /* -o */
    int width, height;  /* --width --height, px */
    int fps;            /* --fps */
    double duration;    /* --duration, s (overrides scenario.duration) */
    bool quiet;         /* --quiet */
    bool no_limits;     /* --no-limits: lift nutate/limits.h's work-size limits */
    bool help;          /* --help / -h */
    bool operands_only; /* after "--": every argument is a scenario, even "-x" */
} nt_cli_common;

/* Tries to consume argv[*i] (and its value) as a common option or a positional scenario.
 * Returns 1 when consumed, 0 when not a common option (the verb may handle it), or -1 after
 * printing a usage error (missing value, bad number). */
int nt_cli_common_arg(nt_cli_common *c, int argc, char **argv, int *i);

/* "--name=VALUE" (every option of every verb may be written so): copies "--name" into name
 * and returns VALUE; NULL (name = arg) for anything else. */
const char *nt_cli_option_split(const char *arg, char *name, size_t size);

/* The study (nutate/study.h) that c's scenarios and overrides (--set, --duration) describe,
 * `default_name` when c names none. */
nt_study_def nt_cli_study_def(const nt_cli_common *c, const char *default_name);

/* nt_study_load_scenario for c's overrides: prints the error and returns its exit code (2) on
 * failure, 0 on success. */
int nt_cli_load_scenario(const nt_cli_common *c, const char *name_or_path, nt_scenario *dest);

/* nt_study_load_panes for `names` with c's overrides (*panes is malloc'd: free it). Returns 0
 * or the exit code after printing. */
int nt_cli_load_panes(const nt_cli_common *c, const char *const *names, int count, nt_scenario **panes, int *pane_count,
                      char *title, size_t title_size);

/* Options render and still share beyond the common ones. */
typedef struct nt_render_opts {
    int crf;            /* -1: the codec's default */
    const char *preset; /* x264 preset */
    int msaa;           /* 0: default */
    bool no_overlay;
    bool preview;         /* --preview: half size, no multisampling */
    const char *shaders;  /* directory */
    const char *framemd5; /* path */
    const char *gl;       /* --gl: auto, osmesa, egl; NULL: NUTATE_GL, else auto */
} nt_render_opts;

/* Consumes one render option at argv[*i]: 1 consumed, 0 not one, -1 after a usage error. */
int nt_cli_render_arg(nt_render_opts *o, int argc, char **argv, int *i, const char *verb);

/* Resolves an output path before any work (nutate/atomic_file.h): a directory, block device,
 * socket or unwritable place prints the reason and returns 2; 0 when it can be written. */
int nt_cli_check_output(const char *path);
/* Prints "nutate VERB: warning: message" (printf-style) to stderr. */
void nt_cli_warn(const char *verb, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;

/* Exit code when an output (standard output, /dev/stdout, a FIFO) was a pipe that its reader
 * closed (`nutate simulate -o - | head`): the verb stops without a message, and the shell sees
 * what it sees for coreutils killed by SIGPIPE (128 + 13), but the process exits normally. */
#define NT_CLI_EXIT_PIPE 141

/* The command's exit code for a library result (docs/interface.md): 0 done, 2 bad input
 * (NT_ERR_INPUT), 3 any failure while running. */
int nt_cli_exit_code(nt_result r);
/* Prints "nutate: message" to stderr and returns the exit code for err->code; a failure after a
 * reader closed its pipe (nt_cli_pipe_closed) is NT_CLI_EXIT_PIPE, without a message. */
int nt_cli_fail(const nt_error *err);
/* Prints "nutate VERB: message" (printf-style) to stderr and returns 2. */
int nt_cli_usage_error(const char *verb, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;

/* Signals (interrupt.c, docs/signals.md), installed once by main. Between begin and end a
 * stopping signal is only recorded: the verb polls nt_cli_interrupted() (0, or the exit code)
 * and unwinds through its failure path. nt_cli_pipe_closed: a SIGPIPE came. */
void nt_cli_interrupt_install(void);
bool nt_cli_pipe_closed(void);
void nt_cli_output_begin(void);
void nt_cli_output_end(void);
int nt_cli_interrupted(void);
/* Prints "interrupted: OUT not written" and returns nt_cli_interrupted(). */
int nt_cli_interrupt_fail(const char *out);

/* True when stderr is a terminal (progress lines go there only then). */
bool nt_cli_isatty_stderr(void);

/* The GL backend (gl.c): `value` is --gl's (NULL when not given: NUTATE_GL, else auto).
 * Prints a usage error naming --gl or NUTATE_GL and returns 2 for an unknown name, else 0. */
int nt_cli_gl_backend(const char *value, const char *verb, nt_gl_backend *out);
/* `nutate info --gl`: the backend, GL_RENDERER and GL_VERSION a render with `want` gets, as
 * text or JSON on stdout; returns 0, or the exit code (3) after printing why no context came. */
int nt_cli_gl_report(nt_gl_backend want, bool as_json);

/* Verbs. */
int nt_cli_render(int argc, char **argv);
int nt_cli_still(int argc, char **argv);
int nt_cli_simulate(int argc, char **argv);
int nt_cli_info(int argc, char **argv);
int nt_cli_plot(int argc, char **argv);
int nt_cli_compare(int argc, char **argv);
int nt_cli_palette(int argc, char **argv);
int nt_cli_presets(int argc, char **argv);
int nt_cli_export(int argc, char **argv);
int nt_cli_sweep(int argc, char **argv);
int nt_cli_gather(int argc, char **argv);
int nt_cli_concat(int argc, char **argv);

#endif
