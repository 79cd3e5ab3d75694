/* nutate plot — time-series figures and the gravity-gradient stability map (stub, growing). */
#include <string.h>

#include "cli/cli.h"

static void usage(void)
{
    printf("usage: nutate plot [SCENARIO ...] -o FIG.png|.svg|.pdf\n"
           "       nutate plot --stability-map [SCENARIO ...] -o FIG\n");
}

int nt_cli_plot(int argc, char **argv)
{
    nt_cli_common c = { 0 };
    for (int i = 1; i < argc; i++) {
        int r = nt_cli_common_arg(&c, argc, argv, &i);
        if (r < 0)
            return 2;
        if (r == 0 && strcmp(argv[i], "--stability-map") != 0)
            return nt_cli_usage_error("plot", "unknown option '%s'", argv[i]);
    }
    if (c.help) {
        usage();
        return 0;
    }
    return nt_cli_usage_error("plot", "not implemented yet");
}
