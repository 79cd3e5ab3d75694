/* nutate — the one clock of the panes shown together (include/nutate/pane.h). */
#include <math.h>

#include "nutate/pane.h"

double nt_video_time_scale(double duration, double view_time_scale)
{
    if (view_time_scale > 0.0)
        return view_time_scale;
    return duration <= 60.0 ? 1.0 : duration / 20.0;
}

nt_video_clock nt_video_clock_of(const nt_pane *panes, int count)
{
    nt_video_clock c = { 0.0, 0.0 };
    double scale = 0.0;
    for (int i = 0; panes && i < count; i++) {
        const nt_scenario *sc = panes[i].scenario;
        const nt_trajectory *tr = panes[i].trajectory;
        double d = sc && sc->physics.duration > 0.0 ? sc->physics.duration
                   : tr && tr->count > 1            ? tr->dt * (tr->count - 1)
                                                    : 0.0;
        c.duration = fmax(c.duration, d);
        if (!(scale > 0.0) && sc && sc->view.time_scale > 0.0)
            scale = sc->view.time_scale;
    }
    c.time_scale = nt_video_time_scale(c.duration, scale);
    return c;
}

double nt_video_clock_frames(nt_video_clock clock, int fps)
{
    return fmax(1.0, round(clock.duration / clock.time_scale * fps));
}
