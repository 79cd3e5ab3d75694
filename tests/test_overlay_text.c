/* nutate — what the overlay says and where: the wheel line of a dual-spin craft, orbit time in
 * orbits and seconds, roll/pitch/yaw in LVLH, and arrow labels kept clear of each other (omega
 * along h in a pure spin). */
#include <string.h>

#include "nt_test.h"
#include "nutate/overlay.h"
#include "nutate/scene.h"
#include "test_render_fixture.h"

static bool boxes_overlap(nt_overlay_box a, nt_overlay_box b)
{
    return a.x0 < b.x1 && b.x0 < a.x1 && a.y0 < b.y1 && b.y0 < a.y1;
}

static void test_overlay_wheel_line(void)
{
    fixture_run r;
    ENSURE(fixture_run_open(&r, "dual-spin", 0.2, 30.0));
    if (!r.model)
        return;
    nt_scene_layout lay;
    nt_scene s = { 0 };
    nt_error err = { 0 };
    ENSURE_OK(nt_scene_layout_compute(&r.sc, r.model, &r.traj, 16.0 / 9.0, &lay, &err), &err);
    ENSURE_OK(nt_scene_build(&lay, &r.sc, &r.traj, 0.0, &s, &err), &err);
    nt_overlay_pane p = { 0, 0, 1280, 720, &r.sc, &lay, &s, 0.0, 240.0, false };
    char buf[160];
    nt_overlay_subtitle(&p, buf, sizeof buf);
    /* h_w = J_axial x speed = 0.01 kg m^2 x 12000 rpm (1256.6 rad/s) = 12.566 N m s */
    ENSURE_MSG(strstr(buf, "dual spin") && strstr(buf, "h_w = 12.6 N m s") && strstr(buf, "12 000 rpm"), "%s", buf);
    ENSURE_MSG(!strstr(buf, "precession"), "%s", buf);
    nt_overlay_time_text(&p, buf, sizeof buf);
    ENSURE_MSG(strcmp(buf, "t = 0.00 s") == 0, "%s", buf);
    nt_scene_destroy(&s);
    fixture_run_close(&r);
}

static void test_overlay_orbit_time_and_attitude(void)
{
    fixture_run r;
    ENSURE(fixture_run_open(&r, "gravity-gradient", 1500.0, 0.1));
    if (!r.model)
        return;
    nt_scene_layout lay;
    nt_scene s = { 0 };
    nt_error err = { 0 };
    ENSURE_OK(nt_scene_layout_compute(&r.sc, r.model, &r.traj, 16.0 / 9.0, &lay, &err), &err);
    ENSURE_OK(nt_scene_build(&lay, &r.sc, &r.traj, 1500.0, &s, &err), &err);
    nt_overlay_pane p = { 0, 0, 1280, 720, &r.sc, &lay, &s, 1500.0, 12000.0, false };
    char buf[160], want[160];
    nt_overlay_time_text(&p, buf, sizeof buf);
    snprintf(want, sizeof want, "t = %.2f orbits (1 500 s)", 1500.0 / lay.orbit_period); /* 0.26 */
    ENSURE_MSG(strcmp(buf, want) == 0, "%s", buf);
    nt_overlay_subtitle(&p, buf, sizeof buf);
    snprintf(want, sizeof want, "pitch %+.1f\xc2\xb0", s.sample.rpy.y * 180.0 / NT_PI);
    ENSURE_MSG(strstr(buf, "roll ") && strstr(buf, want) && strstr(buf, "yaw "), "%s (want %s)", buf, want);
    nt_scene_destroy(&s);
    fixture_run_close(&r);
}

static void test_overlay_labels_do_not_overlap(void)
{
    nt_overlay *ov = NULL;
    nt_error err = { 0 };
    ENSURE_OK(nt_overlay_create(NULL, &ov, &err), &err);
    if (!ov)
        return;
    /* dzhanibekov at t = 0: omega along h (a pure spin about the intermediate axis). */
    fixture_run r;
    ENSURE(fixture_run_open(&r, "dzhanibekov", 0.2, 30.0));
    r.sc.view.show_ellipsoid = false; /* h's and omega's labels alone (Poinsot's add two more) */
    if (r.model) {
        nt_scene_layout lay;
        nt_scene s = { 0 };
        const int sizes[2][2] = { { 1280, 720 }, { 320, 180 } };
        for (int k = 0; k < 2; k++) {
            double aspect = (double)sizes[k][0] / sizes[k][1];
            ENSURE_OK(nt_scene_layout_compute(&r.sc, r.model, &r.traj, aspect, &lay, &err), &err);
            ENSURE_OK(nt_scene_build(&lay, &r.sc, &r.traj, 0.0, &s, &err), &err);
            ENSURE(s.label_count == 2 && s.h_arrow >= 0 && s.omega_arrow >= 0);
            nt_overlay_pane p = { 0, 0, sizes[k][0], sizes[k][1], &r.sc, &lay, &s, 0.0, 20.0, false };
            nt_overlay_box b[NT_SCENE_MAX_LABELS];
            for (int pass = 0; pass < 2; pass++) {
                /* pass 1: the worst case, omega's label anchored exactly at h's */
                if (pass == 1)
                    s.labels[1].anchor = s.labels[0].anchor;
                int n = nt_overlay_label_boxes(ov, &p, b, NT_SCENE_MAX_LABELS);
                ENSURE(n == 2);
                ENSURE(b[0].x1 > b[0].x0 && b[1].x1 > b[1].x0);
                ENSURE_MSG(!boxes_overlap(b[0], b[1]),
                           "%dx%d pass %d: h [%.1f %.1f %.1f %.1f] omega [%.1f %.1f %.1f %.1f]", sizes[k][0],
                           sizes[k][1], pass, b[0].x0, b[0].y0, b[0].x1, b[0].y1, b[1].x0, b[1].y0, b[1].x1, b[1].y1);
            }
        }
        nt_scene_destroy(&s);
        fixture_run_close(&r);
    }
    nt_overlay_destroy(ov);
}

int main(void)
{
    RUN(test_overlay_wheel_line);
    RUN(test_overlay_orbit_time_and_attitude);
    RUN(test_overlay_labels_do_not_overlap);
    return nt_test_finish();
}
