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

void nt_show_default_name(const nt_cli_common *c, const char *default_name, char *dest, size_t size)
{
    name_of(c->scenario_count ? c->scenarios[0] : default_name, dest, size);
}

int nt_show_load(const nt_cli_common *c, const char *default_name, nt_show *show)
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
    return 0;
}

int nt_show_integrate(nt_show *show, double t_end, double dt)
{
    /* Panels show the whole run's ranges, and captions may come from events found later: a
     * still of such a scenario integrates it all, so it is the video's frame at t. */
    for (int i = 0; i < show->pane_count; i++)
        if (nt_plot_video_whole_run(&show->scenarios[i]))
            t_end = -1.0;
    if (t_end < 0.0)
        t_end = show->duration;
    /* Samples every 1/60 s of video time keep traces smooth; but never more than
     * NT_SHOW_MAX_SAMPLES for the run, so memory does not grow with the render's length: past
     * that (a video longer than about 9 minutes, or a slow-motion time scale) the samples
     * thin out and frames between them interpolate (src/scene/scene.c), traces keep their
     * 1200 points a window. */
    if (dt <= 0.0)
        dt = fmax(show->time_scale / 60.0, t_end / (double)(NT_SHOW_MAX_SAMPLES - 2));
    double count_d = ceil(t_end / dt) + 2;
    if (!(count_d <= 20000000.0)) {
        fprintf(stderr, "nutate: %.0f trajectory samples: too many (lower the duration or raise view.time_scale)\n",
                count_d);
        return 2;
    }
    int count = (int)count_d;
    for (int i = 0; i < show->pane_count; i++) {
        nt_error err = { 0 };
        if (nt_model_create(&show->scenarios[i], &show->models[i], &err) != NT_OK ||
            nt_trajectory_compute(show->models[i], dt, count, &show->trajectories[i], &err) != NT_OK) {
            nt_error_prefix(&err, "%s", show->scenarios[i].file);
            return nt_cli_fail(&err);
        }
        show->panes[i] = (nt_pane){ &show->scenarios[i], show->models[i], &show->trajectories[i] };
    }
    return 0;
}

int nt_show_prepare(const nt_cli_common *c, const char *default_name, double t_end, double dt, nt_show *show)
{
    int rc = nt_show_load(c, default_name, show);
    if (rc == 0 && (rc = nt_show_integrate(show, t_end, dt)) != 0)
        nt_show_free(show);
    return rc;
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
