/* nutate — the renderer (NT_GL_AUTO: EGL, else OSMesa) and whole frames: not blank, the h
 * arrow's colour where h is projected, identical bytes on repeated renders, two contexts in
 * sequence, pane split. */
#include <stdio.h>
#include <string.h>
#include <unistd.h>

#include "nt_test.h"
#include "nutate/frame.h"
#include "nutate/render.h"
#include "nutate/scene.h"
#include "test_render_fixture.h"

#define NUTATE_SOURCE_DIR_FALLBACK "."

static nt_scenario retro_sc, direct_sc;
static nt_model *retro_model, *direct_model;
static nt_trajectory retro_traj, direct_traj;

/* "Looks like this colour": same channel ratios within 0.12 and at least 45 % of its
 * brightness. Shading scales the arrow's colour (the key light, 50 % flat share), it does not
 * change its hue, so ratios survive lighting while the dark background fails them. */
static int like_color(const uint8_t *p, nt_color c)
{
    double r = p[0] / 255.0, g = p[1] / 255.0, b = p[2] / 255.0;
    if (r < 0.45 * c.r)
        return 0;
    return fabs(g / r - c.g / c.r) <= 0.12 && fabs(b / r - c.b / c.r) <= 0.12;
}

static void test_render_small_frame_not_blank_and_h_visible(void)
{
    nt_frame_def def = { .width = 160, .height = 90, .no_overlay = true };
    nt_frame_renderer *fr = NULL;
    nt_error err = { 0 };
    ENSURE_OK(nt_frame_renderer_create(&def, &fr, &err), &err);
    if (!fr)
        return;
    /* The arrow alone: inside the (translucent) cones its gold is tinted by their fills. */
    nt_scenario sc = retro_sc;
    sc.view.show_cones = false;
    nt_pane pane = { &sc, retro_model, &retro_traj };
    nt_image img = { 0 };
    ENSURE_OK(nt_frame_render(fr, &pane, 1, 1.0, &img, &err), &err);
    fixture_dump(&img, "render_small.png");
    int colors = fixture_count_colors(&img);
    /* gradient, hull shades, stripe, three axes, h, omega, traces: well over 40 */
    ENSURE_MSG(colors >= 40, "%d distinct colours", colors);
    /* Look along the h arrow's projected shaft (between 35 % and 80 % of its length) for its gold. */
    nt_scene_layout lay;
    nt_scene scene = { 0 };
    ENSURE_OK(nt_scene_layout_compute(&sc, retro_model, &retro_traj, 160.0 / 90.0, &lay, &err), &err);
    ENSURE_OK(nt_scene_build(&lay, &sc, &retro_traj, 1.0, &scene, &err), &err);
    ENSURE(scene.h_arrow >= 0);
    int hits = 0, probes = 0;
    for (int k = 0; k <= 10 && scene.h_arrow >= 0; k++) {
        double f = 0.35 + 0.045 * k, sx, sy;
        nt_vec3 p = nt_vec3_scale(scene.arrows[scene.h_arrow].tip, f);
        if (!nt_camera_project(&scene.camera, 160, 90, p, &sx, &sy))
            continue;
        probes++;
        int found = 0;
        for (int dy = -1; dy <= 1 && !found; dy++)
            for (int dx = -1; dx <= 1 && !found; dx++) {
                int x = (int)sx + dx, y = (int)sy + dy;
                if (x >= 0 && y >= 0 && x < 160 && y < 90)
                    found = like_color(nt_image_row(&img, y) + 4 * x, nt_color_h);
            }
        hits += found;
        if (!found && getenv("NUTATE_RENDER_DEBUG")) {
            const uint8_t *q = nt_image_row(&img, (int)sy) + 4 * (int)sx;
            fprintf(stderr, "probe %d at %.1f,%.1f: %d %d %d\n", k, sx, sy, q[0], q[1], q[2]);
        }
    }
    ENSURE_MSG(probes == 11 && hits >= 8, "h colour found at %d of %d probes", hits, probes);
    nt_scene_destroy(&scene);
    nt_image_destroy(&img);
    nt_frame_renderer_destroy(fr);
}

