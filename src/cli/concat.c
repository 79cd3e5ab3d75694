/* nutate concat — joins the chunks of one render (render --frames / --chunk) without
 * re-encoding: nt_video_concat (nutate/video.h). */
#include <stdlib.h>
#include <string.h>

#include "cli/cli.h"
#include "nutate/video.h"

int nt_cli_concat(int argc, char **argv)
{
    const char **parts = calloc((size_t)argc, sizeof *parts);
    const char *out = NULL;
    int count = 0;
    bool quiet = false, operands = false;
    if (!parts)
        return 3;
    for (int i = 1; i < argc; i++) {
        if (!operands && (strcmp(argv[i], "--help") == 0 || strcmp(argv[i], "-h") == 0)) {
            printf("usage: nutate concat PART... -o OUT.mp4|OUT.webm [--quiet]\n"
                   "\nJoins the MP4 or WebM chunks of one render (render --frames A:B or --chunk K/N), in the\n"
                   "order given, without re-encoding. Refuses parts with other codec parameters, a gap, an\n"
                   "overlap or the wrong order, naming the part (exit 2). See docs/scale-out.md.\n"
                   "\n  -o OUT    the joined video\n  --quiet   no report\n");
            free(parts);
            return 0;
        }
        if (!operands && strcmp(argv[i], "-o") == 0 && i + 1 < argc)
            out = argv[++i];
        else if (!operands && strcmp(argv[i], "--quiet") == 0)
            quiet = true;
        else if (!operands && strcmp(argv[i], "--") == 0)
            operands = true;
        else if (operands || argv[i][0] != '-')
            parts[count++] = argv[i];
        else {
            free(parts);
            return nt_cli_usage_error("concat", "unknown option '%s'", argv[i]);
        }
    }
    if (!out || count == 0) {
        free(parts);
        return nt_cli_usage_error("concat", "needs PART... and -o OUT");
    }
    nt_error err = { 0 };
    nt_cli_output_begin();
    nt_result r = nt_video_concat(parts, count, out, &err);
    nt_cli_output_end();
    if (r == NT_OK && !quiet)
        fprintf(stderr, "wrote %s: %d parts joined\n", out, count);
    free(parts);
    return r == NT_OK ? 0 : nt_cli_fail(&err);
}
