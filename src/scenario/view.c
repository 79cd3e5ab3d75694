/* nutate — the view's vocabulary (include/nutate/view.h): the panel kinds' names and help, and
 * the view's defaults. */
#include <pthread.h>
#include <stdio.h>
#include <string.h>

#include "nutate/analytic.h"
#include "nutate/view.h"

static const struct {
    const char *name;
    const char *help;
} kinds[NT_PLOT_KIND_COUNT] = {
    [NT_PLOT_OMEGA] = { "omega", "angular velocity, body frame (rad/s)" },
    [NT_PLOT_NUTATION] = { "nutation", "angle between h and the spin axis (deg)" },
    [NT_PLOT_DRIFT] = { "drift", "|h| and energy, relative change from t = 0" },
    [NT_PLOT_MOMENTUM] = { "momentum", "|h| (N m s)" },
    [NT_PLOT_ENERGY] = { "energy", "kinetic energy (J)" },
    [NT_PLOT_WHEELS] = { "wheels", "wheel speeds relative to the hull (rpm)" },
    [NT_PLOT_ATTITUDE] = { "attitude", "roll, pitch, yaw from LVLH (deg; needs [orbit])" },
    [NT_PLOT_JITTER] = { "jitter", "omega per body axis: simulation, linear approximation, bound (rad/s)" },
    [NT_PLOT_ATTITUDE_JITTER] = { "attitude-jitter", "the same for the rotation from the nominal attitude (rad)" },
};

const char *nt_plot_kind_name(nt_plot_kind k)
{
    return k >= 0 && k < NT_PLOT_KIND_COUNT ? kinds[k].name : "?";
}

const char *nt_plot_kind_help(nt_plot_kind k)
{
    return k >= 0 && k < NT_PLOT_KIND_COUNT ? kinds[k].help : "";
}

int nt_plot_kind_find(const char *name, size_t len)
{
    if (!name)
        return -1;
    for (int k = 0; k < NT_PLOT_KIND_COUNT; k++)
        if (strlen(kinds[k].name) == len && strncmp(name, kinds[k].name, len) == 0)
            return k;
    if (len == 3 && strncmp(name, "rpy", 3) == 0)
        return NT_PLOT_ATTITUDE;
    return -1;
}

/* Filled once, whichever thread asks first (the table is constant). */
static char kind_list[256];
static pthread_once_t kind_list_once = PTHREAD_ONCE_INIT;

static void fill_kind_list(void)
{
    size_t used = 0;
    for (int k = 0; k < NT_PLOT_KIND_COUNT && used < sizeof kind_list; k++)
        used += (size_t)snprintf(kind_list + used, sizeof kind_list - used, "%s%s", k ? ", " : "", kinds[k].name);
}

const char *nt_plot_kind_list(void)
{
    pthread_once(&kind_list_once, fill_kind_list);
    return kind_list;
}

bool nt_plot_kind_applies(nt_plot_kind k, const nt_physics_def *p)
{
    if (!p)
        return false;
    if (k == NT_PLOT_WHEELS)
        return p->wheel_count > 0;
    if (k == NT_PLOT_ATTITUDE)
        return p->orbit.enabled;
    /* jitter on balanced wheels is omega alone (the reference pane of a comparison); the
     * attitude error needs the closed form's nominal, which only an imbalance brings. */
    if (k == NT_PLOT_JITTER)
        return p->wheel_count > 0;
    if (k == NT_PLOT_ATTITUDE_JITTER)
        return nt_physics_has_imbalance(p);
    return k >= 0 && k < NT_PLOT_KIND_COUNT;
}

nt_view_def nt_view_def_default(void)
{
    return (nt_view_def){ .show_h = true,
                          .show_omega = true,
                          .show_axes = true,
                          .show_cones = false,
                          .show_trace = true,
                          .show_labels = true,
                          .magnify = 1.0,
                          .trace_seconds = 0.0,
                          .elevation = 20.0 * NT_PI / 180.0,
                          .azimuth = 30.0 * NT_PI / 180.0 };
}
