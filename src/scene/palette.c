/* nutate — the two themes' colours, chosen so that every pair of elements with different
 * meanings stays apart for the common colour-vision deficiencies: under simulated
 * deuteranopia, protanopia and tritanopia (Machado, Oliveira and Fernandes 2009, severity 1)
 * each pair shown together differs by CIEDE2000 >= 10 and each element differs from its
 * backgrounds by >= 20 (tests/test_palette.sh measures it from `nutate palette --json`).
 * Elements that share a colour on purpose count as one: the space cone is h's colour (the cone
 * about h), the body cone the spin axis's (the cone about it), the nutation cone the spin-axis
 * trace's (the spin axis sweeps it), and ω's trace ω's. Where colour cannot carry a
 * distinction, line style and the labels do. */
#include <stddef.h>

#include "nutate/scene.h"

/* The dark theme, on a blue-black gradient. */
/* clang-format off: one colour a line, as a palette reads */
#define DARK_H                                                                                                         \
    {                                                                                                                  \
        0.996f, 0.848f, 0.207f, 1.0f                                                                                   \
    }
#define DARK_OMEGA                                                                                                     \
    {                                                                                                                  \
        0.199f, 0.985f, 0.941f, 1.0f                                                                                   \
    }
#define DARK_X                                                                                                         \
    {                                                                                                                  \
        0.933f, 0.245f, 0.238f, 1.0f                                                                                   \
    }
#define DARK_Y                                                                                                         \
    {                                                                                                                  \
        0.336f, 0.776f, 0.450f, 1.0f                                                                                   \
    }
#define DARK_Z                                                                                                         \
    {                                                                                                                  \
        0.280f, 0.412f, 0.974f, 1.0f                                                                                   \
    }
#define DARK_SPIN                                                                                                      \
    {                                                                                                                  \
        0.962f, 0.467f, 0.815f, 1.0f                                                                                   \
    }
/* The light theme, on a white page: each colour at least 3:1 against white (WCAG's floor for
 * graphics), hues kept so that the two themes read alike. */
#define LIGHT_H                                                                                                        \
    {                                                                                                                  \
        0.808f, 0.483f, 0.000f, 1.0f                                                                                   \
    }
#define LIGHT_OMEGA                                                                                                    \
    {                                                                                                                  \
        0.000f, 0.626f, 0.575f, 1.0f                                                                                   \
    }
#define LIGHT_X                                                                                                        \
    {                                                                                                                  \
        0.778f, 0.151f, 0.105f, 1.0f                                                                                   \
    }
#define LIGHT_Y                                                                                                        \
    {                                                                                                                  \
        0.080f, 0.489f, 0.268f, 1.0f                                                                                   \
    }
#define LIGHT_Z                                                                                                        \
    {                                                                                                                  \
        0.112f, 0.420f, 0.881f, 1.0f                                                                                   \
    }
#define LIGHT_SPIN                                                                                                     \
    {                                                                                                                  \
        0.757f, 0.145f, 0.617f, 1.0f                                                                                   \
    }
/* The plots' series: a blue, orange, green, red, violet and brown that hold the same rule on
 * both the dark and the white page (a seventh series repeats the first with another dash). */
#define SERIES                                                                                                         \
    {                                                                                                                  \
        { 0.111f, 0.436f, 0.580f, 1.0f }, { 1.000f, 0.522f, 0.027f, 1.0f }, { 0.181f, 0.634f, 0.403f, 1.0f },          \
            { 0.842f, 0.205f, 0.145f, 1.0f }, { 0.564f, 0.402f, 0.852f, 1.0f },                                        \
        {                                                                                                              \
            0.554f, 0.335f, 0.324f, 1.0f                                                                               \
        }                                                                                                              \
    }
/* clang-format on */

const nt_color nt_color_h = DARK_H;
const nt_color nt_color_omega = DARK_OMEGA;
const nt_color nt_color_axis[3] = { DARK_X, DARK_Y, DARK_Z };
const nt_color nt_color_hull = { 0.72f, 0.75f, 0.80f, 1.0f };
const nt_color nt_color_wheel = { 0.85f, 0.55f, 0.25f, 1.0f };
const nt_color nt_color_trace_omega = { 0.199f, 0.985f, 0.941f, 0.85f };
const nt_color nt_color_trace_spin = { 0.962f, 0.467f, 0.815f, 0.85f };

