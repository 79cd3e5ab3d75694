/* nutate — the command: dispatches to one verb per file (docs/interface.md). */
#include <errno.h>
#include <stdio.h>
#include <string.h>

#include "cli/cli.h"
#include "nutate/version.h"

static void usage(FILE *f)
{
    fprintf(
        f,
        "nutate %s — headless renderer of spacecraft attitude dynamics\n"
        "\n"
        "usage:\n"
        "  nutate render   [SCENARIO ...] [-o OUT] [options]   video (.mp4 .webm .gif or %%04d.png); panes side by side\n"
        "  nutate still    [SCENARIO ...] [-t SECONDS] -o OUT.png [options]\n"
        "  nutate simulate [SCENARIO] -o OUT.csv [--rate HZ] [options]\n"
        "  nutate info     [SCENARIO] [--json]\n"
        "  nutate plot     [SCENARIO ...] -o FIG.png|.svg|.pdf\n"
        "  nutate compare  EXPECTED ACTUAL [--diff DIFF.png] [--json] [thresholds]\n"
        "  nutate export   [SCENARIO ...] -o OUT.glb|.gltf|.html   3-D model, or a page to turn it in\n"
        "  nutate presets\n"
        "  nutate concat   PART... -o OUT.mp4|.webm   join render --frames/--chunk parts, no re-encoding\n"
        "  nutate sweep    BASE --vary KEY=LO:HI:N ... -o DIR | DIR --task I | DIR --jobs N\n"
        "  nutate gather   DIR -o TABLE.csv | DIR --plot X,Y[,GROUP] -o FIG.png\n"
        "  nutate palette  [--theme dark|light] [--json]      each element's colour\n"
        "  nutate help VERB | --help | --version   (every verb also takes --help)\n"
        "\n"
        "SCENARIO is a scenario file or a preset name (`nutate presets`). Common options:\n"
        "  --set SECTION.KEY=VALUE  override a scenario key (repeatable)\n"
        "  --width PX --height PX --fps N --duration S --quiet\n"
        "  --no-limits              lift the limits on pixels, frames and CSV rows (docs/output.md)\n"
        "  --                       ends the options: what follows is a scenario or a file\n"
        "GL backend of render and still: --gl auto|osmesa|egl or NUTATE_GL (docs/rendering.md);\n"
        "`nutate info --gl` names the one a render would use.\n"
        "\n"
        "exit status: 0 done, 1 compare: images differ, 2 bad usage or input, 3 failure while running,\n"
        "  128+N stopped by signal N (130 SIGINT, 143 SIGTERM, 129 SIGHUP), 141 an output pipe closed\n"
        "  by its reader (| head); docs/signals.md\n"
        "\n"
        "See nutate(1), docs/interface.md.\n",
        nt_version());
}

/* A full disk behind stdout (info --json, presets, simulate -o -, any --help or --version) is a
 * failure while running, not "done": exit 3, the same for every verb; a pipe its reader closed
 * (`| head`) ends the verb quietly, as coreutils do (the one rule of nt_cli_fail). */
static int stdout_status(int rc)
{
    errno = 0;
    if ((fflush(stdout) != 0 || ferror(stdout)) && rc < 2) {
        if (nt_cli_pipe_closed())
            return NT_CLI_EXIT_PIPE;
        fprintf(stderr, "nutate: standard output: write failed: %s\n", strerror(errno ? errno : EIO));
        rc = 3;
    }
    return rc;
}

static const struct {
    const char *name;
    int (*fn)(int, char **);
} verbs[] = {
    { "render", nt_cli_render },   { "still", nt_cli_still },     { "simulate", nt_cli_simulate },
    { "info", nt_cli_info },       { "plot", nt_cli_plot },       { "compare", nt_cli_compare },
    { "presets", nt_cli_presets }, { "sweep", nt_cli_sweep },     { "gather", nt_cli_gather },
    { "concat", nt_cli_concat },   { "palette", nt_cli_palette }, { "export", nt_cli_export },
};

static int find_verb(const char *name)
{
    for (int i = 0; i < (int)(sizeof verbs / sizeof verbs[0]); i++)
        if (strcmp(name, verbs[i].name) == 0)
            return i;
    return -1;
}

static int not_a_verb(const char *name)
{
    fprintf(stderr,
            "nutate: '%s' is not a verb (render, still, simulate, info, plot, compare, export, presets, concat, "
            "sweep, gather, palette)\n",
            name);
    return 2;
}

/* The library's warnings (a --duration that drops captions, a layout that folds) on stderr. */
static void log_to_stderr(nt_log_level level, const char *message, void *user)
{
    (void)user;
    if (level == NT_LOG_WARN)
        fprintf(stderr, "nutate: warning: %s\n", message);
}

int main(int argc, char **argv)
{
    if (argc < 2) {
        usage(stderr);
        return 2;
    }
    nt_cli_interrupt_install();
    nt_log_set_callback(log_to_stderr, NULL);
    const char *verb = argv[1];
    if (strcmp(verb, "help") == 0 && argc > 2 && strcmp(argv[2], "--help") != 0 && strcmp(argv[2], "-h") != 0 &&
        strcmp(argv[2], "help") != 0) {
        /* `nutate help VERB` is `nutate VERB --help` */
        int v = find_verb(argv[2]);
        if (v < 0 || argc > 3)
            return v < 0 ? not_a_verb(argv[2]) : nt_cli_usage_error("help", "one verb at a time");
        char *help_argv[] = { argv[2], (char *)"--help", NULL };
        return stdout_status(verbs[v].fn(2, help_argv));
    }
    if (strcmp(verb, "--help") == 0 || strcmp(verb, "-h") == 0 || strcmp(verb, "help") == 0) {
        usage(stdout);
        return stdout_status(0);
    }
    if (strcmp(verb, "--version") == 0 || strcmp(verb, "version") == 0) {
        printf("nutate %s\n", nt_version());
        return stdout_status(0);
    }
    int v = find_verb(verb);
    if (v >= 0) {
        int rc = stdout_status(verbs[v].fn(argc - 1, argv + 1));
        /* A signal that came while an output was being completed: the output is whole, but
         * the caller asked us to stop and should hear so. */
        if (nt_cli_interrupted() && rc < 2)
            rc = nt_cli_interrupted();
        return rc;
    }
    return not_a_verb(verb);
}
