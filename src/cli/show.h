/* nutate — what `render` and `still` share: the panes to show, each with its model and its
 * trajectory sampled densely enough for smooth traces, and the frame clock. */
#ifndef NT_CLI_SHOW_H
#define NT_CLI_SHOW_H

#include "cli/cli.h"
#include "nutate/frame.h"
#include "nutate/sim.h"

#define NT_SHOW_MAX_PANES 8
/* Trajectory samples a pane keeps at most (about 0.5 KiB each): memory is flat in the length
 * of a render past about 9 minutes of video (docs/output.md). */
#define NT_SHOW_MAX_SAMPLES 32768

typedef struct nt_show {
    nt_scenario *scenarios;   /* pane_count of them (malloc'd) */
    int pane_count;
    nt_model *models[NT_SHOW_MAX_PANES];
    nt_trajectory trajectories[NT_SHOW_MAX_PANES];
    nt_pane panes[NT_SHOW_MAX_PANES];
    double duration;          /* s of simulated time: the longest pane's */
    double time_scale;        /* simulated s per video s */
    char name[NT_NAME_MAX];   /* the first SCENARIO argument's name (default output name) */
} nt_show;

/* Options render and still share beyond the common ones. */
typedef struct nt_render_opts {
    int crf;              /* -1: the codec's default */
    const char *preset;   /* x264 preset */
    int msaa;             /* 0: default */
    bool no_overlay;
    const char *shaders;  /* directory */
    const char *framemd5; /* path */
    const char *gl;       /* --gl: auto, osmesa, egl; NULL: NUTATE_GL, else auto */
} nt_render_opts;

/* Consumes one render option at argv[*i]: 1 consumed, 0 not one, -1 after a usage error. */
int nt_cli_render_arg(nt_render_opts *o, int argc, char **argv, int *i, const char *verb);

/* Loads the scenarios named in c (or `default_name`), builds their models and integrates each
 * from 0 to t_end (s; < 0: the whole duration) with samples every dt (s; <= 0: automatic).
 * Prints errors; returns 0 or the exit code. */
int nt_show_prepare(const nt_cli_common *c, const char *default_name, double t_end, double dt, nt_show *show);
/* The two halves of prepare: load (scenarios, duration, time scale: cheap, so limits can be
 * checked before any integration) and integrate (models and trajectories; on failure the
 * caller still frees the show). */
int nt_show_load(const nt_cli_common *c, const char *default_name, nt_show *show);
int nt_show_integrate(nt_show *show, double t_end, double dt);
/* The default output name's stem (the first SCENARIO's name) without loading anything. */
void nt_show_default_name(const nt_cli_common *c, const char *default_name, char *dest, size_t size);
void nt_show_free(nt_show *show);

#endif
