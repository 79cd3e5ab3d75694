/* nutate compare — two videos (placeholder until the video reader lands). */
#include "cli/cli.h"
#include "cli/compare_report.h"

int nt_cmp_videos(const nt_cmp_options *o)
{
    return nt_cli_usage_error("compare", "%s, %s: not PNG images (video comparison is not built yet)", o->expected, o->actual);
}