static void test_render_identical_bytes_twice_and_two_contexts(void)
{
    nt_frame_def def = { .width = 160, .height = 90 };
    nt_error err = { 0 };
    nt_image a = { 0 }, b = { 0 }, c = { 0 };
    nt_pane pane = { &retro_sc, retro_model, &retro_traj };
    nt_frame_renderer *fr = NULL;
    ENSURE_OK(nt_frame_renderer_create(&def, &fr, &err), &err);
    if (!fr)
        return;
    ENSURE_OK(nt_frame_render(fr, &pane, 1, 2.5, &a, &err), &err);
    ENSURE_OK(nt_frame_render(fr, &pane, 1, 7.0, &b, &err), &err); /* another frame between */
    ENSURE_OK(nt_frame_render(fr, &pane, 1, 2.5, &b, &err), &err);
    nt_frame_renderer_destroy(fr);
    ENSURE(memcmp(a.pixels, b.pixels, (size_t)a.height * a.stride) == 0);
    /* A second context in the same process, after the first was destroyed. */
    fr = NULL;
    ENSURE_OK(nt_frame_renderer_create(&def, &fr, &err), &err);
    if (fr) {
        ENSURE_OK(nt_frame_render(fr, &pane, 1, 2.5, &c, &err), &err);
        ENSURE(c.pixels && memcmp(a.pixels, c.pixels, (size_t)a.height * a.stride) == 0);
    }
    nt_frame_renderer_destroy(fr);
    nt_image_destroy(&a);
    nt_image_destroy(&b);
    nt_image_destroy(&c);
}

static void test_render_two_panes_split_width(void)
{
    nt_frame_def def = { .width = 320, .height = 180 };
    nt_error err = { 0 };
    nt_frame_renderer *fr = NULL;
    ENSURE_OK(nt_frame_renderer_create(&def, &fr, &err), &err);
    if (!fr)
        return;
    nt_pane panes[2] = { { &direct_sc, direct_model, &direct_traj }, { &retro_sc, retro_model, &retro_traj } };
    nt_image two = { 0 }, left = { 0 };
    ENSURE_OK(nt_frame_render(fr, panes, 2, 3.0, &two, &err), &err);
    fixture_dump(&two, "render_two_panes_320.png");
    /* Each half holds its own scene: a pane's centre column is not the background (the hull is there). */
    int differ = 0;
    for (int y = 0; y < 180; y++)
        differ += memcmp(nt_image_row(&two, y), nt_image_row(&two, y) + 4 * 160, 160 * 4) != 0;
    ENSURE_MSG(differ > 60, "left and right halves differ on %d rows", differ);
    nt_frame_renderer_destroy(fr);
    nt_image_destroy(&two);
    nt_image_destroy(&left);
}

static void test_render_default_size_frame(void)
{
    nt_frame_def def = { 0 };
    nt_error err = { 0 };
    nt_frame_renderer *fr = NULL;
    ENSURE_OK(nt_frame_renderer_create(&def, &fr, &err), &err);
    if (!fr)
        return;
    nt_pane panes[2] = { { &direct_sc, direct_model, &direct_traj }, { &retro_sc, retro_model, &retro_traj } };
    nt_image img = { 0 };
    ENSURE_OK(nt_frame_render(fr, panes, 2, 4.0, &img, &err), &err);
    ENSURE(img.width == 1280 && img.height == 720);
    fixture_dump(&img, "render_two_panes_1280.png");
    ENSURE_OK(nt_frame_render(fr, panes, 1, 4.0, &img, &err), &err);
    fixture_dump(&img, "render_one_pane_1280.png");
    nt_frame_renderer_destroy(fr);
    nt_image_destroy(&img);
}

static uint64_t frame_hash(double t)
{
    nt_frame_def def = { .width = 160, .height = 90 };
    nt_error err = { 0 };
    nt_frame_renderer *fr = NULL;
    nt_image img = { 0 };
    uint64_t h = 1469598103934665603ull; /* FNV-1a over the RGBA bytes */
    if (nt_frame_renderer_create(&def, &fr, &err) == NT_OK) {
        nt_pane pane = { &retro_sc, retro_model, &retro_traj };
        if (nt_frame_render(fr, &pane, 1, t, &img, &err) == NT_OK)
            for (size_t i = 0; i < (size_t)img.height * img.stride; i++)
                h = (h ^ img.pixels[i]) * 1099511628211ull;
    }
    nt_image_destroy(&img);
    nt_frame_renderer_destroy(fr);
    return h;
}

