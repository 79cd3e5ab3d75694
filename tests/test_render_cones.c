/* nutate — the cones in pixels, from above, the side and below: the space cone's colour shows
 * on its rim, and the opaque hull is never drawn over wrongly (where the hull is in front of
 * the cones, switching the cones on leaves its pixels as they were). */
#include <string.h>

#include "nt_test.h"
#include "nutate/frame.h"
#include "nutate/scene.h"
#include "test_render_fixture.h"

#define W 320
#define H 180

static fixture_run run;

static const uint8_t *px(const nt_image *img, double x, double y)
{
    int ix = (int)x, iy = (int)y;
    if (ix < 0)
        ix = 0;
    if (iy < 0)
        iy = 0;
    if (ix >= W)
        ix = W - 1;
    if (iy >= H)
        iy = H - 1;
    return nt_image_row(img, iy) + 4 * ix;
}

/* The space cone's orange (1.0, 0.60, 0.22) over the dark background: red leads, green at
 * 0.4..0.8 of red, blue under half of red; lighting and blending keep those ratios loosely. */
static int orange_near(const nt_image *img, double x, double y)
{
    for (int dy = -1; dy <= 1; dy++)
        for (int dx = -1; dx <= 1; dx++) {
            const uint8_t *p = px(img, x + dx, y + dy);
            double r = p[0], g = p[1], b = p[2];
            /* The space cone's hue (h's gold): green over red as in the palette, little blue. */
            nt_color c = nt_palette_of(NT_THEME_DARK)->cone[NT_CONE_SPACE];
            if (r > 90 && fabs(g / r - c.g / c.r) < 0.2 && b < 0.5 * r)
                return 1;
        }
    return 0;
}

static int render(double elevation_deg, bool cones, nt_image *img, nt_scene *scene)
{
    nt_scenario sc = run.sc;
    sc.view.elevation = elevation_deg * NT_PI / 180.0;
    sc.view.show_cones = cones;
    sc.view.show_trace = false; /* the traces would cross the probes */
    nt_frame_def def = { .width = W, .height = H, .no_overlay = true };
    nt_frame_renderer *fr = NULL;
    nt_error err = { 0 };
    ENSURE_OK(nt_frame_renderer_create(&def, &fr, &err), &err);
    if (!fr)
        return 0;
    nt_pane pane = { &sc, run.model, &run.traj };
    ENSURE_OK(nt_frame_render(fr, &pane, 1, 2.0, img, &err), &err);
    nt_frame_renderer_destroy(fr);
    /* The same layout the frame renderer computes without an overlay: its camera projects. */
    nt_scene_layout lay;
    ENSURE_OK(nt_scene_layout_compute(&sc, run.model, &run.traj, (double)W / H, &lay, &err), &err);
    ENSURE_OK(nt_scene_build(&lay, &sc, &run.traj, 2.0, scene, &err), &err);
    char name[64];
    snprintf(name, sizeof name, "cones_el%+03d_%s.png", (int)elevation_deg, cones ? "on" : "off");
    fixture_dump(img, name);
    return 1;
}

static void test_render_cones_three_views(void)
{
    const double elevations[3] = { 80.0, 0.0, -80.0 };
    for (int v = 0; v < 3; v++) {
        nt_image on = { 0 }, off = { 0 };
        nt_scene s_on = { 0 }, s_off = { 0 };
        if (!render(elevations[v], true, &on, &s_on) || !render(elevations[v], false, &off, &s_off))
            return;
        const nt_scene_cone *sp = &s_on.cones[NT_CONE_SPACE];
        ENSURE(sp->shown);
        /* Space-cone rim points away from omega and the body cone (the side opposite the
         * contact line), at three azimuths: the rim's gold shows from every direction. */
        nt_vec3 across = nt_vec3_normalize(
            nt_vec3_sub(s_on.contact, nt_vec3_scale(sp->axis, nt_vec3_dot(s_on.contact, sp->axis))));
        nt_vec3 side = nt_vec3_cross(sp->axis, across);
        int seen = 0, probes = 0;
        for (int k = -1; k <= 1; k++) {
            double phi = NT_PI + 0.6 * k;
            nt_vec3 radial = nt_vec3_add(nt_vec3_scale(across, cos(phi)), nt_vec3_scale(side, sin(phi)));
            nt_vec3 p = nt_vec3_scale(
                nt_vec3_add(nt_vec3_scale(sp->axis, cos(sp->half_angle)), nt_vec3_scale(radial, sin(sp->half_angle))),
                sp->slant);
            double x, y;
            if (!nt_camera_project(&s_on.camera, W, H, p, &x, &y))
                continue;
            probes++;
            seen += orange_near(&on, x, y);
            ENSURE_MSG(!orange_near(&off, x, y), "el %.0f: gold at the rim with the cones off", elevations[v]);
        }
        ENSURE_MSG(probes == 3 && seen == 3, "el %.0f: space cone rim seen at %d of %d probes", elevations[v], seen,
                   probes);
        /* The hull below its CM (along -spin axis, 0.3 of its length): the cones open the other
         * way, so from the side and from below the hull is in front of them there and its
         * pixels must not change when they are drawn. From above the fills lie over the hull:
         * it must still show (bright, not the background) through them. */
        nt_vec3 sd = s_on.cones[NT_CONE_BODY].axis;
        nt_vec3 low = nt_vec3_scale(sd, -0.3 * run.sc.physics.body.length);
        double x, y;
        ENSURE(nt_camera_project(&s_on.camera, W, H, low, &x, &y));
        const uint8_t *a = px(&on, x, y), *b = px(&off, x, y);
        int diff = abs(a[0] - b[0]) + abs(a[1] - b[1]) + abs(a[2] - b[2]);
        if (elevations[v] <= 0.0)
            ENSURE_MSG(diff <= 3, "el %.0f: hull pixel changed by %d with the cones on", elevations[v], diff);
        ENSURE_MSG(a[0] + a[1] + a[2] > 3 * 90, "el %.0f: hull pixel %d %d %d is dark", elevations[v], a[0], a[1],
                   a[2]);
        nt_scene_destroy(&s_on);
        nt_scene_destroy(&s_off);
        nt_image_destroy(&on);
        nt_image_destroy(&off);
    }
}

int main(void)
{
    if (!fixture_run_open(&run, "direct", 4.0, 30.0)) {
        fprintf(stderr, "fixture failed\n");
        return 1;
    }
    RUN(test_render_cones_three_views);
    fixture_run_close(&run);
    return nt_test_finish();
}
