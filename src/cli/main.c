/* nutate — the command: dispatches to one verb per file (INTERFACE.md). */
#include <errno.h>
#include <stdio.h>
#include <string.h>

#include "cli/cli.h"

static void usage(FILE *f)
{
    fprintf(f,
            "nutate %s — headless renderer of spacecraft attitude dynamics\n"
            "\n"
            "usage:\n"
            "  nutate render   [SCENARIO ...] [-o OUT] [options]   video (.mp4 .webm .gif or %%04d.png); panes side by side\n"
            "  nutate still    [SCENARIO ...] [-t SECONDS] -o OUT.png [options]\n"
            "  nutate simulate [SCENARIO] -o OUT.csv [--rate HZ] [options]\n"
            "  nutate info     [SCENARIO] [--json]\n"
            "  nutate plot     [SCENARIO ...] -o FIG.png|.svg|.pdf\n"
            "  nutate compare  EXPECTED ACTUAL [--diff DIFF.png] [--json] [thresholds]\n"
            "  nutate presets\n"
            "  nutate --help | --version        (every verb also takes --help)\n"
            "\n"
            "SCENARIO is a scenario file or a preset name (`nutate presets`). Common options:\n"
            "  --set SECTION.KEY=VALUE  override a scenario key (repeatable)\n"
            "  --width PX --height PX --fps N --duration S --quiet\n"
            "GL backend of render and still: --gl auto|osmesa|egl or NUTATE_GL (docs/rendering.md);\n"
            "`nutate info --gl` names the one a render would use.\n"
            "\n"
            "exit status: 0 done, 1 compare: images differ, 2 bad usage or input, 3 failure while running\n",
            NUTATE_VERSION);
}

int main(int argc, char **argv)
{
    if (argc < 2) {
        usage(stderr);
        return 2;
    }
    nt_cli_interrupt_install();
    const char *verb = argv[1];
    if (strcmp(verb, "--help") == 0 || strcmp(verb, "-h") == 0 || strcmp(verb, "help") == 0) {
        usage(stdout);
        return 0;
    }
    if (strcmp(verb, "--version") == 0 || strcmp(verb, "version") == 0) {
        printf("nutate %s\n", NUTATE_VERSION);
        return 0;
    }
    static const struct {
        const char *name;
        int (*fn)(int, char **);
    } verbs[] = {
        { "render", nt_cli_render },     { "still", nt_cli_still },     { "simulate", nt_cli_simulate },
        { "info", nt_cli_info },         { "plot", nt_cli_plot },       { "compare", nt_cli_compare },
        { "presets", nt_cli_presets },
    };
    for (size_t i = 0; i < sizeof verbs / sizeof verbs[0]; i++) {
        if (strcmp(verb, verbs[i].name) != 0)
            continue;
        int rc = verbs[i].fn(argc - 1, argv + 1);
        /* A full disk or a closed pipe behind stdout (info --json, presets, simulate -o -)
         * is a failure while running, not "done". */
        errno = 0;
        if ((fflush(stdout) != 0 || ferror(stdout)) && rc < 2) {
            fprintf(stderr, "nutate: standard output: write failed: %s\n", strerror(errno ? errno : EIO));
            rc = 3;
        }
        /* A signal that came while an output was being completed: the output is whole, but
         * the caller asked us to stop and should hear so. */
        if (nt_cli_interrupted() && rc < 2)
            rc = nt_cli_interrupted();
        return rc;
    }
    fprintf(stderr, "nutate: '%s' is not a verb (render, still, simulate, info, plot, compare, presets)\n", verb);
    return 2;
}
