/* nutate palette — each element of a theme's palette and its sRGB colour (src/scene/palette.c). */
#include <math.h>
#include <string.h>

#include "cli/cli.h"
#include "nutate/json.h"

int nt_cli_palette(int argc, char **argv)
{
    bool as_json = false;
    nt_theme theme = NT_THEME_DARK;
    for (int i = 1; i < argc; i++) {
        if (strcmp(argv[i], "--help") == 0 || strcmp(argv[i], "-h") == 0) {
            printf("usage: nutate palette [--theme dark|light] [--json]\n\n"
                   "Lists each element of the theme's palette (default dark): its name, its sRGB colour as\n"
                   "#rrggbb, what it is, and the element it shares its colour with on purpose. Elements of one\n"
                   "group are shown together; the palette keeps them apart under simulated colour-vision\n"
                   "deficiencies (docs/rendering.md, \"Colour\").\n"
                   "  --json   one JSON object: {\"theme\": ..., \"entries\": [{\"name\", \"group\", \"role\",\n"
                   "           \"same_as\", \"srgb\": [r, g, b], \"hex\", \"alpha\", \"what\"}, ...]}\n");
            return 0;
        }
        if (strcmp(argv[i], "--json") == 0)
            as_json = true;
        else if (strcmp(argv[i], "--theme") == 0 && i + 1 < argc && strcmp(argv[i + 1], "dark") == 0)
            theme = NT_THEME_DARK, i++;
        else if (strcmp(argv[i], "--theme") == 0 && i + 1 < argc && strcmp(argv[i + 1], "light") == 0)
            theme = NT_THEME_LIGHT, i++;
        else if (strcmp(argv[i], "--theme") == 0)
            return nt_cli_usage_error("palette", "--theme: dark or light%s%s%s", i + 1 < argc ? " (got '" : "",
                                      i + 1 < argc ? argv[i + 1] : "", i + 1 < argc ? "')" : "");
        else
            return nt_cli_usage_error("palette", "unexpected argument '%s'", argv[i]);
    }
    nt_palette_entry e[NT_PALETTE_MAX_ENTRIES];
    int n = 0;
    nt_palette_entries(theme, e, NT_PALETTE_MAX_ENTRIES, &n, NULL);
    nt_json j = nt_json_def_default(stdout);
    if (as_json) {
        nt_json_open(&j, NULL, '{');
        nt_json_str(&j, "theme", theme == NT_THEME_LIGHT ? "light" : "dark");
        nt_json_open(&j, "entries", '[');
    }
    for (int i = 0; i < n && i < NT_PALETTE_MAX_ENTRIES; i++) {
        char hex[8];
        snprintf(hex, sizeof hex, "#%02x%02x%02x", (int)lround(255 * e[i].color.r), (int)lround(255 * e[i].color.g),
                 (int)lround(255 * e[i].color.b));
        if (!as_json) {
            printf("%-18s %s  %-6s %-10s %s%s%s\n", e[i].name, hex, e[i].group, e[i].role, e[i].what,
                   e[i].same_as ? ", the colour of " : "", e[i].same_as ? e[i].same_as : "");
            continue;
        }
        nt_json_open(&j, NULL, '{');
        nt_json_str(&j, "name", e[i].name);
        nt_json_str(&j, "group", e[i].group);
        nt_json_str(&j, "role", e[i].role);
        nt_json_str(&j, "same_as", e[i].same_as ? e[i].same_as : "");
        nt_json_vec(&j, "srgb",
                    (nt_vec3){ round(1e4 * e[i].color.r) / 1e4, round(1e4 * e[i].color.g) / 1e4,
                               round(1e4 * e[i].color.b) / 1e4 });
        nt_json_str(&j, "hex", hex);
        nt_json_num(&j, "alpha", e[i].color.a);
        nt_json_str(&j, "what", e[i].what);
        nt_json_close(&j, '}');
    }
    if (as_json) {
        nt_json_close(&j, ']');
        nt_json_close(&j, '}');
        printf("\n");
    }
    return 0;
}