static const nt_palette palettes[2] = {
    { .h = DARK_H,
      .omega = DARK_OMEGA,
      .axis = { DARK_X, DARK_Y, DARK_Z },
      .hull = { 0.72f, 0.75f, 0.80f, 1.0f },
      .wheel = { 0.85f, 0.55f, 0.25f, 1.0f },
      .trace_omega = { 0.199f, 0.985f, 0.941f, 0.85f },
      .trace_spin = { 0.962f, 0.467f, 0.815f, 0.85f },
      .cone = { DARK_Z, DARK_H, DARK_SPIN },
      .grid = { 0.55f, 0.62f, 0.75f, 0.22f },
      .background_top = { 0.105f, 0.125f, 0.175f, 1.0f },
      .background_bottom = { 0.020f, 0.024f, 0.038f, 1.0f },
      .text = { 0.95f, 0.96f, 0.98f, 1.0f },
      .text_dim = { 0.72f, 0.76f, 0.84f, 1.0f },
      .halo = { 0.0f, 0.0f, 0.0f, 0.30f },
      .panel = { 0.04f, 0.06f, 0.10f, 0.70f },
      .panel_edge = { 0.50f, 0.56f, 0.68f, 0.55f },
      .imbalance = { 0.98f, 0.98f, 1.00f, 1.0f },
      .series = SERIES,
      .plot_background = { 0.063f, 0.075f, 0.106f, 1.0f } },
    { .h = LIGHT_H,
      .omega = LIGHT_OMEGA,
      .axis = { LIGHT_X, LIGHT_Y, LIGHT_Z },
      .hull = { 0.66f, 0.69f, 0.75f, 1.0f },
      .wheel = { 0.80f, 0.48f, 0.18f, 1.0f },
      .trace_omega = { 0.000f, 0.626f, 0.575f, 0.90f },
      .trace_spin = { 0.757f, 0.145f, 0.617f, 0.90f },
      .cone = { LIGHT_Z, LIGHT_H, LIGHT_SPIN },
      .grid = { 0.30f, 0.36f, 0.48f, 0.35f },
      .background_top = { 1.0f, 1.0f, 1.0f, 1.0f },
      .background_bottom = { 0.93f, 0.94f, 0.96f, 1.0f },
      .text = { 0.08f, 0.09f, 0.12f, 1.0f },
      .text_dim = { 0.30f, 0.33f, 0.40f, 1.0f },
      .halo = { 1.0f, 1.0f, 1.0f, 0.60f },
      .panel = { 1.0f, 1.0f, 1.0f, 0.85f },
      .panel_edge = { 0.55f, 0.60f, 0.70f, 0.80f },
      .imbalance = { 0.10f, 0.10f, 0.14f, 1.0f },
      .series = SERIES,
      .plot_background = { 1.0f, 1.0f, 1.0f, 1.0f } },
};

const nt_palette *nt_palette_of(nt_theme theme)
{
    return &palettes[theme == NT_THEME_LIGHT ? 1 : 0];
}

nt_result nt_palette_entries(nt_theme theme, nt_palette_entry *dest, int max, int *count, nt_error *err)
{
    if (!dest || !count)
        return nt_error_set(err, NT_ERR_INPUT, "palette: NULL entries or count");
    const nt_palette *p = nt_palette_of(theme);
    static const char *const series_name[NT_PALETTE_SERIES] = { "series.1", "series.2", "series.3",
                                                                "series.4", "series.5", "series.6" };
    static const char *const series_what[NT_PALETTE_SERIES] = { "plot series 1", "plot series 2", "plot series 3",
                                                                "plot series 4", "plot series 5", "plot series 6" };
    nt_palette_entry all[NT_PALETTE_MAX_ENTRIES] = {
        { "h", "angular momentum h", "scene", "element", NULL, p->h },
        { "omega", "angular velocity ω", "scene", "element", NULL, p->omega },
        { "axis.1", "body axis 1", "scene", "element", NULL, p->axis[0] },
        { "axis.2", "body axis 2", "scene", "element", NULL, p->axis[1] },
        { "axis.3", "body axis 3 (the spin axis)", "scene", "element", NULL, p->axis[2] },
        { "cone.body", "body cone (about the spin axis)", "scene", "element", "axis.3", p->cone[NT_CONE_BODY] },
        { "cone.space", "space cone (about h)", "scene", "element", "h", p->cone[NT_CONE_SPACE] },
        { "cone.nutation", "nutation cone (swept by the spin axis)", "scene", "element", NULL,
          p->cone[NT_CONE_NUTATION] },
        { "trace.omega", "ω's trace", "scene", "element", "omega", p->trace_omega },
        { "trace.spin", "the spin axis's trace", "scene", "element", "cone.nutation", p->trace_spin },
        { "background.top", "the 3-D view's background, top", "scene", "background", NULL, p->background_top },
        { "background.bottom", "the 3-D view's background, bottom", "scene", "background", NULL, p->background_bottom },
    };
    int n = 12;
    for (int i = 0; i < NT_PALETTE_SERIES; i++)
        all[n++] = (nt_palette_entry){ series_name[i], series_what[i], "plot", "element", NULL, p->series[i] };
    all[n++] = (nt_palette_entry){ "background.plot", "a plot's page", "plot", "background", NULL, p->plot_background };
    *count = n;
    for (int i = 0; i < n && i < max; i++)
        dest[i] = all[i];
    return NT_OK;
}
