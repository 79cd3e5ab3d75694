/* nutate export — the run as glTF 2.0 or as a self-contained HTML page (nutate/study_export.h). */
#include <string.h>

#include "cli/cli.h"
#include "nutate/study_export.h"

static void help(void)
{
    printf("usage: nutate export [SCENARIO ...] -o OUT.glb|OUT.gltf|OUT.html [options]\n"
           "\n"
           "Writes SCENARIO (default: the preset `direct-vs-retrograde`) as a glTF 2.0 model with one\n"
           "animation (.glb binary, .gltf JSON), or as one HTML page holding three.js and the model\n"
           "that opens in a browser from file:// (orbit, zoom, play, a time slider; #t=4 opens it at\n"
           "t = 4 s, paused). Two or more scenarios, or a composite: one scene per pane.\n"
           "Node names, the page's controls and its window.nutate API: docs/export.md.\n"
           "\n"
           "options: --width PX --height PX  (the view the default camera frames; 1280 x 720)\n"
           "         --tolerance RAD  (keyframes within this of the run; default 1e-4)\n"
           "         --set SECTION.KEY=V  --duration S  --quiet\n");
}

int nt_cli_export(int argc, char **argv)
{
    nt_cli_common c = { 0 };
    nt_export_def def = nt_export_def_default();
    for (int i = 1; i < argc; i++) {
        const char *arg = argv[i];
        int used = nt_cli_common_arg(&c, argc, argv, &i);
        if (used == 0 && strcmp(argv[i], "--tolerance") == 0) {
            if (i + 1 >= argc || !nt_parse_double(argv[i + 1], &def.tolerance) || !(def.tolerance > 0.0) ||
                !(def.tolerance < 0.1))
                return nt_cli_usage_error("export", "--tolerance: needs an angle in (0, 0.1) rad");
            i++;
            continue;
        }
        if (used < 0)
            return 2;
        if (used == 0)
            return nt_cli_usage_error("export", "unknown option '%s'", arg);
    }
    if (c.help) {
        help();
        return 0;
    }
    if (!c.output)
        return nt_cli_usage_error("export", "-o OUT.glb, OUT.gltf or OUT.html is required");
    int rc = nt_cli_check_output(c.output);
    if (rc)
        return rc;
    def.path = c.output;
    def.width = c.width;
    def.height = c.height;
    nt_error err = { 0 };
    nt_study_def sdef = nt_cli_study_def(&c, "direct-vs-retrograde");
    nt_study *study = NULL;
    nt_export_report rep = { 0 };
    nt_result r = nt_study_create(&sdef, &study, &err);
    if (r == NT_OK) {
        nt_cli_output_begin();
        r = nt_study_export(study, &def, &rep, &err);
        nt_cli_output_end();
    }
    nt_study_destroy(study);
    if (r != NT_OK && nt_cli_interrupted())
        return nt_cli_interrupt_fail(c.output);
    if (r != NT_OK)
        return nt_cli_fail(&err);
    if (!c.quiet)
        fprintf(stderr,
                "nutate export: %s: %zu bytes (glb %zu), %d pane(s), %d nodes, %d keys, max slerp error %.2g rad\n",
                c.output, rep.bytes, rep.glb_bytes, rep.panes, rep.nodes, rep.keys, rep.rotation_error);
    return 0;
}