/* Same frame, same bytes, in another process (fresh llvmpipe, fresh JIT, threads of its own):
 * the test binary runs itself with --hash, which prints the frame's hash and exits. A fresh
 * exec, not a bare fork: a child forked from a process with llvmpipe threads can deadlock. */
static void test_render_identical_bytes_across_processes(const char *self)
{
    uint64_t here = frame_hash(3.3);
    for (int k = 0; k < 2; k++) {
        char cmd[1200];
        snprintf(cmd, sizeof cmd, "'%s' --hash", self);
        FILE *p = popen(cmd, "r");
        ENSURE(p != NULL);
        if (!p)
            return;
        unsigned long long there = 0;
        int got = fscanf(p, "%llx", &there);
        int status = pclose(p);
        ENSURE(got == 1 && status == 0);
        ENSURE_MSG(there == (unsigned long long)here, "child %d: %016llx, parent %016llx", k, there,
                   (unsigned long long)here);
    }
}

static void test_render_bad_shader_dir_is_bad_input(void)
{
    nt_frame_def def = { .width = 64, .height = 36, .shader_dir = "/nonexistent/shaders" };
    nt_error err = { 0 };
    nt_frame_renderer *fr = NULL;
    ENSURE(nt_frame_renderer_create(&def, &fr, &err) == NT_ERR_INPUT && fr == NULL);
    ENSURE(strstr(err.message, "/nonexistent/shaders/mesh_vs.glsl") != NULL);
    /* the shaders of the source tree, read from disk, draw the same frame as the embedded ones */
    char dir[1100];
    const char *src = getenv("NUTATE_SOURCE_DIR");
    snprintf(dir, sizeof dir, "%s/shaders", src ? src : NUTATE_SOURCE_DIR_FALLBACK);
    nt_frame_def d2 = { .width = 160, .height = 90, .shader_dir = dir };
    nt_frame_def d1 = { .width = 160, .height = 90 };
    nt_image a = { 0 }, b = { 0 };
    nt_pane pane = { &retro_sc, retro_model, &retro_traj };
    ENSURE_OK(nt_frame_renderer_create(&d2, &fr, &err), &err);
    if (fr) {
        ENSURE_OK(nt_frame_render(fr, &pane, 1, 1.0, &a, &err), &err);
        nt_frame_renderer_destroy(fr);
    }
    fr = NULL;
    ENSURE_OK(nt_frame_renderer_create(&d1, &fr, &err), &err);
    if (fr) {
        ENSURE_OK(nt_frame_render(fr, &pane, 1, 1.0, &b, &err), &err);
        nt_frame_renderer_destroy(fr);
    }
    ENSURE(a.pixels && b.pixels && memcmp(a.pixels, b.pixels, (size_t)a.height * a.stride) == 0);
    nt_image_destroy(&a);
    nt_image_destroy(&b);
}

int main(int argc, char **argv)
{
    if (!fixture_preset("retrograde", 10.0, 30.0, &retro_sc, &retro_model, &retro_traj) ||
        !fixture_preset("direct", 10.0, 30.0, &direct_sc, &direct_model, &direct_traj))
        return 1;
    if (argc > 1 && strcmp(argv[1], "--hash") == 0) {
        printf("%016llx\n", (unsigned long long)frame_hash(3.3));
        return 0;
    }
    char self[1024];
    ssize_t n = readlink("/proc/self/exe", self, sizeof self - 1);
    snprintf(self + (n > 0 ? n : 0), sizeof self - (size_t)(n > 0 ? n : 0), "%s", n > 0 ? "" : argv[0]);
    RUN(test_render_small_frame_not_blank_and_h_visible);
    RUN(test_render_identical_bytes_twice_and_two_contexts);
    RUN(test_render_two_panes_split_width);
    RUN(test_render_default_size_frame);
    {
        nt_test_cases++;
        int before = nt_test_failures;
        test_render_identical_bytes_across_processes(self);
        if (nt_test_failures != before) {
            nt_test_cases_failed++;
            fprintf(stderr, "FAIL test_render_identical_bytes_across_processes\n");
        } else
            printf("ok   test_render_identical_bytes_across_processes\n");
    }
    RUN(test_render_bad_shader_dir_is_bad_input);
    nt_trajectory_destroy(&retro_traj);
    nt_trajectory_destroy(&direct_traj);
    nt_model_destroy(retro_model);
    nt_model_destroy(direct_model);
    return nt_test_finish();
}
