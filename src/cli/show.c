/* nutate — preparing panes for render and still. */
#include "cli/show.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "nutate/plot_video.h"

static void name_of(const char *arg, char *dest, size_t size)
{
    const char *base = strrchr(arg, '/');
    base = base ? base + 1 : arg;
    size_t n = strlen(base);
    const char *dot = strrchr(base, '.');
    if (dot && dot != base)
        n = (size_t)(dot - base);
    if (n >= size)
        n = size - 1;
    memcpy(dest, base, n);
    dest[n] = 0;
}

int nt_show_prepare(const nt_cli_common *c, const char *default_name, double t_end, double dt, nt_show *show)
{
    memset(show, 0, sizeof *show);
    const char *names[NT_CLI_MAX_SCENARIOS];
    int count = c->scenario_count;
    for (int i = 0; i < count; i++)
        names[i] = c->scenarios[i];
    if (count == 0) {
        names[0] = default_name;
        count = 1;
    }
    name_of(names[0], show->name, sizeof show->name);
    int rc = nt_cli_load_panes(c, names, count, &show->scenarios, &show->pane_count, NULL, 0);
    if (rc)
        return rc;
    if (show->pane_count > NT_SHOW_MAX_PANES) {
        fprintf(stderr, "nutate: %d panes: at most %d side by side\n", show->pane_count, NT_SHOW_MAX_PANES);
        nt_show_free(show);
        return 2;
    }
    for (int i = 0; i < show->pane_count; i++)
        show->duration = fmax(show->duration, show->scenarios[i].duration);
    /* One clock for all panes: the first pane's time scale, or automatic (real time up to a
     * minute of simulated time, else time-lapsed into a 20 s video). */
    show->time_scale = nt_video_time_scale(show->duration, show->scenarios[0].view.time_scale);
    /* Panels show the whole run's ranges, and captions may come from events found later: a
     * still of such a scenario integrates it all, so it is the video's frame at t. */
    for (int i = 0; i < show->pane_count; i++)
        if (nt_plot_video_whole_run(&show->scenarios[i]))
            t_end = -1.0;
    if (t_end < 0.0)
        t_end = show->duration;
    if (dt <= 0.0)
        dt = show->time_scale / 60.0;
    long count_l = (long)ceil(t_end / dt) + 2;
    if (count_l > 20000000L) {
        fprintf(stderr, "nutate: %ld trajectory samples: too many (lower the duration or raise view.time_scale)\n",
                count_l);
        nt_show_free(show);
        return 2;
    }
    for (int i = 0; i < show->pane_count; i++) {
        nt_error err = { 0 };
        if (nt_model_create(&show->scenarios[i], &show->models[i], &err) != NT_OK ||
            nt_trajectory_compute(show->models[i], dt, (int)count_l, &show->trajectories[i], &err) != NT_OK) {
            nt_error_prefix(&err, "%s", show->scenarios[i].file);
            nt_show_free(show);
            return nt_cli_fail(&err);
        }
        show->panes[i] = (nt_pane){ &show->scenarios[i], show->models[i], &show->trajectories[i] };
    }
    return 0;
}

void nt_show_free(nt_show *show)
{
    for (int i = 0; i < NT_SHOW_MAX_PANES; i++) {
        nt_trajectory_destroy(&show->trajectories[i]);
        nt_model_destroy(show->models[i]);
    }
    free(show->scenarios);
    memset(show, 0, sizeof *show);
}
