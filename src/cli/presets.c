/* nutate presets — the built-in scenarios, one per line: name, then a one-line description. */
#include <string.h>

#include "cli/cli.h"

int nt_cli_presets(int argc, char **argv)
{
    for (int i = 1; i < argc; i++) {
        if (strcmp(argv[i], "--help") == 0 || strcmp(argv[i], "-h") == 0) {
            printf("usage: nutate presets\n\nLists the built-in scenarios (the files of examples/), one per line:\n"
                   "name, then a one-line description. Use a name wherever a SCENARIO is expected.\n");
            return 0;
        }
        return nt_cli_usage_error("presets", "unexpected argument '%s'", argv[i]);
    }
    int n = nt_preset_count();
    int width = 0;
    for (int i = 0; i < n; i++) {
        int w = (int)strlen(nt_preset_get(i)->name);
        width = w > width ? w : width;
    }
    for (int i = 0; i < n; i++) {
        const nt_preset *p = nt_preset_get(i);
        printf("%-*s  %s\n", width, p->name, p->description);
    }
    return 0;
}
